<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="9041e8bd96b846e72beff01a4b08fec588dcdbe4ed8e8379316ef330a90a0c3a">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="fd28512b8801bdb793e809b3a70018c70bf5d2ed95bc844f77c539a4a682a040">
    <service-file path="service.xml" sha256="f6511ab2134f2cbe1411ee257a603a28f69730c10e938cd7b766b365fbfa8e86"/>
    <raw-files>
      <file-hash path="SIMULATED" sha256="34fe6410e5f652e14c8e1dd8e7c06975c0cd89027a9c77dac76861231c95ce3a"/>
      <file-hash path="pos001.bin" sha256="75d58c5bf286e11e12bffa1e4e3bb5a55efc22bdeb977b0a195f7144deae87c8"/>
      <file-hash path="pos002.bin" sha256="b28552eaf4877ff17555b86368494b66d5a0417e5c848c681ad899dc344f8a12"/>
      <file-hash path="pos003.bin" sha256="4b771d18fc2938fc946b0f0880ad5af709f7668ce9fe133c854754c8df5b9000"/>
      <file-hash path="pos004.bin" sha256="5215259149e248cee17fdb70dcf7f5b4089adbb6222d6c507349d524b9b28b7c"/>
      <file-hash path="pos005.bin" sha256="d324e90b59e1e47200dab9bdaaf3b1de5aa4881a4a4b3377cdc1de7e0b0f660f"/>
      <file-hash path="pos006.bin" sha256="7fb599d4f9f7aa0ee036bdfcaf60de767382ba54042297abd83fdb63e5608db1"/>
      <file-hash path="pos007.bin" sha256="f96dc8f79a0c38e66f4ca45419ff3fdb49c750dfde8f3a3b9ac58c4d3d8164a4"/>
      <file-hash path="pos008.bin" sha256="bbd84681693985f0998dd9e71e4410e080e29f882442ac82992056885ea3d49b"/>
      <file-hash path="pos009.bin" sha256="c0c9e07bd06f5b5791687da4f37a9b8b9af7a96a8a5977bec72930ab5393b59c"/>
      <file-hash path="pos010.bin" sha256="45e26b587796830bfc0e04c60272ff86aca766f5bb7782545ca667400638ba11"/>
      <file-hash path="pos011.bin" sha256="80353d4963f90ab22cf24ea77176d54f32da801dd5073c0403ce95a194b7f75b"/>
      <file-hash path="pos012.bin" sha256="d4405e13beec6b00b18ef15c6b82c8f25d8d4a5cbf759f5fc3f67ee15906dcee"/>
      <file-hash path="pos013.bin" sha256="435867cf0b6f58ce27d77bb840ce0ac3d6c080c988da28c0114efe0e86768073"/>
      <file-hash path="pos014.bin" sha256="d7a58e32c4aecf3c9adb5eda747d68f80dc970c05342bfb22425825389bb7fc8"/>
      <file-hash path="pos015.bin" sha256="eb7a06157224f8150c6a3f0af791d689e0d3d4a87d15ad63ace4225767851bee"/>
      <file-hash path="pos016.bin" sha256="5777ee534367a28a1e5681c64a9f65a6e0d19aeecbf638237969745e4e40a908"/>
      <file-hash path="pos017.bin" sha256="e535d32880520c2670e6cc9b05c88d3e07420934a5c3d2615b6f1f0076054748"/>
      <file-hash path="pos018.bin" sha256="7d85407d241811cd10554d3c67cbf3820d7b1105ef596cd5afa04b86786303d8"/>
      <file-hash path="pos019.bin" sha256="54d19190e94e74440d46a930db60eda4c689434bfd88588d2a3f50414778aaf3"/>
      <file-hash path="pos020.bin" sha256="de67328ebfbf29f80f3fdc756ad8c8540380f3d01f945bc2dd0f60305c24c76e"/>
      <file-hash path="pos021.bin" sha256="53cc835e31b857fc41a9f030865619ad5672059cdcb00f90d3cefcb0768514fc"/>
      <file-hash path="pos022.bin" sha256="d05e2b43816f0878b097bc9e4f2781ec7ef1f0cfae00049950e18395585cba24"/>
      <file-hash path="pos023.bin" sha256="7b68bdc0f8c8533bee752e56847262b718400c4cc686e0bcf38a0de349f35835"/>
      <file-hash path="pos024.bin" sha256="17e306c1918559d56e9863d0a0b4950f002a2dd9674b4deea2df30c5cd287de1"/>
      <file-hash path="pos025.bin" sha256="176f97e8f328b58f3708496d0ab7e1412f66b5e43c4aa123910e1e5f5bde05b9"/>
      <file-hash path="pos026.bin" sha256="976f10a0d04a0d60ac2950f5773e43f6df06565e7bd12d18978813433196d6f6"/>
      <file-hash path="pos027.bin" sha256="a829fa9a40a8fbd2b5582f9a7ad935286ed79c67496cc680b33b9b799e27817a"/>
      <file-hash path="pos028.bin" sha256="1afa021d662e5ece54a2b64133f002add4001f4a8b4cf21fafefb2a39feba447"/>
      <file-hash path="pos029.bin" sha256="2edad946395ea1b0d5034b89a2cf27034d1f491ca3bf4c2860843395a1cb1e24"/>
      <file-hash path="pos030.bin" sha256="e712259e6f209ffcfb7830914e8c64898cf28faeb3b14bb1397cadde471f4ea6"/>
      <file-hash path="pos031.bin" sha256="6c260a7a2e6c39f2b3efddfd95b17684aeb16fa6f63601ccd4b42125db112d6c"/>
      <file-hash path="pos032.bin" sha256="8e76eadbc7620e82dc26d588a001859739867d6299efa59761293033be84a84c"/>
      <file-hash path="pos033.bin" sha256="0455518de9e478b2c2398f8ad7f392115b814393d448a10ccef5b5fe15fa1f4c"/>
      <file-hash path="pos034.bin" sha256="34b27b3e68b2bc6b7cd17dbed60f7d5989853ec3aace9b58b3bff3535e872618"/>
      <file-hash path="pos035.bin" sha256="4d0ea20f12c154a99573e28d60334a578c139a02c4b8fd5d89dc0b811e15f592"/>
      <file-hash path="pos036.bin" sha256="a569690aea8879a1d93c1f9feabb447947faec8f16c80642fac1a243260a3158"/>
      <file-hash path="pos037.bin" sha256="72d4efbd55387cb597b734312ee987511273fcdb77e39ce684d7326aedd33a18"/>
      <file-hash path="pos038.bin" sha256="8d693597520d29655ef1f4e40eb778ec04b5715f23f76d16c533e4537a98e835"/>
      <file-hash path="pos039.bin" sha256="8bb2588f6428c86c8574b878b430cb64b500a09c3adf337347d2a94bf2eb13a1"/>
      <file-hash path="pos040.bin" sha256="5c25a84f9c30d1a248bfe279b6a901f14f052495146a4acddb5bda8bf70b7f24"/>
      <file-hash path="pos041.bin" sha256="572e52f6f2fec98cf07d4f4cac6c5691bd57d35cefb59cb682dffe4237906d69"/>
      <file-hash path="pos042.bin" sha256="3b596a561d3612eabbc4f974c72b54cfb3adcaa399e4ecd2900d42e7dbb86ee2"/>
      <file-hash path="pos043.bin" sha256="1c0fd827aa05d4492296ab0171505440219f3134a662f5eb7ae8523c50aed00d"/>
      <file-hash path="pos044.bin" sha256="3d266e2bf1364a32bbb603e426553880ca2f9de580450687b6aefc2e16b14f2d"/>
      <file-hash path="pos045.bin" sha256="b7f49f12e2120476d378333fb517c73c902b690796d8c071615b4a2ceae29a68"/>
      <file-hash path="pos046.bin" sha256="37d6dbc4dad7431824a539e5736271e26b121e650e773587745087bfa3f2ab56"/>
      <file-hash path="pos047.bin" sha256="18dcf28d271bf2a5789d71112b265087857cc7e272de28fac24ca0fb07f83776"/>
      <file-hash path="pos048.bin" sha256="35ca98c0b56d6a8b2f52e4e8173b96ce04aae640eee58567c52bf5210811f500"/>
      <file-hash path="pos049.bin" sha256="903763539d0ebacb5f48880f6425c03b7ff1efc2ee08fceea34556b76c2186d3"/>
      <file-hash path="pos050.bin" sha256="d3b5ec7975733d84c576f07045a797fd63884c965105f8e02e48deb6a5b1046d"/>
      <file-hash path="pos051.bin" sha256="88d453b650f1772d5081901b129c6cfd12878c31957a0c9445808f296f01afb6"/>
      <file-hash path="pos052.bin" sha256="d847295f5d6eb581971117cc68dd503aefb6fca089ef32451ea593c8152e6863"/>
      <file-hash path="pos053.bin" sha256="97adbb943a9435faf658f847a5b7afd71144b338f19eb12c4bf8b26d38694889"/>
      <file-hash path="pos054.bin" sha256="c165ef1b85c09741c3fd9bb62d4fb38124a6b61d55195d77662ee81bf4c9c684"/>
      <file-hash path="pos055.bin" sha256="6f96ce36ee19cbb6411fb023dc248a5c032f0f8dcf3d36e3779593cd764241d5"/>
      <file-hash path="pos056.bin" sha256="8c36b3fba439550e5193b94724b2871cb77a36710a22a1a369a6128e2fb7e2fd"/>
      <file-hash path="pos057.bin" sha256="5d55d899e802e715412c2d333501b051316bc177ca4bd80796b62e07a4f1360e"/>
      <file-hash path="pos058.bin" sha256="330c235db207eb236d8a46cfabe299fc6477d0351dd4ef0b5a83ef4ea974946f"/>
      <file-hash path="pos059.bin" sha256="68b98cc60b4e430ec3f0d72faf29a07c9d947d943d5d80f3c0afa6f32c4cd274"/>
      <file-hash path="pos060.bin" sha256="80274c0d51ceb77fff4ecf5051ea7f97c724da04aba376b1b131880d3a7f9788"/>
      <file-hash path="pos061.bin" sha256="b84bb77e309894a5cfc6be2d8a2b2c7a332beeb9faae5cccdcabcf67c5cd57b6"/>
      <file-hash path="pos062.bin" sha256="c755543fd8f652023a3507188863afe537d7c688147dee87dc3e2e519d9d13ab"/>
      <file-hash path="pos063.bin" sha256="4d95598a65d06bd17df5ed25feb0d3caa5a750be636a3a2938aba7098f5b1048"/>
      <file-hash path="pos064.bin" sha256="86c05c335b377849c377ebe0a6312f34e95928f203686f0a027bf228c04deac8"/>
      <file-hash path="pos065.bin" sha256="047b83ca2ac513e782e269cd620a977b1b4ef89a17e242287e97c7f9397e76fc"/>
      <file-hash path="pos066.bin" sha256="2cd4dadee6bc29be954d5d9050284b84cc64a8d74b5ffbc17fd355aaf795ef07"/>
      <file-hash path="pos067.bin" sha256="57beea6414407ff43e3aaf2dad2ebeeac6ce1be731b4d5a3646273ad93dccfeb"/>
      <file-hash path="pos068.bin" sha256="bc095727f1773cc8452e6acdd34f7e1db72bb807019ac9690f02c9bee3c6bc8a"/>
      <file-hash path="pos069.bin" sha256="88f67d769671236be5a0a2562c681833390fe4534b187f17638b341a7e1f5cbd"/>
      <file-hash path="pos070.bin" sha256="251c1e90d8d267df90581439846d49fdded5f9adf212627211db8fdc19826d44"/>
      <file-hash path="pos071.bin" sha256="c0f86ee4809569b44ca02805ab9e93db3fb3bbe88b236320356d0ff99a009fb1"/>
      <file-hash path="pos072.bin" sha256="6b93007168855dd437ad2d58d359326d6cd2a6f0035d540ffe9bbe95713d3296"/>
      <file-hash path="pos073.bin" sha256="02f431dd038328bbdc2f01edd4e95559d9430d8fe75297ee3920d6698079eaf6"/>
      <file-hash path="pos074.bin" sha256="ecb7f8b90d6dd68da17d2a730572211e08190c9a2ba54f3d290846e89ac15119"/>
      <file-hash path="pos075.bin" sha256="02640536d4fc4661b2fcde13ca7159487b2c13fd6d85945459e2d644be123290"/>
      <file-hash path="pos076.bin" sha256="e95bae9870a2c60585abe123adfa287dae81bc13c26f70416deb631976fb32e9"/>
      <file-hash path="pos077.bin" sha256="df6c344db1d56d5af65a2f642dc2a5fb006e19d7460306f0dabe7b1ad6b52bc0"/>
      <file-hash path="pos078.bin" sha256="d3bbb0f0d9a07d1de4b440590ca570801919f298e01f38b19417675e31251d57"/>
      <file-hash path="pos079.bin" sha256="bbd38af9799aa12fea1bc4d4c45fc6bdbc5c41e9c74d87bf5c761dd4017b4376"/>
      <file-hash path="pos080.bin" sha256="bd0784ecaca27cde29c020304bdc807a3160b6820ec7feeff325699f6dee1836"/>
      <file-hash path="pos081.bin" sha256="eb31de455d9398cbc58765391f254eac17f94d993af1d12970e841ff5fa708ff"/>
      <file-hash path="pos082.bin" sha256="1b04ac0e9f03aca1ee12aab2f99cc4d1061f2fe83dd84ef7db62e656aaa41a43"/>
      <file-hash path="pos083.bin" sha256="7e67618933feab3fd5015bf6fd773f713ed331ce772416d1960fdc7d5d74ddf8"/>
      <file-hash path="pos084.bin" sha256="8cd26e87d3b75ff419c9d8cc44b32ab1698a63f4a0745fd4adeae59fac9d5a9d"/>
      <file-hash path="pos085.bin" sha256="9ffdc61fed03e7ccd0deb026aa499a2eb2c8edc7a9f7cb036afbc7c79efdc506"/>
      <file-hash path="pos086.bin" sha256="4f8a5c9ae53b6b461a5fca9fc47cca76692e6d60d0f89fb637a5e0d8035af186"/>
      <file-hash path="pos087.bin" sha256="87da3d290461eff06f56596ef01dd4f151b9d514727b16cbc020d38cc60dfe6a"/>
      <file-hash path="pos088.bin" sha256="8503e42cf99b6a1b85fb532fd76903220541fffed897f89e7b8bb595b5853450"/>
      <file-hash path="pos089.bin" sha256="d1ef2ece303f494f56e8574453d32dedf3511e3d3bc25327692921ac98c35eb2"/>
      <file-hash path="pos090.bin" sha256="94baa22a2058ff46dd7c74618f165586c4ca9c6fab8f30773853581580c690d4"/>
      <file-hash path="pos091.bin" sha256="8f968fa786b40a5354ec1f98988d53a7dcfa8e0f0f723405acd7a9342b88a04b"/>
      <file-hash path="pos092.bin" sha256="19903cf522fa6a6c9bdf377601004e7b2d990a3779ebbaca49159932ec82a8d2"/>
      <file-hash path="pos093.bin" sha256="76c7d4c27472cf4835708cf8487852e57a4fe14cce5b7bc0b0825b50e6d49450"/>
      <file-hash path="pos094.bin" sha256="7acbe97fbaf415fda292114c13d686006b8809736434ad5396f4d0f2663c1841"/>
      <file-hash path="pos095.bin" sha256="8c2d03d87a6e53ee1eff5d3a9858fda931d7db28bdcc62e9296b0a9773faf01b"/>
      <file-hash path="pos096.bin" sha256="6611ca90e3c257b6df17da71dab7adbe36ebdd731d0da784d280253fbfd406d3"/>
      <file-hash path="pos097.bin" sha256="a8f80737a3d397705db9ab84bafe541c9448b65b4287a0033d22573375984567"/>
      <file-hash path="pos098.bin" sha256="4a4c5488580a4412c19d50a37b5262ca70f93511e19a74bbf5dc47fbbe09a5e1"/>
      <file-hash path="pos099.bin" sha256="32c0ff707f92cfa7d63f68cb49fd221a30ccb5f4642a1ba826cd11761e9ded8c"/>
      <file-hash path="pos100.bin" sha256="defe6dbe4c9c1ad3075cea5f2cda6634bffa9a1190b200132e9dde4d85cf66ac"/>
      <file-hash path="pos101.bin" sha256="0c3eb689c748f9ae1a934b26a14caa6c1f6b139ecba98c0da6637a66e182aa5b"/>
      <file-hash path="pos102.bin" sha256="2e1b81f3a08d635aed53f7b51b4d9524c6be638ff10d90d9afa9c9c3f93e3629"/>
      <file-hash path="pos103.bin" sha256="15782eb20b856827ad029e527f269b994d84c5fab53446313622dd9671da2006"/>
      <file-hash path="pos104.bin" sha256="2cc57243cd8725534e23395c31bc2bcdb760334add5f8db598ed24a62dc4a307"/>
      <file-hash path="pos105.bin" sha256="17ac22e5df76122d04538eba2e2e9795bf02c5aae40a6272f50ed106594c8d43"/>
      <file-hash path="pos106.bin" sha256="d98f63af9ebc2d0b9404d41024b3cf6c51c00f962952aad4740352d8fe7173f7"/>
      <file-hash path="pos107.bin" sha256="eccbd8a14c2b2d9f3e1c4f658836292984b08824e0bb601dc14409f0cd9ebff6"/>
      <file-hash path="pos108.bin" sha256="c797fc4e3b193caf69063e7e60a5834524468893833798f624d82ad8df64b3a3"/>
      <file-hash path="pos109.bin" sha256="d892c61f091d0f285501a3f6ffc20b8503c9748fa6d8f20858b1a496cdac9fc1"/>
      <file-hash path="pos110.bin" sha256="fd5a39eb25f1519f5f30b88ad15bb5aa3e1691381ad3f9662f7bba6351bfe39f"/>
      <file-hash path="pos111.bin" sha256="833b16698a2ca3304577b5a997d36f306712f758c2aa4ec3e52dee99316e8036"/>
      <file-hash path="pos112.bin" sha256="f563cd1ac51fb99442e2ce9183c0e8bdd973d238af12b96d1b8376f39fd823c7"/>
      <file-hash path="pos113.bin" sha256="edf0c8ed2a222f23b0becdb057d7ec7cf75d17e89e07d2e88fd60b5ce51f3e08"/>
      <file-hash path="pos114.bin" sha256="63a29b35399572c11c0a4ac1324fbe1228a1a4c2c5589d2613ecdbccd5ede1f9"/>
      <file-hash path="pos115.bin" sha256="bed9f28c20e6550e44295f69351c16db0132a2eae6fd74f7197cbcc6da7254e7"/>
      <file-hash path="pos116.bin" sha256="a2a6c24213d368edad75d583809c0032aaaa9e949a3846b42a35223dc90b603b"/>
      <file-hash path="pos117.bin" sha256="e2b4172c02438052bdd817ed8619cb442d25f4d474ed0c1e6d1669d41c5b3beb"/>
      <file-hash path="pos118.bin" sha256="2b7a7dbe324b6d31b66fe68d1e68d67bb126a121e8670cb5ba2d623e50383d4e"/>
      <file-hash path="pos119.bin" sha256="94b40d79d1f284f8957251e51df144f8339d2b644d25ca68024aa6b7becbad64"/>
      <file-hash path="pos120.bin" sha256="5b684d76d80629b1a2219a78c1a16b63f8e355dcf7187b0489110b3a8e4d2200"/>
      <file-hash path="pos121.bin" sha256="278f42b81b095e3204218bfaf5628a8ddc02c67df9eaab1396f106af04be180f"/>
      <file-hash path="pos122.bin" sha256="30fa9d1ee5dc3be5bd9cd7a9df35d96d7dfee726587be14843489d641a258316"/>
      <file-hash path="pos123.bin" sha256="15e59d2959f8f4b111bef848e325ac7ae4a64c8b6102e205dab8a879ac93deb6"/>
      <file-hash path="pos124.bin" sha256="e51c2b492bdd30ee4c03ccf0255ec54d4436da26b04a7916dbc821c1531ba708"/>
      <file-hash path="pos125.bin" sha256="46620a4dc858de6dd269641ae9a219e87e51d731f53f4165837dc61fd12a1d72"/>
      <file-hash path="pos126.bin" sha256="902fc301acbfe6249212c5a00cd20d91f16fc0e2af0c481bdc81446855451f87"/>
      <file-hash path="pos127.bin" sha256="117bb65880af052f27dcd2c3625a1d4447091906e1d97654c131f6fb202b0a8b"/>
      <file-hash path="pos128.bin" sha256="1f73ae9bafc1c5842816c3804a9fbc86f7dbd40441f44f418dc165e70dfc949c"/>
    </raw-files>
    <device id="bdus_v" type="FOG rate-sensor unit" model="BDUS-V" serial="0001" description="Four FOGs at alpha_Z = 54.7356 deg, alpha_X = 0, 90, 180, 270 deg."/>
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
      <plan-position index="25" name="D001" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="26" name="D002" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="27" name="D003" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="28" name="D004" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="29" name="D005" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="30" name="D006" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="31" name="D007" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="32" name="D008" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="33" name="D009" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="34" name="D010" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="35" name="D011" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="36" name="D012" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="37" name="D013" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="38" name="D014" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="39" name="D015" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="40" name="D016" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="41" name="D017" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="42" name="D018" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="43" name="D019" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="44" name="D020" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="45" name="D021" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="46" name="D022" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="47" name="D023" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="48" name="D024" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="49" name="D025" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="50" name="D026" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="51" name="D027" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="52" name="D028" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="53" name="D029" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="54" name="D030" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="55" name="D031" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="56" name="D032" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="57" name="D033" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="58" name="D034" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="59" name="D035" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="60" name="D036" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="61" name="D037" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="62" name="D038" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="63" name="D039" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="64" name="D040" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="65" name="D041" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="66" name="D042" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="67" name="D043" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="68" name="D044" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="69" name="D045" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="70" name="D046" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="71" name="D047" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="72" name="D048" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="73" name="D049" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="74" name="D050" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="75" name="D051" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="76" name="D052" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="77" name="D053" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="78" name="D054" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="79" name="D055" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="80" name="D056" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="81" name="D057" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="82" name="D058" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="83" name="D059" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="84" name="D060" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="85" name="D061" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="86" name="D062" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="87" name="D063" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="88" name="D064" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="89" name="D065" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="90" name="D066" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="91" name="D067" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="92" name="D068" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="93" name="D069" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="94" name="D070" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="95" name="D071" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="96" name="D072" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="97" name="D073" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="98" name="D074" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="99" name="D075" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="100" name="D076" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="101" name="D077" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="102" name="D078" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="103" name="D079" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="104" name="D080" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="105" name="D081" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="106" name="D082" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="107" name="D083" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="108" name="D084" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="109" name="D085" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="110" name="D086" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="111" name="D087" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="112" name="D088" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="113" name="D089" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="114" name="D090" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="115" name="D091" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="116" name="D092" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="117" name="D093" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="118" name="D094" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="119" name="D095" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="120" name="D096" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="121" name="D097" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="122" name="D098" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-0.3490658503988659" total-angle="0.0" duration="18.0" settle-time="5.0"/>
      <plan-position index="123" name="D099" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="124" name="D100" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-1.0471975511965976" total-angle="0.0" duration="6.0" settle-time="5.0"/>
      <plan-position index="125" name="D101" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="126" name="D102" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-2.0943951023931953" total-angle="0.0" duration="3.0" settle-time="5.0"/>
      <plan-position index="127" name="D103" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
      <plan-position index="128" name="D104" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-3.490658503988659" total-angle="0.0" duration="1.8" settle-time="5.0"/>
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
    <logged-temperature minimum="298.15" mean="298.15" maximum="298.15" samples="49440"/>
  </header>
  <quality>
    <position-quality position="S01" source="pos001.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S02" source="pos002.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S03" source="pos003.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S04" source="pos004.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S05" source="pos005.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S06" source="pos006.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S07" source="pos007.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S08" source="pos008.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S09" source="pos009.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S10" source="pos010.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S11" source="pos011.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S12" source="pos012.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S13" source="pos013.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S14" source="pos014.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S15" source="pos015.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S16" source="pos016.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S17" source="pos017.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S18" source="pos018.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S19" source="pos019.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S20" source="pos020.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S21" source="pos021.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S22" source="pos022.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S23" source="pos023.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="S24" source="pos024.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500" expected="500" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D001" source="pos025.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D002" source="pos026.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D003" source="pos027.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D004" source="pos028.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D005" source="pos029.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D006" source="pos030.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D007" source="pos031.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D008" source="pos032.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D009" source="pos033.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D010" source="pos034.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D011" source="pos035.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D012" source="pos036.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D013" source="pos037.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D014" source="pos038.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D015" source="pos039.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D016" source="pos040.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D017" source="pos041.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D018" source="pos042.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D019" source="pos043.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D020" source="pos044.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D021" source="pos045.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D022" source="pos046.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D023" source="pos047.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D024" source="pos048.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D025" source="pos049.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D026" source="pos050.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D027" source="pos051.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D028" source="pos052.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D029" source="pos053.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D030" source="pos054.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D031" source="pos055.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D032" source="pos056.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D033" source="pos057.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D034" source="pos058.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D035" source="pos059.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D036" source="pos060.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D037" source="pos061.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D038" source="pos062.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D039" source="pos063.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D040" source="pos064.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D041" source="pos065.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D042" source="pos066.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D043" source="pos067.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D044" source="pos068.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D045" source="pos069.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D046" source="pos070.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D047" source="pos071.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D048" source="pos072.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D049" source="pos073.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D050" source="pos074.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D051" source="pos075.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D052" source="pos076.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D053" source="pos077.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D054" source="pos078.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D055" source="pos079.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D056" source="pos080.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D057" source="pos081.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D058" source="pos082.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D059" source="pos083.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D060" source="pos084.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D061" source="pos085.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D062" source="pos086.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D063" source="pos087.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D064" source="pos088.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D065" source="pos089.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D066" source="pos090.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D067" source="pos091.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D068" source="pos092.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D069" source="pos093.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D070" source="pos094.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D071" source="pos095.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D072" source="pos096.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D073" source="pos097.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D074" source="pos098.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D075" source="pos099.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D076" source="pos100.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D077" source="pos101.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D078" source="pos102.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D079" source="pos103.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D080" source="pos104.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D081" source="pos105.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D082" source="pos106.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D083" source="pos107.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D084" source="pos108.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D085" source="pos109.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D086" source="pos110.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D087" source="pos111.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D088" source="pos112.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D089" source="pos113.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D090" source="pos114.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D091" source="pos115.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D092" source="pos116.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D093" source="pos117.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D094" source="pos118.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D095" source="pos119.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D096" source="pos120.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D097" source="pos121.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D098" source="pos122.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900" expected="900" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D099" source="pos123.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D100" source="pos124.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300" expected="300" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D101" source="pos125.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D102" source="pos126.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150" expected="150" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D103" source="pos127.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
    <position-quality position="D104" source="pos128.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90" expected="90" duplicates="0" backwards="0" saturated="0"/>
  </quality>
  <fits>
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.034188230334937" noise-sigma="3.539110142564428" condition-number="13.98211748111905" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.2180032544837293e-108" adequacy-chi2="21.95330464078645" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>-0.22319730950260475 -0.004415778805996514 0.0049240186720812505 -0.0015943398952755602 288689.5621981204 -408210.1300313991 41.958053888014646 2.8747518355133095 -8.130941887373657 -0.035280467834026566 5.721581215284881 0.014992112470515165 0.016744123435438553 2.5344434671555507 -10.583154293623101 -0.503614677584587 13.845351066842639 0.5621554146085452 0.1982158395479265 -6.498352703788114 0.005656218047886231 -0.48896981805593276 0.055240222120472575</coefficients>
      <covariance>
        <row>0.058075108170696235 0.0007315293337665494 -0.00012702840461035843 0.0023840674416265384 0.0001291617364473129 0.00035301149534736336 5.4220337816223114e-05 -0.016860117845070167 -0.008553598418741433 0.018193684074417894 -0.018942157651436455 0.0013113593374965392 -0.022935562699486375 -2.0201160966093612e-05 6.469387307409479e-05 6.0892899926208774e-05 3.815266304612539e-05 -7.477004703047586e-05 -2.7056777805271592e-05 -2.160738033854728e-05 3.010999379353994e-06 5.769871648770864e-05 -5.171399042413944e-06</row>
        <row>0.0007315293337665494 0.0012018475120880144 0.00010335956506857579 -0.00019923602895610725 5.202500074130223e-05 -1.8472640798745973e-05 3.5910042094498375e-06 -0.0017957730799965958 -0.00032774397519913935 0.004209253358559294 0.001095525057685822 -0.003547137915310107 0.0002858544946753309 -2.109875874917528e-06 6.663243765261644e-06 5.584777454549817e-06 2.9308015533499893e-06 -7.377782826662568e-06 -2.5411959215771935e-06 -2.335707134251203e-06 1.098135488276275e-06 5.088243606187476e-06 -3.104005399675914e-07</row>
        <row>-0.00012702840461035843 0.00010335956506857579 0.002145873674571986 1.3893501406604024e-05 -9.634912528942358e-06 6.897903893307549e-05 5.392695241293796e-06 2.159337392386455e-05 0.008798889100563295 -0.0005955882028362903 0.00045461642690227094 0.0033771236151251024 0.0010423042586051518 -1.8286017303456058e-06 5.355872773422726e-06 5.935416833348306e-06 3.5961027899962336e-06 -6.9270003772752585e-06 -2.7196149305842604e-06 -2.722030776139007e-06 -1.7352286128801938e-07 5.044825778081375e-06 -5.104744824181416e-07</row>
        <row>0.0023840674416265384 -0.00019923602895610725 1.3893501406604024e-05 0.0031382376390077307 5.986386611930682e-06 7.694022206773924e-06 8.829594973407803e-06 -0.0007029267848936104 -0.0013569802460731682 0.010902294111567179 -0.0005052157479738858 0.005627296833878434 0.00026262788250957966 -5.37252909310635e-07 2.0701708363510263e-06 2.4836851535878153e-06 1.743763645321479e-06 -3.425631050662571e-06 -1.6688852250612628e-06 -8.06775547174756e-07 -1.4390444796980562e-06 2.828746473739711e-06 -1.0523700319864072e-06</row>
        <row>0.0001291617364473129 5.202500074130223e-05 -9.634912528942358e-06 5.986386611930682e-06 8.772494706519806 -1.66048956068385 0.6121150582435595 1.0127342051549753e-05 -0.0002667947535811711 8.653100876563895e-05 0.00018566224403364918 -0.00015145605871721762 4.811480466917558e-05 -0.4357777554072746 1.0765419847686828 1.0710917613806852 0.5900398181657911 -1.2630252813588918 -0.5303842602749366 -0.40460326484091497 0.08562295081263252 0.9519238145938488 -0.05201314211558695</row>
        <row>0.00035301149534736336 -1.8472640798745973e-05 6.897903893307549e-05 7.694022206773924e-06 -1.66048956068385 14.78138458207768 1.1033354354138354 -0.00022364847164207363 0.0003813795375659996 0.00011586243193993927 -0.0001713850175854179 -0.00018956131898524955 8.466850428204946e-05 -0.40547720112942814 1.1328532705653442 1.2360673249894172 0.8239656483235097 -1.4900871183805775 -0.5024819469099313 -0.6189900354193107 0.04662358278787498 0.9767724263880467 -0.10345732681249058</row>
        <row>5.4220337816223114e-05 3.5910042094498375e-06 5.392695241293796e-06 8.829594973407803e-06 0.6121150582435595 1.1033354354138354 20.031152703336645 -2.055537895970175e-05 -7.070785264445814e-06 0.00039012494352673764 8.752993180140101e-06 -0.0005110908793149891 1.7519427545037686e-05 -0.05689362546388489 0.3070625887157432 0.09581508412911124 0.23859067629811867 -0.3775958013447684 -0.09144361873610277 -0.10371020990353788 -0.22460213780594557 0.2818975941491201 -0.2589047035241678</row>
        <row>-0.016860117845070167 -0.0017957730799965958 2.159337392386455e-05 -0.0007029267848936104 1.0127342051549753e-05 -0.00022364847164207363 -2.055537895970175e-05 0.08469878175041384 0.02303041837214029 -0.05050149253480722 -0.013288708137325913 0.02317609647209558 -0.00961106836353035 1.010443509620392e-05 -3.5661673348846444e-05 -2.1344842059248546e-05 -1.2057881182308212e-05 3.35805924590645e-05 8.061165891003242e-06 1.1152006514302204e-05 -7.063709133500253e-06 -1.893536777650203e-05 1.9633525823466023e-06</row>
        <row>-0.008553598418741433 -0.00032774397519913935 0.008798889100563295 -0.0013569802460731682 -0.0002667947535811711 0.0003813795375659996 -7.070785264445814e-06 0.02303041837214029 0.7963809924650437 0.20833220079915618 0.0348779674252553 -0.19886363181906896 -0.05607291214981332 -5.897030105238065e-07 -7.484334608961023e-06 1.6324917574667382e-05 -3.479366798084955e-05 -2.0983546878113994e-05 -1.868156278513975e-05 -1.7479090818311227e-07 5.134963368273119e-06 1.3876216784000621e-05 6.159560632543909e-07</row>
        <row>0.018193684074417894 0.004209253358559294 -0.0005955882028362903 0.010902294111567179 8.653100876563895e-05 0.00011586243193993927 0.00039012494352673764 -0.05050149253480722 0.20833220079915618 1.1961479649134223 0.005853619101848527 -0.11174161952289632 -0.2091633150468351 -1.004777587171783e-05 3.3907992180518096e-05 5.601308912305408e-05 8.258116264700307e-06 -0.00011843938307353154 -3.587369233144444e-05 -1.1490312101205596e-05 1.8360108196793016e-06 5.87298362530895e-05 -4.0405978247547195e-06</row>
        <row>-0.018942157651436455 0.001095525057685822 0.00045461642690227094 -0.0005052157479738858 0.00018566224403364918 -0.0001713850175854179 8.752993180140101e-06 -0.013288708137325913 0.0348779674252553 0.005853619101848527 0.1926999055569951 -0.03242135011087762 -0.03677280245023601 -3.340974468304162e-06 1.1830378974068415e-05 4.315114317766165e-06 5.0038146336251835e-06 -8.400208789840915e-06 1.0815831714760007e-06 -1.54949542116692e-05 3.785564217764474e-06 3.1259657975295274e-06 -7.754366573538652e-07</row>
        <row>0.0013113593374965392 -0.003547137915310107 0.0033771236151251024 0.005627296833878434 -0.00015145605871721762 -0.00018956131898524955 -0.0005110908793149891 0.02317609647209558 -0.19886363181906896 -0.11174161952289632 -0.03242135011087762 1.1602593832768198 -0.010288496181404084 1.606397015849769e-05 -5.180619305672709e-05 -0.00011249997360434251 -2.266851068374186e-05 0.00011478357249317287 7.813149580958126e-05 1.9544586266645515e-05 -5.0352866009934264e-05 -0.0001003727974743857 1.5120174884755747e-06</row>
        <row>-0.022935562699486375 0.0002858544946753309 0.0010423042586051518 0.00026262788250957966 4.811480466917558e-05 8.466850428204946e-05 1.7519427545037686e-05 -0.00961106836353035 -0.05607291214981332 -0.2091633150468351 -0.03677280245023601 -0.010288496181404084 0.31542068765989034 -5.65500473897078e-06 1.8758434408397013e-05 9.843442116424551e-06 1.3838508634006251e-05 -2.7669273651894916e-06 3.1284014766898116e-07 -5.146066702838481e-06 2.8434766066304517e-07 -6.494398488614539e-06 -1.7824938279221811e-06</row>
        <row>-2.0201160966093612e-05 -2.109875874917528e-06 -1.8286017303456058e-06 -5.37252909310635e-07 -0.4357777554072746 -0.40547720112942814 -0.05689362546388489 1.010443509620392e-05 -5.897030105238065e-07 -1.004777587171783e-05 -3.340974468304162e-06 1.606397015849769e-05 -5.65500473897078e-06 0.04801303654975106 -0.10184224934274975 -0.11411405239696665 -0.06168607588737713 0.12578678191381806 0.056946836140687 0.03819358156824898 -0.0017950791626858964 -0.09640507384687823 0.004830962162492861</row>
        <row>6.469387307409479e-05 6.663243765261644e-06 5.355872773422726e-06 2.0701708363510263e-06 1.0765419847686828 1.1328532705653442 0.3070625887157432 -3.5661673348846444e-05 -7.484334608961023e-06 3.3907992180518096e-05 1.1830378974068415e-05 -5.180619305672709e-05 1.8758434408397013e-05 -0.10184224934274975 0.6216130462888795 0.7479447598838483 0.30597089364260976 -0.7383359264708855 -0.5508132540360812 -0.13143149127656317 -0.06782943680533676 0.42456315559323166 -0.029093965590975338</row>
        <row>6.0892899926208774e-05 5.584777454549817e-06 5.935416833348306e-06 2.4836851535878153e-06 1.0710917613806852 1.2360673249894172 0.09581508412911124 -2.1344842059248546e-05 1.6324917574667382e-05 5.601308912305408e-05 4.315114317766165e-06 -0.00011249997360434251 9.843442116424551e-06 -0.11411405239696665 0.7479447598838483 6.723331478903914 0.777207860146573 -4.610413218979275 -5.68401593994156 -0.14296245712904465 -2.520603620709273 3.4767998656885717 -0.08600455658208751</row>
        <row>3.815266304612539e-05 2.9308015533499893e-06 3.5961027899962336e-06 1.743763645321479e-06 0.5900398181657911 0.8239656483235097 0.23859067629811867 -1.2057881182308212e-05 -3.479366798084955e-05 8.258116264700307e-06 5.0038146336251835e-06 -2.266851068374186e-05 1.3838508634006251e-05 -0.06168607588737713 0.30597089364260976 0.777207860146573 0.40562698979851985 -0.5825094701673679 -0.6314383099041961 -0.07807355559423373 -0.24072709066153822 0.44391264987281 -0.023094482257041492</row>
        <row>-7.477004703047586e-05 -7.377782826662567e-06 -6.9270003772752585e-06 -3.425631050662571e-06 -1.2630252813588918 -1.4900871183805775 -0.3775958013447684 3.35805924590645e-05 -2.0983546878113994e-05 -0.00011843938307353154 -8.400208789840915e-06 0.00011478357249317287 -2.7669273651894916e-06 0.12578678191381806 -0.7383359264708855 -4.610413218979275 -0.5825094701673679 3.9597451411798805 3.9675589707066226 0.16692521315132472 1.6308600591644795 -2.5873570455300414 0.0755621366919336</row>
        <row>-2.7056777805271592e-05 -2.5411959215771935e-06 -2.7196149305842604e-06 -1.6688852250612628e-06 -0.5303842602749366 -0.5024819469099313 -0.09144361873610277 8.061165891003242e-06 -1.868156278513975e-05 -3.587369233144444e-05 1.0815831714760007e-06 7.813149580958126e-05 3.1284014766898116e-07 0.056946836140687 -0.5508132540360812 -5.68401593994156 -0.6314383099041961 3.9675589707066226 5.200950399104238 0.07346834958428318 2.1673301810305574 -2.88619487653101 0.048079156252274054</row>
        <row>-2.160738033854728e-05 -2.335707134251203e-06 -2.722030776139007e-06 -8.06775547174756e-07 -0.40460326484091497 -0.6189900354193107 -0.10371020990353788 1.1152006514302204e-05 -1.7479090818311227e-07 -1.1490312101205596e-05 -1.54949542116692e-05 1.9544586266645515e-05 -5.146066702838481e-06 0.03819358156824898 -0.13143149127656317 -0.14296245712904465 -0.07807355559423373 0.16692521315132472 0.07346834958428318 0.08630574088712718 -0.004452247596902207 -0.1167385206179274 0.009732371970020246</row>
        <row>3.010999379353994e-06 1.098135488276275e-06 -1.7352286128801938e-07 -1.4390444796980562e-06 0.08562295081263252 0.04662358278787498 -0.22460213780594557 -7.063709133500253e-06 5.134963368273119e-06 1.8360108196793016e-06 3.785564217764474e-06 -5.0352866009934264e-05 2.8434766066304517e-07 -0.0017950791626858964 -0.06782943680533676 -2.520603620709273 -0.24072709066153822 1.6308600591644795 2.1673301810305574 -0.004452247596902207 1.4117022616834431 -1.3773872245241017 0.024282091486862934</row>
        <row>5.769871648770864e-05 5.088243606187476e-06 5.044825778081375e-06 2.828746473739711e-06 0.9519238145938488 0.9767724263880467 0.2818975941491201 -1.893536777650203e-05 1.3876216784000621e-05 5.87298362530895e-05 3.1259657975295274e-06 -0.0001003727974743857 -6.494398488614539e-06 -0.09640507384687823 0.42456315559323166 3.4767998656885717 0.44391264987281 -2.5873570455300414 -2.88619487653101 -0.1167385206179274 -1.3773872245241017 2.2659752803107143 -0.06669779454410533</row>
        <row>-5.171399042413944e-06 -3.104005399675914e-07 -5.104744824181416e-07 -1.0523700319864072e-06 -0.05201314211558695 -0.10345732681249058 -0.2589047035241678 1.9633525823466023e-06 6.159560632543909e-07 -4.0405978247547195e-06 -7.754366573538652e-07 1.5120174884755747e-06 -1.7824938279221811e-06 0.004830962162492861 -0.029093965590975338 -0.08600455658208751 -0.023094482257041492 0.0755621366919336 0.048079156252274054 0.009732371970020246 0.024282091486862934 -0.06669779454410533 0.06743563382730693</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="29.982641943899" rms-held-out="31.88790409210753" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="27.954754649373214" rms-held-out="35.112975652557566" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.033249748102505" rms-held-out="4.399337687743817" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.30591715999889857" rms="3.40274673003763" flagged="false"/>
        <position-residual position="S02" samples="500" mean="0.20424793724509016" rms="3.681404788918068" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.041360596943476935" rms="3.5881843178660033" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.31502980048276896" rms="3.7051720304450417" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.23352256176740482" rms="3.582920147987444" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.3553647381378937" rms="3.5465741352905327" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.013034000938940693" rms="3.546611606192666" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.3581466818246597" rms="3.542127756829504" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.02738382946261453" rms="3.5007493303742887" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.4698306078380945" rms="3.3912004954088912" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.02372083302965855" rms="3.5672716013670196" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.507274045031533" rms="3.2975553000310183" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.20188455900248314" rms="3.7198523324405808" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.2542251852802693" rms="3.8240405914203874" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.09177835698137926" rms="3.491349777207979" flagged="false"/>
        <position-residual position="S16" samples="500" mean="0.15366862232536604" rms="3.436067235297845" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.16118731856295554" rms="3.4842332516158425" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.05037215980680898" rms="3.7181314331910853" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.037149725050030113" rms="3.52428206902786" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.1904097437325838" rms="3.609786679363243" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.2815443344270072" rms="3.447264308440527" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.13123324065196584" rms="3.493470790410593" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.07920729046494301" rms="3.609212905172374" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.1000151440430308" rms="3.4597021590070356" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.43407798947009724" rms="3.486982511200845" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.0950270784232998" rms="3.6542262144134465" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.667826151009649" rms="3.8765067052173983" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.758589935139753" rms="3.9493856916059746" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.3089373690309003" rms="4.077259207693736" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.084492415888235" rms="4.0705222304416395" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.2733886280329898" rms="3.9088118685831765" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.2837604657979682" rms="3.83749895513718" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.68404050458048" rms="3.7383770161804635" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.6088818139978684" rms="3.6289564253501365" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.990527075889986" rms="4.072476662741396" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.5606740955263376" rms="3.9271815946023496" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.8974730814807117" rms="4.140483455046863" flagged="false"/>
        <position-residual position="D014" samples="150" mean="2.4988602072698995" rms="4.545704716331207" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.4725158083019778" rms="3.918643735589758" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.7909052235772833" rms="3.534160778928591" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.381789994018618" rms="3.6240215952293693" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.13021262554684654" rms="3.56267462959249" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-1.080943638982717" rms="3.5731033920978814" flagged="false"/>
        <position-residual position="D020" samples="300" mean="0.7415845908690244" rms="3.5139309346821497" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-3.2377622491912916" rms="4.868231298032643" flagged="false"/>
        <position-residual position="D022" samples="150" mean="3.5029733668779954" rms="4.99159314856051" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.882739089196548" rms="11.477217684064358" flagged="false"/>
        <position-residual position="D024" samples="90" mean="10.992363436846063" rms="11.5253517911701" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.7599449794506654" rms="4.055766190964134" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.6701266464660875" rms="3.8479817305369663" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-5.139604966447223" rms="6.1020798733417045" flagged="false"/>
        <position-residual position="D028" samples="300" mean="4.857422873436008" rms="6.045907791588432" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-8.054059820249677" rms="8.797227716978144" flagged="false"/>
        <position-residual position="D030" samples="150" mean="8.804316703346558" rms="9.520821300153335" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.15159100620076" rms="9.951976159651563" flagged="false"/>
        <position-residual position="D032" samples="90" mean="8.316271144663915" rms="8.973459431838306" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.8821632875332117" rms="3.5835590899826677" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.9981180004943493" rms="3.6775366482061878" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.7318310122876213" rms="4.50645451524615" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.4751227191823872" rms="4.551679100097877" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.992714169859326" rms="6.234291129838504" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.249101564613312" rms="6.404933585235978" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.743214115227602" rms="10.450832498391547" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.156075239228471" rms="10.715843097657572" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.059968403138475" rms="3.613823634967867" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.28975312742228" rms="3.781509837090413" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.6351692499305557" rms="5.064154615101058" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.401218807697717" rms="4.981819161009468" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.6877955698085145" rms="7.585967580835364" flagged="false"/>
        <position-residual position="D046" samples="150" mean="6.690405607248735" rms="7.599888520088012" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.62956061861567" rms="10.32668673221539" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.971178212811424" rms="9.731879087210455" flagged="false"/>
        <position-residual position="D049" samples="900" mean="-0.6792758539922943" rms="3.592457065238892" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.96168571151793" rms="3.721687213369619" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7604374844231643" rms="3.973362433771783" flagged="false"/>
        <position-residual position="D052" samples="300" mean="2.012616124775377" rms="4.152217634879682" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-2.7095912142831367" rms="4.572001648173987" flagged="false"/>
        <position-residual position="D054" samples="150" mean="2.6443228305724915" rms="4.726294008679824" flagged="false"/>
        <position-residual position="D055" samples="90" mean="1.5559270674712025" rms="3.8193788147815795" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.7274896323215216" rms="3.513431375683512" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.06098984499112703" rms="3.502300967257229" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.10615251216222532" rms="3.6714404427034815" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.6438182933488861" rms="3.5746756254302348" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.5818270311574452" rms="3.773518843901143" flagged="false"/>
        <position-residual position="D061" samples="150" mean="0.7381581491790712" rms="3.471468528232139" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.5107723757391796" rms="3.4104982878306687" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.5451170261949301" rms="4.044630519225799" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.016400902066379786" rms="3.5505876551043043" flagged="false"/>
        <position-residual position="D065" samples="900" mean="0.08908548780891579" rms="3.5023834767368833" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.4862431506480789" rms="3.705739077909214" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.4235893851146102" rms="3.580236255657441" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5300192696740851" rms="3.623331629015143" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.6722015669220127" rms="3.773453347726605" flagged="false"/>
        <position-residual position="D070" samples="150" mean="0.3244314906769432" rms="3.7065745213930854" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.40707240265328437" rms="3.63523426005081" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.041588065098039806" rms="3.2660744315020844" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.44400829561345745" rms="3.6219538101891273" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6493454810406547" rms="3.6117411281769236" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.153494207188487" rms="3.5700634396697533" flagged="false"/>
        <position-residual position="D076" samples="300" mean="0.7970560166286305" rms="3.5751736298177548" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-1.0127902838867158" rms="3.393382071991376" flagged="false"/>
        <position-residual position="D078" samples="150" mean="1.1749435322126374" rms="3.8093851397604337" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.9021227977937087" rms="3.6258880640066855" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.07195033587049693" rms="3.014443225992133" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.753455643698544" rms="3.737016549773973" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.4863856795054744" rms="3.616111829597063" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.9484933764033485" rms="3.7289205906456266" flagged="false"/>
        <position-residual position="D084" samples="300" mean="1.634684522956377" rms="4.140832663924926" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-1.4787862144003157" rms="3.9459519199767747" flagged="false"/>
        <position-residual position="D086" samples="150" mean="1.1922336092684418" rms="3.2992055414216916" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.030754781706491485" rms="3.227196056995883" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-1.1756629445881117" rms="3.4067771179944124" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.45970666996436194" rms="3.5957703965540975" flagged="false"/>
        <position-residual position="D090" samples="900" mean="-0.3717187756265048" rms="3.570089609117728" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-0.5774261280312203" rms="3.5056210907244245" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.48531247687060386" rms="3.5317943279948105" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.5106138053815812" rms="3.8287404030831076" flagged="false"/>
        <position-residual position="D094" samples="150" mean="1.327427459997125" rms="3.835273027330964" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.4125095480121672" rms="3.5569902062354966" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.3456459818407893" rms="3.232252033145194" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6169369074486895" rms="3.5701534713270355" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.8985543352864624" rms="3.5943478329300635" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-1.9872073830920272" rms="4.080432025255855" flagged="false"/>
        <position-residual position="D100" samples="300" mean="1.9124000003066612" rms="4.236407876032387" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-2.2367623628524598" rms="4.685034765734065" flagged="false"/>
        <position-residual position="D102" samples="150" mean="2.2069379105523694" rms="4.54092925850237" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.8278562338091433" rms="3.6221034170317052" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-1.1379680591635406" rms="3.9333091940376663" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="4.464149980088962e-07" sigma="4.819975545359108e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000913048805656e-06" sigma="1.5150532766591553e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-6.744706704551671e-05" sigma="6.069953125213256e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="8.391993904051049e-05" sigma="8.951664344232153e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="1.314039112317784e-08" sigma="8.32804439797308e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.1763347216328894e-09" sigma="1.0061788498398226e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.3333453527313955e-09" sigma="9.42688338498855e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="0.00010278542998687357" sigma="1.096406619409864e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552489934778394" sigma="6.069908643036418e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.1022848579050315" noise-sigma="3.5677372612058558" condition-number="13.98211748111905" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="2.1956307129929953e-110" adequacy-chi2="22.593079180372186" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>0.23599944206037282 0.0019625426339804986 -0.0038805767154089076 0.013501363141419481 288652.61495744454 -47.594279076437395 408290.8445445646 -2.3844745168743025 0.006359533809424161 -6.7328171785851945 0.029378167662842018 0.014641274410531481 -4.822542964107757 2.2803223289705348 0.10027104035044063 7.680213023771716 -0.9844986013078799 1.1496650863700455 12.338335406626483 0.09753745485171024 0.39111754131132603 -1.047215384177582 5.585875347395441</coefficients>
      <covariance>
        <row>0.07342330380260918 0.0045576912165902405 0.0010627641062486187 0.0019217492312739047 -0.00019267561756581146 0.00014173888367106384 -0.00013457380512808977 -0.018980561250654813 0.005453764689740472 0.026196874214931262 -0.01879074120915843 -0.0023066745601701185 -0.021972972319968063 -4.2903952131931355e-05 -1.3740002195279798e-05 9.732123546147126e-05 0.00013771435266348703 -0.00015762727672578522 -6.56621936936951e-05 -1.3432657211757381e-05 -4.965806819232185e-05 0.0001440928841386864 7.13179935333782e-07</row>
        <row>0.0045576912165902405 0.0027219307895493114 -5.985544818443355e-06 -0.00026589644786360894 1.2447110568831305e-05 1.4545833541511459e-05 2.3185465160863874e-05 0.001384121028935666 0.0013463539786731187 0.00486107289515087 0.0020786412684292753 -0.0037837764092037013 -0.0011633227835442408 -5.662185483177565e-06 -1.5489393383053902e-06 1.1365528785536908e-05 1.4578041512683675e-05 -1.718031448721307e-05 -8.518013480991665e-06 -1.3642208915896796e-06 -5.977655431745042e-06 1.645284849022845e-05 -1.2730612477407079e-08</row>
        <row>0.0010627641062486187 -5.985544818443355e-06 0.002674142217076167 3.137484259911343e-08 -1.1915527970745763e-06 1.1655474849701666e-05 4.268915696247775e-06 -0.00026381041587412833 0.008373126160176955 -0.0013463715291737936 0.00039987508011780085 0.00354201704665254 0.00033819326581567414 -1.287704272800008e-06 -1.3199608212982241e-06 3.715902292727346e-06 4.323785556930983e-06 -6.039060332010101e-06 -2.398919028963941e-06 -1.2225752519291982e-06 -1.640002661836192e-06 4.005312923364807e-06 -1.2444351968059894e-07</row>
        <row>0.0019217492312739047 -0.00026589644786360894 3.1374842599113376e-08 0.00230180520124556 2.7847323623511652e-05 8.79688528240108e-06 5.726098626901409e-05 -0.001110434962118052 -0.0016931649728072476 0.008718826689381322 -5.734731563727432e-05 0.004111563619575282 -0.0003780133953534602 -2.45219143385371e-06 -6.771040143729142e-07 4.7220678742370636e-06 8.186105740011732e-06 -1.001178700865658e-05 -4.255437592521718e-06 -8.098636854064436e-07 -3.657370489532185e-06 8.357543970258902e-06 -8.909805868432312e-07</row>
        <row>-0.00019267561756581146 1.2447110568831305e-05 -1.1915527970745763e-06 2.7847323623511652e-05 6.301995915628797 -0.8465373356129563 5.442603818663933 -5.892889967587256e-05 -7.343372555872694e-06 -0.0001577319407432382 -7.152217004115986e-06 3.798762065897353e-05 -0.00017277904544239133 0.06618642871017015 0.08017975658082817 -0.42346689549252947 -0.9008069103049045 0.8355881094613058 0.1530763685785268 0.08181864343026139 0.31529779341744485 -0.7547343785956994 0.05212955591082846</row>
        <row>0.00014173888367106384 1.4545833541511459e-05 1.1655474849701666e-05 8.79688528240108e-06 -0.8465373356129563 20.433539962004478 0.051859881372597186 1.2959471278120216e-05 -0.0002574960523023804 -8.702970086172827e-06 -4.2998369325106485e-07 -0.00045177309664262764 2.632951040814067e-05 -0.33452438780218097 -0.26868316474894577 0.7423056051336083 1.0848230699393067 -1.2209606941620437 -0.4945631232849274 -0.29185159838854824 -0.39869472807426415 0.9446493367979799 -0.004272045494099659</row>
        <row>-0.00013457380512808977 2.3185465160863874e-05 4.268915696247775e-06 5.726098626901409e-05 5.442603818663933 0.051859881372597186 10.08759582013247 -8.89152069472881e-05 -2.6381657326479385e-06 -0.0002245897298897639 -1.9166905559513107e-05 2.0264956324157462e-05 -0.00020242025799150663 0.01904286652481852 -0.004666927794623713 -0.14036258999419088 0.13201928398781468 -0.08783769124888417 0.03639654928354169 -0.004054722085359107 -0.20908881832099482 0.08341049370929288 -0.1779883194528445</row>
        <row>-0.018980561250654813 0.001384121028935666 -0.00026381041587412833 -0.001110434962118052 -5.892889967587256e-05 1.2959471278120216e-05 -8.89152069472881e-05 0.2580101721218869 -0.05073298294004106 -0.17866373659877904 -0.0750377625508585 0.10295003446115843 -0.011237872422667921 -1.5014009566495061e-05 1.8798919139980847e-06 -1.9674562275916656e-06 1.1143431479219138e-05 -1.3800104146452904e-05 6.033757935570224e-06 -1.2327143360256841e-06 2.6229631512753827e-06 4.207825018841858e-06 8.67303391785413e-07</row>
        <row>0.005453764689740472 0.0013463539786731187 0.008373126160176955 -0.0016931649728072476 -7.343372555872694e-06 -0.0002574960523023804 -2.6381657326479385e-06 -0.05073298294004106 0.6705625738004448 0.1541859154838909 0.002381563026001693 -0.24325442827928676 -0.024653544691623005 -9.849634942763704e-07 -4.542994749323065e-05 1.530300044145201e-05 1.0711294041213878e-05 -4.8544334731779e-05 -2.785768705366082e-05 -3.545986375008398e-06 -5.576356524872533e-06 3.059044202709016e-05 1.962314020674287e-06</row>
        <row>0.026196874214931262 0.00486107289515087 -0.0013463715291737936 0.008718826689381322 -0.0001577319407432382 -8.702970086172827e-06 -0.0002245897298897639 -0.17866373659877904 0.1541859154838909 1.1087612306172352 0.023067681413071597 -0.21364735790549705 -0.15489611353099408 6.423016640252195e-06 -1.0277437610111563e-05 -2.3340984571375414e-05 -3.6589484502401017e-06 -1.9797369067765224e-05 -8.132088634332511e-05 9.373762205735517e-07 -1.6078528991422343e-05 3.7209517904322485e-05 3.998708644906484e-06</row>
        <row>-0.01879074120915843 0.0020786412684292753 0.00039987508011780085 -5.734731563727432e-05 -7.152217004115986e-06 -4.299836932510648e-07 -1.9166905559513107e-05 -0.0750377625508585 0.002381563026001693 0.023067681413071597 0.27015536202925955 -0.06907152693718671 -0.02926501167627084 2.015200108081092e-06 9.63909338457875e-08 -2.9773665452576057e-06 -1.5377438867437693e-05 1.1001944316129766e-05 5.14952397595806e-06 1.1183667104938137e-07 -1.187395610434306e-05 -3.755372800269038e-06 1.189899100866251e-06</row>
        <row>-0.0023066745601701185 -0.0037837764092037013 0.00354201704665254 0.004111563619575282 3.798762065897353e-05 -0.00045177309664262764 2.0264956324157462e-05 0.10295003446115843 -0.24325442827928676 -0.21364735790549705 -0.06907152693718671 1.1510006046443682 -0.007973755438162707 1.2237671928012913e-05 1.6944967486463704e-05 -7.343644931253623e-05 -4.575660521632387e-05 3.833071475946647e-05 8.234636262072502e-05 2.8620556346101037e-06 2.463504848831774e-05 -0.00015215359690350146 3.203948168309256e-07</row>
        <row>-0.021972972319968063 -0.0011633227835442408 0.00033819326581567414 -0.0003780133953534602 -0.00017277904544239133 2.632951040814067e-05 -0.00020242025799150663 -0.011237872422667921 -0.024653544691623005 -0.15489611353099408 -0.02926501167627084 -0.007973755438162707 0.22412552875616426 -7.430202699304538e-06 -7.475173535184979e-07 2.0282986563811924e-05 2.8009441980599295e-05 -2.0577959820479806e-05 -1.2397130628881667e-05 -2.582098647505016e-06 -1.0253298732027433e-05 2.1348952435536783e-05 -1.2446630998546814e-05</row>
        <row>-4.2903952131931355e-05 -5.662185483177565e-06 -1.287704272800008e-06 -2.45219143385371e-06 0.06618642871017015 -0.33452438780218097 0.01904286652481852 -1.5014009566495061e-05 -9.849634942763704e-07 6.423016640252195e-06 2.015200108081092e-06 1.2237671928012913e-05 -7.430202699304538e-06 0.1594164292992046 0.031559952446067276 -0.30333593547915294 -0.35322335091741935 0.4187356598502007 0.20854776523805574 0.03144096595341426 0.15558589136132517 -0.38721558663049355 -0.0021431851839559804</row>
        <row>-1.3740002195279798e-05 -1.5489393383053902e-06 -1.3199608212982241e-06 -6.771040143729142e-07 0.08017975658082817 -0.26868316474894577 -0.004666927794623713 1.8798919139980847e-06 -4.542994749323065e-05 -1.0277437610111563e-05 9.63909338457875e-08 1.6944967486463704e-05 -7.475173535184979e-07 0.031559952446067276 0.25134824310473214 0.1554410906515842 -0.10244952855460418 -0.11013363751311805 -0.17888042391899905 -0.012005488761259203 0.03761393198002269 -0.04870905547802593 0.0003961106257167212</row>
        <row>9.732123546147126e-05 1.1365528785536908e-05 3.715902292727346e-06 4.7220678742370636e-06 -0.42346689549252947 0.7423056051336083 -0.14036258999419088 -1.9674562275916656e-06 1.530300044145201e-05 -2.3340984571375414e-05 -2.9773665452576057e-06 -7.343644931253623e-05 2.0282986563811924e-05 -0.30333593547915294 0.1554410906515842 5.467801689476234 1.1453189644578847 -3.882991558586323 -4.549351250115146 -0.11022035635550212 -2.20903490954628 3.3296292536589838 -0.036926207559886695</row>
        <row>0.00013771435266348703 1.4578041512683675e-05 4.323785556930983e-06 8.186105740011732e-06 -0.9008069103049045 1.0848230699393067 0.13201928398781468 1.1143431479219138e-05 1.0711294041213878e-05 -3.6589484502401017e-06 -1.5377438867437693e-05 -4.575660521632387e-05 2.8009441980599295e-05 -0.35322335091741935 -0.10244952855460418 1.1453189644578847 1.2882783473478139 -1.4191951828715572 -0.8707911444533257 -0.10270419259662297 -0.6173753570739696 1.3165984683722263 -0.012840265783062115</row>
        <row>-0.00015762727672578522 -1.718031448721307e-05 -6.039060332010101e-06 -1.001178700865658e-05 0.8355881094613058 -1.2209606941620437 -0.08783769124888419 -1.3800104146452904e-05 -4.8544334731779e-05 -1.9797369067765224e-05 1.1001944316129766e-05 3.833071475946647e-05 -2.0577959820479806e-05 0.4187356598502007 -0.11013363751311805 -3.882991558586323 -1.4191951828715572 3.87529960286408 3.245279607438334 0.15549902247254174 1.5788927469335776 -2.979062153395156 0.03439965457569852</row>
        <row>-6.56621936936951e-05 -8.518013480991665e-06 -2.398919028963941e-06 -4.255437592521718e-06 0.1530763685785268 -0.4945631232849274 0.03639654928354168 6.033757935570224e-06 -2.785768705366082e-05 -8.132088634332511e-05 5.14952397595806e-06 8.234636262072502e-05 -1.2397130628881667e-05 0.20854776523805574 -0.17888042391899905 -4.549351250115146 -0.8707911444533257 3.245279607438334 4.079329509902608 0.0865533209103185 1.7879695137443858 -2.715452863920103 0.022366375439513544</row>
        <row>-1.3432657211757381e-05 -1.3642208915896796e-06 -1.2225752519291982e-06 -8.098636854064436e-07 0.08181864343026139 -0.29185159838854824 -0.004054722085359107 -1.2327143360256841e-06 -3.545986375008398e-06 9.373762205735517e-07 1.1183667104938137e-07 2.8620556346101037e-06 -2.582098647505016e-06 0.03144096595341426 -0.012005488761259203 -0.11022035635550212 -0.10270419259662297 0.15549902247254174 0.0865533209103185 0.07013646803224327 0.03760310956536325 -0.12664994478762184 0.00033820196207928494</row>
        <row>-4.965806819232185e-05 -5.977655431745042e-06 -1.640002661836192e-06 -3.657370489532185e-06 0.31529779341744485 -0.39869472807426415 -0.20908881832099482 2.6229631512753827e-06 -5.576356524872533e-06 -1.6078528991422343e-05 -1.187395610434306e-05 2.463504848831774e-05 -1.0253298732027433e-05 0.15558589136132517 0.03761393198002269 -2.20903490954628 -0.6173753570739696 1.5788927469335776 1.7879695137443858 0.03760310956536325 1.2960685823534348 -1.5412310630756498 0.021708674088062044</row>
        <row>0.0001440928841386864 1.645284849022845e-05 4.005312923364807e-06 8.357543970258902e-06 -0.7547343785956994 0.9446493367979799 0.08341049370929288 4.207825018841858e-06 3.059044202709016e-05 3.7209517904322485e-05 -3.755372800269038e-06 -0.00015215359690350146 2.1348952435536783e-05 -0.38721558663049355 -0.04870905547802593 3.3296292536589838 1.3165984683722263 -2.979062153395156 -2.715452863920103 -0.12664994478762184 -1.5412310630756498 2.891107718661973 -0.03402619973096685</row>
        <row>7.13179935333782e-07 -1.2730612477407079e-08 -1.2444351968059894e-07 -8.909805868432312e-07 0.05212955591082846 -0.004272045494099659 -0.1779883194528445 8.67303391785413e-07 1.962314020674287e-06 3.998708644906484e-06 1.189899100866251e-06 3.203948168309256e-07 -1.2446630998546814e-05 -0.0021431851839559804 0.0003961106257167212 -0.036926207559886695 -0.012840265783062115 0.03439965457569852 0.022366375439513544 0.00033820196207928494 0.021708674088062044 -0.03402619973096685 0.04489052031170503</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="26.641258000709072" rms-held-out="28.184178915309584" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="24.80743027069153" rms-held-out="30.55699882335427" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.101330534202639" rms-held-out="4.499289245584813" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.023354782973385113" rms="3.4761054998212813" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.16477113460294035" rms="3.383880838149939" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.33919697017712136" rms="3.860084271693742" flagged="false"/>
        <position-residual position="S04" samples="500" mean="-0.15667712858330063" rms="3.6541898859557236" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.06664639978311726" rms="3.637061690788879" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.14132173827607275" rms="3.4118950502190684" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.21680414596359637" rms="3.4754464515666186" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.010772267680636105" rms="3.560715102581359" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.027432086486795626" rms="3.7337161808805193" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.05529921758229861" rms="3.383432281495407" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.3078727504440071" rms="3.7269185167462404" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.00685856183580924" rms="3.5280338773700084" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.02212612589169005" rms="3.5562527420653" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.04930034956099405" rms="3.6368137874335598" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.28056903724042925" rms="3.492054264277407" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.20285743000198764" rms="3.6262398068670283" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.07539182687722601" rms="3.5912070293370553" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.10269241798564721" rms="3.5060932293240215" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.4439129767182024" rms="3.404056804887198" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.10278642404590954" rms="3.4516901727947915" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.12608583101746262" rms="3.5855406338212643" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.5106912672305874" rms="3.559677172220197" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.1793907012286713" rms="3.6932501978186267" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.1107852731459964" rms="3.4014022662346273" flagged="false"/>
        <position-residual position="D001" samples="900" mean="1.2952577900432516" rms="3.838010065376832" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.0866134464449715" rms="3.6663887344209254" flagged="false"/>
        <position-residual position="D003" samples="300" mean="2.9577856729738414" rms="4.3616981927957275" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-3.439067211584188" rms="4.871969546898007" flagged="false"/>
        <position-residual position="D005" samples="150" mean="4.255727732670493" rms="5.427025927554817" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-4.433842458180152" rms="5.832790113508308" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.6931523081148043" rms="3.578575815661567" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.7911860801978037" rms="3.813685870713179" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.7626406419585692" rms="3.572113675970471" flagged="false"/>
        <position-residual position="D010" samples="900" mean="1.1632736518367892" rms="3.8151562907298144" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-3.119444631796796" rms="4.730493546333309" flagged="false"/>
        <position-residual position="D012" samples="300" mean="2.902870757970959" rms="4.624204489872541" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-3.754237820045091" rms="5.283509306863698" flagged="false"/>
        <position-residual position="D014" samples="150" mean="3.7929240479134023" rms="5.290481745323886" flagged="false"/>
        <position-residual position="D015" samples="90" mean="1.7869139309041202" rms="4.059815109502444" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.7347716621588916" rms="3.525626042991575" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.7987477126966027" rms="3.606811688872342" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.7346990286551822" rms="3.5724178597003786" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.604857770948776" rms="4.259773798658876" flagged="false"/>
        <position-residual position="D020" samples="300" mean="1.7512782267249278" rms="4.051260642061173" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-4.775028165637778" rms="5.989550699035437" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.108031968298334" rms="6.1993121998403495" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.142559743698229" rms="10.75329514346486" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.717094442677023" rms="10.325994438151612" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.3826351357259377" rms="3.757386482075924" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.2994786238700637" rms="3.8214915448327225" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.8415820510854886" rms="4.9885382490168" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.7689634540841865" rms="5.150953220239284" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-7.101386336392238" rms="7.769817480606212" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.835583202025063" rms="7.6372414100218835" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-8.945391985983235" rms="9.602986804894973" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.150558837119462" rms="10.014988582438098" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-1.1215669609664474" rms="3.585000771066657" flagged="false"/>
        <position-residual position="D034" samples="900" mean="1.292690782691352" rms="3.740536407938581" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.5412101217661984" rms="4.318563232077234" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.602160408801865" rms="4.306612512169015" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-5.9406207877909765" rms="6.789255224594922" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.549318727222271" rms="6.712466127308114" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.96592545742169" rms="10.534534605174043" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.422124008182436" rms="10.053314011172723" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.3192459550045896" rms="3.7882675964795065" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.4223511720774695" rms="3.6737983349507624" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-2.7225507486145943" rms="4.498644916064121" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.2549766662414186" rms="4.833990380527553" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.18086154689081" rms="7.086819004014626" flagged="false"/>
        <position-residual position="D046" samples="150" mean="5.757661495706998" rms="7.021553572310112" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.312900178134441" rms="10.015813011469264" flagged="false"/>
        <position-residual position="D048" samples="90" mean="9.835376840783283" rms="10.409455415411822" flagged="false"/>
        <position-residual position="D049" samples="900" mean="-0.23149770853342488" rms="3.5840955877178677" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.6480177947232733" rms="3.6815207364351195" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7265252506476827" rms="3.8300614321515933" flagged="false"/>
        <position-residual position="D052" samples="300" mean="1.9667952784511726" rms="4.26167139580651" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-1.631928137387149" rms="3.9469655685773373" flagged="false"/>
        <position-residual position="D054" samples="150" mean="1.6786042181774974" rms="4.007102591831486" flagged="false"/>
        <position-residual position="D055" samples="90" mean="0.8847961415303871" rms="3.7458277454378135" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.6481205276213586" rms="3.5573137601998566" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.0322727662714897" rms="3.7076359456235712" flagged="false"/>
        <position-residual position="D058" samples="900" mean="1.0355240834032884" rms="3.6760513845487424" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.7743570063612424" rms="4.528738637071312" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.3082502609468065" rms="4.9627624763875815" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-3.606308795104269" rms="5.005555929759581" flagged="false"/>
        <position-residual position="D062" samples="150" mean="4.001951921847649" rms="5.359945318945855" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.343949137139134" rms="4.192083353147762" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.9631705108331516" rms="4.135432916656535" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.10574057436315343" rms="3.4349874569224754" flagged="false"/>
        <position-residual position="D066" samples="900" mean="-0.14045919026830234" rms="3.5724182827811837" flagged="false"/>
        <position-residual position="D067" samples="300" mean="0.7043745620758273" rms="3.7662916127393484" flagged="false"/>
        <position-residual position="D068" samples="300" mean="-0.17250407196115702" rms="3.466544781715078" flagged="false"/>
        <position-residual position="D069" samples="150" mean="0.3841635027201846" rms="3.7412594296812043" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.8238059034338221" rms="3.7530131296541973" flagged="false"/>
        <position-residual position="D071" samples="90" mean="-0.28237297548912466" rms="3.7029708774825147" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.23173705604858696" rms="3.448868519170929" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.8831700206937967" rms="3.6480547615174084" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6390728911501355" rms="3.5836812929377224" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.853318118781317" rms="4.0592593130755406" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.8988053859211504" rms="4.1155955317117865" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.183705214294605" rms="3.9750461555530245" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.4944564877077937" rms="4.119472543215542" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.2344259943347424" rms="3.8310983858589545" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8025551008759066" rms="3.3621898956049283" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.17665853741345927" rms="3.628157921853891" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.5929332695377525" rms="3.6719074719500786" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.6545186562580056" rms="3.525645315437849" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.2316576323355548" rms="3.4260970604848278" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.46008465136401355" rms="3.521266143504708" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.22722378373146057" rms="3.2529054388042242" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.12225794047117233" rms="3.6778713091886432" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.2126493016257882" rms="3.509537949198243" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.7719140074041206" rms="3.7921986185645804" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.2529448491986841" rms="3.6533723668542293" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.5600687972619198" rms="3.886081744752658" flagged="false"/>
        <position-residual position="D092" samples="300" mean="2.0992993991822004" rms="4.138675280781557" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.2314625413855538" rms="4.228874002310221" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.329617332899943" rms="4.179973776894586" flagged="false"/>
        <position-residual position="D095" samples="90" mean="1.2015326272230595" rms="3.4697431271141217" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.7800019776914269" rms="4.05590593523427" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-1.2406627923046472" rms="3.824229678015599" flagged="false"/>
        <position-residual position="D098" samples="900" mean="1.107057131601323" rms="3.6645176858566404" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-3.2949556432431564" rms="4.61116751075604" flagged="false"/>
        <position-residual position="D100" samples="300" mean="3.6403814049699577" rms="5.226992903839161" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-4.5191069496795535" rms="5.716452465156647" flagged="false"/>
        <position-residual position="D102" samples="150" mean="4.842097095097415" rms="6.110151477870819" flagged="false"/>
        <position-residual position="D103" samples="90" mean="1.8698092631238978" rms="3.9168976146339842" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-2.1479010717594065" rms="3.802185138509327" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.7197835527781446e-07" sigma="5.41911126636133e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9999130131717603e-06" sigma="1.494240521834958e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="8.608796753196767e-05" sigma="3.11917942331121e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-9.518441857388764e-05" sigma="9.040282666004837e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-2.4312723002186637e-08" sigma="9.36155313466892e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="3.269564471156775e-09" sigma="1.050338174628318e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.4245015532076747e-08" sigma="1.0484685927285995e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57067975724773" sigma="1.1071393539851915e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554025292247761" sigma="3.1191172319166746e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.011496300686349" noise-sigma="3.5221351296824897" condition-number="13.98211748111905" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.2977898095603672e-107" adequacy-chi2="19.170294399402355" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>-0.2655182331526742 0.00048595703224975514 -0.006861785868327098 0.0008233188470265826 288622.37746672635 408268.8599056856 -33.781519618991226 1.896529654621522 5.403911164673511 -0.008043105472156817 3.828325932459209 -0.05699262313672164 -0.010537001761955246 -2.621814257897682 -11.05768961096568 -0.61959822025274 -16.981858246596467 0.7211710707788772 0.3072559812168055 -7.906054442930033 0.07925487559168634 -0.8143331691628589 0.10950074677112616</coefficients>
      <covariance>
        <row>0.05839423668983941 0.000896092936953888 0.0016574340746768818 0.0018201726258610515 8.051604568261149e-05 -0.0002078744159456273 0.00012005371539062812 -0.018098005391185574 0.02302969816359152 0.01597731491563354 -0.0195467832322588 -0.0034327925440137716 -0.021931068702165393 -1.5301230410834704e-05 -6.972225652910112e-05 5.6307624768792895e-05 3.9114718811343264e-05 -7.351973978434806e-05 -2.8624489613702973e-05 8.469831623391517e-06 -4.34295537348643e-06 7.750791249357604e-05 -1.1402339967323256e-05</row>
        <row>0.000896092936953888 0.0012441619579373032 -0.000169484286627517 -0.00017850168381758387 4.595570271416595e-05 3.0099770925694228e-05 9.700062025975985e-06 -0.0026199195663153176 0.005255619872960134 0.006429908607725234 0.0007724454221821933 -0.006466423581784773 0.0004972984717134032 -1.6583876235265783e-06 -6.683724486977336e-06 5.410141735844076e-06 3.238602394017739e-06 -6.708702110118489e-06 -3.1653326511442454e-06 1.0167295367005476e-06 -3.977279644722707e-07 7.335195077103139e-06 -8.881348542174407e-07</row>
        <row>0.0016574340746768818 -0.000169484286627517 0.0021845835727542762 3.6457589768315124e-05 2.7224470693281815e-05 5.2517246325140446e-05 -3.341447341812352e-06 -0.0006500361814752305 0.008330434828528951 -0.003044372402496874 -0.0005279034159081311 0.004283322969452768 0.0008871107664849419 4.094741162437707e-07 1.1844826797273597e-06 -1.9176149423371368e-06 -7.889607410767172e-07 2.4671147800452005e-06 1.1719373356806451e-06 -7.537322578985392e-07 3.5669460179881016e-07 -3.1754593679737177e-06 3.186025713285199e-07</row>
        <row>0.0018201726258610515 -0.00017850168381758387 3.6457589768315124e-05 0.0030269644595018208 8.542249115432505e-06 -2.4450139792640325e-07 1.1785334009537301e-05 -8.325182213542305e-05 -0.0019216277096481644 0.007563015006522298 -0.00017907682908254406 0.004927990405733709 0.0004933398793159364 -5.411347544135116e-07 -3.0710587201629817e-06 1.7479473986641043e-06 1.8780651692776934e-06 -2.7581272032745556e-06 -8.240708886263643e-07 4.312459244899215e-07 -7.658966283586037e-07 3.2766060850035665e-06 -1.3421540955922565e-06</row>
        <row>8.051604568261149e-05 4.595570271416595e-05 2.7224470693281815e-05 8.542249115432505e-06 7.600280983436418 4.1791784253864055 1.6181718928665947 4.541699444243401e-06 0.00021685018964164843 1.2478608531468474e-05 0.00014296956593571225 -1.627241278603086e-07 5.748258182267688e-05 -0.3252559233665469 -1.0481286940914538 0.9221144019971821 0.5107102036873772 -1.191747893078504 -0.5530949741954339 0.16830390733917597 -0.032514930409036046 1.2826328293500784 -0.14720350610531904</row>
        <row>-0.0002078744159456273 3.0099770925694228e-05 5.2517246325140446e-05 -2.4450139792640325e-07 4.1791784253864055 10.846960832949527 -1.1938276726114396 0.00012289803777246194 0.00026580171692612185 2.499327380800069e-06 0.00010327204748714828 -5.260746189308895e-06 -6.070526051089118e-05 0.16753152782298047 0.520305760862597 -0.5832427583014942 -0.3650053572507136 0.7627709486683034 0.31843143788934597 -0.24770498592077392 0.04672171306165966 -0.9636765807819746 0.11365213437914824</row>
        <row>0.00012005371539062812 9.700062025975985e-06 -3.341447341812352e-06 1.1785334009537301e-05 1.6181718928665947 -1.1938276726114396 21.139038526674437 -3.8381076018657756e-05 1.4442162627490713e-05 0.00024211125914326383 3.663782530765756e-05 0.0003421430337166428 5.331846679095359e-05 -0.15202303373319567 -0.8500970042268507 0.5318991459652757 0.5336209231674327 -0.9352430135252697 -0.3369472300161212 0.11338322293027686 -0.28320989515604755 1.0042131120703697 -0.36319199988270684</row>
        <row>-0.018098005391185574 -0.0026199195663153176 -0.0006500361814752305 -8.325182213542303e-05 4.541699444243401e-06 0.00012289803777246194 -3.8381076018657756e-05 0.0931749166930773 -0.0696017004496498 -0.07288519340315591 -0.011004717356237727 0.05842065610436345 -0.011408357083474919 7.003606734303184e-06 3.0029028283473955e-05 -1.9210433055059247e-05 -1.4187987099379922e-05 2.158621768957854e-05 1.0290759907635094e-05 -4.773777395269538e-06 2.7821158227738036e-06 -2.610217798586368e-05 3.661689849571251e-06</row>
        <row>0.02302969816359152 0.005255619872960134 0.008330434828528951 -0.0019216277096481644 0.00021685018964164843 0.00026580171692612185 1.4442162627490713e-05 -0.0696017004496498 0.7908729495043041 0.2287798267727077 -0.05958803800897458 -0.17270239779967284 -0.05686838210599667 -2.695602959681204e-06 -2.5238643407047595e-05 1.1574793783359553e-05 2.659149455709057e-05 -9.430656417843202e-06 -6.7091761797747905e-06 1.669677783438211e-07 -4.561783860107796e-06 1.3794301961861947e-05 -1.2472188116181628e-06</row>
        <row>0.01597731491563354 0.006429908607725234 -0.003044372402496874 0.007563015006522298 1.2478608531468474e-05 2.499327380800069e-06 0.00024211125914326383 -0.07288519340315591 0.2287798267727077 1.157547890715648 0.009475294228465353 -0.3928733445914885 -0.1684903639059427 -1.4487904219407015e-06 -5.43588009597379e-06 5.509000095735257e-06 3.5100635668461464e-06 2.5262411725006017e-05 -1.3395611652627806e-05 1.414514022320703e-06 -1.5088490553419822e-05 1.2765253445768042e-05 -1.2371004734343453e-06</row>
        <row>-0.0195467832322588 0.0007724454221821933 -0.0005279034159081311 -0.00017907682908254406 0.00014296956593571225 0.00010327204748714828 3.663782530765756e-05 -0.011004717356237727 -0.05958803800897458 0.009475294228465353 0.19440510290146112 -0.028980238405633466 -0.03518200707324729 -4.540217128169058e-06 -2.0507442668473524e-05 1.2215022587258469e-05 8.511167323778118e-06 -1.719299198730656e-05 -3.6971814869010456e-06 1.0456480625510693e-05 -2.3754256089469467e-06 1.9672887310541784e-05 -3.2323744381788544e-06</row>
        <row>-0.0034327925440137716 -0.006466423581784773 0.004283322969452768 0.004927990405733709 -1.627241278603086e-07 -5.260746189308895e-06 0.0003421430337166428 0.05842065610436345 -0.17270239779967284 -0.3928733445914885 -0.028980238405633466 1.1721483305254625 -0.0005210302735776004 2.3115071012022188e-07 -8.698604255946746e-07 -4.315867113192235e-06 -2.456502030301264e-07 -1.8920409263352336e-05 1.4396456824347064e-05 -1.837842003110405e-06 2.943954501707148e-05 -1.0958578718345766e-05 -1.2484247302450374e-06</row>
        <row>-0.021931068702165393 0.0004972984717134032 0.0008871107664849419 0.0004933398793159364 5.748258182267688e-05 -6.070526051089118e-05 5.331846679095359e-05 -0.011408357083474919 -0.05686838210599667 -0.1684903639059427 -0.03518200707324729 -0.0005210302735776004 0.3064670297310432 -6.795622928371679e-06 -3.0391058200350603e-05 2.851733801991772e-05 1.8743226259065215e-05 -3.495864625639054e-05 -1.732901582376336e-05 2.963203587372048e-06 -3.907061176254815e-06 3.891136155934009e-05 -5.357657375434155e-06</row>
        <row>-1.5301230410834704e-05 -1.6583876235265783e-06 4.094741162437707e-07 -5.411347544135116e-07 -0.3252559233665469 0.16753152782298047 -0.15202303373319567 7.003606734303184e-06 -2.695602959681204e-06 -1.4487904219407015e-06 -4.540217128169058e-06 2.3115071012022188e-07 -6.795622928371679e-06 0.03752126380381009 0.09896280970722854 -0.09996815123915184 -0.05427573501915803 0.1189849904649293 0.05906193767475387 -0.015964376709234035 0.009358993335110642 -0.12760171584853858 0.013822161259148034</row>
        <row>-6.972225652910112e-05 -6.683724486977336e-06 1.1844826797273597e-06 -3.0710587201629817e-06 -1.0481286940914538 0.520305760862597 -0.8500970042268507 3.0029028283473955e-05 -2.5238643407047595e-05 -5.43588009597379e-06 -2.0507442668473524e-05 -8.698604255946746e-07 -3.0391058200350603e-05 0.09896280970722854 0.771781486223644 -0.3094725471950855 -0.3749763032844008 0.3585363986660803 0.0951403532870416 -0.07360271077899957 0.11155376462049366 -0.6083229990189671 0.08027975846698393</row>
        <row>5.6307624768792895e-05 5.410141735844076e-06 -1.9176149423371368e-06 1.7479473986641043e-06 0.9221144019971821 -0.5832427583014942 0.5318991459652757 -1.9210433055059247e-05 1.1574793783359553e-05 5.509000095735257e-06 1.2215022587258469e-05 -4.315867113192235e-06 2.851733801991772e-05 -0.09996815123915184 -0.3094725471950855 5.412866149281878 0.650166991263765 -3.5054530570679665 -4.384385620512007 0.029051799023529765 -2.2230265070260997 3.332761068860248 -0.12730838661782656</row>
        <row>3.9114718811343264e-05 3.238602394017739e-06 -7.889607410767172e-07 1.8780651692776934e-06 0.5107102036873772 -0.3650053572507136 0.5336209231674327 -1.4187987099379922e-05 2.659149455709057e-05 3.5100635668461464e-06 8.511167323778118e-06 -2.456502030301264e-07 1.8743226259065215e-05 -0.05427573501915803 -0.3749763032844008 0.650166991263765 0.4304596897183142 -0.4851446320659978 -0.5073951142176555 0.03428453579117366 -0.26623069760949114 0.5785582897835322 -0.050984524199159</row>
        <row>-7.351973978434806e-05 -6.708702110118489e-06 2.4671147800452005e-06 -2.7581272032745556e-06 -1.191747893078504 0.7627709486683034 -0.9352430135252697 2.158621768957854e-05 -9.430656417843202e-06 2.5262411725006017e-05 -1.719299198730656e-05 -1.8920409263352336e-05 -3.495864625639054e-05 0.1189849904649293 0.3585363986660803 -3.5054530570679665 -0.4851446320659978 3.071825023136091 2.8551603791264455 -0.04606475533359722 1.1638856333729657 -2.3554683349528807 0.12823791360687511</row>
        <row>-2.8624489613702973e-05 -3.1653326511442454e-06 1.1719373356806451e-06 -8.240708886263643e-07 -0.5530949741954339 0.31843143788934597 -0.3369472300161212 1.0290759907635094e-05 -6.7091761797747905e-06 -1.3395611652627806e-05 -3.6971814869010456e-06 1.4396456824347064e-05 -1.732901582376336e-05 0.05906193767475387 0.0951403532870416 -4.384385620512007 -0.5073951142176555 2.8551603791264455 3.8905450265613704 -0.004185130496386629 1.8494767946363282 -2.673309338100431 0.07128763685092876</row>
        <row>8.469831623391517e-06 1.0167295367005476e-06 -7.537322578985392e-07 4.312459244899215e-07 0.16830390733917597 -0.24770498592077392 0.11338322293027686 -4.773777395269538e-06 1.669677783438211e-07 1.414514022320703e-06 1.0456480625510693e-05 -1.837842003110405e-06 2.963203587372048e-06 -0.015964376709234035 -0.07360271077899957 0.029051799023529765 0.03428453579117366 -0.04606475533359722 -0.004185130496386629 0.05105328182125117 -0.004460824157782858 0.0667159639698347 -0.010786584168960115</row>
        <row>-4.34295537348643e-06 -3.977279644722707e-07 3.5669460179881016e-07 -7.658966283586037e-07 -0.032514930409036046 0.04672171306165966 -0.28320989515604755 2.7821158227738036e-06 -4.561783860107796e-06 -1.5088490553419822e-05 -2.3754256089469467e-06 2.943954501707148e-05 -3.907061176254815e-06 0.009358993335110642 0.11155376462049366 -2.2230265070260997 -0.26623069760949114 1.1638856333729657 1.8494767946363282 -0.004460824157782858 1.4113087955338466 -1.4240264619945264 0.02965553930792905</row>
        <row>7.750791249357604e-05 7.335195077103139e-06 -3.1754593679737177e-06 3.2766060850035665e-06 1.2826328293500784 -0.9636765807819746 1.0042131120703697 -2.610217798586368e-05 1.3794301961861947e-05 1.2765253445768042e-05 1.9672887310541784e-05 -1.0958578718345766e-05 3.891136155934009e-05 -0.12760171584853858 -0.6083229990189671 3.332761068860248 0.5785582897835322 -2.3554683349528807 -2.673309338100431 0.0667159639698347 -1.4240264619945264 2.6652299118261653 -0.13496828319237303</row>
        <row>-1.1402339967323256e-05 -8.881348542174407e-07 3.186025713285199e-07 -1.3421540955922565e-06 -0.14720350610531904 0.11365213437914824 -0.36319199988270684 3.661689849571251e-06 -1.2472188116181628e-06 -1.2371004734343453e-06 -3.2323744381788544e-06 -1.2484247302450374e-06 -5.357657375434155e-06 0.013822161259148034 0.08027975846698393 -0.12730838661782656 -0.050984524199159 0.12823791360687511 0.07128763685092876 -0.010786584168960115 0.02965553930792905 -0.13496828319237303 0.07728629306871923</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="35.19999599259761" rms-held-out="37.2786273546678" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="34.346771758064875" rms-held-out="41.73073458834857" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.010563097327167" rms-held-out="4.385738666841047" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.2195089898294107" rms="3.595896021385485" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.10889621678698092" rms="3.5709766711686197" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.15873658907440102" rms="3.573549118832843" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.031141782766460402" rms="3.3630542384317663" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.16152746276844" rms="3.6747891260898773" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.05610531640258809" rms="3.4796125943168783" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.19029986344386174" rms="3.3498229860735544" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.23193262968352002" rms="3.328872593643666" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.03711905809405458" rms="3.4421129883363535" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.07967879732720107" rms="3.5973313317991034" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.05429574182830521" rms="3.7030862841123082" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.12490639633024259" rms="3.4029113429303766" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.26725933646525846" rms="3.5719058712300704" flagged="false"/>
        <position-residual position="S14" samples="500" mean="-0.1612847644357558" rms="3.4734387536329288" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.07208259926368399" rms="3.3721820682040007" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.11005716486881667" rms="3.444620237346776" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.035047528346657586" rms="3.645568862227568" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.21861689407463913" rms="3.5915703176152403" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.16177576115079972" rms="3.5898935077375085" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.178654866615517" rms="3.329777404176654" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.09118777881429452" rms="3.604194113946289" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.03158044030313434" rms="3.805705890397962" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.009988931608674534" rms="3.7406544586147863" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.07161841340791497" rms="3.474716275775487" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.7191146464901976" rms="3.67777440786222" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.5635929736599792" rms="3.532354334514453" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.8898961573722772" rms="4.242386457557432" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.2874990197014995" rms="3.7877895377343225" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.1208651558263227" rms="4.227235192879552" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.3640133251901716" rms="3.955372117190913" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.7641537346644327" rms="3.5779000884374876" flagged="false"/>
        <position-residual position="D008" samples="90" mean="0.8693426178069785" rms="3.579963649612809" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.5648550455953227" rms="3.7146945358286003" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.48706071308697574" rms="3.499237747619514" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.3955602358910255" rms="3.7415683257788603" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.2727926900843158" rms="3.9866146873264667" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.5023397263139486" rms="3.659751453384352" flagged="false"/>
        <position-residual position="D014" samples="150" mean="1.7377875859383494" rms="3.5693476659224186" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.6207607816904783" rms="3.6207911430630135" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.0762097409460694" rms="3.847021822062293" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.372591885883594" rms="3.745674802121276" flagged="false"/>
        <position-residual position="D018" samples="900" mean="1.324304181500338" rms="3.7365158686298368" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-4.093933820491657" rms="5.44001530545004" flagged="false"/>
        <position-residual position="D020" samples="300" mean="3.849359382991679" rms="5.329494769074661" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-6.827272838563658" rms="7.6940764029028355" flagged="false"/>
        <position-residual position="D022" samples="150" mean="6.809397342149168" rms="7.682453722495397" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-9.346043213503435" rms="9.801497792056237" flagged="false"/>
        <position-residual position="D024" samples="90" mean="8.940096074482426" rms="9.538076158092279" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.7463003775628749" rms="3.526839946538641" flagged="false"/>
        <position-residual position="D026" samples="900" mean="0.4174479909706861" rms="3.7253288004330805" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-2.245788058382459" rms="4.293740255287243" flagged="false"/>
        <position-residual position="D028" samples="300" mean="2.356185379147064" rms="4.091616865192749" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-4.296124008717015" rms="5.482984885454537" flagged="false"/>
        <position-residual position="D030" samples="150" mean="5.031072425772436" rms="6.091083251802217" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-10.220123942475766" rms="10.859020742764534" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.93351446185261" rms="10.762656362128006" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.43243133222693864" rms="3.5283043627796316" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.5162660739433971" rms="3.6199100196042937" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.975986636392534" rms="3.994000389657963" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.6436585336304503" rms="3.916845659121628" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.60570023281376" rms="6.07803472169733" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.615905863270029" rms="5.892865757875399" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.48937077402384" rms="11.180261015437305" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.874718093096263" rms="10.517387474092455" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.0961857429858135" rms="3.5839908883834624" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.6273372993942363" rms="3.816671042908189" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.9731973488098085" rms="5.057082188412102" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.273818826818385" rms="5.423972685663107" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.284150399238129" rms="8.021838179465792" flagged="false"/>
        <position-residual position="D046" samples="150" mean="7.7542328626471" rms="8.442632801849252" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.000581335531251" rms="9.819005519821816" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.835312060630315" rms="9.52385269854505" flagged="false"/>
        <position-residual position="D049" samples="900" mean="0.3471347742015496" rms="3.513516776405722" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.5313966066751163" rms="3.5625772616739737" flagged="false"/>
        <position-residual position="D051" samples="300" mean="1.164182293403428" rms="3.4971981030377637" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-1.0327997782151215" rms="4.06481204986505" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.2197990923887119" rms="3.6417749792226353" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.0010335700353608" rms="4.026572938008585" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.6455069126095623" rms="3.4178733013338016" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.3605383278336376" rms="3.655199040427244" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.4371408639854053" rms="3.80587199951951" flagged="false"/>
        <position-residual position="D058" samples="900" mean="0.9119113201413711" rms="3.650270853560024" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.74718218788621" rms="4.433445136725962" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.1547391270723892" rms="4.581108901665906" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-4.090355061402079" rms="5.238559313553185" flagged="false"/>
        <position-residual position="D062" samples="150" mean="3.895649715384934" rms="5.07614935845827" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.7485924453940243" rms="4.038693295044184" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.6810059249401093" rms="4.163747015316317" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.0032171173370443285" rms="3.5725615618776296" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.23291903296194505" rms="3.605360911464268" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.2972676016506739" rms="3.674807451045096" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5489641604945064" rms="3.40776482989826" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.5127961977268569" rms="3.8323884465762332" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.21585865592351183" rms="3.962096886157504" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.3052257114322856" rms="3.6736390382175483" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.11985435872338712" rms="2.6724784345371817" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-1.0727090184518602" rms="3.6227573555498727" flagged="false"/>
        <position-residual position="D074" samples="900" mean="1.082472768102889" rms="3.769322677362102" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-2.575693725957535" rms="4.30660384221356" flagged="false"/>
        <position-residual position="D076" samples="300" mean="2.1483656858326867" rms="4.129189780695195" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-3.3934257524088025" rms="4.722479111502392" flagged="false"/>
        <position-residual position="D078" samples="150" mean="3.713829588959925" rms="4.952083849072443" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.653379058581777" rms="3.660620767686678" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-1.351931762183085" rms="3.7908238643030985" flagged="false"/>
        <position-residual position="D081" samples="900" mean="0.13670183368958533" rms="3.495477372065776" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.30227467420627363" rms="3.5324907474174383" flagged="false"/>
        <position-residual position="D083" samples="300" mean="0.3668935304158367" rms="3.375969503050873" flagged="false"/>
        <position-residual position="D084" samples="300" mean="-0.14164738036924973" rms="3.5465932498952504" flagged="false"/>
        <position-residual position="D085" samples="150" mean="0.7302761297905818" rms="3.454342572015639" flagged="false"/>
        <position-residual position="D086" samples="150" mean="-0.45184922008775175" rms="3.4763014685845834" flagged="false"/>
        <position-residual position="D087" samples="90" mean="-0.32203207700513303" rms="3.525528150794042" flagged="false"/>
        <position-residual position="D088" samples="90" mean="0.15367757831700146" rms="3.7797688625854495" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.6135718291880039" rms="3.631829742089265" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.7462019330960175" rms="3.6221356544693393" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.5539518839359516" rms="3.6625751448448236" flagged="false"/>
        <position-residual position="D092" samples="300" mean="1.9353214088187087" rms="3.890114543043526" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.138678777439054" rms="3.767642328726864" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.5687105147808325" rms="4.1901072965136805" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.9233446196594741" rms="3.375357391309132" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-1.098953069827985" rms="3.5864733382899163" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6483768151665572" rms="3.6253089505253495" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.19998841488268226" rms="3.6179045072750635" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-0.9425896435277537" rms="3.904550208614799" flagged="false"/>
        <position-residual position="D100" samples="300" mean="0.8360881860135123" rms="3.5313726286704283" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-1.1887507288483903" rms="3.867775974356205" flagged="false"/>
        <position-residual position="D102" samples="150" mean="1.2302843688521534" rms="3.7548730996664648" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.740245709894225" rms="3.3222289617392544" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-0.29917208570986986" rms="3.4735619160388573" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="5.310509749389286e-07" sigma="4.833111934363176e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000546427015878e-06" sigma="1.4808881050633188e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.00011008664803848305" sigma="4.355488238561665e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="6.756488561239573e-05" sigma="9.195692118663033e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="1.0644403796224783e-08" sigma="8.273842438149252e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-7.3283097960907815e-09" sigma="9.392596240522088e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-4.999548813688589e-09" sigma="1.0077955017211229e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.1416753969064146" sigma="1.1261450376656609e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554265263162465" sigma="4.355576441193937e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="4.71238898038469" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="3.9562258180812724" noise-sigma="3.5186187663218207" condition-number="13.98211748111905" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="2.1156519648518632e-107" adequacy-chi2="12.870013484459687" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>0.14553323302114318 0.004358165439586305 0.007612197706062279 0.0024808560563793205 288729.02809922583 32.537416885067046 -408247.40660669433 -3.3416984485949683 0.0017713919081094008 9.50187826677051 -0.019796903783892917 0.002181121742490523 -6.69031569640057 2.2069196464215364 -0.0005015407808351621 -9.78302493419364 0.21540444829786048 0.27285600372496494 13.28459934361739 0.013396533738004878 -0.3906273906629349 -0.20932577951176023 -6.108159413945348</coefficients>
      <covariance>
        <row>0.07445026420367917 0.0041929601276003885 0.001516055602133959 0.0007409143887236729 0.0002011604628769721 1.3775759207089168e-05 0.0002314328383126888 -0.018650385656636875 0.009215884673046076 0.004515771365773109 -0.018762049796394793 -0.00515220547881139 -0.021256832452811913 1.3354929490861823e-06 -1.9552274562777027e-06 2.435337464156413e-05 -1.2675872073277827e-05 -1.6784876847966374e-05 7.141694122447701e-07 -1.3298896709659246e-06 1.913594922190887e-05 1.655781878930422e-05 -1.3490163644299381e-05</row>
        <row>0.0041929601276003885 0.00278594087266909 -7.694529005775992e-05 -9.974136393744242e-05 6.558664300856469e-05 7.057990805781399e-07 -5.125852964834418e-05 0.0015522991066142366 0.0012460340415885519 0.004183241190369637 0.0023781786105415456 -0.005638504093481426 -0.0007540132130184995 -9.48691015104239e-07 -3.055926207035753e-07 2.210290913556938e-06 -1.2263060639491829e-06 -1.2041374453130355e-06 -8.614446778052013e-07 -5.741278044924686e-08 1.108587371983568e-06 1.3408495352007876e-06 -4.831980033498473e-07</row>
        <row>0.001516055602133959 -7.694529005775992e-05 0.002768483315917684 4.846044394245044e-05 5.688515593531992e-06 5.888976684574758e-06 1.8572096821111125e-06 -0.0002729730341632185 0.009627011457025363 -0.0029997129427329306 0.00024959981702277965 0.005591990011877213 0.00015511881081347662 2.3352772648189257e-08 -9.675946553450385e-07 -3.3924793029227854e-07 -3.551541340872054e-07 5.414656042236597e-07 8.464558356869305e-07 -7.415622621184432e-07 6.662966528390296e-07 -6.369914532900575e-07 -5.5289657804083844e-08</row>
        <row>0.0007409143887236729 -9.974136393744242e-05 4.846044394245044e-05 0.0023849482393156203 -4.2495540793189695e-05 -8.832674976397455e-07 4.800017953313182e-05 -0.0005591799464505393 0.00030476300292350865 0.00980529694352182 0.00017166464297305905 0.004210754097201143 0.0001735393429579605 3.042612091527386e-07 2.130684629932737e-07 -3.0476853409789162e-06 6.435968687515131e-07 1.065389037229375e-06 1.5999465650480136e-06 1.2147589724960027e-07 -1.6034727314713578e-06 -8.291558708110745e-07 -3.2743957310045605e-07</row>
        <row>0.0002011604628769721 6.558664300856469e-05 5.688515593531992e-06 -4.2495540793189695e-05 23.14611761229846 0.615964007561865 0.6717522886259446 -0.0005272290568627045 1.9102076304758178e-05 0.0005268869430910497 0.00022079282713410539 -2.5261042965504463e-05 4.7803289260846303e-05 -0.1624895653217526 -0.05813840566124931 1.9188575416910587 -1.1153683352515622 -1.1777222659366136 -0.3755488269268386 -0.056303456654326366 1.5018538046387573 1.122315457167537 -0.6225919931245678</row>
        <row>1.3775759207089168e-05 7.057990805781399e-07 5.888976684574758e-06 -8.832674976397455e-07 0.615964007561865 19.424742831817166 0.31775800037588575 -2.194958079573429e-05 -0.00038227574704974206 8.34316291688506e-06 1.0685934750260448e-05 0.0005703675884773766 1.20832136726713e-05 0.01836145441035167 -0.17371037699104216 0.09472878763082575 -0.026493849113292854 -0.0761330322974538 0.0012576321304566859 -0.19686216821428143 0.06811109975155082 -0.13404031181613085 -0.029489665393982678</row>
        <row>0.0002314328383126888 -5.125852964834418e-05 1.8572096821111125e-06 4.800017953313182e-05 0.6717522886259446 0.31775800037588575 12.86075808166101 -6.797619335763573e-05 3.0304009189152314e-06 -0.00021609025641543622 9.878115369936194e-05 5.121627302993228e-06 0.0003753354670577961 0.029114368759477503 -0.029949542622742988 0.5417531332597579 -0.3546633230021257 -0.44735309590850525 -0.052750157278033796 -0.029225038925559693 0.4018970985394222 0.4184795741627114 -0.4402378837919899</row>
        <row>-0.018650385656636875 0.0015522991066142366 -0.0002729730341632185 -0.0005591799464505393 -0.0005272290568627045 -2.194958079573429e-05 -6.797619335763573e-05 0.25755740725481696 -0.05167730284734082 -0.14453155692224198 -0.07836946220740643 0.11936764535984182 -0.013892226774363517 -1.5149343943897018e-05 5.8073799545562775e-06 -3.139640269118725e-05 2.4092899274670797e-05 2.311897876562268e-05 -1.560619662229038e-06 2.069793457520535e-06 -3.884352015252396e-05 -2.614460532845908e-05 1.661540819446864e-05</row>
        <row>0.009215884673046076 0.0012460340415885519 0.009627011457025363 0.00030476300292350865 1.9102076304758178e-05 -0.00038227574704974206 3.0304009189152314e-06 -0.05167730284734082 0.7080925799683504 0.2690509899286709 -0.011269622134556678 -0.10722983429511761 -0.041514803546492916 2.9201586856737164e-06 -5.521271599937464e-05 -1.827265415074979e-05 6.44394942460036e-07 5.979235666927069e-05 1.9021477873890273e-05 -3.024112975568905e-06 -1.4395522638784391e-06 -1.2064808053306757e-05 -2.8997144753825104e-06</row>
        <row>0.004515771365773109 0.004183241190369637 -0.0029997129427329306 0.00980529694352182 0.0005268869430910497 8.34316291688506e-06 -0.00021609025641543622 -0.14453155692224198 0.2690509899286709 1.4859840958360455 0.046557332848944026 -0.4158267627146104 -0.09239442429893868 9.704394920485642e-06 -1.9193743981056876e-05 -4.472085740366357e-05 -1.444048173649085e-05 1.312381415069618e-06 6.816543490253468e-05 -6.793334871116057e-07 7.642375780179923e-06 2.154386568272347e-05 -2.1943434479650703e-05</row>
        <row>-0.018762049796394793 0.0023781786105415456 0.00024959981702277965 0.00017166464297305905 0.00022079282713410539 1.0685934750260448e-05 9.878115369936194e-05 -0.07836946220740643 -0.011269622134556678 0.046557332848944026 0.273966101413284 -0.06931021036937385 -0.03262841785255852 2.4267774380046594e-06 -4.081404109215947e-07 1.7793193789599345e-05 -2.858197265972373e-05 -8.958090979656866e-06 2.6931286732063997e-06 -1.0316607487162571e-06 3.2137799692706546e-05 8.399611488425845e-06 -9.953534159502572e-06</row>
        <row>-0.00515220547881139 -0.005638504093481426 0.005591990011877213 0.004210754097201143 -2.5261042965504463e-05 0.0005703675884773766 5.121627302993228e-06 0.11936764535984182 -0.10722983429511761 -0.4158267627146104 -0.06931021036937385 1.245949716998738 0.0008100493957198499 -4.458105324341971e-06 1.1143151799126923e-05 6.215447640460888e-07 3.2765072423637178e-06 -7.171238118729342e-05 6.9021265685621565e-06 3.604152709760365e-07 1.643596422799972e-07 4.9288558760749556e-05 -1.3984619583177245e-06</row>
        <row>-0.021256832452811913 -0.0007540132130184995 0.00015511881081347662 0.0001735393429579605 4.7803289260846303e-05 1.20832136726713e-05 0.0003753354670577961 -0.013892226774363517 -0.041514803546492916 -0.09239442429893868 -0.03262841785255852 0.0008100493957198499 0.21980205045163345 8.821900546346766e-07 1.7725480545610526e-06 3.610629679621034e-05 -1.1664116209519987e-05 -1.8594679652296213e-05 -2.677592550271173e-05 -1.1726111482823176e-06 1.992420736934367e-05 1.391096710142484e-05 7.518906705976788e-06</row>
        <row>1.3354929490861823e-06 -9.48691015104239e-07 2.3352772648189257e-08 3.042612091527386e-07 -0.1624895653217526 0.01836145441035167 0.029114368759477503 -1.5149343943897018e-05 2.9201586856737164e-06 9.704394920485642e-06 2.4267774380046594e-06 -4.458105324341971e-06 8.821900546346766e-07 0.0521759233847085 -0.0017640298165110576 -0.06749731892142947 -0.01614581823076828 0.03286265102631586 0.05315092283306683 -0.0019121106586203862 0.032827619052754525 -0.03485896264948633 -0.003121455226782679</row>
        <row>-1.9552274562777027e-06 -3.055926207035753e-07 -9.675946553450385e-07 2.130684629932737e-07 -0.05813840566124931 -0.17371037699104216 -0.029949542622742988 5.8073799545562775e-06 -5.521271599937464e-05 -1.9193743981056876e-05 -4.081404109215947e-07 1.1143151799126923e-05 1.7725480545610526e-06 -0.0017640298165110576 0.2424150117832242 0.21653908400098495 0.002481950315590589 -0.218432784796455 -0.22567573329040028 -0.020975231047444264 -0.006462368056884698 0.053118393329863164 0.0027851011680022314</row>
        <row>2.435337464156413e-05 2.210290913556938e-06 -3.3924793029227854e-07 -3.0476853409789162e-06 1.9188575416910587 0.09472878763082575 0.5417531332597579 -3.139640269118725e-05 -1.827265415074979e-05 -4.472085740366357e-05 1.7793193789599345e-05 6.215447640460888e-07 3.610629679621034e-05 -0.06749731892142947 0.21653908400098495 7.154594104301882 0.33036767956953184 -4.5316912641016165 -5.5693103729817865 -0.04901632534153949 -2.9377334291261796 3.862520768450706 -0.10139564618343562</row>
        <row>-1.2675872073277827e-05 -1.2263060639491829e-06 -3.551541340872054e-07 6.435968687515131e-07 -1.1153683352515622 -0.026493849113292854 -0.3546633230021257 2.4092899274670797e-05 6.44394942460036e-07 -1.444048173649085e-05 -2.858197265972373e-05 3.2765072423637178e-06 -1.1664116209519987e-05 -0.01614581823076828 0.002481950315590589 0.33036767956953184 0.28732305245861195 -0.15347147552725096 -0.3750206307595347 0.0023262814030887663 -0.30182744172210174 0.15572057797105282 0.03316300211489148</row>
        <row>-1.6784876847966374e-05 -1.2041374453130355e-06 5.414656042236597e-07 1.065389037229375e-06 -1.1777222659366136 -0.0761330322974538 -0.44735309590850525 2.311897876562268e-05 5.979235666927069e-05 1.312381415069618e-06 -8.958090979656866e-06 -7.171238118729342e-05 -1.8594679652296213e-05 0.03286265102631586 -0.218432784796455 -4.5316912641016165 -0.15347147552725096 3.6066209034314443 3.726672426232508 0.04708221398133101 1.6962593754290292 -2.464817534447142 0.06837700970094678</row>
        <row>7.141694122447701e-07 -8.614446778052013e-07 8.464558356869305e-07 1.5999465650480136e-06 -0.3755488269268386 0.0012576321304566857 -0.052750157278033796 -1.560619662229038e-06 1.9021477873890273e-05 6.816543490253468e-05 2.6931286732063997e-06 6.9021265685621565e-06 -2.677592550271173e-05 0.05315092283306683 -0.22567573329040028 -5.5693103729817865 -0.3750206307595347 3.726672426232508 4.880009643657765 0.03969874282431604 2.440882261910747 -3.0669367527736435 0.03064815817805826</row>
        <row>-1.3298896709659246e-06 -5.741278044924686e-08 -7.415622621184432e-07 1.2147589724960027e-07 -0.056303456654326366 -0.19686216821428143 -0.029225038925559693 2.069793457520535e-06 -3.024112975568905e-06 -6.793334871116057e-07 -1.0316607487162571e-06 3.604152709760365e-07 -1.1726111482823176e-06 -0.0019121106586203862 -0.020975231047444264 -0.04901632534153949 0.0023262814030887663 0.04708221398133101 0.03969874282431604 0.06116096679381725 -0.006505509548804641 -0.02469298043023517 0.002716514679017174</row>
        <row>1.913594922190887e-05 1.108587371983568e-06 6.662966528390296e-07 -1.6034727314713578e-06 1.5018538046387573 0.06811109975155082 0.4018970985394222 -3.884352015252396e-05 -1.4395522638784393e-06 7.642375780179923e-06 3.2137799692706546e-05 1.643596422799972e-07 1.992420736934367e-05 0.032827619052754525 -0.006462368056884698 -2.9377334291261796 -0.30182744172210174 1.6962593754290292 2.440882261910747 -0.006505509548804641 1.9457479052631124 -1.702814167987647 -0.03603813140553403</row>
        <row>1.655781878930422e-05 1.3408495352007876e-06 -6.369914532900575e-07 -8.291558708110745e-07 1.122315457167537 -0.13404031181613085 0.4184795741627114 -2.614460532845908e-05 -1.2064808053306757e-05 2.154386568272347e-05 8.399611488425845e-06 4.9288558760749556e-05 1.391096710142484e-05 -0.03485896264948633 0.053118393329863164 3.862520768450706 0.15572057797105282 -2.464817534447142 -3.0669367527736435 -0.02469298043023517 -1.702814167987647 2.481355574251435 -0.06569401957632312</row>
        <row>-1.3490163644299381e-05 -4.831980033498473e-07 -5.5289657804083844e-08 -3.2743957310045605e-07 -0.6225919931245678 -0.029489665393982678 -0.4402378837919899 1.661540819446864e-05 -2.8997144753825104e-06 -2.1943434479650703e-05 -9.953534159502572e-06 -1.3984619583177245e-06 7.518906705976788e-06 -0.003121455226782679 0.0027851011680022314 -0.10139564618343562 0.03316300211489148 0.06837700970094678 0.03064815817805826 0.002716514679017174 -0.03603813140553403 -0.06569401957632312 0.06968680272240631</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="21.172323000376657" rms-held-out="22.626065020583884" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="18.522341555702944" rms-held-out="23.068737311667697" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="3.955305472419506" rms-held-out="4.314965368965257" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.1607888315948417" rms="3.3862659447192907" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.008684971355364723" rms="3.613595913868545" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.05251154715784878" rms="3.6804094150766598" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.0919853276469027" rms="3.69010261381744" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.1998552978280132" rms="3.3655677292352832" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.13094823067157435" rms="3.4260898177245753" flagged="false"/>
        <position-residual position="S07" samples="500" mean="-0.013577919377631531" rms="3.606363869591452" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.11761852965632613" rms="3.465809302099369" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.0869889281753764" rms="3.5409777002439715" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.08091556501295827" rms="3.7144328407795117" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.03143511830262291" rms="3.4523447346206253" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.20536176641713766" rms="3.627602163289956" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.28250157295621925" rms="3.468149814919007" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.013849121655809427" rms="3.3802058810330813" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.09807752646068657" rms="3.3395501495256275" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.12042820979587177" rms="3.570154471968214" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.32977130359179085" rms="3.548339486671565" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.27735185176664956" rms="3.4838524724331235" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.07980469693203851" rms="3.595548468544462" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.027318447237583143" rms="3.3396560148553425" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.07873824375759675" rms="3.559789279020606" flagged="false"/>
        <position-residual position="S22" samples="500" mean="0.2322854344012022" rms="3.407030455254981" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.07083766275284376" rms="3.48251087212435" flagged="false"/>
        <position-residual position="S24" samples="500" mean="0.1336151354185482" rms="3.485463671366106" flagged="false"/>
        <position-residual position="D001" samples="900" mean="-0.06767636301810853" rms="3.5491778439859156" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.1172133241489064" rms="3.6225044470385193" flagged="false"/>
        <position-residual position="D003" samples="300" mean="-0.01835184177616611" rms="3.4478691632447993" flagged="false"/>
        <position-residual position="D004" samples="300" mean="0.24860837892629206" rms="3.5494908174586985" flagged="false"/>
        <position-residual position="D005" samples="150" mean="0.05263315269257873" rms="3.4440230304815604" flagged="false"/>
        <position-residual position="D006" samples="150" mean="0.17249189072754234" rms="3.48370497088629" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.22990516084246337" rms="3.7107541772639103" flagged="false"/>
        <position-residual position="D008" samples="90" mean="-0.2926888895453885" rms="3.5788726803877324" flagged="false"/>
        <position-residual position="D009" samples="900" mean="0.24013172881677747" rms="3.514564132974092" flagged="false"/>
        <position-residual position="D010" samples="900" mean="-0.16756049686227925" rms="3.5631465680684897" flagged="false"/>
        <position-residual position="D011" samples="300" mean="0.5572940172278322" rms="3.5091935388808166" flagged="false"/>
        <position-residual position="D012" samples="300" mean="0.045312902715522796" rms="3.818183608113438" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-0.038686053827404976" rms="3.5938809762779753" flagged="false"/>
        <position-residual position="D014" samples="150" mean="0.38474675407633185" rms="3.3266973913769697" flagged="false"/>
        <position-residual position="D015" samples="90" mean="-0.21207282843533903" rms="3.3530197176225993" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.31046985706780106" rms="3.8658994831683566" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.161968389192726" rms="3.6585527643369864" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.9945717133118528" rms="3.644074812724325" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.3762215957863155" rms="4.142301901858113" flagged="false"/>
        <position-residual position="D020" samples="300" mean="2.5074152800655085" rms="4.3524969116100065" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-5.941891385750452" rms="7.061329925735636" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.9499942022365175" rms="6.763447958709948" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.222823830060534" rms="10.858857399472445" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.748538416716201" rms="10.338289982641669" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.9976053414995363" rms="3.614187010039199" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.1269623346127418" rms="3.5861117961931126" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.1547537192090473" rms="4.729255514905175" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.214932740789706" rms="4.626382848772594" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-5.975487191361225" rms="6.989710860092562" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.065940559019623" rms="7.109642626886575" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.730231860885837" rms="10.317357815771471" flagged="false"/>
        <position-residual position="D032" samples="90" mean="10.05392812295048" rms="10.820313068402326" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.5140051103953738" rms="3.593397851066065" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.27063025897950865" rms="3.6756458840851542" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.9375690596643835" rms="3.9143982506932176" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.2661292616976425" rms="3.726792931362621" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-3.5402431963011622" rms="4.99483653640878" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.393250871333294" rms="5.842229898515982" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.554230484878644" rms="11.16600692031425" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.518274141708389" rms="11.115541265049956" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.6883310570847243" rms="4.145510558421444" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.490351813059533" rms="3.7794403982953884" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-4.238303768797778" rms="5.4873757572128135" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.131285961775575" rms="5.430496388639438" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.700094163650647" rms="8.615962104714784" flagged="false"/>
        <position-residual position="D046" samples="150" mean="8.0129878729349" rms="8.634866586413441" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.314490724820644" rms="9.97119176862448" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.468409266322851" rms="9.276913083771557" flagged="false"/>
        <position-residual position="D049" samples="900" mean="0.563338234773255" rms="3.5536284014575337" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.2432717444607988" rms="3.566364356449564" flagged="false"/>
        <position-residual position="D051" samples="300" mean="0.5239671927120071" rms="3.6117585636690217" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-0.8514490482048132" rms="3.5546397904772" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.6569579194765538" rms="3.76820919846994" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.3624154424178414" rms="4.062948745783352" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.9300714115379378" rms="3.5037718952841383" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.2886715659406036" rms="4.05790465603983" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.12104189263482112" rms="3.5892539185205496" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.34966261209046934" rms="3.6642765228145286" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.6268013303924818" rms="3.6471722653128" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.10618042800342664" rms="3.509212452096248" flagged="false"/>
        <position-residual position="D061" samples="150" mean="1.1855677703861147" rms="3.6832184723633117" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.8679230608395301" rms="3.734792104875498" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.32361443247646093" rms="4.091714810871306" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.48630322772078216" rms="3.3445259633090187" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.14397252744311118" rms="3.703213944810445" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.37013327291060705" rms="3.4316146000196124" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.5432096883305348" rms="3.612473645880466" flagged="false"/>
        <position-residual position="D068" samples="300" mean="1.0439616235817084" rms="3.7754109387443635" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.8010546599398367" rms="3.578876587162509" flagged="false"/>
        <position-residual position="D070" samples="150" mean="1.7593851946585346" rms="4.245180680923041" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.5613335601519793" rms="3.58730383330805" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.5084957283688709" rms="3.8621241715172374" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.6350560515129473" rms="3.503014697619577" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6124922641320154" rms="3.65186105117844" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.3789137798012234" rms="3.794847131281359" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.5214689224376343" rms="3.596116602472008" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.3497068606084213" rms="4.171697813188614" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.013288391404785" rms="4.131059446010699" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.9799337041331455" rms="3.6488251141741346" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8642896234523505" rms="3.262596651531803" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.1275436344621994" rms="3.6203497538915017" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.014075887786020758" rms="3.553264069256482" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.7078909780830145" rms="3.7715384013381974" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.7599997131910641" rms="3.46447653929683" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.7903983704454731" rms="3.9653016065949602" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.4434233074716758" rms="3.42730794629636" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.47340808442095295" rms="3.515921309529254" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.10389042150927708" rms="3.2641665703099947" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.33857219375204295" rms="3.5858475639393235" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.5017947965970961" rms="3.585887005277603" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.1343287362687988" rms="3.472035677407164" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.12420483106689062" rms="3.534504824648434" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.6774527647648938" rms="3.656882839843986" flagged="false"/>
        <position-residual position="D094" samples="150" mean="0.7656177277385723" rms="3.4125949314798265" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.1201475334528368" rms="4.154561884545149" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.5209768572822213" rms="3.6675269821688192" flagged="false"/>
        <position-residual position="D097" samples="900" mean="0.26674373805872165" rms="3.5158601148481496" flagged="false"/>
        <position-residual position="D098" samples="900" mean="-0.462138782691909" rms="3.5590667580020097" flagged="false"/>
        <position-residual position="D099" samples="300" mean="0.6317456874530762" rms="3.637374334794162" flagged="false"/>
        <position-residual position="D100" samples="300" mean="-0.7909272495890036" rms="3.592494888482045" flagged="false"/>
        <position-residual position="D101" samples="150" mean="0.9770280467346311" rms="3.267104134744094" flagged="false"/>
        <position-residual position="D102" samples="150" mean="-0.8231557721737772" rms="3.5146105467344486" flagged="false"/>
        <position-residual position="D103" samples="90" mean="-0.03994064521975815" rms="2.907177627233426" flagged="false"/>
        <position-residual position="D104" samples="90" mean="0.7435207795351744" rms="3.7055025171208604" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-2.9104877213794524e-07" sigma="5.456783406833903e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9998784201795436e-06" sigma="1.5825501632789478e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-8.884283290503886e-05" sigma="9.021685235310716e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-6.507087817940566e-05" sigma="8.814163345172252e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-9.810971567549126e-10" sigma="1.0222195369329398e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.7822176103343392e-08" sigma="1.0253184778800516e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.7070615274267638e-09" sigma="1.0388224645313221e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="4.712309280143391" sigma="1.0795798468044007e-05" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552275967190085" sigma="9.021671218333426e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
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
        <coefficients>-0.22319730950260475 -0.004415778805996514 0.0049240186720812505 -0.0015943398952755602 288689.5621981204 -408210.1300313991 41.958053888014646 2.8747518355133095 -8.130941887373657 -0.035280467834026566 5.721581215284881 0.014992112470515165 0.016744123435438553 2.5344434671555507 -10.583154293623101 -0.503614677584587 13.845351066842639 0.5621554146085452 0.1982158395479265 -6.498352703788114 0.005656218047886231 -0.48896981805593276 0.055240222120472575</coefficients>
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
        <coefficients>0.23599944206037282 0.0019625426339804986 -0.0038805767154089076 0.013501363141419481 288652.61495744454 -47.594279076437395 408290.8445445646 -2.3844745168743025 0.006359533809424161 -6.7328171785851945 0.029378167662842018 0.014641274410531481 -4.822542964107757 2.2803223289705348 0.10027104035044063 7.680213023771716 -0.9844986013078799 1.1496650863700455 12.338335406626483 0.09753745485171024 0.39111754131132603 -1.047215384177582 5.585875347395441</coefficients>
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
        <coefficients>-0.2655182331526742 0.00048595703224975514 -0.006861785868327098 0.0008233188470265826 288622.37746672635 408268.8599056856 -33.781519618991226 1.896529654621522 5.403911164673511 -0.008043105472156817 3.828325932459209 -0.05699262313672164 -0.010537001761955246 -2.621814257897682 -11.05768961096568 -0.61959822025274 -16.981858246596467 0.7211710707788772 0.3072559812168055 -7.906054442930033 0.07925487559168634 -0.8143331691628589 0.10950074677112616</coefficients>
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
        <coefficients>0.14553323302114318 0.004358165439586305 0.007612197706062279 0.0024808560563793205 288729.02809922583 32.537416885067046 -408247.40660669433 -3.3416984485949683 0.0017713919081094008 9.50187826677051 -0.019796903783892917 0.002181121742490523 -6.69031569640057 2.2069196464215364 -0.0005015407808351621 -9.78302493419364 0.21540444829786048 0.27285600372496494 13.28459934361739 0.013396533738004878 -0.3906273906629349 -0.20932577951176023 -6.108159413945348</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>8.660246582300118e-07 8.660281385853266e-07 8.659320099300806e-07 8.661376375946297e-07</row>
          <row>-1.2246446527255935e-06 1.2954182103786374e-10 1.2248978688391801e-06 -9.766596813603387e-11</row>
          <row>-6.557727335183134e-11 1.2247898596015565e-06 1.748068338638048e-10 -1.224574888658213e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>1.7323077443021905e-06 -3.4712245250776294e-11 1.7320585460944794e-06 0.0</row>
          <row>-1.2247423350945484e-06 2.271993561919967e-10 1.2248002041228454e-06 0.0</row>
          <row>-1.2248461059424213e-06 2.449259012185864e-06 -1.2243843862442252e-06 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="11">
        <pinv>
          <row>-6.386644778440477e-11 1.7318964774848894e-06 0.0 1.732080746461636e-06</row>
          <row>-2.4497639183704346e-06 1.2249373452639788e-06 0.0 1.2248159027920876e-06</row>
          <row>-2.4041570305292233e-10 1.2249646535820657e-06 0.0 -1.2244000795837934e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>1.7322730232297969e-06 0.0 1.7320238312966873e-06 3.471524274398818e-11</row>
          <row>-1.2245150779627508e-06 0.0 1.2250274201859846e-06 -2.2721897544321043e-10</row>
          <row>1.2250357399670794e-06 0.0 1.2250547305121687e-06 -2.4494705120275546e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="14">
        <pinv>
          <row>0.0 1.7318326272738785e-06 6.385490619152202e-11 1.7320168907369949e-06</row>
          <row>0.0 -1.2242037693635502e-06 2.4493212105285444e-06 -1.2245367014963722e-06</row>
          <row>0.0 1.224724298999922e-06 2.403722564509501e-10 -1.224640454921176e-06</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="0.39562258180812726" false-alarm="1e-06">
      <residual-sigma>4.034188230334937 4.1022848579050315 4.011496300686349 3.9562258180812724</residual-sigma>
      <output-range>6.9814375685182 6.9814375685182 6.9814375685182</output-range>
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
        <coefficients>-0.18058334859999606 -0.009174372722230813 0.02180856355690843 -0.0033086757947780147 288689.28856994107 -408210.44567674 41.86505205747207</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="3.6118311331138517e-07" sigma-noise="8.041997220291491e-08" sigma-stand="2.6426690926061085e-10" sigma-total="8.042040641994232e-08" unit="rad/s" sigma-model="6.196557116361501e-14" formula-value="3.6112350980007245e-07">
            <stand-contributions>0.0 3.0773779358117538e-21 2.619436887853979e-12 1.3204227981726814e-20 4.97349516687971e-11 2.4917261962392106e-10 7.259138708073819e-11 2.619436887853979e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000090906008335e-06" sigma-noise="2.209152867044413e-13" sigma-stand="1.5227498288497128e-11" sigma-total="1.5229403386237266e-11" unit="rad/s per reading unit" sigma-model="3.4314088320577975e-13" formula-value="1.9997610141213092e-06">
            <stand-contributions>1.1044052673094166e-34 1.706107957871728e-20 1.4505418284844626e-11 7.307218830563648e-20 7.943381306235196e-21 3.956653764760105e-12 1.9262304891950957e-12 1.4505418284844624e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.620886078180472e-08" sigma-noise="1.419094229956638e-08" sigma-stand="5.4802593828244346e-11" sigma-total="1.4191048102776159e-08" unit="rad/s/(m/s^2)" sigma-model="1.0616511483913293e-12" formula-value="4.518872505607375e-08">
            <stand-contributions>9.415468723369669e-14 8.421833096411098e-12 4.487438485702162e-11 2.026788278715071e-11 7.166117142873982e-12 1.7995912184344232e-11 1.060883919709592e-11 4.487438485702161e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.189197602360121e-08" sigma-noise="1.4190942299573123e-08" sigma-stand="3.577380785489239e-11" sigma-total="1.4190987375721897e-08" unit="rad/s/(m/s^2)" sigma-model="1.112057901493718e-12" formula-value="-1.1704810933138742e-08">
            <stand-contributions>2.4230964887446012e-14 4.636277299574499e-21 4.662043697703955e-12 2.8259459687976305e-20 9.479546637899649e-12 2.9367816329337687e-11 1.7478052034811522e-11 4.662043697703955e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.5395287816710535e-09" sigma-noise="1.4190942299597973e-08" sigma-stand="4.219041457286315e-11" sigma-total="1.4191005000308531e-08" unit="rad/s/(m/s^2)" sigma-model="9.998407155957805e-13" formula-value="-2.3655536810858423e-09">
            <stand-contributions>5.174517053953427e-15 2.2129403778187172e-21 4.847889447713733e-12 3.6963873525447424e-20 9.479065526978382e-12 3.7144818407783954e-11 1.6932329574639583e-11 4.847889447713732e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00010255752236165705" sigma-noise="1.3528267510326872e-07" sigma-stand="1.0923339859286544e-05" sigma-total="1.0924411971588537e-05" unit="rad" sigma-model="2.1509700032934635e-07" formula-value="0.00010418618191154749">
            <stand-contributions>2.0679515313825694e-30 9.687227692222042e-16 9.97577789417582e-07 9.16645583522336e-15 2.5687731082207132e-14 2.6664174707088667e-06 1.0545352459400209e-05 9.975777894175818e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552498048259668" sigma-noise="1.1045262294868944e-07" sigma-stand="6.9258198100380296e-06" sigma-total="6.926757415825823e-06" unit="rad" sigma-model="1.6586068375605573e-07" formula-value="0.9552908115872578">
            <stand-contributions>4.652890945610781e-30 2.916043641498561e-16 7.190036742690244e-07 9.288271410148718e-16 1.2707082684397753e-14 6.815781824403341e-06 9.949684501529673e-07 7.190036742690243e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.18933334605568497 0.003383195993948617 0.0016426436027547069 0.00377290446000114 288652.1131879379 -47.72059502522309 408290.82737212814</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.7865045256477813e-07" sigma-noise="8.014213826792996e-08" sigma-stand="2.6968055174586334e-10" sigma-total="8.01425920248824e-08" unit="rad/s" sigma-model="6.244999358837291e-14" formula-value="-3.785962024669021e-07">
            <stand-contributions>2.4815418376590834e-29 1.880268163390042e-21 2.7376640520176383e-12 1.3387202710753527e-20 4.9734951668993294e-11 2.550464363041552e-10 7.209563196533025e-11 2.737664052017638e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9999142277526376e-06" sigma-noise="2.1979698865996762e-13" sigma-stand="1.4832413910219325e-11" sigma-total="1.4834073742074582e-11" unit="rad/s per reading unit" sigma-model="3.2984126642016483e-13" formula-value="1.9996278299308222e-06">
            <stand-contributions>2.524354896707238e-34 9.919140595723357e-21 1.4459492842219478e-11 7.073548841983857e-20 7.007781649417248e-21 2.1726391549895557e-12 2.0279149192053546e-12 1.4459492842219476e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-1.0066858761839266e-08" sigma-noise="1.414191560557387e-08" sigma-stand="6.183215857260209e-11" sigma-total="1.4142050762179525e-08" unit="rad/s/(m/s^2)" sigma-model="1.0111741288761954e-12" formula-value="-1.0944854423212579e-08">
            <stand-contributions>2.0512125209544206e-14 8.421833118793502e-12 4.432907019674845e-11 2.0267882777895563e-11 7.165339221502376e-12 3.449288878425267e-11 1.0755578814059693e-11 4.432907019674845e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.4968195892064679e-09" sigma-noise="1.4141915605582107e-08" sigma-stand="3.3174998668878034e-11" sigma-total="1.4141954502513324e-08" unit="rad/s/(m/s^2)" sigma-model="1.0888994013381876e-12" formula-value="1.6508964063213563e-09">
            <stand-contributions>3.0499038037851615e-15 3.7445725773604945e-21 7.0842147322439806e-12 1.677938569591675e-20 9.47932596530353e-12 2.5637823689825028e-11 1.7399337450456183e-11 7.08421473224398e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-3.15032605485936e-09" sigma-noise="1.4141915605569943e-08" sigma-stand="4.75315243874779e-11" sigma-total="1.4141995467762904e-08" unit="rad/s/(m/s^2)" sigma-model="1.0650247517192236e-12" formula-value="-3.0163272131675718e-09">
            <stand-contributions>6.419071133998727e-15 8.418733592197026e-21 5.8038040791986225e-12 3.76719608463324e-20 9.47987424760551e-12 4.301131419683875e-11 1.6893301083438822e-11 5.803804079198621e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5706794478654453" sigma-noise="1.3459513789953379e-07" sigma-stand="1.1113171339701821e-05" sigma-total="1.1114071952317689e-05" unit="rad" sigma-model="2.0680711946713974e-07" formula-value="1.5706823776886107">
            <stand-contributions>2.4815418376590834e-29 6.568325002259787e-16 1.1697668518728498e-06 2.927248709933022e-15 1.237181598002925e-14 3.426962050885344e-06 1.0506020668870958e-05 1.1697668518728496e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554033288168406" sigma-noise="1.0990320765254018e-07" sigma-stand="2.775935811895978e-06" sigma-total="2.779000875017137e-06" unit="rad" sigma-model="1.8217657297385608e-07" formula-value="0.9554365287412014">
            <stand-contributions>8.271806125530277e-29 1.4020356679933207e-15 1.1480914002289115e-06 6.2739629348380825e-15 9.82350092457146e-15 2.161148359116549e-06 1.305359107579999e-06 1.1480914002289114e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.25758334346195183 0.003377404291742414 -0.013196765723916301 -0.004971439701132816 288622.1389396067 408268.9936554576 -33.96258828185375</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.151807913039575e-07" sigma-noise="7.97167393442367e-08" sigma-stand="2.632008504897261e-10" sigma-total="7.971717386453882e-08" unit="rad/s" sigma-model="8.479178730180608e-14" formula-value="5.152808433671577e-07">
            <stand-contributions>0.0 3.825992300754422e-21 3.732281757004418e-12 1.5854957178355444e-20 4.9734951668679166e-11 2.480739961338356e-10 7.243166087308919e-11 3.732281757004417e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000054756568745e-06" sigma-noise="2.181060138872017e-13" sigma-stand="1.482028211401705e-11" sigma-total="1.4821973819050466e-11" unit="rad/s per reading unit" sigma-model="3.291818359455197e-13" formula-value="2.000443261211864e-06">
            <stand-contributions>7.099748146989107e-35 1.4832162201766095e-20 1.4489608577365605e-11 6.160375825820411e-20 7.985091301645395e-21 1.918983023918937e-12 1.9773775058003023e-12 1.4489608577365603e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.7652437618835818e-08" sigma-noise="1.4066849531689755e-08" sigma-stand="5.354984816386829e-11" sigma-total="1.4066951442744057e-08" unit="rad/s/(m/s^2)" sigma-model="1.0138210194689155e-12" formula-value="1.8847584998734435e-08">
            <stand-contributions>3.5968420662045044e-14 8.421833103509674e-12 4.4619978314033217e-11 2.0267882750815864e-11 7.16521880802841e-12 1.4475481917096478e-11 1.0683574960214318e-11 4.461997831403321e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.641267641075934e-09" sigma-noise="1.4066849531746141e-08" sigma-stand="3.9955543353992295e-11" sigma-total="1.4066906261448506e-08" unit="rad/s/(m/s^2)" sigma-model="1.0219407605421118e-12" formula-value="-7.911606707640702e-09">
            <stand-contributions>1.5569766331434152e-14 4.404570761937232e-21 4.9850196266960905e-12 2.835801529169735e-20 9.479840731789365e-12 3.464145560149104e-11 1.6776425451198945e-11 4.98501962669609e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.170611259065415e-08" sigma-noise="1.4066849531709623e-08" sigma-stand="2.743115438460468e-11" sigma-total="1.4066876263023966e-08" unit="rad/s/(m/s^2)" sigma-model="1.112455042213469e-12" formula-value="-2.1956015146260964e-08">
            <stand-contributions>4.422814601906805e-14 5.902783904027098e-21 7.091586010449194e-12 2.6303799208719475e-20 9.479450499137466e-12 1.7506548466949343e-11 1.747379625859354e-11 7.091586010449192e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1416758403826464" sigma-noise="1.3354802487777204e-07" sigma-stand="1.1317912673679496e-05" sigma-total="1.1318926963884277e-05" unit="rad" sigma-model="2.1424817737347396e-07" formula-value="3.1416725912190095">
            <stand-contributions>2.895132143935597e-29 1.4604164105179625e-15 1.305426671863249e-06 7.728037029070803e-15 1.7725496877232657e-14 3.893894394961311e-06 1.0545688860684056e-05 1.305426671863249e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554270703088348" sigma-noise="1.0905002134110576e-07" sigma-stand="4.902617853448184e-06" sigma-total="4.904083371770399e-06" unit="rad" sigma-model="1.715150818580445e-07" formula-value="0.9553680105417663">
            <stand-contributions>2.895132143935597e-29 1.9835731984245952e-16 9.17139881312229e-07 1.2486012682947703e-16 1.3381794456743563e-14 4.716596724511322e-06 9.69443210180776e-07 9.171398813122288e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>0.15750001781681533 0.0010283823265804695 0.0005308479066654516 0.0072405928382336775 288729.0255486112 32.52400951058982 -408247.64220727177</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.1498076656916416e-07" sigma-noise="7.851576906940021e-08" sigma-stand="2.6964372495355506e-10" sigma-total="7.851623209843514e-08" unit="rad/s" sigma-model="5.734675007747915e-14" formula-value="-3.149326798482968e-07">
            <stand-contributions>0.0 2.9610973395488572e-21 2.277629804476821e-12 1.6597962209206393e-20 4.973495166889261e-11 2.549532270457347e-10 7.230342685368326e-11 2.277629804476821e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.999877656747386e-06" sigma-noise="2.1327561295999466e-13" sigma-stand="1.5532592204702493e-11" sigma-total="1.553475968655555e-11" unit="rad/s per reading unit" sigma-model="3.641060209087585e-13" formula-value="1.999572570465391e-06">
            <stand-contributions>2.7610131682735416e-35 1.8791326639716595e-20 1.4461140734269135e-11 1.054063035580015e-19 7.679299984838137e-21 4.8453448218916346e-12 2.562853274155808e-12 1.4461140734269134e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.0634754238358858e-08" sigma-noise="1.3854925808923191e-08" sigma-stand="5.864256838773366e-11" sigma-total="1.3855049899220106e-08" unit="rad/s/(m/s^2)" sigma-model="1.1200566661433082e-12" formula-value="9.69667793232932e-09">
            <stand-contributions>2.1669263041303694e-14 8.421833091401803e-12 4.448463987482373e-11 2.0267882885291182e-11 7.166228190334386e-12 2.7713199385040625e-11 1.1797785597734235e-11 4.448463987482372e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.851093583886431e-09" sigma-noise="1.3854925808939205e-08" sigma-stand="2.968661504904303e-11" sigma-total="1.385495759690044e-08" unit="rad/s/(m/s^2)" sigma-model="9.873923090875326e-13" formula-value="-7.668450263957983e-09">
            <stand-contributions>1.599730545887824e-14 6.8714334569564e-21 4.815856378415206e-12 8.943967845728681e-21 9.479077242706296e-12 2.2082762880664238e-11 1.6744227003816985e-11 4.815856378415205e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.3480893704473e-09" sigma-noise="1.3854925808942996e-08" sigma-stand="2.9080647842602484e-11" sigma-total="1.3854956313245448e-08" unit="rad/s/(m/s^2)" sigma-model="1.03152705439469e-12" formula-value="-6.162936138516421e-09">
            <stand-contributions>1.2934799930003291e-14 1.4191986995315543e-21 4.3313824870817825e-12 1.9499269911520896e-21 9.47945097644645e-12 2.1170093267233384e-11 1.699125036265156e-11 4.331382487081782e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="4.712309313030664" sigma-noise="1.3062029357746883e-07" sigma-stand="1.0747519866027988e-05" sigma-total="1.0748405546372705e-05" unit="rad" sigma-model="2.0454788508632996e-07" formula-value="4.712308927787287">
            <stand-contributions>3.308722450212111e-29 1.1638381145586027e-15 9.767705668637266e-07 1.5207534213372968e-15 2.2698593317890108e-14 2.0418536879286866e-06 1.050601709688615e-05 9.767705668637263e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552278729481116" sigma-noise="1.0664433008710518e-07" sigma-stand="9.287657333365002e-06" sigma-total="9.288256973913089e-06" unit="rad" sigma-model="1.61002017770854e-07" formula-value="0.9552699051007358">
            <stand-contributions>8.685396431806791e-29 6.1146375447296725e-16 6.861529129423884e-07 7.180311345458979e-16 6.988746681939664e-15 9.203029589347196e-06 1.0437007432544816e-06 6.861529129423883e-08</stand-contributions>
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
      <canonical-check name="D± +x" channel="G1" value="34.82211111108912" unit="reading units"/>
      <canonical-check name="D± +y" channel="G1" value="70.01327777784505" unit="reading units"/>
      <canonical-check name="D± +z" channel="G1" value="0.34455555555554884" unit="reading units"/>
      <canonical-check name="D± -x" channel="G1" value="34.73994444443798" unit="reading units"/>
      <canonical-check name="D± -y" channel="G1" value="69.23794444442633" unit="reading units"/>
      <canonical-check name="D± -z" channel="G1" value="-0.15766666666667462" unit="reading units"/>
      <canonical-check name="D± +x" channel="G2" value="-29.010333333360496" unit="reading units"/>
      <canonical-check name="D± +y" channel="G2" value="0.22766666666667135" unit="reading units"/>
      <canonical-check name="D± +z" channel="G2" value="-58.98005555562023" unit="reading units"/>
      <canonical-check name="D± -x" channel="G2" value="-29.07127777777519" unit="reading units"/>
      <canonical-check name="D± -y" channel="G2" value="0.4341111111111111" unit="reading units"/>
      <canonical-check name="D± -z" channel="G2" value="-58.28055555545725" unit="reading units"/>
      <canonical-check name="D± +x" channel="G3" value="23.080333333325573" unit="reading units"/>
      <canonical-check name="D± +y" channel="G3" value="46.4548888889458" unit="reading units"/>
      <canonical-check name="D± +z" channel="G3" value="-0.5031111111111084" unit="reading units"/>
      <canonical-check name="D± -x" channel="G3" value="22.75477777776355" unit="reading units"/>
      <canonical-check name="D± -y" channel="G3" value="46.67377777779848" unit="reading units"/>
      <canonical-check name="D± -z" channel="G3" value="-0.16516666666666868" unit="reading units"/>
      <canonical-check name="D± +x" channel="G4" value="-41.048166666674426" unit="reading units"/>
      <canonical-check name="D± +y" channel="G4" value="-0.4955555555555513" unit="reading units"/>
      <canonical-check name="D± +z" channel="G4" value="-81.55088888889924" unit="reading units"/>
      <canonical-check name="D± -x" channel="G4" value="-40.99250000001164" unit="reading units"/>
      <canonical-check name="D± -y" channel="G4" value="0.04238888888888592" unit="reading units"/>
      <canonical-check name="D± -z" channel="G4" value="-82.02249999990687" unit="reading units"/>
    </checks>
    <table>
      <normalised-error channel="G1" parameter="mu" value="0.006668081217927652"/>
      <normalised-error channel="G1" parameter="beta" value="0.6602172181043394"/>
      <normalised-error channel="G1" parameter="tau" value="0.0011766554368393665"/>
      <normalised-error channel="G1" parameter="rho" value="0.0011766492835637089"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.0011766492863346887"/>
      <normalised-error channel="G1" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.24263180759984743"/>
      <normalised-error channel="G2" parameter="mu" value="0.0066450464584836035"/>
      <normalised-error channel="G2" parameter="beta" value="0.7986553361778314"/>
      <normalised-error channel="G2" parameter="tau" value="0.0011725912471438657"/>
      <normalised-error channel="G2" parameter="rho" value="0.0011725851518629238"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.0011725851496371933"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.999969760258002"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.6803834743090084"/>
      <normalised-error channel="G3" parameter="mu" value="0.006609772312982641"/>
      <normalised-error channel="G3" parameter="beta" value="0.66021526842451"/>
      <normalised-error channel="G3" parameter="tau" value="0.001166366259302021"/>
      <normalised-error channel="G3" parameter="rho" value="0.0011663601066243237"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.0011663601019815343"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.999964219361896"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.24256576604719263"/>
      <normalised-error channel="G4" parameter="mu" value="0.006510195662410523"/>
      <normalised-error channel="G4" parameter="beta" value="0.7986839594576578"/>
      <normalised-error channel="G4" parameter="tau" value="0.0011487956757785158"/>
      <normalised-error channel="G4" parameter="rho" value="0.0011487894236031756"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.0011487894245804278"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.99999996884544"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.6802543369212828"/>
    </table>
  </canonical>
  <noise>
    <channels>
      <noise-channel channel="G1" averaging-time="10.0" budget-value="0.15527535281058666">
        <taus>0.02 0.04 0.08 0.16 0.32 0.64 1.28</taus>
        <sigma-of-mean>3.5299376111110914 2.5057792184797414 1.7656512738837957 1.2687456422391747 0.8679377836273348 0.5934209148921359 0.39565211364867253</sigma-of-mean>
        <allan-deviation>3.578001042390998 2.495090646272785 1.7751423950167138 1.225395229309091 0.8632546090990019 0.6363133949606562 0.4340078051434184</allan-deviation>
      </noise-channel>
      <noise-channel channel="G2" averaging-time="10.0" budget-value="0.15443319089880647">
        <taus>0.02 0.04 0.08 0.16 0.32 0.64 1.28</taus>
        <sigma-of-mean>3.54565298785658 2.499416383582337 1.8100826046064769 1.2484371063036654 0.8672475441716679 0.6136225457448605 0.40511313704231317</sigma-of-mean>
        <allan-deviation>3.5339032421922365 2.5288824534600662 1.75179820955945 1.2394369130957048 0.8818276976662811 0.6315114834745474 0.43165389103991647</allan-deviation>
      </noise-channel>
      <noise-channel channel="G3" averaging-time="10.0" budget-value="0.15308884479350324">
        <taus>0.02 0.04 0.08 0.16 0.32 0.64 1.28</taus>
        <sigma-of-mean>3.5691755707475417 2.5174044974676786 1.7573935785595771 1.245403223372576 0.9072928939674549 0.6307517037700398 0.47654592384309485</sigma-of-mean>
        <allan-deviation>3.5125630823686054 2.505199553303598 1.7657443595676663 1.2125345395900413 0.8922360528009134 0.6454874182982644 0.4278963294439849</allan-deviation>
      </noise-channel>
      <noise-channel channel="G4" averaging-time="10.0" budget-value="0.14934059247053816">
        <taus>0.02 0.04 0.08 0.16 0.32 0.64 1.28</taus>
        <sigma-of-mean>3.485833582196319 2.451525139385351 1.74369302914152 1.2180404062900205 0.8666397489622915 0.6249404633879675 0.4293498086837735</sigma-of-mean>
        <allan-deviation>3.5206822781321496 2.4571693896001703 1.7259828875710503 1.2033242058939897 0.8827354655609126 0.6053979882263185 0.4174196457052708</allan-deviation>
      </noise-channel>
    </channels>
  </noise>
  <budget monte-carlo-runs="0">
    <entries>
      <budget-entry position="S01" channel="G1" sigma-stand="0.0003900900835943981" sigma-channel="0.5161071370385708" sigma-noise="0.15527535281058666" total="0.5389593345168776">
        <stand>8.832221788616837e-08 2.3866788954823823e-05 0.0 5.741958361519738e-05 0.00024362773300550872 0.0001720310691169089 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00013047108401138927 0.23598664500433797 0.2850737828323283 0.26708544979908094 0.00018365478639666545 0.00014964770964895552</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.0001994836611376594" sigma-channel="0.5662540612961586" sigma-noise="0.15443319089880647" total="0.5869355264245912">
        <stand>3.9227605571146986e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.00018376297559821348 2.840519002927512e-08 0.0</stand>
        <channel-parameters>0.2709673486131727 0.000256801308879815 0.2652385928039322 0.29764398410445236 0.29711418349481666 2.1622398434841858e-08 3.94088214281693e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.0003902985504109734" sigma-channel="0.5154850175764601" sigma-noise="0.15308884479350324" total="0.5377370640740429">
        <stand>9.73424862762894e-09 2.3856973124312122e-05 0.0 5.742835247215843e-05 0.00024366278413501165 0.00017240267625237245 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001268085645589319 0.23439619547268978 0.26615230132165085 0.2855728971798911 0.00018866329197466563 0.00010749035779324976</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.000559264060117918" sigma-channel="0.573952443271441" sigma-noise="0.14934059247053816" total="0.5930635147039455">
        <stand>8.71589003964418e-08 8.947412312123196e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305992074294947 1.9418962270732205e-08 0.0</stand>
        <channel-parameters>0.27285575721868177 5.97617819943993e-06 0.28969962852631553 0.29052300964158206 0.294349351338065 1.4414004891775425e-08 0.00032912236931402337</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.5161071137444708" sigma-noise="0.15527535281058666" total="0.5389592000163953">
        <stand>8.832221788616837e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381899463e-08 2.6446792738487084e-07 2.5041381381899463e-08 0.0</stand>
        <channel-parameters>0.24098777558792148 3.5735090955578748e-06 0.23598664500433797 0.2850737828323283 0.26708544979908094 1.8877036255417576e-08 0.00022156026076987736</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004993858875680793" sigma-channel="0.5662540525172849" sigma-noise="0.15443319089880647" total="0.586935696503203">
        <stand>3.9227605571146986e-08 2.385869542322915e-05 0.0 5.7438404634050903e-05 0.00024367590499443435 0.00035603646181175995 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00013160933350421863 0.2652385928039322 0.29764398410445236 0.29711418349481666 0.0001854892539472579 7.635798728713544e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.761777237115672e-05" sigma-channel="0.5154850203198448" sigma-noise="0.15308884479350324" total="0.5377369306630136">
        <stand>9.73424862762894e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.016146694255683e-08 1.4723636049590972e-07 2.016146694255683e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00025086217198929734 0.23439619547268978 0.26615230132165085 0.2855728971798911 1.5610626538329103e-08 5.5901204922073524e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0005009623297416242" sigma-channel="0.5739524371136848" sigma-noise="0.14934059247053816" total="0.5930634566312829">
        <stand>8.71589003964418e-08 2.3869521271319652e-05 0.0 5.743018809580081e-05 0.0002436499803895526 0.0003582801163689971 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013855030097726623 0.28969962852631553 0.29052300964158206 0.294349351338065 0.00018085271294384034 0.00022222700295513093</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.0003903269545434402" sigma-channel="0.5161071370362637" sigma-noise="0.15527535281058666" total="0.5389593346861636">
        <stand>8.832221788616837e-08 2.3862066817118552e-05 0.0 5.744410774766515e-05 0.00024362773300550872 0.00017256000497167866 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00013044500024872408 0.23598664500433797 0.2850737828323283 0.26708544979908094 0.00018365478639666545 0.0001496624912546507</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005570917915095163" sigma-channel="0.566254013065288" sigma-noise="0.15443319089880647" total="0.5869357103763535">
        <stand>3.9227605571146986e-08 8.859802188633969e-07 0.0 0.00017674579166508412 2.8405190029245275e-08 0.0005283099480253065 2.8405190029245275e-08 0.0</stand>
        <channel-parameters>0.2709673486131727 6.446541870575715e-06 0.2652385928039322 0.29764398410445236 0.29711418349481666 2.162239843481914e-08 0.0001132985398550453</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00039016589209966713" sigma-channel="0.5154850175797303" sigma-noise="0.15308884479350324" total="0.5377370639809084">
        <stand>9.73424862762894e-09 2.3860775040100673e-05 0.0 5.7408607455759254e-05 0.00024366278413501165 0.00017210820353138069 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012682909207429934 0.23439619547268978 0.26615230132165085 0.2855728971798911 0.00018866329197466563 0.0001074818211843571</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00020150265048388634" sigma-channel="0.5739524244938079" sigma-noise="0.14934059247053816" total="0.5930632670677638">
        <stand>8.71589003964418e-08 4.684063941224749e-05 0.0 6.186890468424795e-05 1.9418962270702367e-08 0.00018596102530849952 1.9418962270702367e-08 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00027110329306001844 0.28969962852631553 0.29052300964158206 0.294349351338065 1.4414004891753276e-08 0.00011534867441134176</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.759514986647977e-05" sigma-channel="0.5161071361899419" sigma-noise="0.15527535281058666" total="0.5389591981195262">
        <stand>8.832221788616837e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.50413813819293e-08 2.6446792738491304e-07 2.50413813819293e-08 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0002573425751645555 0.23598664500433797 0.2850737828323283 0.26708544979908094 1.8877036255440066e-08 7.774994013372889e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004993829446480044" sigma-channel="0.5662540525229073" sigma-noise="0.15443319089880647" total="0.5869356965061233">
        <stand>3.9227605571146986e-08 2.3864051885670918e-05 0.0 5.741058617498008e-05 0.00024367590499443435 0.00035603646181175995 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00013163851724617208 0.2652385928039322 0.29764398410445236 0.29711418349481666 0.0001854892539472579 7.634937399607915e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.00017673562961519954" sigma-channel="0.5154849807983303" sigma-noise="0.15308884479350324" total="0.5377369162186534">
        <stand>9.73424862762894e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942586672e-08 1.4723636049586753e-07 2.0161466942586672e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 2.7754846439338337e-06 0.23439619547268978 0.26615230132165085 0.2855728971798911 1.561062653835221e-08 0.00015907097405553331</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005009643358333432" sigma-channel="0.5739524371151814" sigma-noise="0.14934059247053816" total="0.5930634566344258">
        <stand>8.71589003964418e-08 2.3865859372140164e-05 0.0 5.74492059445309e-05 0.0002436499803895526 0.0003582801163689971 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013852917028219218 0.28969962852631553 0.29052300964158206 0.294349351338065 0.00018085271294384034 0.00022224404077023416</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.00039009008359439806" sigma-channel="0.5161071379044615" sigma-noise="0.15527535281058666" total="0.538959335346054">
        <stand>8.832221788616837e-08 2.3866788954823826e-05 0.0 5.741958361519737e-05 0.00024362773300550872 0.00017203106911690887 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00013385248779308932 0.23598664500433797 0.28507378283232837 0.2670854497990809 0.00018365478639666545 0.00014964770964895552</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00019948366113765943" sigma-channel="0.5662540597078167" sigma-noise="0.15443319089880647" total="0.5869355248922167">
        <stand>3.9227605571146947e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.0001837629755982135 2.840519002927518e-08 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00025327475620342854 0.26523859280393214 0.2976439841044524 0.2971141834948167 2.1622398434841904e-08 3.940882142816931e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00039029855041097333" sigma-channel="0.5154850185587024" sigma-noise="0.15308884479350324" total="0.537737065015639">
        <stand>9.734248627628939e-09 2.3856973124312126e-05 0.0 5.742835247215841e-05 0.00024366278413501165 0.0001724026762523724 0.0002436627841350116 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001307404850650847 0.23439619547268978 0.26615230132165085 0.28557289717989115 0.0001886632919746656 0.00010749035779324976</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.000559264060117918" sigma-channel="0.5739524432520801" sigma-noise="0.14934059247053816" total="0.5930635146852085">
        <stand>8.71589003964418e-08 8.947412312123279e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305992074294948 1.9418962270732335e-08 0.0</stand>
        <channel-parameters>0.27285575721868177 3.6729017666711265e-06 0.28969962852631553 0.29052300964158206 0.29434935133806495 1.4414004891775521e-08 0.00032912236931402337</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.759514986647977e-05" sigma-channel="0.5161071378870625" sigma-noise="0.15527535281058666" total="0.5389591997446883">
        <stand>8.832221788616837e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.504138138189073e-08 2.644679273849019e-07 2.5041381381913545e-08 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0002607239789462555 0.23598664500433797 0.28507378283232837 0.2670854497990809 1.887703625542819e-08 7.774994013372889e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004993829446480044" sigma-channel="0.5662540517140621" sigma-noise="0.15443319089880647" total="0.5869356957257791">
        <stand>3.9227605571146947e-08 2.386405188567092e-05 0.0 5.7410586174980036e-05 0.00024367590499443435 0.00035603646181175995 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00012811196456978557 0.26523859280393214 0.2976439841044524 0.2971141834948167 0.0001854892539472579 7.634937399607914e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.00017673562961519954" sigma-channel="0.5154849808344962" sigma-noise="0.15308884479350324" total="0.5377369162533228">
        <stand>9.734248627628939e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942505893e-08 1.4723636049587873e-07 2.016146694257095e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 6.707405150086638e-06 0.23439619547268978 0.26615230132165085 0.28557289717989115 1.5610626538340035e-08 0.00015907097405553331</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005009643358333432" sigma-channel="0.5739524365638841" sigma-noise="0.14934059247053816" total="0.5930634561008935">
        <stand>8.71589003964418e-08 2.3865859372140164e-05 0.0 5.744920594453093e-05 0.0002436499803895526 0.0003582801163689971 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013622589384942334 0.28969962852631553 0.29052300964158206 0.29434935133806495 0.00018085271294384034 0.0002222440407702342</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00039032695454344025" sigma-channel="0.5161071379019835" sigma-noise="0.15527535281058666" total="0.5389593355151765">
        <stand>8.832221788616837e-08 2.3862066817118556e-05 0.0 5.744410774766512e-05 0.00024362773300550872 0.00017256000497167868 0.00024362773300550878 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00013382640403042422 0.23598664500433797 0.28507378283232837 0.2670854497990809 0.0001836547863966655 0.00014966249125465068</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005570917915095161" sigma-channel="0.5662540130361213" sigma-noise="0.15443319089880647" total="0.5869357103482146">
        <stand>3.9227605571146947e-08 8.859802188633913e-07 0.0 0.00017674579166508412 2.8405190029304964e-08 0.0005283099480253064 2.8405190029304898e-08 0.0</stand>
        <channel-parameters>0.2709673486131727 2.919989194189172e-06 0.26523859280393214 0.2976439841044524 0.2971141834948167 2.162239843486453e-08 0.0001132985398550453</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.0003901658920996672" sigma-channel="0.5154850185621292" sigma-noise="0.15308884479350324" total="0.5377370649226547">
        <stand>9.734248627628939e-09 2.3860775040100663e-05 0.0 5.740860745575929e-05 0.00024366278413501165 0.00017210820353138069 0.0002436627841350117 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00013076101258045208 0.23439619547268978 0.26615230132165085 0.28557289717989115 0.00018866329197466568 0.00010748182118435708</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00020150265048388626" sigma-channel="0.5739524234104894" sigma-noise="0.14934059247053816" total="0.5930632660193541">
        <stand>8.71589003964418e-08 4.68406394122475e-05 0.0 6.186890468424792e-05 1.9418962270762044e-08 0.00018596102530849944 1.9418962270761915e-08 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00026880001662724963 0.28969962852631553 0.29052300964158206 0.29434935133806495 1.4414004891797476e-08 0.00011534867441134171</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.5161071137789607" sigma-noise="0.15527535281058666" total="0.5389592000494228">
        <stand>8.832221788616837e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381860897e-08 2.644679273849441e-07 2.5041381381795877e-08 0.0</stand>
        <channel-parameters>0.24098777558792148 6.95491287725793e-06 0.23598664500433797 0.28507378283232837 0.2670854497990809 1.8877036255339487e-08 0.00022156026076987736</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004993858875680793" sigma-channel="0.5662540517086215" sigma-noise="0.15443319089880647" total="0.5869356957230342">
        <stand>3.9227605571146947e-08 2.3858695423229135e-05 0.0 5.7438404634050924e-05 0.00024367590499443435 0.00035603646181176 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.2709673486131727 0.0001280827808278321 0.26523859280393214 0.2976439841044524 0.2971141834948167 0.0001854892539472579 7.635798728713546e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.761777237115672e-05" sigma-channel="0.5154850222483202" sigma-noise="0.15308884479350324" total="0.5377369325116874">
        <stand>9.734248627628939e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.0161466942476055e-08 1.4723636049583654e-07 2.0161466942453195e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00025479409249545024 0.23439619547268978 0.26615230132165085 0.28557289717989115 1.5610626538248863e-08 5.5901204922073524e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0005009623297416242" sigma-channel="0.5739524365623027" sigma-noise="0.14934059247053816" total="0.5930634560976686">
        <stand>8.71589003964418e-08 2.3869521271319666e-05 0.0 5.74301880958008e-05 0.0002436499803895526 0.00035828011636899706 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013624702454449747 0.28969962852631553 0.29052300964158206 0.29434935133806495 0.00018085271294384034 0.0002222270029551309</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.109988655294853e-05" sigma-channel="0.49572533092394516" sigma-noise="0.15527535281058666" total="0.519474774672751">
        <stand>9.84711387925824e-08 4.9989731515502807e-05 0.0 3.159076038999217e-06 2.5041381381899463e-08 1.0107676310181537e-05 2.6446792738490335e-07 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0002781860164598905 0.33368764117901867 0.2015706338239926 0.18891864925338467 1.9936482646474817e-07 4.218297890467388e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0005073541099138065" sigma-channel="0.5819744530379699" sigma-noise="0.15443319089880647" total="0.6021163773293534">
        <stand>7.764301113033635e-08 1.6247030392396213e-05 0.0 8.434805430051871e-05 0.00024367590499443435 0.00025276415438674356 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.2709673486131727 8.647110148012428e-05 4.3733674852015764e-05 0.36449126871341075 0.3638914528185701 0.0002710195646179836 5.2251124859418335e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005238038954649677" sigma-channel="0.4944584402415861" sigma-noise="0.15308884479350324" total="0.5176153184526829">
        <stand>1.3723328361921215e-07 1.7508016775510247e-05 0.0 0.00016556961396166283 2.016146694255683e-08 0.0004966393583551796 1.4723636049592113e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 9.306297992608708e-05 0.33156357567215183 0.18812725174857511 0.20191239243754494 1.1400221239423034e-07 0.0001487272859085491</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.0005088121211243204" sigma-channel="0.5753700729841192" sigma-noise="0.14934059247053816" total="0.5944355241192915">
        <stand>1.5223999852402727e-07 1.6244706261920795e-05 0.0 8.438632710657077e-05 0.0002436499803895526 0.00025253683694211466 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.27285575721868177 9.317837737058459e-05 3.264679567176534e-05 0.35582258960692453 0.3605421446207036 0.00026593858507836067 0.00015114477138370973</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.0004012790835310376" sigma-channel="0.4957253339343245" sigma-noise="0.15527535281058666" total="0.5194749300203548">
        <stand>9.84711387925824e-08 3.3746917457669215e-05 0.0 8.119698226893569e-05 0.0001722955370442938 0.0002537354093156903 0.00024336326507812386 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00018846527273275507 0.33368764117901867 0.2015706338239926 0.18891864925338467 0.00018345542157020074 0.0001059003558686026</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.000484858058004582" sigma-channel="0.5819744584612039" sigma-noise="0.15443319089880647" total="0.6021163640358358">
        <stand>7.764301113033635e-08 2.2979327801041887e-05 0.0 0.00011931182786389222 0.00017227348621354644 0.0002527925595767729 0.0003560080566217307 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00012315083786643954 4.3733674852015764e-05 0.36449126871341075 0.3638914528185701 0.00027099794221954873 3.69511787462354e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00040087817493127435" sigma-channel="0.4944584839117109" sigma-noise="0.15308884479350324" total="0.5176152503701839">
        <stand>1.3723328361921215e-07 3.375131223248847e-05 0.0 8.121105553680429e-05 0.00017225543989187652 0.0002529765742201679 0.0002435155477745157 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00018076468497567382 0.33156357567215183 0.18812725174857511 0.20191239243754494 0.0001885492897622714 7.576249914711452e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.0004863851805971241" sigma-channel="0.5753700709149884" sigma-noise="0.14934059247053816" total="0.5944355033430574">
        <stand>1.5223999852402727e-07 2.2975638785402787e-05 0.0 0.00011930212871699024 0.00017231909106049762 0.000252517417979844 0.0003582606974067264 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013313947336032912 3.264679567176534e-05 0.35582258960692453 0.3605421446207036 0.00026592417107346893 0.00010689933110898839</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005244924536026906" sigma-channel="0.49572530613642724" sigma-noise="0.15527535281058666" total="0.5194750132844125">
        <stand>9.84711387925824e-08 1.749938126213035e-05 0.0 0.0001655775647093384 2.5041381381920566e-08 0.0004973631423211991 2.6446792738487344e-07 0.0</stand>
        <channel-parameters>0.24098777558792148 9.871844524295448e-05 0.33368764117901867 0.2015706338239926 0.18891864925338467 1.9936482646472567e-07 0.0002075676322410426</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005073853117957283" sigma-channel="0.5819744536554361" sigma-noise="0.15443319089880647" total="0.6021163779524562">
        <stand>7.764301113033635e-08 1.6239161661485713e-05 0.0 8.436699109387155e-05 0.00024367590499443435 0.00025282096476680215 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.2709673486131727 9.052419275648447e-05 4.3733674852015764e-05 0.36449126871341075 0.3638914528185701 0.0002710195646179836 5.226376392501318e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.094753315873499e-05" sigma-channel="0.4944584819947767" sigma-noise="0.15308884479350324" total="0.5176150958119743">
        <stand>1.3723328361921215e-07 4.999080577367814e-05 0.0 3.127757871655077e-06 2.0161466942535734e-08 9.31379008515624e-06 1.4723636049589133e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00026844586250989323 0.33156357567215183 0.18812725174857511 0.20191239243754494 1.1400221239420725e-07 2.7891757767872715e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0005087908707331466" sigma-channel="0.5753700731652475" sigma-noise="0.14934059247053816" total="0.5944355242764212">
        <stand>1.5223999852402727e-07 1.6250085651691182e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.0002524979990175732 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.27285575721868177 9.433020923066438e-05 3.264679567176534e-05 0.35582258960692453 0.3605421446207036 0.00026593858507836067 0.0001511198040684146</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.0004016046491832017" sigma-channel="0.4957253340689712" sigma-noise="0.15527535281058666" total="0.5194749304004376">
        <stand>9.84711387925824e-08 3.374219531996394e-05 0.0 8.122150640140348e-05 0.0001722955370442938 0.00025373540931569033 0.00024389220093289364 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00018843918897008995 0.33368764117901867 0.2015706338239926 0.18891864925338467 0.00018385415122313021 0.00010588557426290742</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0004849040596824055" sigma-channel="0.5819744593523231" sigma-noise="0.15443319089880647" total="0.6021163649341903">
        <stand>7.764301113033635e-08 2.2971459070131394e-05 0.0 0.00011933076465724509 0.00017227348621354642 0.0002527925595767729 0.0003560648670017893 0.0</stand>
        <channel-parameters>0.2709673486131727 0.0001272039291427998 4.3733674852015764e-05 0.36449126871341075 0.3638914528185701 0.0002710411870164185 3.6938539680640574e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.0004010608008950763" sigma-channel="0.4944584839898952" sigma-noise="0.15308884479350324" total="0.5176152505863412">
        <stand>1.3723328361921215e-07 3.374751031669992e-05 0.0 8.123080055320347e-05 0.00017225543989187652 0.00025297657422016786 0.0002438100204955076 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00018074415746030645 0.33156357567215183 0.18812725174857511 0.20191239243754494 0.00018877729418705988 7.575396253822186e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.0004864167098159399" sigma-channel="0.575370070658296" sigma-noise="0.14934059247053816" total="0.594435503120397">
        <stand>1.5223999852402727e-07 2.2970259395632387e-05 0.0 0.00011931507469183737 0.00017231909106049764 0.000252517417979844 0.00035829953533126783 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013198764150024937 3.264679567176534e-05 0.35582258960692453 0.3605421446207036 0.00026595299908325245 0.00010687436379369324</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005244924536026906" sigma-channel="0.495725305474589" sigma-noise="0.15527535281058666" total="0.5194750126528326">
        <stand>9.84711387925824e-08 1.749938126213035e-05 0.0 0.00016557756470933835 2.504138138186963e-08 0.0004973631423211991 2.644679273848594e-07 0.0</stand>
        <channel-parameters>0.24098777558792148 9.533704146125445e-05 0.33368764117901867 0.2015706338239926 0.18891864925338467 1.9936482646471506e-07 0.00020756763224104256</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005073853117957283" sigma-channel="0.5819744531175773" sigma-noise="0.15443319089880647" total="0.6021163774325898">
        <stand>7.764301113033638e-08 1.623916166148571e-05 0.0 8.436699109387158e-05 0.00024367590499443435 0.00025282096476680215 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.2709673486131727 8.699764008009797e-05 4.37336748520942e-05 0.36449126871341075 0.3638914528185701 0.0002710195646179836 5.2263763925013157e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.094753315873501e-05" sigma-channel="0.49445848414508425" sigma-noise="0.15308884479350324" total="0.5176150978660833">
        <stand>1.3723328361921215e-07 4.999080577367814e-05 0.0 3.12775787165511e-06 2.016146694252699e-08 9.313790085156339e-06 1.4723636049587722e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 0.000272377783016046 0.33156357567215183 0.18812725174857511 0.20191239243754494 1.1400221239419633e-07 2.789175776787301e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0005087908707331466" sigma-channel="0.5753700727922423" sigma-noise="0.14934059247053816" total="0.5944355239153795">
        <stand>1.5223999852402727e-07 1.6250085651691186e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.0002524979990175732 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.27285575721868177 9.202693279789557e-05 3.264679567178003e-05 0.35582258960692453 0.3605421446207036 0.00026593858507836067 0.0001511198040684145</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00040127908353103766" sigma-channel="0.49572533266031205" sigma-noise="0.15527535281058666" total="0.5194749288045882">
        <stand>9.84711387925824e-08 3.3746917457669215e-05 0.0 8.119698226893572e-05 0.00017229553704429376 0.0002537354093156903 0.00024336326507812391 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00018508386895105502 0.33368764117901867 0.2015706338239926 0.18891864925338467 0.00018345542157020077 0.0001059003558686026</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.000484858058004582" sigma-channel="0.5819744592181378" sigma-noise="0.15443319089880647" total="0.6021163647674489">
        <stand>7.764301113033638e-08 2.2979327801041887e-05 0.0 0.00011931182786389218 0.0001722734862135465 0.0002527925595767729 0.0003560080566217307 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00012667739054282609 4.37336748520942e-05 0.36449126871341075 0.3638914528185701 0.00027099794221954873 3.6951178746235416e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00040087817493127446" sigma-channel="0.49445848536478004" sigma-noise="0.15308884479350324" total="0.5176152517582464">
        <stand>1.3723328361921215e-07 3.375131223248847e-05 0.0 8.12110555368043e-05 0.00017225543989187657 0.0002529765742201679 0.0002435155477745158 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00018469660548182663 0.33156357567215183 0.18812725174857511 0.20191239243754494 0.00018854928976227146 7.576249914711455e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.0004863851805971241" sigma-channel="0.575370070386625" sigma-noise="0.14934059247053816" total="0.5944355028316404">
        <stand>1.5223999852402727e-07 2.2975638785402787e-05 0.0 0.00011930212871699026 0.0001723190910604976 0.000252517417979844 0.0003582606974067264 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013083619692756036 3.264679567178003e-05 0.35582258960692453 0.3605421446207036 0.00026592417107346893 0.00010689933110898843</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.109988655294852e-05" sigma-channel="0.4957253290379364" sigma-noise="0.15527535281058666" total="0.5194747728729673">
        <stand>9.84711387925824e-08 4.9989731515502807e-05 0.0 3.1590760389992e-06 2.504138138184853e-08 1.0107676310181486e-05 2.644679273848296e-07 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0002748046126781905 0.33368764117901867 0.2015706338239926 0.18891864925338467 1.9936482646469256e-07 4.218297890467368e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0005073541099138065" sigma-channel="0.581974453572638" sigma-noise="0.15443319089880647" total="0.6021163778461359">
        <stand>7.764301113033638e-08 1.624703039239622e-05 0.0 8.434805430051873e-05 0.00024367590499443435 0.00025276415438674356 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.2709673486131727 8.999765415651079e-05 4.37336748520942e-05 0.36449126871341075 0.3638914528185701 0.0002710195646179836 5.225112485941834e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.0005238038954649678" sigma-channel="0.4944584409972537" sigma-noise="0.15308884479350324" total="0.5176153191745438">
        <stand>1.3723328361921215e-07 1.7508016775510247e-05 0.0 0.00016556961396166288 2.0161466942548086e-08 0.0004966393583551796 1.4723636049584736e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 9.699490043223985e-05 0.33156357567215183 0.18812725174857511 0.20191239243754494 1.1400221239417322e-07 0.00014872728590854912</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.0005088121211243204" sigma-channel="0.5753700733617337" sigma-noise="0.14934059247053816" total="0.5944355244847946">
        <stand>1.5223999852402727e-07 1.624470626192079e-05 0.0 8.438632710657074e-05 0.0002436499803895526 0.00025253683694211466 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.27285575721868177 9.548165380335336e-05 3.264679567178003e-05 0.35582258960692453 0.3605421446207036 0.00026593858507836067 0.00015114477138370984</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00040160464918320157" sigma-channel="0.4957253327951367" sigma-noise="0.15527535281058666" total="0.5194749291848408">
        <stand>9.84711387925824e-08 3.3742195319963955e-05 0.0 8.122150640140342e-05 0.00017229553704429376 0.0002537354093156902 0.0002438922009328936 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00018505778518838992 0.33368764117901867 0.2015706338239926 0.18891864925338467 0.0001838541512231302 0.00010588557426290738</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0004849040596824055" sigma-channel="0.5819744585921985" sigma-noise="0.15443319089880647" total="0.6021163641994933">
        <stand>7.764301113033638e-08 2.297145907013138e-05 0.0 0.00011933076465724505 0.00017227348621354652 0.0002527925595767729 0.0003560648670017893 0.0</stand>
        <channel-parameters>0.2709673486131727 0.0001236773764664132 4.37336748520942e-05 0.36449126871341075 0.3638914528185701 0.0002710411870164185 3.693853968064059e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00040106080089507634" sigma-channel="0.49445848544280113" sigma-noise="0.15308884479350324" total="0.5176152519742478">
        <stand>1.3723328361921215e-07 3.3747510316699916e-05 0.0 8.123080055320346e-05 0.00017225543989187657 0.00025297657422016797 0.00024381002049550748 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00018467607796645918 0.33156357567215183 0.18812725174857511 0.20191239243754494 0.0001887772941870598 7.575396253822192e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0004864167098159399" sigma-channel="0.5753700711912688" sigma-noise="0.14934059247053816" total="0.5944355036362756">
        <stand>1.5223999852402727e-07 2.29702593956324e-05 0.0 0.00011931507469183741 0.00017231909106049756 0.000252517417979844 0.00035829953533126783 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013429091793301821 3.264679567178003e-05 0.35582258960692453 0.3605421446207036 0.00026595299908325245 0.00010687436379369313</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0005096304118519795" sigma-channel="0.535725125878642" sigma-noise="0.15527535281058666" total="0.557774242334025">
        <stand>3.189691947232848e-08 1.6241706677935874e-05 0.0 8.437666750129609e-05 0.00024362773300550872 0.0002537604506970722 0.00035859601501576086 0.0</stand>
        <channel-parameters>0.24098777558792148 9.128674911849062e-05 3.429822780069061e-05 0.3491800707073267 0.32710776177318246 0.00027032174756116896 0.0001016855514292728</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236463301799514" sigma-channel="0.5500726022661357" sigma-noise="0.15443319089880647" total="0.5713403122662576">
        <stand>2.700215920035047e-07 1.750813260060889e-05 0.0 0.00016558282436200656 2.840519002927512e-08 0.0004964684645712072 5.124918186932785e-07 0.0</stand>
        <channel-parameters>0.2709673486131727 9.616312465693871e-05 0.37517238178387885 0.21047021549827277 0.21001075091706303 3.901154080279741e-07 0.00010646999751946608</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0005094727819541435" sigma-channel="0.5356684233354946" sigma-noise="0.15308884479350324" total="0.557114991470755">
        <stand>1.647773213396324e-08 1.6244187037313205e-05 0.0 8.434196542767813e-05 0.00024366278413501165 0.0002529564127532254 0.0003589241917319956 0.0</stand>
        <channel-parameters>0.24164899454120994 8.973235632533682e-05 2.743466998455367e-05 0.3259589041279125 0.34971005798338917 0.0002779079284589622 7.29627865785853e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.088480337221428e-05" sigma-channel="0.5725323500628793" sigma-noise="0.14934059247053816" total="0.5916890289816416">
        <stand>4.96369983587912e-08 4.999503380148193e-05 0.0 3.1631939892963266e-06 1.9418962270732205e-08 8.867437590291366e-06 1.0581695791577935e-06 0.0</stand>
        <channel-parameters>0.27285575721868177 0.0002875334599481537 0.4096197837099572 0.20549794659941278 0.20814699529806988 7.85441635740573e-07 5.500332422463039e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00048727600859758903" sigma-channel="0.5357251286804161" sigma-noise="0.15527535281058666" total="0.5577742250481006">
        <stand>3.189691947232848e-08 2.2967383009663097e-05 0.0 0.00011930605490789863 0.00017229553704429376 0.0002537354093156903 0.00035862105639714275 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00012843749654452142 3.429822780069061e-05 0.3491800707073267 0.32710776177318246 0.00027034062459742434 7.189427606408904e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00040056151174204356" sigma-channel="0.5500726483610289" sigma-noise="0.15443319089880647" total="0.5713402570934661">
        <stand>2.700215920035047e-07 3.374855039632896e-05 0.0 8.123921089434688e-05 0.00017227348621354644 0.0002527925595767729 0.00024316341317574106 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00018464617990426638 0.37517238178387885 0.21047021549827277 0.21001075091706303 0.0001850991385392299 5.420824648172216e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0004871092880166559" sigma-channel="0.5356684272354436" sigma-noise="0.15308884479350324" total="0.5571149752183668">
        <stand>1.647773213396324e-08 2.297136377501057e-05 0.0 0.0001193215918305391 0.00017225543989187657 0.0002529765742201679 0.0003589443531989382 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012200242863924801 2.743466998455367e-05 0.3259589041279125 0.34971005798338917 0.0002779235390855005 5.15786160794343e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.0004000577141931472" sigma-channel="0.5725323603638176" sigma-noise="0.14934059247053816" total="0.5916891720062066">
        <stand>4.96369983587912e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.00017231909106049762 0.000252517417979844 0.00024259181081039485 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00019376860129999217 0.4096197837099572 0.20549794659941278 0.20814699529806988 0.00018006727130809977 0.00015662410124097357</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.0005096029332663284" sigma-channel="0.5357251253542687" sigma-noise="0.15527535281058666" total="0.5577742418052744">
        <stand>3.189691947232848e-08 1.6248643575436583e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.0002537103679343084 0.00035859601501576086 0.0</stand>
        <channel-parameters>0.24098777558792148 8.818082209844538e-05 3.429822780069061e-05 0.3491800707073267 0.32710776177318246 0.00027032174756116896 0.00010166378292130242</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.091849431598704e-05" sigma-channel="0.5500726513834111" sigma-noise="0.15443319089880647" total="0.5713401218572489">
        <stand>2.700215920035047e-07 4.9994324654490814e-05 0.0 3.1322210323836914e-06 2.8405190029296216e-08 9.11665458233849e-06 5.124918186932488e-07 0.0</stand>
        <channel-parameters>0.2709673486131727 0.0002731584188935474 0.37517238178387885 0.21047021549827277 0.21001075091706303 3.901154080279514e-07 1.955108735034539e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.000509494850912396" sigma-channel="0.5356684226689875" sigma-noise="0.15308884479350324" total="0.5571149908500879">
        <stand>1.647773213396324e-08 1.62386019608547e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.0002529967356871105 0.0003589241917319956 0.0</stand>
        <channel-parameters>0.24164899454120994 8.56505262584693e-05 2.743466998455367e-05 0.3259589041279125 0.34971005798338917 0.0002779079284589622 7.297532355317655e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005233657170335043" sigma-channel="0.5725323692918968" sigma-noise="0.14934059247053816" total="0.5916892768659222">
        <stand>4.96369983587912e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270711102e-08 0.0004961673983693967 1.0581695791577637e-06 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00010002487334690475 0.4096197837099572 0.20549794659941278 0.20814699529806988 7.854416357405508e-07 0.00030776490787458733</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00048723538984443064" sigma-channel="0.53572512792866" sigma-noise="0.15527535281058666" total="0.5577742242905783">
        <stand>3.189691947232848e-08 2.2974319907163813e-05 0.0 0.00011928936065364405 0.00017229553704429374 0.0002537354093156903 0.00035857097363437896 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00012533156952447623 3.429822780069061e-05 0.3491800707073267 0.32710776177318246 0.00027030287052491354 7.191604457205942e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0004011793797902352" sigma-channel="0.5500726486347753" sigma-noise="0.15443319089880647" total="0.5713402577905384">
        <stand>2.700215920035047e-07 3.3753906858770756e-05 0.0 8.121139243527599e-05 0.00017227348621354644 0.00025279255957677283 0.0002441883968131276 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00018467536364621986 0.37517238178387885 0.21047021549827277 0.21001075091706303 0.00018587936935528585 5.421685977277844e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00048707654627061877" sigma-channel="0.5356684281656718" sigma-noise="0.15308884479350324" total="0.5571149760841587">
        <stand>1.647773213396324e-08 2.297694885146907e-05 0.0 0.0001193081508525774 0.0001722554398918766 0.0002529765742201679 0.0003589040302650531 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012608425870611555 2.743466998455367e-05 0.3259589041279125 0.34971005798338917 0.00027789231783242386 5.1591153054025516e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00040134103291698136" sigma-channel="0.5725323608718446" sigma-noise="0.14934059247053816" total="0.5916891733668651">
        <stand>4.96369983587912e-08 3.374946879426568e-05 0.0 8.120715120548583e-05 0.00017231909106049762 0.000252517417979844 0.0002447081499687104 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00019378973199506624 0.4096197837099572 0.20549794659941278 0.20814699529806988 0.00018163815457958093 0.00015664113905607685</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.0005096029332663284" sigma-channel="0.5357251259215221" sigma-noise="0.15527535281058666" total="0.5577742423501039">
        <stand>3.189691947232849e-08 1.6248643575436586e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.0002537103679343084 0.00035859601501576086 0.0</stand>
        <channel-parameters>0.24098777558792148 9.156222588014547e-05 3.429822780070258e-05 0.34918007070732676 0.3271077617731824 0.00027032174756116896 0.00010166378292130238</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.091849431598706e-05" sigma-channel="0.5500726496434787" sigma-noise="0.15443319089880647" total="0.5713401201820835">
        <stand>2.700215920035047e-07 4.9994324654490814e-05 0.0 3.1322210323837245e-06 2.8405190029245275e-08 9.116654582338588e-06 5.124918186933221e-07 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00026963186621716093 0.37517238178387885 0.21047021549827274 0.2100107509170631 3.9011540802800727e-07 1.9551087350345604e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0005094948509123961" sigma-channel="0.5356684233121113" sigma-noise="0.15308884479350324" total="0.5571149914684541">
        <stand>1.6477732133963258e-08 1.6238601960854697e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.00025299673568711053 0.0003589241917319956 0.0</stand>
        <channel-parameters>0.24164899454120994 8.958244676462204e-05 2.743466998462298e-05 0.32595890412791256 0.3497100579833891 0.0002779079284589622 7.297532355317653e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005233657170335042" sigma-channel="0.5725323696989262" sigma-noise="0.14934059247053816" total="0.5916892772597735">
        <stand>4.963699835879117e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270702367e-08 0.0004961673983693965 1.0581695791578376e-06 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00010232814977967358 0.4096197837099572 0.20549794659941273 0.20814699529806993 7.854416357406056e-07 0.00030776490787458733</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00048727600859758903" sigma-channel="0.5357251278804124" sigma-noise="0.15527535281058666" total="0.5577742242797213">
        <stand>3.189691947232849e-08 2.296738300966309e-05 0.0 0.00011930605490789863 0.0001722955370442938 0.0002537354093156903 0.00035862105639714275 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0001250560927628214 3.429822780070258e-05 0.34918007070732676 0.3271077617731824 0.0002703406245974244 7.189427606408901e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.0004005615117420435" sigma-channel="0.5500726471885543" sigma-noise="0.15443319089880647" total="0.5713402559646359">
        <stand>2.700215920035047e-07 3.3748550396328966e-05 0.0 8.123921089434684e-05 0.0001722734862135465 0.0002527925595767729 0.000243163413175741 0.0</stand>
        <channel-parameters>0.2709673486131727 0.00018111962722787986 0.37517238178387885 0.21047021549827274 0.2100107509170631 0.00018509913853922988 5.420824648172216e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00048710928801665594" sigma-channel="0.5356684281453981" sigma-noise="0.15308884479350324" total="0.557114976093292">
        <stand>1.6477732133963258e-08 2.2971363775010566e-05 0.0 0.00011932159183053913 0.00017225543989187652 0.0002529765742201679 0.00035894435319893823 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001259343491454008 2.743466998462298e-05 0.32595890412791256 0.3497100579833891 0.00027792353908550054 5.1578616079434294e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.0004000577141931471" sigma-channel="0.5725323611479746" sigma-noise="0.14934059247053816" total="0.5916891727649753">
        <stand>4.963699835879117e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.0001723190910604976 0.000252517417979844 0.0002425918108103948 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00019607187773276104 0.4096197837099572 0.20549794659941273 0.20814699529806993 0.00018006727130809975 0.00015662410124097357</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0005096304118519796" sigma-channel="0.5357251253131273" sigma-noise="0.15527535281058666" total="0.5577742417908654">
        <stand>3.189691947232849e-08 1.6241706677935874e-05 0.0 8.43766675012961e-05 0.00024362773300550872 0.00025376045069707223 0.00035859601501576086 0.0</stand>
        <channel-parameters>0.24098777558792148 8.790534533679056e-05 3.429822780070258e-05 0.34918007070732676 0.3271077617731824 0.00027032174756116896 0.00010168555142927282</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236463301799516" sigma-channel="0.550072601660932" sigma-noise="0.15443319089880647" total="0.571340311683582">
        <stand>2.700215920035047e-07 1.750813260060889e-05 0.0 0.00016558282436200664 2.8405190029224178e-08 0.0004964684645712073 5.124918186932924e-07 0.0</stand>
        <channel-parameters>0.2709673486131727 9.263657198055222e-05 0.37517238178387885 0.21047021549827274 0.2100107509170631 3.901154080279846e-07 0.00010646999751946609</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0005094727819541435" sigma-channel="0.5356684226912705" sigma-noise="0.15308884479350324" total="0.5571149908513309">
        <stand>1.6477732133963258e-08 1.6244187037313205e-05 0.0 8.434196542767812e-05 0.00024366278413501165 0.00025295641275322535 0.0003589241917319956 0.0</stand>
        <channel-parameters>0.24164899454120994 8.580043581918406e-05 2.743466998462298e-05 0.32595890412791256 0.3497100579833891 0.0002779079284589622 7.296278657858533e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.088480337221426e-05" sigma-channel="0.5725323512242487" sigma-noise="0.14934059247053816" total="0.5916890301054102">
        <stand>4.963699835879117e-08 4.999503380148193e-05 0.0 3.163193989296294e-06 1.941896227072347e-08 8.867437590291268e-06 1.0581695791578077e-06 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00028983673638092257 0.4096197837099572 0.20549794659941273 0.20814699529806993 7.854416357405834e-07 5.500332422462978e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00048723538984443064" sigma-channel="0.5357251287304026" sigma-noise="0.15527535281058666" total="0.5577742250606276">
        <stand>3.189691947232849e-08 2.297431990716381e-05 0.0 0.000119289360653644 0.00017229553704429382 0.0002537354093156903 0.0003585709736343789 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00012871297330617628 3.429822780070258e-05 0.34918007070732676 0.3271077617731824 0.0002703028705249135 7.191604457205947e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0004011793797902354" sigma-channel="0.5500726474621138" sigma-noise="0.15443319089880647" total="0.5713402566615282">
        <stand>2.700215920035047e-07 3.3753906858770735e-05 0.0 8.121139243527604e-05 0.0001722734862135465 0.00025279255957677294 0.00024418839681312766 0.0</stand>
        <channel-parameters>0.2709673486131727 0.0001811488109698333 0.37517238178387885 0.21047021549827274 0.2100107509170631 0.00018587936935528587 5.4216859772778455e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00048707654627061877" sigma-channel="0.535668427254617" sigma-noise="0.15308884479350324" total="0.5571149752081757">
        <stand>1.6477732133963258e-08 2.2976948851469084e-05 0.0 0.00011930815085257744 0.00017225543989187652 0.0002529765742201679 0.0003589040302650531 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001221523381999628 2.743466998462298e-05 0.32595890412791256 0.3497100579833891 0.00027789231783242386 5.1591153054025476e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00040134103291698136" sigma-channel="0.5725323616560865" sigma-noise="0.14934059247053816" total="0.591689174125716">
        <stand>4.963699835879117e-08 3.3749468794265687e-05 0.0 8.120715120548582e-05 0.0001723190910604976 0.00025251741797984394 0.00024470814996871047 0.0</stand>
        <channel-parameters>0.27285575721868177 0.0001960930084278351 0.4096197837099572 0.20549794659941273 0.20814699529806993 0.00018163815457958096 0.00015664113905607675</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.0127433541032855" sigma-channel="1.2639565045495298" sigma-noise="0.15527535281058666" total="1.6270665572937975">
        <stand>8.832221788616839e-08 2.386442788597119e-05 1.007717277223307 5.743184568143127e-05 1.7798176697657218e-20 0.00021328370317146665 1.0449252125721334e-20 0.10077172772233069</stand>
        <channel-parameters>0.2409877755879214 0.7634678352564896 0.2359866450043379 0.2850737828323284 0.26708544979908105 1.3416864735938888e-20 0.8650643942308032</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.307382395674207" sigma-channel="1.0417602441539093" sigma-noise="0.15443319089880647" total="2.536361081671544">
        <stand>3.922760557114699e-08 2.3861373654450037e-05 1.0077552436985708 5.7424495404515504e-05 1.4175268795111327e-20 2.073231096256835 1.4175268795111327e-20 0.1007755243698571</stand>
        <channel-parameters>0.27096734861317273 0.7529535558528017 0.26523859280393214 0.2976439841044525 0.2971141834948168 1.0790398145303292e-20 0.44461416373503954</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.0125064509986552" sigma-channel="1.0990036189602492" sigma-noise="0.15308884479350324" total="1.5021366323346974">
        <stand>9.734248627628942e-09 2.3858874082206396e-05 1.0074815576930236 5.7418479963958854e-05 1.940575394776819e-20 0.00017165455874032458 1.940575394776819e-20 0.10074815576930238</stand>
        <channel-parameters>0.24164899454120997 0.7460906087878414 0.23439619547268972 0.26615230132165096 0.2855728971798912 9.335365385798897e-21 0.6208325199672907</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.3071561183299822" sigma-channel="1.6183756501085655" sigma-noise="0.14934059247053816" total="2.8221289325208447">
        <stand>8.71589003964418e-08 2.3867690321729908e-05 1.00768691653008 5.743969702016586e-05 7.516266063639025e-21 2.0730128073688108 2.1879432224104508e-20 0.10076869165300799</stand>
        <channel-parameters>0.27285575721868177 0.7976771241763482 0.2896996285263156 0.29052300964158223 0.29434935133806517 1.6240324210466677e-20 1.2858575549609157</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.0127433193860562" sigma-channel="1.2635940628958076" sigma-noise="0.15527535281058666" total="1.6267849956085387">
        <stand>8.832221788616839e-08 2.3864427885971186e-05 1.0077172427890755 5.743184568143125e-05 1.0449252125721334e-20 0.0002127547673166969 1.0449252125721334e-20 0.10077172427890754</stand>
        <channel-parameters>0.2409877755879214 0.7632069191722297 0.2359866450043379 0.2850737828323284 0.26708544979908105 7.876998006260895e-21 0.8647650840298994</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.3065947741235373" sigma-channel="1.04150481534966" sigma-noise="0.15443319089880647" total="2.5355396551546434">
        <stand>3.922760557114699e-08 2.3861373654450037e-05 1.00742016663731 5.7424495404515504e-05 5.225803487604401e-22 2.0725190233332125 5.225803487604401e-22 0.10074201666373099</stand>
        <channel-parameters>0.27096734861317273 0.7526903080020514 0.26523859280393214 0.2976439841044525 0.2971141834948168 3.9779492773930955e-22 0.4444614563737564</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125064788109437" sigma-channel="1.0987100018869087" sigma-noise="0.15308884479350324" total="1.5019218462625399">
        <stand>9.734248627628942e-09 2.3858874082206396e-05 1.0074815854169183 5.7418479963958854e-05 1.940575394776819e-20 0.0001713600860193328 1.940575394776819e-20 0.10074815854169183</stand>
        <channel-parameters>0.24164899454120997 0.7458369711312085 0.23439619547268972 0.26615230132165096 0.2855728971798912 1.5025492859047748e-20 0.6206175477883132</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.3066601592203857" sigma-channel="1.6178859435637565" sigma-noise="0.14934059247053816" total="2.821442650325406">
        <stand>8.71589003964418e-08 2.3867690321729908e-05 1.008021957942595 5.743969702016586e-05 7.516266063639025e-21 2.0722962471360735 7.516266063639025e-21 0.1008021957942595</stand>
        <channel-parameters>0.27285575721868177 0.7974000447050887 0.2896996285263156 0.29052300964158223 0.29434935133806517 5.579056918631805e-21 1.28541308391719</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.038230022499618" sigma-channel="3.4992275996768156" sigma-noise="0.15527535281058666" total="4.636760280535155">
        <stand>8.83222178861684e-08 2.386442788597119e-05 3.0231517972351294 5.743184568143125e-05 2.0324369519260175e-20 0.0006393221736596303 2.0324369519260175e-20 0.3023151797235129</stand>
        <channel-parameters>0.24098777558792142 2.2901425896852095 0.23598664500433797 0.28507378283232837 0.267085449799081 2.3630994018782686e-20 2.5948938724915056</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359560821399" sigma-channel="2.683399772354823" sigma-noise="0.15443319089880647" total="7.424937852864419">
        <stand>3.9227605571146986e-08 2.386137365445003e-05 3.022930648590635 5.74244954045155e-05 1.56774104628132e-21 6.218981215846882 1.56774104628132e-21 0.3022930648590636</stand>
        <channel-parameters>0.27096734861317273 2.2585974197076544 0.26523859280393214 0.2976439841044524 0.2971141834948167 1.1933847832179286e-21 1.333689783843835</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.037519375717513" sigma-channel="2.9567797668470566" sigma-noise="0.15308884479350324" total="4.241757506257949">
        <stand>9.734248627628942e-09 2.3858874082206396e-05 3.022444700803416 5.7418479963958834e-05 2.5147101269593102e-20 0.0005146692034999819 2.5147101269593102e-20 0.30224447008034155</stand>
        <channel-parameters>0.24164899454120994 2.2380181887068917 0.23439619547268983 0.26615230132165085 0.2855728971798911 1.9470904947523415e-20 1.8622825877228946</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972341016275" sigma-channel="4.575164730305821" sigma-noise="0.14934059247053816" total="8.297848701145742">
        <stand>8.715890039644182e-08 2.3867690321729908e-05 3.0233957964459917 5.743969702016585e-05 5.020244751094239e-22 6.218321861873695 1.1525411333013249e-20 0.3023395796445991</stand>
        <channel-parameters>0.27285575721868177 2.392754293057785 0.28969962852631553 0.2905230096415821 0.29434935133806506 8.554902832483486e-21 3.8571281938390216</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.038229987783514" sigma-channel="3.4988348811450596" sigma-noise="0.15527535281058666" total="4.636463891736334">
        <stand>8.83222178861684e-08 2.386442788597119e-05 3.023151762802017 5.743184568143125e-05 2.583606294821209e-20 0.0006387932378048604 3.1347756377164e-20 0.3023151762802017</stand>
        <channel-parameters>0.24098777558792142 2.2898816736009477 0.23598664500433797 0.28507378283232837 0.267085449799081 2.3630994018782686e-20 2.5945945622906015</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.920571944073247" sigma-channel="2.683102301546601" sigma-noise="0.15443319089880647" total="7.424096147283493">
        <stand>3.9227605571146986e-08 2.3861373654450026e-05 3.0225955824170065 5.742449540451552e-05 1.56774104628132e-21 6.218269142923258 9.455645811622505e-21 0.30225955824170075</stand>
        <channel-parameters>0.27096734861317273 2.2583341718569043 0.26523859280393214 0.2976439841044524 0.2971141834948167 7.19776002156402e-21 1.333537076482552</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.037519403528897" sigma-channel="2.956452389420799" sigma-noise="0.15308884479350324" total="4.241529329396026">
        <stand>9.734248627628942e-09 2.3858874082206396e-05 3.02244472852641 5.741847996395885e-05 1.9635407840641187e-20 0.0005143747307789902 1.9635407840641187e-20 0.30224447285264094</stand>
        <channel-parameters>0.24164899454120994 2.2377645510502586 0.23439619547268983 0.26615230132165085 0.2855728971798911 1.9470904947523415e-20 1.8620676155439169</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920476377098869" sigma-channel="4.57464510688916" sigma-noise="0.14934059247053816" total="8.297148531424991">
        <stand>8.715890039644182e-08 2.3867690321729908e-05 3.023730826972032 5.743969702016585e-05 1.05213623827944e-20 6.217605301640956 5.020244751094239e-22 0.30237308269720325</stand>
        <channel-parameters>0.27285575721868177 2.3924772135865253 0.28969962852631553 0.2905230096415821 0.29434935133806506 3.726349090715536e-22 3.856683722795296</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.076460026684452" sigma-channel="6.9409312976733615" sigma-noise="0.15527535281058666" total="9.226267076673322">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 6.046303577251813 5.743184568143125e-05 2.4802620430283605e-20 0.0012783798793918754 2.4113658751664618e-20 0.6046303577251813</stand>
        <channel-parameters>0.24098777558792142 4.580154721328286 0.23598664500433802 0.28507378283232837 0.267085449799081 1.713896269494129e-20 5.189638089882559</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.842325304742076" sigma-channel="5.276268579462092" sigma-noise="0.15443319089880647" total="14.814615404234189">
        <stand>3.922760557114699e-08 2.3861373654450033e-05 6.045693745721053 5.74244954045155e-05 3.13548209256264e-21 12.43760639523195 3.13548209256264e-21 0.6045693745721054</stand>
        <channel-parameters>0.27096734861317273 4.517063215489935 0.26523859280393214 0.29764398410445236 0.29711418349481666 2.386769566435857e-21 2.6673032140070285</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.075038764387649" sigma-channel="5.845603150792858" sigma-noise="0.15308884479350324" total="8.432117668757488">
        <stand>9.734248627628937e-09 2.385887408220639e-05 6.04488941546985 5.741847996395885e-05 2.6180543787521586e-20 0.001029191170639468 2.3424697073045627e-20 0.604488941546985</stand>
        <channel-parameters>0.24164899454121 4.475909558585466 0.23439619547268978 0.26615230132165085 0.2855728971798911 1.9737629672831955e-20 3.7244576893563</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.841696697442774" sigma-channel="9.095906259422547" sigma-noise="0.14934059247053816" total="16.563525613732118">
        <stand>8.715890039644178e-08 2.3867690321729908e-05 6.046959126526451 5.743969702016585e-05 1.0019337907684977e-20 12.436285443631023 1.0040489502188477e-21 0.604695912652645</stand>
        <channel-parameters>0.27285575721868177 4.78537004637994 0.28969962852631553 0.29052300964158206 0.294349351338065 7.452698181431072e-22 7.714034152156178</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.0764599919721425" sigma-channel="6.94053533535969" sigma-noise="0.15527535281058666" total="9.225969174596509">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 6.046303542822478 5.743184568143126e-05 2.4113658751664618e-20 0.0012778509435371055 2.4113658751664618e-20 0.6046303542822477</stand>
        <channel-parameters>0.24098777558792142 4.579893805244028 0.23598664500433802 0.28507378283232837 0.267085449799081 1.6100237683126666e-20 5.1893387796816555</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.841537704203732" sigma-channel="5.275966012703305" sigma-noise="0.15443319089880647" total="14.813771734252729">
        <stand>3.922760557114699e-08 2.386137365445003e-05 6.04535871629423 5.742449540451552e-05 7.887904765341185e-21 12.436894322308332 3.13548209256264e-21 0.604535871629423</stand>
        <channel-parameters>0.27096734861317273 4.516799967639183 0.26523859280393214 0.29764398410445236 0.29711418349481666 2.386769566435857e-21 2.6671505066457457</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.0750387921959765" sigma-channel="5.84527197648758" sigma-noise="0.15308884479350324" total="8.431888104107951">
        <stand>9.734248627628937e-09 2.3858874082206396e-05 6.0448894431898035 5.7418479963958834e-05 2.962535218061653e-20 0.0010288966979184763 2.7558467144759564e-20 0.6044889443189801</stand>
        <channel-parameters>0.24164899454121 4.4756559209288325 0.23439619547268978 0.26615230132165085 0.2855728971798911 1.8670730771597794e-20 3.7242427171773227</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.841200717312026" sigma-channel="9.095383541627227" sigma-noise="0.14934059247053816" total="16.5628240852453">
        <stand>8.715890039644178e-08 2.3867690321729908e-05 6.047294120309598 5.743969702016585e-05 1.2027435808122673e-20 12.435568883398282 1.0040489502188477e-21 0.6047294120309599</stand>
        <channel-parameters>0.27285575721868177 4.785092966908681 0.28969962852631553 0.29052300964158206 0.294349351338065 7.452698181431072e-22 7.7135896811124525</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.127433365892658" sigma-channel="11.547601167902867" sigma-noise="0.15527535281058666" total="15.360211904421698">
        <stand>8.83222178861684e-08 2.386442788597119e-05 10.077172617272105 5.743184568143125e-05 2.2965389287299634e-21 0.002130456820368203 1.7224041965474727e-21 1.00771726172721</stand>
        <channel-parameters>0.2409877755879214 7.6335042301857285 0.23598664500433802 0.2850737828323284 0.26708544979908105 3.0296146177926522e-21 8.649297046403964</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.070279621694336" sigma-channel="8.76120863939416" sigma-noise="0.15443319089880647" total="24.678339252401305">
        <stand>3.922760557114699e-08 2.3861373654450033e-05 10.07604452283783 5.742449540451548e-05 5.369337170650023e-21 20.72910663441205 5.189920066842994e-21 1.0076044522837828</stand>
        <channel-parameters>0.27096734861317273 7.528350943199641 0.26523859280393214 0.2976439841044524 0.2971141834948167 3.950634352898362e-21 4.445454454224621</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125064616246398" sigma-channel="9.718287172146042" sigma-noise="0.15308884479350324" total="14.035151414853468">
        <stand>9.734248627628939e-09 2.3858874082206396e-05 10.074815701693337 5.741847996395885e-05 5.7413473218249085e-22 0.001715220460158783 1.7224041965474727e-21 1.0074815701693336</stand>
        <channel-parameters>0.24164899454120997 7.459764718423567 0.23439619547268983 0.26615230132165085 0.2855728971798911 4.445412088475666e-22 6.207357824867508</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.069329184426664" sigma-channel="15.140341551162697" sigma-noise="0.14934059247053816" total="27.594314521615914">
        <stand>8.71589003964418e-08 2.3867690321729908e-05 10.078376919022155 5.743969702016586e-05 3.0728683267262343e-21 20.726903552640792 7.307742739827676e-22 1.0078376919022154</stand>
        <channel-parameters>0.27285575721868177 7.975524384142818 0.2896996285263156 0.2905230096415821 0.29434935133806506 5.424277473285434e-22 12.856575429912391</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433331189343" sigma-channel="11.547204503120067" sigma-noise="0.15527535281058666" total="15.359913676507158">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 10.077172582851718 5.743184568143125e-05 4.0189431252774365e-21 0.0021299278845134328 1.1482694643649817e-21 1.0077172582851717</stand>
        <channel-parameters>0.2409877755879214 7.633243314101465 0.23598664500433802 0.2850737828323284 0.26708544979908105 8.656041765121863e-22 8.648997736203063</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.069492059582114" sigma-channel="8.76090495120019" sigma-noise="0.15443319089880647" total="24.67749519423593">
        <stand>3.922760557114699e-08 2.3861373654450033e-05 10.075709580520979 5.742449540451548e-05 3.2163319249656824e-21 20.728394561488425 3.3957490287727116e-21 1.007570958052098</stand>
        <channel-parameters>0.27096734861317273 7.52808769534889 0.26523859280393214 0.2976439841044524 0.2971141834948167 2.584888128161717e-21 4.445301746863338</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125064644047484" sigma-channel="9.717955170604787" sigma-noise="0.15308884479350324" total="14.034921550846835">
        <stand>9.734248627628939e-09 2.3858874082206396e-05 10.074815729406085 5.741847996395885e-05 1.7224041965474727e-21 0.001714925987437791 5.167212589642418e-21 1.0074815729406081</stand>
        <channel-parameters>0.24164899454120997 7.459511080766931 0.23439619547268983 0.26615230132165085 0.2855728971798911 1.3336236265426996e-21 6.2071428526885315</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.068833165862277" sigma-channel="15.139818166049164" sigma-noise="0.14934059247053816" total="27.593612673007843">
        <stand>8.71589003964418e-08 2.386769032172991e-05 10.078711825704593 5.743969702016586e-05 1.914927159109155e-21 20.726186992408053 7.404459772348652e-22 1.0078711825704594</stand>
        <channel-parameters>0.27285575721868177 7.975247304671554 0.2896996285263156 0.2905230096415821 0.29434935133806506 5.49606708595575e-22 12.856130958868667</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127421788576745" sigma-channel="1.2639585470222312" sigma-noise="0.15527535281058666" total="1.6270674124382158">
        <stand>8.832221788616839e-08 2.386442788597119e-05 1.0077161078101884 5.743184568143127e-05 3.1003275537854506e-21 0.00021328370317164617 2.538597576626495e-16 0.10077161078101883</stand>
        <channel-parameters>0.2409877755879214 0.7634712166602711 0.2359866450043379 0.2850737828323284 0.267085449799081 1.9137357089129678e-16 0.8650643942308032</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.307382395614063" sigma-channel="1.0417576952685754" sigma-noise="0.15443319089880647" total="2.53636003471356">
        <stand>3.922760557114694e-08 2.3861373654450033e-05 1.0077552435622257 5.742449540451548e-05 1.5220429492632207e-20 2.0732310962568357 2.890592814099374e-20 0.10077552435622256</stand>
        <channel-parameters>0.27096734861317273 0.7529500293001251 0.26523859280393214 0.29764398410445253 0.29711418349481683 2.2003566768936144e-20 0.44461416373503954</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.01250762641336" sigma-channel="1.0990062882627711" sigma-noise="0.15308884479350324" total="1.502139377550079">
        <stand>9.734248627628934e-09 2.3858874082206396e-05 1.0074827272743876 5.7418479963958854e-05 1.2056829375832309e-20 0.0001716545587401451 2.539128651253763e-16 0.10074827272743875</stand>
        <channel-parameters>0.24164899454120997 0.7460945407083476 0.23439619547268972 0.26615230132165074 0.2855728971798912 1.965940375631105e-16 0.6208325199672907</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.307156118371101" sigma-channel="1.618374514853649" sigma-noise="0.14934059247053816" total="2.8221282815322977">
        <stand>8.71589003964418e-08 2.3867690321729915e-05 1.0076869166232914 5.7439697020165866e-05 7.181583080232742e-21 2.0730128073688108 2.190176825183236e-20 0.1007686916623291</stand>
        <channel-parameters>0.27285575721868177 0.7976748208999156 0.2896996285263156 0.29052300964158206 0.294349351338065 1.6256903449276846e-20 1.2858575549609152</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.0127421441404454" sigma-channel="1.2635920205412199" sigma-noise="0.15527535281058666" total="1.6267826775829897">
        <stand>8.832221788616839e-08 2.386442788597119e-05 1.0077160733759571 5.743184568143126e-05 1.0449252125721334e-20 0.00021275476731687635 2.537506720635348e-16 0.1007716073375957</stand>
        <channel-parameters>0.2409877755879214 0.763203537768448 0.2359866450043379 0.2850737828323284 0.267085449799081 1.9126913574740058e-16 0.8647650840298994</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.3065947740633925" sigma-channel="1.0415073639744494" sigma-noise="0.15443319089880647" total="2.5355407019806933">
        <stand>3.922760557114694e-08 2.386137365445003e-05 1.0074201665009648 5.742449540451548e-05 1.4175268795111327e-20 2.0725190233332125 1.5253383368495513e-20 0.10074201665009645</stand>
        <channel-parameters>0.27096734861317273 0.7526938345547276 0.26523859280393214 0.29764398410445253 0.29711418349481683 1.1611067582822874e-20 0.4444614563737564</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.0125076542256481" sigma-channel="1.0987073327863197" sigma-noise="0.15308884479350324" total="1.501920686116335">
        <stand>9.734248627628934e-09 2.3858874082206396e-05 1.007482754998282 5.7418479963958854e-05 1.940575394776819e-20 0.0001713600860191534 2.5380785588286016e-16 0.1007482754998282</stand>
        <channel-parameters>0.24164899454120997 0.7458330392107021 0.23439619547268972 0.26615230132165074 0.2855728971798912 1.9649561613947163e-16 0.6206175477883132</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.3066601592615266" sigma-channel="1.6178870787703177" sigma-noise="0.14934059247053816" total="2.8214433013150937">
        <stand>8.71589003964418e-08 2.386769032172991e-05 1.0080219580358063 5.7439697020165866e-05 7.516266063639025e-21 2.0722962471360735 2.2236738582943958e-20 0.10080219580358063</stand>
        <channel-parameters>0.27285575721868177 0.7974023479815218 0.2896996285263156 0.29052300964158206 0.294349351338065 1.6505537408897965e-20 1.2854130839171898</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.03822649676278" sigma-channel="3.49922981270808" sigma-noise="0.15527535281058666" total="4.636759640413434">
        <stand>8.83222178861684e-08 2.386442788597119e-05 3.0231482889957744 5.743184568143127e-05 3.1347756377164e-20 0.0006393221736601686 7.614745508127983e-16 0.30231482889957745</stand>
        <channel-parameters>0.24098777558792142 2.2901459710889904 0.23598664500433797 0.2850737828323284 0.26708544979908094 5.740209950727562e-16 2.5948938724915056</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.921359560640965" sigma-channel="2.6833968040826166" sigma-noise="0.15443319089880647" total="7.424936779952276">
        <stand>3.9227605571146947e-08 2.3861373654450026e-05 3.0229306481816005 5.74244954045155e-05 1.56774104628132e-21 6.218981215846882 8.691506614388217e-20 0.30229306481816004</stand>
        <channel-parameters>0.27096734861317273 2.258593893154978 0.26523859280393214 0.29764398410445253 0.29711418349481683 6.616087370712137e-20 1.3336897838438355</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.0375229019616325" sigma-channel="2.9567827429608036" sigma-noise="0.15308884479350324" total="4.241762105942817">
        <stand>9.734248627628937e-09 2.3858874082206396e-05 3.022448209547507 5.741847996395885e-05 1.9635407840641187e-20 0.0005146692034994435 7.615956358278156e-16 0.3022448209547507</stand>
        <channel-parameters>0.24164899454120994 2.238022120627398 0.23439619547268983 0.26615230132165074 0.2855728971798912 5.896927599063531e-16 1.8622825877228946</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972341139652" sigma-channel="4.575163525721294" sigma-noise="0.14934059247053816" total="8.297848037079858">
        <stand>8.715890039644182e-08 2.3867690321729915e-05 3.0233957967256253 5.743969702016586e-05 5.020244751094239e-22 6.218321861873695 5.481679610707631e-20 0.3023395796725625</stand>
        <channel-parameters>0.27285575721868177 2.3927519897813534 0.2896996285263156 0.29052300964158206 0.29434935133806495 4.068855772121862e-20 3.8571281938390207</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.0382264620466755" sigma-channel="3.498832668119426" sigma-noise="0.15527535281058666" total="4.636459911330067">
        <stand>8.83222178861684e-08 2.386442788597119e-05 3.023148254562662 5.743184568143125e-05 2.583606294821209e-20 0.0006387932378053988 7.613512266723255e-16 0.30231482545626615</stand>
        <channel-parameters>0.24098777558792142 2.289878292197167 0.23598664500433797 0.2850737828323284 0.26708544979908094 5.739154346434305e-16 2.5945945622906015</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.9205719438928135" sigma-channel="2.6831052698032436" sigma-noise="0.15443319089880647" total="7.42409721985734">
        <stand>3.9227605571146947e-08 2.3861373654450026e-05 3.022595582007971 5.742449540451548e-05 1.2591127904185145e-20 6.218269142923259 9.005096874528185e-20 0.3022595582007972</stand>
        <channel-parameters>0.27096734861317273 2.25833769840958 0.26523859280393214 0.29764398410445253 0.29711418349481683 6.854794736549007e-20 1.333537076482552</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.037522929773016" sigma-channel="2.9564494133170545" sigma-noise="0.15308884479350324" total="4.241529780256153">
        <stand>9.734248627628937e-09 2.3858874082206396e-05 3.0224482372705013 5.7418479963958834e-05 3.0658794698545013e-20 0.0005143747307784518 7.614680056768514e-16 0.3022448237270501</stand>
        <channel-parameters>0.24164899454120994 2.2377606191297517 0.23439619547268983 0.26615230132165074 0.2855728971798912 5.89568199459634e-16 1.8620676155439169</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.92047637722227" sigma-channel="4.57464631147185" sigma-noise="0.14934059247053816" total="8.297149195676424">
        <stand>8.715890039644182e-08 2.3867690321729915e-05 3.0237308272516668 5.743969702016586e-05 5.020244751094239e-22 6.217605301640956 6.684507293287308e-20 0.30237308272516655</stand>
        <channel-parameters>0.27285575721868177 2.3924795168629585 0.2896996285263156 0.29052300964158206 0.29434935133806495 4.961671191705637e-20 3.8566837227952946</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.076452975210776" sigma-channel="6.9409335289813905" sigma-noise="0.15527535281058666" total="9.226264111159859">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 6.046296560773104 5.743184568143126e-05 2.824742882337855e-20 0.0012783798793929524 1.5228833057852886e-15 0.6046296560773103</stand>
        <channel-parameters>0.24098777558792142 4.580158102732069 0.23598664500433802 0.2850737828323284 0.26708544979908094 1.1480048557263398e-15 5.18963808988256</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325304381212" sigma-channel="5.276265560347451" sigma-noise="0.15443319089880647" total="14.814614328630773">
        <stand>3.922760557114696e-08 2.3861373654450026e-05 6.045693744902984 5.742449540451548e-05 3.13548209256264e-21 12.437606395231954 1.8544534328292913e-19 0.6045693744902984</stand>
        <channel-parameters>0.27096734861317273 4.517059688937256 0.2652385928039321 0.2976439841044525 0.2971141834948168 1.4116339641512494e-19 2.6673032140070294</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.075045816875888" sigma-channel="5.845606161418678" sigma-noise="0.15308884479350324" total="8.432124836952868">
        <stand>9.734248627628935e-09 2.3858874082206396e-05 6.044896432958033 5.741847996395885e-05 2.6869505466140573e-20 0.0010291911706383915 1.5231058404074825e-15 0.6044896432958031</stand>
        <channel-parameters>0.24164899454121 4.475913490505973 0.23439619547268978 0.26615230132165074 0.28557289717989115 1.1793076361929161e-15 3.7244576893563</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.841696697689542" sigma-channel="9.09590504766554" sigma-noise="0.14934059247053816" total="16.563524948498625">
        <stand>8.715890039644178e-08 2.3867690321729915e-05 6.046959127085718 5.7439697020165866e-05 2.3050822666026497e-20 12.436285443631023 9.901477690837241e-20 0.6046959127085718</stand>
        <channel-parameters>0.27285575721868177 4.7853677431035075 0.28969962852631564 0.290523009641582 0.2943493513380649 7.349514659011275e-20 7.714034152156177</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.076452940498466" sigma-channel="6.9405331040524105" sigma-noise="0.15527535281058666" total="9.225962851742375">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 6.0462965263437685 5.743184568143125e-05 2.5491582108902595e-20 0.0012778509435381828 1.522751369623833e-15 0.6046296526343767</stand>
        <channel-parameters>0.24098777558792142 4.5798904238402445 0.23598664500433802 0.2850737828323284 0.26708544979908094 1.147903839718941e-15 5.1893387796816555</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537703842866" sigma-channel="5.2759690318157535" sigma-noise="0.15443319089880647" total="14.813772809181113">
        <stand>3.922760557114696e-08 2.3861373654450026e-05 6.045358715476159 5.742449540451548e-05 3.13548209256264e-21 12.436894322308333 1.917171484857285e-19 0.6045358715476159</stand>
        <channel-parameters>0.27096734861317273 4.5168034941918584 0.2652385928039321 0.2976439841044525 0.2971141834948168 1.459375757415395e-19 2.667150506645746</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.075045844684215" sigma-channel="5.845268965862896" sigma-noise="0.15308884479350324" total="8.431891098246885">
        <stand>9.734248627628935e-09 2.385887408220639e-05 6.044896460677986 5.741847996395885e-05 3.238119889509249e-20 0.0010288966979173995 1.5229656367058835e-15 0.6044896460677984</stand>
        <channel-parameters>0.24164899454121 4.475651989008327 0.23439619547268978 0.26615230132165074 0.28557289717989115 1.1792033468253205e-15 3.7242427171773227</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.841200717558817" sigma-channel="9.09538475338413" sigma-noise="0.14934059247053816" total="16.56282475088119">
        <stand>8.715890039644178e-08 2.3867690321729908e-05 6.047294120868866 5.7439697020165866e-05 1.0019337907684977e-20 12.435568883398282 1.2307137261084965e-19 0.6047294120868866</stand>
        <channel-parameters>0.27285575721868177 4.785095270185116 0.28969962852631564 0.290523009641582 0.2943493513380649 9.135150180110087e-20 7.7135896811124525</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421613436528" sigma-channel="11.547603403169127" sigma-noise="0.15527535281058666" total="15.360205836133023">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 10.07716092314092 5.743184568143125e-05 1.7224041965474727e-21 0.002130456820369998 2.538075114020209e-15 1.007716092314092</stand>
        <channel-parameters>0.2409877755879214 7.633507611589508 0.23598664500433802 0.2850737828323284 0.26708544979908094 1.9132855947411814e-15 8.649297046403964</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.070279621092887" sigma-channel="8.761205609090279" sigma-noise="0.15443319089880647" total="24.678338176032433">
        <stand>3.9227605571146947e-08 2.386137365445003e-05 10.076044521474376 5.742449540451548e-05 2.4268966682147575e-21 20.72910663441205 2.985850680955795e-19 1.0076044521474379</stand>
        <channel-parameters>0.27096734861317273 7.528347416646964 0.2652385928039321 0.2976439841044525 0.2971141834948168 2.272868198523988e-19 4.445454454224622</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125076370393465" sigma-channel="9.718290190291574" sigma-noise="0.15308884479350324" total="14.035161984224398">
        <stand>9.734248627628935e-09 2.3858874082206396e-05 10.074827397506976 5.741847996395885e-05 4.0189431252774365e-21 0.0017152204601569882 2.538440837844609e-15 1.0074827397506976</stand>
        <channel-parameters>0.24164899454120997 7.4597686503440706 0.23439619547268983 0.26615230132165074 0.2855728971798912 1.9654656056200557e-15 6.207357824867508</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.069329184837947" sigma-channel="15.140340337858797" sigma-noise="0.14934059247053816" total="27.594313856248892">
        <stand>8.71589003964418e-08 2.386769032172991e-05 10.07837691995427 5.743969702016587e-05 1.1710470263717334e-21 20.72690355264079 2.0302716818392526e-19 1.0078376919954268</stand>
        <channel-parameters>0.27285575721868177 7.9755220808663845 0.28969962852631564 0.29052300964158206 0.29434935133806495 1.5069984454200535e-19 12.856575429912391</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.127421578733216" sigma-channel="11.547202267853985" sigma-noise="0.15527535281058666" total="15.359904247205248">
        <stand>8.83222178861684e-08 2.386442788597119e-05 10.077160888720536 5.743184568143125e-05 0.0 0.0021299278845152273 2.537993586888239e-15 1.0077160888720533</stand>
        <channel-parameters>0.2409877755879214 7.633239932697685 0.23598664500433802 0.2850737828323284 0.26708544979908094 1.91321894321959e-15 8.648997736203063</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.069492058980664" sigma-channel="8.760907981503518" sigma-noise="0.15443319089880647" total="24.677496269479917">
        <stand>3.9227605571146947e-08 2.386137365445003e-05 10.075709579157525 5.742449540451547e-05 2.713964034306003e-21 20.728394561488425 2.9084521748328217e-19 1.007570957915753</stand>
        <channel-parameters>0.27096734861317273 7.528091221901564 0.2652385928039321 0.2976439841044525 0.2971141834948168 2.213951453523244e-19 4.445301746863339</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.125076398194551" sigma-channel="9.71795215245942" sigma-noise="0.15308884479350324" total="14.034927940718728">
        <stand>9.734248627628935e-09 2.3858874082206396e-05 10.074827425219723 5.741847996395885e-05 1.7224041965474727e-21 0.0017149259874359966 2.538355865904246e-15 1.007482742521972</stand>
        <channel-parameters>0.24164899454120997 7.459507148846428 0.23439619547268983 0.26615230132165074 0.2855728971798912 1.96539447902664e-15 6.2071428526885315</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.06883316627358" sigma-channel="15.139819379353106" sigma-noise="0.14934059247053816" total="27.593613339056546">
        <stand>8.71589003964418e-08 2.3867690321729918e-05 10.078711826636708 5.743969702016587e-05 4.292904632614027e-21 20.72618699240805 2.0730984043483784e-19 1.0078711826636704</stand>
        <channel-parameters>0.27285575721868177 7.975249607947989 0.28969962852631564 0.29052300964158206 0.29434935133806495 1.5387871980392206e-19 12.856130958868663</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.0493814894440456" sigma-channel="1.3362109233966861" sigma-noise="0.15527535281058666" total="2.4514352033596505">
        <stand>9.847113879258241e-08 3.374455638881658e-05 1.4250406229523986 8.12092443351696e-05 1.0809950589179636e-21 1.4659182280117482 0.00021328370317159358 0.14250406229523985</stand>
        <channel-parameters>0.2409877755879214 1.079555671599372 0.3336876411790186 0.2015706338239926 0.18891864925338467 0.00016078043523469932 0.6117807054472572</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.5390255669950226" sigma-channel="1.6820570333923959" sigma-noise="0.15443319089880647" total="3.0495600180830036">
        <stand>7.764301113033636e-08 3.934365455246369e-09 0.0002839965959329183 9.468396676427128e-09 3.117551595750926e-20 1.4657297056099605 2.0732310962568357 2.8399659593291834e-05</stand>
        <channel-parameters>0.27096734861317273 0.00012210195785119718 4.373367485201577e-05 0.3644912687134107 0.3638914528185702 1.5781703542404804 3.664161224624241e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491145745829393" sigma-channel="1.2453674702431665" sigma-noise="0.15308884479350324" total="2.402758179698551">
        <stand>1.3723328361921215e-07 3.3749411274594206e-05 1.425008734059729 8.122092804500388e-05 3.211881539773594e-22 1.465576375184547 0.0001716545587404515 0.14250087340597287</stand>
        <channel-parameters>0.24164899454120997 1.0553788604405958 0.3315635756721519 0.18812725174857514 0.20191239243754497 0.00013290874209369606 0.43889231123891265</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.5390711415429967" sigma-channel="1.6427784821583526" sigma-noise="0.14934059247053816" total="3.0278550189562266">
        <stand>1.5223999852402724e-07 2.689694885196106e-09 5.485147566105468e-06 6.472987423571255e-09 2.899380397521579e-20 1.4661173767031503 2.0730128073688108 5.485147566105487e-07</stand>
        <channel-parameters>0.27285575721868177 9.045203810193963e-05 3.2646795671765344e-05 0.3558225896069245 0.3605421446207035 1.5387236624462777 7.24801779946982e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.04885211306989" sigma-channel="1.33580945751884" sigma-noise="0.15527535281058666" total="2.450773821309952">
        <stand>9.847113879258241e-08 3.374455638881657e-05 1.4248037005442413 8.12092443351696e-05 8.429919630853846e-21 1.4654107571931172 0.0002127547673168238 0.1424803700544241</stand>
        <channel-parameters>0.2409877755879214 1.0791787671376696 0.3336876411790186 0.2015706338239926 0.18891864925338467 0.00016038170558176984 0.6115689195171257</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.538152246731299" sigma-channel="1.6815484822708295" sigma-noise="0.15443319089880647" total="3.048552400118072">
        <stand>7.764301113033636e-08 3.934365455248025e-09 4.710450972136209e-05 9.468396676436926e-09 2.3826591385573373e-20 1.4652241204908074 2.072519023333212 4.710450972136213e-06</stand>
        <channel-parameters>0.27096734861317273 0.00012615504912755738 4.373367485201577e-05 0.3644912687134107 0.3638914528185702 1.5776283151112442 3.662897318064757e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.048919142616045" sigma-channel="1.245007724122518" sigma-noise="0.15308884479350324" total="2.4024050617045014">
        <stand>1.3723328361921215e-07 3.3749411274594206e-05 1.4252456013305674 8.122092804500388e-05 7.027736417958523e-21 1.465070422036107 0.0001713600860194597 0.14252456013305673</stand>
        <channel-parameters>0.24164899454120997 1.0550173515981598 0.3315635756721519 0.18812725174857514 0.20191239243754497 0.00013268073766890763 0.4387407947772274</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.5381945013417884" sigma-channel="1.642280304987761" sigma-noise="0.14934059247053816" total="3.0268496063319423">
        <stand>1.5223999852402724e-07 2.689694885196106e-09 0.00023146964955688044 6.4729874235663546e-09 2.1644879403279904e-20 1.465612341867191 2.0722962471360735 2.3146964955688035e-05</stand>
        <channel-parameters>0.27285575721868177 8.930020624185984e-05 3.2646795671765344e-05 0.3558225896069245 0.3605421446207035 1.5381917852761213 7.245521067940305e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.147615078695128" sigma-channel="3.7549926666882274" sigma-noise="0.15527535281058666" total="7.205362691625767">
        <stand>9.84711387925824e-08 3.374455638881658e-05 4.274884942599889 8.12092443351696e-05 1.880378853905376e-20 4.397247213216614 0.0006393221736600109 0.42748849425998875</stand>
        <channel-parameters>0.24098777558792142 3.238290110336414 0.33368764117901867 0.2015706338239926 0.18891864925338464 0.0004819425760511685 1.8351303304116395</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203373282292" sigma-channel="4.769607640666765" sigma-noise="0.15443319089880647" total="8.987745016385063">
        <stand>7.764301113033635e-08 3.934365455245425e-09 0.0006150938529293137 9.46839667642885e-09 1.6362839867200988e-20 4.39668353171073 6.218981215846882 6.150938529293136e-05</stand>
        <channel-parameters>0.27096734861317273 0.00037035896482995177 4.3733674852015764e-05 0.36449126871341075 0.36389145281857016 4.733969023592204 0.00010991219767313242</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.147148244802597" sigma-channel="3.4640814454854656" sigma-noise="0.15308884479350324" total="7.057671570634081">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 4.275263073298281 8.122092804500387e-05 9.63564461932078e-22 4.3962231724052 0.0005146692035003628 0.4275263073298279</stand>
        <channel-parameters>0.24164899454120994 3.1657750724793514 0.33156357567215183 0.18812725174857514 0.201912392437545 0.0003984982218562997 1.316525417255053</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.61633677697945" sigma-channel="4.651362717982123" sigma-noise="0.14934059247053816" total="8.925584779002618">
        <stand>1.5223999852402724e-07 2.689694885199715e-09 0.0002205032041013849 6.472987423571178e-09 3.186447763612825e-20 4.397847095273492 6.218321861873695 2.2050320410138485e-05</stand>
        <channel-parameters>0.27285575721868177 0.0002702042824457391 3.2646795671765344e-05 0.35582258960692453 0.3605421446207035 4.615639110168677 0.00021741556666879947</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.147085707726865" sigma-channel="3.7545641227523094" sigma-noise="0.15527535281058666" total="7.204687702127633">
        <stand>9.84711387925824e-08 3.374455638881658e-05 4.274648027890032 8.12092443351696e-05 3.2429851767538905e-21 4.396739742397982 0.000638793237805241 0.4274648027890032</stand>
        <channel-parameters>0.24098777558792142 3.2379132058747104 0.33368764117901867 0.2015706338239926 0.18891864925338464 0.0004815438463982389 1.8349185444815086</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.615330053018221" sigma-channel="4.76906965244106" sigma-noise="0.15443319089880647" total="8.986719466896025">
        <stand>7.764301113033635e-08 3.934365455246666e-09 0.00037820946403352765 9.468396676436198e-09 2.7386226725104817e-20 4.396177946591574 6.218269142923259 3.7820946403352754e-05</stand>
        <channel-parameters>0.27096734861317273 0.000374412056106312 4.3733674852015764e-05 0.36449126871341075 0.36389145281857016 4.733426984462969 0.00010989955860753754</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.146952807427536" sigma-channel="3.4636934842031377" sigma-noise="0.15308884479350324" total="7.057310930067681">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 4.275499932872609 8.122092804500387e-05 1.0059822395971746e-20 4.3957172192567615 0.0005143747307793709 0.42754999328726084</stand>
        <channel-parameters>0.24164899454120994 3.165413563636915 0.33156357567215183 0.18812725174857514 0.201912392437545 0.00039827021743151127 1.3163739007933672</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.615460136777037" sigma-channel="4.650834926156659" sigma-noise="0.14934059247053816" total="8.924561682108438">
        <stand>1.5223999852402724e-07 2.689694885198473e-09 0.00045745030187093985 6.472987423563828e-09 4.2887864494032064e-20 4.3973420604375315 6.2176053016409565 4.574503018709398e-05</stand>
        <channel-parameters>0.27285575721868177 0.0002690524505856593 3.2646795671765344e-05 0.35582258960692453 0.3605421446207035 4.615107232998519 0.00021739059935350428</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.29496546080194" sigma-channel="7.460524834981786" sigma-noise="0.15527535281058666" total="14.382270923984263">
        <stand>9.847113879258238e-08 3.374455638881658e-05 8.549651414853596 8.120924433516957e-05 4.537416504396044e-21 8.794240691023912 0.0012783798793926367 0.8549651414853595</stand>
        <channel-parameters>0.24098777558792142 6.476391768441975 0.33368764117901867 0.2015706338239926 0.18891864925338464 0.0009636857872758721 3.670154767858214</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.231970085036878" sigma-channel="9.485537081588904" sigma-noise="0.15443319089880647" total="17.944697712920874">
        <stand>7.764301113033635e-08 3.934365455245871e-09 0.0011117325218210597 9.468396676435108e-09 3.2725679734401976e-20 8.793114270861883 12.437606395231953 0.00011117325218210595</stand>
        <channel-parameters>0.27096734861317273 0.0007427444752980838 4.3733674852015764e-05 0.3644912687134107 0.36389145281857016 9.467667027619791 0.0002198180758134674</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.294198770725975" sigma-channel="6.8748298789941" sigma-noise="0.15308884479350324" total="14.086661970588715">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 8.550644589371954 8.122092804500387e-05 1.927128923864156e-21 8.792193368236182 0.0010291911706402294 0.8550644589371952</stand>
        <channel-parameters>0.24164899454121 6.331369390537485 0.33156357567215183 0.18812725174857514 0.201912392437545 0.0007968824415002052 2.632975076279263</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235232461646" sigma-channel="9.248926361745095" sigma-noise="0.14934059247053816" total="17.820940817885813">
        <stand>1.5223999852402721e-07 2.689694885196436e-09 0.0005594929501158723 6.472987423563714e-09 3.0658794698545013e-20 8.795441673129003 12.436285443631022 5.5949295011587224e-05</stand>
        <channel-parameters>0.27285575721868177 0.0005398326489614384 3.2646795671765344e-05 0.3558225896069246 0.3605421446207035 9.231012281752275 0.0004348186496799514</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.294436108082078" sigma-channel="7.460093462104407" sigma-noise="0.15527535281058666" total="14.381594630437744">
        <stand>9.847113879258238e-08 3.374455638881657e-05 8.549414526126244 8.120924433516957e-05 1.7509357211411606e-20 8.793733220205278 0.001277850943537867 0.8549414526126242</stand>
        <channel-parameters>0.24098777558792142 6.4760148639802715 0.33368764117901867 0.2015706338239926 0.18891864925338464 0.0009632870576229427 3.6699429819280827</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231096764774438" sigma-channel="9.484996063997768" sigma-noise="0.15443319089880647" total="17.9436704328414">
        <stand>7.764301113033635e-08 3.934365455247112e-09 0.0008748741121046232 9.468396676442457e-09 3.2725679734401976e-20 8.792608685742726 12.43689432230833 8.748741121046231e-05</stand>
        <channel-parameters>0.27096734861317273 0.0007467975665744438 4.3733674852015764e-05 0.3644912687134107 0.36389145281857016 9.467124988490555 0.00021980543674787254</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.29400331510301" sigma-channel="6.874438918793245" sigma-noise="0.15308884479350324" total="14.086300584411198">
        <stand>1.3723328361921212e-07 3.3749411274594206e-05 8.550881422969825 8.122092804500387e-05 9.096257934039667e-21 8.79168741508774 0.0010288966979192377 0.8550881422969824</stand>
        <channel-parameters>0.24164899454121 6.331007881695049 0.33156357567215183 0.18812725174857514 0.201912392437545 0.0007966544370754167 2.6328235598175778</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231358592257983" sigma-channel="9.248395514749168" sigma-noise="0.14934059247053816" total="17.81991601483416">
        <stand>1.5223999852402721e-07 2.6896948851976778e-09 0.0007964140618287774 6.472987423563714e-09 3.0658794698545013e-20 8.794936638293045 12.435568883398282 7.964140618287773e-05</stand>
        <channel-parameters>0.27285575721868177 0.0005386808171013584 3.2646795671765344e-05 0.3558225896069246 0.3605421446207035 9.230480404582119 0.00043479368236465626</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.491432628096533" sigma-channel="12.416484076579605" sigma-noise="0.15527535281058666" total="23.960216994237854">
        <stand>9.84711387925824e-08 3.374455638881658e-05 14.24934003105052 8.120924433516957e-05 1.8831787419120518e-22 14.656898661433644 0.0021304568203694718 1.424934003105052</stand>
        <channel-parameters>0.2409877755879214 10.79386064591606 0.33368764117901867 0.2015706338239926 0.18891864925338467 0.0016060100689088107 6.116854017786979</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325701142688" sigma-channel="15.789993026997475" sigma-noise="0.15443319089880647" total="29.896709885998792">
        <stand>7.764301113033635e-08 3.9343654552473324e-09 0.0017739039407148102 9.468396676426151e-09 8.037886250554873e-21 14.655021923063423 20.72910663441205 0.00017739039407148102</stand>
        <channel-parameters>0.27096734861317273 0.0012392584892555927 4.3733674852015764e-05 0.36449126871341075 0.3638914528185702 15.77926436632324 0.00036635924666724736</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490266150985324" sigma-channel="11.438936639756065" sigma-noise="0.15308884479350324" total="23.46750337340913">
        <stand>1.3723328361921212e-07 3.374941127459419e-05 14.251153290941735 8.122092804500388e-05 2.8738274771903124e-22 14.653486962677489 0.001715220460160052 1.4251153290941736</stand>
        <channel-parameters>0.24164899454120997 10.552161814615 0.3315635756721519 0.18812725174857514 0.201912392437545 0.0013280614010254127 4.3882412883115425</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.386766506872988" sigma-channel="15.395598446944662" sigma-noise="0.14934059247053816" total="29.690649501595825">
        <stand>1.5223999852402721e-07 2.6896948851963195e-09 0.0010114927546637103 6.472987423572748e-09 5.7413473218249085e-22 14.658901110269689 20.726903552640792 0.00010114927546637098</stand>
        <channel-parameters>0.27285575721868177 0.0008993371376490375 3.2646795671765344e-05 0.35582258960692453 0.36054214462070344 15.384843177197075 0.0007246894270281538</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.490903318635514" sigma-channel="12.416052092910867" sigma-noise="0.15527535281058666" total="23.959540455165968">
        <stand>9.84711387925824e-08 3.374455638881658e-05 14.249103203915881 8.120924433516957e-05 1.8211536884475128e-21 14.65639119061501 0.0021299278845147017 1.4249103203915878</stand>
        <channel-parameters>0.2409877755879214 10.793483741454354 0.33368764117901867 0.2015706338239926 0.18891864925338467 0.001605611339255881 6.116642231856848</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.385452380884285" sigma-channel="15.78945135649285" sigma-noise="0.15443319089880647" total="29.895682235594634">
        <stand>7.764301113033635e-08 3.934365455246848e-09 0.001537107115827995 9.468396676423473e-09 5.7413473218249085e-22 14.654516337944264 20.728394561488425 0.0001537107115827995</stand>
        <channel-parameters>0.27096734861317273 0.0012433115805319532 4.3733674852015764e-05 0.36449126871341075 0.3638914528185702 15.778722327194004 0.00036634660760165267</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.4900706521052" sigma-channel="11.438545030737188" sigma-noise="0.15308884479350324" total="23.467141793215156">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 14.251390062961232 8.122092804500388e-05 7.718089279980079e-22 14.65298100952905 0.00171492598743906 1.425139006296123</stand>
        <channel-parameters>0.24164899454120997 10.551800305772563 0.3315635756721519 0.18812725174857514 0.201912392437545 0.001327833396600624 4.388089771849857</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.38588986666654" sigma-channel="15.395066941285014" sigma-noise="0.14934059247053816" total="29.68962433345577">
        <stand>1.5223999852402721e-07 2.6896948851961255e-09 0.00124835226524404 6.472987423574852e-09 4.0189431252774365e-21 14.658396075433728 20.72618699240805 0.000124835226524404</stand>
        <channel-parameters>0.27285575721868177 0.0008981853057889575 3.2646795671765344e-05 0.35582258960692453 0.36054214462070344 15.384311300026916 0.0007246644597128587</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.0492151047110934" sigma-channel="1.3362081914839459" sigma-noise="0.15527535281058666" total="2.451294619493003">
        <stand>9.847113879258241e-08 3.374455638881658e-05 1.4248037005442413 8.120924433516957e-05 1.047844945597368e-21 1.465918228011748 0.00021328370317133972 0.1424803700544241</stand>
        <channel-parameters>0.2409877755879214 1.0795522901955905 0.3336876411790186 0.2015706338239926 0.18891864925338467 0.00016078043523450795 0.611780705447257</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.5390255513946314" sigma-channel="1.6820570336520884" sigma-noise="0.15443319089880647" total="3.0495600052375527">
        <stand>7.764301113033638e-08 3.9343654552539424e-09 4.710450972166002e-05 9.46839667642822e-09 2.3826591385573373e-20 1.4657297056099607 2.0732310962568357 4.710450972165999e-06</stand>
        <channel-parameters>0.27096734861317273 0.00012562851052780628 4.373367485209421e-05 0.3644912687134107 0.3638914528185702 1.5781703542404804 3.664161224622645e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.0492809526888927" sigma-channel="1.2453708023263153" sigma-noise="0.15308884479350324" total="2.40290179839722">
        <stand>1.3723328361921215e-07 3.3749411274594186e-05 1.4252456013305674 8.12209280450039e-05 7.636955604112029e-21 1.4655763751845472 0.0001716545587401976 0.14252456013305673</stand>
        <channel-parameters>0.24164899454120997 1.0553827923611019 0.3315635756721519 0.18812725174857514 0.20191239243754497 0.00013290874209349947 0.4388923112389128</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.539071152193268" sigma-channel="1.6427784820331481" sigma-noise="0.14934059247053816" total="3.0278550278193035">
        <stand>1.5223999852402724e-07 2.6896948851958766e-09 0.00023146964955693148 6.472987423576326e-09 2.1644879403279904e-20 1.4661173767031506 2.0730128073688108 2.314696495569314e-05</stand>
        <channel-parameters>0.27285575721868177 8.814876166921126e-05 3.2646795671780035e-05 0.3558225896069245 0.3605421446207035 1.5387236624462777 7.248017799496708e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.0490185272785473" sigma-channel="1.3358121893015273" sigma-noise="0.15527535281058666" total="2.4509144345341265">
        <stand>9.847113879258241e-08 3.374455638881658e-05 1.4250406229523986 8.120924433516957e-05 1.047844945597368e-21 1.465410757193117 0.00021275476731657004 0.14250406229523985</stand>
        <channel-parameters>0.2409877755879214 1.0791821485414512 0.3336876411790186 0.2015706338239926 0.18891864925338467 0.00016038170558157854 0.6115689195171256</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.538152262337058" sigma-channel="1.6815484820099542" sigma-noise="0.15443319089880647" total="3.04855241296716">
        <stand>7.764301113033638e-08 3.9343654552539424e-09 0.00028399659593321625 9.46839667642822e-09 3.117551595750926e-20 1.4652241204908074 2.072519023333212 2.8399659593321622e-05</stand>
        <channel-parameters>0.27096734861317273 0.00012262849645139348 4.373367485209421e-05 0.3644912687134107 0.3638914528185702 1.5776283151112442 3.662897318063164e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527351276906" sigma-channel="1.2450043922217597" sigma-noise="0.15308884479350324" total="2.4022614139066705">
        <stand>1.3723328361921215e-07 3.37494112745942e-05 1.425008734059729 8.122092804500388e-05 7.060893539759737e-21 1.465070422036107 0.0001713600860192059 0.14250087340597287</stand>
        <channel-parameters>0.24164899454120997 1.0550134196776535 0.3315635756721519 0.18812725174857514 0.20191239243754497 0.00013268073766871112 0.43874079477722755</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.5381944906878386" sigma-channel="1.6422803051146186" sigma-noise="0.14934059247053816" total="3.0268495974667973">
        <stand>1.5223999852402724e-07 2.6896948851958766e-09 5.48514756605439e-06 6.472987423571426e-09 2.899380397521579e-20 1.465612341867191 2.0722962471360735 5.485147566054407e-07</stand>
        <channel-parameters>0.27285575721868177 9.16034826746691e-05 3.2646795671780035e-05 0.3558225896069245 0.3605421446207035 1.5381917852761213 7.245521067967177e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.147448689543926" sigma-channel="3.754989750580012" sigma-noise="0.15527535281058666" total="7.205219209207082">
        <stand>9.84711387925824e-08 3.3744556388816585e-05 4.274648027890032 8.120924433516956e-05 1.4166921694695928e-20 4.3972472132166125 0.0006393221736592493 0.4274648027890032</stand>
        <channel-parameters>0.24098777558792142 3.238286728932631 0.33368764117901867 0.2015706338239926 0.18891864925338464 0.0004819425760505945 1.8351303304116393</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203357680618" sigma-channel="4.769607640941905" sigma-noise="0.15443319089880647" total="8.987745003310236">
        <stand>7.764301113033639e-08 3.9343654552532435e-09 0.0003782094640344215 9.468396676424773e-09 2.7386226725104817e-20 4.39668353171073 6.218981215846882 3.782094640344214e-05</stand>
        <channel-parameters>0.27096734861317273 0.00037388551750700607 4.3733674852094206e-05 0.36449126871341075 0.36389145281857016 4.733969023592204 0.00010991219767308455</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147314627295918" sigma-channel="3.464085038812411" sigma-noise="0.15308884479350324" total="7.057818251945182">
        <stand>1.3723328361921212e-07 3.3749411274594186e-05 4.275499932872609 8.12209280450039e-05 1.0159293761375385e-20 4.396223172405202 0.0005146692034996011 0.42754999328726084</stand>
        <channel-parameters>0.24164899454120994 3.1657790043998575 0.33156357567215183 0.18812725174857514 0.201912392437545 0.0003984982218557101 1.316525417255053</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.616336787630601" sigma-channel="4.651362717848892" sigma-noise="0.14934059247053816" total="8.925584788021977">
        <stand>1.5223999852402724e-07 2.689694885194059e-09 0.0004574503018710932 6.472987423586392e-09 4.2887864494032064e-20 4.397847095273492 6.218321861873695 4.5745030187109306e-05</stand>
        <channel-parameters>0.27285575721868177 0.00026790100601309163 3.2646795671780035e-05 0.35582258960692453 0.3605421446207035 4.615639110168677 0.00021741556666960592</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252106702982" sigma-channel="3.7545670388547023" sigma-noise="0.15527535281058666" total="7.204831194955846">
        <stand>9.84711387925824e-08 3.3744556388816585e-05 4.274884942599889 8.120924433516956e-05 3.1435348367921044e-21 4.396739742397982 0.0006387932378044796 0.42748849425998875</stand>
        <channel-parameters>0.24098777558792142 3.2379165872784923 0.33368764117901867 0.2015706338239926 0.18891864925338464 0.000481543846397665 1.8349185444815077</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615330068621684" sigma-channel="4.7690696521655" sigma-noise="0.15443319089880647" total="8.986719479972137">
        <stand>7.764301113033639e-08 3.9343654552532435e-09 0.0006150938529302075 9.468396676424773e-09 1.6362839867200988e-20 4.396177946591575 6.218269142923259 6.150938529302075e-05</stand>
        <channel-parameters>0.27096734861317273 0.0003708855034305932 4.3733674852094206e-05 0.36449126871341075 0.36389145281857016 4.733426984462969 0.00010989955860748969</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786415140402" sigma-channel="3.4636898908848246" sigma-noise="0.15308884479350324" total="7.057164238415635">
        <stand>1.3723328361921212e-07 3.3749411274594186e-05 4.275263073298281 8.122092804500388e-05 1.0159293761375385e-20 4.395717219256762 0.0005143747307786095 0.4275263073298279</stand>
        <channel-parameters>0.24164899454120994 3.165409631716409 0.33156357567215183 0.18812725174857514 0.201912392437545 0.00039827021743092173 1.3163739007933672</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.615460126124661" sigma-channel="4.650834926290474" sigma-noise="0.14934059247053816" total="8.924561673088343">
        <stand>1.5223999852402724e-07 2.689694885195301e-09 0.00022050320410153817 6.472987423571694e-09 3.186447763612825e-20 4.3973420604375315 6.2176053016409565 2.205032041015381e-05</stand>
        <channel-parameters>0.27285575721868177 0.00027135572701854945 3.2646795671780035e-05 0.35582258960692453 0.3605421446207035 4.615107232998519 0.00021739059935431057</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.294799087442758" sigma-channel="7.460521899626071" sigma-noise="0.15527535281058666" total="14.382127174050922">
        <stand>9.847113879258238e-08 3.374455638881658e-05 8.549414526126244 8.120924433516957e-05 6.287069673584209e-21 8.79424069102391 0.0012783798793911138 0.8549414526126242</stand>
        <channel-parameters>0.24098777558792142 6.476388387038194 0.33368764117901867 0.2015706338239926 0.18891864925338464 0.0009636857872747241 3.670154767858213</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.231970069436471" sigma-channel="9.485537081865697" sigma-noise="0.15443319089880647" total="17.944697699825117">
        <stand>7.764301113033639e-08 3.9343654552528175e-09 0.000874874112106411 9.468396676426955e-09 3.2725679734401976e-20 8.793114270861885 12.437606395231953 8.748741121064107e-05</stand>
        <channel-parameters>0.27096734861317273 0.0007462710279758059 4.373367485209419e-05 0.3644912687134107 0.36389145281857016 9.467667027619791 0.00021981807581337165</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294365137420233" sigma-channel="6.874833500093494" sigma-noise="0.15308884479350324" total="14.086808935334574">
        <stand>1.3723328361921212e-07 3.374941127459419e-05 8.550881422969825 8.12209280450039e-05 1.728186193056879e-21 8.792193368236184 0.0010291911706387063 0.8550881422969824</stand>
        <channel-parameters>0.24164899454121 6.331373322457991 0.33156357567215183 0.18812725174857514 0.201912392437545 0.0007968824414990259 2.632975076279263</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235243111935" sigma-channel="9.248926361610947" sigma-noise="0.14934059247053816" total="17.820940826919397">
        <stand>1.5223999852402721e-07 2.689694885193817e-09 0.0007964140618290841 6.4729874235794455e-09 3.0658794698545013e-20 8.795441673129003 12.436285443631022 7.96414061829084e-05</stand>
        <channel-parameters>0.27285575721868177 0.0005375293725289123 3.264679567178003e-05 0.3558225896069246 0.3605421446207035 9.231012281752275 0.00043481864968156414</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.294602486353178" sigma-channel="7.460096397459396" sigma-noise="0.15527535281058666" total="14.381738385606202">
        <stand>9.847113879258238e-08 3.3744556388816585e-05 8.549651414853596 8.120924433516957e-05 6.287069673584209e-21 8.793733220205278 0.0012778509435363442 0.8549651414853595</stand>
        <channel-parameters>0.24098777558792142 6.476018245384054 0.33368764117901867 0.2015706338239926 0.18891864925338464 0.0009632870576217948 3.669942981928082</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.231096780375742" sigma-channel="9.48499606372076" sigma-noise="0.15443319089880647" total="17.943670445937805">
        <stand>7.764301113033639e-08 3.934365455254058e-09 0.0011117325218228476 9.468396676426955e-09 3.2725679734401976e-20 8.792608685742726 12.43689432230833 0.0001111732521822847</stand>
        <channel-parameters>0.27096734861317273 0.0007432710138993929 4.373367485209419e-05 0.3644912687134107 0.36389145281857016 9.467124988490555 0.00021980543674777683</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.293836943512384" sigma-channel="6.874435297695022" sigma-noise="0.15308884479350324" total="14.08615361446358">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 8.550644589371954 8.122092804500388e-05 1.728186193056879e-21 8.791687415087743 0.0010288966979177146 0.8550644589371952</stand>
        <channel-parameters>0.24164899454121 6.331003949774541 0.33156357567215183 0.18812725174857514 0.201912392437545 0.0007966544370742374 2.6328235598175778</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.231358581607083" sigma-channel="9.248395514883612" sigma-noise="0.14934059247053816" total="17.81991600580021">
        <stand>1.5223999852402721e-07 2.689694885193817e-09 0.000559492950116179 6.4729874235794455e-09 3.0658794698545013e-20 8.794936638293047 12.435568883398282 5.5949295011617886e-05</stand>
        <channel-parameters>0.27285575721868177 0.0005409840935343698 3.264679567178003e-05 0.3558225896069246 0.3605421446207035 9.230480404582119 0.0004347936823662689</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.491266297013457" sigma-channel="12.416481137067937" sigma-noise="0.15527535281058666" total="23.960073220202684">
        <stand>9.84711387925824e-08 3.374455638881658e-05 14.249103203915881 8.12092443351696e-05 1.6860301821428446e-21 14.656898661433644 0.002130456820366934 1.4249103203915878</stand>
        <channel-parameters>0.2409877755879214 10.793857264512276 0.33368764117901867 0.2015706338239926 0.18891864925338467 0.0016060100689068975 6.116854017786979</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.386325685546154" sigma-channel="15.789993027274646" sigma-noise="0.15443319089880647" total="29.896709872901624">
        <stand>7.764301113033638e-08 3.934365455252798e-09 0.0015371071158309746 9.468396676429596e-09 5.7413473218249085e-22 14.655021923063419 20.72910663441205 0.00015371071158309745</stand>
        <channel-parameters>0.27096734861317273 0.0012427850419342054 4.3733674852094206e-05 0.36449126871341075 0.3638914528185702 15.77926436632324 0.00036635924666708787</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.490432475402105" sigma-channel="11.43894026686441" sigma-noise="0.15308884479350324" total="23.467650364966357">
        <stand>1.3723328361921212e-07 3.374941127459419e-05 14.251390062961232 8.122092804500388e-05 1.407758459226514e-21 14.653486962677494 0.0017152204601575136 1.425139006296123</stand>
        <channel-parameters>0.24164899454120997 10.552165746535502 0.3315635756721519 0.18812725174857514 0.201912392437545 0.0013280614010234473 4.388241288311544</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.386766517520634" sigma-channel="15.395598446810288" sigma-noise="0.14934059247053816" total="29.69064951063034">
        <stand>1.5223999852402721e-07 2.6896948851966752e-09 0.0012483522652445508 6.472987423574087e-09 4.0189431252774365e-21 14.658901110269689 20.726903552640792 0.0001248352265244551</stand>
        <channel-parameters>0.27285575721868177 0.0008970338612166728 3.2646795671780035e-05 0.35582258960692453 0.36054214462070344 15.384843177197075 0.0007246894270308418</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.491069652664972" sigma-channel="12.416055032422385" sigma-noise="0.15527535281058666" total="23.959684232345364">
        <stand>9.84711387925824e-08 3.3744556388816585e-05 14.24934003105052 8.12092443351696e-05 1.920253604378426e-21 14.656391190615006 0.002129927884512164 1.424934003105052</stand>
        <channel-parameters>0.2409877755879214 10.793487122858137 0.33368764117901867 0.2015706338239926 0.18891864925338467 0.0016056113392539679 6.116642231856846</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.38545239648135" sigma-channel="15.789451356215551" sigma-noise="0.15443319089880647" total="29.895682248692186">
        <stand>7.764301113033638e-08 3.934365455252668e-09 0.00177390394071779 9.468396676430746e-09 8.037886250554873e-21 14.654516337944264 20.728394561488425 0.000177390394071779</stand>
        <channel-parameters>0.27096734861317273 0.0012397850278577924 4.3733674852094206e-05 0.36449126871341075 0.3638914528185702 15.778722327194004 0.000366346607601493</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.489904324751368" sigma-channel="11.438541403629127" sigma-noise="0.15308884479350324" total="23.466994798533594">
        <stand>1.3723328361921212e-07 3.374941127459419e-05 14.251153290941735 8.12209280450039e-05 3.491975467650465e-22 14.652981009529055 0.001714925987436522 1.4251153290941736</stand>
        <channel-parameters>0.24164899454120997 10.551796373852053 0.3315635756721519 0.18812725174857514 0.201912392437545 0.0013278333965986585 4.388089771849859</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.385889856018526" sigma-channel="15.395066941419564" sigma-noise="0.14934059247053816" total="29.689624324421036">
        <stand>1.5223999852402721e-07 2.6896948851962227e-09 0.001011492754664221 6.472987423574661e-09 5.7413473218249085e-22 14.658396075433727 20.72618699240805 0.0001011492754664221</stand>
        <channel-parameters>0.27285575721868177 0.0009004885822221306 3.2646795671780035e-05 0.35582258960692453 0.36054214462070344 15.384311300026916 0.0007246644597155467</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.538801893634523" sigma-channel="1.6518501374599845" sigma-noise="0.15527535281058666" total="3.0328591076638003">
        <stand>3.189691947232849e-08 3.468448750356992e-09 2.8584740095719402e-05 8.347127127290283e-09 3.1003275537854506e-21 1.4659182280117482 2.0728238716977083 2.85847400957194e-06</stand>
        <channel-parameters>0.2409877755879214 0.0001093902606372529 3.429822780069063e-05 0.3491800707073266 0.3271077617731825 1.562564412098125 6.288214308846286e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.0492781405549536" sigma-channel="1.2392227901280302" sigma-noise="0.15443319089880647" total="2.3998049152754595">
        <stand>2.700215920035047e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481143e-05 1.4175268795111327e-20 1.4657297056099605 0.00024112161632904307 0.14250854626352624</stand>
        <channel-parameters>0.27096734861317273 1.0650296905790912 0.37517238178387885 0.2104702154982728 0.21001075091706314 0.00018354489634275783 0.3143326277822538</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.538848267368309" sigma-channel="1.6921986688875361" sigma-noise="0.15308884479350324" total="3.054950581286713">
        <stand>1.6477732133963238e-08 2.7925382292496605e-09 0.00023693817483667187 6.720488980845542e-09 1.940575394776819e-20 1.4655763751845472 2.0731223689205835 2.3693817483667177e-05</stand>
        <channel-parameters>0.24164899454120997 8.935150621728663e-05 2.743466998455368e-05 0.3259589041279125 0.34971005798338917 1.6051777959253595 3.6315405554446166e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.0496153313038765" sigma-channel="1.5578548209994505" sigma-noise="0.14934059247053816" total="2.5787860055046403">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985088e-05 1.673414917031413e-22 1.4661173767031508 0.00016413289672270216 0.14251707590481402</stand>
        <channel-parameters>0.27285575721868177 1.1278706910107965 0.40961978370995716 0.20549794659941284 0.20814699529806985 0.00012183001044437866 0.9094097666428178</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.537923334228144" sigma-channel="1.651338726318185" sigma-noise="0.15527535281058666" total="3.031845127088176">
        <stand>3.189691947232849e-08 3.468448750356992e-09 0.00026550714825299837 8.347127127295181e-09 1.7798176697657218e-20 1.465410757193117 2.0721066796676775 2.6550714825299835e-05</stand>
        <channel-parameters>0.2409877755879214 0.00011249618765729815 3.429822780069063e-05 0.3491800707073266 0.3271077617731825 1.5620237686030032 6.286037458049254e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.049082976030317" sigma-channel="1.238877892327768" sigma-noise="0.15443319089880647" total="2.3994601653719823">
        <stand>2.700215920035047e-07 3.3751228627549864e-05 1.4253223547214746 8.122530166481143e-05 5.225803487604401e-22 1.4652241204908074 0.0002421465999664296 0.1425322354721474</stand>
        <channel-parameters>0.27096734861317273 1.0646603690355405 0.37517238178387885 0.2104702154982728 0.21001075091706314 0.00018432512715881375 0.3142242026759992</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.537970023122368" sigma-channel="1.6916714446540844" sigma-noise="0.15308884479350324" total="3.0539286680153483">
        <stand>1.6477732133963238e-08 2.792538229250488e-09 7.090399794402121e-08 6.720488980850442e-09 1.940575394776819e-20 1.465070422036107 2.07240452053712 7.0903997943948e-09</stand>
        <channel-parameters>0.24164899454120997 8.52696761504191e-05 2.743466998455368e-05 0.3259589041279125 0.34971005798338917 1.6046219800684418 3.630286857985496e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.049087670640166" sigma-channel="1.5573913726884832" sigma-noise="0.14934059247053816" total="2.578086651424562">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 1.673414917031413e-22 1.465612341867191 0.00016624923588101775 0.14249338042510176</stand>
        <channel-parameters>0.27285575721868177 1.1274831326775012 0.40961978370995716 0.20549794659941284 0.20814699529806985 0.0001234008937158598 0.9090965014025209</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.615527114049681" sigma-channel="4.717669010460452" sigma-noise="0.15527535281058666" total="8.959730160684261">
        <stand>3.189691947232849e-08 3.468448750354825e-09 0.00032268047759494644 8.347127127287794e-09 2.0324369519260175e-20 4.397247213216613 6.217754423063094 3.226804775949464e-05</stand>
        <channel-parameters>0.24098777558792142 0.00033127670893180397 3.4298227800690626e-05 0.34918007070732665 0.32710776177318246 4.6871525927992534 0.00018862466075741824</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147639210205976" sigma-channel="3.376070935862843" sigma-noise="0.15443319089880647" total="7.015352623588565">
        <stand>2.7002159200350464e-07 3.375122862754986e-05 4.275493283840658 8.122530166481143e-05 1.56774104628132e-21 4.396683531710729 0.0007243898326245156 0.42754932838406573</stand>
        <channel-parameters>0.27096734861317273 3.194719750193723 0.37517238178387885 0.2104702154982728 0.21001075091706306 0.0005514149198443294 0.942889458240507</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615666550420251" sigma-channel="4.844682617961999" sigma-noise="0.15308884479350324" total="9.027334206196933">
        <stand>1.6477732133963238e-08 2.7925382292489036e-09 0.0004739434054165646 6.720488980855763e-09 2.5147101269593102e-20 4.396223172405202 6.2186492583782895 4.7394340541656445e-05</stand>
        <channel-parameters>0.24164899454120994 0.00026397268858499226 2.7434669984553678e-05 0.3259589041279125 0.34971005798338917 4.814977571919162 0.00010893367968874727</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318320088035" sigma-channel="4.383551910616043" sigma-noise="0.14934059247053816" total="7.552459740425974">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 4.275275318497622 8.12166601298509e-05 5.020244751094239e-22 4.397847095273493 0.000494515029326422 0.4275275318497621</stand>
        <channel-parameters>0.27285575721868177 3.383224514699094 0.4096197837099571 0.20549794659941284 0.20814699529806988 0.00036706091460461703 2.727916034688157</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.614648554641992" sigma-channel="4.717131864755711" sigma-noise="0.15527535281058666" total="8.958700579626239">
        <stand>3.189691947232849e-08 3.468448750357309e-09 0.0005595951874512065 8.347127127280446e-09 9.300982661356351e-21 4.396739742397982 6.217037231033063 5.595951874512066e-05</stand>
        <channel-parameters>0.24098777558792142 0.00033438263595184916 3.4298227800690626e-05 0.34918007070732665 0.32710776177318246 4.686611949304131 0.0001886028922494479</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.147444040272749" sigma-channel="3.375691172123894" sigma-noise="0.15443319089880647" total="7.01499884022024">
        <stand>2.7002159200350464e-07 3.375122862754986e-05 4.275730168229553 8.122530166481143e-05 1.56774104628132e-21 4.396177946591575 0.0007254148162619023 0.42757301682295534</stand>
        <channel-parameters>0.27096734861317273 3.194350428650172 0.37517238178387885 0.2104702154982728 0.21001075091706306 0.0005521951506603853 0.942781033134252</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614788306173813" sigma-channel="4.844130210244454" sigma-noise="0.15308884479350324" total="9.026296839570733">
        <stand>1.6477732133963238e-08 2.7925382292489036e-09 0.0002370838310872828 6.720488980855763e-09 2.5147101269593102e-20 4.395717219256761 6.217931409994825 2.3708383108728285e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002598908585181248 2.7434669984553678e-05 0.3259589041279125 0.34971005798338917 4.814421756062242 0.00010892114271415601</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147790664830844" sigma-channel="4.383057846561624" sigma-noise="0.14934059247053816" total="7.551743425027504">
        <stand>4.9636998358791195e-08 3.374763784467593e-05 4.2750383713998525 8.12166601298509e-05 1.05213623827944e-20 4.3973420604375315 0.0004966313684847377 0.4275038371399852</stand>
        <channel-parameters>0.27285575721868177 3.3828369563657987 0.4096197837099571 0.20549794659941284 0.20814699529806988 0.0003686317978760983 2.7276027694478593</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.230614946999788" sigma-channel="9.389330728587089" sigma-noise="0.15527535281058666" total="17.89288332353826">
        <stand>3.189691947232849e-08 3.468448750357784e-09 0.0007638313013703519 8.34712712729876e-09 2.962535218061653e-20 8.794240691023912 12.435150250111175 7.638313013703518e-05</stand>
        <channel-parameters>0.24098777558792142 0.0006641063813736305 3.4298227800690626e-05 0.34918007070732665 0.3271077617731825 9.374034863850946 0.00037723843726085134</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.29518083526278" sigma-channel="6.684393475015586" sigma-noise="0.15443319089880647" total="13.995586358245061">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 8.551105022865352 8.122530166481143e-05 1.4158868950466463e-20 8.793114270861881 0.0014492921570677247 0.8551105022865353</stand>
        <channel-parameters>0.27096734861317273 6.3892548396156705 0.37517238178387885 0.21047021549827283 0.21001075091706303 0.001103219955096687 1.885724703927886</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.2308939773219" sigma-channel="9.644564508622981" sigma-noise="0.15308884479350324" total="18.028344130945882">
        <stand>1.6477732133963235e-08 2.7925382292483895e-09 0.0008294440354395237 6.720488980852719e-09 2.824742882337855e-20 8.792193368236182 12.436939592564846 8.294440354395233e-05</stand>
        <channel-parameters>0.24164899454121 0.0005259044621365508 2.7434669984553678e-05 0.3259589041279126 0.3497100579833892 9.629677235909863 0.0002178610908901989</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296372801461622" sigma-channel="8.710591158570196" sigma-noise="0.14934059247053816" total="15.069753979970804">
        <stand>4.9636998358791195e-08 3.374763784467593e-05 8.550432150453332 8.121666012985088e-05 1.2027435808122673e-20 8.795441673129003 0.0009900882282320017 0.8550432150453329</stand>
        <channel-parameters>0.27285575721868177 6.766255250231539 0.40961978370995716 0.20549794659941284 0.20814699529806993 0.0007349072708449746 5.455675436756163</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.229736387590496" sigma-channel="9.388790966107367" sigma-noise="0.15527535281058666" total="17.89185224273741">
        <stand>3.189691947232849e-08 3.4684487503590257e-09 0.0010007200287219542 8.347127127291413e-09 4.064873903852035e-20 8.793733220205278 12.43443305808114 0.00010007200287219539</stand>
        <channel-parameters>0.24098777558792142 0.0006672123083936758 3.4298227800690626e-05 0.34918007070732665 0.3271077617731825 9.373494220355822 0.00037721666875288097</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294985647080214" sigma-channel="6.684009872822277" sigma-noise="0.15443319089880647" total="13.995231675550974">
        <stand>2.7002159200350464e-07 3.3751228627549864e-05 8.551341881275068 8.122530166481143e-05 1.891129162324501e-20 8.792608685742726 0.0014503171407051114 0.855134188127507</stand>
        <channel-parameters>0.27096734861317273 6.38888551807212 0.37517238178387885 0.21047021549827283 0.21001075091706303 0.0011040001859127426 1.8856162788216313</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230015733076607" sigma-channel="9.644009550546377" sigma-noise="0.15308884479350324" total="18.027305279358615">
        <stand>1.6477732133963235e-08 2.7925382292483895e-09 0.000592610437568171 6.720488980860068e-09 1.7224041965474725e-20 8.791687415087742 12.436221744181381 5.9261043756817086e-05</stand>
        <channel-parameters>0.24164899454121 0.0005218226320696832 2.7434669984553678e-05 0.3259589041279126 0.3497100579833892 9.629121420052945 0.0002178485539156077</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.295845164454906" sigma-channel="8.710093902951968" sigma-noise="0.14934059247053816" total="15.069036024877292">
        <stand>4.9636998358791195e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 1.0040489502188477e-21 8.794936638293047 0.0009922045673903172 0.8550195229341615</stand>
        <channel-parameters>0.27285575721868177 6.765867691898247 0.40961978370995716 0.20549794659941284 0.20814699529806993 0.0007364781541164558 5.455362171515865</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.38406539136848" sigma-channel="15.632393672445623" sigma-noise="0.15527535281058666" total="29.8118536518409">
        <stand>3.189691947232848e-08 3.4684487503551326e-09 0.0013520458744239955 8.347127127294741e-09 3.4448083930949455e-21 14.656898661433644 20.725011352841943 0.00013520458744239954</stand>
        <channel-parameters>0.2409877755879214 0.0011078792779627329 3.4298227800690626e-05 0.34918007070732665 0.3271077617731825 15.6232112252532 0.0006287234725987622</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.49190301436483" sigma-channel="11.116359237773247" sigma-noise="0.15443319089880647" total="23.313416340463966">
        <stand>2.700215920035047e-07 3.375122862754986e-05 14.251920688371241 8.122530166481144e-05 6.1312991833804975e-21 14.65502192306342 0.0024158285896586705 1.4251920688371242</stand>
        <channel-parameters>0.27096734861317273 10.648634958844935 0.3751723817838788 0.21047021549827283 0.21001075091706306 0.0018389600020998302 3.1428383648443923</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.384530546957365" sigma-channel="16.0582136889947" sigma-noise="0.15308884479350324" total="30.03771053468005">
        <stand>1.6477732133963235e-08 2.79253822925119e-09 0.0013034314039195704 6.720488980845868e-09 2.2965389287299634e-21 14.65348696267749 20.72799337148026 0.00013034314039195703</stand>
        <channel-parameters>0.24164899454120997 0.0008751468268719624 2.7434669984553678e-05 0.3259589041279125 0.3497100579833893 16.04927678789747 0.00036309763915880113</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.49377876777148" sigma-channel="14.497401887106381" sigma-noise="0.14934059247053816" total="25.103623887223858">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985086e-05 1.4581143924629788e-21 14.658901110269689 0.0016508524934394418 1.4250641246251081</stand>
        <channel-parameters>0.27285575721868177 11.276962897608138 0.4096197837099572 0.20549794659941284 0.20814699529806988 0.0012253690791654518 9.09268797284684</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.38318683195557" sigma-channel="15.631853346754308" sigma-noise="0.15527535281058666" total="29.810822250243064">
        <stand>3.189691947232848e-08 3.468448750356523e-09 0.001588873009063181 8.347127127297039e-09 1.1482694643649817e-21 14.65639119061501 20.724294160811912 0.0001588873009063181</stand>
        <channel-parameters>0.2409877755879214 0.001110985204982778 3.4298227800690626e-05 0.34918007070732665 0.3271077617731825 15.622670581758078 0.0006287017040907919</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.491707782921697" sigma-channel="11.115974801540553" sigma-noise="0.15443319089880647" total="23.31306143044258">
        <stand>2.700215920035047e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 5.441104012172835e-21 14.654516337944264 0.0024168535732960565 1.425215748519613</stand>
        <channel-parameters>0.27096734861317273 10.648265637301384 0.3751723817838788 0.21047021549827283 0.21001075091706306 0.0018397402329158859 3.142729939738137</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.383652302714953" sigma-channel="16.05765818225527" sigma-noise="0.15308884479350324" total="30.03667136547717">
        <stand>1.6477732133963235e-08 2.792538229250511e-09 0.001066659384426587 6.72048898084625e-09 1.1482694643649817e-21 14.65298100952905 20.72727552309679 0.00010666593844265867</stand>
        <channel-parameters>0.24164899454120997 0.0008710649968050947 2.7434669984553678e-05 0.3259589041279125 0.3497100579833893 16.04872097204055 0.0003630851021842099</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.49325117402852" sigma-channel="14.496903942580587" sigma-noise="0.14934059247053816" total="25.10290561299208">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 14.250404386740504 8.121666012985086e-05 4.526146867563165e-21 14.658396075433728 0.0016529688325977576 1.42504043867405</stand>
        <channel-parameters>0.27285575721868177 11.276575339274842 0.4096197837099572 0.20549794659941284 0.20814699529806988 0.001226939962436933 9.092374707606545</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.5388019074941566" sigma-channel="1.6518501376873718" sigma-noise="0.15527535281058666" total="3.032859119389526">
        <stand>3.189691947232849e-08 3.4684487503567944e-09 0.00026550714825304944 8.347127127317995e-09 1.7798176697657218e-20 1.4659182280117482 2.0728238716977083 2.6550714825304937e-05</stand>
        <channel-parameters>0.2409877755879214 0.0001127716644189917 3.4298227800702586e-05 0.34918007070732676 0.3271077617731825 1.562564412098125 6.288214308864376e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.0494445317698458" sigma-channel="1.2392197592915166" sigma-noise="0.15443319089880647" total="2.399945439186282">
        <stand>2.700215920035047e-07 3.375122862754985e-05 1.4253223547214746 8.122530166481144e-05 4.894197227189184e-22 1.4657297056099612 0.00024112161632878915 0.1425322354721474</stand>
        <channel-parameters>0.27096734861317273 1.0650261640264145 0.37517238178387885 0.2104702154982728 0.21001075091706314 0.00018354489634256455 0.3143326277822538</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.5388482562016135" sigma-channel="1.6921986686844908" sigma-noise="0.15308884479350324" total="3.054950571894044">
        <stand>1.6477732133963268e-08 2.792538229258838e-09 7.090399824195896e-08 6.7204889808526816e-09 1.940575394776819e-20 1.465576375184547 2.0731223689205835 7.090399824194655e-09</stand>
        <channel-parameters>0.24164899454120997 8.541958571135443e-05 2.7434669984622982e-05 0.3259589041279125 0.34971005798338906 1.6051777959253595 3.6315405554423866e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.0494489276163574" sigma-channel="1.5578564885484472" sigma-noise="0.14934059247053816" total="2.578654757500466">
        <stand>4.9636998358791175e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 7.214736697793646e-21 1.4661173767031503 0.0001641328967224483 0.14249338042510176</stand>
        <channel-parameters>0.27285575721868177 1.1278729942872292 0.40961978370995716 0.20549794659941278 0.20814699529806985 0.00012183001044419021 0.9094097666428177</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.5379233203637126" sigma-channel="1.6513387260912913" sigma-noise="0.15527535281058666" total="3.031845115358836">
        <stand>3.189691947232849e-08 3.4684487503576224e-09 2.858474009577051e-05 8.347127127308196e-09 3.1003275537854506e-21 1.4654107571931172 2.0721066796676775 2.8584740095770487e-06</stand>
        <channel-parameters>0.2409877755879214 0.00010911478387563679 3.4298227800702586e-05 0.34918007070732676 0.3271077617731825 1.5620237686030032 6.286037458067331e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.0489165554537134" sigma-channel="1.2388809229593767" sigma-noise="0.15443319089880647" total="2.3993196125018805">
        <stand>2.700215920035047e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481144e-05 4.894197227189184e-22 1.4652241204908079 0.00024214659996617578 0.14250854626352624</stand>
        <channel-parameters>0.27096734861317273 1.0646638955882168 0.37517238178387885 0.2104702154982728 0.21001075091706314 0.00018432512715862054 0.3142242026759993</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.5379700342929277" sigma-channel="1.6916714448568444" sigma-noise="0.15308884479350324" total="3.053928677410967">
        <stand>1.6477732133963268e-08 2.79253822925801e-09 0.00023693817483696984 6.7204889808526816e-09 1.940575394776819e-20 1.465070422036107 2.07240452053712 2.3693817483696982e-05</stand>
        <channel-parameters>0.24164899454120997 8.920159665679243e-05 2.7434669984622982e-05 0.3259589041279125 0.34971005798338906 1.6046219800684418 3.630286857983267e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.0492541036625016" sigma-channel="1.557389705218051" sigma-noise="0.14934059247053816" total="2.578217928697305">
        <stand>4.9636998358791175e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985086e-05 7.483112446078121e-21 1.465612341867191 0.00016624923588076394 0.14251707590481402</stand>
        <channel-parameters>0.27285575721868177 1.1274808294010685 0.40961978370995716 0.20549794659941278 0.20814699529806985 0.00012340089371567142 0.9090965014025206</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.615527127910464" sigma-channel="4.717669010699108" sigma-noise="0.15527535281058666" total="8.959730172591211">
        <stand>3.189691947232849e-08 3.468448750356717e-09 0.0005595951874513599 8.347127127319485e-09 9.300982661356351e-21 4.397247213216613 6.217754423063094 5.5959518745135996e-05</stand>
        <channel-parameters>0.24098777558792142 0.00033465811271362017 3.429822780070257e-05 0.3491800707073268 0.32710776177318246 4.6871525927992534 0.00018862466075796083</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805605800913" sigma-channel="3.376067598744918" sigma-noise="0.15443319089880647" total="7.015496832617316">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 4.275730168229553 8.122530166481144e-05 1.4682591681567552e-21 4.39668353171073 0.0007243898326237542 0.42757301682295534</stand>
        <channel-parameters>0.27096734861317273 3.194716223641046 0.37517238178387885 0.2104702154982728 0.21001075091706306 0.0005514149198437497 0.942889458240507</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.61566653925263" sigma-channel="4.844682617749355" sigma-noise="0.15308884479350324" total="9.027334196661553">
        <stand>1.6477732133963264e-08 2.792538229256568e-09 0.00023708383108817662 6.720488980855131e-09 2.5147101269593102e-20 4.396223172405201 6.2186492583782895 2.3708383108817657e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002600407680795013 2.7434669984622982e-05 0.32595890412791256 0.34971005798338917 4.814977571919162 0.0001089336796886804</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.148151912029839" sigma-channel="4.383553688284592" sigma-noise="0.14934059247053816" total="7.552325303112219">
        <stand>4.963699835879118e-08 3.3747637844675936e-05 4.2750383713998525 8.121666012985088e-05 1.1425950480330535e-20 4.397847095273491 0.0004945150293256607 0.4275038371399852</stand>
        <channel-parameters>0.27285575721868177 3.383226817975528 0.4096197837099571 0.20549794659941276 0.20814699529806988 0.00036706091460405194 2.727916034688156</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.614648540779611" sigma-channel="4.717131864517225" sigma-noise="0.15527535281058666" total="8.958700567718026">
        <stand>3.189691947232849e-08 3.468448750356717e-09 0.0003226804775950997 8.347127127304788e-09 2.0324369519260175e-20 4.396739742397982 6.217037231033063 3.226804775950997e-05</stand>
        <channel-parameters>0.24098777558792142 0.0003310012321702652 3.429822780070257e-05 0.3491800707073268 0.32710776177318246 4.686611949304131 0.00018860289224999034</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.1472776348908935" sigma-channel="3.375694509231801" sigma-noise="0.15443319089880647" total="7.014854620770033">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 4.275493283840658 8.122530166481144e-05 1.4682591681567552e-21 4.396177946591575 0.0007254148162611408 0.42754932838406573</stand>
        <channel-parameters>0.27096734861317273 3.194353955202848 0.37517238178387885 0.2104702154982728 0.21001075091706306 0.0005521951506598057 0.9427810331342523</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.614788317342723" sigma-channel="4.844130210456999" sigma-noise="0.15308884479350324" total="9.026296849107146">
        <stand>1.6477732133963264e-08 2.7925382292590514e-09 0.00047394340541745823 6.720488980847781e-09 2.5147101269593102e-20 4.395717219256762 6.217931409994825 4.739434054174582e-05</stand>
        <channel-parameters>0.24164899454120994 0.00026382277902493927 2.7434669984622982e-05 0.32595890412791256 0.34971005798338917 4.814421756062242 0.00010892114271408923</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.147957082666993" sigma-channel="4.383056068896843" sigma-noise="0.14934059247053816" total="7.551877872818663">
        <stand>4.963699835879118e-08 3.374763784467594e-05 4.275275318497622 8.121666012985088e-05 4.0256362242671125e-22 4.3973420604375315 0.0004966313684839762 0.4275275318497621</stand>
        <channel-parameters>0.27285575721868177 3.3828346530893665 0.4096197837099571 0.20549794659941276 0.20814699529806988 0.000368631797875533 2.727602769447859</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.230614960859452" sigma-channel="9.389330728826865" sigma-noise="0.15527535281058666" total="17.892883335461576">
        <stand>3.189691947232849e-08 3.4684487503566004e-09 0.0010007200287222605 8.347127127318051e-09 4.064873903852035e-20 8.794240691023912 12.435150250111175 0.00010007200287222604</stand>
        <channel-parameters>0.24098777558792142 0.0006674877851555629 3.429822780070258e-05 0.3491800707073269 0.3271077617731825 9.374034863850946 0.0003772384372619363</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295347215055497" sigma-channel="6.684390104172247" sigma-noise="0.15443319089880647" total="13.995730913888705">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 8.551341881275068 8.122530166481144e-05 2.9365183363135104e-21 8.793114270861885 0.0014492921570662017 0.855134188127507</stand>
        <channel-parameters>0.27096734861317273 6.389251313062994 0.37517238178387885 0.21047021549827283 0.21001075091706303 0.0011032199550955273 1.8857247039278862</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230893966155183" sigma-channel="9.644564508409381" sigma-noise="0.15308884479350324" total="18.02834412139763">
        <stand>1.647773213396326e-08 2.7925382292587504e-09 0.0005926104375699585 6.720488980858805e-09 1.7224041965474725e-20 8.792193368236182 12.436939592564846 5.926104375699583e-05</stand>
        <channel-parameters>0.24164899454121 0.0005219725416317216 2.743466998462298e-05 0.3259589041279126 0.3497100579833891 9.629677235909863 0.00021786109089006524</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.296206409209256" sigma-channel="8.710592947720558" sigma-noise="0.14934059247053816" total="15.069619244404198">
        <stand>4.963699835879118e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 2.285190096066107e-20 8.795441673129002 0.0009900882282304784 0.8550195229341615</stand>
        <channel-parameters>0.27285575721868177 6.766257553507974 0.40961978370995716 0.20549794659941276 0.20814699529806993 0.0007349072708438439 5.455675436756163</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736373730033" sigma-channel="9.388790965867676" sigma-noise="0.15527535281058666" total="17.89185223081346">
        <stand>3.189691947232849e-08 3.4684487503566004e-09 0.0007638313013706587 8.347127127303354e-09 2.962535218061653e-20 8.793733220205278 12.43443305808114 7.638313013706584e-05</stand>
        <channel-parameters>0.24098777558792142 0.000663830904612208 3.429822780070258e-05 0.3491800707073269 0.3271077617731825 9.373494220355822 0.0003772166687539658</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.294819262394581" sigma-channel="6.684013243664374" sigma-noise="0.15443319089880647" total="13.995087114658514">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 8.551105022865352 8.122530166481144e-05 2.9365183363135104e-21 8.792608685742728 0.0014503171407035881 0.8551105022865353</stand>
        <channel-parameters>0.27096734861317273 6.388889044624794 0.37517238178387885 0.21047021549827283 0.21001075091706303 0.0011040001859115832 1.8856162788216324</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.23001574424397" sigma-channel="9.644009550759929" sigma-noise="0.15308884479350324" total="18.027305288907385">
        <stand>1.647773213396326e-08 2.792538229259992e-09 0.0008294440354413112 6.720488980844107e-09 2.824742882337855e-20 8.791687415087742 12.436221744181381 8.29444035441311e-05</stand>
        <channel-parameters>0.24164899454121 0.0005257545525771595 2.743466998462298e-05 0.3259589041279126 0.3497100579833891 9.629121420052945 0.00021784855391547404</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.296011561595709" sigma-channel="8.710092113802192" sigma-noise="0.14934059247053816" total="15.06917076571813">
        <stand>4.963699835879118e-08 3.374763784467594e-05 8.550432150453332 8.121666012985088e-05 1.1828514102757247e-20 8.794936638293043 0.0009922045673887944 0.8550432150453329</stand>
        <channel-parameters>0.27285575721868177 6.7658653886218145 0.40961978370995716 0.20549794659941276 0.20814699529806993 0.0007364781541153255 5.455362171515865</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.3840654052247" sigma-channel="15.63239367268563" sigma-noise="0.15527535281058666" total="29.811853663764982">
        <stand>3.189691947232848e-08 3.468448750357655e-09 0.0015888730090636916 8.34712712730718e-09 1.1482694643649817e-21 14.656898661433644 20.725011352841943 0.00015888730090636916</stand>
        <channel-parameters>0.2409877755879214 0.0011112606817448199 3.429822780070258e-05 0.3491800707073268 0.3271077617731825 15.6232112252532 0.0006287234726005705</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.49206935187597" sigma-channel="11.11635585960142" sigma-noise="0.15443319089880647" total="23.313560936284283">
        <stand>2.700215920035047e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 2.759133691885546e-21 14.65502192306342 0.0024158285896561317 1.425215748519613</stand>
        <channel-parameters>0.27096734861317273 10.648631432292257 0.3751723817838788 0.21047021549827283 0.21001075091706306 0.0018389600020978975 3.1428383648443936</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.384530535793424" sigma-channel="16.0582136887809" sigma-noise="0.15308884479350324" total="30.037710525131224">
        <stand>1.6477732133963264e-08 2.792538229257787e-09 0.0010666593844295665 6.720488980859647e-09 1.1482694643649817e-21 14.65348696267749 20.72799337148026 0.0001066659384429566</stand>
        <channel-parameters>0.24164899454120997 0.0008712149063680154 2.7434669984622982e-05 0.3259589041279125 0.3497100579833891 16.04927678789747 0.00036309763915857833</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.493612417804826" sigma-channel="14.497403678735264" sigma-noise="0.14934059247053816" total="25.103489119402713">
        <stand>4.963699835879118e-08 3.374763784467594e-05 14.250404386740504 8.121666012985086e-05 1.2237858430181354e-21 14.658901110269687 0.0016508524934369035 1.42504043867405</stand>
        <channel-parameters>0.27285575721868177 11.276965200884572 0.4096197837099572 0.20549794659941276 0.20814699529806988 0.0012253690791635677 9.09268797284684</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.383186818098874" sigma-channel="15.63185334651435" sigma-noise="0.15527535281058666" total="29.8108222383186">
        <stand>3.189691947232848e-08 3.4684487503577514e-09 0.001352045874424506 8.347127127306416e-09 3.4448083930949455e-21 14.656391190615011 20.724294160811912 0.0001352045874424506</stand>
        <channel-parameters>0.2409877755879214 0.001107603801201465 3.429822780070258e-05 0.3491800707073268 0.3271077617731825 15.622670581758078 0.0006287017040926</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491541442475572" sigma-channel="11.115978179712135" sigma-noise="0.15443319089880647" total="23.3129168314688">
        <stand>2.700215920035047e-07 3.375122862754985e-05 14.251920688371241 8.122530166481144e-05 3.610173493263962e-21 14.654516337944266 0.002416853573293519 1.4251920688371242</stand>
        <channel-parameters>0.27096734861317273 10.648269163854058 0.3751723817838788 0.21047021549827283 0.21001075091706306 0.0018397402329139538 3.142729939738138</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.383652313879285" sigma-channel="16.057658182469044" sigma-noise="0.15308884479350324" total="30.0366713750263">
        <stand>1.6477732133963264e-08 2.792538229257043e-09 0.00130343140392255 6.720488980859073e-09 2.2965389287299634e-21 14.652981009529055 20.72727552309679 0.00013034314039225495</stand>
        <channel-parameters>0.24164899454120997 0.0008749969173134532 2.7434669984622982e-05 0.3259589041279125 0.3497100579833891 16.04872097204055 0.0003630851021839872</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.493417526927473" sigma-channel="14.496902150951886" sigma-noise="0.14934059247053816" total="25.1030403839816">
        <stand>4.963699835879118e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985088e-05 3.213388363106348e-23 14.658396075433727 0.001652968832595219 1.4250641246251081</stand>
        <channel-parameters>0.27285575721868177 11.27657303599841 0.4096197837099572 0.20549794659941276 0.20814699529806988 0.0012269399624350488 9.092374707606544</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.5197954082526635" sigma-channel="1.1940353000879653" sigma-noise="0.15527535281058666" total="2.792704716309588">
        <stand>7.176370794651259e-09 6.986305863356461e-06 0.2952110375306075 1.681315982703426e-05 1.0809950589179636e-21 2.502268535574879 0.00015081435282921255 0.029521103753060742</stand>
        <channel-parameters>0.2409877755879214 0.2235071522169826 0.0690850369237977 0.34410956704425616 0.32244359068886075 0.00011368893603658041 1.044287184744479</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.932894910564277" sigma-channel="1.3988676814668595" sigma-noise="0.15443319089880647" total="2.3909753524427932">
        <stand>2.716379377293418e-08 1.686975710299458e-05 0.7122714404781494 4.059855493925177e-05 2.3826591385573373e-20 1.0365979129533625 1.465995767130028 0.07122714404781492</stand>
        <channel-parameters>0.27096734861317273 0.5323314957666737 0.18752108322598385 0.047268168250901584 0.4674015678397244 1.1159349593510193 0.3144155997211253</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.781308149124313" sigma-channel="1.3653908925904192" sigma-noise="0.15308884479350324" total="2.2496193469353334">
        <stand>9.015543223728938e-08 4.073520922832339e-05 1.7201492650181422 9.803286554282609e-05 1.5160429890066113e-21 0.42959989205347154 0.00012137810250695783 0.17201492650181416</stand>
        <channel-parameters>0.24164899454120997 1.2738320921193582 0.4001939920553039 0.05517204165553843 0.0591569102208023 9.398067281342642e-05 0.12865115536233204</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329145940652985" sigma-channel="1.629775327553494" sigma-noise="0.14934059247053816" total="2.5327117993984567">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 0.7126566666353508 4.062057636556175e-05 1.4295954831344022e-20 1.036585479597941 1.4658414135770483 0.07126566666353505</stand>
        <channel-parameters>0.27285575721868177 0.5641063859278254 0.20487165660878495 0.45703535621870167 0.046805372995833115 1.0880419360879632 0.9091873455274554</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.51888762818828" sigma-channel="1.193704146253291" sigma-noise="0.15527535281058666" total="2.7917440619463543">
        <stand>7.176370794651259e-09 6.986305863356461e-06 0.2948066196663864 1.6813159827034253e-05 2.8314703228825574e-20 2.501402568169922 0.00015044033869949212 0.02948066196663862</stand>
        <channel-parameters>0.2409877755879214 0.22342653667206028 0.0690850369237977 0.34410956704425616 0.32244359068886075 0.00011340699159513381 1.0439257852043857</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.9323840794657687" sigma-channel="1.3984662919634137" sigma-noise="0.15443319089880647" total="2.390327553031562">
        <stand>2.716379377293418e-08 1.6869757102994576e-05 0.7124389760981552 4.059855493925177e-05 2.3826591385573373e-20 1.0362411350600225 1.4654922555370344 0.07124389760981552</stand>
        <channel-parameters>0.27096734861317273 0.532143946203896 0.18752108322598385 0.047268168250901584 0.4674015678397244 1.115551679807068 0.3143076103732559</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.7812042998071438" sigma-channel="1.3649793476153602" sigma-noise="0.15308884479350324" total="2.2492873474654416">
        <stand>9.015543223728938e-08 4.073520922832339e-05 1.7200798329672617 9.803286554282609e-05 3.211881539773594e-22 0.42945005949588533 0.00012116987884907003 0.1720079832967261</stand>
        <channel-parameters>0.24164899454120997 1.2733954892036436 0.4001939920553039 0.05517204165553843 0.0591569102208023 9.381944933851794e-05 0.12860628539432958</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.9324004550644454" sigma-channel="1.629281171367555" sigma-noise="0.14934059247053816" total="2.532001434965146">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 0.7128242000974424 4.062057636556176e-05 1.4295954831344022e-20 1.0362268695629289 1.4653347289773508 0.07128242000974423</stand>
        <channel-parameters>0.27285575721868177 0.5639106007349876 0.20487165660878495 0.45703535621870167 0.046805372995833115 1.0876658421341872 0.9088730746929542</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.558478431698295" sigma-channel="3.2476572125654495" sigma-noise="0.15527535281058666" total="8.22812153580434">
        <stand>7.176370794651257e-09 6.9863058633564595e-06 0.8852286881572424 1.681315982703426e-05 1.880378853905376e-20 7.50593963931968 0.0004520690443579172 0.08852286881572423</stand>
        <channel-parameters>0.24098777558792142 0.6704408411060255 0.06908503692379768 0.3441095670442562 0.3224435906888607 0.0003407848636682946 3.1325001546933433</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.798173874711787" sigma-channel="3.8696021158729987" sigma-noise="0.15443319089880647" total="6.9725526478478645">
        <stand>2.7163793772934185e-08 1.6869757102994576e-05 2.136981859776315 4.0598554939251764e-05 2.7386226725104817e-20 3.109436960966746 4.39748378979709 0.21369818597763143</stand>
        <channel-parameters>0.27096734861317273 1.5968069377372434 0.1875210832259838 0.047268168250901556 0.4674015678397244 3.347421598509106 0.9431388098155065</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.343820585425731" sigma-channel="3.869691914612019" sigma-noise="0.15308884479350324" total="6.599573483008856">
        <stand>9.015543223728938e-08 4.073520922832338e-05 5.1603783618755195 9.803286554282609e-05 4.5481289670198335e-21 1.2886498436028284 0.0003639260838629856 0.516037836187552</stand>
        <channel-parameters>0.24164899454120994 3.8210596734423596 0.4001939920553039 0.05517204165553845 0.05915691022080229 0.00028178079496537074 0.38590859611899375</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.798229617117832" sigma-channel="4.61310294717209" sigma-noise="0.14934059247053816" total="7.41097079380223">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 2.1381375360899697 4.062057636556175e-05 2.6352784207176333e-20 3.1093978287588113 4.3970175561314475 0.2138137536089969</stand>
        <channel-parameters>0.27285575721868177 1.692123372590638 0.204871656608785 0.45703535621870167 0.046805372995833115 3.2637497143101126 2.7272477657478644</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.557570653186578" sigma-channel="3.2472919861180976" sigma-noise="0.15527535281058666" total="8.227143480954023">
        <stand>7.176370794651257e-09 6.986305863356458e-06 0.8848242834337388 1.681315982703426e-05 3.2429851767538905e-21 7.505073671914722 0.00045169503022819685 0.08848242834337387</stand>
        <channel-parameters>0.24098777558792142 0.6703602255611032 0.06908503692379768 0.3441095670442562 0.3224435906888607 0.00034050291922684803 3.1321387551532514</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.797663041584332" sigma-channel="3.8691668449015086" sigma-noise="0.15443319089880647" total="6.97188628908197">
        <stand>2.7163793772934185e-08 1.686975710299458e-05 2.137149389952599 4.0598554939251764e-05 3.289792015405673e-20 3.1090801830734067 4.396980278204097 0.2137149389952599</stand>
        <channel-parameters>0.27096734861317273 1.5966193881744657 0.1875210832259838 0.047268168250901556 0.4674015678397244 3.347038318965156 0.9430308204676372</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.343716738308736" sigma-channel="3.869256324354387" sigma-noise="0.15308884479350324" total="6.599233991702187">
        <stand>9.015543223728938e-08 4.073520922832338e-05 5.1603089320806905 9.803286554282609e-05 1.7922822525438777e-21 1.2885000110452425 0.00036371786020509785 0.5160308932080689</stand>
        <channel-parameters>0.24164899454120994 3.820623070526646 0.4001939920553039 0.05517204165553845 0.05915691022080229 0.00028161957149046236 0.3858637261509912</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.797715476086947" sigma-channel="4.612579251614005" sigma-noise="0.14934059247053816" total="7.410242553833009">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 2.1383050641084096 4.062057636556176e-05 3.737617106508016e-20 3.1090392187237987 4.396510871531749 0.21383050641084095</stand>
        <channel-parameters>0.27285575721868177 1.6919275873978006 0.204871656608785 0.45703535621870167 0.046805372995833115 3.2633736203563366 2.7269334949133635</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.116502969227062" sigma-channel="6.428922919930578" sigma-noise="0.15527535281058666" total="16.42753244903962">
        <stand>7.176370794651259e-09 6.9863058633564595e-06 1.7702551517771419 1.681315982703426e-05 2.6584190220203693e-20 15.011446294936878 0.0009039510816509741 0.17702551517771417</stand>
        <channel-parameters>0.24098777558792142 1.3408413744395897 0.06908503692379768 0.34410956704425616 0.32244359068886075 0.0006814287551158659 6.264819609616643</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596092331236715" sigma-channel="7.674897760611152" sigma-noise="0.15443319089880647" total="13.906734433390616">
        <stand>2.7163793772934182e-08 1.686975710299458e-05 4.2740474938273145 4.0598554939251764e-05 2.7213986305450064e-20 6.218695532986824 8.794715823797684 0.4274047493827313</stand>
        <channel-parameters>0.27096734861317273 3.1935201006930978 0.18752108322598376 0.047268168250901556 0.46740156783972436 6.694651557246238 1.8862236249570785</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.687589241417836" sigma-channel="7.695414999529199" sigma-noise="0.15308884479350324" total="13.170702790764413">
        <stand>9.015543223728937e-08 4.073520922832338e-05 10.320722005046434 9.803286554282609e-05 1.927128923864156e-21 2.5772247709268643 0.0007277480558970274 1.032072200504643</stand>
        <channel-parameters>0.24164899454121 7.641901045426864 0.4001939920553039 0.05517204165553844 0.05915691022080229 0.0005634809781932873 0.7717947572539858</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.59620216206226" sigma-channel="9.17254377956422" sigma-noise="0.14934059247053816" total="14.786134267752312">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 4.276358845375582 4.0620576365561744e-05 1.9635407840641187e-20 6.218616352500116 8.793781769963047 0.42763588453755813</stand>
        <channel-parameters>0.27285575721868177 3.3841488525848575 0.204871656608785 0.45703535621870167 0.046805372995833115 6.527311381643339 5.4543383960784775</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.115595195960559" sigma-channel="6.428553931948112" sigma-noise="0.15527535281058666" total="16.426552718671736">
        <stand>7.176370794651259e-09 6.9863058633564595e-06 1.7698507914048214 1.681315982703426e-05 2.6584190220203693e-20 15.01058032753192 0.0009035770675212537 0.1769850791404821</stand>
        <channel-parameters>0.24098777558792142 1.340760758894668 0.06908503692379768 0.34410956704425616 0.32244359068886075 0.0006811468106744193 6.264458210076548</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.595581491269147" sigma-channel="7.674458854724982" sigma-noise="0.15443319089880647" total="13.906066246210013">
        <stand>2.7163793772934182e-08 1.6869757102994576e-05 4.2742150056305155 4.059855493925177e-05 2.7213986305450064e-20 6.218338755093483 8.79421231220469 0.4274215005630514</stand>
        <channel-parameters>0.27096734861317273 3.1933325511303208 0.18752108322598376 0.047268168250901556 0.46740156783972436 6.694268277702287 1.8861156356092088</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687485401727367" sigma-channel="7.694976932653178" sigma-noise="0.15308884479350324" total="13.170362576656737">
        <stand>9.015543223728937e-08 4.073520922832338e-05 10.320652582865986 9.803286554282609e-05 6.340411219563713e-21 2.577074938369278 0.0007275398322391397 1.032065258286599</stand>
        <channel-parameters>0.24164899454121 7.641464442511147 0.4001939920553039 0.05517204165553844 0.05915691022080229 0.0005633197547183789 0.7717498872859839</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595688014187713" sigma-channel="9.17201703500635" sigma-noise="0.14934059247053816" total="14.785404276697433">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 4.276526355021176 4.0620576365561744e-05 2.5147101269593102e-20 6.218257742465105 8.793275085363348 0.4276526355021175</stand>
        <channel-parameters>0.27285575721868177 3.3839530673920204 0.204871656608785 0.45703535621870167 0.046805372995833115 6.526935287689563 5.454024125243978</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.19386901725785" sigma-channel="10.691059921062244" sigma-noise="0.15527535281058666" total="27.36884924014305">
        <stand>7.176370794651257e-09 6.986305863356461e-06 2.9502904136028785 1.6813159827034243e-05 3.3281171908142023e-21 25.01878850242648 0.001506460464708384 0.2950290413602878</stand>
        <channel-parameters>0.2409877755879214 2.2347087522176774 0.06908503692379768 0.34410956704425616 0.32244359068886075 0.0011356206103792948 10.441245549514372</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.326650278386033" sigma-channel="12.768446916998064" sigma-noise="0.15443319089880647" total="23.16412090422789">
        <stand>2.716379377293418e-08 1.6869757102994576e-05 7.123468348757038 4.059855493925177e-05 5.7413473218249085e-22 10.364373629013592 14.657691869131815 0.7123468348757037</stand>
        <channel-parameters>0.27096734861317273 5.322470984634237 0.1875210832259838 0.04726816825090156 0.46740156783972436 11.157624835562416 3.143670045145841</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.812614112895087" sigma-channel="12.809935823009525" sigma-noise="0.15308884479350324" total="21.9409916256976">
        <stand>9.015543223728938e-08 4.073520922832338e-05 17.201180191992115 9.803286554282609e-05 2.1561590619621986e-22 4.2953246740255775 0.0012128440186090835 1.7201180191992116</stand>
        <channel-parameters>0.24164899454120997 12.736356208072866 0.4001939920553039 0.05517204165553843 0.0591569102208023 0.0009390812224971763 1.2863096387673087</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.326832227117468" sigma-channel="15.268343261588418" sigma-noise="0.14934059247053816" total="24.630693301273478">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 7.127320600618002 4.062057636556175e-05 5.7413473218249085e-22 10.364241050821859 14.656134055071846 0.7127320600618001</stand>
        <channel-parameters>0.27285575721868177 5.640182825910484 0.20487165660878495 0.45703535621870167 0.046805372995833115 10.878726938087638 9.090459236519296</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.19296125642566" sigma-channel="10.690690115469852" sigma-noise="0.15527535281058666" total="27.367869161627468">
        <stand>7.176370794651257e-09 6.986305863356461e-06 2.9498861583670597 1.6813159827034247e-05 4.574435299017478e-22 25.017922535021523 0.0015060864505786632 0.29498861583670594</stand>
        <channel-parameters>0.2409877755879214 2.2346281366727547 0.06908503692379768 0.34410956704425616 0.32244359068886075 0.0011353386659378477 10.440884149974277</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.326139422204143" sigma-channel="12.768007223809503" sigma-noise="0.15443319089880647" total="23.163452312731277">
        <stand>2.716379377293418e-08 1.6869757102994576e-05 7.123635817006011 4.059855493925177e-05 5.7413473218249085e-22 10.364016851120253 14.657188357538818 0.7123635817006009</stand>
        <channel-parameters>0.27096734861317273 5.322283435071461 0.1875210832259838 0.04726816825090156 0.46740156783972436 11.157241556018464 3.143562055797971</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.81251029080959" sigma-channel="12.809497222299505" sigma-noise="0.15308884479350324" total="21.940651269793623">
        <stand>9.015543223728938e-08 4.0735209228323396e-05 17.201110787861918 9.803286554282609e-05 1.5298461915827028e-21 4.29517484146799 0.0012126357949511955 1.720111078786192</stand>
        <channel-parameters>0.24164899454120997 12.735919605157155 0.4001939920553039 0.05517204165553843 0.0591569102208023 0.0009389199990222679 1.2862647687993067</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.326318063020196" sigma-channel="15.267815859657196" sigma-noise="0.14934059247053816" total="24.629962923439003">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 7.127488066709927 4.062057636556175e-05 5.7413473218249085e-22 10.363882440786847 14.65562737047215 0.7127488066709925</stand>
        <channel-parameters>0.27285575721868177 5.639987040717645 0.20487165660878495 0.45703535621870167 0.046805372995833115 10.878350844133864 9.090144965684795</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.7812193238231262" sigma-channel="1.3990427654651614" sigma-noise="0.15527535281058666" total="2.270280461606401">
        <stand>1.320828491881421e-07 4.0735703437971604e-05 1.7201700973274487 9.803405490183299e-05 1.047844945597368e-21 0.42914709619072927 0.00015081435282903312 0.17201700973274486</stand>
        <channel-parameters>0.2409877755879214 1.3032127288821003 0.4028205508278573 0.05904564291422493 0.0552722747295182 0.00011368893603644509 0.17909861390278844</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.932799098133411" sigma-channel="1.3991964050625874" sigma-noise="0.15443319089880647" total="2.391090241738396">
        <stand>8.264000559107266e-08 1.6875321135980726e-05 0.7125052493537558 4.061194527424551e-05 1.647766681363749e-20 1.0362569154933685 1.465995767130028 0.07125052493537555</stand>
        <channel-parameters>0.27096734861317273 0.532506667660771 0.18758293198209197 0.46820032733017997 0.047218659967946434 1.1159349593510193 0.31436378065613946</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.5198017574880973" sigma-channel="0.9457588146060215" sigma-noise="0.15308884479350324" total="2.695792430222568">
        <stand>1.0392173866599393e-07 6.993665918315166e-06 0.2955218261186799 1.6830872446947663e-05 7.060893539759737e-21 2.5022378785330575 0.0001213781025067783 0.029552182611867976</stand>
        <channel-parameters>0.24164899454120997 0.21870178604524695 0.06870771344917108 0.32122415253035097 0.34470415401717697 9.398067281328742e-05 0.7493386143376759</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.9329797101830444" sigma-channel="1.631469898226895" sigma-noise="0.14934059247053816" total="2.5338522453685517">
        <stand>4.601928581308278e-08 1.6875103776263106e-05 0.7124971951242111 4.0611422178958264e-05 2.1644879403279904e-20 1.036817598566518 1.4658414135770483 0.07124971951242111</stand>
        <channel-parameters>0.27285575721868177 0.5639800960911818 0.204825487067578 0.04617377580212683 0.4630782177338477 1.0880419360879632 0.9092898479781789</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.781115948116604" sigma-channel="1.3986178863105976" sigma-noise="0.15527535281058666" total="2.269937542694443">
        <stand>1.320828491881421e-07 4.073570343797161e-05 1.7201007383460734 9.803405490183299e-05 7.893861973866027e-22 0.42899880089998965 0.00015044033869931266 0.17201007383460729</stand>
        <channel-parameters>0.2409877755879214 1.3027651030526517 0.4028205508278573 0.05904564291422493 0.0552722747295182 0.00011340699159499853 0.17903672489740716</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.9322875274633808" sigma-channel="1.398795377793118" sigma-noise="0.15443319089880647" total="2.3904420528799952">
        <stand>8.264000559107266e-08 1.6875321135980726e-05 0.7126727297348889 4.0611945274245504e-05 1.647766681363749e-20 1.035898688054267 1.4654922555370344 0.07126727297348888</stand>
        <channel-parameters>0.27096734861317273 0.5323198627360225 0.18758293198209197 0.46820032733017997 0.047218659967946434 1.115551679807068 0.314255809182608</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.5188945452534046" sigma-channel="0.9455349535716485" sigma-noise="0.15308884479350324" total="2.694865910009866">
        <stand>1.0392173866599393e-07 6.993665918315167e-06 0.29511741316089685 1.683087244694767e-05 7.636955604112029e-21 2.5013725201710217 0.00012116987884889061 0.02951174131608968</stand>
        <channel-parameters>0.24164899454120997 0.21862157767776505 0.06870771344917108 0.32122415253035097 0.34470415401717697 9.381944933837901e-05 0.7490794677346352</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324671507784374" sigma-channel="1.6309756683065812" sigma-noise="0.14934059247053816" total="2.533143014518778">
        <stand>4.601928581308278e-08 1.6875103776263106e-05 0.71266476634988 4.0611422178958264e-05 1.4295954831344022e-20 1.0364619814870455 1.4653347289773508 0.07126647663498799</stand>
        <channel-parameters>0.27285575721868177 0.5637826825098129 0.204825487067578 0.04617377580212683 0.4630782177338477 1.0876658421341872 0.9089755418345616</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.343554583202422" sigma-channel="3.9745782409337185" sigma-noise="0.15527535281058666" total="6.6614531606968335">
        <stand>1.3208284918814212e-07 4.073570343797161e-05 5.160440931874132 9.803405490183302e-05 3.1435348367921044e-21 1.2872929932814483 0.0004520690443573788 0.5160440931874132</stand>
        <channel-parameters>0.24098777558792142 3.9091905608168522 0.40282055082785734 0.059045642914224934 0.05527227472951822 0.0003407848636678886 0.537233952702984</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.797885697800375" sigma-channel="3.869880379231207" sigma-noise="0.15443319089880647" total="6.9724674488137985">
        <stand>8.264000559107269e-08 1.687532113598073e-05 2.1376832311633636 4.061194527424549e-05 3.289792015405673e-20 3.108412519041003 4.39748378979709 0.21376832311633634</stand>
        <channel-parameters>0.27096734861317273 1.5973331980575645 0.18758293198209197 0.46820032733017997 0.047218659967946434 3.347421598509106 0.942983370494887</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558498047236834" sigma-channel="2.401645298373711" sigma-noise="0.15308884479350324" total="7.9323533118289555">
        <stand>1.0392173866599393e-07 6.993665918315165e-06 0.8861610588279774 1.6830872446947673e-05 8.640930965284395e-22 7.505848277237136 0.00036392608386244714 0.08861610588279777</stand>
        <channel-parameters>0.24164899454120994 0.6560251497682589 0.06870771344917107 0.3212241525303509 0.34470415401717697 0.00028178079496495376 2.247756696409987</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.7984265451555865" sigma-channel="4.6137393646198746" sigma-noise="0.14934059247053816" total="7.411521027209422">
        <stand>4.6019285813082786e-08 1.6875103776263106e-05 2.137659159320741 4.061142217895825e-05 1.5329397349272507e-20 3.1100971786200815 4.3970175561314475 0.21376591593207409</stand>
        <channel-parameters>0.27285575721868177 1.6917428746921765 0.20482548706757805 0.04617377580212683 0.4630782177338477 3.2637497143101126 2.727555237790919</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.343451209693896" sigma-channel="3.9741296141704203" sigma-noise="0.15527535281058666" total="6.661102570580635">
        <stand>1.3208284918814212e-07 4.073570343797161e-05 5.160371575146433 9.8034054901833e-05 3.87688122316148e-22 1.2871446979907086 0.0004516950302276585 0.5160371575146433</stand>
        <channel-parameters>0.24098777558792142 3.908742934987405 0.40282055082785734 0.059045642914224934 0.05527227472951822 0.0003405029192264422 0.537172063697603</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.797374125101293" sigma-channel="3.869445430102956" sigma-noise="0.15443319089880647" total="6.971800649286368">
        <stand>8.264000559107269e-08 1.6875321135980726e-05 2.13785070610257 4.0611945274245504e-05 1.6362839867200988e-20 3.1080542916019027 4.396980278204097 0.21378507061025698</stand>
        <channel-parameters>0.27096734861317273 1.597146393132816 0.18758293198209197 0.46820032733017997 0.047218659967946434 3.347038318965156 0.9428753990213556</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.557590836556424" sigma-channel="2.401380848233535" sigma-noise="0.15308884479350324" total="7.931408791977921">
        <stand>1.0392173866599393e-07 6.993665918315167e-06 0.8857566590107525 1.6830872446947673e-05 2.291086681233609e-20 7.504982918875102 0.00036371786020455944 0.08857566590107528</stand>
        <channel-parameters>0.24164899454120994 0.6559449414007771 0.06870771344917107 0.3212241525303509 0.34470415401717697 0.00028161957149004543 2.2474975498069467</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797913983721031" sigma-channel="4.613215118548655" sigma-noise="0.14934059247053816" total="7.410793675794328">
        <stand>4.6019285813082786e-08 1.6875103776263103e-05 2.1378267251015313 4.0611422178958244e-05 3.737617106508016e-20 3.1097415615406097 4.396510871531749 0.21378267251015312</stand>
        <channel-parameters>0.27285575721868177 1.691545461110808 0.20482548706757805 0.04617377580212683 0.4630782177338477 3.2633736203563366 2.7272409316473016</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.687057473791974" sigma-channel="7.906002774324663" sigma-noise="0.15527535281058666" total="13.29444198719723">
        <stand>1.320828491881421e-07 4.0735703437971604e-05 10.320847181581229 9.8034054901833e-05 3.531222959108252e-21 2.574511838917527 0.0009039510816498975 1.0320847181581227</stand>
        <channel-parameters>0.24098777558792142 7.818157308718982 0.40282055082785745 0.059045642914224934 0.05527227472951822 0.0006814287551150541 1.074436960903278</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515607619365" sigma-channel="7.675309427891992" sigma-noise="0.15443319089880647" total="13.906480742117438">
        <stand>8.264000559107266e-08 1.687532113598073e-05 4.275450208979844 4.061194527424549e-05 2.7213986305450064e-20 6.2166459243624566 8.794715823797684 0.42754502089798424</stand>
        <channel-parameters>0.27096734861317273 3.1945729936527543 0.18758293198209197 0.4682003273301801 0.04721865996794645 6.694651557246238 1.885912755253008</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116542484217703" sigma-channel="4.713275681670286" sigma-noise="0.15308884479350324" total="15.835032697250215">
        <stand>1.0392173866599393e-07 6.993665918315166e-06 1.7721198955720199 1.6830872446947673e-05 9.295200664846946e-21 15.011263875293256 0.0007277480558959504 0.17721198955720202</stand>
        <channel-parameters>0.24164899454121 1.3120101953527767 0.06870771344917107 0.3212241525303509 0.344704154017177 0.0005634809781924535 4.4953838195184534</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.596596807952382" sigma-channel="9.172927270037404" sigma-noise="0.14934059247053816" total="14.786681671022972">
        <stand>4.601928581308278e-08 1.6875103776263103e-05 4.275402110720371 4.061142217895825e-05 3.0658794698545013e-20 6.2200165487004275 8.793781769963047 0.427540211072037</stand>
        <channel-parameters>0.27285575721868177 3.383387042593669 0.204825487067578 0.046173775802126844 0.4630782177338477 6.527311381643339 5.454953322510029</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.686954107702624" sigma-channel="7.905551711390819" sigma-noise="0.15527535281058666" total="13.294090657010234">
        <stand>1.320828491881421e-07 4.073570343797161e-05 10.320777832459903 9.803405490183302e-05 1.98047046984366e-21 2.5743635436267875 0.0009035770675201769 1.0320777832459902</stand>
        <channel-parameters>0.24098777558792142 7.8177096828895305 0.40282055082785745 0.059045642914224934 0.05527227472951822 0.0006811468106736077 1.074375071897896</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.59500402807984" sigma-channel="7.674870838513157" sigma-noise="0.15443319089880647" total="13.905812108952809">
        <stand>8.264000559107266e-08 1.687532113598073e-05 4.2756176655520255 4.061194527424549e-05 2.7213986305450064e-20 6.216287696923356 8.79421231220469 0.4275617665552024</stand>
        <channel-parameters>0.27096734861317273 3.1943861887280063 0.18758293198209197 0.4682003273301801 0.04721865996794645 6.694268277702287 1.8858047837794765</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115635278787954" sigma-channel="4.713006188150937" sigma-noise="0.15308884479350324" total="15.834086440501967">
        <stand>1.0392173866599393e-07 6.993665918315165e-06 1.77171554010544 1.683087244694767e-05 1.728186193056879e-21 15.01039851693122 0.0007275398322380629 0.17717155401054405</stand>
        <channel-parameters>0.24164899454121 1.3119299869852947 0.06870771344917107 0.3212241525303509 0.344704154017177 0.0005633197547175451 4.495124672915414</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.596084239674386" sigma-channel="9.17239992107418" sigma-noise="0.14934059247053816" total="14.785952543488895">
        <stand>4.601928581308278e-08 1.6875103776263103e-05 4.275569658124174 4.0611422178958244e-05 2.5147101269593102e-20 6.219660931620955 8.793275085363348 0.4275569658124173</stand>
        <channel-parameters>0.27285575721868177 3.3831896290123007 0.204825487067578 0.046173775802126844 0.4630782177338477 6.526935287689563 5.454639016366413</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.811727991398975" sigma-channel="13.16120663659307" sigma-noise="0.15527535281058666" total="22.147214827284213">
        <stand>1.320828491881421e-07 4.073570343797162e-05 17.201388843912646 9.8034054901833e-05 1.681544754547669e-21 4.290803633098963 0.0015064604647065892 1.720138884391265</stand>
        <channel-parameters>0.2409877755879214 13.03011297258849 0.40282055082785734 0.05904564291422493 0.05527227472951821 0.0011356206103779417 1.7907076385036682</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.325688825830365" sigma-channel="12.76908105326333" sigma-noise="0.15443319089880647" total="23.16366830076973">
        <stand>8.264000559107266e-08 1.6875321135980726e-05 7.1258061889270685 4.0611945274245504e-05 4.593077857459927e-21 10.360957131457727 14.657691869131815 0.7125806188927066</stand>
        <channel-parameters>0.27096734861317273 5.324226054446341 0.187582931982092 0.46820032733017997 0.047218659967946434 11.157624835562416 3.1431519349305033</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.193935064848265" sigma-channel="7.823039726341261" sigma-noise="0.15308884479350324" total="26.38101117861301">
        <stand>1.0392173866599393e-07 6.993665918315169e-06 2.9533983215635606 1.6830872446947663e-05 1.2296729667368034e-21 25.018484672701415 0.0012128440186072885 0.29533983215635606</stand>
        <channel-parameters>0.24164899454120997 2.1866569227988015 0.06870771344917108 0.3212241525303509 0.34470415401717697 0.0009390812224957864 7.492219983663077</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.32749049680548" sigma-channel="15.268663840647676" sigma-noise="0.14934059247053816" total="24.63140854671871">
        <stand>4.601928581308278e-08 1.6875103776263103e-05 7.125726055450296 4.0611422178958264e-05 1.7224041965474727e-21 10.366575708807558 14.656134055071846 0.7125726055450295</stand>
        <channel-parameters>0.27285575721868177 5.638912599795658 0.20482548706757803 0.04617377580212684 0.4630782177338477 10.878726938087638 9.091484102135512</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.81162464289716" sigma-channel="13.160755048787149" sigma-noise="0.15527535281058666" total="22.146863351473236">
        <stand>1.320828491881421e-07 4.0735703437971604e-05 17.201319512822575 9.8034054901833e-05 2.126583273756509e-21 4.290655337808223 0.0015060864505768686 1.720131951282257</stand>
        <channel-parameters>0.2409877755879214 13.029665346759034 0.40282055082785734 0.05904564291422493 0.05527227472951821 0.0011353386659364948 1.7906457494982873</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.325177230075735" sigma-channel="12.768641675400003" sigma-noise="0.15443319089880647" total="23.162999262164877">
        <stand>8.264000559107266e-08 1.6875321135980726e-05 7.12597360195938 4.0611945274245504e-05 4.0189431252774365e-21 10.360598904018628 14.657188357538818 0.7125973601959378</stand>
        <channel-parameters>0.27096734861317273 5.324039249521592 0.187582931982092 0.46820032733017997 0.047218659967946434 11.157241556018464 3.1430439634569725</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.19302787186576" sigma-channel="7.822769119060146" sigma-noise="0.15308884479350324" total="26.380064560897615">
        <stand>1.0392173866599393e-07 6.993665918315167e-06 2.9529940712322067 1.6830872446947663e-05 4.136230048410664e-21 25.01761931433939 0.001212635794949401 0.2952994071232207</stand>
        <channel-parameters>0.24164899454120997 2.186576714431319 0.06870771344917108 0.3212241525303509 0.34470415401717697 0.0009389199990208781 7.491960837060034</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.326977912305285" sigma-channel="15.26813582257435" sigma-noise="0.14934059247053816" total="24.63067902701576">
        <stand>4.601928581308278e-08 1.6875103776263103e-05 7.1258935592906125 4.0611422178958264e-05 1.7224041965474727e-21 10.366220091728085 14.65562737047215 0.7125893559290611</stand>
        <channel-parameters>0.27285575721868177 5.63871518621429 0.20482548706757803 0.04617377580212684 0.4630782177338477 10.878350844133864 9.091169795991895</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.9326919481659883" sigma-channel="1.4666148335727678" sigma-noise="0.15527535281058666" total="2.4311247750273477">
        <stand>8.500776725459014e-08 1.687715135093915e-05 0.7125836905136176 4.06163498475945e-05 3.1003275537854506e-21 1.0364099053392455 1.4657078158828039 0.07125836905136176</stand>
        <channel-parameters>0.2409877755879214 0.5399313344344232 0.16689200946149035 0.045329990873108274 0.4201580492377602 1.1048998918353552 0.6116484349338402</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.7814262630745061" sigma-channel="1.3953837714597155" sigma-noise="0.15443319089880647" total="2.268132494118438">
        <stand>2.186722046815346e-07 4.0738261755405676e-05 1.7202781609670859 9.804021171785977e-05 3.1518819372075017e-21 0.42956835290666306 0.00017049872999692735 0.17202781609670859</stand>
        <channel-parameters>0.27096734861317273 1.2855075512625522 0.45283894287732684 0.0616411629230166 0.06159142784035483 0.00012978584085614601 0.09212295753561384</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.932736594165594" sigma-channel="1.422149764538857" sigma-noise="0.15308884479350324" total="2.404457712168163">
        <stand>1.8534669344853163e-08 1.6868797032285483e-05 0.7122297430032055 4.059624444460795e-05 1.2056829375832309e-20 1.0364403713422998 1.4659188852932648 0.07122297430032053</stand>
        <channel-parameters>0.24164899454120997 0.5275033621249267 0.1657237400618807 0.4186858485899273 0.0453518213302055 1.135032104508898 0.4390205637195331</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.5200672782427938" sigma-channel="1.6718324683945536" sigma-noise="0.14934059247053816" total="3.027881355305673">
        <stand>9.672930764833362e-08 6.986177891242365e-06 0.29520565606103255 1.6812851850880647e-05 7.181583080232742e-21 2.502542952659279 0.00011605948428841399 0.02952056560610325</stand>
        <channel-parameters>0.27285575721868177 0.23348258723698 0.08479635493129616 0.35073978176864323 0.355318574227877 8.614682653724805e-05 1.5522884096232294</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.9321775411589888" sigma-channel="1.4661709480150695" sigma-noise="0.15527535281058666" total="2.4304480522226872">
        <stand>8.500776725459014e-08 1.687715135093915e-05 0.7127511956063622 4.061634984759452e-05 1.7798176697657218e-20 1.0360514432962669 1.4652006845349557 0.07127511956063623</stand>
        <channel-parameters>0.2409877755879214 0.5397476345006738 0.16689200946149035 0.045329990873108274 0.4201580492377602 1.10451759915375 0.6114368060537626</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.781323344732721" sigma-channel="1.3949709875393559" sigma-noise="0.15443319089880647" total="2.267797725772182">
        <stand>2.186722046815346e-07 4.0738261755405676e-05 1.7202087337054177 9.804021171785976e-05 5.225803487604401e-22 0.42942234397988976 0.0001712235028775286 0.17202087337054175</stand>
        <channel-parameters>0.27096734861317273 1.285061717900218 0.45283894287732684 0.0616411629230166 0.06159142784035483 0.0001303375473570699 0.09209164525279681</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.932222020103246" sigma-channel="1.4217231143923095" sigma-noise="0.15308884479350324" total="2.403791742928128">
        <stand>1.8534669344853163e-08 1.6868797032285483e-05 0.7123972530604107 4.059624444460795e-05 4.7079048038964255e-21 1.0360824002164173 1.4654112898334535 0.07123972530604104</stand>
        <channel-parameters>0.24164899454120997 0.5273252708528772 0.1657237400618807 0.4186858485899273 0.0453518213302055 1.13463908334738 0.43886854656903174</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.519161651709759" sigma-channel="1.6713239474176267" sigma-noise="0.14934059247053816" total="3.0268468374227546">
        <stand>9.672930764833362e-08 6.986177891242365e-06 0.2948011936623845 1.681285185088064e-05 7.516266063639025e-21 2.5016791545023382 0.00011755596205854953 0.02948011936623844</stand>
        <channel-parameters>0.27285575721868177 0.23340351283612046 0.08479635493129616 0.35073978176864323 0.355318574227877 8.725760875096487e-05 1.551752609158446</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.79756141140015" sigma-channel="4.151939372829285" sigma-noise="0.15527535281058666" total="7.132631303368806">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 2.137918579354962 4.061634984759451e-05 3.685944980611592e-20 3.108871253974758 4.396616316300563 0.21379185793549618</stand>
        <channel-parameters>0.24098777558792142 1.61961030336952 0.1668920094614904 0.04532999087310829 0.4201580492377603 3.31431738282446 1.834733675921443</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175858426919" sigma-channel="3.902790103688274" sigma-noise="0.15443319089880647" total="6.619353126227018">
        <stand>2.1867220468153458e-07 4.073826175540568e-05 5.160765054511643 9.804021171785976e-05 1.1881056681946362e-21 1.288559049793216 0.0005122209628713833 0.5160765054511641</stand>
        <channel-parameters>0.27096734861317273 3.856076820425322 0.45283894287732684 0.0616411629230166 0.06159142784035483 0.0003899092290693619 0.27633756032402446</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.797695182353865" sigma-channel="4.011638488617148" sigma-noise="0.15308884479350324" total="7.051946467837366">
        <stand>1.8534669344853153e-08 1.6868797032285483e-05 2.136856741788267 4.059624444460796e-05 3.0658794698545013e-20 3.108963142901017 4.397249060419982 0.2136856741788267</stand>
        <channel-parameters>0.24164899454120994 1.5823319951027304 0.1657237400618807 0.4186858485899273 0.0453518213302055 3.4047032923651757 1.316909674008098</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.559296195176046" sigma-channel="4.743714839777398" sigma-noise="0.14934059247053816" total="8.925698407412543">
        <stand>9.672930764833362e-08 6.986177891242362e-06 0.8852124992133672 1.681285185088066e-05 1.05213623827944e-20 7.506765059820894 0.0003496749306353774 0.0885212499213367</stand>
        <channel-parameters>0.27285575721868177 0.7003686873100804 0.08479635493129617 0.35073978176864323 0.35531857422787705 0.00025955126182546095 4.656329428404904</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.797047002363436" sigma-channel="4.151469028174634" sigma-noise="0.15527535281058666" total="7.131939390845564">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 2.1380860790049767 4.061634984759451e-05 1.4812676090308266e-20 3.1085127919317794 4.396109184952715 0.21380860790049766</stand>
        <channel-parameters>0.24098777558792142 1.6194266034357712 0.1668920094614904 0.04532999087310829 0.4201580492377603 3.313935090142855 1.834522047041366</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.3440729422851785" sigma-channel="3.9023473900611774" sigma-noise="0.15443319089880647" total="6.619009017642522">
        <stand>2.1867220468153458e-07 4.073826175540569e-05 5.160695629505868 9.804021171785976e-05 1.1881056681946362e-21 1.288413040866443 0.0005129457357519844 0.5160695629505868</stand>
        <channel-parameters>0.27096734861317273 3.855630987062988 0.45283894287732684 0.0616411629230166 0.06159142784035483 0.0003904609355702857 0.27630624804120757</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.797180606262796" sigma-channel="4.011184780960958" sigma-noise="0.15308884479350324" total="7.05126531361872">
        <stand>1.8534669344853153e-08 1.6868797032285483e-05 2.1370242464025813 4.059624444460794e-05 2.5147101269593102e-20 3.1086051717751344 4.396741464960171 0.2137024246402581</stand>
        <channel-parameters>0.24164899454120994 1.5821539038306813 0.1657237400618807 0.4186858485899273 0.0453518213302055 3.404310271203659 1.3167576568575967</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.558390570195654" sigma-channel="4.743177235316486" sigma-noise="0.14934059247053816" total="8.924645702200541">
        <stand>9.672930764833362e-08 6.986177891242362e-06 0.8848080499568838 1.6812851850880658e-05 5.020244751094239e-22 7.505901261663955 0.00035117140840551297 0.08848080499568836</stand>
        <channel-parameters>0.27285575721868177 0.7002896129092211 0.08479635493129617 0.35073978176864323 0.35531857422787705 0.0002606620440391778 4.65579362794012</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865616620927" sigma-channel="8.25572223701131" sigma-noise="0.15527535281058666" total="14.23453437093647">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 4.275920917719799 4.061634984759451e-05 2.4113658751664618e-20 6.2175632769280265 8.792979066927204 0.4275920917719799</stand>
        <channel-parameters>0.24098777558792142 3.239128756772166 0.16689200946149044 0.0453299908731083 0.42015804923776034 6.628443619308118 3.669361537402847</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.688300252940898" sigma-channel="7.75018632910175" sigma-noise="0.15443319089880647" total="13.203370783374346">
        <stand>2.1867220468153455e-07 4.073826175540568e-05 10.321495392713464 9.804021171785976e-05 3.7963537808668415e-22 2.5770450951230455 0.001024804312183067 1.0321495392713465</stand>
        <channel-parameters>0.27096734861317273 7.711930724169475 0.45283894287732684 0.0616411629230166 0.06159142784035483 0.0007800943113891857 0.5526594645066405</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.595133075001518" sigma-channel="7.973687579397426" sigma-noise="0.15308884479350324" total="14.073032396581455">
        <stand>1.853466934485316e-08 1.6868797032285483e-05 4.273797245068831 4.059624444460795e-05 3.9270815681282374e-20 6.217747300239093 8.794244323110059 0.42737972450688305</stand>
        <channel-parameters>0.24164899454121 3.1645749445694364 0.16572374006188076 0.4186858485899273 0.0453518213302055 6.809210074149592 2.633743339440945</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139572943772" sigma-channel="9.434696094718948" sigma-noise="0.14934059247053816" total="17.821165426516664">
        <stand>9.672930764833361e-08 6.986177891242363e-06 1.7702227516204596 1.681285185088066e-05 1.0019337907684977e-20 15.013098220563315 0.0007000981001558227 0.17702227516204583</stand>
        <channel-parameters>0.27285575721868177 1.4006978374197312 0.08479635493129616 0.3507397817686433 0.35531857422787694 0.0005196579147577802 9.312390956577417</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.594351200741619" sigma-channel="8.255249162028328" sigma-noise="0.15527535281058666" total="14.233840975945267">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 4.27608839900008 4.061634984759451e-05 2.4113658751664618e-20 6.217204814885048 8.792471935579353 0.4276088399000078</stand>
        <channel-parameters>0.24098777558792142 3.238945056838416 0.16689200946149044 0.0453299908731083 0.42015804923776034 6.628061326626513 3.6691499085227703</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.688197344225241" sigma-channel="7.749740463675927" sigma-noise="0.15443319089880647" total="13.203025764342454">
        <stand>2.1867220468153455e-07 4.0738261755405676e-05 10.321425975321553 9.804021171785976e-05 3.7963537808668415e-22 2.576899086196273 0.0010255290850636682 1.0321425975321552</stand>
        <channel-parameters>0.27096734861317273 7.711484890807141 0.45283894287732684 0.0616411629230166 0.06159142784035483 0.0007806460178901095 0.5526281522238236</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.59461849207121" sigma-channel="7.973231062822239" sigma-noise="0.15308884479350324" total="14.072349759447897">
        <stand>1.853466934485316e-08 1.6868797032285486e-05 4.273964731312866 4.059624444460796e-05 1.7224041965474725e-20 6.217389329113209 8.793736727650248 0.42739647313128654</stand>
        <channel-parameters>0.24164899454121 3.164396853297387 0.16572374006188076 0.4186858485899273 0.0453518213302055 6.808817052988075 2.6335913222904446</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117233953208514" sigma-channel="9.434155500557823" sigma-noise="0.14934059247053816" total="17.820110970959334">
        <stand>9.672930764833361e-08 6.986177891242365e-06 1.7698183467200428 1.6812851850880658e-05 1.0040489502188477e-21 15.012234422406383 0.0007015945779259583 0.1769818346720042</stand>
        <channel-parameters>0.27285575721868177 1.4006187630188716 0.08479635493129616 0.3507397817686433 0.35531857422787694 0.0005207686969714972 9.311855156112633</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.32460456204483" sigma-channel="13.742280400716774" sigma-noise="0.15527535281058666" total="23.713176137466668">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 7.1265907117329075 4.061634984759451e-05 5.7413473218249085e-22 10.362485974199053 14.654796067762724 0.7126590711732905</stand>
        <channel-parameters>0.2409877755879214 5.398486694642358 0.16689200946149038 0.04532999087310829 0.4201580492377603 11.04727860128633 6.115532019378054</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.81379944243734" sigma-channel="12.897126619704403" sigma-noise="0.15443319089880647" total="21.992980135273164">
        <stand>2.1867220468153455e-07 4.073826175540568e-05 17.20246917303397 9.804021171785976e-05 1.1241602910409124e-22 4.295026488896149 0.0017082487779319791 1.7202469173033967</stand>
        <channel-parameters>0.27096734861317273 12.85306926249502 0.45283894287732684 0.0616411629230166 0.06159142784035483 0.0013003410878156176 0.9210886700834614</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.32505027032555" sigma-channel="13.271709794362062" sigma-noise="0.15308884479350324" total="23.443960523144884">
        <stand>1.853466934485316e-08 1.6868797032285483e-05 7.123051258969857 4.059624444460796e-05 1.1482694643649817e-21 10.362792843356528 14.656904673363494 0.7123051258969856</stand>
        <channel-parameters>0.24164899454120997 5.274232210525044 0.1657237400618807 0.4186858485899273 0.0453518213302055 11.348552449862149 4.389521560018074</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.196597407961285" sigma-channel="15.705595927524499" sigma-noise="0.14934059247053816" total="29.691018288198116">
        <stand>9.672930764833361e-08 6.986177891242366e-06 2.9502363984932543 1.681285185088064e-05 9.916299225647049e-22 25.021542434886552 0.0011673289928497497 0.29502363984932545</stand>
        <channel-parameters>0.27285575721868177 2.3344700375659326 0.08479635493129617 0.3507397817686433 0.35531857422787705 0.0008664667853342062 15.520472994140768</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.324090129945326" sigma-channel="13.741806737085254" sigma-noise="0.15527535281058666" total="23.712482412958">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 7.126758149466892 4.061634984759452e-05 2.2965389287299634e-21 10.362127512156073 14.654288936414872 0.7126758149466892</stand>
        <channel-parameters>0.2409877755879214 5.398302994708612 0.16689200946149038 0.04532999087310829 0.4201580492377603 11.046896308604722 6.115320390497977</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.81369655132559" sigma-channel="12.896680073139823" sigma-noise="0.15443319089880647" total="21.992634934042858">
        <stand>2.1867220468153455e-07 4.0738261755405676e-05 17.202399773691063 9.804021171785976e-05 7.089778992624607e-22 4.294880479969375 0.0017089735508125804 1.7202399773691062</stand>
        <channel-parameters>0.27096734861317273 12.852623429132684 0.45283894287732684 0.0616411629230166 0.06159142784035483 0.0013008927943165415 0.9210573578006443</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.324535671183003" sigma-channel="13.271252671769927" sigma-noise="0.15308884479350324" total="23.44327755624595">
        <stand>1.853466934485316e-08 1.686879703228548e-05 7.123218701666308 4.059624444460796e-05 8.037886250554873e-21 10.362434872230645 14.656397077903684 0.7123218701666306</stand>
        <channel-parameters>0.24164899454120997 5.274054119252995 0.1657237400618807 0.4186858485899273 0.0453518213302055 11.348159428700635 4.389369542867573</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.19569180066013" sigma-channel="15.705054689080466" sigma-noise="0.14934059247053816" total="29.689963467700995">
        <stand>9.672930764833361e-08 6.986177891242366e-06 2.9498320987409166 1.681285185088064e-05 1.1613753231196358e-21 25.020678636729613 0.0011688254706198854 0.29498320987409177</stand>
        <channel-parameters>0.27285575721868177 2.3343909631650743 0.08479635493129617 0.3507397817686433 0.35531857422787705 0.000867577567547923 15.519937193675988</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.3071716142823737" sigma-channel="1.4995094916070768" sigma-noise="0.15527535281058666" total="2.756026126211524">
        <stand>4.7075081933552e-08 2.3858552087032457e-05 1.0075866072550383 5.741770505423848e-05 1.09946801212947e-20 1.4659182280117486 1.4658586302356331 0.10075866072550387</stand>
        <channel-parameters>0.2409877755879214 0.763283085149568 0.2359285413663669 0.10437563378733325 0.3648857745082421 1.105013580771392 0.43254982103105183</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.3072249234494815" sigma-channel="1.477470314364981" sigma-noise="0.15443319089880647" total="2.744094566094144">
        <stand>1.36032199090462e-07 2.3862940619424966e-05 1.0075358404384083 5.742826644361427e-05 7.836939094291e-21 1.4657297056099607 1.4661662658600252 0.10075358404384084</stand>
        <channel-parameters>0.27096734861317273 0.7530026468781195 0.26525601089523493 0.4065591644071637 0.10881008780830131 1.1160647451918755 0.22224082312052568</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.3070381910178384" sigma-channel="1.48883259636559" sigma-noise="0.15308884479350324" total="2.7499970744013114">
        <stand>8.538706932114076e-08 2.386246295060065e-05 1.0075148553315747 5.7427116891555616e-05 1.8027830590530213e-20 1.465576375184547 1.4660402633957714 0.10075148553315745</stand>
        <channel-parameters>0.24164899454120997 0.7462031822099207 0.23443145351105193 0.09746169605957644 0.39005597534738273 1.135126085181711 0.31031805061814294</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.3074121612110683" sigma-channel="1.6002807123102758" sigma-noise="0.14934059247053816" total="2.812001396240135">
        <stand>1.4274859346141644e-07 2.3861281667505472e-05 1.0077027117114403 5.742427402983892e-05 1.3061565157151667e-20 1.4661173767031506 1.4659574730613367 0.10077027117114402</stand>
        <channel-parameters>0.27285575721868177 0.7974615316899455 0.2896218419988742 0.39691355757077024 0.10775964350597081 1.0881280829145004 0.6429985616450505</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.306422236228341" sigma-channel="1.4990483158160504" sigma-noise="0.15527535281058666" total="2.7551478762690635">
        <stand>4.7075081933552e-08 2.3858552087032457e-05 1.0073496848468815 5.741770505423849e-05 1.8343604693230583e-20 1.4654107571931172 1.4653511248736553 0.10073496848468814</stand>
        <channel-parameters>0.2409877755879214 0.7630157778500868 0.2359285413663669 0.10437563378733325 0.3648857745082421 1.1046310061453453 0.4324000811563556</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.3066887740116226" sigma-channel="1.4770358730311253" sigma-noise="0.15443319089880647" total="2.743409863805124">
        <stand>1.36032199090462e-07 2.3862940619424966e-05 1.0077727325246197 5.742826644361427e-05 4.880145223551172e-22 1.4652241204908074 1.465663479039912 0.10077727325246198</stand>
        <channel-parameters>0.27096734861317273 0.7527400918878573 0.26525601089523493 0.4065591644071637 0.10881008780830131 1.115682017354425 0.22216416392981125</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.3064986246722454" sigma-channel="1.4883830149532553" sigma-noise="0.15308884479350324" total="2.7493010201170245">
        <stand>8.538706932114076e-08 2.3862462950600655e-05 1.0077517226024135 5.742711689155561e-05 3.329981446658447e-21 1.465070422036107 1.4655324597123025 0.10077517226024131</stand>
        <channel-parameters>0.24164899454120997 0.7459488144908953 0.23443145351105193 0.09746169605957644 0.39005597534738273 1.134732902796719 0.31021092116560345</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.306665789359825" sigma-channel="1.5998001184622133" sigma-noise="0.14934059247053816" total="2.811115453942464">
        <stand>1.4274859346141644e-07 2.3861281667505472e-05 1.0074657569143175 5.7424274029838905e-05 1.3061565157151667e-20 1.465612341867191 1.4654522849394092 0.10074657569143172</stand>
        <channel-parameters>0.27285575721868177 0.7971873469841501 0.2896218419988742 0.39691355757077024 0.10775964350597081 1.087753099742938 0.6427770673238844</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.920765459384872" sigma-channel="4.262677923986923" sigma-noise="0.15527535281058666" total="8.129669615836217">
        <stand>4.7075081933552e-08 2.3858552087032453e-05 3.0225228955078074 5.7417705054238485e-05 1.0937266648076451e-20 4.397247213216614 4.397068385344922 0.30225228955078076</stand>
        <channel-parameters>0.24098777558792142 2.2895819481492223 0.23592854136636698 0.1043756337873332 0.3648857745082422 3.314658167688129 1.2974997232184593</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.921138580259276" sigma-channel="4.132203200404577" sigma-noise="0.15443319089880647" total="8.062326720434891">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 3.0228444172500946 5.742826644361426e-05 1.2487430424969176e-20 4.396683531710729 4.397996010759962 0.3022844417250094</stand>
        <channel-parameters>0.27096734861317273 2.2587453856440964 0.265256010895235 0.4065591644071635 0.10881008780830129 3.347811507738176 0.6666458101708627</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574965799625" sigma-channel="4.212556020229931" sigma-noise="0.15308884479350324" total="8.103297000309697">
        <stand>8.538706932114076e-08 2.3862462950600648e-05 3.0227814371138177 5.742711689155563e-05 3.203671805578299e-20 4.396223172405201 4.3976129865038445 0.3022781437113817</stand>
        <channel-parameters>0.24164899454120994 2.2383551789107363 0.23443145351105185 0.09746169605957644 0.3900559753473827 3.4049850731601405 0.9308470224018892</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.92149010641686" sigma-channel="4.519247964877822" sigma-noise="0.14934059247053816" total="8.267583085390692">
        <stand>1.4274859346141642e-07 2.3861281667505472e-05 3.022871176487521 5.742427402983892e-05 6.114534897743528e-21 4.397847095273493 4.397367231062082 0.30228711764875205</stand>
        <channel-parameters>0.27285575721868177 2.392110410364041 0.2896218419988742 0.39691355757077024 0.10775964350597084 3.2640092655719384 1.9287741906139855</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016084726206" sigma-channel="4.262191278771887" sigma-noise="0.15527535281058666" total="8.128776509715284">
        <stand>4.7075081933552e-08 2.3858552087032453e-05 3.0222859807979514 5.7417705054238506e-05 1.0937266648076451e-20 4.3967397423979815 4.396560879982944 0.30222859807979513</stand>
        <channel-parameters>0.24098777558792142 2.2893146408497422 0.23592854136636698 0.1043756337873332 0.3648857745082422 3.3142755930620824 1.297349983343763</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.920602427422409" sigma-channel="4.1317372388145674" sigma-noise="0.15443319089880647" total="8.061627638355866">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 3.02308130163899 5.742826644361424e-05 1.2487430424969176e-20 4.396177946591574 4.397493223939849 0.302308130163899</stand>
        <channel-parameters>0.27096734861317273 2.258482830653834 0.265256010895235 0.4065591644071635 0.10881008780830129 3.3474287799007265 0.6665691509801482</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.920035396055134" sigma-channel="4.212079382107769" sigma-noise="0.15308884479350324" total="8.10258840113661">
        <stand>8.538706932114076e-08 2.3862462950600648e-05 3.023018296688147 5.742711689155563e-05 2.1013331197879165e-20 4.395717219256761 4.397105182820377 0.30230182966881464</stand>
        <channel-parameters>0.24164899454120994 2.2381008111917113 0.23443145351105185 0.09746169605957644 0.3900559753473827 3.404591890775149 0.9307398929493499</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920743737961489" sigma-channel="4.518737473074822" sigma-noise="0.14934059247053816" total="8.26667919116638">
        <stand>1.4274859346141642e-07 2.3861281667505472e-05 3.022634229389752 5.742427402983892e-05 3.9184695471455e-20 4.3973420604375315 4.396862042940155 0.3022634229389751</stand>
        <channel-parameters>0.27285575721868177 2.3918362256582455 0.2896218419988742 0.39691355757077024 0.10775964350597084 3.2636342824003757 1.9285526962928192</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.841156225014178" sigma-channel="8.479635824117294" sigma-noise="0.15527535281058666" total="16.232866037459083">
        <stand>4.7075081933551995e-08 2.3858552087032457e-05 6.0449273206694345 5.741770505423849e-05 2.1874533296152902e-20 8.79424069102391 8.793883018008854 0.6044927320669434</stand>
        <channel-parameters>0.24098777558792142 4.579030242648705 0.23592854136636696 0.1043756337873332 0.3648857745082421 6.6291250480632335 2.59492457649957</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.84200908188995" sigma-channel="8.205718748460177" sigma-noise="0.15443319089880647" total="16.09219951443574">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 6.045807289684226 5.742826644361427e-05 1.395147399203453e-20 8.793114270861883 8.795740628109867 0.6045807289684225</stand>
        <channel-parameters>0.27096734861317273 4.5173594937930615 0.26525601089523493 0.4065591644071635 0.10881008780830129 6.6954316515576275 1.333253290746368</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.84088014446841" sigma-channel="8.375769388637762" sigma-noise="0.15308884479350324" total="16.178594259687134">
        <stand>8.538706932114077e-08 2.3862462950600648e-05 6.0456813170030275 5.7427116891555616e-05 8.956501822046858e-21 8.792193368236182 8.794972071165958 0.6045681317003028</stand>
        <channel-parameters>0.24164899454121 4.47658317396196 0.23443145351105185 0.09746169605957644 0.3900559753473827 6.809773555127788 1.8616404800775084</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607022187094" sigma-channel="8.98372661485221" sigma-noise="0.14934059247053816" total="16.502951726090302">
        <stand>1.4274859346141644e-07 2.386128166750547e-05 6.0456238664331305 5.742427402983892e-05 1.2056829375832308e-21 8.795441673129003 8.794481868063203 0.604562386643313</stand>
        <channel-parameters>0.27285575721868177 4.784083728375184 0.28962184199887425 0.3969135575707702 0.10775964350597081 6.527831039558097 3.857437634067388</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840406861816524" sigma-channel="8.479146568850002" sigma-noise="0.15527535281058666" total="16.23197150908814">
        <stand>4.7075081933551995e-08 2.3858552087032457e-05 6.044690431942084 5.741770505423849e-05 1.0851146438249078e-20 8.79373322020528 8.793375512646874 0.6044690431942082</stand>
        <channel-parameters>0.24098777558792142 4.578762935349225 0.23592854136636696 0.1043756337873332 0.3648857745082421 6.628742473437189 2.5947748366248744</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.84147291759187" sigma-channel="8.20524946733353" sigma-noise="0.15443319089880647" total="16.09149902774933">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 6.0460441480939435 5.742826644361425e-05 2.9280871341307034e-21 8.792608685742724 8.795237841289756 0.6046044148093941</stand>
        <channel-parameters>0.27096734861317273 4.517096938802799 0.26525601089523493 0.4065591644071635 0.10881008780830129 6.695048923720175 1.3331766315556535</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840340563263204" sigma-channel="8.375289955986313" sigma-noise="0.15308884479350324" total="16.177884439825693">
        <stand>8.538706932114077e-08 2.3862462950600648e-05 6.0459181506009 5.7427116891555616e-05 1.997988867995068e-20 8.79168741508774 8.794464267482489 0.6045918150600899</stand>
        <channel-parameters>0.24164899454121 4.476328806242935 0.23443145351105185 0.09746169605957644 0.3900559753473827 6.809380372742795 1.8615333506249696</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841860665194417" sigma-channel="8.983213025162017" sigma-noise="0.14934059247053816" total="16.502046101700735">
        <stand>1.4274859346141644e-07 2.3861281667505472e-05 6.045386945321416 5.742427402983892e-05 1.2229069795487056e-20 8.794936638293045 8.793976679941272 0.6045386945321415</stand>
        <channel-parameters>0.27285575721868177 4.783809543669389 0.28962184199887425 0.3969135575707702 0.10775964350597081 6.527456056386533 3.857216139746222</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.068343906792585" sigma-channel="14.116340938141393" sigma-noise="0.15527535281058666" total="27.045215519923143">
        <stand>4.7075081933551995e-08 2.385855208703246e-05 10.07479987407692 5.741770505423848e-05 2.0094715626387183e-21 14.656898661433644 14.656302528227432 1.0074799874076916</stand>
        <channel-parameters>0.2409877755879214 7.631627968648014 0.2359285413663669 0.10437563378733322 0.3648857745082421 11.048414221896708 4.324824380874386</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.069836425811502" sigma-channel="13.655167406443972" sigma-noise="0.15443319089880647" total="26.80867022480153">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 10.076424466402697 5.7428266443614276e-05 1.435336830456227e-21 14.65502192306342 14.659400117909744 1.0076424466402698</stand>
        <channel-parameters>0.27096734861317273 7.528844971325016 0.26525601089523493 0.40655916440716355 0.1088100878083013 11.158925176650229 2.222063264847042</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.0679537244555" sigma-channel="13.941934142558669" sigma-noise="0.15308884479350324" total="26.95424739931471">
        <stand>8.538706932114076e-08 2.386246295060065e-05 10.076214503660195 5.742711689155563e-05 5.7413473218249085e-22 14.65348696267749 14.658117517382104 1.0076214503660192</stand>
        <channel-parameters>0.24164899454120997 7.460887167363594 0.23443145351105185 0.09746169605957646 0.39005597534738273 11.349491531084645 3.102698423645001</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.070762904149994" sigma-channel="14.953252045435498" sigma-noise="0.14934059247053816" total="27.493311010614633">
        <stand>1.4274859346141644e-07 2.386128166750547e-05 10.075960772884079 5.742427402983892e-05 1.7224041965474727e-21 14.658901110269692 14.657301384064693 1.0075960772884078</stand>
        <channel-parameters>0.27285575721868177 7.9733814857233725 0.28962184199887425 0.3969135575707703 0.10775964350597081 10.879593404872972 6.428988892005258</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.06759457076386" sigma-channel="14.115851120607603" sigma-noise="0.15527535281058666" total="27.044320708338816">
        <stand>4.7075081933551995e-08 2.385855208703246e-05 10.07456304694228 5.741770505423848e-05 2.0094715626387183e-21 14.65639119061501 14.655795022865457 1.0074563046942278</stand>
        <channel-parameters>0.2409877755879214 7.631360661348536 0.2359285413663669 0.10437563378733322 0.3648857745082421 11.048031647270662 4.324674640999691</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.069300234344755" sigma-channel="13.654697407922319" sigma-noise="0.15443319089880647" total="26.80796941610294">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 10.076661263227582 5.742826644361426e-05 2.8706736609124542e-22 14.654516337944264 14.65889733108963 1.0076661263227584</stand>
        <channel-parameters>0.27096734861317273 7.528582416334752 0.26525601089523493 0.40655916440716355 0.1088100878083013 11.15854244881278 2.221986605656327</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067414116082823" sigma-channel="13.941454107353707" sigma-noise="0.15308884479350324" total="26.953537297073026">
        <stand>8.538706932114076e-08 2.386246295060065e-05 10.076451275679686 5.742711689155563e-05 8.612020982737364e-22 14.652981009529048 14.657609713698635 1.0076451275679685</stand>
        <channel-parameters>0.24164899454120997 7.460632799644568 0.23443145351105185 0.09746169605957646 0.39005597534738273 11.349098348699656 3.1025912941924627</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.070016574330243" sigma-channel="14.952737787532937" sigma-noise="0.14934059247053816" total="27.492405036575953">
        <stand>1.4274859346141644e-07 2.386128166750547e-05 10.0757239133735 5.742427402983892e-05 9.186155714919854e-21 14.658396075433727 14.65679619594277 1.00757239133735</stand>
        <channel-parameters>0.27285575721868177 7.973107301017583 0.28962184199887425 0.3969135575707703 0.10775964350597081 10.879218421701413 6.428767397684092</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801712934924235" sigma-channel="1.3587692359714296" sigma-noise="0.15527535281058666" total="2.745101028774393">
        <stand>1.2556212826366314e-08 5.702292340926189e-06 0.24095382695238457 1.3723068297270968e-05 3.645755549358817e-21 2.0430569504372946 1.1968685597107942 0.02409538269523846</stand>
        <channel-parameters>0.2409877755879214 0.1824290032240194 0.05638789435049311 0.07936507713762753 0.45212984365327685 0.9022398105785453 0.8526206108282681</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836469774984161" sigma-channel="1.4970455758112065" sigma-noise="0.15443319089880647" total="2.411041476695499">
        <stand>1.3371789408960808e-07 3.32603799292728e-05 1.404449066890615 8.004403107969296e-05 1.518586366622688e-20 0.3504686798990219 1.1971197431462817 0.14044490668906146</stand>
        <channel-parameters>0.27096734861317273 1.0495413303035817 0.3697161989213149 0.160109333337904 0.2603820184867118 0.9112630485431401 0.07523923489747264</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835023756707323" sigma-channel="1.4815042740299582" sigma-noise="0.15308884479350324" total="2.401223085747456">
        <stand>6.409817909062986e-08 3.3258546785603224e-05 1.4043708408720628 8.00396194581428e-05 3.329981446658447e-21 0.3503595140725669 1.1970168625650308 0.1404370840872063</stand>
        <channel-parameters>0.24164899454120997 1.0400287350625543 0.3267411868068726 0.23324024441755506 0.1536037811814959 0.9268265674727423 0.10506419519491829</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.38043645912991" sigma-channel="1.6612652910161232" sigma-noise="0.14934059247053816" total="2.906644580207439">
        <stand>1.6687495309964597e-07 5.7026374658862625e-06 0.2409692485084266 1.3723898870856994e-05 1.3061565157151667e-20 2.0433167530603638 1.1969492645400306 0.024096924850842655</stand>
        <channel-parameters>0.27285575721868177 0.190585965245691 0.06921708524026808 0.49181210050274143 0.08195729674620778 0.8884528593111309 1.2673963326208282</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.3793223757939477" sigma-channel="1.3583677745476985" sigma-noise="0.15527535281058666" total="2.744166251172453">
        <stand>1.2556212826366314e-08 5.702292340926189e-06 0.2406236270792247 1.3723068297270976e-05 3.645755549358817e-21 2.0423500257659253 1.196454183317937 0.024062362707922464</stand>
        <channel-parameters>0.2409877755879214 0.18236271945464796 0.05638789435049311 0.07936507713762753 0.45212984365327685 0.9019274397044282 0.8523255419074874</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.8834061245864442" sigma-channel="1.496598209164284" sigma-noise="0.15443319089880647" total="2.410575541287735">
        <stand>1.3371789408960808e-07 3.32603799292728e-05 1.4045057097777112 8.004403107969296e-05 1.1511401380258942e-20 0.3503469923794379 1.196709219426724 0.14045057097777108</stand>
        <channel-parameters>0.27096734861317273 1.0491763577558961 0.3697161989213149 0.160109333337904 0.2603820184867118 0.910950552572436 0.07521366122844353</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.883259197886567" sigma-channel="1.4810511587847333" sigma-noise="0.15308884479350324" total="2.400752785224286">
        <stand>6.409817909062986e-08 3.3258546785603224e-05 1.4044274662354157 8.00396194581428e-05 1.8027830590530213e-20 0.3502393452141321 1.1966022425936957 0.1404427466235416</stand>
        <channel-parameters>0.24164899454120997 1.0396730583458316 0.3267411868068726 0.23324024441755506 0.1536037811814959 0.9265055353997148 0.10502755178123237</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.3795894914182285" sigma-channel="1.660760377630708" sigma-noise="0.14934059247053816" total="2.9056623671954056">
        <stand>1.6687495309964597e-07 5.702637465886261e-06 0.24063900654425313 1.3723898870856994e-05 1.6334133130591866e-20 2.0426109953616804 1.1965367801657514 0.024063900654425308</stand>
        <channel-parameters>0.27285575721868177 0.1905211591400168 0.06921708524026808 0.49181210050274143 0.08195729674620778 0.8881466868336446 1.2669588677881587</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.1396649535753545" sigma-channel="3.7996331882997594" sigma-noise="0.15527535281058666" total="8.089260686251347">
        <stand>1.2556212826366314e-08 5.702292340926188e-06 0.7225312756194147 1.3723068297270976e-05 2.1960653505980276e-20 6.128463926640515 3.590191302739526 0.07225312756194145</stand>
        <channel-parameters>0.24098777558792142 0.5472207259026868 0.056387894350493094 0.07936507713762757 0.4521298436532767 2.7064070608615185 2.5575667635640236</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650700052205239" sigma-channel="4.211640243999011" sigma-noise="0.15443319089880647" total="7.049267638224238">
        <stand>1.3371789408960808e-07 3.326037992927281e-05 4.2134038444791875 8.004403107969295e-05 2.3510817282873e-20 1.0512843521774822 3.5909487057192875 0.4213403844479187</stand>
        <channel-parameters>0.27096734861317273 3.1482590183630594 0.36971619892131485 0.160109333337904 0.26038201848671183 2.7334766496587153 0.22569213102338873</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.650263921514543" sigma-channel="4.219534718826572" sigma-noise="0.15308884479350324" total="7.053608425518952">
        <stand>6.409817909062985e-08 3.325854678560322e-05 4.213169148899503 8.00396194581428e-05 2.3769177912355124e-20 1.0509583733592658 3.5906359677237565 0.4213169148899502</stand>
        <channel-parameters>0.24164899454120994 3.1197305284709396 0.3267411868068725 0.23324024441755503 0.1536037811814959 2.780158670345199 0.31515594217106885</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.140462400458408" sigma-channel="4.712800594262456" sigma-noise="0.14934059247053816" total="8.556809881386886">
        <stand>1.6687495309964594e-07 5.702637465886259e-06 0.7225774981958433 1.3723898870857003e-05 6.114534897743528e-21 6.129244501482408 3.590435309245812 0.07225774981958431</stand>
        <channel-parameters>0.27285575721868177 0.5716930896313988 0.06921708524026807 0.49181210050274154 0.08195729674620778 2.6650524054559055 3.801751533029815</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.1388160369723055" sigma-channel="3.7992025332365276" sigma-noise="0.15527535281058666" total="8.088309139336495">
        <stand>1.2556212826366314e-08 5.702292340926187e-06 0.7222010864754129 1.3723068297270976e-05 1.0937266648076451e-20 6.127757001969144 3.589776926346669 0.07222010864754129</stand>
        <channel-parameters>0.24098777558792142 0.5471544421333151 0.056387894350493094 0.07936507713762757 0.4521298436532767 2.706094689987402 2.5572716946432426</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650459197905958" sigma-channel="4.2111632330895885" sigma-noise="0.15443319089880647" total="7.048789579309116">
        <stand>1.3371789408960808e-07 3.326037992927281e-05 4.2134604855257916 8.004403107969296e-05 2.0754970568397045e-20 1.0511626646578978 3.5905381819997295 0.42134604855257907</stand>
        <channel-parameters>0.27096734861317273 3.1478940458153737 0.36971619892131485 0.160109333337904 0.26038201848671183 2.7331641536880116 0.22566655735435964</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.650020742343442" sigma-channel="4.2190574902800915" sigma-noise="0.15308884479350324" total="7.053128149239875">
        <stand>6.409817909062985e-08 3.325854678560322e-05 4.213225772422933 8.00396194581428e-05 2.6525024626831077e-20 1.0508382045008315 3.590221347752422 0.4213225772422932</stand>
        <channel-parameters>0.24164899454120994 3.1193748517542175 0.3267411868068725 0.23324024441755503 0.1536037811814959 2.7798376382721717 0.3151192987573831</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.139615433842243" sigma-channel="4.712266698267425" sigma-noise="0.14934059247053816" total="8.55580905533299">
        <stand>1.6687495309964594e-07 5.702637465886262e-06 0.7222472669621958 1.3723898870856998e-05 2.816130861355118e-20 6.128538743783723 3.5900228248715336 0.07222472669621957</stand>
        <channel-parameters>0.27285575721868177 0.5716282835257248 0.06921708524026807 0.49181210050274154 0.08195729674620778 2.6647462329784197 3.8013140681971453</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905445375955" sigma-channel="7.545174093607945" sigma-noise="0.15527535281058666" total="16.1505697501986">
        <stand>1.2556212826366314e-08 5.702292340926187e-06 1.4448974385608593 1.3723068297270983e-05 2.1874533296152902e-20 12.256574390945344 7.180175417282622 0.1444897438560859</stand>
        <channel-parameters>0.24098777558792142 1.0944083099206876 0.05638789435049311 0.07936507713762755 0.4521298436532767 5.412657936285978 5.114985992667656</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279674336582" sigma-channel="8.368810831827304" sigma-noise="0.15443319089880647" total="14.063419450010526">
        <stand>1.3371789408960808e-07 3.3260379929272806e-05 8.426836012587597 8.004403107969296e-05 1.8085244063748462e-20 2.1025078605951717 7.181692149578797 0.8426836012587596</stand>
        <channel-parameters>0.27096734861317273 6.296335550452277 0.36971619892131496 0.16010933333790403 0.2603820184867118 5.466797051332081 0.4513714752122628</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300406250455746" sigma-channel="8.395499874603686" sigma-noise="0.15308884479350324" total="14.078602052910297">
        <stand>6.409817909062985e-08 3.325854678560321e-05 8.42636661266568 8.00396194581428e-05 1.7224041965474725e-20 2.1018566622893147 7.181064625461846 0.842636661266568</stand>
        <channel-parameters>0.24164899454121 6.239283218583518 0.3267411868068726 0.23324024441755506 0.1536037811814959 5.560156824653885 0.6302935626352948</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.28050131413233" sigma-channel="9.373015166581775" sigma-noise="0.14934059247053816" total="17.082401286366814">
        <stand>1.6687495309964594e-07 5.70263746588626e-06 1.4449898626665856 1.3723898870857003e-05 2.325245665339088e-20 12.258136124115476 7.180664376304484 0.14449898626665852</stand>
        <channel-parameters>0.27285575721868177 1.143353776209961 0.06921708524026805 0.49181210050274154 0.08195729674620778 5.3299517246730685 7.603284333643295</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056532473466" sigma-channel="7.544740363239557" sigma-noise="0.15527535281058666" total="16.149616587659125">
        <stand>1.2556212826366314e-08 5.702292340926188e-06 1.4445672856287965 1.3723068297270971e-05 3.289792015405673e-20 12.255867466273974 7.179761040889765 0.1444567285628796</stand>
        <channel-parameters>0.24098777558792142 1.0943420261513161 0.05638789435049311 0.07936507713762755 0.4521298436532767 5.4123455654118615 5.114690923746874</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.301038815358925" sigma-channel="8.368330729638796" sigma-noise="0.15443319089880647" total="14.062940201725855">
        <stand>1.3371789408960808e-07 3.3260379929272806e-05 8.42689264742236 8.004403107969296e-05 1.6707320706510482e-20 2.1023861730755877 7.181281625859237 0.8426892647422358</stand>
        <channel-parameters>0.27096734861317273 6.2959705779045905 0.36971619892131496 0.16010933333790403 0.2603820184867118 5.466484555361375 0.45134590154323395</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.300163066607611" sigma-channel="8.395020182839463" sigma-noise="0.15308884479350324" total="14.078120804873244">
        <stand>6.409817909062985e-08 3.325854678560322e-05 8.426423229979191 8.00396194581428e-05 1.8601965322712703e-20 2.1017364934308795 7.18065000549051 0.842642322997919</stand>
        <channel-parameters>0.24164899454121 6.238927541866795 0.3267411868068726 0.23324024441755506 0.1536037811814959 5.559835792580857 0.6302569192216089</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279654351217015" sigma-channel="9.372478290271534" sigma-noise="0.14934059247053816" total="17.08139866358729">
        <stand>1.6687495309964594e-07 5.702637465886262e-06 1.444659667649493 1.3723898870857006e-05 1.2229069795487056e-20 12.257430366416788 7.180251891930206 0.14446596676494922</stand>
        <channel-parameters>0.27285575721868177 1.143288970104286 0.06921708524026805 0.49181210050274154 0.08195729674620778 5.329645552195582 7.602846868810626</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.797892766362438" sigma-channel="12.55590599601435" sigma-noise="0.15527535281058666" total="26.907519133789076">
        <stand>1.2556212826366314e-08 5.702292340926189e-06 2.4080523037030517 1.3723068297270963e-05 3.1577410270036996e-21 20.427388343351783 11.966820903340087 0.2408052303703051</stand>
        <channel-parameters>0.2409877755879214 1.8239917552780223 0.05638789435049311 0.07936507713762754 0.4521298436532767 9.020992436851927 8.524878298139168</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.835385841242005" sigma-channel="13.928499700654989" sigma-noise="0.15443319089880647" total="23.426453280641034">
        <stand>1.3371789408960808e-07 3.3260379929272806e-05 14.044745573286978 8.004403107969296e-05 3.4448083930949455e-21 3.504139205152091 11.969350074724806 1.4044745573286972</stand>
        <channel-parameters>0.27096734861317273 10.493770926571232 0.3697161989213149 0.160109333337904 0.26038201848671183 9.11122425356323 0.7522772674640956</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.83392935979317" sigma-channel="13.97688486414596" sigma-noise="0.15308884479350324" total="23.454075164663216">
        <stand>6.409817909062986e-08 3.325854678560322e-05 14.043963234241089 8.00396194581428e-05 2.583606294821209e-21 3.5030543808627126 11.968302835779296 1.4043963234241086</stand>
        <channel-parameters>0.24164899454120997 10.398686805400292 0.32674118680687253 0.23324024441755506 0.15360378118149587 9.266821030398797 1.050477056587596</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.800553197617365" sigma-channel="15.60284736497722" sigma-noise="0.14934059247053816" total="28.459400573798987">
        <stand>1.6687495309964594e-07 5.702637465886264e-06 2.4082063298454472 1.3723898870856988e-05 2.8706736609124542e-22 20.429991620959566 11.96763646571605 0.2408206329845447</stand>
        <channel-parameters>0.27285575721868177 1.9055680249813747 0.06921708524026807 0.49181210050274143 0.08195729674620778 8.883150816962619 12.67199473446127</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.7970438622325" sigma-channel="12.555471601012124" sigma-noise="0.15527535281058666" total="26.906565632574324">
        <stand>1.2556212826366314e-08 5.702292340926191e-06 2.4077222366130413 1.3723068297270971e-05 2.870673660912454e-21 20.426681418680417 11.966406526947228 0.2407722236613041</stand>
        <channel-parameters>0.2409877755879214 1.823925471508651 0.05638789435049311 0.07936507713762754 0.4521298436532767 9.020680065977809 8.524583229218388</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.83514497117429" sigma-channel="13.92801893118058" sigma-noise="0.15443319089880647" total="23.425973769363953">
        <stand>1.3371789408960808e-07 3.32603799292728e-05 14.044802193396292 8.004403107969296e-05 2.583606294821209e-21 3.5040175176325072 11.96893955100525 1.4044802193396284</stand>
        <channel-parameters>0.27096734861317273 10.49340595402355 0.3697161989213149 0.160109333337904 0.26038201848671183 9.11091175759253 0.7522516937950665</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.833686164858165" sigma-channel="13.976404641941295" sigma-noise="0.15308884479350324" total="23.45359370045555">
        <stand>6.409817909062986e-08 3.325854678560322e-05 14.044019836833703 8.00396194581428e-05 2.2965389287299634e-21 3.502934212004276 11.967888215807962 1.4044019836833703</stand>
        <channel-parameters>0.24164899454120997 10.398331128683571 0.32674118680687253 0.23324024441755506 0.15360378118149587 9.266499998325772 1.0504404131739105</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.799706243475303" sigma-channel="15.602309846382" sigma-noise="0.14934059247053816" total="28.458397573137976">
        <stand>1.6687495309964594e-07 5.702637465886264e-06 2.4078762206813495 1.3723898870856986e-05 1.1769762009741063e-20 20.42928586326088 11.967223981341771 0.2407876220681349</stand>
        <channel-parameters>0.27285575721868177 1.9055032188757024 0.06921708524026807 0.49181210050274143 0.08195729674620778 8.882844644485134 12.6715572696286</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.8834254172798317" sigma-channel="1.4872777247770235" sigma-noise="0.15527535281058666" total="2.404869386944763">
        <stand>1.2626088980497913e-07 3.326256508860933e-05 1.4045413279460015 8.004928985792151e-05 3.3012747100493223e-21 0.3506033463307445 1.196622280903915 0.14045413279460012</stand>
        <channel-parameters>0.2409877755879214 1.0641325597277662 0.3289214045694223 0.15338864226038368 0.23398537765051242 0.9020541573234191 0.14619710087828228</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772925047973" sigma-channel="1.4970618907185294" sigma-noise="0.15443319089880647" total="2.4109971654758593">
        <stand>2.2337232084319374e-07 3.326492294318217e-05 1.4046400923802123 8.00549642424328e-05 9.128742241701605e-21 0.3502718049237016 1.196841319886092 0.14046400923802121</stand>
        <channel-parameters>0.27096734861317273 1.049684357556187 0.3697666982192117 0.26076893088000785 0.159803637994499 0.9110511091525165 0.07519692480808486</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.3801877762873405" sigma-channel="1.239268840331522" sigma-noise="0.15308884479350324" total="2.687846220192762">
        <stand>9.436516738802689e-08 5.7119165831534815e-06 0.24136105418351841 1.374622988308563e-05 4.4495441744143044e-21 2.043056840141012 1.1968186529536375 0.02413610541835184</stand>
        <channel-parameters>0.24164899454120997 0.1786200733776452 0.0561154525287108 0.45047088329544366 0.07954456707157992 0.9266730976766915 0.6118533832730049</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.3804695357541235" sigma-channel="1.6631425983291257" sigma-noise="0.14934059247053816" total="2.907745024170768">
        <stand>8.916655158904811e-09 5.705743258018274e-06 0.24109957987006575 1.3731373232919922e-05 1.131045422399507e-20 2.0434507670093556 1.1967597401958192 0.02410995798700657</stand>
        <channel-parameters>0.27285575721868177 0.1906890804655164 0.06925478251280663 0.08094356471612643 0.4982755052481442 0.88831218213248 1.2674800255213805</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.883182660422544" sigma-channel="1.486822418788302" sigma-noise="0.15527535281058666" total="2.404397694375471">
        <stand>1.2626088980497913e-07 3.326256508860932e-05 1.4045979926298204 8.004928985792152e-05 1.799912385392109e-20 0.3504820064997645 1.1962085152735737 0.14045979926298202</stand>
        <channel-parameters>0.2409877755879214 1.0637675362210592 0.3289214045694223 0.15338864226038368 0.23398537765051242 0.9017422468626468 0.1461465812850453</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.8833355783984602" sigma-channel="1.496614417814126" sigma-noise="0.15443319089880647" total="2.4105304866194426">
        <stand>2.2337232084319374e-07 3.3264922943182165e-05 1.4046967033751305 8.00549642424328e-05 9.128742241701605e-21 0.35014928050848193 1.196429612617376 0.14046967033751304</stand>
        <channel-parameters>0.27096734861317273 1.0493199930029062 0.3697666982192117 0.26076893088000785 0.159803637994499 0.9107377122488688 0.07517136573339157</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793394097264997" sigma-channel="1.2389149668010484" sigma-noise="0.15308884479350324" total="2.68693180338495">
        <stand>9.436516738802689e-08 5.711916583153484e-06 0.24103085427685933 1.374622988308563e-05 1.914739331828607e-20 2.042350550531854 1.1964043730101122 0.02410308542768593</stand>
        <channel-parameters>0.24164899454120997 0.17855377544865275 0.0561154525287108 0.45047088329544366 0.07954456707157992 0.9263523288804957 0.6116417837194373</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379622807202782" sigma-channel="1.6626374165887612" sigma-noise="0.14934059247053816" total="2.9067628895663384">
        <stand>8.916655158904811e-09 5.705743258018274e-06 0.2407693161030808 1.3731373232919923e-05 1.131045422399507e-20 2.0427467372943586 1.1963448120835745 0.024076931610308078</stand>
        <channel-parameters>0.27285575721868177 0.19062560393351016 0.06925478251280663 0.08094356471612643 0.4982755052481442 0.8880041957552344 1.267042531858939</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.650033467305066" sigma-channel="4.236455993565042" sigma-noise="0.15527535281058666" total="7.063607293888224">
        <stand>1.2626088980497918e-07 3.326256508860932e-05 4.213680649442423 8.004928985792152e-05 1.541551755909988e-20 1.051688699161254 3.5894530770814024 0.4213680649442422</stand>
        <channel-parameters>0.24098777558792142 3.1920326556765914 0.3289214045694223 0.15338864226038368 0.23398537765051242 2.705850561509484 0.43854078304160976</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.650490135893027" sigma-channel="4.211558225428349" sigma-noise="0.15443319089880647" total="7.049050366712439">
        <stand>2.233723208431937e-07 3.3264922943182165e-05 4.2139768890552824 8.005496424243282e-05 1.9118686581676947e-20 1.0506928903558852 3.5901122523895594 0.42139768890552826</stand>
        <channel-parameters>0.27096734861317273 3.1486887081152797 0.36976669821921193 0.2607689308800078 0.159803637994499 2.732839930553901 0.22556521534956114</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.1397149531023265" sigma-channel="3.4136634059442694" sigma-noise="0.15308884479350324" total="7.915305657713807">
        <stand>9.43651673880269e-08 5.7119165831534815e-06 0.7237529572793165 1.3746229883085634e-05 1.3348632523242915e-20 6.128464230813876 3.5900416789173883 0.07237529572793161</stand>
        <channel-parameters>0.24164899454120994 0.535793922203943 0.05611545252871081 0.4504708832954435 0.07954456707157992 2.7796985242338788 1.8353485502654467</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.140561869490294" sigma-channel="4.71346307286195" sigma-noise="0.14934059247053816" total="8.55725777126127">
        <stand>8.916655158904811e-09 5.705743258018274e-06 0.722968470477595 1.3731373232919925e-05 3.393136267198521e-20 6.129648271313069 3.589864292475213 0.07229684704775947</stand>
        <channel-parameters>0.27285575721868177 0.572003764864543 0.06925478251280662 0.08094356471612643 0.4982755052481443 2.6646285600201933 3.8020025829016997</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.649790709059661" sigma-channel="4.235976511808571" sigma-noise="0.15527535281058666" total="7.063125547515153">
        <stand>1.2626088980497918e-07 3.3262565088609316e-05 4.2137373122850414 8.004928985792151e-05 1.541551755909988e-20 1.0515673593302737 3.589039311451063 0.4213737312285041</stand>
        <channel-parameters>0.24098777558792142 3.1916676321698847 0.3289214045694223 0.15338864226038368 0.23398537765051242 2.7055386510487134 0.438490263448373</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.650248420399912" sigma-channel="4.211081086737148" sigma-noise="0.15443319089880647" total="7.0485715390962875">
        <stand>2.233723208431937e-07 3.3264922943182165e-05 4.214033498210744 8.00549642424328e-05 1.6362839867200988e-20 1.0505703659406658 3.5897005451208437 0.4214033498210744</stand>
        <channel-parameters>0.27096734861317273 3.148324343561999 0.36976669821921193 0.2607689308800078 0.159803637994499 2.732526533650254 0.22553965627486788</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866587638764" sigma-channel="3.4132780370377174" sigma-noise="0.15308884479350324" total="7.914374220911555">
        <stand>9.43651673880269e-08 5.711916583153481e-06 0.7234227681018167 1.3746229883085634e-05 2.4372019381146738e-20 6.1277579412047185 3.5896273989738625 0.07234227681018164</stand>
        <channel-parameters>0.24164899454120994 0.5357276242749508 0.05611545252871081 0.4504708832954435 0.07954456707157992 2.7793777554376833 1.8351369507118795</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.139715142035122" sigma-channel="4.712928364533585" sigma-noise="0.14934059247053816" total="8.556256698532968">
        <stand>8.916655158904811e-09 5.705743258018273e-06 0.7226382174418443 1.3731373232919934e-05 8.612020982737364e-22 6.128944241598073 3.589449364362969 0.07226382174418443</stand>
        <channel-parameters>0.27285575721868177 0.5719402883325369 0.06925478251280662 0.08094356471612643 0.4982755052481443 2.664320573642949 3.8015650892392583</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945552508351" sigma-channel="8.429267470980804" sigma-noise="0.15527535281058666" total="14.098419415742278">
        <stand>1.2626088980497915e-07 3.326256508860932e-05 8.427389633413272 8.004928985792152e-05 1.5673878188582e-20 2.1033167284070173 7.178699271347637 0.842738963341327</stand>
        <channel-parameters>0.24098777558792142 6.383882799599831 0.32892140456942237 0.15338864226038368 0.23398537765051242 5.411545167788584 0.8770563062866011</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859411088695" sigma-channel="8.368620360872255" sigma-noise="0.15443319089880647" total="14.062968384521412">
        <stand>2.233723208431938e-07 3.326492294318217e-05 8.42798208579247 8.005496424243282e-05 2.1702292876498155e-20 2.1013245185041605 7.180018651144759 0.8427982085792467</stand>
        <channel-parameters>0.27096734861317273 6.29719523395392 0.3697666982192118 0.2607689308800078 0.159803637994499 5.465523162655979 0.4511176511617756</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.27900571999756" sigma-channel="6.767375915748862" sigma-noise="0.15308884479350324" total="15.802240895872364">
        <stand>9.436516738802689e-08 5.711916583153482e-06 1.4473408018639113 1.3746229883085634e-05 2.669726504648583e-20 12.256575316823174 7.179876217863014 0.14473408018639114</stand>
        <channel-parameters>0.24164899454121 1.0715546954433899 0.05611545252871081 0.4504708832954436 0.07954456707157992 5.55923666406966 3.6705913007541096</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700371775358" sigma-channel="9.373348680293939" sigma-noise="0.14934059247053816" total="17.082750691951002">
        <stand>8.916655158904811e-09 5.705743258018274e-06 1.445771796327842 1.3731373232919923e-05 2.3769177912355124e-20 12.258944527768643 7.179521120894304 0.14457717963278416</stand>
        <channel-parameters>0.27285575721868177 1.1439757914630835 0.06925478251280663 0.08094356471612643 0.4982755052481442 5.329103126851766 7.603786418972177</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299702789581906" sigma-channel="8.428785520091049" sigma-noise="0.15527535281058666" total="14.097936689876716">
        <stand>1.2626088980497915e-07 3.326256508860932e-05 8.42744629004166 8.004928985792152e-05 1.4295954831344022e-20 2.1031953885760375 7.1782855057172945 0.8427446290041658</stand>
        <channel-parameters>0.24098777558792142 6.383517776093121 0.32892140456942237 0.15338864226038368 0.23398537765051242 5.411233257327812 0.8770057866933644</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.300617690919028" sigma-channel="8.368140128499876" sigma-noise="0.15443319089880647" total="14.062488365043123">
        <stand>2.233723208431938e-07 3.326492294318217e-05 8.428038688739587 8.005496424243282e-05 1.8946446162022197e-20 2.101201994088941 7.179606943876045 0.8428038688739585</stand>
        <channel-parameters>0.27096734861317273 6.296830869400639 0.3697666982192118 0.2607689308800078 0.159803637994499 5.4652097657523315 0.45109209208708256</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278157358240788" sigma-channel="6.76698714371025" sigma-noise="0.15308884479350324" total="15.801307817526547">
        <stand>9.436516738802689e-08 5.711916583153481e-06 1.4470106488983545 1.3746229883085634e-05 1.5673878188582e-20 12.255869027214016 7.179461937919488 0.14470106488983542</stand>
        <channel-parameters>0.24164899454121 1.0714883975143976 0.05611545252871081 0.4504708832954436 0.07954456707157992 5.558915895273464 3.670379701200543</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.27985364802323" sigma-channel="9.372810930684139" sigma-noise="0.14934059247053816" total="17.08174779007915">
        <stand>8.916655158904811e-09 5.705743258018274e-06 1.4454415795110374 1.3731373232919925e-05 4.5815951628162773e-20 12.258240498053642 7.179106192782057 0.14454415795110367</stand>
        <channel-parameters>0.27285575721868177 1.1439123149310761 0.06925478251280663 0.08094356471612643 0.4982755052481442 5.328795140474519 7.603348925309738</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.83316167019521" sigma-channel="14.033137218101253" sigma-noise="0.15527535281058666" total="23.487039598743795">
        <stand>1.2626088980497915e-07 3.3262565088609316e-05 14.045668281930475 8.004928985792152e-05 8.612020982737364e-22 3.5054874340680353 11.964360863702613 1.404566828193047</stand>
        <channel-parameters>0.2409877755879214 10.63968299149748 0.32892140456942237 0.15338864226038365 0.23398537765051242 9.019137976160714 1.4617436706132563</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.834685115420246" sigma-channel="13.92817275389925" sigma-noise="0.15443319089880647" total="23.425695491701962">
        <stand>2.2337232084319374e-07 3.326492294318217e-05 14.046655684661735 8.00549642424328e-05 1.7224041965474727e-21 3.502166689368529 11.966560516151695 1.4046655684661729</stand>
        <channel-parameters>0.27096734861317273 10.495203935072103 0.36976669821921176 0.2607689308800078 0.159803637994499 9.109100805458747 0.7518542322447288</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798060074440002" sigma-channel="11.257468619848376" sigma-noise="0.15308884479350324" total="26.326824708420997">
        <stand>9.43651673880269e-08 5.711916583153485e-06 2.4121245758636363 1.3746229883085627e-05 2.0094715626387183e-21 20.427390098168907 11.966322269790515 0.24121245758636364</stand>
        <channel-parameters>0.24164899454120997 1.7859023930959863 0.05611545252871081 0.4504708832954436 0.07954456707157993 9.265287517184033 6.117581634738994</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.800885040074153" sigma-channel="15.603048145705449" sigma-noise="0.14934059247053816" total="28.45978817104209">
        <stand>8.916655158904811e-09 5.705743258018275e-06 2.4095095453448034 1.3731373232919913e-05 6.602549420098645e-21 20.431339536376072 11.965730225453093 0.24095095453448026</stand>
        <channel-parameters>0.27285575721868177 1.906605160261135 0.06925478251280662 0.08094356471612645 0.4982755052481443 8.881735882627192 12.672831533732818</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.832918896172394" sigma-channel="14.03265473550869" sigma-noise="0.15527535281058666" total="23.486556655052524">
        <stand>1.2626088980497915e-07 3.3262565088609316e-05 14.045724923827745 8.004928985792152e-05 1.7224041965474727e-21 3.505366094237055 11.96394709807227 1.404572492382774</stand>
        <channel-parameters>0.2409877755879214 10.639317967990777 0.32892140456942237 0.15338864226038365 0.23398537765051242 9.018826065699944 1.46169315102002</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.83444338416484" sigma-channel="13.927691853718455" sigma-noise="0.15443319089880647" total="23.425215208699733">
        <stand>2.2337232084319374e-07 3.3264922943182165e-05 14.046712272891694 8.005496424243282e-05 8.612020982737364e-22 3.5020441649533085 11.96614880888298 1.404671227289169</stand>
        <channel-parameters>0.27096734861317273 10.494839570518828 0.36976669821921176 0.2607689308800078 0.159803637994499 9.108787408555104 0.7518286731700353</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.797211721470557" sigma-channel="11.25707911006852" sigma-noise="0.15308884479350324" total="26.32589128597999">
        <stand>9.43651673880269e-08 5.711916583153482e-06 2.41179450874014 1.3746229883085622e-05 1.7224041965474727e-21 20.426683808559748 11.96590798984699 0.2411794508740141</stand>
        <channel-parameters>0.24164899454120997 1.7858360951669934 0.05611545252871081 0.4504708832954436 0.07954456707157993 9.26496674838784 6.117370035185429</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.800038325100484" sigma-channel="15.602509740546303" sigma-noise="0.14934059247053816" total="28.45878488433147">
        <stand>8.916655158904811e-09 5.705743258018275e-06 2.409179414386662 1.3731373232919918e-05 1.7224041965474727e-21 20.43063550666108 11.965315297340846 0.24091794143866613</stand>
        <channel-parameters>0.27285575721868177 1.9065416837291296 0.06925478251280662 0.08094356471612645 0.4982755052481443 8.881427896249951 12.672394040070376</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.380214335262438" sigma-channel="1.3688606107485362" sigma-noise="0.15527535281058666" total="2.750147284899141">
        <stand>2.4275177260971024e-08 5.7062973605655695e-06 0.2411237867799726 1.3732706729458777e-05 1.435336830456227e-20 2.0432310958517017 1.1966222809039146 0.02411237867799726</stand>
        <channel-parameters>0.2409877755879214 0.1825572684712544 0.056427498532600005 0.4825634927746828 0.07441833502575097 0.9020541573234188 0.8526932208727471</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.380370144549459" sigma-channel="1.1797213252681802" sigma-noise="0.15443319089880647" total="2.661156523169224">
        <stand>1.7807618357086136e-07 5.71218193792022e-06 0.2413714484156361 1.374686848268194e-05 5.425573219124539e-21 2.043254781465769 1.1968413198860923 0.024137144841563613</stand>
        <channel-parameters>0.27096734861317273 0.18024699074184541 0.06349555230955614 0.08292073781074856 0.5028815456360756 0.9110511091525167 0.438199289427806</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834535283779463" sigma-channel="1.4832029062144756" sigma-noise="0.15308884479350324" total="2.4022331795565997">
        <stand>8.312502525698627e-08 3.326177133099998e-05 1.40450784120656 8.004737961038717e-05 8.15271319699137e-21 0.3502193587122544 1.1968186529536373 0.14045078412065595</stand>
        <channel-parameters>0.24164899454120997 1.040129639199526 0.326772865635074 0.1431446776684566 0.25020661104856284 0.9266730976766911 0.10502226177657305</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.8836339596244078" sigma-channel="1.5490957601197322" sigma-noise="0.14934059247053816" total="2.4433741384468135">
        <stand>1.0955908437121976e-07 3.3265778122389047e-05 1.404676168426912 8.005702230644652e-05 7.607285201418004e-21 0.35070888362434294 1.1967597401958194 0.14046761684269116</stand>
        <channel-parameters>0.27285575721868177 1.1117682586839226 0.4037710995404123 0.254523510928569 0.15839015078649715 0.8883121821324801 0.21730038547101674</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.379365333696731" sigma-channel="1.368462375622998" sigma-noise="0.15527535281058666" total="2.7492142695475645">
        <stand>2.4275177260971024e-08 5.7062973605655695e-06 0.24079355879138054 1.3732706729458775e-05 3.4448083930949457e-22 2.0425237393060156 1.1962085152735733 0.02407935587913805</stand>
        <channel-parameters>0.2409877755879214 0.18249066660871796 0.056427498532600005 0.4825634927746828 0.07441833502575097 0.9017422468626465 0.8523981268158581</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.3795258133417057" sigma-channel="1.1794145392694904" sigma-noise="0.15443319089880647" total="2.660265280428055">
        <stand>1.7807618357086136e-07 5.7121819379202184e-06 0.24104121625367309 1.3746868482681933e-05 5.425573219124539e-21 2.042551688838675 1.1964296126173763 0.024104121625367316</stand>
        <channel-parameters>0.27096734861317273 0.1801895796166321 0.06349555230955614 0.08292073781074856 0.5028815456360756 0.9107377122488691 0.4380485172302109</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832106446955386" sigma-channel="1.4827503642375086" sigma-noise="0.15308884479350324" total="2.401763345823493">
        <stand>8.312502525698627e-08 3.326177133099998e-05 1.4045644439334477 8.004737961038717e-05 2.2850562340863138e-20 0.3500994302897898 1.1964043730101122 0.14045644439334473</stand>
        <channel-parameters>0.24164899454120997 1.0397737893821528 0.326772865635074 0.1431446776684566 0.25020661104856284 0.9263523288804952 0.10498563283933848</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833905924220073" sigma-channel="1.5486319618484825" sigma-noise="0.14934059247053816" total="2.4428924842165793">
        <stand>1.0955908437121976e-07 3.3265778122389047e-05 1.4047328502232979 8.005702230644652e-05 1.1281747487385945e-20 0.3505881949057188 1.1963448120835747 0.14047328502232972</stand>
        <channel-parameters>0.27285575721868177 1.1113828913789507 0.4037710995404123 0.254523510928569 0.15839015078649715 0.8880041957552346 0.21722464817997425</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.1397939950203355" sigma-channel="3.803081040823153" sigma-noise="0.15527535281058666" total="8.090994631662253">
        <stand>2.4275177260971024e-08 5.706297360565568e-06 0.72304112698629 1.3732706729458787e-05 9.98994433997534e-21 6.12898593100942 3.589453077081402 0.07230411269862894</stand>
        <channel-parameters>0.24098777558792142 0.547605203551227 0.05642749853260002 0.482563492774683 0.07441833502575097 2.705850561509483 2.557784568561352</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.140266093211374" sigma-channel="3.134604385653856" sigma-noise="0.15443319089880647" total="7.799550893921752">
        <stand>1.7807618357086136e-07 5.712181937920217e-06 0.7237841077198416 1.3746868482681943e-05 1.6276719657373617e-20 6.129061251770214 3.59011225238956 0.07237841077198413</stand>
        <channel-parameters>0.27096734861317273 0.5406835611003227 0.06349555230955614 0.08292073781074856 0.5028815456360757 2.7328399305539017 1.3144470960858226</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.650117673771241" sigma-channel="4.22005245445459" sigma-noise="0.15308884479350324" total="7.053801006564515">
        <stand>8.312502525698629e-08 3.326177133099998e-05 4.2135801272661615 8.004737961038715e-05 2.445813959097411e-20 1.050538147714299 3.5900416789173866 0.42135801272661594</stand>
        <channel-parameters>0.24164899454120994 3.1200330677812045 0.32677286563507396 0.14314467766845662 0.25020661104856284 2.7796985242338774 0.31503015639248455</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.650658483905564" sigma-channel="4.355933909654505" sigma-noise="0.14934059247053816" total="7.136273827395594">
        <stand>1.0955908437121976e-07 3.3265778122389047e-05 4.214085187998 8.005702230644652e-05 1.4554315460826143e-20 1.0520059621544051 3.589864292475214 0.4214085187997999</stand>
        <channel-parameters>0.27285575721868177 3.334919408746796 0.4037710995404123 0.254523510928569 0.15839015078649712 2.664628560020194 0.6518254191220075</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.138944994550905" sigma-channel="3.8026510632161843" sigma-noise="0.15527535281058666" total="8.090043336039248">
        <stand>2.4275177260971024e-08 5.7062973605655695e-06 0.7227109097277696 1.3732706729458787e-05 2.1013331197879165e-20 6.1282785744637325 3.5890393114510615 0.07227109097277694</stand>
        <channel-parameters>0.24098777558792142 0.5475386016886904 0.05642749853260002 0.482563492774683 0.07441833502575097 2.7055386510487125 2.5574894745044636</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.139421763100969" sigma-channel="3.1342580310184505" sigma-noise="0.15443319089880647" total="7.798638735503433">
        <stand>1.7807618357086136e-07 5.712181937920218e-06 0.7234538862880862 1.3746868482681941e-05 5.770054058434033e-21 6.128358159143118 3.589700545120845 0.07234538862880856</stand>
        <channel-parameters>0.27096734861317273 0.5406261499751097 0.06349555230955614 0.08292073781074856 0.5028815456360757 2.732526533650255 1.314296323888228</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874788702282" sigma-channel="4.219575341581001" sigma-noise="0.15308884479350324" total="7.053321018193649">
        <stand>8.312502525698629e-08 3.326177133099998e-05 4.213636728153861 8.004737961038717e-05 1.6190599447546244e-20 1.0504182192918337 3.5896273989738616 0.421363672815386</stand>
        <channel-parameters>0.24164899454120994 3.119677217963832 0.32677286563507396 0.14314467766845662 0.25020661104856284 2.7793777554376824 0.31499352745524983</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415115314638" sigma-channel="4.35543913549383" sigma-noise="0.14934059247053816" total="7.135779120105023">
        <stand>1.0955908437121976e-07 3.326577812238904e-05 4.214141867952629 8.005702230644652e-05 2.0066008889778054e-20 1.0518852734357809 3.589449364362969 0.42141418679526277</stand>
        <channel-parameters>0.27285575721868177 3.3345340414418243 0.4037710995404123 0.254523510928569 0.15839015078649712 2.66432057364295 0.6517496818309652</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.279163486331782" sigma-channel="7.546617575114052" sigma-noise="0.15527535281058666" total="16.15147228984409">
        <stand>2.427517726097103e-08 5.706297360565568e-06 1.4459171272358085 1.3732706729458784e-05 1.997988867995068e-20 12.257618183745995 7.178699271347633 0.1445917127235808</stand>
        <channel-parameters>0.24098777558792142 1.095177106171185 0.056427498532600026 0.4825634927746828 0.07441833502575097 5.4115451677885815 5.11542159009426</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280110017886425" sigma-channel="6.187822332199473" sigma-noise="0.15443319089880647" total="15.563885663556448">
        <stand>1.7807618357086142e-07 5.712181937920216e-06 1.4474030866160652 1.3746868482681957e-05 4.357682617265106e-20 12.25777095722688 7.180018651144763 0.1447403086616065</stand>
        <channel-parameters>0.27096734861317273 1.0813384166380393 0.06349555230955614 0.08292073781074859 0.5028815456360756 5.46552316265598 2.6288188060728483</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113902025846" sigma-channel="8.395626157557842" sigma-noise="0.15308884479350324" total="14.078442704029003">
        <stand>8.312502525698629e-08 3.326177133099997e-05 8.427188558079889 8.004737961038717e-05 1.7224041965474725e-20 2.1010163312173646 7.179876217863011 0.8427188558079888</stand>
        <channel-parameters>0.24164899454121 6.2398882106537235 0.32677286563507396 0.14314467766845662 0.25020661104856284 5.559236664069658 0.6300419983163518</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195280520696" sigma-channel="8.655072355812013" sigma-noise="0.14934059247053816" total="14.235504728156428">
        <stand>1.0955908437121977e-07 3.3265778122389047e-05 8.428198719081369 8.005702230644652e-05 2.3596937492700374e-20 2.103951579949498 7.179521120894306 0.8428198719081366</stand>
        <channel-parameters>0.27285575721868177 6.6696461338411055 0.4037710995404122 0.25452351092856895 0.15839015078649715 5.329103126851768 1.3036129695984937</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314489565775" sigma-channel="7.5461842169431295" sigma-noise="0.15527535281058666" total="16.150519228005518">
        <stand>2.427517726097103e-08 5.706297360565568e-06 1.4455869461923103 1.3732706729458784e-05 8.956501822046858e-21 12.25691082720031 7.178285505717293 0.14455869461923102</stand>
        <channel-parameters>0.24098777558792142 1.0951105043086493 0.056427498532600026 0.4825634927746828 0.07441833502575097 5.411233257327809 5.115126496037371</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.279265691483044" sigma-channel="6.187471431510052" sigma-noise="0.15443319089880647" total="15.562971471225183">
        <stand>1.7807618357086142e-07 5.712181937920218e-06 1.4470729013997898 1.374686848268194e-05 3.2553439314747235e-20 12.257067864599783 7.179606943876048 0.1447072901399789</stand>
        <channel-parameters>0.27096734861317273 1.081281005512826 0.06349555230955614 0.08292073781074859 0.5028815456360756 5.465209765752334 2.628668033875253</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.299871012281148" sigma-channel="8.395146530426366" sigma-noise="0.15308884479350324" total="14.077961725900588">
        <stand>8.312502525698629e-08 3.326177133099998e-05 8.427245152760154 8.004737961038717e-05 1.5846118608236747e-20 2.1008964027949 7.179461937919484 0.8427245152760152</stand>
        <channel-parameters>0.24164899454121 6.23953236083635 0.32677286563507396 0.14314467766845662 0.25020661104856284 5.558915895273461 0.630005369379117</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300951907247386" sigma-channel="8.654574348849735" sigma-noise="0.14934059247053816" total="14.235008738397234">
        <stand>1.0955908437121977e-07 3.3265778122389047e-05 8.42825539281989 8.005702230644652e-05 1.946316742098644e-20 2.1038308912308734 7.17910619278206 0.8428255392819886</stand>
        <channel-parameters>0.27285575721868177 6.6692607665361345 0.4037710995404122 0.25452351092856895 0.15839015078649715 5.32879514047452 1.3035372323074519</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.798322806664434" sigma-channel="12.55635554160995" sigma-noise="0.15527535281058666" total="26.908109248565086">
        <stand>2.427517726097103e-08 5.706297360565572e-06 2.4097517754538345 1.3732706729458773e-05 2.870673660912454e-21 20.429127854061434 11.96436086370261 0.24097517754538336</stand>
        <channel-parameters>0.2409877755879214 1.82527297633113 0.056427498532600026 0.4825634927746829 0.07441833502575099 9.019137976160714 8.525604285471468</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.79990191603694" sigma-channel="10.28381352951793" sigma-noise="0.15443319089880647" total="25.92712867892097">
        <stand>1.7807618357086136e-07 5.712181937920219e-06 2.412228373029461 1.3746868482681933e-05 4.880145223551172e-21 20.42938389783577 11.966560516151702 0.241222837302946</stand>
        <channel-parameters>0.27096734861317273 1.802211557354994 0.06349555230955614 0.08292073781074857 0.5028815456360757 9.10910080545875 4.381314419388882</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.833442210445188" sigma-channel="13.97677001764324" sigma-noise="0.15308884479350324" total="23.45361553822075">
        <stand>8.312502525698627e-08 3.326177133099998e-05 14.04533313571741 8.004737961038717e-05 1.1482694643649817e-21 3.501653909221453 11.966322269790515 1.4045333135717406</stand>
        <channel-parameters>0.24164899454120997 10.39969506781708 0.326772865635074 0.1431446776684566 0.25020661104856284 9.265287517184031 1.0500577875481754</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.835244346762533" sigma-channel="14.40476857050554" sigma-noise="0.14934059247053816" total="23.712572399143742">
        <stand>1.0955908437121977e-07 3.326577812238905e-05 14.047016763749571 8.005702230644652e-05 2.2965389287299634e-21 3.5065457370096214 11.965730225453093 1.4047016763749567</stand>
        <channel-parameters>0.27285575721868177 11.115948433966853 0.40377109954041224 0.254523510928569 0.15839015078649712 8.881735882627195 2.172663036900476</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.79747381867775" sigma-channel="12.555921451876314" sigma-noise="0.15527535281058666" total="26.907155815721797">
        <stand>2.427517726097103e-08 5.706297360565572e-06 2.409421680259698 1.373270672945877e-05 5.7413473218249085e-22 20.42842049751575 11.96394709807227 0.24094216802596974</stand>
        <channel-parameters>0.2409877755879214 1.8252063744685936 0.056427498532600026 0.4825634927746829 0.07441833502575099 9.018826065699942 8.525309191414582</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.79905759842144" sigma-channel="10.28346163562512" sigma-noise="0.15443319089880647" total="25.926214058261692">
        <stand>1.7807618357086136e-07 5.712181937920219e-06 2.411898273663631 1.3746868482681928e-05 3.73187575918619e-21 20.428680805208675 11.966148808882986 0.24118982736636313</stand>
        <channel-parameters>0.27096734861317273 1.802154146229781 0.06349555230955614 0.08292073781074857 0.5028815456360757 9.108787408555106 4.381163647191287</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.83319930961668" sigma-channel="13.976289848973694" sigma-noise="0.15308884479350324" total="23.453134340055097">
        <stand>8.312502525698627e-08 3.326177133099998e-05 14.045389715682665 8.004737961038717e-05 5.7413473218249085e-22 3.5015339807989885 11.965907989846986 1.4045389715682661</stand>
        <channel-parameters>0.24164899454120997 10.399339217999708 0.326772865635074 0.1431446776684566 0.25020661104856284 9.264966748387838 1.0500211586109405</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.835000962389664" sigma-channel="14.404269865640597" sigma-noise="0.14934059247053816" total="23.712076126479957">
        <stand>1.0955908437121977e-07 3.3265778122389047e-05 14.047073422752527 8.005702230644652e-05 3.4448083930949455e-21 3.5064250482909967 11.965315297340847 1.4047073422752523</stand>
        <channel-parameters>0.27285575721868177 11.115563066661881 0.40377109954041224 0.254523510928569 0.15839015078649712 8.881427896249953 2.1725872996094338</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="3.742315746007011e-08" sigma-stand="4.794384647190976e-07" bound="8.177254365975574e-12" sigma-canonical="8.042040818966482e-08" sigma-bias-instability="3.2556234612001923e-08" sigma-total="4.819975545359108e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="9.851167057953693e-08" sigma-stand="7.574024162936647e-06" bound="9.158803358363664e-06" sigma-canonical="7.962551210541062e-06" sigma-bias-instability="6.225003675477955e-08" sigma-total="7.5749205696868205e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="9.299718432090586e-08" sigma-stand="6.068956178228693e-06" bound="8.635415459785669e-06" sigma-bias-instability="5.876540423026028e-08" sigma-total="6.069953125213256e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="1.0235897892037017e-07" sigma-stand="8.950845407969322e-06" bound="1.5372124318185328e-09" sigma-bias-instability="6.468117087790982e-08" sigma-total="8.951664344232153e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.936938165382504e-09" sigma-stand="8.29112090920558e-08" bound="2.407005166983466e-13" sigma-canonical="1.4191055483067291e-08" sigma-bias-instability="5.110432621110318e-09" sigma-total="8.32804439797308e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.221077739082512e-09" sigma-stand="1.002850656715077e-07" bound="1.1495157336771222e-13" sigma-canonical="1.4190981271472695e-08" sigma-bias-instability="5.306842156647086e-09" sigma-total="1.0061788498398228e-07"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.840137371476348e-09" sigma-stand="9.39554163498166e-08" bound="1.3470720957984337e-13" sigma-canonical="1.4190981304892103e-08" sigma-bias-instability="4.988543818813328e-09" sigma-total="9.42688338498855e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.2536841428103887e-07" sigma-stand="1.0963063180969616e-05" bound="1.8827830694474733e-09" sigma-canonical="1.2060502198660739e-05" sigma-bias-instability="7.922095269349281e-08" sigma-total="1.096406619409864e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="9.29982760331696e-08" sigma-stand="6.068911665335771e-06" bound="8.635415444586184e-06" sigma-canonical="2.9262614490229894e-06" sigma-bias-instability="5.876609408891094e-08" sigma-total="6.069908643036419e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="3.7722502570174524e-08" sigma-stand="5.396155691931008e-07" bound="9.095871254703623e-12" sigma-canonical="8.014259742274426e-08" sigma-bias-instability="3.255333249134391e-08" sigma-total="5.41911126636133e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="9.177595388144726e-08" sigma-stand="7.470742393609543e-06" bound="9.635898715471432e-06" sigma-canonical="9.632184437944867e-06" sigma-bias-instability="5.752836749940928e-08" sigma-total="7.471527571417563e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="1.0827260447370471e-07" sigma-stand="3.1165607824830267e-06" bound="9.084260432089688e-06" sigma-bias-instability="6.786904314426944e-08" sigma-total="3.11917942331121e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="9.564346579903073e-08" sigma-stand="9.039577904273009e-06" bound="1.8343748222592876e-09" sigma-bias-instability="5.995265879573508e-08" sigma-total="9.040282666004837e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.947314854971512e-09" sigma-stand="9.32899629508907e-08" bound="4.685498726927659e-13" sigma-canonical="1.4142039314308929e-08" sigma-bias-instability="5.04776861199304e-09" sigma-total="9.361553134668917e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.114420185717799e-09" sigma-stand="1.0472695195717245e-07" bound="2.1243957908803797e-13" sigma-canonical="1.4141965802159728e-08" sigma-bias-instability="5.194440332514492e-09" sigma-total="1.0503381746283181e-07"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.085650432401355e-09" sigma-stand="1.0454252907297529e-07" bound="3.181979138676762e-13" sigma-canonical="1.4141965775316303e-08" sigma-bias-instability="5.166079095758443e-09" sigma-total="1.0484685927285997e-07"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.1713204894253383e-07" sigma-stand="1.1070530436295574e-05" bound="2.2465046792619008e-09" sigma-canonical="1.2060137492185885e-05" sigma-bias-instability="7.342245186987043e-08" sigma-total="1.1071393539851914e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.0827237299144368e-07" sigma-stand="3.1164985500341166e-06" bound="9.084260411506171e-06" sigma-canonical="8.205766387836228e-06" sigma-bias-instability="6.786889804311895e-08" sigma-total="3.1191172319166746e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="3.7242978077549014e-08" sigma-stand="4.807731281270495e-07" bound="9.672934547987805e-12" sigma-canonical="7.971717351337402e-08" sigma-bias-instability="3.255563784791267e-08" sigma-total="4.833111934363176e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="9.19300410761535e-08" sigma-stand="7.403437409621587e-06" bound="9.10735033402415e-06" sigma-canonical="7.962527696423192e-06" sigma-bias-instability="5.837104215390828e-08" sigma-total="7.404238231526507e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="9.862007001454388e-08" sigma-stand="4.353921307722209e-06" bound="8.58582472719772e-06" sigma-bias-instability="6.261888055404176e-08" sigma-total="4.355488238561665e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="1.0186455422407415e-07" sigma-stand="9.19490042278504e-06" bound="1.2306741633535273e-09" sigma-bias-instability="6.467896800103253e-08" sigma-total="9.195692118663033e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.8347014578936785e-09" sigma-stand="8.23794499746845e-08" bound="2.041058140581434e-13" sigma-canonical="1.4066962834755728e-08" sigma-bias-instability="5.022882628298393e-09" sigma-total="8.273842438149251e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.883784663113595e-09" sigma-stand="9.360377194565739e-08" bound="1.3348296933851967e-13" sigma-canonical="1.406688863037283e-08" sigma-bias-instability="5.079504831224595e-09" sigma-total="9.392596240522086e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.193188468783493e-09" sigma-stand="1.004491468665558e-07" bound="1.1227412722757666e-13" sigma-canonical="1.4066888574378458e-08" sigma-bias-instability="5.303870592739726e-09" sigma-total="1.0077955017211227e-07"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.2474920735578704e-07" sigma-stand="1.1260480809511194e-05" bound="1.507144737664069e-09" sigma-canonical="1.2060070666196215e-05" sigma-bias-instability="7.920959407499054e-08" sigma-total="1.1261450376656609e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="9.86193849930742e-08" sigma-stand="4.354009563868455e-06" bound="8.585824717394549e-06" sigma-canonical="2.925464954731993e-06" sigma-bias-instability="6.26184455991965e-08" sigma-total="4.355576441193937e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="3.720251797015118e-08" sigma-stand="5.434345787226992e-07" bound="5.409065315165885e-12" sigma-canonical="7.851622910021372e-08" sigma-bias-instability="3.255276940816746e-08" sigma-total="5.456783406833904e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.085058045312498e-07" sigma-stand="7.912187361860537e-06" bound="9.292369240098031e-06" sigma-canonical="9.632529649074147e-06" sigma-bias-instability="6.896468604613566e-08" sigma-total="7.913231861049188e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="8.843402896241348e-08" sigma-stand="9.021076689618884e-06" bound="8.761481087540935e-06" sigma-bias-instability="5.6207362147973736e-08" sigma-total="9.021685235310716e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="9.43257373571961e-08" sigma-stand="8.813454707602343e-06" bound="1.2093252502300389e-09" sigma-bias-instability="5.995204493756569e-08" sigma-total="8.814163345172252e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.2591000551729944e-09" sigma-stand="1.0188933221213659e-07" bound="9.351972992716139e-14" sigma-canonical="1.3855052773538738e-08" sigma-bias-instability="5.358681249909986e-09" sigma-total="1.0222195369329397e-07"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.7643773263054815e-09" sigma-stand="1.0224947934172057e-07" bound="3.312204820286366e-13" sigma-canonical="1.3854977369164303e-08" sigma-bias-instability="4.959409159334826e-09" sigma-total="1.0253184778800516e-07"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.863571257144504e-09" sigma-stand="1.035920028322983e-07" bound="2.0005762552292958e-13" sigma-canonical="1.3854977380950454e-08" sigma-bias-instability="5.0829725018719935e-09" sigma-total="1.0388224645313221e-07"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.1553185219123756e-07" sigma-stand="1.0794930520349988e-05" bound="1.4812081350746363e-09" sigma-canonical="1.20605018229211e-05" sigma-bias-instability="7.343033819137114e-08" sigma-total="1.0795798468044005e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="8.843436266126173e-08" sigma-stand="9.021062667103263e-06" bound="8.761481078269929e-06" sigma-canonical="8.204208926087634e-06" sigma-bias-instability="5.620757424203019e-08" sigma-total="9.021671218333424e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9566348202774528e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333318795446174" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.39416934116367586" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0034458915176110313" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.002908879060963357" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170295050626" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
