<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="560d1c1bd8bec628d826ce46b64a842d96723865afeac867c1a63e4baf7770fa">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.034188230333703" noise-sigma="3.539110142564428" condition-number="13.98211748111894" rank="23" n-samples="49440" dof="49417" bias-instability="0.1669062030247715" bias-instability-data="0.1669062030247715" quantisation-floor="1.2180032544837293e-108" adequacy-chi2="21.664369158568267" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>-0.22319730949233918 -0.00441577879573312 0.004924018659212883 -0.0015943398960443695 288689.5621981206 -408210.13003139873 41.95805388779184 2.8747518355131962 -8.130941887383276 -0.03528046780494681 5.721581215289667 0.014992112456418379 0.016744123433417114 2.534443467141369 -10.583154293631242 -0.5036146772999425 13.845351066841989 0.5621554144097622 0.19821583930212802 -6.498352703812761 0.005656217991414732 -0.4889698179554678 0.05524022213704654</coefficients>
      <covariance>
        <row>0.05831259490371692 0.0007419302036443118 -0.00012381911744559402 0.0023891813066256222 0.00012915894930745994 0.00035301088153561757 5.42197254857466e-05 -0.016884176096013465 -0.008545899597624952 0.018209521488611623 -0.018965665439950215 0.00131091593502061 -0.022960875261100314 -2.020070752092224e-05 6.469368738095843e-05 6.0893449959719015e-05 3.815368292388884e-05 -7.47709567281402e-05 -2.7056707250697067e-05 -2.1607263001912317e-05 3.0109228563496672e-06 5.7699696458566895e-05 -5.1712458583018705e-06</row>
        <row>0.0007419302036443118 0.0012077428012544334 0.00010325425452106103 -0.00019962068180364378 5.202704495049954e-05 -1.8472828838561863e-05 3.5906365518764556e-06 -0.0017949315275489156 -0.0003257168560173351 0.004213987965538548 0.0010962955417444578 -0.0035514163845425674 0.0002854198097533209 -2.1099456672826016e-06 6.6631786630261795e-06 5.58471144961222e-06 2.9306120085961052e-06 -7.3777035580727255e-06 -2.541433541024711e-06 -2.335692278597019e-06 1.0981506611093136e-06 5.088368047632587e-06 -3.10375272623334e-07</row>
        <row>-0.00012381911744559402 0.00010325425452106103 0.0021515547351079814 1.3801597533292112e-05 -9.63511411970441e-06 6.898158241431436e-05 5.392519174331e-06 2.1383219649525326e-05 0.008807827340459458 -0.0005978369657411413 0.00045469888273190267 0.0033816143470608595 0.0010427061680145296 -1.8285856135690799e-06 5.355399759283678e-06 5.935381296933731e-06 3.596106545538489e-06 -6.927071006185846e-06 -2.719485005502838e-06 -2.722150592407229e-06 -1.7349644492625284e-07 5.044479881224789e-06 -5.104601479698436e-07</row>
        <row>0.0023891813066256222 -0.00019962068180364378 1.3801597533292112e-05 0.003144399197006768 5.985954178785747e-06 7.693844337938215e-06 8.832407904238655e-06 -0.0007035988971845074 -0.0013584261644822213 0.010911520526929046 -0.0005053526161813657 0.00563216326580493 0.0002626794230109897 -5.37221604521689e-07 2.070242481272242e-06 2.483068975956206e-06 1.7437990774927922e-06 -3.4257341493952385e-06 -1.6687402589524726e-06 -8.067610468805034e-07 -1.4392764283733283e-06 2.8286415620039706e-06 -1.0525047823100565e-06</row>
        <row>0.00012915894930745994 5.202704495049954e-05 -9.63511411970441e-06 5.985954178785747e-06 8.773331246512472 -1.6605451576225183 0.6119430956200259 1.013038788816743e-05 -0.00026679250228653714 8.653582018059099e-05 0.00018566507132646506 -0.00015146306012909767 4.811595680860529e-05 -0.4358543065127098 1.0765470724000206 1.0711074975435606 0.5899632670602207 -1.2630252813592995 -0.530460811381363 -0.40459817720954866 0.08563868697438602 0.9519289022257995 -0.05199740595350036</row>
        <row>0.00035301088153561757 -1.8472828838561863e-05 6.898158241431436e-05 7.693844337938215e-06 -1.6605451576225183 14.782190091222068 1.1033134552285002 -0.00022364832008658065 0.0003813923431103433 0.00011585849492725847 -0.0001713844579055621 -0.00018955469533399447 8.466960804183778e-05 -0.40547211349805257 1.132779559067492 1.2360693363777673 0.8239707359547983 -1.4900871183801752 -0.5024768592777283 -0.6190637469166227 0.04662559417740826 0.9766987148899386 -0.1034553154233139</row>
        <row>5.42197254857466e-05 3.5906365518764556e-06 5.392519174331e-06 8.832407904238655e-06 0.6119430956200259 1.1033134552285002 20.03209009359047 -2.055578927399859e-05 -7.073654913089734e-06 0.0003901382382500455 8.75339795781832e-06 -0.0005110829129580444 1.752031348249812e-05 -0.05687788930178752 0.3070646001049774 0.09572930429559066 0.23860641246016476 -0.3775958013444752 -0.09142788257323965 -0.10370819851436178 -0.22468791763798826 0.2818996055377651 -0.2589904833562887</row>
        <row>-0.016884176096013465 -0.0017949315275489156 2.1383219649525326e-05 -0.0007035988971845074 1.013038788816743e-05 -0.00022364832008658065 -2.055578927399859e-05 0.08471841899337333 0.02302665192451055 -0.05051239528693678 -0.013289733500053158 0.023182119147410193 -0.009609699377305575 1.01041718266343e-05 -3.566155542347273e-05 -2.1345715134295812e-05 -1.205870598768943e-05 3.358109347374018e-05 8.061547896972783e-06 1.1151988750396176e-05 -7.063065507277598e-06 -1.893611798307737e-05 1.9633777643736215e-06</row>
        <row>-0.008545899597624952 -0.0003257168560173351 0.008807827340459458 -0.0013584261644822213 -0.00026679250228653714 0.0003813923431103433 -7.073654913089734e-06 0.02302665192451055 0.7964511419133765 0.2083460718387756 0.034877998800727734 -0.19887290216785716 -0.05607525606071581 -5.898716666707472e-07 -7.487925648102273e-06 1.6325876346823837e-05 -3.47937438682568e-05 -2.0984286520800817e-05 -1.8682765484719508e-05 -1.7579754845040794e-07 5.135008814853171e-06 1.3875761269749968e-05 6.161921986896599e-07</row>
        <row>0.018209521488611623 0.004213987965538548 -0.0005978369657411413 0.010911520526929046 8.653582018059099e-05 0.00011585849492725847 0.0003901382382500455 -0.05051239528693678 0.2083460718387756 1.1962581113652362 0.005855815921610032 -0.1117604438911046 -0.20917313680126656 -1.0048128487019573e-05 3.390782111228824e-05 5.601034482865769e-05 8.257993982943302e-06 -0.00011844067302727106 -3.5875723162985174e-05 -1.148999326473326e-05 1.833824908521742e-06 5.873216038542014e-05 -4.041644409855723e-06</row>
        <row>-0.018965665439950215 0.0010962955417444578 0.00045469888273190267 -0.0005053526161813657 0.00018566507132646506 -0.0001713844579055621 8.75339795781832e-06 -0.013289733500053158 0.034877998800727734 0.005855815921610032 0.19271810833699174 -0.03242597770604037 -0.03677229379122602 -3.3412190263327523e-06 1.1830326583437621e-05 4.315010944806506e-06 5.003057749364635e-06 -8.399820796996938e-06 1.0814491508138446e-06 -1.5495003907936817e-05 3.785308036932001e-06 3.1257345520509443e-06 -7.754762043331782e-07</row>
        <row>0.00131091593502061 -0.0035514163845425674 0.0033816143470608595 0.00563216326580493 -0.00015146306012909767 -0.00018955469533399447 -0.0005110829129580444 0.023182119147410193 -0.19887290216785716 -0.1117604438911046 -0.03242597770604037 1.1603502993289112 -0.01028928174116593 1.6064532178234014e-05 -5.180639580598951e-05 -0.00011250370289163277 -2.2667991491741375e-05 0.00011478306199700578 7.813563618847482e-05 1.9544063194771195e-05 -5.035314455382514e-05 -0.00010037680299794525 1.5113780715041447e-06</row>
        <row>-0.022960875261100314 0.0002854198097533209 0.0010427061680145296 0.0002626794230109897 4.811595680860529e-05 8.466960804183778e-05 1.752031348249812e-05 -0.009609699377305575 -0.05607525606071581 -0.20917313680126656 -0.03677229379122602 -0.01028928174116593 0.31544052504169834 -5.655118218717458e-06 1.875842386346933e-05 9.843322141897173e-06 1.383844658854002e-05 -2.7663525356725088e-06 3.1247491866335485e-07 -5.146160282990268e-06 2.842010432028724e-07 -6.495015905734879e-06 -1.7825739604024547e-06</row>
        <row>-2.020070752092224e-05 -2.1099456672826016e-06 -1.8285856135690799e-06 -5.37221604521689e-07 -0.4358543065127098 -0.40547211349805257 -0.05687788930178752 1.01041718266343e-05 -5.898716666707472e-07 -1.0048128487019573e-05 -3.3412190263327523e-06 1.6064532178234014e-05 -5.655118218717458e-06 0.04802180853070883 -0.10184271440545069 -0.11411903966514796 -0.06168085272508661 0.12578855632296934 0.05695560812140223 0.038193116505534606 -0.0017947432032566855 -0.0964073133187885 0.004829523712707993</row>
        <row>6.469368738095843e-05 6.6631786630261795e-06 5.355399759283678e-06 2.070242481272242e-06 1.0765470724000206 1.132779559067492 0.3070646001049774 -3.566155542347273e-05 -7.487925648102273e-06 3.390782111228824e-05 1.1830326583437621e-05 -5.180639580598951e-05 1.875842386346933e-05 -0.10184271440545069 0.6216357539748985 0.7479605457043667 0.30597042857975265 -0.738351896153973 -0.5508296887815418 -0.13142652768414534 -0.06782962066664361 0.4245716680034944 -0.029094149452971518</row>
        <row>6.0893449959719015e-05 5.58471144961222e-06 5.935381296933731e-06 2.483068975956206e-06 1.0711074975435606 1.2360693363777673 0.09572930429559066 -2.1345715134295812e-05 1.6325876346823837e-05 5.601034482865769e-05 4.315010944806506e-06 -0.00011250370289163277 9.843322141897173e-06 -0.11411903966514796 0.7479605457043667 6.723711945996958 0.7772383610610551 -4.610645666575688 -5.6843261255805215 -0.14296441540012791 -2.52075636356175 3.4769939796264193 -0.08600026422660077</row>
        <row>3.815368292388884e-05 2.9306120085961052e-06 3.596106545538489e-06 1.7437990774927922e-06 0.5899632670602207 0.8239707359547983 0.23860641246016476 -1.205870598768943e-05 -3.47937438682568e-05 8.257993982943302e-06 5.003057749364635e-06 -2.2667991491741375e-05 1.383844658854002e-05 -0.06168085272508661 0.30597042857975265 0.7772383610610551 0.4056499570540145 -0.582525439848953 -0.6314614772880732 -0.07807402065692129 -0.2407444987936719 0.4439281544920603 -0.023095920706788762</row>
        <row>-7.47709567281402e-05 -7.3777035580727255e-06 -6.927071006185846e-06 -3.4257341493952385e-06 -1.2630252813592995 -1.4900871183801752 -0.3775958013444752 3.358109347374018e-05 -2.0984286520800817e-05 -0.00011844067302727106 -8.399820796996938e-06 0.00011478306199700578 -2.7663525356725088e-06 0.12578855632296934 -0.738351896153973 -4.610645666575688 -0.582525439848953 3.95993145414367 3.967759478939012 0.16692698756051055 1.6309523284380187 -2.5874812541691994 0.07556391110103614</row>
        <row>-2.7056707250697067e-05 -2.541433541024711e-06 -2.719485005502838e-06 -1.6687402589524726e-06 -0.530460811381363 -0.5024768592777283 -0.09142788257323965 8.061547896972783e-06 -1.8682765484719508e-05 -3.5875723162985174e-05 1.0814491508138446e-06 7.813563618847482e-05 3.1247491866335485e-07 0.05695560812140223 -0.5508296887815418 -5.6843261255805215 -0.6314614772880732 3.967759478939012 5.20123420450254 0.07346965893067789 2.167459161651123 -2.8863577000289564 0.048079492211483936</row>
        <row>-2.1607263001912317e-05 -2.335692278597019e-06 -2.722150592407229e-06 -8.067610468805034e-07 -0.40459817720954866 -0.6190637469166227 -0.10370819851436178 1.1151988750396176e-05 -1.7579754845040794e-07 -1.148999326473326e-05 -1.5495003907936817e-05 1.9544063194771195e-05 -5.146160282990268e-06 0.038193116505534606 -0.13142652768414534 -0.14296441540012791 -0.07807402065692129 0.16692698756051055 0.07346965893067789 0.08631425329820624 -0.004452431459029397 -0.11673355702538464 0.009732188108012546</row>
        <row>3.0109228563496672e-06 1.0981506611093136e-06 -1.7349644492625284e-07 -1.4392764283733283e-06 0.08563868697438602 0.04662559417740826 -0.22468791763798826 -7.063065507277598e-06 5.135008814853171e-06 1.833824908521742e-06 3.785308036932001e-06 -5.035314455382514e-05 2.842010432028724e-07 -0.0017947432032566855 -0.06782962066664361 -2.52075636356175 -0.2407444987936719 1.6309523284380187 2.167459161651123 -0.004452431459029397 1.4118023721345736 -1.3774796776615368 0.024289932660432917</row>
        <row>5.7699696458566895e-05 5.088368047632587e-06 5.044479881224789e-06 2.8286415620039706e-06 0.9519289022257995 0.9766987148899386 0.2818996055377651 -1.893611798307737e-05 1.3875761269749968e-05 5.873216038542014e-05 3.1257345520509443e-06 -0.00010037680299794525 -6.495015905734879e-06 -0.0964073133187885 0.4245716680034944 3.4769939796264193 0.4439281544920603 -2.5874812541691994 -2.8863577000289564 -0.11673355702538464 -1.3774796776615368 2.2661062269541516 -0.06669975281523192</row>
        <row>-5.1712458583018705e-06 -3.10375272623334e-07 -5.104601479698436e-07 -1.0525047823100565e-06 -0.05199740595350036 -0.1034553154233139 -0.2589904833562887 1.9633777643736215e-06 6.161921986896599e-07 -4.041644409855723e-06 -7.754762043331782e-07 1.5113780715041447e-06 -1.7825739604024547e-06 0.004829523712707993 -0.029094149452971518 -0.08600026422660077 -0.023095920706788762 0.07556391110103614 0.048079492211483936 0.009732188108012546 0.024289932660432917 -0.06669975281523192 0.06744524941039418</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="29.98264194386494" rms-held-out="31.887904092100943" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="27.954754649347098" rms-held-out="35.11297565253729" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.0332497481003475" rms-held-out="4.399337687723606" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.3059171600893684" rms="3.4027467300457634" flagged="false"/>
        <position-residual position="S02" samples="500" mean="0.2042479373355387" rms="3.681404788923086" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.04136059703393258" rms="3.588184317867046" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.31502980057324237" rms="3.7051720304527342" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.23352256187840936" rms="3.582920147994679" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.3553647380268856" rms="3.5465741352794096" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.013034000827950365" rms="3.546611606192258" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.3581466817136765" rms="3.5421277568182825" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.02738382959920216" rms="3.500749330375357" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.4698306079746999" rms="3.3912004954278174" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.02372083316626039" rms="3.567271601367928" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.5072740451681206" rms="3.2975553000520303" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.20188455888640888" rms="3.7198523324342814" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.25422518539634353" rms="3.824040591428104" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.09177835709743931" rms="3.49134977721103" flagged="false"/>
        <position-residual position="S16" samples="500" mean="0.15366862244142254" rms="3.4360672353030353" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.1611873185451671" rms="3.484233251615019" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.05037215982462229" rms="3.718131433191327" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.03714972506783276" rms="3.524282069028047" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.1904097437147989" rms="3.609786679362305" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.2815443344242823" rms="3.4472643084403045" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.13123324065468367" rms="3.493470790410695" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.07920729046220387" rms="3.609212905172314" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.10001514404577705" rms="3.459702159007115" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.4340779895283049" rms="3.486982511208054" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.0950270788889611" rms="3.6542262145529203" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.667826150835026" rms="3.876506705142228" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.758589935314376" rms="3.949385691683731" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.3089373690309003" rms="4.077259207693703" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.084492415538989" rms="4.070522230262786" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.2733886279165745" rms="3.908811868545215" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.2837604656815529" rms="3.8374989550982224" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.6840405046677915" rms="3.738377016196459" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.6088818144344259" rms="3.6289564254232634" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.990527075715363" rms="4.0724766626559195" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.5606740957009606" rms="3.9271815946716897" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.8974730814807117" rms="4.140483455046837" flagged="false"/>
        <position-residual position="D014" samples="150" mean="2.4988602069206536" rms="4.545704716139239" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.4725158081855625" rms="3.9186437355756922" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.7909052233444527" rms="3.534160778876509" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.3817899943096563" rms="3.624021595260021" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.13021262639085762" rms="3.56267462962332" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-1.0809436392155476" rms="3.573103392168311" flagged="false"/>
        <position-residual position="D020" samples="300" mean="0.7415845916839316" rms="3.5139309348541357" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-3.237762250006199" rms="4.868231298574619" flagged="false"/>
        <position-residual position="D022" samples="150" mean="3.5029733672272414" rms="4.9915931488056104" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.882739089429379" rms="11.477217684285124" flagged="false"/>
        <position-residual position="D024" samples="90" mean="10.992363437078893" rms="11.525351791392154" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.759944979159627" rms="4.055766190837831" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.6701266455929726" rms="3.847981730158088" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-5.139604966214392" rms="6.102079873145628" flagged="false"/>
        <position-residual position="D028" samples="300" mean="4.8574228726211" rms="6.045907790933716" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-8.05405981943477" rms="8.797227716232078" flagged="false"/>
        <position-residual position="D030" samples="150" mean="8.804316702997312" rms="9.520821299830384" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.15159100620076" rms="9.951976159651569" flagged="false"/>
        <position-residual position="D032" samples="90" mean="8.316271144198254" rms="8.973459431406738" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.8821632874736967" rms="3.583559089967985" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.9981180003996339" rms="3.67753664818049" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.7318310120889464" rms="4.506454515125667" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.4751227189524627" rms="4.551679099972856" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.992714169553878" rms="6.234291129593888" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.2491015642899725" rms="6.404933584970985" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.743214115147964" rms="10.45083249831729" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.15607523916242" rms="10.71584309759496" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.0599684032180399" rms="3.613823634991222" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.2897531274969332" rms="3.781509837115888" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.6351692501453314" rms="5.064154615255244" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.401218807911576" rms="4.98181916115551" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.687795570116776" rms="7.585967581107122" flagged="false"/>
        <position-residual position="D046" samples="150" mean="6.690405607569247" rms="7.5998885203701905" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.629560618666517" rms="10.326686732262797" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.971178212906239" rms="9.731879087297862" flagged="false"/>
        <position-residual position="D049" samples="900" mean="-0.6792758541378134" rms="3.5924570652663936" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.9616857116197934" rms="3.7216872133959447" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7604374847433064" rms="3.973362433913595" flagged="false"/>
        <position-residual position="D052" samples="300" mean="2.0126161252264865" rms="4.152217635098351" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-2.709591215098044" rms="4.572001648656957" flagged="false"/>
        <position-residual position="D054" samples="150" mean="2.6443228313000873" rms="4.726294009086907" flagged="false"/>
        <position-residual position="D055" samples="90" mean="1.5559270672383718" rms="3.819378814686735" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.727489631564822" rms="3.513431375526876" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.06098984516575001" rms="3.5023009672602843" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.10615251204581" rms="3.6714404427001113" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.6438182935817167" rms="3.5746756254721617" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.5818270311574452" rms="3.773518843901145" flagged="false"/>
        <position-residual position="D061" samples="150" mean="0.7381581496447325" rms="3.4714685283311537" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.5107723753899336" rms="3.4104982877783603" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.5451170261949301" rms="4.0446305192258" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.016400901833549142" rms="3.5505876551032185" flagged="false"/>
        <position-residual position="D065" samples="900" mean="0.08908548786712345" rms="3.502383476738359" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.4862431506771827" rms="3.7057390779130284" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.4235893850272987" rms="3.580236255647101" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5300192697613966" rms="3.6233316290279247" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.6722015669802204" rms="3.773453347736958" flagged="false"/>
        <position-residual position="D070" samples="150" mean="0.32443149079335853" rms="3.7065745214032653" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.40707240207120776" rms="3.63523425998564" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.0415880645159632" rms="3.266074431494688" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.44400829572987277" rms="3.6219538102034075" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.649345480982447" rms="3.6117411281664635" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.1534942074795254" rms="3.5700634397637816" flagged="false"/>
        <position-residual position="D076" samples="300" mean="0.7970560166868381" rms="3.575173629830732" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-1.0127902842359617" rms="3.3933820720956334" flagged="false"/>
        <position-residual position="D078" samples="150" mean="1.174943532445468" rms="3.809385139832234" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.9021227969788015" rms="3.625888063803967" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.07195033493917435" rms="3.0144432259698863" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.7534556438113214" rms="3.7370165497967203" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.48638567953094025" rms="3.616111829600453" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.9484933765925234" rms="3.7289205906937517" flagged="false"/>
        <position-residual position="D084" samples="300" mean="1.6346845230582403" rms="4.14083266396515" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-1.4787862142547965" rms="3.945951919922255" flagged="false"/>
        <position-residual position="D086" samples="150" mean="1.1922336093266495" rms="3.29920554144273" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.030754782492294908" rms="3.2271960570033964" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-1.175662945403019" rms="3.406777118275621" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.45970666978973895" rms="3.5957703965317793" flagged="false"/>
        <position-residual position="D090" samples="900" mean="-0.37171877559740096" rms="3.570089609114677" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-0.5774261276819743" rms="3.505621090666909" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.4853124766959809" rms="3.5317943279708084" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.5106138050323352" rms="3.8287404030365275" flagged="false"/>
        <position-residual position="D094" samples="150" mean="1.327427459997125" rms="3.8352730273309517" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.4125095484778285" rms="3.556990206289513" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.3456459816079587" rms="3.232252033120302" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6169369076487783" rms="3.570153471361607" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.8985543354137917" rms="3.5943478329619034" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-1.9872073835431365" rms="4.080432025475562" flagged="false"/>
        <position-residual position="D100" samples="300" mean="1.9124000007286668" rms="4.236407876222868" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-2.2367623631143942" rms="4.685034765859131" flagged="false"/>
        <position-residual position="D102" samples="150" mean="2.2069379110762384" rms="4.540929258756946" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.8278562341874931" rms="3.6221034171182076" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-1.1379680596874095" rms="3.9333091941892606" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="4.464149979883643e-07" sigma="4.829820661758043e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000913048805665e-06" sigma="1.5150991314854876e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-6.744706704615706e-05" sigma="6.070208095551084e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="8.39199390400649e-05" sigma="8.95187379769171e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="1.3140391090311245e-08" sigma="8.342086979974354e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.1763347240644253e-09" sigma="1.0074324740012434e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.333345352474482e-09" sigma="9.438706933602722e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="0.00010278542998642948" sigma="1.0964322727579587e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552489934778385" sigma="6.070163621228916e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.102284857918159" noise-sigma="3.5677372612058558" condition-number="13.98211748111894" rank="23" n-samples="49440" dof="49417" bias-instability="0.13149723436271885" bias-instability-data="0.13149723436271885" quantisation-floor="2.1956307129929953e-110" adequacy-chi2="22.564422553181004" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>0.23599944209056423 0.0019625426426729967 -0.0038805767160340343 0.013501363153737648 288652.6149574444 -47.59427907643944 408290.8445445652 -2.3844745168701786 0.006359533811310455 -6.73281717855356 0.029378167664879957 0.01464127441321491 -4.822542964112707 2.2803223289777215 0.10027104034547038 7.68021302385066 -0.9844986012917416 1.1496650863439404 12.33833540652669 0.0975374548548042 0.39111754113212455 -1.0472153841034313 5.585875347349989</coefficients>
      <covariance>
        <row>0.07347021987326433 0.004559745933246856 0.0010633981085840711 0.001922759487504076 -0.00019267616817105664 0.0001417387624105463 -0.0001345739260953901 -0.01898531401552193 0.005455285610218335 0.026200002933886937 -0.01879538522885928 -0.002306762155387131 -0.021977972876900325 -4.290386255251958e-05 -1.3740038879233028e-05 9.732134412145896e-05 0.00013771455414200476 -0.00015762745643789936 -6.566217975514987e-05 -1.3432634031579601e-05 -4.965808330932244e-05 0.00014409307773348515 7.132101972180079e-07</row>
        <row>0.004559745933246856 0.0027230954179879095 -6.0063491683330526e-06 -0.00026597243695126565 1.2447514407326937e-05 1.4545796393673564e-05 2.3185392529239682e-05 0.0013842872796293389 0.0013467544409033712 0.0048620082280544505 0.0020787934793930953 -0.0037846216310072492 -0.0011634086565875657 -5.662199270793873e-06 -1.5489521993999804e-06 1.1365515746031081e-05 1.4578004067561875e-05 -1.7180298827396186e-05 -8.51806042323257e-06 -1.3642179568094816e-06 -5.9776524342753785e-06 1.6452873073826855e-05 -1.272562085200298e-08</row>
        <row>0.0010633981085840711 -6.0063491683330526e-06 0.0026752645241377546 1.3219013181054776e-08 -1.1915926218201765e-06 1.1655977320994984e-05 4.268880913823479e-06 -0.0002638519323523648 0.008374891930791443 -0.0013468157776502653 0.00039989136946364716 0.003542904201459494 0.0003382726639782876 -1.2877010888943902e-06 -1.320054266377097e-06 3.7158952724343886e-06 4.3237862988553585e-06 -6.039074284930794e-06 -2.398893361959557e-06 -1.2225989219201232e-06 -1.6399974432285148e-06 4.005244590621278e-06 -1.2444068787574694e-07</row>
        <row>0.001922759487504076 -0.00026597243695126565 1.3219013181054856e-08 0.0023030224317272426 2.784723819534933e-05 8.796850144017184e-06 5.726154197012584e-05 -0.001110567739504508 -0.0016934506174383314 0.008720649389746517 -5.737435427817334e-05 0.004112524994811677 -0.000378003213404453 -2.4521852495072526e-06 -6.770898607411997e-07 4.7219461468708955e-06 8.186112739690038e-06 -1.0011807376023113e-05 -4.255408954115524e-06 -8.098608208364026e-07 -3.657416311538722e-06 8.357523244661056e-06 -8.910072070919267e-07</row>
        <row>-0.00019267616817105664 1.2447514407326937e-05 -1.1915926218201765e-06 2.784723819534933e-05 6.302161176099993 -0.8465483189208284 5.44256984703743 -5.892829796325349e-05 -7.342927807047382e-06 -0.00015773099023655735 -7.151658465594939e-06 3.798623751383583e-05 -0.0001727788178347265 0.06617130585667502 0.0801807616545359 -0.4234637867760176 -0.9008220331584359 0.8355881094612274 0.1530612457248289 0.08181964850397556 0.3153009021337302 -0.7547333735218659 0.05213266462718662</row>
        <row>0.0001417387624105463 1.4545796393673564e-05 1.1655977320994984e-05 8.796850144017184e-06 -0.8465483189208284 20.433699092257633 0.05185553913454758 1.2959501218440844e-05 -0.0002574935225360229 -8.703747852843444e-06 -4.298731269557552e-07 -0.00045177178812416045 2.6329728458298902e-05 -0.3345233827284662 -0.26869772663118985 0.7423060024881725 1.0848240750130045 -1.2209606941619702 -0.49456211821104445 -0.29186616027069584 -0.3986943307194486 0.9446347749156884 -0.004271648139372413</row>
        <row>-0.0001345739260953901 2.3185392529239682e-05 4.268880913823479e-06 5.726154197012584e-05 5.44256984703743 0.05185553913454758 10.087781003813385 -8.891528800554461e-05 -2.638732638687705e-06 -0.0002245871034850018 -1.9166825594404567e-05 2.0266530097689803e-05 -0.00020242008297288085 0.01904597524118261 -0.004666530439884907 -0.1403795360049345 0.13202239270416735 -0.08783769124882049 0.03639965800004807 -0.004054324730628281 -0.20910576433146486 0.08341089106392156 -0.17800526546331755</row>
        <row>-0.01898531401552193 0.0013842872796293389 -0.0002638519323523648 -0.001110567739504508 -5.892829796325349e-05 1.2959501218440844e-05 -8.891528800554461e-05 0.25801405150608125 -0.05073372701075595 -0.1786658904634726 -0.0750379651137114 0.10295122425503503 -0.011237601976173487 -1.5014061575991716e-05 1.8799152104797695e-06 -1.9676287056805184e-06 1.1143268536864433e-05 -1.380000516979971e-05 6.033833401794229e-06 -1.232717845328216e-06 2.6230903011882634e-06 4.20767681369289e-06 8.673083665547905e-07</row>
        <row>0.005455285610218335 0.0013467544409033712 0.008374891930791443 -0.0016934506174383314 -7.342927807047382e-06 -0.0002574935225360229 -2.638732638687705e-06 -0.05073372701075595 0.6705764319913108 0.1541886557408587 0.002381569224301153 -0.24325625965880543 -0.024654007736813335 -9.849968126749573e-07 -4.543065691153541e-05 1.5303189849341982e-05 1.071127904934643e-05 -4.854448085002644e-05 -2.7857924649948877e-05 -3.546185239192891e-06 -5.576347546916803e-06 3.059035203900108e-05 1.9623606697872472e-06</row>
        <row>0.026200002933886937 0.0048620082280544505 -0.0013468157776502653 0.008720649389746517 -0.00015773099023655735 -8.703747852843444e-06 -0.0002245871034850018 -0.1786658904634726 0.1541886557408587 1.1087829903115534 0.023068115400056186 -0.2136510767043438 -0.15489805384201236 6.422946980137026e-06 -1.0277471405089941e-05 -2.334152671246984e-05 -3.6589726069476613e-06 -1.979762390152101e-05 -8.132128753934e-05 9.374392074482654e-07 -1.6078960823567973e-05 3.720997704241402e-05 3.998501889514337e-06</row>
        <row>-0.01879538522885928 0.0020787934793930953 0.00039989136946364716 -5.737435427817334e-05 -7.151658465594939e-06 -4.298731269557552e-07 -1.9166825594404567e-05 -0.0750379651137114 0.002381569224301153 0.023068115400056186 0.2701589580318713 -0.06907244112965033 -0.02926491118946976 2.015151795044902e-06 9.638058393798348e-08 -2.9773869669556776e-06 -1.5377588391684295e-05 1.1002020965058007e-05 5.1494974999158806e-06 1.1182685342763383e-07 -1.1874006713425434e-05 -3.7554184833495064e-06 1.1898912882677215e-06</row>
        <row>-0.002306762155387131 -0.0037846216310072492 0.003542904201459494 0.004112524994811677 3.798623751383583e-05 -0.00045177178812416045 2.0266530097689803e-05 0.10295122425503503 -0.24325625965880543 -0.2136510767043438 -0.06907244112965033 1.151018565327346 -0.00797391062736754 1.2237782956320771e-05 1.694492743285533e-05 -7.343718604089709e-05 -4.5756502648503346e-05 3.833061390930327e-05 8.234718056193559e-05 2.8619523005164958e-06 2.46349934609354e-05 -0.00015215438820396398 3.2026849850244353e-07</row>
        <row>-0.021977972876900325 -0.0011634086565875657 0.0003382726639782876 -0.000378003213404453 -0.0001727788178347265 2.6329728458298902e-05 -0.00020242008297288085 -0.011237601976173487 -0.024654007736813335 -0.15489805384201236 -0.02926491118946976 -0.00797391062736754 0.22412944767826365 -7.430225117511388e-06 -7.475194366961448e-07 2.0282962862529383e-05 2.8009429723392774e-05 -2.0577846261578686e-05 -1.2397202780727799e-05 -2.5821171344908784e-06 -1.0253327696652232e-05 2.134883046335973e-05 -1.244664682890832e-05</row>
        <row>-4.290386255251958e-05 -5.662199270793873e-06 -1.2877010888943902e-06 -2.4521852495072526e-06 0.06617130585667502 -0.3345233827284662 0.01904597524118261 -1.5014061575991716e-05 -9.849968126749573e-07 6.422946980137026e-06 2.015151795044902e-06 1.2237782956320771e-05 -7.430225117511388e-06 0.15941816222497 0.031559860571821724 -0.30333692072588136 -0.35322231906925017 0.418736010388962 0.20854949816377247 0.0314408740791656 0.15558595773091152 -0.3872160290435119 -0.0021434693531426374</row>
        <row>-1.3740038879233028e-05 -1.5489521993999804e-06 -1.320054266377097e-06 -6.770898607411997e-07 0.0801807616545359 -0.26869772663118985 -0.004666530439884907 1.8799152104797695e-06 -4.543065691153541e-05 -1.0277471405089941e-05 9.638058393798348e-08 1.694492743285533e-05 -7.475194366961448e-07 0.031559860571821724 0.25135272906227624 0.1554442091780853 -0.10244962042888171 -0.11013679236210967 -0.17888367064217173 -0.012004508191735744 0.03761389565778272 -0.04870737383107061 0.0003960743033407469</row>
        <row>9.732134412145896e-05 1.1365515746031083e-05 3.7158952724343886e-06 4.7219461468708955e-06 -0.4234637867760176 0.7423060024881725 -0.1403795360049345 -1.9676287056805184e-06 1.5303189849341982e-05 -2.334152671246984e-05 -2.9773869669556776e-06 -7.343718604089709e-05 2.0282962862529383e-05 -0.30333692072588136 0.1554442091780853 5.467876851658099 1.1453249899863072 -3.8830374791635163 -4.5494125280280935 -0.11022074321662621 -2.2090650842611637 3.3296676013304785 -0.03692535959482019</row>
        <row>0.00013771455414200476 1.4578004067561875e-05 4.3237862988553585e-06 8.186112739690038e-06 -0.9008220331584359 1.0848240750130045 0.13202239270416735 1.1143268536864433e-05 1.071127904934643e-05 -3.6589726069476613e-06 -1.5377588391684295e-05 -4.5756502648503346e-05 2.8009429723392774e-05 -0.35322231906925017 -0.10244962042888171 1.1453249899863072 1.288282884583931 -1.4191983377202513 -0.8707957212252776 -0.10270428447086653 -0.6173787960919993 1.3166015313467452 -0.01284054995224102</row>
        <row>-0.00015762745643789936 -1.7180298827396186e-05 -6.039074284930794e-06 -1.0011807376023113e-05 0.8355881094612274 -1.2209606941619702 -0.08783769124882049 -1.380000516979971e-05 -4.854448085002644e-05 -1.979762390152101e-05 1.1002020965058007e-05 3.833061390930327e-05 -2.0577846261578686e-05 0.418736010388962 -0.11013679236210967 -3.8830374791635163 -1.4191983377202513 3.875336409434535 3.2453192183179675 0.1554993730113092 1.5789109749486756 -2.9790866911081233 0.03440000511444942</row>
        <row>-6.566217975514987e-05 -8.51806042323257e-06 -2.398893361959557e-06 -4.255408954115524e-06 0.1530612457248289 -0.49456211821104445 0.03639965800004807 6.033833401794229e-06 -2.7857924649948877e-05 -8.132128753934e-05 5.1494974999158806e-06 8.234718056193559e-05 -1.2397202780727799e-05 0.20854949816377247 -0.17888367064217173 -4.5494125280280935 -0.8707957212252776 3.2453192183179675 4.079385576336079 0.08655357957482213 1.7879949941736688 -2.7154850300905466 0.022366441809056763</row>
        <row>-1.3432634031579601e-05 -1.3642179568094816e-06 -1.2225989219201232e-06 -8.098608208364026e-07 0.08181964850397556 -0.29186616027069584 -0.004054324730628281 -1.232717845328216e-06 -3.546185239192891e-06 9.374392074482654e-07 1.1182685342763383e-07 2.8619523005164958e-06 -2.5821171344908784e-06 0.0314408740791656 -0.012004508191735744 -0.11022074321662621 -0.10270428447086653 0.1554993730113092 0.08655357957482213 0.07013814967935886 0.03760307324296114 -0.12664896421807367 0.0003381656397010252</row>
        <row>-4.965808330932244e-05 -5.9776524342753785e-06 -1.6399974432285148e-06 -3.657416311538722e-06 0.3153009021337302 -0.3986943307194486 -0.20910576433146486 2.6230903011882634e-06 -5.576347546916803e-06 -1.6078960823567973e-05 -1.1874006713425434e-05 2.46349934609354e-05 -1.0253327696652232e-05 0.15558595773091152 0.03761389565778272 -2.2090650842611637 -0.6173787960919993 1.5789109749486756 1.7879949941736688 0.03760307324296114 1.2960883594118728 -1.5412493274134986 0.021710223130606523</row>
        <row>0.00014409307773348515 1.6452873073826855e-05 4.005244590621278e-06 8.357523244661056e-06 -0.7547333735218659 0.9446347749156884 0.08341089106392156 4.20767681369289e-06 3.059035203900108e-05 3.720997704241402e-05 -3.7554184833495064e-06 -0.00015215438820396398 2.134883046335973e-05 -0.3872160290435119 -0.04870737383107061 3.3296676013304785 1.3166015313467452 -2.9790866911081233 -2.7154850300905466 -0.12664896421807367 -1.5412493274134986 2.891133587483759 -0.03402658659209927</row>
        <row>7.132101972180079e-07 -1.272562085200298e-08 -1.2444068787574694e-07 -8.910072070919267e-07 0.05213266462718662 -0.004271648139372413 -0.17800526546331755 8.673083665547905e-07 1.9623606697872472e-06 3.998501889514337e-06 1.1898912882677215e-06 3.2026849850244353e-07 -1.244664682890832e-05 -0.0021434693531426374 0.0003960743033407469 -0.03692535959482019 -0.01284054995224102 0.03440000511444942 0.022366441809056763 0.0003381656397010252 0.021710223130606523 -0.03402658659209927 0.0448924198930827</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="26.641258000680793" rms-held-out="28.184178915285127" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="24.807430270667766" rms-held-out="30.556998823316878" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.1013305342169915" rms-held-out="4.49928924562155" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.023354783028494808" rms="3.4761054998216516" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.16477113454780223" rms="3.383880838147254" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.3391969702322837" rms="3.860084271698589" flagged="false"/>
        <position-residual position="S04" samples="500" mean="-0.1566771285281625" rms="3.6541898859533597" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.06664639966761143" rms="3.6370616907867626" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.1413217383915928" rms="3.411895050223853" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.21680414584805208" rms="3.475446451559411" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.010772267565116067" rms="3.5607151025810095" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.027432086450460247" rms="3.733716180880252" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.05529921761860379" rms="3.3834322814960003" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.30787275048033" rms="3.7269185167492407" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.006858561799457874" rms="3.5280338773699373" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.02212612591575258" rms="3.55625274206545" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.04930034953691376" rms="3.6368137874332334" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.2805690372163774" rms="3.492054264275474" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.20285743002602175" rms="3.626239806868372" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.07539182696790192" rms="3.5912070293389586" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.10269241807633023" rms="3.506093229326677" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.44391297662751583" rms="3.404056804875372" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.10278642413659256" rms="3.451690172797492" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.12608583116853822" rms="3.585540633826577" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.5106912673816488" rms="3.5596771722418685" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.17939070137973268" rms="3.693250197825964" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.11078527329706134" rms="3.401402266239548" flagged="false"/>
        <position-residual position="D001" samples="900" mean="1.2952577901742188" rms="3.838010065421037" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.086613447027048" rms="3.6663887345935042" flagged="false"/>
        <position-residual position="D003" samples="300" mean="2.9577856729738414" rms="4.3616981927956076" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-3.4390672121662647" rms="4.871969547308868" flagged="false"/>
        <position-residual position="D005" samples="150" mean="4.255727733136155" rms="5.427025927920035" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-4.433842458296567" rms="5.83279011359681" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.6931523081148043" rms="3.5785758156615333" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.7911860798485577" rms="3.8136858705491443" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.7626406421477441" rms="3.5721136760106993" flagged="false"/>
        <position-residual position="D010" samples="900" mean="1.1632736523606582" rms="3.8151562908894125" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-3.119444631913211" rms="4.730493546410203" flagged="false"/>
        <position-residual position="D012" samples="300" mean="2.9028707583784126" rms="4.624204490128373" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-3.754237820627168" rms="5.283509307277292" flagged="false"/>
        <position-residual position="D014" samples="150" mean="3.7929240480298176" rms="5.290481745407309" flagged="false"/>
        <position-residual position="D015" samples="90" mean="1.7869139306712896" rms="4.059815109399959" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.734771661926061" rms="3.525626042877017" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.7987477127326059" rms="3.6068116888803106" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.7346990286181168" rms="3.572417859692783" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.604857770988751" rms="4.259773798683321" flagged="false"/>
        <position-residual position="D020" samples="300" mean="1.751278226687873" rms="4.051260642045152" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-4.775028165707212" rms="5.989550699090787" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.108031968277174" rms="6.199312199822907" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.14255974388385" rms="10.753295143639935" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.717094442740319" rms="10.325994438211175" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.3826351357508067" rms="3.7573864820850496" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.2994786238462357" rms="3.8214915448246534" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.841582051110386" rms="4.988538249035971" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.7689634540564185" rms="5.15095322021899" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-7.101386336401077" rms="7.769817480614282" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.8355832019679355" rms="7.637241409970753" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-8.945391985907662" rms="9.602986804824575" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.150558836946118" rms="10.014988582279711" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-1.121566961024655" rms="3.5850007710847716" flagged="false"/>
        <position-residual position="D034" samples="900" mean="1.2926907821092755" rms="3.7405364077375274" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.5412101224064827" rms="4.318563232453978" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.602160408801865" rms="4.306612512169087" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-5.940620788373053" rms="6.789255225104242" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.5493187280371785" rms="6.712466127981803" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.96592545742169" rms="10.534534605174048" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.422124007716775" rms="10.0533140107363" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.3192459550045896" rms="3.7882675964794994" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.4223511726013385" rms="3.6737983351536223" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-2.7225507480907254" rms="4.4986449157470645" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.2549766661250032" rms="4.833990380449155" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.1808615463087335" rms="7.086819003506954" flagged="false"/>
        <position-residual position="D046" samples="150" mean="5.757661494892091" rms="7.021553571641889" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.312900178134441" rms="10.015813011469277" flagged="false"/>
        <position-residual position="D048" samples="90" mean="9.835376841248944" rms="10.409455415851806" flagged="false"/>
        <position-residual position="D049" samples="900" mean="-0.23149770847521722" rms="3.584095587714103" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.6480177947087213" rms="3.6815207364325446" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7265252505312674" rms="3.830061432099131" flagged="false"/>
        <position-residual position="D052" samples="300" mean="1.9667952784511726" rms="4.261671395806479" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-1.6319281373289414" rms="3.946965568553267" flagged="false"/>
        <position-residual position="D054" samples="150" mean="1.6786042181774974" rms="4.007102591831483" flagged="false"/>
        <position-residual position="D055" samples="90" mean="0.8847961417632177" rms="3.745827745492818" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.648120527388528" rms="3.557313760157425" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.03227276619873" rms="3.707635945603305" flagged="false"/>
        <position-residual position="D058" samples="900" mean="1.0355240834032884" rms="3.6760513845487295" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.774357006244827" rms="4.528738636999987" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.3082502609759104" rms="4.962762476406994" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-3.6063087949878536" rms="5.0055559296757055" flagged="false"/>
        <position-residual position="D062" samples="150" mean="4.001951921847649" rms="5.359945318945857" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.343949137139134" rms="4.192083353147774" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.9631705104839057" rms="4.135432916490761" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.10574057439225726" rms="3.4349874569233876" flagged="false"/>
        <position-residual position="D066" samples="900" mean="-0.14045919006457552" rms="3.572418282773166" flagged="false"/>
        <position-residual position="D067" samples="300" mean="0.7043745616683736" rms="3.7662916126631436" flagged="false"/>
        <position-residual position="D068" samples="300" mean="-0.17250407143728808" rms="3.466544781689005" flagged="false"/>
        <position-residual position="D069" samples="150" mean="0.38416350225452334" rms="3.7412594296333888" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.8238059027353302" rms="3.753013129500874" flagged="false"/>
        <position-residual position="D071" samples="90" mean="-0.28237297548912466" rms="3.7029708774825147" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.2317370562814176" rms="3.448868519186567" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.883170020810212" rms="3.6480547615455894" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6390728913684143" rms="3.583681292976639" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.853318119130563" rms="4.059259313235002" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.898805386503227" rms="4.115595531980329" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.1837052145274356" rms="3.9750461556809555" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.4944564882898703" rms="4.119472543568021" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.2344259953824803" rms="3.8310983861965404" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8025551019236445" rms="3.3621898958550327" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.1766585374425631" rms="3.6281579218553057" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.5929332697123755" rms="3.671907471978261" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.654518656374421" rms="3.525645315459458" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.2316576326265931" rms="3.4260970605045027" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.4600846514804289" rms="3.5212661435198975" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.22722378396429121" rms="3.252905438820494" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.12225794140249491" rms="3.6778713092196185" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.21264930232428014" rms="3.5095379492405674" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.7719140074041206" rms="3.7921986185645657" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.2529448494024109" rms="3.65337236686831" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.5600687974365428" rms="3.8860817448227607" flagged="false"/>
        <position-residual position="D092" samples="300" mean="2.0992993994732387" rms="4.138675280929177" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.2314625412691385" rms="4.228874002248784" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.3296173330163583" rms="4.179973776959468" flagged="false"/>
        <position-residual position="D095" samples="90" mean="1.201532628852874" rms="3.469743127678512" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.7800019793212414" rms="4.055905935547702" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-1.2406627922391635" rms="3.8242296779943588" flagged="false"/>
        <position-residual position="D098" samples="900" mean="1.107057131430338" rms="3.664517685804977" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-3.2949556428939104" rms="4.611167510506473" flagged="false"/>
        <position-residual position="D100" samples="300" mean="3.6403814044751925" rms="5.22699290349458" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-4.519106949068373" rms="5.716452464673509" flagged="false"/>
        <position-residual position="D102" samples="150" mean="4.8420970945153385" rms="6.110151477409538" flagged="false"/>
        <position-residual position="D103" samples="90" mean="1.8698092633276246" rms="3.916897614731227" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-2.147901071875822" rms="3.8021851385750964" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.7197835533819425e-07" sigma="5.420842343498831e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9999130131717586e-06" sigma="1.4942483649322768e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="8.608796753284069e-05" sigma="3.1193101658561045e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-9.518441857389167e-05" sigma="9.040317867165333e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-2.4312723032338022e-08" sigma="9.363962585267918e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="3.2695644702932648e-09" sigma="1.0505655923479583e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.4245015532981272e-08" sigma="1.0486939351462901e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57067975724773" sigma="1.1071436649807282e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.955402529224777" sigma="3.119247976509264e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.011496300689585" noise-sigma="3.5221351296824897" condition-number="13.98211748111894" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.2977898095603672e-107" adequacy-chi2="19.170294400446526" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>-0.26551823312686906 0.0004859570415485741 -0.006861785855320607 0.000823318846211459 288622.3774667266 408268.8599056852 -33.78151961887148 1.8965296546311996 5.40391116470232 -0.008043105481465338 3.8283259324640517 -0.056992623134360654 -0.010537001758347172 -2.6218142579233454 -11.057689610893362 -0.6195982199424137 -16.981858246587333 0.7211710705721569 0.3072559809403649 -7.906054442908504 0.0792548754172835 -0.8143331689420306 0.10950074675960461</coefficients>
      <covariance>
        <row>0.05839423668983941 0.0008960929369538839 0.0016574340746768857 0.0018201726258610532 8.051604568154595e-05 -0.00020787441594496321 0.00012005371538960206 -0.018098005391185546 0.023029698163591364 0.01597731491563325 -0.019546783232258808 -0.003432792544013203 -0.02193106870216539 -1.5301230410736268e-05 -6.97222565286512e-05 5.630762476835074e-05 3.911471881106896e-05 -7.351973978379951e-05 -2.8624489613456965e-05 8.469831623327361e-06 -4.342955373460693e-06 7.750791249302019e-05 -1.1402339967245507e-05</row>
        <row>0.0008960929369538839 0.0012441619579373025 -0.00016948428662751748 -0.00017850168381758352 4.595570271416273e-05 3.0099770925670836e-05 9.700062026005134e-06 -0.002619919566315318 0.005255619872960104 0.0064299086077252475 0.0007724454221822079 -0.00646642358178476 0.0004972984717134081 -1.6583876235276265e-06 -6.68372448698104e-06 5.410141735848746e-06 3.238602394018706e-06 -6.7087021101183975e-06 -3.165332651148725e-06 1.0167295367018821e-06 -3.9772796447184487e-07 7.335195077106602e-06 -8.881348542178713e-07</row>
        <row>0.0016574340746768857 -0.00016948428662751748 0.0021845835727542775 3.645758976831473e-05 2.722447069317086e-05 5.2517246325180683e-05 -3.3414473418603203e-06 -0.0006500361814752283 0.008330434828528965 -0.0030443724024969312 -0.0005279034159081362 0.004283322969452826 0.0008871107664849378 4.0947411625238043e-07 1.1844826797619197e-06 -1.917614942376755e-06 -7.889607410973781e-07 2.467114780089397e-06 1.171937335704665e-06 -7.537322579043934e-07 3.566946018007375e-07 -3.1754593680221223e-06 3.1860257133430174e-07</row>
        <row>0.0018201726258610532 -0.00017850168381758352 3.645758976831473e-05 0.0030269644595018203 8.542249115441072e-06 -2.44501397944339e-07 1.1785334010217493e-05 -8.325182213542412e-05 -0.0019216277096481668 0.007563015006522313 -0.00017907682908254797 0.004927990405733742 0.0004933398793159342 -5.411347544147729e-07 -3.0710587201702887e-06 1.7479473986594554e-06 1.8780651692825088e-06 -2.7581272032760133e-06 -8.240708886253497e-07 4.312459244907577e-07 -7.658966283598646e-07 3.2766060850085924e-06 -1.3421540955947358e-06</row>
        <row>8.051604568154595e-05 4.595570271416273e-05 2.722447069317086e-05 8.542249115441072e-06 7.600280983436431 4.179178425386409 1.6181718928665976 4.541699444851352e-06 0.00021685018964245667 1.2478608530592185e-05 0.00014296956593569656 -1.627241277724348e-07 5.748258182302338e-05 -0.32525592336655346 -1.0481286940914496 0.9221144019972063 0.5107102036873815 -1.1917478930785042 -0.5530949741954421 0.16830390733917672 -0.03251493040904212 1.2826328293500762 -0.1472035061053197</row>
        <row>-0.00020787441594496321 3.0099770925670836e-05 5.2517246325180683e-05 -2.44501397944339e-07 4.179178425386409 10.846960832949518 -1.1938276726114414 0.00012289803777262945 0.00026580171692710506 2.4993273803705453e-06 0.00010327204748750724 -5.2607461899061635e-06 -6.0705260510728944e-05 0.16753152782298203 0.5203057608626004 -0.5832427583014794 -0.36500535725071637 0.7627709486682882 0.31843143788932793 -0.24770498592077272 0.046721713061649156 -0.9636765807819552 0.1136521343791475</row>
        <row>0.00012005371538960206 9.700062026005134e-06 -3.3414473418603203e-06 1.1785334010217493e-05 1.6181718928665976 -1.1938276726114414 21.1390385266744 -3.838107601856325e-05 1.4442162628262368e-05 0.00024211125914394403 3.663782530761659e-05 0.0003421430337158413 5.3318466791616265e-05 -0.1520230337331997 -0.8500970042268627 0.5318991459652903 0.5336209231674448 -0.9352430135252398 -0.33694723001613014 0.1133832229302846 -0.2832098951560623 1.0042131120703492 -0.36319199988269785</row>
        <row>-0.018098005391185546 -0.002619919566315318 -0.0006500361814752283 -8.325182213542412e-05 4.541699444851352e-06 0.00012289803777262945 -3.838107601856325e-05 0.09317491669307712 -0.06960170044964935 -0.07288519340315575 -0.011004717356237795 0.058420656104363096 -0.0114083570834749 7.003606734282795e-06 3.0029028283375665e-05 -1.9210433054899897e-05 -1.4187987099304132e-05 2.158621768940531e-05 1.0290759907539256e-05 -4.773777395256975e-06 2.7821158227550706e-06 -2.610217798568804e-05 3.6616898495504545e-06</row>
        <row>0.023029698163591364 0.005255619872960104 0.008330434828528965 -0.0019216277096481668 0.00021685018964245667 0.00026580171692710506 1.4442162628262368e-05 -0.06960170044964935 0.7908729495043043 0.2287798267727057 -0.059588038008974345 -0.1727023977996707 -0.05686838210599646 -2.6956029597008117e-06 -2.5238643407152946e-05 1.1574793783336894e-05 2.6591494557252278e-05 -9.430656417832422e-06 -6.709176179761092e-06 1.6696777836060758e-07 -4.56178386013065e-06 1.379430196197544e-05 -1.247218811638166e-06</row>
        <row>0.01597731491563325 0.0064299086077252475 -0.0030443724024969312 0.007563015006522313 1.2478608530592185e-05 2.4993273803705453e-06 0.00024211125914394403 -0.07288519340315575 0.2287798267727057 1.1575478907156524 0.009475294228465969 -0.39287334459148876 -0.1684903639059421 -1.44879042190886e-06 -5.435880095813199e-06 5.509000095917095e-06 3.510063566824242e-06 2.5262411725340097e-05 -1.3395611652934342e-05 1.4145140223214266e-06 -1.508849055328159e-05 1.2765253445606725e-05 -1.2371004734099005e-06</row>
        <row>-0.019546783232258808 0.0007724454221822079 -0.0005279034159081362 -0.00017907682908254797 0.00014296956593569656 0.00010327204748750724 3.663782530761659e-05 -0.011004717356237795 -0.059588038008974345 0.009475294228465969 0.19440510290146149 -0.028980238405634923 -0.035182007073247396 -4.540217128152317e-06 -2.050744266838741e-05 1.2215022587218445e-05 8.511167323733865e-06 -1.7192991987219077e-05 -3.6971814869181735e-06 1.0456480625523165e-05 -2.3754256089112303e-06 1.9672887310396752e-05 -3.232374438163469e-06</row>
        <row>-0.003432792544013203 -0.00646642358178476 0.004283322969452826 0.004927990405733742 -1.627241277724348e-07 -5.2607461899061635e-06 0.0003421430337158413 0.058420656104363096 -0.1727023977996707 -0.39287334459148876 -0.028980238405634923 1.172148330525461 -0.0005210302735791514 2.311507100963421e-07 -8.69860425737793e-07 -4.315867113822372e-06 -2.4565020299713526e-07 -1.8920409263129444e-05 1.4396456825088192e-05 -1.8378420031071653e-06 2.9439545017136867e-05 -1.0958578718333952e-05 -1.2484247302459378e-06</row>
        <row>-0.02193106870216539 0.0004972984717134081 0.0008871107664849378 0.0004933398793159342 5.748258182302338e-05 -6.0705260510728944e-05 5.3318466791616265e-05 -0.0114083570834749 -0.05686838210599646 -0.1684903639059421 -0.035182007073247396 -0.0005210302735791514 0.3064670297310431 -6.7956229283888795e-06 -3.039105820043026e-05 2.851733802008974e-05 1.8743226259118026e-05 -3.495864625654644e-05 -1.7329015823860424e-05 2.9632035873817356e-06 -3.907061176265121e-06 3.891136155947197e-05 -5.357657375459645e-06</row>
        <row>-1.5301230410736268e-05 -1.6583876235276265e-06 4.0947411625238043e-07 -5.411347544147729e-07 -0.32525592336655346 0.16753152782298203 -0.1520230337331997 7.003606734282795e-06 -2.6956029597008117e-06 -1.44879042190886e-06 -4.540217128152317e-06 2.311507100963421e-07 -6.7956229283888795e-06 0.037521263803811045 0.09896280970723084 -0.09996815123915467 -0.05427573501915983 0.11898499046493125 0.059061937674754525 -0.015964376709234344 0.009358993335110631 -0.12760171584854027 0.01382216125914843</row>
        <row>-6.97222565286512e-05 -6.68372448698104e-06 1.1844826797619197e-06 -3.0710587201702887e-06 -1.0481286940914496 0.5203057608626004 -0.8500970042268627 3.0029028283375665e-05 -2.5238643407152946e-05 -5.435880095813199e-06 -2.050744266838741e-05 -8.69860425737793e-07 -3.039105820043026e-05 0.09896280970723084 0.7717814862236428 -0.3094725471950885 -0.37497630328440174 0.35853639866607645 0.09514035328703882 -0.0736027107789995 0.11155376462049221 -0.6083229990189608 0.08027975846698382</row>
        <row>5.630762476835074e-05 5.410141735848746e-06 -1.917614942376755e-06 1.7479473986594554e-06 0.9221144019972063 -0.5832427583014794 0.5318991459652903 -1.9210433054899897e-05 1.1574793783336894e-05 5.509000095917095e-06 1.2215022587218445e-05 -4.315867113822372e-06 2.851733802008974e-05 -0.09996815123915467 -0.3094725471950885 5.412866149281894 0.6501669912637695 -3.5054530570679683 -4.3843856205120115 0.029051799023530257 -2.223026507026108 3.3327610688602514 -0.12730838661782737</row>
        <row>3.911471881106896e-05 3.238602394018706e-06 -7.889607410973781e-07 1.8780651692825088e-06 0.5107102036873815 -0.36500535725071637 0.5336209231674448 -1.4187987099304132e-05 2.6591494557252278e-05 3.510063566824242e-06 8.511167323733865e-06 -2.4565020299713526e-07 1.8743226259118026e-05 -0.05427573501915983 -0.37497630328440174 0.6501669912637695 0.43045968971831633 -0.4851446320659987 -0.5073951142176559 0.0342845357911739 -0.2662306976094907 0.5785582897835314 -0.050984524199159297</row>
        <row>-7.351973978379951e-05 -6.7087021101183975e-06 2.467114780089397e-06 -2.7581272032760133e-06 -1.1917478930785042 0.7627709486682882 -0.9352430135252398 2.158621768940531e-05 -9.430656417832422e-06 2.5262411725340097e-05 -1.7192991987219077e-05 -1.8920409263129444e-05 -3.495864625654644e-05 0.11898499046493125 0.35853639866607645 -3.5054530570679683 -0.4851446320659987 3.0718250231360815 2.8551603791264397 -0.04606475533359668 1.163885633372967 -2.3554683349528687 0.1282379136068747</row>
        <row>-2.8624489613456965e-05 -3.165332651148725e-06 1.171937335704665e-06 -8.240708886253496e-07 -0.5530949741954421 0.31843143788932793 -0.33694723001613014 1.0290759907539256e-05 -6.709176179761092e-06 -1.3395611652934342e-05 -3.6971814869181735e-06 1.4396456825088192e-05 -1.7329015823860424e-05 0.059061937674754525 0.09514035328703882 -4.3843856205120115 -0.5073951142176559 2.8551603791264397 3.890545026561371 -0.004185130496386352 1.849476794636333 -2.6733093381004274 0.07128763685092862</row>
        <row>8.469831623327361e-06 1.0167295367018821e-06 -7.537322579043934e-07 4.312459244907577e-07 0.16830390733917672 -0.24770498592077272 0.1133832229302846 -4.773777395256975e-06 1.6696777836060758e-07 1.4145140223214266e-06 1.0456480625523165e-05 -1.8378420031071653e-06 2.9632035873817356e-06 -0.015964376709234344 -0.0736027107789995 0.029051799023530257 0.0342845357911739 -0.04606475533359668 -0.004185130496386352 0.05105328182125121 -0.004460824157782849 0.06671596396983394 -0.010786584168960124</row>
        <row>-4.342955373460693e-06 -3.9772796447184487e-07 3.566946018007375e-07 -7.658966283598646e-07 -0.03251493040904212 0.046721713061649156 -0.2832098951560623 2.7821158227550706e-06 -4.56178386013065e-06 -1.508849055328159e-05 -2.3754256089112303e-06 2.9439545017136867e-05 -3.907061176265121e-06 0.009358993335110631 0.11155376462049221 -2.223026507026108 -0.2662306976094907 1.163885633372967 1.849476794636333 -0.004460824157782849 1.4113087955338526 -1.4240264619945318 0.029655539307928948</row>
        <row>7.750791249302019e-05 7.335195077106602e-06 -3.1754593680221223e-06 3.2766060850085924e-06 1.2826328293500762 -0.9636765807819552 1.0042131120703492 -2.610217798568804e-05 1.379430196197544e-05 1.2765253445606725e-05 1.9672887310396752e-05 -1.0958578718333952e-05 3.891136155947197e-05 -0.12760171584854027 -0.6083229990189608 3.3327610688602514 0.5785582897835314 -2.3554683349528687 -2.6733093381004274 0.06671596396983394 -1.4240264619945318 2.665229911826154 -0.13496828319237236</row>
        <row>-1.1402339967245507e-05 -8.881348542178713e-07 3.1860257133430174e-07 -1.3421540955947358e-06 -0.1472035061053197 0.1136521343791475 -0.36319199988269785 3.6616898495504545e-06 -1.247218811638166e-06 -1.2371004734099005e-06 -3.232374438163469e-06 -1.2484247302459378e-06 -5.357657375459645e-06 0.01382216125914843 0.08027975846698382 -0.12730838661782737 -0.050984524199159297 0.1282379136068747 0.07128763685092862 -0.010786584168960124 0.029655539307928948 -0.13496828319237236 0.07728629306871926</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="35.19999599264146" rms-held-out="37.278627354699516" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="34.346771758095755" rms-held-out="41.73073458836027" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.010563097327669" rms-held-out="4.385738666849468" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.21950898989486234" rms="3.5958960213894806" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.10889621672151151" rms="3.570976671166623" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.15873658913985977" rms="3.573549118835751" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.031141782831897835" rms="3.363054238432372" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.16152746265138163" rms="3.6747891260847316" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.05610531651963224" rms="3.4796125943187652" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.19029986332679272" rms="3.3498229860669038" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.2319326295664368" rms="3.3288725936355084" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.037119058195948185" rms="3.442112988337452" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.07967879722531279" rms="3.597331331796847" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.05429574193017572" rms="3.7030862841138017" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.12490639622836142" rms="3.402911342926637" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.2672593366187428" rms="3.571905871241555" flagged="false"/>
        <position-residual position="S14" samples="500" mean="-0.1612847645892579" rms="3.473438753640057" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.07208259941718964" rms="3.372182068207282" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.11005716502230811" rms="3.44462023735168" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.035047528312853515" rms="3.6455688622272433" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.21861689404084572" rms="3.5915703176131837" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.16177576118462333" rms="3.5898935077390326" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.1786548665816845" rms="3.3297774041748385" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.09118777883208296" rms="3.604194113946739" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.03158044032094409" rms="3.80570589039811" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.009988931590866557" rms="3.7406544586147388" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.0716184134256963" rms="3.474716275775853" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.7191146465047495" rms="3.6777744078650723" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.5635929741401924" rms="3.5323543345910693" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.8898961570230313" rms="4.242386457401855" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.2874990198761225" rms="3.787789537793675" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.1208651558263227" rms="4.227235192879549" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.364013324957341" rms="3.9553721170517537" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.7641537343151867" rms="3.577900088362894" flagged="false"/>
        <position-residual position="D008" samples="90" mean="0.8693426173413172" rms="3.579963649499713" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.5648550456680823" rms="3.7146945358396666" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.4870607135089813" rms="3.4992377476782575" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.3955602357164025" rms="3.741568325713721" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.2727926901425235" rms="3.986614687345048" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.502339726430364" rms="3.659751453432134" flagged="false"/>
        <position-residual position="D014" samples="150" mean="1.7377875855891034" rms="3.569347665752373" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.620760781224817" rms="3.6207911429831845" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.0762097405968234" rms="3.8470218219645727" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.3725918855925556" rms="3.7456748020146238" flagged="false"/>
        <position-residual position="D018" samples="900" mean="1.324304180627223" rms="3.736515868320382" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-4.093933820200618" rms="5.440015305231019" flagged="false"/>
        <position-residual position="D020" samples="300" mean="3.8493593820021488" rms="5.329494768359946" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-6.827272837865166" rms="7.694076402283035" flagged="false"/>
        <position-residual position="D022" samples="150" mean="6.809397341567092" rms="7.682453721979468" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-9.346043213037774" rms="9.801497791612217" flagged="false"/>
        <position-residual position="D024" samples="90" mean="8.940096073783934" rms="9.538076157437583" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.7463003779121209" rms="3.5268399466125446" flagged="false"/>
        <position-residual position="D026" samples="900" mean="0.41744799181469716" rms="3.7253288005276595" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-2.245788058731705" rms="4.293740255469908" flagged="false"/>
        <position-residual position="D028" samples="300" mean="2.3561853800783865" rms="4.091616865729063" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-4.296124009648338" rms="5.482984886184262" flagged="false"/>
        <position-residual position="D030" samples="150" mean="5.031072426354513" rms="6.091083252282995" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-10.220123943174258" rms="10.85902074342193" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.933514462318271" rms="10.76265636255779" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.43243133230250486" rms="3.5283043627889206" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.5162660739505416" rms="3.6199100196053173" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.9759866365424656" rms="3.994000389732137" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.643658533704894" rms="3.9168456591528704" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.605700233008349" rms="6.078034721844783" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.615905863365356" rms="5.892865757950073" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.489370774029567" rms="11.180261015442673" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.87471809294648" rms="10.51738747395182" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.096185742962744" rms="3.5839908883764293" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.6273372993346236" rms="3.816671042882793" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.9731973487194168" rms="5.057082188341076" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.273818826684401" rms="5.423972685557526" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.2841503991268155" rms="8.021838179364714" flagged="false"/>
        <position-residual position="D046" samples="150" mean="7.75423286246852" rms="8.442632801685226" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.000581335665075" rms="9.81900551994449" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.835312060640561" rms="9.523852698554558" flagged="false"/>
        <position-residual position="D049" samples="900" mean="0.34713477434706874" rms="3.5135167764201096" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.5313966066169087" rms="3.562577261665283" flagged="false"/>
        <position-residual position="D051" samples="300" mean="1.1641822935198434" rms="3.497198103076517" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-1.0327997780404985" rms="4.064812049820681" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.2197990922722965" rms="3.641774979183647" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.0010335702681914" rms="4.026572938066471" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.6455069135408849" rms="3.4178733015096867" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.3605383282992989" rms="3.655199040473163" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.4371408641745802" rms="3.8058719995909747" flagged="false"/>
        <position-residual position="D058" samples="900" mean="0.9119113202432345" rms="3.6502708535854715" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.7471821881918004" rms="4.433445136915315" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.1547391275817063" rms="4.58110890201665" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-4.090355062333401" rms="5.2385593142803675" flagged="false"/>
        <position-residual position="D062" samples="150" mean="3.8956497159670107" rms="5.076149358904976" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.7485924455104396" rms="4.038693295094603" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.6810059254639782" rms="4.16374701552784" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.0032171173952519894" rms="3.5725615618777047" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.23291903307836037" rms="3.605360911471771" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.29726760188350454" rms="3.6748074510639204" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5489641608146485" rms="3.4077648299498433" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.5127961982507259" rms="3.832388446646301" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.21585865528322756" rms="3.962096886122608" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.30522571061737835" rms="3.673639038149869" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.11985435942187905" rms="2.672478434568496" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-1.0727090183499968" rms="3.6227573555197217" flagged="false"/>
        <position-residual position="D074" samples="900" mean="1.0824727680737851" rms="3.7693226773537414" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-2.5756937257247046" rms="4.306603842074314" flagged="false"/>
        <position-residual position="D076" samples="300" mean="2.1483656856580637" rms="4.129189780604349" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-3.393425752292387" rms="4.722479111418732" flagged="false"/>
        <position-residual position="D078" samples="150" mean="3.713829588610679" rms="4.952083848810537" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.653379058581777" rms="3.6606207676866918" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-1.3519317619502544" rms="3.790823864220069" flagged="false"/>
        <position-residual position="D081" samples="900" mean="0.13670183383510448" rms="3.495477372071465" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.30227467411896214" rms="3.532490747409951" flagged="false"/>
        <position-residual position="D083" samples="300" mean="0.36689353053225204" rms="3.3759695030635104" flagged="false"/>
        <position-residual position="D084" samples="300" mean="-0.14164738036924973" rms="3.5465932498952317" flagged="false"/>
        <position-residual position="D085" samples="150" mean="0.7302761300234124" rms="3.454342572064868" flagged="false"/>
        <position-residual position="D086" samples="150" mean="-0.45184922020416707" rms="3.4763014685996922" flagged="false"/>
        <position-residual position="D087" samples="90" mean="-0.32203207607381046" rms="3.5255281507089737" flagged="false"/>
        <position-residual position="D088" samples="90" mean="0.15367757761850953" rms="3.7797688625570345" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.6135718294353865" rms="3.631829742131081" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.7462019332342607" rms="3.6221356544978276" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.5539518845325802" rms="3.662575145097937" flagged="false"/>
        <position-residual position="D092" samples="300" mean="1.935321409298922" rms="3.8901145432823814" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.1386787778756116" rms="3.7676423289746603" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.56871051521739" rms="4.190107296781335" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.9233446206490044" rms="3.3753573915798043" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-1.0989530705846846" rms="3.5864733385217646" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6483768150501419" rms="3.6253089505045444" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.19998841496999376" rms="3.6179045072798517" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-0.942589643294923" rms="3.9045502085586077" flagged="false"/>
        <position-residual position="D100" samples="300" mean="0.836088185897097" rms="3.531372628642854" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-1.1887507288483903" rms="3.867775974356177" flagged="false"/>
        <position-residual position="D102" samples="150" mean="1.230284368735738" rms="3.7548730996283197" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.7402457094285637" rms="3.32222896163552" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-0.2991720847785473" rms="3.4735619159586393" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="5.310509748873172e-07" sigma="4.833111934363178e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000546427015886e-06" sigma="1.48088810506332e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.00011008664803760996" sigma="4.3554882385616675e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="6.756488561215626e-05" sigma="9.195692118663028e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="1.0644403764247051e-08" sigma="8.273842438149256e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-7.3283097950555906e-09" sigma="9.392596240522093e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-4.999548814958978e-09" sigma="1.007795501721123e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.1416753969064146" sigma="1.1261450376656609e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554265263162456" sigma="4.35557644119394e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="4.71238898038469" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="3.9562258180741767" noise-sigma="3.5186187663218207" condition-number="13.98211748111894" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="2.1156519648518632e-107" adequacy-chi2="12.870013483817663" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>0.14553323302646115 0.0043581654500898116 0.007612197706612844 0.0024808560411357494 288729.0280992262 32.537416884951405 -408247.4066066951 -3.341698448589676 0.0017713919189423707 9.501878266748015 -0.01979690377831031 0.0021811217146337205 -6.690315696393713 2.2069196463962344 -0.00050154074969339 -9.783024934400737 0.21540444823987773 0.27285600387616615 13.284599343788063 0.013396533746896765 -0.39062739042621286 -0.20932577967726917 -6.108159413876383</coefficients>
      <covariance>
        <row>0.07445026420367944 0.004192960127600421 0.0015160556021339548 0.0007409143887236803 0.00020116046287511568 1.377575920705522e-05 0.0002314328383119861 -0.01865038565663704 0.009215884673046152 0.004515771365773767 -0.0187620497963947 -0.005152205478811836 -0.021256832452811996 1.3354929490803825e-06 -1.9552274562752607e-06 2.4353374641414393e-05 -1.2675872073177475e-05 -1.6784876847894167e-05 7.141694121896335e-07 -1.3298896709603505e-06 1.9135949221712827e-05 1.6557818789205627e-05 -1.3490163644224366e-05</row>
        <row>0.004192960127600421 0.002785940872669105 -7.69452900577595e-05 -9.974136393744373e-05 6.558664300916605e-05 7.057990806131616e-07 -5.1258529648110556e-05 0.0015522991066142843 0.001246034041588569 0.004183241190369603 0.002378178610541499 -0.0056385040934813935 -0.0007540132130185063 -9.48691015104605e-07 -3.055926207070511e-07 2.2102909136250936e-06 -1.2263060639847985e-06 -1.2041374453545833e-06 -8.614446778226876e-07 -5.741278045099018e-08 1.108587372031004e-06 1.3408495352455897e-06 -4.831980033713143e-07</row>
        <row>0.0015160556021339548 -7.69452900577595e-05 0.002768483315917684 4.846044394245052e-05 5.68851559348107e-06 5.88897668527809e-06 1.8572096820994823e-06 -0.0002729730341632185 0.009627011457025332 -0.00299971294273287 0.00024959981702277813 0.005591990011877132 0.000155118810813488 2.335277264862e-08 -9.675946553497842e-07 -3.392479302975536e-07 -3.551541340824042e-07 5.414656042256022e-07 8.464558356937505e-07 -7.415622621194792e-07 6.66296652832111e-07 -6.369914533031774e-07 -5.528965780307544e-08</row>
        <row>0.0007409143887236803 -9.974136393744373e-05 4.846044394245052e-05 0.0023849482393156277 -4.2495540793005e-05 -8.832674976047936e-07 4.800017953326164e-05 -0.0005591799464505521 0.0003047630029234825 0.009805296943521804 0.00017166464297305826 0.004210754097201129 0.00017353934295795834 3.042612091524535e-07 2.1306846299237892e-07 -3.0476853409684685e-06 6.435968687407508e-07 1.065389037220369e-06 1.5999465650600482e-06 1.214758972485897e-07 -1.6034727314512003e-06 -8.291558708024697e-07 -3.2743957310973207e-07</row>
        <row>0.00020116046287511568 6.558664300916605e-05 5.68851559348107e-06 -4.2495540793005e-05 23.146117612298543 0.6159640075618716 0.6717522886259505 -0.0005272290568614828 1.910207630578358e-05 0.0005268869430904205 0.00022079282713371548 -2.52610429661335e-05 4.780328926034453e-05 -0.16248956532174635 -0.05813840566124816 1.9188575416910154 -1.115368335251578 -1.1777222659366187 -0.3755488269268388 -0.05630345665432636 1.5018538046387602 1.1223154571675589 -0.6225919931245673</row>
        <row>1.377575920705522e-05 7.057990806131616e-07 5.88897668527809e-06 -8.832674976047936e-07 0.6159640075618716 19.424742831817227 0.31775800037588714 -2.194958079582807e-05 -0.00038227574704822597 8.343162916830034e-06 1.0685934751276596e-05 0.0005703675884768837 1.2083213671514602e-05 0.018361454410352404 -0.1737103769910336 0.0947287876308213 -0.02649384911330122 -0.07613303229746875 0.0012576321304647866 -0.19686216821429173 0.06811109975156557 -0.13404031181612117 -0.02948966539399003</row>
        <row>0.0002314328383119861 -5.1258529648110556e-05 1.8572096820994823e-06 4.800017953326164e-05 0.6717522886259505 0.31775800037588714 12.86075808166106 -6.797619335728858e-05 3.0304009182878938e-06 -0.00021609025641474583 9.878115369880461e-05 5.121627304180867e-06 0.00037533546705724067 0.029114368759482798 -0.029949542622744848 0.5417531332597595 -0.35466332300212755 -0.44735309590851896 -0.05275015727804643 -0.02922503892556061 0.4018970985394043 0.41847957416273274 -0.4402378837919959</row>
        <row>-0.01865038565663704 0.0015522991066142843 -0.0002729730341632185 -0.0005591799464505521 -0.0005272290568614828 -2.194958079582807e-05 -6.797619335728858e-05 0.25755740725481924 -0.051677302847341636 -0.14453155692224393 -0.07836946220740648 0.11936764535984275 -0.013892226774363773 -1.514934394383919e-05 5.807379954569346e-06 -3.139640269118735e-05 2.4092899274596282e-05 2.3118978765607853e-05 -1.5606196621032062e-06 2.0697934575088812e-06 -3.884352015232629e-05 -2.6144605328459364e-05 1.661540819441819e-05</row>
        <row>0.009215884673046152 0.001246034041588569 0.009627011457025332 0.0003047630029234825 1.910207630578358e-05 -0.00038227574704822597 3.0304009182878938e-06 -0.051677302847341636 0.7080925799683504 0.2690509899286717 -0.011269622134556451 -0.10722983429512115 -0.04151480354649294 2.9201586856505916e-06 -5.521271599939695e-05 -1.8272654150616156e-05 6.443949425682055e-07 5.979235666907488e-05 1.9021477874116817e-05 -3.024112975560964e-06 -1.4395522639604923e-06 -1.2064808053244491e-05 -2.8997144753999254e-06</row>
        <row>0.004515771365773767 0.004183241190369603 -0.00299971294273287 0.009805296943521804 0.0005268869430904205 8.343162916830034e-06 -0.00021609025641474583 -0.14453155692224393 0.2690509899286717 1.48598409583604 0.046557332848943436 -0.4158267627146079 -0.0923944242989402 9.704394920429736e-06 -1.9193743981058923e-05 -4.4720857403631043e-05 -1.4440481736410786e-05 1.3123814151289973e-06 6.816543490295909e-05 -6.793334871074086e-07 7.642375780244442e-06 2.154386568323161e-05 -2.1943434479638143e-05</row>
        <row>-0.0187620497963947 0.002378178610541499 0.00024959981702277813 0.00017166464297305826 0.00022079282713371548 1.0685934751276596e-05 9.878115369880461e-05 -0.07836946220740648 -0.011269622134556451 0.046557332848943436 0.2739661014132826 -0.06931021036937263 -0.03262841785255829 2.426777437992872e-06 -4.0814041094161445e-07 1.7793193789526483e-05 -2.858197265969808e-05 -8.958090979527892e-06 2.6931286733009434e-06 -1.0316607486811923e-06 3.2137799692671045e-05 8.399611488371618e-06 -9.95353415947533e-06</row>
        <row>-0.005152205478811836 -0.0056385040934813935 0.005591990011877132 0.004210754097201129 -2.52610429661335e-05 0.0005703675884768837 5.121627304180867e-06 0.11936764535984275 -0.10722983429512115 -0.4158267627146079 -0.06931021036937263 1.2459497169987381 0.0008100493957206242 -4.458105324315189e-06 1.1143151799136058e-05 6.215447634532415e-07 3.2765072423411316e-06 -7.171238118717858e-05 6.902126569153169e-06 3.6041527096805907e-07 1.6435964245373493e-07 4.9288558759861486e-05 -1.3984619583398789e-06</row>
        <row>-0.021256832452811996 -0.0007540132130185063 0.000155118810813488 0.00017353934295795834 4.780328926034453e-05 1.2083213671514602e-05 0.00037533546705724067 -0.013892226774363773 -0.04151480354649294 -0.0923944242989402 -0.03262841785255829 0.0008100493957206242 0.21980205045163434 8.821900546306302e-07 1.7725480545660594e-06 3.6106296796108736e-05 -1.1664116209484534e-05 -1.8594679652178695e-05 -2.6775925502597916e-05 -1.1726111482828008e-06 1.992420736934261e-05 1.391096710139228e-05 7.518906705977931e-06</row>
        <row>1.3354929490803825e-06 -9.48691015104605e-07 2.335277264862e-08 3.042612091524535e-07 -0.16248956532174635 0.018361454410352404 0.029114368759482798 -1.514934394383919e-05 2.9201586856505916e-06 9.704394920429736e-06 2.426777437992872e-06 -4.458105324315189e-06 8.821900546306302e-07 0.052175923384709055 -0.0017640298165111034 -0.06749731892142953 -0.016145818230769084 0.03286265102631576 0.05315092283306726 -0.001912110658620422 0.03282761905275558 -0.034858962649486194 -0.003121455226783027</row>
        <row>-1.9552274562752607e-06 -3.055926207070511e-07 -9.675946553497842e-07 2.1306846299237892e-07 -0.05813840566124816 -0.1737103769910336 -0.029949542622744848 5.807379954569346e-06 -5.521271599939695e-05 -1.9193743981058923e-05 -4.0814041094161445e-07 1.1143151799136058e-05 1.7725480545660594e-06 -0.0017640298165111034 0.2424150117832242 0.21653908400098462 0.002481950315590317 -0.21843278479645475 -0.22567573329039958 -0.020975231047443945 -0.006462368056884288 0.053118393329862526 0.0027851011680022487</row>
        <row>2.4353374641414393e-05 2.2102909136250936e-06 -3.392479302975536e-07 -3.0476853409684685e-06 1.9188575416910154 0.0947287876308213 0.5417531332597595 -3.139640269118735e-05 -1.8272654150616156e-05 -4.4720857403631043e-05 1.7793193789526483e-05 6.215447634532416e-07 3.6106296796108736e-05 -0.06749731892142953 0.21653908400098462 7.154594104301848 0.33036767956953333 -4.5316912641016005 -5.56931037298177 -0.049016325341538956 -2.9377334291261668 3.8625207684506906 -0.1013956461834346</row>
        <row>-1.2675872073177475e-05 -1.2263060639847985e-06 -3.551541340824042e-07 6.435968687407508e-07 -1.115368335251578 -0.02649384911330122 -0.35466332300212755 2.4092899274596282e-05 6.443949425682055e-07 -1.4440481736410786e-05 -2.858197265969808e-05 3.2765072423411316e-06 -1.1664116209484534e-05 -0.016145818230769084 0.002481950315590317 0.33036767956953333 0.2873230524586138 -0.15347147552724974 -0.3750206307595344 0.002326281403088825 -0.3018274417221027 0.15572057797105104 0.03316300211489199</row>
        <row>-1.6784876847894167e-05 -1.2041374453545833e-06 5.414656042256022e-07 1.065389037220369e-06 -1.1777222659366187 -0.07613303229746875 -0.44735309590851896 2.3118978765607853e-05 5.979235666907488e-05 1.3123814151289973e-06 -8.958090979527892e-06 -7.171238118717858e-05 -1.8594679652178695e-05 0.03286265102631576 -0.21843278479645475 -4.5316912641016005 -0.15347147552724974 3.6066209034314367 3.7266724262324997 0.047082213981330584 1.6962593754290207 -2.4648175344471395 0.06837700970094734</row>
        <row>7.141694121896335e-07 -8.614446778226876e-07 8.464558356937505e-07 1.5999465650600482e-06 -0.3755488269268388 0.001257632130464786 -0.05275015727804643 -1.5606196621032062e-06 1.9021477874116817e-05 6.816543490295909e-05 2.6931286733009434e-06 6.902126569153169e-06 -2.6775925502597916e-05 0.05315092283306726 -0.22567573329039958 -5.56931037298177 -0.3750206307595344 3.7266724262324997 4.880009643657752 0.03969874282431573 2.4408822619107324 -3.0669367527736338 0.030648158178058542</row>
        <row>-1.3298896709603505e-06 -5.741278045099018e-08 -7.415622621194792e-07 1.214758972485897e-07 -0.05630345665432636 -0.19686216821429173 -0.02922503892556061 2.0697934575088812e-06 -3.024112975560964e-06 -6.793334871074086e-07 -1.0316607486811923e-06 3.6041527096805907e-07 -1.1726111482828008e-06 -0.001912110658620422 -0.020975231047443945 -0.049016325341538956 0.002326281403088825 0.047082213981330584 0.03969874282431573 0.06116096679381687 -0.006505509548804557 -0.024692980430234993 0.0027165146790172</row>
        <row>1.9135949221712827e-05 1.108587372031004e-06 6.66296652832111e-07 -1.6034727314512003e-06 1.5018538046387602 0.06811109975156557 0.4018970985394043 -3.884352015232629e-05 -1.4395522639604923e-06 7.642375780244442e-06 3.2137799692671045e-05 1.643596424537349e-07 1.992420736934261e-05 0.03282761905275558 -0.006462368056884288 -2.9377334291261668 -0.3018274417221027 1.6962593754290207 2.4408822619107324 -0.006505509548804557 1.9457479052630988 -1.7028141679876334 -0.03603813140553371</row>
        <row>1.6557818789205627e-05 1.3408495352455897e-06 -6.369914533031774e-07 -8.291558708024697e-07 1.1223154571675589 -0.13404031181612117 0.41847957416273274 -2.6144605328459364e-05 -1.2064808053244491e-05 2.154386568323161e-05 8.399611488371618e-06 4.9288558759861486e-05 1.391096710139228e-05 -0.034858962649486194 0.053118393329862526 3.8625207684506906 0.15572057797105104 -2.4648175344471395 -3.0669367527736338 -0.024692980430234993 -1.7028141679876334 2.4813555742514306 -0.06569401957632429</row>
        <row>-1.3490163644224366e-05 -4.831980033713143e-07 -5.528965780307544e-08 -3.2743957310973207e-07 -0.6225919931245673 -0.02948966539399003 -0.4402378837919959 1.661540819441819e-05 -2.8997144753999254e-06 -2.1943434479638143e-05 -9.95353415947533e-06 -1.3984619583398789e-06 7.518906705977931e-06 -0.003121455226783027 0.0027851011680022487 -0.1013956461834346 0.03316300211489199 0.06837700970094734 0.030648158178058542 0.0027165146790172 -0.03603813140553371 -0.06569401957632429 0.06968680272240661</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="21.17232300032986" rms-held-out="22.62606502056161" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="18.52234155566522" rms-held-out="23.068737311633022" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="3.9553054724136234" rms-held-out="4.314965368942481" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.16078883169263125" rms="3.386265944723934" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.008684971257604701" rms="3.61359591386831" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.052511547255569724" rms="3.680409415078054" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.09198532774465562" rms="3.6901026138198767" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.19985529793643964" rms="3.365567729241722" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.1309482305631846" rms="3.4260898177204324" flagged="false"/>
        <position-residual position="S07" samples="500" mean="-0.013577919485989298" rms="3.6063638695918603" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.11761852954792928" rms="3.465809302095691" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.08698892817526804" rms="3.5409777002439684" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.08091556501289787" rms="3.7144328407795104" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.03143511830270107" rms="3.4523447346206257" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.205361766417262" rms="3.6276021632899633" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.282501572966936" rms="3.46814981491988" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.013849121645112206" rms="3.3802058810330373" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.09807752647142998" rms="3.3395501495259428" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.12042820980663294" rms="3.5701544719685767" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.32977130343690675" rms="3.5483394866571705" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.27735185192154077" rms="3.4838524724454545" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.07980469708694926" rms="3.5955484685479" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.027318447082684827" rms="3.3396560148540755" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.0787382439018689" rms="3.5597892790237973" flagged="false"/>
        <position-residual position="S22" samples="500" mean="0.23228543454546013" rms="3.4070304552648163" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.07083766260859647" rms="3.482510872121416" flagged="false"/>
        <position-residual position="S24" samples="500" mean="0.13361513556281324" rms="3.4854636713716367" flagged="false"/>
        <position-residual position="D001" samples="900" mean="-0.06767636301810853" rms="3.549177843985911" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.1172133245418081" rms="3.6225044470512278" flagged="false"/>
        <position-residual position="D003" samples="300" mean="-0.018351842125412077" rms="3.447869163246658" flagged="false"/>
        <position-residual position="D004" samples="300" mean="0.24860837892629206" rms="3.549490817458695" flagged="false"/>
        <position-residual position="D005" samples="150" mean="0.05263315245974809" rms="3.4440230304779953" flagged="false"/>
        <position-residual position="D006" samples="150" mean="0.17249189119320363" rms="3.48370497090935" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.2299051609588787" rms="3.710754177271123" flagged="false"/>
        <position-residual position="D008" samples="90" mean="-0.2926888895453885" rms="3.5788726803877355" flagged="false"/>
        <position-residual position="D009" samples="900" mean="0.24013172881677747" rms="3.51456413297409" flagged="false"/>
        <position-residual position="D010" samples="900" mean="-0.16756049646937754" rms="3.563146568050004" flagged="false"/>
        <position-residual position="D011" samples="300" mean="0.5572940175770782" rms="3.509193538936273" flagged="false"/>
        <position-residual position="D012" samples="300" mean="0.045312902715522796" rms="3.8181836081134475" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-0.03868605359457433" rms="3.593880976275462" flagged="false"/>
        <position-residual position="D014" samples="150" mean="0.38474675349425524" rms="3.32669739130965" flagged="false"/>
        <position-residual position="D015" samples="90" mean="-0.21207282855175436" rms="3.3530197176299628" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.3104698573006317" rms="3.86589948318705" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.161968389153321" rms="3.6585527643244533" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.9945717132711973" rms="3.644074812713229" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.376221595681468" rms="4.142301901797979" flagged="false"/>
        <position-residual position="D020" samples="300" mean="2.5074152799485354" rms="4.352496911542625" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-5.9418913856143405" rms="7.061329925621102" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.949994202051613" rms="6.763447958547281" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.222823830103039" rms="10.858857399512457" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.748538416622765" rms="10.338289982553565" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.9976053415509369" rms="3.6141870100533913" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.1269623346413926" rms="3.5861117962021343" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.1547537193367674" rms="4.7292555149903786" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.214932740883796" rms="4.62638284883797" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-5.975487191556951" rms="6.989710860259887" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.065940559144934" rms="7.10964262699349" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.730231860990017" rms="10.31735781586972" flagged="false"/>
        <position-residual position="D032" samples="90" mean="10.053928122897247" rms="10.820313068352862" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.51400511036627" rms="3.593397851061902" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.27063025944516994" rms="3.675645884119438" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.9375690590240993" rms="3.914398250376283" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.2661292615230195" rms="3.726792931303292" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-3.540243195835501" rms="4.994836536078726" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.393250870052725" rms="5.842229897553016" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.554230485344306" rms="11.166006920754404" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.51827414217405" rms="11.115541265490595" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.6883310571720358" rms="4.145510558457002" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.4903518125938717" rms="3.779440398111763" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-4.238303769438062" rms="5.48737575770735" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.1312859620084055" rms="5.430496388816568" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.700094164232723" rms="8.615962105234981" flagged="false"/>
        <position-residual position="D046" samples="150" mean="8.012987874099053" rms="8.634866587493756" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.314490724820644" rms="9.971191768624474" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.468409265391529" rms="9.276913082921405" flagged="false"/>
        <position-residual position="D049" samples="900" mean="0.5633382347878069" rms="3.553628401459854" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.24327174431527965" rms="3.566364356439624" flagged="false"/>
        <position-residual position="D051" samples="300" mean="0.5239671925955918" rms="3.6117585636521263" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-0.8514490479428787" rms="3.55463979041439" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.6569579192437232" rms="3.7682091983675625" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.3624154420685954" rms="4.062948745666238" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.9300714117707685" rms="3.5037718953459547" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.28867156570777297" rms="4.057904656023248" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.12104189259116538" rms="3.589253918519091" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.34966261190129444" rms="3.6642765227964635" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.626801330188755" rms="3.647172265277741" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.10618042756686918" rms="3.509212452083046" flagged="false"/>
        <position-residual position="D061" samples="150" mean="1.1855677702114917" rms="3.683218472307094" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.8679230604902841" rms="3.7347921047943142" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.323614431777969" rms="4.0917148108160495" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.4863032269058749" rms="3.344525963190538" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.14397252735943766" rms="3.703213944807192" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.37013327280874364" rms="3.4316146000086727" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.5432096880103927" rms="3.612473645832303" flagged="false"/>
        <position-residual position="D068" samples="300" mean="1.043961623319774" rms="3.7754109386719374" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.8010546594450716" rms="3.5788765870517634" flagged="false"/>
        <position-residual position="D070" samples="150" mean="1.7593851941637695" rms="4.245180680717998" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.5613335611415096" rms="3.5873038334628613" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.5084957292419858" rms="3.862124171632199" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.6350560513528762" rms="3.503014697590563" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6124922638264252" rms="3.651861051127173" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.3789137793355621" rms="3.794847131112157" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.5214689216809347" rms="3.596116602151892" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.34970686014276" rms="4.171697812926308" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.0132883904734626" rms="4.13105944555681" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.9799337037838995" rms="3.64882511408036" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8642896232195199" rms="3.262596651470109" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.12754363441490568" rms="3.6203497538898404" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.014075887924263952" rms="3.55326406925703" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.7078909778647358" rms="3.771538401297228" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.7599997128709219" rms="3.4644765392265766" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.7903983700089157" rms="3.9653016065079627" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.443423307267949" rms="3.4273079462699627" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.473408083897084" rms="3.515921309458734" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.10389042089809664" rms="3.2641665702905422" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.33857219375204295" rms="3.5858475639393683" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.5017947965025087" rms="3.5858870052643894" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.134328736225143" rms="3.472035677392891" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.1242048308631638" rms="3.5345048246412785" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.6774527646193746" rms="3.656882839817068" flagged="false"/>
        <position-residual position="D094" samples="150" mean="0.76561772779678" rms="3.412594931492875" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.12014753272524104" rms="4.154561884524122" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.5209768567292485" rms="3.667526982090269" flagged="false"/>
        <position-residual position="D097" samples="900" mean="0.26674373797141016" rms="3.515860114841521" flagged="false"/>
        <position-residual position="D098" samples="900" mean="-0.4621387824008707" rms="3.5590667579642004" flagged="false"/>
        <position-residual position="D099" samples="300" mean="0.6317456869292073" rms="3.6373743347031686" flagged="false"/>
        <position-residual position="D100" samples="300" mean="-0.7909272489487194" rms="3.592494888341061" flagged="false"/>
        <position-residual position="D101" samples="150" mean="0.9770280462689698" rms="3.267104134604857" flagged="false"/>
        <position-residual position="D102" samples="150" mean="-0.8231557714752853" rms="3.5146105465708515" flagged="false"/>
        <position-residual position="D103" samples="90" mean="-0.039940644754096866" rms="2.907177627227042" flagged="false"/>
        <position-residual position="D104" samples="90" mean="0.7435207793023437" rms="3.7055025170741276" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-2.9104877214858e-07" sigma="5.456783406833903e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9998784201795403e-06" sigma="1.5825501632789452e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-8.884283290474768e-05" sigma="9.021685235310716e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-6.507087817917428e-05" sigma="8.81416334517225e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-9.810971937737125e-10" sigma="1.0222195369329402e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.782217610380403e-08" sigma="1.025318477880051e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.7070615285232297e-09" sigma="1.0388224645313214e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="4.712309280143391" sigma="1.0795798468043998e-05" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552275967190089" sigma="9.021671218333428e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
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
        <coefficients>-0.22319730949233918 -0.00441577879573312 0.004924018659212883 -0.0015943398960443695 288689.5621981206 -408210.13003139873 41.95805388779184 2.8747518355131962 -8.130941887383276 -0.03528046780494681 5.721581215289667 0.014992112456418379 0.016744123433417114 2.534443467141369 -10.583154293631242 -0.5036146772999425 13.845351066841989 0.5621554144097622 0.19821583930212802 -6.498352703812761 0.005656217991414732 -0.4889698179554678 0.05524022213704654</coefficients>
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
        <coefficients>0.23599944209056423 0.0019625426426729967 -0.0038805767160340343 0.013501363153737648 288652.6149574444 -47.59427907643944 408290.8445445652 -2.3844745168701786 0.006359533811310455 -6.73281717855356 0.029378167664879957 0.01464127441321491 -4.822542964112707 2.2803223289777215 0.10027104034547038 7.68021302385066 -0.9844986012917416 1.1496650863439404 12.33833540652669 0.0975374548548042 0.39111754113212455 -1.0472153841034313 5.585875347349989</coefficients>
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
        <coefficients>-0.26551823312686906 0.0004859570415485741 -0.006861785855320607 0.000823318846211459 288622.3774667266 408268.8599056852 -33.78151961887148 1.8965296546311996 5.40391116470232 -0.008043105481465338 3.8283259324640517 -0.056992623134360654 -0.010537001758347172 -2.6218142579233454 -11.057689610893362 -0.6195982199424137 -16.981858246587333 0.7211710705721569 0.3072559809403649 -7.906054442908504 0.0792548754172835 -0.8143331689420306 0.10950074675960461</coefficients>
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
        <coefficients>0.14553323302646115 0.0043581654500898116 0.007612197706612844 0.0024808560411357494 288729.0280992262 32.537416884951405 -408247.4066066951 -3.341698448589676 0.0017713919189423707 9.501878266748015 -0.01979690377831031 0.0021811217146337205 -6.690315696393713 2.2069196463962344 -0.00050154074969339 -9.783024934400737 0.21540444823987773 0.27285600387616615 13.284599343788063 0.013396533746896765 -0.39062739042621286 -0.20932577967726917 -6.108159413876383</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>8.660246582300119e-07 8.660281385853266e-07 8.659320099300805e-07 8.661376375946291e-07</row>
          <row>-1.2246446527255943e-06 1.2954182103616342e-10 1.2248978688391808e-06 -9.766596813540882e-11</row>
          <row>-6.557727335083115e-11 1.2247898596015548e-06 1.7480683386361214e-10 -1.2245748886582107e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>1.7323077443021888e-06 -3.471224525144491e-11 1.7320585460944784e-06 0.0</row>
          <row>-1.224742335094549e-06 2.2719935619042568e-10 1.224800204122846e-06 0.0</row>
          <row>-1.2248461059424186e-06 2.4492590121858606e-06 -1.2243843862442229e-06 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="11">
        <pinv>
          <row>-6.386644778512794e-11 1.7318964774848894e-06 0.0 1.7320807464616354e-06</row>
          <row>-2.4497639183704384e-06 1.2249373452639803e-06 0.0 1.2248159027920904e-06</row>
          <row>-2.404157030529856e-10 1.224964653582064e-06 0.0 -1.2244000795837904e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>1.7322730232297956e-06 0.0 1.7320238312966854e-06 3.4715242742983556e-11</row>
          <row>-1.2245150779627523e-06 0.0 1.2250274201859854e-06 -2.2721897544282773e-10</row>
          <row>1.2250357399670781e-06 0.0 1.2250547305121674e-06 -2.44947051202755e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="14">
        <pinv>
          <row>0.0 1.7318326272738785e-06 6.385490619205502e-11 1.732016890736994e-06</row>
          <row>0.0 -1.2242037693635517e-06 2.4493212105285457e-06 -1.2245367014963729e-06</row>
          <row>0.0 1.2247242989999213e-06 2.403722564508016e-10 -1.2246404549211726e-06</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="0.3956225818074177" false-alarm="1e-06">
      <residual-sigma>4.034188230333703 4.102284857918159 4.011496300689585 3.9562258180741767</residual-sigma>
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
        <coefficients>-0.18058334859999606 -0.00917437272223009 0.021808563556909875 -0.003308675794779255 288689.2885699412 -408210.4456767398 41.86505205727012</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="3.611831133113852e-07" sigma-noise="9.307061845711714e-08" sigma-stand="2.6426690926061106e-10" sigma-total="9.307099365803316e-08" unit="rad/s" sigma-model="6.737904081301388e-14" formula-value="3.6112350980007245e-07">
            <stand-contributions>8.271806125530277e-30 3.0773779358117538e-21 2.6194368878539778e-12 1.320421976866359e-20 4.973495166879711e-11 2.491726196239212e-10 7.25913870807382e-11 2.6194368878539773e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.0000909060083356e-06" sigma-noise="2.3049285470605703e-13" sigma-stand="1.5227498288497103e-11" sigma-total="1.5229945338135284e-11" unit="rad/s per reading unit" sigma-model="3.731185505114791e-13" formula-value="1.9997610141213092e-06">
            <stand-contributions>7.888609052210118e-35 1.7061079578708677e-20 1.4505418284844623e-11 7.307218830563845e-20 7.943381306241691e-21 3.956653764760027e-12 1.926230489195097e-12 1.4505418284844622e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.620886078180624e-08" sigma-noise="1.642328068319441e-08" sigma-stand="5.4802593828244275e-11" sigma-total="1.642337210360094e-08" unit="rad/s/(m/s^2)" sigma-model="1.15440561160441e-12" formula-value="4.518872505607375e-08">
            <stand-contributions>9.415468723369982e-14 8.421833096411098e-12 4.487438485702159e-11 2.026788278715071e-11 7.166117142873985e-12 1.799591218434406e-11 1.060883919709592e-11 4.487438485702159e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.1891976023605004e-08" sigma-noise="1.642328068320075e-08" sigma-stand="3.5773807854892556e-11" sigma-total="1.6423319630713494e-08" unit="rad/s/(m/s^2)" sigma-model="1.2119906754332568e-12" formula-value="-1.1704810933138742e-08">
            <stand-contributions>2.4230964887453752e-14 4.6362772128383246e-21 4.6620436977039545e-12 2.8259462254558564e-20 9.479546637899647e-12 2.93678163293379e-11 1.7478052034811502e-11 4.662043697703954e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.539528781671314e-09" sigma-noise="1.642328068322412e-08" sigma-stand="4.219041457286337e-11" sigma-total="1.6423334859491453e-08" unit="rad/s/(m/s^2)" sigma-model="1.0835195655645737e-12" formula-value="-2.3655536810858423e-09">
            <stand-contributions>5.17451705395396e-15 2.2129403344506305e-21 4.847889447713736e-12 3.6963869932232265e-20 9.479065526978385e-12 3.7144818407784206e-11 1.6932329574639587e-11 4.847889447713736e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00010255752236121296" sigma-noise="1.4114772427922499e-07" sigma-stand="1.0923339859286569e-05" sigma-total="1.0924717119305106e-05" unit="rad" sigma-model="2.341662770969158e-07" formula-value="0.00010418618191154749">
            <stand-contributions>2.68833699079734e-29 9.68722769216935e-16 9.975777894175822e-07 9.16645583523523e-15 2.56877310821803e-14 2.66641747070886e-06 1.0545352459400236e-05 9.97577789417582e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552498048259659" sigma-noise="1.1524118929477123e-07" sigma-stand="6.925819810038089e-06" sigma-total="6.927023918217336e-06" unit="rad" sigma-model="1.8002194076637298e-07" formula-value="0.9552908115872578">
            <stand-contributions>1.7060600133906199e-29 2.916043641455301e-16 7.190036742690246e-07 9.28827141004798e-16 1.2707082684396177e-14 6.815781824403401e-06 9.94968450152966e-07 7.190036742690244e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.18933334605568497 0.003383195993948255 0.0016426436027544753 0.0037729044600047596 288652.1131879378 -47.72059502526078 408290.8273721287</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.786504525647777e-07" sigma-noise="8.280258088214437e-08" sigma-stand="2.6968055174586303e-10" sigma-total="8.280302006104913e-08" unit="rad/s" sigma-model="6.351530966866793e-14" formula-value="-3.785962024669021e-07">
            <stand-contributions>1.6543612251060555e-29 1.8802653878324804e-21 2.737664052017642e-12 1.338718628462708e-20 4.973495166899328e-11 2.550464363041549e-10 7.20956319653302e-11 2.737664052017642e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9999142277526355e-06" sigma-noise="2.2173071711957536e-13" sigma-stand="1.4832413910219348e-11" sigma-total="1.483416812075504e-11" unit="rad/s per reading unit" sigma-model="3.3546793292181457e-13" formula-value="1.9996278299308222e-06">
            <stand-contributions>1.4199496293978213e-34 9.919140595759752e-21 1.4459492842219503e-11 7.073548841979942e-20 7.00778164941632e-21 2.17263915498955e-12 2.027914919205354e-12 1.4459492842219502e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-1.0066858761844744e-08" sigma-noise="1.4611378433429501e-08" sigma-stand="6.183215857260213e-11" sigma-total="1.461150924710675e-08" unit="rad/s/(m/s^2)" sigma-model="1.0284229890648136e-12" formula-value="-1.0944854423212579e-08">
            <stand-contributions>2.051212520955538e-14 8.421833118793502e-12 4.4329070196748524e-11 2.0267882777895563e-11 7.165339221502372e-12 3.4492888784252635e-11 1.0755578814059695e-11 4.432907019674852e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.4968195892095049e-09" sigma-noise="1.4611378433437607e-08" sigma-stand="3.317499866887803e-11" sigma-total="1.4611416080242179e-08" unit="rad/s/(m/s^2)" sigma-model="1.1084447616449315e-12" formula-value="1.6508964063213563e-09">
            <stand-contributions>3.049903803791353e-15 3.744572403888147e-21 7.084214732243956e-12 1.6779383642650944e-20 9.479325965303524e-12 2.5637823689825047e-11 1.7399337450456154e-11 7.084214732243956e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-3.150326054855665e-09" sigma-noise="1.4611378433425628e-08" sigma-stand="4.753152438747787e-11" sigma-total="1.4611455729289315e-08" unit="rad/s/(m/s^2)" sigma-model="1.0838757615034836e-12" formula-value="-3.0163272131675718e-09">
            <stand-contributions>6.4190711339911915e-15 8.41873324525233e-21 5.803804079198603e-12 3.767195943471216e-20 9.479874247605505e-12 4.301131419683874e-11 1.6893301083438796e-11 5.803804079198601e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5706794478654453" sigma-noise="1.357792780930275e-07" sigma-stand="1.1113171339701867e-05" sigma-total="1.1114123100799274e-05" unit="rad" sigma-model="2.1039695322301675e-07" formula-value="1.5706823776886107">
            <stand-contributions>1.2407709188295417e-29 6.568325002303697e-16 1.169766851872847e-06 2.927248709927889e-15 1.237181598002012e-14 3.4269620508853393e-06 1.0506020668871007e-05 1.1697668518728469e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554033288168415" sigma-noise="1.1087011334918143e-07" sigma-stand="2.775935811895973e-06" sigma-total="2.779174317470153e-06" unit="rad" sigma-model="1.8549771589654685e-07" formula-value="0.9554365287412014">
            <stand-contributions>1.3234889800848444e-28 1.4020356679856445e-15 1.148091400228909e-06 6.273962934835804e-15 9.823500924570296e-15 2.161148359116544e-06 1.3053591075800001e-06 1.1480914002289088e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.25758334346195183 0.003377404291743862 -0.01319676572391775 -0.004971439701131954 288622.13893960696 408268.9936554574 -33.96258828171336</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.151807913039575e-07" sigma-noise="7.97167393442367e-08" sigma-stand="2.6320085048972607e-10" sigma-total="7.971717386453882e-08" unit="rad/s" sigma-model="8.47917873018061e-14" formula-value="5.152808433671577e-07">
            <stand-contributions>1.6543612251060555e-29 3.82598952519686e-21 3.732281757004419e-12 1.5854940752228997e-20 4.973495166867916e-11 2.480739961338356e-10 7.243166087308918e-11 3.732281757004419e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000054756568745e-06" sigma-noise="2.1810601388720174e-13" sigma-stand="1.482028211401706e-11" sigma-total="1.4821973819050476e-11" unit="rad/s per reading unit" sigma-model="3.291818359455198e-13" formula-value="2.000443261211864e-06">
            <stand-contributions>2.7610131682735416e-35 1.483216220174095e-20 1.448960857736561e-11 6.160375825818061e-20 7.985091301647795e-21 1.9189830239189607e-12 1.9773775058003027e-12 1.4489608577365607e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.7652437618836503e-08" sigma-noise="1.4066849531689759e-08" sigma-stand="5.354984816386831e-11" sigma-total="1.406695144274406e-08" unit="rad/s/(m/s^2)" sigma-model="1.0138210194689159e-12" formula-value="1.8847584998734435e-08">
            <stand-contributions>3.5968420662046445e-14 8.421833103509677e-12 4.4619978314033236e-11 2.0267882750815864e-11 7.165218808028415e-12 1.4475481917096509e-11 1.0683574960214317e-11 4.461997831403323e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.641267641080024e-09" sigma-noise="1.406684953174614e-08" sigma-stand="3.995554335399252e-11" sigma-total="1.4066906261448504e-08" unit="rad/s/(m/s^2)" sigma-model="1.0219407605421124e-12" formula-value="-7.911606707640702e-09">
            <stand-contributions>1.5569766331442498e-14 4.4045703282563635e-21 4.985019626696089e-12 2.835801849992517e-20 9.479840731789358e-12 3.46414556014913e-11 1.6776425451198945e-11 4.985019626696088e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.1706112590655786e-08" sigma-noise="1.4066849531709621e-08" sigma-stand="2.743115438460473e-11" sigma-total="1.4066876263023964e-08" unit="rad/s/(m/s^2)" sigma-model="1.1124550422134699e-12" formula-value="-2.1956015146260964e-08">
            <stand-contributions>4.4228146019071385e-14 5.9027841208675326e-21 7.091586010449191e-12 2.6303799465377702e-20 9.479450499137463e-12 1.7506548466949418e-11 1.747379625859355e-11 7.09158601044919e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1416758403826455" sigma-noise="1.3354802487777207e-07" sigma-stand="1.1317912673679428e-05" sigma-total="1.1318926963884209e-05" unit="rad" sigma-model="2.142481773734741e-07" formula-value="3.1416725912190095">
            <stand-contributions>3.205324873642982e-29 1.4604164105195237e-15 1.3054266718632493e-06 7.728037029083892e-15 1.7725496877239057e-14 3.8938943949613094e-06 1.0545688860683983e-05 1.3054266718632492e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554270703088343" sigma-noise="1.0905002134110575e-07" sigma-stand="4.902617853448236e-06" sigma-total="4.90408337177045e-06" unit="rad" sigma-model="1.7151508185804452e-07" formula-value="0.9553680105417663">
            <stand-contributions>1.6543612251060555e-29 1.9835731983170424e-16 9.171398813122281e-07 1.248601268083669e-16 1.338179445673913e-14 4.716596724511376e-06 9.694432101807744e-07 9.17139881312228e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>0.15750001781681533 0.0010283823265819173 0.0005308479066647862 0.007240592838228972 288729.0255486114 32.52400951048147 -408247.6422072726</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.149807665691637e-07" sigma-noise="7.851576906940009e-08" sigma-stand="2.6964372495355475e-10" sigma-total="7.851623209843502e-08" unit="rad/s" sigma-model="5.734675007747898e-14" formula-value="-3.149326798482968e-07">
            <stand-contributions>8.271806125530277e-30 2.961096645659467e-21 2.2776298044768284e-12 1.65979642624722e-20 4.973495166889262e-11 2.5495322704573437e-10 7.23034268536832e-11 2.277629804476828e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.999877656747383e-06" sigma-noise="2.1327561295999398e-13" sigma-stand="1.553259220470252e-11" sigma-total="1.5534759686555576e-11" unit="rad/s per reading unit" sigma-model="3.6410602090875745e-13" formula-value="1.999572570465391e-06">
            <stand-contributions>3.3526588471893004e-35 1.8791326639709316e-20 1.446114073426918e-11 1.054063035580113e-19 7.679299984838077e-21 4.845344821891585e-12 2.5628532741558056e-12 1.4461140734269179e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.0634754238349494e-08" sigma-noise="1.3854925808923171e-08" sigma-stand="5.864256838773384e-11" sigma-total="1.3855049899220086e-08" unit="rad/s/(m/s^2)" sigma-model="1.1200566661433052e-12" formula-value="9.69667793232932e-09">
            <stand-contributions>2.1669263041284607e-14 8.421833091401802e-12 4.448463987482388e-11 2.0267882885291182e-11 7.1662281903343824e-12 2.7713199385040754e-11 1.1797785597734235e-11 4.4484639874823866e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.851093583883301e-09" sigma-noise="1.3854925808939186e-08" sigma-stand="2.9686615049042925e-11" sigma-total="1.385495759690042e-08" unit="rad/s/(m/s^2)" sigma-model="9.873923090875298e-13" formula-value="-7.668450263957983e-09">
            <stand-contributions>1.599730545887186e-14 6.87143276306701e-21 4.815856378415188e-12 8.943969898994487e-21 9.479077242706299e-12 2.2082762880664115e-11 1.6744227003816956e-11 4.815856378415187e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.348089370446059e-09" sigma-noise="1.3854925808942972e-08" sigma-stand="2.9080647842602397e-11" sigma-total="1.3854956313245423e-08" unit="rad/s/(m/s^2)" sigma-model="1.0315270543946869e-12" formula-value="-6.162936138516421e-09">
            <stand-contributions>1.2934799930000765e-14 1.419199653629466e-21 4.331382487081761e-12 1.9499249378862837e-21 9.479450976446451e-12 2.117009326723329e-11 1.6991250362651528e-11 4.33138248708176e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="4.712309313030664" sigma-noise="1.3062029357746862e-07" sigma-stand="1.074751986602806e-05" sigma-total="1.0748405546372777e-05" unit="rad" sigma-model="2.0454788508632962e-07" formula-value="4.712308927787287">
            <stand-contributions>9.098986738083305e-29 1.163838114554526e-15 9.767705668637244e-07 1.5207534213517979e-15 2.2698593317889495e-14 2.041853687928683e-06 1.0506017096886224e-05 9.767705668637242e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552278729481121" sigma-noise="1.0664433008710502e-07" sigma-stand="9.287657333364965e-06" sigma-total="9.28825697391305e-06" unit="rad" sigma-model="1.610020177708538e-07" formula-value="0.9552699051007358">
            <stand-contributions>4.1359030627651386e-29 6.114637544784967e-16 6.861529129423857e-07 7.180311345386313e-16 6.988746681946203e-15 9.203029589347158e-06 1.0437007432544814e-06 6.861529129423857e-08</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.007716965260651982"/>
      <normalised-error channel="G1" parameter="beta" value="0.6602191656325416"/>
      <normalised-error channel="G1" parameter="tau" value="0.0013617415496836281"/>
      <normalised-error channel="G1" parameter="rho" value="0.0013617362328158988"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.0013617362352103784"/>
      <normalised-error channel="G1" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.24264576629342716"/>
      <normalised-error channel="G2" parameter="mu" value="0.006865598335374277"/>
      <normalised-error channel="G2" parameter="beta" value="0.798651804002826"/>
      <normalised-error channel="G2" parameter="tau" value="0.0012115098107966585"/>
      <normalised-error channel="G2" parameter="rho" value="0.0012115039113873712"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.001211503909233148"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.9999652879470063"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.6803807609801952"/>
      <normalised-error channel="G3" parameter="mu" value="0.006609735476381805"/>
      <normalised-error channel="G3" parameter="beta" value="0.6602115890108848"/>
      <normalised-error channel="G3" parameter="tau" value="0.0011663597590829084"/>
      <normalised-error channel="G3" parameter="rho" value="0.0011663536064394995"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.001166353601796736"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.9999586465099038"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.24256441421571098"/>
      <normalised-error channel="G4" parameter="mu" value="0.006510159380755469"/>
      <normalised-error channel="G4" parameter="beta" value="0.7986795083508997"/>
      <normalised-error channel="G4" parameter="tau" value="0.001148789273481166"/>
      <normalised-error channel="G4" parameter="rho" value="0.0011487830213406697"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.001148783022317916"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.9999943957942147"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.6802505458288992"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.0003900900835943496" sigma-channel="0.5168884914866282" sigma-noise="0.15527535281058666" total="0.539707606016487">
        <stand>8.832221768088326e-08 2.3866788954823833e-05 0.0 5.7419583615197484e-05 0.00024362773300550848 0.00017203106911679964 0.00024362773300550848 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00013047503286781067 0.23638456096819704 0.28542896360561015 0.26742043832825524 0.0001836590834887124 0.00014965399588819024</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00019948366113603999" sigma-channel="0.5663948394028421" sigma-noise="0.15443319089880647" total="0.5870713451933159">
        <stand>3.9227605744975505e-08 4.6836767090036704e-05 0.0 6.189680085605334e-05 2.8405190029275162e-08 0.0001837629755964554 2.8405190029275162e-08 0.0</stand>
        <channel-parameters>0.2710539062347345 0.0002568026568000546 0.26530685917780367 0.2977084295542753 0.2971780408472482 2.1622482628455653e-08 3.941047333437958e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.0003902985504109217" sigma-channel="0.5154850175764601" sigma-noise="0.15308884479350324" total="0.5377370640740429">
        <stand>9.734248813576581e-09 2.3856973124312143e-05 0.0 5.742835247215849e-05 0.00024366278413501144 0.00017240267625225606 0.00024366278413501144 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00012680856455844747 0.23439619547269008 0.2661523013216508 0.2855728971798909 0.0001886632919746655 0.00010749035779269359</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0005592640601158545" sigma-channel="0.573952443271442" sigma-noise="0.14934059247053816" total="0.5930635147039465">
        <stand>8.715890060653905e-08 8.947412312123018e-07 0.0 0.00017674829872458 1.9418962270732245e-08 0.0005305992074273197 1.9418962270732245e-08 0.0</stand>
        <channel-parameters>0.27285575721868227 5.976178198665936e-06 0.289699628526316 0.2905230096415826 0.29434935133806545 1.4414004891775443e-08 0.00032912236931267424</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.5168884682273874" sigma-noise="0.15527535281058666" total="0.5397074717021431">
        <stand>8.832221768088326e-08 8.935764275577849e-07 0.0 0.00017672955346220254 2.5041381381791245e-08 2.644679274942786e-07 2.5041381381791245e-08 0.0</stand>
        <channel-parameters>0.24148000893621457 3.573617251227008e-06 0.23638456096819704 0.28542896360561015 0.26742043832825524 1.8877477933791303e-08 0.00022156956783419873</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004993858875668262" sigma-channel="0.5663948306262528" sigma-noise="0.15443319089880647" total="0.5870715152326789">
        <stand>3.9227605744975505e-08 2.3858695423229142e-05 0.0 5.74384046340509e-05 0.0002436759049944347 0.0003560364618100018 0.0002436759049944347 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00013161002430612124 0.26530685917780367 0.2977084295542753 0.2971780408472482 0.00018548997620804948 7.636118799811244e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.761777237115638e-05" sigma-channel="0.5154850203198449" sigma-noise="0.15308884479350324" total="0.5377369306630138">
        <stand>9.734248813576581e-09 4.6833030395446214e-05 0.0 6.189639137759924e-05 2.016146694255681e-08 1.4723636037938822e-07 2.016146694255681e-08 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00025086217198881287 0.23439619547269008 0.2661523013216508 0.2855728971798909 1.561062653832909e-08 5.5901204921517274e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.000500962329740069" sigma-channel="0.5739524371136858" sigma-noise="0.14934059247053816" total="0.5930634566312839">
        <stand>8.715890060653905e-08 2.3869521271319683e-05 0.0 5.7430188095800875e-05 0.00024364998038955318 0.00035828011636682177 0.00024364998038955318 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00013855030097649251 0.289699628526316 0.2905230096415826 0.29434935133806545 0.00018085271294384064 0.00022222700295378164</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.0003903269545434883" sigma-channel="0.5168884914843245" sigma-noise="0.15527535281058666" total="0.5397076061855384">
        <stand>8.832221768088326e-08 2.3862066817118586e-05 0.0 5.744410774766515e-05 0.00024362773300550848 0.00017256000497178821 0.00024362773300550848 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0001304489483156906 0.23638456096819704 0.28542896360561015 0.26742043832825524 0.0001836590834887124 0.00014966877811481514</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005570917915078489" sigma-channel="0.5663947911841836" sigma-noise="0.15443319089880647" total="0.5870715291027374">
        <stand>3.9227605744975505e-08 8.859802188633559e-07 0.0 0.00017674579166508428 2.8405190029245318e-08 0.0005283099480235483 2.8405190029245318e-08 0.0</stand>
        <channel-parameters>0.2710539062347345 6.446575707323423e-06 0.26530685917780367 0.2977084295542753 0.2971780408472482 2.1622482628432936e-08 0.00011330328900974411</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.0003901658920997183" sigma-channel="0.5154850175797303" sigma-noise="0.15308884479350324" total="0.5377370639809084">
        <stand>9.734248813576581e-09 2.3860775040100697e-05 0.0 5.740860745575931e-05 0.00024366278413501144 0.00017210820353149735 0.00024366278413501144 0.0</stand>
        <channel-parameters>0.24164899454120997 0.0001268290920738149 0.23439619547269008 0.2661523013216508 0.2855728971798909 0.0001886632919746655 0.00010748182118380093</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00020150265048187878" sigma-channel="0.5739524244938089" sigma-noise="0.14934059247053816" total="0.5930632670677648">
        <stand>8.715890060653905e-08 4.6840639412247575e-05 0.0 6.186890468424813e-05 1.9418962270702404e-08 0.000185961025306324 1.9418962270702404e-08 0.0</stand>
        <channel-parameters>0.27285575721868227 0.0002711032930592449 0.289699628526316 0.2905230096415826 0.29434935133806545 1.4414004891753295e-08 0.00011534867440999232</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.759514986647976e-05" sigma-channel="0.5168884906393076" sigma-noise="0.15527535281058666" total="0.5397074698082667">
        <stand>8.832221768088326e-08 4.6835279344384634e-05 0.0 6.186586209933989e-05 2.504138138182108e-08 2.6446792749432084e-07 2.504138138182108e-08 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0002573503639322743 0.23638456096819704 0.28542896360561015 0.26742043832825524 1.8877477933813796e-08 7.775320616880662e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004993829446467514" sigma-channel="0.5663948306318737" sigma-noise="0.15443319089880647" total="0.5870715152355984">
        <stand>3.9227605744975505e-08 2.3864051885670914e-05 0.0 5.741058617498007e-05 0.0002436759049944347 0.00035603646181000186 0.0002436759049944347 0.0</stand>
        <channel-parameters>0.2710539062347345 0.0001316392082012568 0.26530685917780367 0.2977084295542753 0.2971780408472482 0.00018548997620804948 7.635257434601128e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.0001767356296151994" sigma-channel="0.5154849807983303" sigma-noise="0.15308884479350324" total="0.5377369162186534">
        <stand>9.734248813576581e-09 8.847177689666205e-07 0.0 0.00017673335130551706 2.016146694258665e-08 1.4723636037934603e-07 2.016146694258665e-08 0.0</stand>
        <channel-parameters>0.24164899454120997 2.7754846434494516e-06 0.23439619547269008 0.2661523013216508 0.2855728971798909 1.5610626538352194e-08 0.00015907097405497725</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005009643358317881" sigma-channel="0.5739524371151824" sigma-noise="0.14934059247053816" total="0.5930634566344267">
        <stand>8.715890060653905e-08 2.3865859372140194e-05 0.0 5.744920594453097e-05 0.00024364998038955318 0.0003582801163668217 0.00024364998038955318 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00013852917028141842 0.289699628526316 0.2905230096415826 0.29434935133806545 0.00018085271294384064 0.00022224404076888487</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.00039009008359434954" sigma-channel="0.5168884923512622" sigma-noise="0.15527535281058666" total="0.5397076068445639">
        <stand>8.832221768088326e-08 2.3866788954823833e-05 0.0 5.741958361519746e-05 0.00024362773300550848 0.0001720310691167996 0.00024362773300550843 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00013385653899142169 0.23638456096819704 0.2854289636056102 0.2674204383282552 0.00018365908348871233 0.00014965399588819027</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00019948366113604007" sigma-channel="0.5663948378148782" sigma-noise="0.15443319089880647" total="0.5870713436612798">
        <stand>3.922760574497547e-08 4.6836767090036704e-05 0.0 6.189680085605337e-05 2.8405190029275162e-08 0.00018376297559645548 2.840519002927523e-08 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00025327608561274604 0.2653068591778036 0.29770842955427534 0.29717804084724825 2.1622482628455703e-08 3.941047333437959e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00039029855041092167" sigma-channel="0.5154850185587024" sigma-noise="0.15308884479350324" total="0.537737065015639">
        <stand>9.73424881357658e-09 2.3856973124312146e-05 0.0 5.7428352472158475e-05 0.00024366278413501144 0.00017240267625225604 0.00024366278413501138 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00013074048506421813 0.23439619547269008 0.26615230132165074 0.285572897179891 0.00018866329197466544 0.00010749035779269359</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.0005592640601158545" sigma-channel="0.5739524432520811" sigma-noise="0.14934059247053816" total="0.5930635146852095">
        <stand>8.715890060653905e-08 8.947412312123072e-07 0.0 0.00017674829872458 1.9418962270732245e-08 0.0005305992074273197 1.9418962270732374e-08 0.0</stand>
        <channel-parameters>0.27285575721868227 3.672901765812991e-06 0.28969962852631603 0.29052300964158256 0.2943493513380654 1.441400489177554e-08 0.00032912236931267424</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.759514986647976e-05" sigma-channel="0.5168884923339655" sigma-noise="0.15527535281058666" total="0.539707471431274">
        <stand>8.832221768088326e-08 4.6835279344384634e-05 0.0 6.186586209933989e-05 2.504138138178251e-08 2.6446792749430967e-07 2.5041381381805324e-08 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00026073187005588524 0.23638456096819704 0.2854289636056102 0.2674204383282552 1.8877477933801918e-08 7.775320616880662e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004993829446467514" sigma-channel="0.566394829823221" sigma-noise="0.15443319089880647" total="0.5870715144554265">
        <stand>3.922760574497547e-08 2.3864051885670918e-05 0.0 5.741058617498003e-05 0.0002436759049944347 0.00035603646181000186 0.0002436759049944347 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00012811263701394818 0.2653068591778036 0.29770842955427534 0.29717804084724825 0.00018548997620804948 7.635257434601128e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.0001767356296151994" sigma-channel="0.5154849808344962" sigma-noise="0.15308884479350324" total="0.5377369162533228">
        <stand>9.73424881357658e-09 8.847177689666205e-07 0.0 0.00017673335130551706 2.0161466942505876e-08 1.472363603793572e-07 2.016146694257093e-08 0.0</stand>
        <channel-parameters>0.24164899454120997 6.7074051492200976e-06 0.23439619547269008 0.26615230132165074 0.285572897179891 1.5610626538340018e-08 0.00015907097405497725</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005009643358317881" sigma-channel="0.5739524365638851" sigma-noise="0.14934059247053816" total="0.5930634561008945">
        <stand>8.715890060653905e-08 2.386585937214019e-05 0.0 5.7449205944531006e-05 0.00024364998038955318 0.0003582801163668217 0.00024364998038955318 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00013622589384856547 0.28969962852631603 0.29052300964158256 0.2943493513380654 0.00018085271294384064 0.0002222440407688849</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.0003903269545434883" sigma-channel="0.516888492348788" sigma-noise="0.15527535281058666" total="0.5397076070134519">
        <stand>8.832221768088326e-08 2.3862066817118586e-05 0.0 5.744410774766513e-05 0.00024362773300550848 0.00017256000497178824 0.00024362773300550854 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00013383045443930166 0.23638456096819704 0.2854289636056102 0.2674204383282552 0.00018365908348871241 0.0001496687781148151</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005570917915078489" sigma-channel="0.5663947911550238" sigma-noise="0.15443319089880647" total="0.5870715290746047">
        <stand>3.922760574497547e-08 8.859802188633477e-07 0.0 0.00017674579166508433 2.8405190029305007e-08 0.0005283099480235483 2.840519002930494e-08 0.0</stand>
        <channel-parameters>0.2710539062347345 2.9200045200147764e-06 0.2653068591778036 0.29770842955427534 0.29717804084724825 2.1622482628478325e-08 0.0001133032890097441</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00039016589209971836" sigma-channel="0.5154850185621292" sigma-noise="0.15308884479350324" total="0.5377370649226547">
        <stand>9.73424881357658e-09 2.3860775040100686e-05 0.0 5.740860745575935e-05 0.00024366278413501144 0.00017210820353149737 0.00024366278413501144 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00013076101257958545 0.23439619547269008 0.26615230132165074 0.285572897179891 0.0001886632919746655 0.00010748182118380091</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00020150265048187873" sigma-channel="0.5739524234104902" sigma-noise="0.14934059247053816" total="0.593063266019355">
        <stand>8.715890060653905e-08 4.6840639412247575e-05 0.0 6.186890468424811e-05 1.9418962270762083e-08 0.00018596102530632393 1.941896227076195e-08 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00026880001662639197 0.28969962852631603 0.29052300964158256 0.2943493513380654 1.4414004891797496e-08 0.00011534867440999228</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.5168884682618271" sigma-noise="0.15527535281058666" total="0.5397074717351267">
        <stand>8.832221768088326e-08 8.935764275577849e-07 0.0 0.00017672955346220254 2.5041381381752672e-08 2.644679274943519e-07 2.504138138168766e-08 0.0</stand>
        <channel-parameters>0.24148000893621457 6.95512337483802e-06 0.23638456096819704 0.2854289636056102 0.2674204383282552 1.8877477933713214e-08 0.00022156956783419873</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004993858875668263" sigma-channel="0.5663948298177819" sigma-noise="0.15443319089880647" total="0.5870715144526824">
        <stand>3.922760574497547e-08 2.385869542322913e-05 0.0 5.743840463405092e-05 0.0002436759049944347 0.0003560364618100019 0.0002436759049944347 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00012808345311881254 0.2653068591778036 0.29770842955427534 0.29717804084724825 0.00018548997620804948 7.636118799811244e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.761777237115638e-05" sigma-channel="0.5154850222483202" sigma-noise="0.15308884479350324" total="0.5377369325116874">
        <stand>9.73424881357658e-09 4.6833030395446214e-05 0.0 6.189639137759924e-05 2.0161466942476035e-08 1.4723636037931506e-07 2.0161466942453178e-08 0.0</stand>
        <channel-parameters>0.24164899454120997 0.0002547940924945835 0.23439619547269008 0.26615230132165074 0.285572897179891 1.5610626538248846e-08 5.5901204921517274e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.000500962329740069" sigma-channel="0.5739524365623037" sigma-noise="0.14934059247053816" total="0.5930634560976695">
        <stand>8.715890060653905e-08 2.3869521271319693e-05 0.0 5.743018809580086e-05 0.00024364998038955318 0.0003582801163668217 0.00024364998038955318 0.0</stand>
        <channel-parameters>0.27285575721868227 0.0001362470245436396 0.28969962852631603 0.29052300964158256 0.2943493513380654 0.00018085271294384064 0.0002222270029537816</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.109988655265885e-05" sigma-channel="0.49653580308234546" sigma-noise="0.15527535281058666" total="0.5202482499194786">
        <stand>9.847113853522725e-08 4.998973151550278e-05 0.0 3.1590760389993956e-06 2.5041381381791245e-08 1.0107676308716749e-05 2.644679274943111e-07 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0002781944360779341 0.3342502986097602 0.20182177587178582 0.1891555980669372 1.993694912174313e-07 4.2184750875759454e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0005073541099119547" sigma-channel="0.5821130840247132" sigma-noise="0.15443319089880647" total="0.602250371898717">
        <stand>7.76430111428676e-08 1.624703039239621e-05 0.0 8.434805430051868e-05 0.0002436759049944347 0.00025276415438550275 0.0003560364618100018 0.0</stand>
        <channel-parameters>0.2710539062347345 8.64715553567583e-05 4.37449309040355e-05 0.3645701878417089 0.36396966229506184 0.0002710206199166211 5.2253315079126183e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005238038954637092" sigma-channel="0.4944584402415862" sigma-noise="0.15308884479350324" total="0.517615318452683">
        <stand>1.3723328335906324e-07 1.75080167755102e-05 0.0 0.00016556961396166283 2.016146694255681e-08 0.0004966393583538523 1.4723636037939965e-07 0.0</stand>
        <channel-parameters>0.24164899454120997 9.306297992533257e-05 0.3315635756721516 0.18812725174857536 0.2019123924375452 1.1400221230401003e-07 0.00014872728590815173</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.0005088121211220448" sigma-channel="0.57537007298412" sigma-noise="0.14934059247053816" total="0.5944355241192922">
        <stand>1.5223999853506286e-07 1.6244706261920812e-05 0.0 8.438632710657085e-05 0.00024364998038955318 0.0002525368369406153 0.00035828011636682177 0.0</stand>
        <channel-parameters>0.27285575721868227 9.317837737058543e-05 3.264679567176542e-05 0.35582258960692503 0.360542144620704 0.00026593858507674585 0.00015114477138371</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00040127908353004463" sigma-channel="0.4965358060877922" sigma-noise="0.15527535281058666" total="0.5202484050361026">
        <stand>9.847113853522725e-08 3.374691745766916e-05 0.0 8.119698226893565e-05 0.00017229553704429398 0.00025373540931422514 0.0002433632650780141 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00018847097684951197 0.3342502986097602 0.20182177587178582 0.1891555980669372 0.0001834597139974949 0.00010590480441621678</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00048485805800264415" sigma-channel="0.5821130894466265" sigma-noise="0.15443319089880647" total="0.6022503586081289">
        <stand>7.76430111428676e-08 2.2979327801041924e-05 0.0 0.0001193118278638924 0.0001722734862135464 0.000252792559575532 0.00035600805661997254 0.0</stand>
        <channel-parameters>0.2710539062347345 0.0001231514842708081 4.37449309040355e-05 0.3645701878417089 0.36396966229506184 0.0002709989974339926 3.695272763537663e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.0004008781749305076" sigma-channel="0.494458483911711" sigma-noise="0.15308884479350324" total="0.517615250370184">
        <stand>1.3723328335906324e-07 3.3751312232488436e-05 0.0 8.121105553680422e-05 0.0001722554398918767 0.0002529765742188409 0.00024351554777463197 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00018076468497491946 0.3315635756721516 0.18812725174857536 0.2019123924375452 0.00018854928976236144 7.576249914671716e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00048638518059474346" sigma-channel="0.5753700709149892" sigma-noise="0.14934059247053816" total="0.5944355033430582">
        <stand>1.5223999853506286e-07 2.297563878540283e-05 0.0 0.00011930212871699048 0.0001723190910604978 0.00025251741797834454 0.00035826069740455105 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00013313947336032856 3.264679567176542e-05 0.35582258960692503 0.360542144620704 0.00026592417107185407 0.00010689933110898846</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005244924536013009" sigma-channel="0.4965357783348074" sigma-noise="0.15527535281058666" total="0.5202484881759283">
        <stand>9.847113853522725e-08 1.7499381262130295e-05 0.0 0.00016557756470933835 2.5041381381812345e-08 0.0004973631423197337 2.644679274942812e-07 0.0</stand>
        <channel-parameters>0.24148000893621457 9.872143306896976e-05 0.3342502986097602 0.20182177587178582 0.1891555980669372 1.993694912174088e-07 0.00020757635151823274</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005073853117938765" sigma-channel="0.5821130846420388" sigma-noise="0.15443319089880647" total="0.6022503725216874">
        <stand>7.76430111428676e-08 1.6239161661485713e-05 0.0 8.436699109387153e-05 0.0002436759049944347 0.0002528209647655613 0.0003560364618100018 0.0</stand>
        <channel-parameters>0.2710539062347345 9.052466790787337e-05 4.37449309040355e-05 0.3645701878417089 0.36396966229506184 0.0002710206199166211 5.2265954674514926e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.0947533158491374e-05" sigma-channel="0.4944584819947768" sigma-noise="0.15308884479350324" total="0.5176150958119744">
        <stand>1.3723328335906324e-07 4.999080577367812e-05 0.0 3.1277578716552402e-06 2.0161466942535717e-08 9.313790083829402e-06 1.472363603793698e-07 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00026844586250913895 0.3315635756721516 0.18812725174857536 0.2019123924375452 1.1400221230398692e-07 2.7891757763899356e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0005087908707308709" sigma-channel="0.5753700731652482" sigma-noise="0.14934059247053816" total="0.5944355242764219">
        <stand>1.5223999853506286e-07 1.6250085651691203e-05 0.0 8.437338113172373e-05 0.00024364998038955318 0.0002524979990160739 0.00035828011636682177 0.0</stand>
        <channel-parameters>0.27285575721868227 9.433020923066369e-05 3.264679567176542e-05 0.35582258960692503 0.360542144620704 0.00026593858507674585 0.000151119804068415</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.0004016046491823423" sigma-channel="0.49653580622222515" sigma-noise="0.15527535281058666" total="0.520248405415626">
        <stand>9.847113853522725e-08 3.3742195319963914e-05 0.0 8.122150640140334e-05 0.00017229553704429398 0.0002537354093142252 0.00024389220093300282 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0001884448922973919 0.3342502986097602 0.20182177587178582 0.1891555980669372 0.00018385845297992984 0.00010589002218959187</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0004849040596804676" sigma-channel="0.5821130903375428" sigma-noise="0.15443319089880647" total="0.6022503595062925">
        <stand>7.76430111428676e-08 2.2971459070131428e-05 0.0 0.00011933076465724526 0.00017227348621354636 0.000252792559575532 0.00035606486700003113 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00012720459682192316 4.37449309040355e-05 0.3645701878417089 0.36396966229506184 0.0002710422423992496 3.69400880399879e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00040106080089416827" sigma-channel="0.4944584839898953" sigma-noise="0.15308884479350324" total="0.5176152505863413">
        <stand>1.3723328335906324e-07 3.374751031669989e-05 0.0 8.123080055320339e-05 0.0001722554398918767 0.00025297657421884085 0.00024381002049539088 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00018074415745955206 0.3315635756721516 0.18812725174857536 0.2019123924375452 0.00018877729418696946 7.57539625378245e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00048641670981355926" sigma-channel="0.5753700706582968" sigma-noise="0.14934059247053816" total="0.5944355031203977">
        <stand>1.5223999853506286e-07 2.2970259395632434e-05 0.0 0.00011931507469183761 0.00017231909106049783 0.00025251741797834454 0.00035829953532909254 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00013198764150025038 3.264679567176542e-05 0.35582258960692503 0.360542144620704 0.00026595299908163764 0.00010687436379369347</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005244924536013008" sigma-channel="0.4965357776740094" sigma-noise="0.15527535281058666" total="0.5202484875452492">
        <stand>9.847113853522725e-08 1.7499381262130295e-05 0.0 0.00016557756470933835 2.504138138176141e-08 0.0004973631423197336 2.6446792749426716e-07 0.0</stand>
        <channel-parameters>0.24148000893621457 9.533992694535876e-05 0.3342502986097602 0.20182177587178582 0.1891555980669372 1.9936949121739818e-07 0.00020757635151823266</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005073853117938765" sigma-channel="0.5821130841043025" sigma-noise="0.15443319089880647" total="0.6022503720019313">
        <stand>7.764301114286763e-08 1.623916166148571e-05 0.0 8.436699109387155e-05 0.0002436759049944347 0.0002528209647655613 0.0003560364618100018 0.0</stand>
        <channel-parameters>0.2710539062347345 8.699809672056471e-05 4.3744930904113946e-05 0.3645701878417089 0.36396966229506184 0.0002710206199166211 5.226595467451491e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.0947533158491394e-05" sigma-channel="0.49445848414508436" sigma-noise="0.15308884479350324" total="0.5176150978660834">
        <stand>1.3723328335906324e-07 4.999080577367812e-05 0.0 3.127757871655273e-06 2.016146694252697e-08 9.3137900838295e-06 1.472363603793557e-07 0.0</stand>
        <channel-parameters>0.24164899454120997 0.0002723777830149096 0.3315635756721516 0.18812725174857536 0.2019123924375452 1.14002212303976e-07 2.789175776389965e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0005087908707308709" sigma-channel="0.5753700727922432" sigma-noise="0.14934059247053816" total="0.5944355239153803">
        <stand>1.5223999853506286e-07 1.6250085651691206e-05 0.0 8.43733811317237e-05 0.00024364998038955318 0.0002524979990160739 0.00035828011636682177 0.0</stand>
        <channel-parameters>0.27285575721868227 9.20269327978107e-05 3.264679567178011e-05 0.35582258960692503 0.360542144620704 0.00026593858507674585 0.00015111980406841497</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.0004012790835300447" sigma-channel="0.49653580481578224" sigma-noise="0.15527535281058666" total="0.52024840382207">
        <stand>9.847113853522725e-08 3.374691745766917e-05 0.0 8.11969822689357e-05 0.00017229553704429393 0.00025373540931422514 0.00024336326507801422 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00018508947072590093 0.3342502986097602 0.20182177587178582 0.1891555980669372 0.000183459713997495 0.00010590480441621675</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.0004848580580026442" sigma-channel="0.5821130902033882" sigma-noise="0.15443319089880647" total="0.6022503593395869">
        <stand>7.764301114286763e-08 2.2979327801041924e-05 0.0 0.00011931182786389236 0.00017227348621354644 0.000252792559575532 0.00035600805661997254 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00012667805545811675 4.3744930904113946e-05 0.3645701878417089 0.36396966229506184 0.0002709989974339926 3.6952727635376636e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00040087817493050765" sigma-channel="0.4944584853647801" sigma-noise="0.15308884479350324" total="0.5176152517582465">
        <stand>1.3723328335906324e-07 3.3751312232488436e-05 0.0 8.121105553680423e-05 0.00017225543989187676 0.0002529765742188409 0.00024351554777463208 0.0</stand>
        <channel-parameters>0.24164899454120997 0.0001846966054806901 0.3315635756721516 0.18812725174857536 0.2019123924375452 0.00018854928976236153 7.576249914671716e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00048638518059474346" sigma-channel="0.5753700703866258" sigma-noise="0.14934059247053816" total="0.594435502831641">
        <stand>1.5223999853506286e-07 2.297563878540283e-05 0.0 0.00011930212871699051 0.00017231909106049778 0.00025251741797834454 0.00035826069740455105 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00013083619692747563 3.264679567178011e-05 0.35582258960692503 0.360542144620704 0.00026592417107185407 0.0001068993311089885</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.109988655265883e-05" sigma-channel="0.4965358011993012" sigma-noise="0.15527535281058666" total="0.5202482481222618">
        <stand>9.847113853522725e-08 4.998973151550278e-05 0.0 3.1590760389993626e-06 2.5041381381740307e-08 1.010767630871665e-05 2.6446792749423735e-07 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00027481292995432306 0.3342502986097602 0.20182177587178582 0.1891555980669372 1.9936949121737568e-07 4.218475087575904e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0005073541099119547" sigma-channel="0.5821130845592596" sigma-noise="0.15443319089880647" total="0.6022503724153899">
        <stand>7.764301114286763e-08 1.6247030392396216e-05 0.0 8.434805430051871e-05 0.0002436759049944347 0.00025276415438550275 0.0003560364618100018 0.0</stand>
        <channel-parameters>0.2710539062347345 8.999812654406699e-05 4.3744930904113946e-05 0.3645701878417089 0.36396966229506184 0.0002710206199166211 5.2253315079126183e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.0005238038954637092" sigma-channel="0.49445844099725383" sigma-noise="0.15308884479350324" total="0.517615319174544">
        <stand>1.3723328335906324e-07 1.75080167755102e-05 0.0 0.00016556961396166288 2.0161466942548066e-08 0.0004966393583538523 1.4723636037932586e-07 0.0</stand>
        <channel-parameters>0.24164899454120997 9.699490043110321e-05 0.3315635756721516 0.18812725174857536 0.2019123924375452 1.1400221230395291e-07 0.00014872728590815178</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.0005088121211220448" sigma-channel="0.5753700733617345" sigma-noise="0.14934059247053816" total="0.5944355244847953">
        <stand>1.5223999853506286e-07 1.624470626192081e-05 0.0 8.438632710657084e-05 0.00024364998038955318 0.0002525368369406153 0.00035828011636682177 0.0</stand>
        <channel-parameters>0.27285575721868227 9.54816538034384e-05 3.264679567178011e-05 0.35582258960692503 0.360542144620704 0.00026593858507674585 0.00015114477138371006</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.0004016046491823421" sigma-channel="0.4965358049503929" sigma-noise="0.15527535281058666" total="0.520248404201763">
        <stand>9.847113853522725e-08 3.374219531996392e-05 0.0 8.122150640140327e-05 0.00017229553704429393 0.0002537354093142251 0.00024389220093300274 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00018506338617378093 0.3342502986097602 0.20182177587178582 0.1891555980669372 0.00018385845297992976 0.00010589002218959182</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.00048490405968046763" sigma-channel="0.5821130895775913" sigma-noise="0.15443319089880647" total="0.6022503587717513">
        <stand>7.764301114286763e-08 2.2971459070131417e-05 0.0 0.00011933076465724522 0.00017227348621354647 0.000252792559575532 0.00035606486700003113 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00012367802563461447 4.3744930904113946e-05 0.3645701878417089 0.36396966229506184 0.0002710422423992496 3.694008803998792e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.0004010608008941683" sigma-channel="0.49445848544280124" sigma-noise="0.15308884479350324" total="0.517615251974248">
        <stand>1.3723328335906324e-07 3.374751031669988e-05 0.0 8.123080055320339e-05 0.00017225543989187676 0.00025297657421884096 0.00024381002049539077 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00018467607796532267 0.3315635756721516 0.18812725174857536 0.2019123924375452 0.00018877729418696938 7.575396253782454e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00048641670981355926" sigma-channel="0.5753700711912696" sigma-noise="0.14934059247053816" total="0.5944355036362764">
        <stand>1.5223999853506286e-07 2.2970259395632444e-05 0.0 0.00011931507469183765 0.00017231909106049775 0.00025251741797834454 0.00035829953532909254 0.0</stand>
        <channel-parameters>0.27285575721868227 0.0001342909179331034 3.264679567178011e-05 0.35582258960692503 0.360542144620704 0.00026595299908163764 0.00010687436379369334</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.000509630411849957" sigma-channel="0.5364806460781031" sigma-noise="0.15527535281058666" total="0.5584999360160999">
        <stand>3.189691948767817e-08 1.62417066779359e-05 0.0 8.437666750129613e-05 0.00024362773300550848 0.000253760450695607 0.0003585960150139234 0.0</stand>
        <channel-parameters>0.24148000893621457 9.128951201659306e-05 3.435606078669995e-05 0.34961512315689347 0.3275180325239118 0.00027032807245582597 0.00010168982292652747</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236463301787758" sigma-channel="0.5502157686681318" sigma-noise="0.15443319089880647" total="0.5714781507177064">
        <stand>2.7002159224988164e-07 1.7508132600608945e-05 0.0 0.0001655828243620067 2.8405190029275162e-08 0.0004964684645699668 5.124918187827271e-07 0.0</stand>
        <channel-parameters>0.2710539062347345 9.616362940548608e-05 0.37526894261166227 0.2105157862083707 0.2100558875388758 3.9011692713319024e-07 0.00010647446044105055</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.000509472781952176" sigma-channel="0.5356684233354946" sigma-noise="0.15308884479350324" total="0.557114991470755">
        <stand>1.6477732117639245e-08 1.6244187037313215e-05 0.0 8.434196542767821e-05 0.00024366278413501144 0.0002529564127518983 0.00035892419173013827 0.0</stand>
        <channel-parameters>0.24164899454120997 8.973235632508656e-05 2.7434669984553658e-05 0.32595890412791256 0.3497100579833891 0.00027790792845752406 7.29627865785853e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.0884803371954325e-05" sigma-channel="0.5725323500628804" sigma-noise="0.14934059247053816" total="0.5916890289816427">
        <stand>4.96369980539393e-08 4.999503380148202e-05 0.0 3.1631939892962504e-06 1.9418962270732245e-08 8.867437588791454e-06 1.058169579236566e-06 0.0</stand>
        <channel-parameters>0.27285575721868227 0.0002875334599469281 0.40961978370995833 0.20549794659941298 0.20814699529806993 7.854416357990427e-07 5.500332421532667e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00048727600859547375" sigma-channel="0.5364806488759877" sigma-noise="0.15527535281058666" total="0.5584999187526901">
        <stand>3.189691948767817e-08 2.2967383009663084e-05 0.0 0.00011930605490789847 0.00017229553704429393 0.00025373540931422514 0.00035862105639530514 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00012844138385263455 3.435606078669995e-05 0.34961512315689347 0.3275180325239118 0.0002703469499337598 7.189729612149693e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.0004005615117412065" sigma-channel="0.5502158147508708" sigma-noise="0.15443319089880647" total="0.5714780955580682">
        <stand>2.7002159224988164e-07 3.3748550396329014e-05 0.0 8.123921089434702e-05 0.0001722734862135464 0.000252792559575532 0.00024316341317565197 0.0</stand>
        <channel-parameters>0.2710539062347345 0.0001846471490902341 0.37526894261166227 0.2105157862083707 0.2100558875388758 0.0001850998592809163 5.421051873817941e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0004871092880145981" sigma-channel="0.5356684272354436" sigma-noise="0.15308884479350324" total="0.5571149752183668">
        <stand>1.6477732117639245e-08 2.2971363775010546e-05 0.0 0.00011932159183053898 0.00017225543989187676 0.0002529765742188409 0.0003589443531970809 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00012200242863949833 2.7434669984553658e-05 0.32595890412791256 0.3497100579833891 0.0002779235390840624 5.157861607943442e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00040005771419215333" sigma-channel="0.5725323603638187" sigma-noise="0.14934059247053816" total="0.5916891720062077">
        <stand>4.96369980539393e-08 3.374580689508626e-05 0.0 8.122616905421609e-05 0.0001723190910604978 0.00025251741797834454 0.00024259181081031657 0.0</stand>
        <channel-parameters>0.27285575721868227 0.0001937686012987665 0.40961978370995833 0.20549794659941298 0.20814699529806993 0.00018006727130804155 0.00015662410124004354</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.000509602933264306" sigma-channel="0.5364806455544366" sigma-noise="0.15527535281058666" total="0.558499935488006">
        <stand>3.189691948767817e-08 1.6248643575436583e-05 0.0 8.435997324704159e-05 0.00024362773300550848 0.0002537103679328434 0.0003585960150139234 0.0</stand>
        <channel-parameters>0.24148000893621457 8.818349099237122e-05 3.435606078669995e-05 0.34961512315689347 0.3275180325239118 0.00027032807245582597 0.0001016680535041293</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.0918494315767067e-05" sigma-channel="0.5502158177723872" sigma-noise="0.15443319089880647" total="0.5714779603543929">
        <stand>2.7002159224988164e-07 4.9994324654490875e-05 0.0 3.132221032383547e-06 2.8405190029296262e-08 9.11665458109727e-06 5.124918187826973e-07 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00027315985267011776 0.37526894261166227 0.2105157862083707 0.2100558875388758 3.901169271331676e-07 1.9551906874094317e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.0005094948509104285" sigma-channel="0.5356684226689875" sigma-noise="0.15308884479350324" total="0.5571149908500879">
        <stand>1.6477732117639245e-08 1.6238601960854717e-05 0.0 8.435540640563992e-05 0.00024366278413501144 0.0002529967356857834 0.00035892419173013827 0.0</stand>
        <channel-parameters>0.24164899454120997 8.565052625871982e-05 2.7434669984553658e-05 0.32595890412791256 0.3497100579833891 0.00027790792845752406 7.297532355317648e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005233657170320835" sigma-channel="0.5725323692918979" sigma-noise="0.14934059247053816" total="0.5916892768659233">
        <stand>4.96369980539393e-08 1.7500241887869996e-05 0.0 0.00016559651424899837 1.941896227071114e-08 0.0004961673983678977 1.0581695792365362e-06 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00010002487334567898 0.40961978370995833 0.20549794659941298 0.20814699529806993 7.854416357990204e-07 0.00030776490787365774</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.0004872353898423156" sigma-channel="0.5364806481252452" sigma-noise="0.15527535281058666" total="0.558499917996109">
        <stand>3.189691948767817e-08 2.297431990716377e-05 0.0 0.00011928936065364394 0.0001722955370442939 0.00025373540931422514 0.0003585709736325417 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00012533536282841276 3.435606078669995e-05 0.34961512315689347 0.3275180325239118 0.0002703091949778922 7.191906554389515e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00040117937978950815" sigma-channel="0.5502158150245482" sigma-noise="0.15443319089880647" total="0.5714780962549744">
        <stand>2.7002159224988164e-07 3.375390685877081e-05 0.0 8.121139243527611e-05 0.0001722734862135464 0.00025279255957553196 0.0002441883968132174 0.0</stand>
        <channel-parameters>0.2710539062347345 0.0001846763329853697 0.37526894261166227 0.2105157862083707 0.2100558875388758 0.00018588009313518265 5.421913239028055e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.000487076546268561" sigma-channel="0.5356684281656718" sigma-noise="0.15308884479350324" total="0.5571149760841587">
        <stand>1.6477732117639245e-08 2.2976948851469043e-05 0.0 0.00011930815085257727 0.0001722554398918768 0.0002529765742188409 0.00035890403026319576 0.0</stand>
        <channel-parameters>0.24164899454120997 0.0001260842587058651 2.7434669984553658e-05 0.32595890412791256 0.3497100579833891 0.0002778923178309858 5.1591153054025564e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00040134103291608646" sigma-channel="0.5725323608718457" sigma-noise="0.14934059247053816" total="0.5916891733668661">
        <stand>4.96369980539393e-08 3.374946879426575e-05 0.0 8.120715120548602e-05 0.0001723190910604978 0.0002525174179783446 0.0002447081499687898 0.0</stand>
        <channel-parameters>0.27285575721868227 0.0001937897319938406 0.40961978370995833 0.20549794659941298 0.20814699529806993 0.0001816381545796397 0.0001566411390551468</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.000509602933264306" sigma-channel="0.5364806461209255" sigma-noise="0.15527535281058666" total="0.5584999360321605">
        <stand>3.1896919487678175e-08 1.6248643575436586e-05 0.0 8.435997324704159e-05 0.00024362773300550848 0.00025371036793284335 0.0003585960150139234 0.0</stand>
        <channel-parameters>0.24148000893621457 9.156499711598226e-05 3.435606078671193e-05 0.3496151231568935 0.32751803252391176 0.00027032807245582597 0.00010166805350412926</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.091849431576707e-05" sigma-channel="0.5502158160328892" sigma-noise="0.15443319089880647" total="0.5714779586796138">
        <stand>2.7002159224988164e-07 4.9994324654490875e-05 0.0 3.132221032383563e-06 2.8405190029245318e-08 9.116654581097319e-06 5.124918187827707e-07 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00026963328148280904 0.37526894261166227 0.21051578620837066 0.21005588753887586 3.9011692713322343e-07 1.9551906874094423e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0005094948509104286" sigma-channel="0.5356684233121113" sigma-noise="0.15308884479350324" total="0.5571149914684541">
        <stand>1.6477732117639262e-08 1.623860196085471e-05 0.0 8.435540640563992e-05 0.00024366278413501144 0.00025299673568578347 0.00035892419173013827 0.0</stand>
        <channel-parameters>0.24164899454120997 8.958244676449042e-05 2.7434669984622962e-05 0.32595890412791256 0.3497100579833891 0.00027790792845752406 7.297532355317646e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005233657170320835" sigma-channel="0.5725323696989272" sigma-noise="0.14934059247053816" total="0.5916892772597744">
        <stand>4.9636998053939266e-08 1.7500241887869996e-05 0.0 0.00016559651424899832 1.9418962270702404e-08 0.0004961673983678976 1.05816957923661e-06 0.0</stand>
        <channel-parameters>0.27285575721868227 0.000102328149778532 0.40961978370995833 0.20549794659941292 0.20814699529807 7.854416357990753e-07 0.00030776490787365763</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.0004872760085954738" sigma-channel="0.5364806480770622" sigma-noise="0.15527535281058666" total="0.5584999179852629">
        <stand>3.1896919487678175e-08 2.2967383009663084e-05 0.0 0.00011930605490789847 0.00017229553704429398 0.00025373540931422514 0.0003586210563953052 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0001250598777290235 3.435606078671193e-05 0.3496151231568935 0.32751803252391176 0.0002703469499337598 7.189729612149693e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.00040056151174120656" sigma-channel="0.5502158135786889" sigma-noise="0.15443319089880647" total="0.5714780944294982">
        <stand>2.7002159224988164e-07 3.374855039632902e-05 0.0 8.123921089434699e-05 0.00017227348621354644 0.000252792559575532 0.00024316341317565197 0.0</stand>
        <channel-parameters>0.2710539062347345 0.0001811205779029255 0.37526894261166227 0.21051578620837066 0.21005588753887586 0.0001850998592809163 5.421051873817941e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.0004871092880145981" sigma-channel="0.5356684281453981" sigma-noise="0.15308884479350324" total="0.557114976093292">
        <stand>1.6477732117639262e-08 2.2971363775010543e-05 0.0 0.00011932159183053902 0.0001722554398918767 0.0002529765742188409 0.0003589443531970809 0.0</stand>
        <channel-parameters>0.24164899454120997 0.00012593434914526897 2.7434669984622962e-05 0.32595890412791256 0.3497100579833891 0.0002779235390840624 5.1578616079434416e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.0004000577141921533" sigma-channel="0.5725323611479757" sigma-noise="0.14934059247053816" total="0.5916891727649765">
        <stand>4.9636998053939266e-08 3.3745806895086266e-05 0.0 8.122616905421611e-05 0.00017231909106049778 0.00025251741797834454 0.00024259181081031652 0.0</stand>
        <channel-parameters>0.27285575721868227 0.0001960718777316195 0.40961978370995833 0.20549794659941292 0.20814699529807 0.00018006727130804153 0.00015662410124004354</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.000509630411849957" sigma-channel="0.5364806455133507" sigma-noise="0.15527535281058666" total="0.5584999354736134">
        <stand>3.1896919487678175e-08 1.62417066779359e-05 0.0 8.437666750129616e-05 0.00024362773300550848 0.00025376045069560704 0.0003585960150139234 0.0</stand>
        <channel-parameters>0.24148000893621457 8.790800589298207e-05 3.435606078671193e-05 0.3496151231568935 0.32751803252391176 0.00027032807245582597 0.00010168982292652751</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236463301787758" sigma-channel="0.5502157680630791" sigma-noise="0.15443319089880647" total="0.5714781501351652">
        <stand>2.7002159224988164e-07 1.7508132600608945e-05 0.0 0.0001655828243620067 2.840519002922422e-08 0.0004964684645699668 5.12491818782741e-07 0.0</stand>
        <channel-parameters>0.2710539062347345 9.263705821817743e-05 0.37526894261166227 0.21051578620837066 0.21005588753887586 3.901169271332007e-07 0.00010647446044105055</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.000509472781952176" sigma-channel="0.5356684226912705" sigma-noise="0.15308884479350324" total="0.5571149908513309">
        <stand>1.6477732117639262e-08 1.6244187037313215e-05 0.0 8.43419654276782e-05 0.00024366278413501144 0.0002529564127518983 0.00035892419173013827 0.0</stand>
        <channel-parameters>0.24164899454120997 8.580043581931592e-05 2.7434669984622962e-05 0.32595890412791256 0.3497100579833891 0.00027790792845752406 7.296278657858533e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.088480337195431e-05" sigma-channel="0.5725323512242498" sigma-noise="0.14934059247053816" total="0.5916890301054113">
        <stand>4.9636998053939266e-08 4.999503380148202e-05 0.0 3.1631939892962334e-06 1.9418962270723507e-08 8.867437588791403e-06 1.05816957923658e-06 0.0</stand>
        <channel-parameters>0.27285575721868227 0.0002898367363797811 0.40961978370995833 0.20549794659941292 0.20814699529807 7.854416357990532e-07 5.500332421532637e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.0004872353898423156" sigma-channel="0.5364806489259071" sigma-noise="0.15527535281058666" total="0.5584999187652041">
        <stand>3.1896919487678175e-08 2.2974319907163765e-05 0.0 0.00011928936065364391 0.00017229553704429398 0.00025373540931422514 0.0003585709736325416 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00012871686895202374 3.435606078671193e-05 0.3496151231568935 0.32751803252391176 0.00027030919497789217 7.191906554389524e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.00040117937978950826" sigma-channel="0.5502158138521794" sigma-noise="0.15443319089880647" total="0.5714780951262245">
        <stand>2.7002159224988164e-07 3.375390685877079e-05 0.0 8.121139243527616e-05 0.00017227348621354644 0.00025279255957553207 0.00024418839681321743 0.0</stand>
        <channel-parameters>0.2710539062347345 0.00018114976179806102 0.37526894261166227 0.21051578620837066 0.21005588753887586 0.00018588009313518267 5.4219132390280566e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.000487076546268561" sigma-channel="0.535668427254617" sigma-noise="0.15308884479350324" total="0.5571149752081757">
        <stand>1.6477732117639262e-08 2.297694885146906e-05 0.0 0.00011930815085257731 0.00017225543989187668 0.0002529765742188409 0.00035890403026319576 0.0</stand>
        <channel-parameters>0.24164899454120997 0.0001221523382000945 2.7434669984622962e-05 0.32595890412791256 0.3497100579833891 0.0002778923178309858 5.159115305402553e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00040134103291608635" sigma-channel="0.5725323616560876" sigma-noise="0.14934059247053816" total="0.5916891741257171">
        <stand>4.9636998053939266e-08 3.3749468794265754e-05 0.0 8.1207151205486e-05 0.00017231909106049778 0.0002525174179783445 0.0002447081499687898 0.0</stand>
        <channel-parameters>0.27285575721868227 0.00019609300842669358 0.40961978370995833 0.20549794659941292 0.20814699529807 0.0001816381545796397 0.00015664113905514674</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.0127433541032862" sigma-channel="1.2643145719510755" sigma-noise="0.15527535281058666" total="1.6273447309401463">
        <stand>8.832221768088329e-08 2.386442788597121e-05 1.0077172772233078 5.743184568143132e-05 1.8085244063748462e-20 0.00021328370317065545 2.5434168635684346e-20 0.10077172772233076</stand>
        <channel-parameters>0.24148000893621457 0.7634909424867995 0.2363845609681971 0.2854289636056101 0.2674204383282552 1.3633584766569322e-20 0.8651007329252702</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.3073823956742086" sigma-channel="1.041847581438133" sigma-noise="0.15443319089880647" total="2.536396954986921">
        <stand>3.922760574497551e-08 2.386137365445003e-05 1.0077552436985706 5.742449540451548e-05 1.4175219735747005e-20 2.073231096256837 5.226294081247623e-22 0.10077552436985705</stand>
        <channel-parameters>0.2710539062347346 0.7529575080197578 0.2653068591778036 0.29770842955427534 0.29717804084724825 3.9783382144780878e-22 0.44463280070613603</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.0125064509986565" sigma-channel="1.099003618960249" sigma-noise="0.15308884479350324" total="1.5021366323346983">
        <stand>9.73424881357658e-09 2.385887408220642e-05 1.007481557693025 5.74184799639589e-05 1.9635407840641187e-20 0.00017165455874020786 4.937558696769422e-21 0.10074815576930246</stand>
        <channel-parameters>0.24164899454121003 0.7460906087878421 0.23439619547269017 0.26615230132165063 0.28557289717989076 1.5203309342586777e-20 0.6208325199672897</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.307156118329985" sigma-channel="1.6183756501085664" sigma-noise="0.14934059247053816" total="2.822128932520848">
        <stand>8.715890060653905e-08 2.3867690321729935e-05 1.0076869165300812 5.743969702016592e-05 7.516308114522728e-21 2.0730128073688134 7.181541029349037e-21 0.1007686916530081</stand>
        <channel-parameters>0.27285575721868227 0.7976771241763481 0.2896996285263159 0.2905230096415827 0.29434935133806545 5.330602433042359e-21 1.2858575549609168</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.012743319386057" sigma-channel="1.2639522062278756" sigma-noise="0.15527535281058666" total="1.627063196615256">
        <stand>8.832221768088329e-08 2.386442788597121e-05 1.0077172427890764 5.743184568143132e-05 1.073631949181258e-20 0.00021275476731566687 1.8085244063748462e-20 0.10077172427890764</stand>
        <channel-parameters>0.24148000893621457 0.7632300185056161 0.2363845609681971 0.2854289636056101 0.2674204383282552 8.09358841697925e-21 0.8648014101512674</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.3065947741235417" sigma-channel="1.0415921665902783" sigma-noise="0.15443319089880647" total="2.5355755370265447">
        <stand>3.922760574497551e-08 2.386137365445003e-05 1.0074201666373097 5.742449540451548e-05 5.226294081247623e-22 2.0725190233332174 5.226294081247623e-22 0.10074201666373095</stand>
        <channel-parameters>0.2710539062347346 0.7526942587872505 0.2653068591778036 0.29770842955427534 0.29717804084724825 3.9783382144780878e-22 0.444480086943792</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125064788109448" sigma-channel="1.0987100018869098" sigma-noise="0.15308884479350324" total="1.5019218462625414">
        <stand>9.73424881357658e-09 2.385887408220642e-05 1.0074815854169195 5.7418479963958895e-05 1.9635407840641187e-20 0.00017136008601944912 1.2286483268705305e-20 0.1007481585416919</stand>
        <channel-parameters>0.24164899454121003 0.74583697113121 0.23439619547269017 0.26615230132165063 0.28557289717989076 9.513181869337924e-21 0.6206175477883135</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.306660159220392" sigma-channel="1.617885943563761" sigma-noise="0.14934059247053816" total="2.8214426503254137">
        <stand>8.715890060653905e-08 2.3867690321729942e-05 1.0080219579425964 5.7439697020165933e-05 7.516308114522728e-21 2.0722962471360797 7.516308114522728e-21 0.10080219579425961</stand>
        <channel-parameters>0.27285575721868227 0.7974000447050903 0.2896996285263159 0.2905230096415827 0.29434935133806545 5.579088131506876e-21 1.2854130839171942</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.038230022499621" sigma-channel="3.4994691209919475" sigma-noise="0.15527535281058666" total="4.636942552327412">
        <stand>8.832221768088326e-08 2.3864427885971213e-05 3.023151797235132 5.743184568143131e-05 2.669726504648583e-20 0.0006393221736569778 3.2208958475437735e-20 0.30231517972351324</stand>
        <channel-parameters>0.24148000893621457 2.2902119034792157 0.23638456096819707 0.28542896360561015 0.26742043832825524 2.0125767988745194e-20 2.5950028760018076</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359560821407" sigma-channel="2.683467246705885" sigma-noise="0.15443319089880647" total="7.424962238608917">
        <stand>3.9227605744975505e-08 2.3861373654450026e-05 3.022930648590635 5.742449540451548e-05 1.5678882243742868e-21 6.218981215846891 9.455498633529538e-21 0.3022930648590635</stand>
        <channel-parameters>0.2710539062347345 2.258609274826766 0.2653068591778036 0.2977084295542753 0.2971780408472482 7.197676014001858e-21 1.333745688356064</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.037519375717516" sigma-channel="2.9567797668470575" sigma-noise="0.15308884479350324" total="4.241757506257952">
        <stand>9.734248813576583e-09 2.385887408220642e-05 3.0224447008034185 5.741847996395889e-05 2.0324369519260175e-20 0.0005146692034998649 3.1347756377164e-20 0.3022444700803419</stand>
        <channel-parameters>0.24164899454120994 2.2380181887068944 0.23439619547269017 0.2661523013216508 0.2855728971798909 2.4271950003077133e-20 1.862282587722893</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972341016286" sigma-channel="4.575164730305828" sigma-noise="0.14934059247053816" total="8.297848701145757">
        <stand>8.715890060653905e-08 2.386769032172994e-05 3.023395796445995 5.743969702016591e-05 1.1525537485664363e-20 6.218321861873706 1.1525537485664363e-20 0.30233957964459945</stand>
        <channel-parameters>0.27285575721868227 2.392754293057786 0.2896996285263159 0.29052300964158256 0.2943493513380654 8.554996471108702e-21 3.8571281938390287</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.038229987783516" sigma-channel="3.4990764005831028" sigma-noise="0.15527535281058666" total="4.6366461533068355">
        <stand>8.832221768088326e-08 2.386442788597121e-05 3.0231517628020197 5.743184568143131e-05 2.669726504648583e-20 0.0006387932378019892 2.1185571617533912e-20 0.302315176280202</stand>
        <channel-parameters>0.24148000893621457 2.2899509794980317 0.23638456096819707 0.28542896360561015 0.26742043832825524 2.0125767988745194e-20 2.594703553227805</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.920571944073257" sigma-channel="2.683169774688976" sigma-noise="0.15443319089880647" total="7.4241205326523065">
        <stand>3.9227605744975505e-08 2.3861373654450026e-05 3.0225955824170057 5.74244954045155e-05 1.5678882243742868e-21 6.21826914292327 1.5678882243742868e-21 0.30225955824170064</stand>
        <channel-parameters>0.2710539062347345 2.2583460255942582 0.2653068591778036 0.2977084295542753 0.2971780408472482 1.1935014643434263e-21 1.3335929745937198</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.0375194035288997" sigma-channel="2.9564523894208006" sigma-noise="0.15308884479350324" total="4.2415293293960294">
        <stand>9.734248813576583e-09 2.385887408220642e-05 3.0224447285264127 5.7418479963958895e-05 3.1347756377164e-20 0.0005143747307791062 2.0324369519260175e-20 0.3022444728526413</stand>
        <channel-parameters>0.24164899454120994 2.2377645510502613 0.23439619547269017 0.2661523013216508 0.2855728971798909 2.0004354398140494e-20 1.8620676155439162</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920476377098884" sigma-channel="4.574645106889169" sigma-noise="0.14934059247053816" total="8.297148531425009">
        <stand>8.715890060653905e-08 2.386769032172994e-05 3.023730826972036 5.743969702016593e-05 5.021506277605382e-22 6.217605301640971 5.021506277605382e-22 0.30237308269720353</stand>
        <channel-parameters>0.27285575721868227 2.3924772135865275 0.2896996285263159 0.29052300964158256 0.2943493513380654 3.727285476967755e-22 3.856683722795305</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.076460026684458" sigma-channel="6.941243909181383" sigma-noise="0.15527535281058666" total="9.226502256967814">
        <stand>8.832221768088323e-08 2.3864427885971206e-05 6.04630357725182 5.74318456814313e-05 2.445813959097411e-20 0.0012783798793864613 2.445813959097411e-20 0.6046303577251819</stand>
        <channel-parameters>0.24148000893621457 4.5802933449678385 0.23638456096819707 0.28542896360561015 0.26742043832825524 2.0515298982075743e-20 5.189856090616614</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.842325304742094" sigma-channel="5.276360509192286" sigma-noise="0.15443319089880647" total="14.814648145525371">
        <stand>3.9227605744975505e-08 2.3861373654450026e-05 6.045693745721052 5.742449540451549e-05 3.1357764487485736e-21 12.43760639523197 2.5182550164556223e-20 0.6045693745721052</stand>
        <channel-parameters>0.2710539062347345 4.517086925037278 0.26530685917780356 0.2977084295542753 0.2971780408472482 1.9169357885377422e-20 2.667415019830955</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.075038764387653" sigma-channel="5.8456031507928605" sigma-noise="0.15308884479350324" total="8.432117668757492">
        <stand>9.73424881357658e-09 2.385887408220642e-05 6.044889415469854 5.7418479963958895e-05 2.6869505466140573e-20 0.0010291911706393504 2.8936390501997545e-20 0.6044889415469855</stand>
        <channel-parameters>0.24164899454121 4.475909558585471 0.23439619547269017 0.26615230132165074 0.28557289717989087 1.7070382419746555e-20 3.7244576893562984</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.841696697442796" sigma-channel="9.095906259422561" sigma-noise="0.14934059247053816" total="16.563525613732143">
        <stand>8.715890060653903e-08 2.3867690321729935e-05 6.046959126526457 5.743969702016592e-05 1.0043012555210764e-21 12.436285443631043 1.0043012555210764e-21 0.6046959126526458</stand>
        <channel-parameters>0.2728557572186822 4.785370046379944 0.2896996285263159 0.2905230096415826 0.29434935133806545 7.45457095393551e-22 7.714034152156195</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.07645999197215" sigma-channel="6.940847935478095" sigma-noise="0.15527535281058666" total="9.226204340499898">
        <stand>8.832221768088323e-08 2.3864427885971206e-05 6.046303542822484 5.743184568143131e-05 2.3080216233736133e-20 0.0012778509435314727 2.6525024626831077e-20 0.6046303542822483</stand>
        <channel-parameters>0.24148000893621457 4.580032420986655 0.23638456096819707 0.28542896360561015 0.26742043832825524 1.480217774656098e-20 5.18955676784261</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.841537704203748" sigma-channel="5.27605793886746" sigma-noise="0.15443319089880647" total="14.813804474260875">
        <stand>3.9227605744975505e-08 2.3861373654450026e-05 6.045358716294229 5.742449540451549e-05 3.1357764487485736e-21 12.43689432230835 7.88761040915525e-21 0.6045358716294227</stand>
        <channel-parameters>0.2710539062347345 4.516823675804771 0.26530685917780356 0.2977084295542753 0.2971780408472482 6.0041745496584324e-21 2.667262306068612</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.075038792195981" sigma-channel="5.8452719764875845" sigma-noise="0.15308884479350324" total="8.431888104107957">
        <stand>9.73424881357658e-09 2.385887408220642e-05 6.044889443189808 5.74184799639589e-05 3.031431385923552e-20 0.0010288966979185917 3.031431385923552e-20 0.6044889443189809</stand>
        <channel-parameters>0.24164899454121 4.47565592092884 0.23439619547269017 0.26615230132165074 0.28557289717989087 2.0271079123449036e-20 3.724242717177321</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.841200717312056" sigma-channel="9.095383541627246" sigma-noise="0.14934059247053816" total="16.562824085245335">
        <stand>8.715890060653903e-08 2.386769032172994e-05 6.047294120309606 5.743969702016592e-05 1.0043012555210764e-21 12.435568883398311 1.20276881134249e-20 0.6047294120309604</stand>
        <channel-parameters>0.2728557572186822 4.785092966908685 0.2896996285263159 0.2905230096415826 0.29434935133806545 8.927725018805477e-21 7.713589681112473</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.127433365892665" sigma-channel="11.548060980045834" sigma-noise="0.15527535281058666" total="15.360557588012346">
        <stand>8.832221768088326e-08 2.3864427885971206e-05 10.077172617272112 5.74318456814313e-05 1.1482694643649817e-21 0.002130456820359106 1.1482694643649817e-21 1.0077172617272112</stand>
        <channel-parameters>0.24148000893621457 7.633735266952671 0.2363845609681971 0.28542896360561015 0.26742043832825524 2.5968732888703472e-21 8.64966037676969</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.07027962169436" sigma-channel="8.761346244946868" sigma-noise="0.15443319089880647" total="24.678388104928207">
        <stand>3.9227605744975505e-08 2.3861373654450026e-05 10.076044522837828 5.742449540451547e-05 3.820322784578562e-22 20.72910663441208 1.1250713935211825e-21 1.0076044522837824</stand>
        <channel-parameters>0.2710539062347346 7.528390458651296 0.26530685917780356 0.29770842955427534 0.29717804084724825 8.564222466778873e-22 4.445640795130813</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125064616246407" sigma-channel="9.718287172146045" sigma-noise="0.15308884479350324" total="14.035151414853479">
        <stand>9.73424881357658e-09 2.3858874082206416e-05 10.074815701693346 5.74184799639589e-05 2.2965389287299634e-21 0.0017152204601586646 1.1482694643649817e-21 1.0074815701693343</stand>
        <channel-parameters>0.24164899454121 7.459764718423576 0.23439619547269017 0.2661523013216508 0.2855728971798909 1.7781648353902663e-21 6.207357824867504</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.069329184426703" sigma-channel="15.140341551162722" sigma-noise="0.14934059247053816" total="27.594314521615956">
        <stand>8.715890060653903e-08 2.386769032172994e-05 10.078376919022167 5.7439697020165933e-05 4.616275928303727e-21 20.72690355264083 3.7086776883423916e-21 1.0078376919022167</stand>
        <channel-parameters>0.2728557572186822 7.97552438414282 0.2896996285263159 0.29052300964158256 0.2943493513380654 2.752819517155895e-21 12.85657542991242</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433331189351" sigma-channel="11.547664301782502" sigma-noise="0.15527535281058666" total="15.360259344800708">
        <stand>8.832221768088326e-08 2.386442788597121e-05 10.077172582851727 5.743184568143131e-05 5.7413473218249085e-22 0.0021299278845041173 5.7413473218249085e-22 1.0077172582851728</stand>
        <channel-parameters>0.24148000893621457 7.633474342971486 0.2363845609681971 0.28542896360561015 0.26742043832825524 2.1640610740586227e-21 8.649361053995687</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.069492059582146" sigma-channel="8.761042552652164" sigma-noise="0.15443319089880647" total="24.677544045284506">
        <stand>3.9227605744975505e-08 2.386137365445003e-05 10.075709580520979 5.742449540451547e-05 5.868200821000972e-22 20.72839456148846 2.279858744860404e-22 1.0075709580520975</stand>
        <channel-parameters>0.2710539062347346 7.528127209418786 0.26530685917780356 0.29770842955427534 0.29717804084724825 1.735464753281734e-22 4.445488081368467</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125064644047491" sigma-channel="9.717955170604794" sigma-noise="0.15308884479350324" total="14.034921550846844">
        <stand>9.73424881357658e-09 2.3858874082206423e-05 10.074815729406092 5.7418479963958895e-05 4.0189431252774365e-21 0.0017149259874379055 1.7224041965474727e-21 1.0074815729406092</stand>
        <channel-parameters>0.24164899454121 7.459511080766943 0.23439619547269017 0.2661523013216508 0.2855728971798909 1.3336236265426996e-21 6.207142852688528</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.068833165862326" sigma-channel="15.139818166049192" sigma-noise="0.14934059247053816" total="27.5936126730079">
        <stand>8.715890060653903e-08 2.386769032172994e-05 10.078711825704607 5.7439697020165933e-05 3.493377163773957e-21 20.7261869924081 3.1091722563246878e-21 1.0078711825704607</stand>
        <channel-parameters>0.2728557572186822 7.975247304671561 0.2896996285263159 0.29052300964158256 0.2943493513380654 2.3078279615168463e-21 12.856130958868695</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127421788576754" sigma-channel="1.2643166139689301" sigma-noise="0.15527535281058666" total="1.6273455860344184">
        <stand>8.832221768088329e-08 2.386442788597121e-05 1.0077161078101893 5.74318456814313e-05 1.073631949181258e-20 0.00021328370317083497 2.538674510680607e-16 0.10077161078101893</stand>
        <channel-parameters>0.24148000893621457 0.763494323992923 0.2363845609681971 0.28542896360561026 0.2674204383282552 1.9138384826850907e-16 0.8651007329252702</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.3073823956140647" sigma-channel="1.0418450327397146" sigma-noise="0.15443319089880647" total="2.5363959080327554">
        <stand>3.9227605744975465e-08 2.3861373654450023e-05 1.0077552435622257 5.742449540451548e-05 5.226294081247623e-22 2.0732310962568374 4.3603728225501183e-20 0.10077552435622253</stand>
        <channel-parameters>0.2710539062347346 0.7529539814485703 0.2653068591778036 0.29770842955427534 0.29717804084724825 3.319185173977375e-20 0.44463280070613603</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.012507626413361" sigma-channel="1.0990062882627707" sigma-noise="0.15308884479350324" total="1.5021393775500793">
        <stand>9.734248813576576e-09 2.385887408220642e-05 1.0074827272743887 5.7418479963958895e-05 4.937558696769422e-21 0.00017165455874002843 2.538985117570718e-16 0.10074827272743886</stand>
        <channel-parameters>0.24164899454121003 0.7460945407083479 0.23439619547269017 0.26615230132165063 0.28557289717989104 1.9660568454278228e-16 0.6208325199672897</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.3071561183711036" sigma-channel="1.6183745148536504" sigma-noise="0.14934059247053816" total="2.8221282815323008">
        <stand>8.715890060653905e-08 2.3867690321729942e-05 1.0076869166232925 5.7439697020165933e-05 2.2214157258394495e-20 2.073012807368813 2.1901726200948655e-20 0.10076869166232921</stand>
        <channel-parameters>0.27285575721868227 0.7976748208999153 0.28969962852631603 0.2905230096415827 0.29434935133806545 1.625687223640176e-20 1.2858575549609168</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.0127421441404463" sigma-channel="1.2639501643283986" sigma-noise="0.15527535281058666" total="1.627060878890039">
        <stand>8.832221768088329e-08 2.386442788597121e-05 1.007716073375958 5.743184568143132e-05 1.073631949181258e-20 0.00021275476731584634 2.5377237435641133e-16 0.1007716073375958</stand>
        <channel-parameters>0.24148000893621457 0.7632266369994923 0.2363845609681971 0.28542896360561026 0.2674204383282552 1.9128443130276685e-16 0.8648014101512674</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.3065947740633965" sigma-channel="1.0415947150280853" sigma-noise="0.15443319089880647" total="2.5355765838487696">
        <stand>3.9227605744975465e-08 2.3861373654450026e-05 1.0074201665009646 5.742449540451546e-05 5.226294081247623e-22 2.0725190233332174 1.5253432427859835e-20 0.10074201665009645</stand>
        <channel-parameters>0.2710539062347346 0.7526977853584376 0.2653068591778036 0.29770842955427534 0.29717804084724825 1.1611150138937733e-20 0.444480086943792</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.012507654225649" sigma-channel="1.098707332786321" sigma-noise="0.15308884479350324" total="1.5019206861163368">
        <stand>9.734248813576576e-09 2.3858874082206416e-05 1.007482754998283 5.74184799639589e-05 1.9635407840641187e-20 0.00017136008601926976 2.538002773043954e-16 0.1007482754998283</stand>
        <channel-parameters>0.24164899454121003 0.745833039210704 0.23439619547269017 0.26615230132165063 0.28557289717989104 1.9648974819551486e-16 0.6206175477883135</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.306660159261533" sigma-channel="1.6178870787703221" sigma-noise="0.14934059247053816" total="2.8214433013151012">
        <stand>8.715890060653905e-08 2.3867690321729942e-05 1.0080219580358076 5.7439697020165933e-05 7.181541029349037e-21 2.0722962471360797 7.538927985715588e-21 0.10080219580358073</stand>
        <channel-parameters>0.27285575721868227 0.7974023479815229 0.28969962852631603 0.2905230096415827 0.29434935133806545 5.59587545615087e-21 1.2854130839171942</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.038226496762783" sigma-channel="3.4994713340044292" sigma-noise="0.15527535281058666" total="4.636941912331946">
        <stand>8.832221768088326e-08 2.386442788597121e-05 3.0231482889957766 5.743184568143131e-05 2.669726504648583e-20 0.0006393221736575163 7.614864354017545e-16 0.3023148288995777</stand>
        <channel-parameters>0.24148000893621457 2.2902152849853388 0.23638456096819707 0.28542896360561015 0.26742043832825524 5.74047540030308e-16 2.5950028760018076</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.9213595606409735" sigma-channel="2.6834642784771545" sigma-noise="0.15443319089880647" total="7.424961165689038">
        <stand>3.922760574497547e-08 2.386137365445002e-05 3.0229306481815996 5.742449540451548e-05 1.5678882243742868e-21 6.218981215846892 8.69149189657892e-20 0.3022930648181599</stand>
        <channel-parameters>0.2710539062347345 2.2586057482555786 0.2653068591778036 0.2977084295542754 0.2971780408472483 6.616101929100045e-20 1.333745688356064</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.037522901961635" sigma-channel="2.956782742960804" sigma-noise="0.15308884479350324" total="4.2417621059428186">
        <stand>9.734248813576578e-09 2.3858874082206416e-05 3.0224482095475103 5.741847996395889e-05 2.583606294821209e-20 0.0005146692034993266 7.615853014026364e-16 0.302244820954751</stand>
        <channel-parameters>0.24164899454120994 2.2380221206273996 0.23439619547269017 0.2661523013216508 0.2855728971798909 5.896890257601987e-16 1.8622825877228937</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972341139664" sigma-channel="4.5751635257213" sigma-noise="0.14934059247053816" total="8.29784803707987">
        <stand>8.715890060653905e-08 2.386769032172994e-05 3.023395796725629 5.7439697020165933e-05 5.021506277605382e-22 6.218321861873705 5.481665944170428e-20 0.3023395796725628</stand>
        <channel-parameters>0.27285575721868227 2.392751989781354 0.2896996285263161 0.29052300964158256 0.2943493513380654 4.0688456279374604e-20 3.857128193839028</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.038226462046679" sigma-channel="3.4990741875762676" sigma-noise="0.15527535281058666" total="4.6366421729559475">
        <stand>8.832221768088326e-08 2.3864427885971213e-05 3.023148254562665 5.74318456814313e-05 1.5673878188582e-20 0.0006387932378025275 7.613613888570852e-16 0.30231482545626637</stand>
        <channel-parameters>0.24148000893621457 2.289947597991908 0.23638456096819707 0.28542896360561015 0.26742043832825524 5.739282137026844e-16 2.594703553227805</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.920571943892823" sigma-channel="2.683172742902137" sigma-noise="0.15443319089880647" total="7.424121605233892">
        <stand>3.922760574497547e-08 2.3861373654450013e-05 3.022595582007971 5.742449540451548e-05 9.455498633529538e-21 6.218269142923271 9.005111592337481e-20 0.30225955820079703</stand>
        <channel-parameters>0.2710539062347345 2.2583495521654458 0.2653068591778036 0.2977084295542754 0.2971780408472483 6.854832631280423e-20 1.33359297459372</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.0375229297730195" sigma-channel="2.956449413317057" sigma-noise="0.15308884479350324" total="4.241529780256157">
        <stand>9.734248813576578e-09 2.385887408220642e-05 3.022448237270505 5.741847996395889e-05 2.583606294821209e-20 0.0005143747307785679 7.614614605409046e-16 0.3022448237270504</stand>
        <channel-parameters>0.24164899454120994 2.2377606191297557 0.23439619547269017 0.2661523013216508 0.2855728971798909 5.8956313168985315e-16 1.8620676155439164</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.920476377222285" sigma-channel="4.574646311471859" sigma-noise="0.14934059247053816" total="8.297149195676443">
        <stand>8.715890060653905e-08 2.3867690321729945e-05 3.0237308272516703 5.743969702016593e-05 1.1525537485664363e-20 6.217605301640971 6.684520959824512e-20 0.3023730827251669</stand>
        <channel-parameters>0.27285575721868227 2.3924795168629616 0.2896996285263161 0.29052300964158256 0.2943493513380654 4.961681335890033e-20 3.8566837227953044</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.076452975210779" sigma-channel="6.941246140523981" sigma-noise="0.15527535281058666" total="9.226499291631548">
        <stand>8.832221768088323e-08 2.3864427885971206e-05 6.046296560773108 5.743184568143131e-05 2.1702292876498155e-20 0.0012783798793875383 1.5228833057852886e-15 0.6046296560773109</stand>
        <channel-parameters>0.24148000893621457 4.580296726473963 0.23638456096819707 0.2854289636056102 0.26742043832825524 1.1480286001044208e-15 5.189856090616614</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325304381227" sigma-channel="5.276357490098554" sigma-noise="0.15443319089880647" total="14.814647069913043">
        <stand>3.9227605744975465e-08 2.3861373654450026e-05 6.045693744902981 5.742449540451546e-05 3.1357764487485736e-21 12.437606395231972 1.8544504892674318e-19 0.604569374490298</stand>
        <channel-parameters>0.2710539062347345 4.517083398466089 0.26530685917780356 0.29770842955427534 0.29717804084724825 1.411637220106263e-19 2.6674150198309556</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.075045816875894" sigma-channel="5.845606161418679" sigma-noise="0.15308884479350324" total="8.432124836952875">
        <stand>9.734248813576576e-09 2.385887408220642e-05 6.044896432958039 5.74184799639589e-05 2.6180543787521586e-20 0.0010291911706382737 1.523103084560768e-15 0.6044896432958039</stand>
        <channel-parameters>0.24164899454121 4.475913490505977 0.23439619547269017 0.26615230132165074 0.2855728971798909 1.1793097699907185e-15 3.724457689356298</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.841696697689564" sigma-channel="9.095905047665555" sigma-noise="0.14934059247053816" total="16.563524948498653">
        <stand>8.715890060653903e-08 2.3867690321729945e-05 6.046959127085726 5.743969702016592e-05 1.0043012555210764e-21 12.436285443631043 1.2106129831887784e-19 0.6046959127085727</stand>
        <channel-parameters>0.2728557572186822 4.785367743103511 0.28969962852631614 0.2905230096415826 0.29434935133806545 8.985949515968612e-20 7.714034152156193</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.07645294049847" sigma-channel="6.940845704136248" sigma-noise="0.15527535281058666" total="9.22619801770532">
        <stand>8.832221768088323e-08 2.3864427885971206e-05 6.046296526343772 5.74318456814313e-05 2.6525024626831077e-20 0.0012778509435325497 1.5227496472196365e-15 0.6046296526343772</stand>
        <channel-parameters>0.24148000893621457 4.580029039480531 0.23638456096819707 0.2854289636056102 0.26742043832825524 1.1479309576687594e-15 5.18955676784261</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537703842882" sigma-channel="5.276060957959" sigma-noise="0.15443319089880647" total="14.81380554919817">
        <stand>3.9227605744975465e-08 2.386137365445002e-05 6.045358715476157 5.742449540451547e-05 2.5182550164556223e-20 12.436894322308353 1.806940559840106e-19 0.6045358715476158</stand>
        <channel-parameters>0.2710539062347345 4.516827202375957 0.26530685917780356 0.29770842955427534 0.29717804084724825 1.3754719058569036e-19 2.6672623060686123</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.075045844684221" sigma-channel="5.845268965862901" sigma-noise="0.15308884479350324" total="8.431891098246892">
        <stand>9.734248813576576e-09 2.3858874082206416e-05 6.044896460677991 5.74184799639589e-05 2.5491582108902595e-20 0.0010288966979175149 1.5229697704759553e-15 0.6044896460677992</stand>
        <channel-parameters>0.24164899454121 4.475651989008334 0.23439619547269017 0.26615230132165074 0.2855728971798909 1.1792044137242217e-15 3.7242427171773214</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.841200717558845" sigma-channel="9.095384753384147" sigma-noise="0.14934059247053816" total="16.562824750881227">
        <stand>8.715890060653903e-08 2.386769032172994e-05 6.047294120868873 5.7439697020165933e-05 1.20276881134249e-20 12.435568883398311 1.2307162491615188e-19 0.6047294120868872</stand>
        <channel-parameters>0.2728557572186822 4.785095270185119 0.28969962852631614 0.2905230096415826 0.29434935133806545 9.135168907835126e-20 7.713589681112473</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421613436537" sigma-channel="11.548063215358393" sigma-noise="0.15527535281058666" total="15.360551519961957">
        <stand>8.832221768088326e-08 2.386442788597121e-05 10.077160923140928 5.743184568143131e-05 1.7224041965474727e-21 0.002130456820360901 2.5380745398854765e-15 1.0077160923140926</stand>
        <channel-parameters>0.24148000893621457 7.63373864845879 0.2363845609681971 0.2854289636056102 0.26742043832825524 1.913332525205976e-15 8.64966037676969</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.07027962109291" sigma-channel="8.761343214658766" sigma-noise="0.15443319089880647" total="24.67838702855017">
        <stand>3.9227605744975465e-08 2.3861373654450023e-05 10.076044521474374 5.742449540451546e-05 5.150532405772858e-22 20.72910663441208 2.9714924067148e-19 1.0076044521474374</stand>
        <channel-parameters>0.2710539062347346 7.528386932080105 0.26530685917780356 0.2977084295542754 0.2971780408472483 2.261947301833213e-19 4.445640795130814</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125076370393476" sigma-channel="9.718290190291581" sigma-noise="0.15308884479350324" total="14.035161984224413">
        <stand>9.734248813576576e-09 2.3858874082206423e-05 10.074827397506986 5.7418479963958895e-05 2.870673660912454e-21 0.0017152204601568698 2.5384419861140735e-15 1.0074827397506982</stand>
        <channel-parameters>0.24164899454121 7.459768650344082 0.23439619547269017 0.2661523013216508 0.2855728971798909 1.9654691619497262e-15 6.207357824867505</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.069329184837994" sigma-channel="15.140340337858822" sigma-noise="0.14934059247053816" total="27.594313856248945">
        <stand>8.715890060653903e-08 2.3867690321729942e-05 10.078376919954282 5.7439697020165933e-05 4.0740297829306876e-22 20.72690355264083 2.0388798481576505e-19 1.007837691995428</stand>
        <channel-parameters>0.2728557572186822 7.975522080866389 0.28969962852631614 0.29052300964158256 0.2943493513380654 1.513387981055003e-19 12.856575429912416</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.127421578733225" sigma-channel="11.547662066470119" sigma-noise="0.15527535281058666" total="15.360249915609275">
        <stand>8.832221768088326e-08 2.3864427885971206e-05 10.077160888720545 5.74318456814313e-05 1.1482694643649817e-21 0.0021299278845059123 2.5379941610229712e-15 1.0077160888720542</stand>
        <channel-parameters>0.24148000893621457 7.633470961465363 0.2363845609681971 0.2854289636056102 0.26742043832825524 1.9132624096271763e-15 8.649361053995687</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.069492058980696" sigma-channel="8.761045582939712" sigma-noise="0.15443319089880647" total="24.67754512053766">
        <stand>3.9227605744975465e-08 2.3861373654450023e-05 10.075709579157524 5.742449540451546e-05 3.468006463938745e-21 20.728394561488464 2.9813004249149073e-19 1.0075709579157524</stand>
        <channel-parameters>0.2710539062347346 7.528130735989974 0.26530685917780356 0.2977084295542754 0.2971780408472483 2.2694133213505206e-19 4.4454880813684685</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.12507639819456" sigma-channel="9.717952152459425" sigma-noise="0.15308884479350324" total="14.034927940718738">
        <stand>9.734248813576576e-09 2.3858874082206416e-05 10.074827425219732 5.74184799639589e-05 6.889616786189891e-21 0.0017149259874361113 2.5383616072515678e-15 1.007482742521973</stand>
        <channel-parameters>0.24164899454121 7.459507148846439 0.23439619547269017 0.2661523013216508 0.2855728971798909 1.965398035356311e-15 6.207142852688529</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.06883316627363" sigma-channel="15.139819379353137" sigma-noise="0.14934059247053816" total="27.593613339056603">
        <stand>8.715890060653903e-08 2.386769032172994e-05 10.07871182663672 5.7439697020165933e-05 3.8268406715528016e-21 20.7261869924081 1.9902122579019324e-19 1.007871182663672</stand>
        <channel-parameters>0.2728557572186822 7.975249607947998 0.28969962852631614 0.29052300964158256 0.2943493513380654 1.4772637600880506e-19 12.856130958868695</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.0493814894440443" sigma-channel="1.3365499708854713" sigma-noise="0.15527535281058666" total="2.451620025440381">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 1.4250406229523973 8.120924433516949e-05 9.607505569641673e-22 1.465918228011748 0.00021328370317078235 0.14250406229523968</stand>
        <channel-parameters>0.24148000893621457 1.079588345590839 0.33425029860976024 0.20182177587178587 0.18915559806693721 0.00016078419711986895 0.6118064044730007</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.5390255669950226" sigma-channel="1.6821107687261927" sigma-noise="0.15443319089880647" total="3.0495896574080597">
        <stand>7.764301114286762e-08 3.9343654552471935e-09 0.0002839965959329186 9.468396676432046e-09 1.6075772501109746e-20 1.4657297056099592 2.073231096256837 2.8399659593291858e-05</stand>
        <channel-parameters>0.2710539062347346 0.00012210259875011466 4.374493090403548e-05 0.3645701878417089 0.3639696622950617 1.5781764993434704 3.664314815922952e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491145745829384" sigma-channel="1.2453674702431656" sigma-noise="0.15308884479350324" total="2.4027581796985498">
        <stand>1.3723328335906319e-07 3.3749411274594166e-05 1.4250087340597273 8.122092804500381e-05 7.67009170047139e-21 1.4655763751845476 0.00017165455874033488 0.14250087340597276</stand>
        <channel-parameters>0.24164899454121003 1.0553788604405945 0.3315635756721515 0.1881272517485753 0.20191239243754516 0.0001329087420936057 0.438892311238913</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.539071141542999" sigma-channel="1.6427784821583538" sigma-noise="0.14934059247053816" total="3.0278550189562288">
        <stand>1.5223999853506284e-07 2.6896948851952587e-09 5.48514756610539e-06 6.4729874235664505e-09 1.366440662594328e-20 1.4661173767031506 2.073012807368813 5.485147566105396e-07</stand>
        <channel-parameters>0.27285575721868227 9.045203810193901e-05 3.264679567176541e-05 0.3558225896069251 0.360542144620704 1.5387236624462783 7.248017799469823e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.0488521130698905" sigma-channel="1.336148580303332" sigma-noise="0.15527535281058666" total="2.450958678776127">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 1.4248037005442398 8.120924433516949e-05 8.309675128900052e-21 1.4654107571931199 0.00021275476731579372 0.14248037005442396</stand>
        <channel-parameters>0.24148000893621457 1.0792114297216917 0.33425029860976024 0.20182177587178587 0.18915559806693721 0.00016038545813743403 0.611594609646395</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.5381522467313036" sigma-channel="1.6816022298944133" sigma-noise="0.15443319089880647" total="3.0485820470546985">
        <stand>7.764301114286762e-08 3.9343654552471935e-09 4.71045097213624e-05 9.468396676432046e-09 2.3424697073045627e-20 1.4652241204908083 2.0725190233332174 4.710450972136242e-06</stand>
        <channel-parameters>0.2710539062347346 0.00012615571130122972 4.374493090403548e-05 0.3645701878417089 0.3639696622950617 1.5776344581036374 3.6630508563840786e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.048919142616046" sigma-channel="1.2450077241225186" sigma-noise="0.15308884479350324" total="2.4024050617045027">
        <stand>1.3723328335906319e-07 3.3749411274594166e-05 1.425245601330566 8.122092804500381e-05 3.21167128535507e-22 1.46507042203611 0.00017136008601957605 0.14252456013305662</stand>
        <channel-parameters>0.24164899454121003 1.05501735159816 0.3315635756721515 0.1881272517485753 0.20191239243754516 0.00013268073766899773 0.43874079477722844</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.5381945013417955" sigma-channel="1.6422803049877648" sigma-noise="0.14934059247053816" total="3.0268496063319508">
        <stand>1.5223999853506284e-07 2.689694885196087e-09 0.00023146964955688077 6.472987423576249e-09 1.366440662594328e-20 1.465612341867194 2.0722962471360797 2.314696495568807e-05</stand>
        <channel-parameters>0.27285575721868227 8.930020624186078e-05 3.264679567176541e-05 0.3558225896069251 0.360542144620704 1.538191785276125 7.245521067940323e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.147615078695125" sigma-channel="3.7552219441035426" sigma-noise="0.15527535281058666" total="7.2054821795954025">
        <stand>9.847113853522726e-08 3.374455638881654e-05 4.274884942599883 8.120924433516949e-05 8.141135187011324e-21 4.397247213216617 0.0006393221736573587 0.42748849425998825</stand>
        <channel-parameters>0.24148000893621457 3.2383881209033696 0.33425029860976013 0.20182177587178587 0.18915559806693716 0.000481953852377172 1.8352074185923961</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203373282297" sigma-channel="4.76964285342543" sigma-noise="0.15443319089880647" total="8.98776370310658">
        <stand>7.764301114286761e-08 3.934365455246657e-09 0.0006150938529293146 9.468396676436256e-09 2.6180543787521586e-20 4.3966835317107265 6.218981215846891 6.150938529293144e-05</stand>
        <channel-parameters>0.2710539062347345 0.00037036090880145913 4.37449309040355e-05 0.36457018784170886 0.3639696622950617 4.733987456790578 0.00010991680488229979</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.1471482448025965" sigma-channel="3.464081445485464" sigma-noise="0.15308884479350324" total="7.05767157063408">
        <stand>1.3723328335906326e-07 3.3749411274594166e-05 4.275263073298276 8.122092804500377e-05 9.635013856065212e-22 4.396223172405205 0.0005146692035002458 0.42752630732982755</stand>
        <channel-parameters>0.24164899454120994 3.1657750724793488 0.33156357567215156 0.1881272517485754 0.2019123924375452 0.00039849822185620914 1.3165254172550547</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.616336776979462" sigma-channel="4.651362717982128" sigma-noise="0.14934059247053816" total="8.92558477900263">
        <stand>1.5223999853506284e-07 2.689694885198415e-09 0.00022050320410138544 6.472987423564115e-09 2.996983301992602e-20 4.397847095273495 6.218321861873705 2.2050320410138536e-05</stand>
        <channel-parameters>0.27285575721868227 0.0002702042824457389 3.2646795671765425e-05 0.3558225896069251 0.360542144620704 4.615639110168681 0.00021741556666879968</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.147085707726865" sigma-channel="3.7547933979640953" sigma-noise="0.15527535281058666" total="7.204807186505764">
        <stand>9.847113853522726e-08 3.374455638881654e-05 4.274648027890026 8.120924433516948e-05 2.8822516708925017e-21 4.396739742397988 0.0006387932378023697 0.4274648027890026</stand>
        <channel-parameters>0.24148000893621457 3.2380112050342222 0.33425029860976013 0.20182177587178587 0.18915559806693716 0.0004815551133947369 1.8349956237657903</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.61533005301823" sigma-channel="4.769104864982107" sigma-noise="0.15443319089880647" total="8.986738153526552">
        <stand>7.764301114286761e-08 3.934365455246657e-09 0.00037820946403352846 9.468396676436256e-09 1.515715692961776e-20 4.396177946591574 6.218269142923271 3.782094640335285e-05</stand>
        <channel-parameters>0.2710539062347345 0.0003744140213525741 4.37449309040355e-05 0.36457018784170886 0.3639696622950617 4.7334454155507455 0.00010990416528691108</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.146952807427537" sigma-channel="3.4636934842031377" sigma-noise="0.15308884479350324" total="7.057310930067682">
        <stand>1.3723328335906326e-07 3.374941127459416e-05 4.275499932872606 8.122092804500381e-05 9.635013856065212e-22 4.395717219256766 0.000514374730779487 0.4275499932872604</stand>
        <channel-parameters>0.24164899454120994 3.165413563636914 0.33156357567215156 0.1881272517485754 0.2019123924375452 0.00039827021743160115 1.3163739007933697</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.615460136777055" sigma-channel="4.650834926156668" sigma-noise="0.14934059247053816" total="8.92456168210846">
        <stand>1.5223999853506284e-07 2.689694885197173e-09 0.00045745030187094077 6.472987423571465e-09 1.8946446162022197e-20 4.3973420604375395 6.2176053016409725 4.574503018709406e-05</stand>
        <channel-parameters>0.27285575721868227 0.00026905245058566056 3.2646795671765425e-05 0.3558225896069251 0.360542144620704 4.615107232998529 0.00021739059935350468</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.29496546080194" sigma-channel="7.46082473260397" sigma-noise="0.15527535281058666" total="14.382426492359981">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 8.549651414853587 8.12092443351695e-05 5.7645033417850034e-21 8.79424069102392 0.0012783798793872226 0.8549651414853584</stand>
        <channel-parameters>0.24148000893621457 6.476587783872167 0.3342502986097601 0.20182177587178585 0.18915559806693716 0.0009637083352631263 3.6703089397714894</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.231970085036894" sigma-channel="9.48558238400392" sigma-noise="0.15443319089880647" total="17.94472165974261">
        <stand>7.76430111428676e-08 3.93436545524461e-09 0.0011117325218210612 9.468396676427874e-09 3.031431385923552e-20 8.793114270861878 12.437606395231974 0.0001111732521821061</stand>
        <channel-parameters>0.2710539062347345 0.0007427483738784758 4.37449309040355e-05 0.36457018784170886 0.36396966229506167 9.467703892961241 0.00021982728996690527</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.294198770725973" sigma-channel="6.874829878994098" sigma-noise="0.15308884479350324" total="14.086661970588711">
        <stand>1.3723328335906324e-07 3.3749411274594166e-05 8.550644589371943 8.12209280450038e-05 9.096384086690782e-21 8.79219336823619 0.0010291911706401121 0.8550644589371945</stand>
        <channel-parameters>0.24164899454121 6.331369390537481 0.33156357567215156 0.18812725174857534 0.2019123924375452 0.0007968824415001143 2.632975076279266</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235232461667" sigma-channel="9.248926361745106" sigma-noise="0.14934059247053816" total="17.820940817885838">
        <stand>1.5223999853506284e-07 2.689694885198803e-09 0.0005594929501158735 6.472987423571638e-09 3.7892892324044393e-20 8.79544167312901 12.436285443631043 5.5949295011587325e-05</stand>
        <channel-parameters>0.2728557572186822 0.0005398326489614385 3.264679567176542e-05 0.3558225896069251 0.360542144620704 9.231012281752285 0.0004348186496799519</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.29443610808208" sigma-channel="7.460393348508579" sigma-noise="0.15527535281058666" total="14.381750191314476">
        <stand>9.847113853522726e-08 3.374455638881654e-05 8.549414526126235 8.12092443351695e-05 5.7645033417850034e-21 8.79373322020529 0.001277850943532234 0.8549414526126232</stand>
        <channel-parameters>0.24148000893621457 6.476210868003019 0.3342502986097601 0.20182177587178585 0.18915559806693716 0.0009633095962806915 3.6700971449448843</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231096764774458" sigma-channel="9.48504136478344" sigma-noise="0.15443319089880647" total="17.94369437880692">
        <stand>7.76430111428676e-08 3.934365455248335e-09 0.0008748741121046248 9.468396676435224e-09 4.133770071713934e-20 8.792608685742726 12.436894322308353 8.748741121046247e-05</stand>
        <channel-parameters>0.2710539062347345 0.0007468014864295908 4.37449309040355e-05 0.36457018784170886 0.36396966229506167 9.467161851721407 0.00021981465037151647</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.29400331510301" sigma-channel="6.874438918793243" sigma-noise="0.15308884479350324" total="14.086300584411196">
        <stand>1.3723328335906324e-07 3.3749411274594166e-05 8.550881422969816 8.122092804500381e-05 2.0119770944594606e-20 8.791687415087749 0.001028896697919353 0.8550881422969817</stand>
        <channel-parameters>0.24164899454121 6.3310078816950455 0.33156357567215156 0.18812725174857534 0.2019123924375452 0.0007966544370755062 2.632823559817582</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231358592258013" sigma-channel="9.248395514749182" sigma-noise="0.14934059247053816" total="17.819916014834195">
        <stand>1.5223999853506284e-07 2.6896948851963195e-09 0.0007964140618287789 6.472987423564288e-09 3.7892892324044393e-20 8.794936638293056 12.435568883398311 7.964140618287787e-05</stand>
        <channel-parameters>0.2728557572186822 0.00053868081710136 3.264679567176542e-05 0.3558225896069251 0.360542144620704 9.230480404582133 0.0004347936823646568</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.491432628096522" sigma-channel="12.416927039847408" sigma-noise="0.15527535281058666" total="23.96044654633763">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 14.249340031050501 8.120924433516948e-05 3.8840999581974666e-21 14.656898661433653 0.0021304568203603753 1.4249340031050504</stand>
        <channel-parameters>0.24148000893621457 10.794187334497227 0.33425029860976013 0.20182177587178585 0.1891555980669372 0.0016060476457777325 6.117110968010282</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325701142706" sigma-channel="15.790059536917337" sigma-noise="0.15443319089880647" total="29.896745013367994">
        <stand>7.764301114286761e-08 3.93436545524717e-09 0.0017739039407148132 9.468396676424811e-09 6.315482054007399e-21 14.655021923063416 20.72910663441208 0.0001773903940714813</stand>
        <channel-parameters>0.2710539062347346 0.0012392649939811646 4.3744930904035484e-05 0.3645701878417089 0.3639696622950617 15.779325807855455 0.0003663746034130459</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490266150985324" sigma-channel="11.438936639756053" sigma-noise="0.15308884479350324" total="23.467503373409127">
        <stand>1.3723328335906324e-07 3.3749411274594166e-05 14.251153290941721 8.122092804500381e-05 3.049985637510221e-21 14.653486962677505 0.001715220460159934 1.4251153290941723</stand>
        <channel-parameters>0.24164899454121 10.552161814614985 0.33156357567215156 0.18812725174857534 0.2019123924375452 0.0013280614010253212 4.38824128831155</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.38676650687303" sigma-channel="15.395598446944685" sigma-noise="0.14934059247053816" total="29.690649501595875">
        <stand>1.5223999853506284e-07 2.689694885195867e-09 0.001011492754663712 6.472987423572748e-09 6.889616786189891e-21 14.658901110269701 20.726903552640835 0.0001011492754663712</stand>
        <channel-parameters>0.2728557572186822 0.0008993371376490381 3.264679567176542e-05 0.35582258960692514 0.36054214462070405 15.384843177197098 0.0007246894270281548</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.490903318635517" sigma-channel="12.41649504299101" sigma-noise="0.15527535281058666" total="23.959769998926927">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 14.249103203915865 8.120924433516948e-05 4.936773746940266e-22 14.65639119061503 0.002129927884505386 1.4249103203915863</stand>
        <channel-parameters>0.24148000893621457 10.79381041862808 0.33425029860976013 0.20182177587178585 0.1891555980669372 0.0016056489067952972 6.1168991731836755</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.38545238088431" sigma-channel="15.789517864475995" sigma-noise="0.15443319089880647" total="29.895717361943376">
        <stand>7.764301114286761e-08 3.93436545524717e-09 0.0015371071158279976 9.468396676426151e-09 0.0 14.65451633794426 20.72839456148846 0.00015371071158279975</stand>
        <channel-parameters>0.2710539062347346 0.0012433181065322797 4.3744930904035484e-05 0.3645701878417089 0.3639696622950617 15.778783766615623 0.0003663619638176572</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.490070652105196" sigma-channel="11.438545030737185" sigma-noise="0.15308884479350324" total="23.467141793215152">
        <stand>1.3723328335906324e-07 3.3749411274594166e-05 14.251390062961216 8.122092804500381e-05 5.328793110278006e-21 14.652981009529062 0.0017149259874391753 1.4251390062961216</stand>
        <channel-parameters>0.24164899454121 10.551800305772556 0.33156357567215156 0.18812725174857534 0.2019123924375452 0.0013278333966007133 4.388089771849865</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.385889866666588" sigma-channel="15.39506694128504" sigma-noise="0.14934059247053816" total="29.689624333455825">
        <stand>1.5223999853506284e-07 2.6896948851961905e-09 0.0012483522652440425 6.472987423573513e-09 5.167212589642418e-21 14.658396075433744 20.7261869924081 0.00012483522652440422</stand>
        <channel-parameters>0.2728557572186822 0.0008981853057889597 3.264679567176542e-05 0.35582258960692514 0.36054214462070405 15.38431130002694 0.0007246644597128598</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.0492151047110925" sigma-channel="1.336547239500417" sigma-noise="0.15527535281058666" total="2.4514794520825034">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 1.4248037005442398 8.120924433516948e-05 6.421324128292312e-21 1.465918228011748 0.00021328370317052852 0.14248037005442396</stand>
        <channel-parameters>0.24148000893621457 1.0795849640847155 0.33425029860976024 0.20182177587178587 0.18915559806693721 0.00016078419711967757 0.6118064044730006</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.539025551394632" sigma-channel="1.6821107689858794" sigma-noise="0.15443319089880647" total="3.049589644562735">
        <stand>7.764301114286765e-08 3.9343654552539424e-09 4.710450972166037e-05 9.4683966764282e-09 2.3424697073045627e-20 1.4657297056099594 2.073231096256837 4.710450972166031e-06</stand>
        <channel-parameters>0.2710539062347346 0.00012562916993764595 4.374493090411395e-05 0.3645701878417089 0.3639696622950617 1.5781764993434704 3.664314815921356e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.049280952688892" sigma-channel="1.245370802326314" sigma-noise="0.15308884479350324" total="2.402901798397219">
        <stand>1.3723328335906319e-07 3.3749411274594166e-05 1.425245601330566 8.12209280450038e-05 2.8801000673429406e-22 1.4655763751845476 0.00017165455874008096 0.14252456013305662</stand>
        <channel-parameters>0.24164899454121003 1.0553827923611 0.3315635756721515 0.1881272517485753 0.20191239243754516 0.00013290874209340912 0.43889231123891304</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.53907115219327" sigma-channel="1.642778482033149" sigma-noise="0.14934059247053816" total="3.0278550278193057">
        <stand>1.5223999853506284e-07 2.6896948851958993e-09 0.00023146964955693189 6.47298742358113e-09 1.366440662594328e-20 1.4661173767031508 2.073012807368813 2.314696495569318e-05</stand>
        <channel-parameters>0.27285575721868227 8.814876166912646e-05 3.2646795671780116e-05 0.3558225896069251 0.360542144620704 1.5387236624462783 7.248017799496708e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.0490185272785486" sigma-channel="1.3361513115579993" sigma-noise="0.15527535281058666" total="2.4510992814856287">
        <stand>9.847113853522726e-08 3.374455638881654e-05 1.4250406229523973 8.120924433516949e-05 9.276004436435718e-22 1.4654107571931196 0.00021275476731554002 0.14250406229523968</stand>
        <channel-parameters>0.24148000893621457 1.0792148112278157 0.33425029860976024 0.20182177587178587 0.18915559806693721 0.00016038545813724275 0.611594609646395</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.5381522623370625" sigma-channel="1.6816022296335436" sigma-noise="0.15443319089880647" total="3.0485820599036595">
        <stand>7.764301114286765e-08 3.9343654552531144e-09 0.0002839965959332166 9.4683966764233e-09 1.6075772501109746e-20 1.4652241204908083 2.0725190233332174 2.8399659593321646e-05</stand>
        <channel-parameters>0.2710539062347346 0.0001226291401141437 4.374493090411395e-05 0.3645701878417089 0.3639696622950617 1.5776344581036374 3.663050856382484e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527351276915" sigma-channel="1.2450043922217606" sigma-noise="0.15308884479350324" total="2.402261413906672">
        <stand>1.3723328335906319e-07 3.374941127459416e-05 1.4250087340597273 8.122092804500381e-05 7.636934578670177e-21 1.4650704220361102 0.00017136008601932227 0.14250087340597276</stand>
        <channel-parameters>0.24164899454121003 1.0550134196776542 0.3315635756721515 0.1881272517485753 0.20191239243754516 0.00013268073766880122 0.4387407947772285</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.5381944906878458" sigma-channel="1.6422803051146224" sigma-noise="0.14934059247053816" total="3.0268495974668057">
        <stand>1.5223999853506284e-07 2.6896948851950713e-09 5.485147566054312e-06 6.47298742358113e-09 1.366440662594328e-20 1.465612341867194 2.0722962471360797 5.485147566054337e-07</stand>
        <channel-parameters>0.27285575721868227 9.16034826747542e-05 3.2646795671780116e-05 0.3558225896069251 0.360542144620704 1.538191785276125 7.245521067967197e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.147448689543925" sigma-channel="3.7552190279968625" sigma-noise="0.15527535281058666" total="7.205338699464132">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 4.274648027890026 8.120924433516948e-05 8.24058552697311e-21 4.397247213216616 0.000639322173656597 0.4274648027890026</stand>
        <channel-parameters>0.24148000893621457 3.238384739397246 0.33425029860976013 0.20182177587178587 0.18915559806693716 0.0004819538523765978 1.8352074185923957</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203357680623" sigma-channel="4.76964285370057" sigma-noise="0.15443319089880647" total="8.987763690031782">
        <stand>7.764301114286763e-08 3.934365455254486e-09 0.0003782094640344224 9.468396676432066e-09 1.515715692961776e-20 4.3966835317107265 6.218981215846891 3.782094640344223e-05</stand>
        <channel-parameters>0.2710539062347345 0.0003738874799894356 4.3744930904113946e-05 0.36457018784170886 0.3639696622950617 4.733987456790578 0.00010991680488225194</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147314627295918" sigma-channel="3.4640850388124083" sigma-noise="0.15308884479350324" total="7.057818251945181">
        <stand>1.3723328335906326e-07 3.3749411274594166e-05 4.275499932872606 8.122092804500381e-05 1.0159356837700942e-20 4.396223172405205 0.0005146692034994842 0.4275499932872604</stand>
        <channel-parameters>0.24164899454120994 3.165779004399854 0.33156357567215156 0.1881272517485754 0.2019123924375452 0.0003984982218556195 1.3165254172550547</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.616336787630612" sigma-channel="4.651362717848897" sigma-noise="0.14934059247053816" total="8.925584788021988">
        <stand>1.5223999853506284e-07 2.689694885194127e-09 0.000457450301871094 6.472987423586105e-09 1.8946446162022197e-20 4.397847095273495 6.218321861873705 4.57450301871094e-05</stand>
        <channel-parameters>0.27285575721868227 0.0002679010060130071 3.264679567178011e-05 0.3558225896069251 0.360542144620704 4.615639110168681 0.00021741556666960611</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252106702981" sigma-channel="3.754796314064935" sigma-noise="0.15527535281058666" total="7.204950677046325">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 4.274884942599883 8.120924433516948e-05 2.7828013309307152e-21 4.396739742397988 0.0006387932378016084 0.42748849425998825</stand>
        <channel-parameters>0.24148000893621457 3.238014586540346 0.33425029860976013 0.20182177587178587 0.18915559806693716 0.000481555113394163 1.8349956237657896</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615330068621693" sigma-channel="4.769104864706546" sigma-noise="0.15443319089880647" total="8.986738166602636">
        <stand>7.764301114286763e-08 3.934365455254486e-09 0.0006150938529302085 9.468396676417368e-09 2.6180543787521586e-20 4.396177946591575 6.218269142923271 6.150938529302083e-05</stand>
        <channel-parameters>0.2710539062347345 0.00037088745016593326 4.3744930904113946e-05 0.36457018784170886 0.3639696622950617 4.7334454155507455 0.0001099041652868632</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786415140401" sigma-channel="3.4636898908848255" sigma-noise="0.15308884479350324" total="7.057164238415635">
        <stand>1.3723328335906326e-07 3.374941127459416e-05 4.275263073298276 8.122092804500381e-05 1.1887416878106707e-20 4.395717219256768 0.0005143747307787252 0.42752630732982755</stand>
        <channel-parameters>0.24164899454120994 3.1654096317164084 0.33156357567215156 0.1881272517485754 0.2019123924375452 0.0003982702174310115 1.3163739007933697</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.6154601261246775" sigma-channel="4.650834926290484" sigma-noise="0.14934059247053816" total="8.924561673088363">
        <stand>1.5223999853506284e-07 2.6896948851966107e-09 0.0002205032041015387 6.4729874235787565e-09 2.996983301992602e-20 4.397342060437539 6.2176053016409725 2.2050320410153864e-05</stand>
        <channel-parameters>0.27285575721868227 0.00027135572701863484 3.264679567178011e-05 0.3558225896069251 0.360542144620704 4.615107232998529 0.00021739059935431092</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.294799087442756" sigma-channel="7.460821797188567" sigma-noise="0.15527535281058666" total="14.382282743889363">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 8.549414526126235 8.120924433516948e-05 1.6588989519765255e-20 8.794240691023916 0.0012783798793857002 0.8549414526126232</stand>
        <channel-parameters>0.24148000893621457 6.4765844023660435 0.3342502986097601 0.20182177587178585 0.18915559806693716 0.0009637083352619785 3.6703089397714885</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.231970069436484" sigma-channel="9.485582384280715" sigma-noise="0.15443319089880647" total="17.944721646646865">
        <stand>7.764301114286762e-08 3.9343654552528175e-09 0.0008748741121064126 9.468396676426841e-09 4.133770071713934e-20 8.793114270861878 12.437606395231974 8.748741121064123e-05</stand>
        <channel-parameters>0.2710539062347345 0.0007462749450671199 4.374493090411393e-05 0.36457018784170886 0.36396966229506167 9.467703892961241 0.00021982728996680954</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294365137420233" sigma-channel="6.874833500093491" sigma-noise="0.15308884479350324" total="14.08680893533457">
        <stand>1.3723328335906324e-07 3.374941127459416e-05 8.550881422969816 8.122092804500383e-05 9.295326817498061e-21 8.792193368236193 0.001029191170638589 0.8550881422969817</stand>
        <channel-parameters>0.24164899454121 6.331373322457985 0.33156357567215156 0.18812725174857534 0.2019123924375452 0.000796882441498935 2.632975076279267</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235243111957" sigma-channel="9.248926361610957" sigma-noise="0.14934059247053816" total="17.820940826919422">
        <stand>1.5223999853506284e-07 2.689694885195194e-09 0.0007964140618290855 6.4729874235788715e-09 3.7892892324044393e-20 8.79544167312901 12.436285443631043 7.964140618290853e-05</stand>
        <channel-parameters>0.2728557572186822 0.000537529372528828 3.264679567178011e-05 0.3558225896069251 0.360542144620704 9.231012281752285 0.0004348186496815647</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.29460248635318" sigma-channel="7.460396283923252" sigma-noise="0.15527535281058666" total="14.38189394502018">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 8.549651414853587 8.120924433516948e-05 5.5656026618614304e-21 8.793733220205288 0.0012778509435307109 0.8549651414853584</stand>
        <channel-parameters>0.24148000893621457 6.476214249509142 0.3342502986097601 0.20182177587178585 0.18915559806693716 0.0009633095962795433 3.670097144944883</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.231096780375761" sigma-channel="9.485041364506433" sigma-noise="0.15443319089880647" total="17.943694391903303">
        <stand>7.764301114286762e-08 3.934365455255301e-09 0.0011117325218228489 9.468396676426841e-09 3.031431385923552e-20 8.792608685742726 12.436894322308353 0.00011117325218228489</stand>
        <channel-parameters>0.2710539062347345 0.0007432749152436177 4.374493090411393e-05 0.36457018784170886 0.36396966229506167 9.467161851721407 0.00021981465037142084</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.293836943512382" sigma-channel="6.874435297695022" sigma-noise="0.15308884479350324" total="14.086153614463576">
        <stand>1.3723328335906324e-07 3.3749411274594166e-05 8.550644589371943 8.122092804500383e-05 1.7280600404057644e-21 8.791687415087752 0.00102889669791783 0.8550644589371945</stand>
        <channel-parameters>0.24164899454121 6.331003949774539 0.33156357567215156 0.18812725174857534 0.2019123924375452 0.0007966544370743269 2.6328235598175818</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.23135858160711" sigma-channel="9.248395514883624" sigma-noise="0.14934059247053816" total="17.819916005800238">
        <stand>1.5223999853506284e-07 2.6896948851939525e-09 0.0005594929501161802 6.472987423571522e-09 3.7892892324044393e-20 8.794936638293056 12.435568883398311 5.594929501161801e-05</stand>
        <channel-parameters>0.2728557572186822 0.0005409840935344557 3.264679567178011e-05 0.3558225896069251 0.360542144620704 9.230480404582133 0.0004347936823662695</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.49126629701345" sigma-channel="12.416924100262678" sigma-noise="0.15527535281058666" total="23.960302773587685">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 14.249103203915865 8.120924433516949e-05 3.964977824522979e-21 14.656898661433653 0.0021304568203578365 1.4249103203915863</stand>
        <channel-parameters>0.24148000893621457 10.794183952991107 0.33425029860976013 0.20182177587178585 0.1891555980669372 0.001606047645775819 6.11711096801028</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.386325685546172" sigma-channel="15.79005953719451" sigma-noise="0.15443319089880647" total="29.896745000270847">
        <stand>7.764301114286762e-08 3.934365455252894e-09 0.0015371071158309774 9.468396676433424e-09 0.0 14.655021923063414 20.72910663441208 0.00015371071158309772</stand>
        <channel-parameters>0.2710539062347346 0.0012427915651706993 4.374493090411394e-05 0.3645701878417089 0.3639696622950617 15.779325807855455 0.0003663746034128864</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.490432475402102" sigma-channel="11.438940266864403" sigma-noise="0.15308884479350324" total="23.46765036496635">
        <stand>1.3723328335906324e-07 3.3749411274594166e-05 14.251390062961216 8.12209280450038e-05 2.7715387025784537e-21 14.653486962677507 0.0017152204601573959 1.4251390062961216</stand>
        <channel-parameters>0.24164899454121 10.552165746535492 0.33156357567215156 0.18812725174857534 0.2019123924375452 0.001328061401023356 4.388241288311551</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.386766517520677" sigma-channel="15.395598446810311" sigma-noise="0.14934059247053816" total="29.690649510630386">
        <stand>1.5223999853506284e-07 2.6896948851967724e-09 0.0012483522652445536 6.472987423572364e-09 5.167212589642418e-21 14.658901110269705 20.726903552640835 0.00012483522652445531</stand>
        <channel-parameters>0.2728557572186822 0.0008970338612165892 3.264679567178011e-05 0.35582258960692514 0.36054214462070405 15.384843177197098 0.0007246894270308429</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.491069652664972" sigma-channel="12.416497982575594" sigma-noise="0.15527535281058666" total="23.959913774821093">
        <stand>9.847113853522726e-08 3.3744556388816544e-05 14.249340031050501 8.12092443351695e-05 5.5633319141413725e-22 14.656391190615023 0.002129927884502848 1.4249340031050504</stand>
        <channel-parameters>0.24148000893621457 10.793813800134204 0.33425029860976013 0.20182177587178585 0.1891555980669372 0.0016056489067933838 6.1168991731836755</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.38545239648138" sigma-channel="15.789517864198695" sigma-noise="0.15443319089880647" total="29.895717375040913">
        <stand>7.764301114286762e-08 3.934365455252991e-09 0.0017739039407177928 9.468396676431894e-09 6.315482054007399e-21 14.65451633794426 20.72839456148846 0.00017739039407177923</stand>
        <channel-parameters>0.2710539062347346 0.001239791535347197 4.374493090411394e-05 0.3645701878417089 0.3639696622950617 15.778783766615623 0.0003663619638174976</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.489904324751368" sigma-channel="11.438541403629127" sigma-noise="0.15308884479350324" total="23.466994798533594">
        <stand>1.3723328335906324e-07 3.374941127459416e-05 14.251153290941721 8.12209280450038e-05 1.1707666871470348e-22 14.652981009529071 0.0017149259874366368 1.4251153290941723</stand>
        <channel-parameters>0.24164899454121 10.55179637385205 0.33156357567215156 0.18812725174857534 0.2019123924375452 0.0013278333965987478 4.388089771849866</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.385889856018576" sigma-channel="15.39506694141959" sigma-noise="0.14934059247053816" total="29.68962432442109">
        <stand>1.5223999853506284e-07 2.6896948851963195e-09 0.0010114927546642234 6.472987423576191e-09 6.889616786189891e-21 14.658396075433744 20.7261869924081 0.0001011492754664223</stand>
        <channel-parameters>0.2728557572186822 0.0009004885822222169 3.264679567178011e-05 0.35582258960692514 0.36054214462070405 15.38431130002694 0.0007246644597155477</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.53880189363452" sigma-channel="1.6521299001225769" sigma-noise="0.15527535281058666" total="3.033011489788938">
        <stand>3.189691948767817e-08 3.4684487503420615e-09 2.8584740095086408e-05 8.347127127256046e-09 1.073631949181258e-20 1.465918228011748 2.0728238716977048 2.858474009508635e-06</stand>
        <channel-parameters>0.24148000893621457 0.00010939357145869989 3.435606078669995e-05 0.3496151231568935 0.327518032523912 1.5626009724472427 6.288478457361177e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.0492781405549545" sigma-channel="1.239294492384968" sigma-noise="0.15443319089880647" total="2.3998419420168644">
        <stand>2.7002159224988164e-07 3.375122862754991e-05 1.4250854626352656 8.122530166481156e-05 7.871553980060644e-21 1.4657297056099592 0.00024112161632895398 0.14250854626352652</stand>
        <channel-parameters>0.2710539062347346 1.0650352807979286 0.3752689426116624 0.21051578620837075 0.21005588753887583 0.00018354561103251304 0.3143458037190012</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.5388482673683064" sigma-channel="1.6921986688875335" sigma-noise="0.15308884479350324" total="3.0549505812867093">
        <stand>1.6477732117639245e-08 2.792538229250501e-09 0.00023693817483667187 6.7204889808503465e-09 1.2286483268705305e-20 1.4655763751845476 2.07312236892058 2.369381748366718e-05</stand>
        <channel-parameters>0.24164899454121003 8.935150621703619e-05 2.743466998455366e-05 0.32595890412791256 0.3497100579833891 1.6051777959253566 3.6315405554446187e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.0496153313038787" sigma-channel="1.5578548209994514" sigma-noise="0.14934059247053816" total="2.578786005504643">
        <stand>4.963699805393929e-08 3.374763784467601e-05 1.4251707590481435 8.121666012985105e-05 1.6738354258684606e-22 1.4661173767031508 0.0001641328967226237 0.14251707590481433</stand>
        <channel-parameters>0.27285575721868227 1.1278706910107972 0.4096197837099582 0.20549794659941303 0.20814699529807 0.00012183001044432033 0.909409766642818</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.537923334228145" sigma-channel="1.6516185516755895" sigma-noise="0.15527535281058666" total="3.0319975471377165">
        <stand>3.189691948767817e-08 3.4684487503420615e-09 0.00026550714825236547 8.347127127251145e-09 1.8085244063748462e-20 1.4654107571931199 2.0721066796676766 2.6550714825236548e-05</stand>
        <channel-parameters>0.24148000893621457 0.0001124995924829217 3.435606078669995e-05 0.3496151231568935 0.327518032523912 1.5620603163023308 6.286301515121357e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.049082976030319" sigma-channel="1.2389496089070888" sigma-noise="0.15443319089880647" total="2.399497194522112">
        <stand>2.7002159224988164e-07 3.375122862754992e-05 1.4253223547214768 8.122530166481156e-05 5.226294081247623e-22 1.4652241204908083 0.00024214659996651944 0.14253223547214766</stand>
        <channel-parameters>0.2710539062347346 1.0646659573158532 0.3752689426116624 0.21051578620837075 0.21005588753887583 0.00018432584488677943 0.3142373740678727</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.53797002312237" sigma-channel="1.6916714446540844" sigma-noise="0.15308884479350324" total="3.05392866801535">
        <stand>1.6477732117639245e-08 2.7925382292496733e-09 7.09039979437671e-08 6.7204889808503465e-09 2.698433241257707e-20 1.4650704220361102 2.07240452053712 7.090399794376599e-09</stand>
        <channel-parameters>0.24164899454121003 8.526967615066943e-05 2.743466998455366e-05 0.32595890412791256 0.3497100579833891 1.6046219800684418 3.630286857985504e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.04908767064017" sigma-channel="1.5573913726884876" sigma-noise="0.14934059247053816" total="2.578086651424568">
        <stand>4.963699805393929e-08 3.374763784467601e-05 1.4249338042510205 8.121666012985105e-05 1.6738354258684606e-22 1.465612341867194 0.00016624923588109687 0.14249338042510204</stand>
        <channel-parameters>0.27285575721868227 1.1274831326775048 0.4096197837099582 0.20549794659941303 0.20814699529807 0.00012340089371591843 0.9090965014025231</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.6155271140496765" sigma-channel="4.7178638219471285" sigma-noise="0.15527535281058666" total="8.959832738531105">
        <stand>3.189691948767816e-08 3.468448750344803e-09 0.0003226804775930474 8.347127127258572e-09 3.2208958475437735e-20 4.397247213216617 6.217754423063086 3.226804775930474e-05</stand>
        <channel-parameters>0.24148000893621457 0.00033128673540032145 3.435606078669995e-05 0.3496151231568935 0.32751803252391193 4.687262261196817 0.0001886325842984371</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147639210205979" sigma-channel="3.3761211715516466" sigma-noise="0.15443319089880647" total="7.015376799168554">
        <stand>2.700215922498817e-07 3.375122862754991e-05 4.275493283840665 8.122530166481155e-05 9.455498633529538e-21 4.3966835317107265 0.0007243898326244275 0.4275493283840664</stand>
        <channel-parameters>0.2710539062347345 3.1947365189117107 0.37526894261166227 0.21051578620837075 0.21005588753887575 0.0005514170669518055 0.9429289815058752</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615666550420245" sigma-channel="4.8446826179619915" sigma-noise="0.15308884479350324" total="9.027334206196926">
        <stand>1.6477732117639245e-08 2.7925382292489425e-09 0.00047394340541656425 6.720488980855476e-09 2.583606294821209e-20 4.396223172405205 6.218649258378281 4.739434054165643e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002639726885847418 2.743466998455366e-05 0.32595890412791245 0.3497100579833891 4.8149775719191545 0.0001089336796887474</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318320088043" sigma-channel="4.383551910616047" sigma-noise="0.14934059247053816" total="7.552459740425983">
        <stand>4.963699805393929e-08 3.3747637844676e-05 4.275275318497631 8.121666012985107e-05 1.1525537485664363e-20 4.397847095273496 0.0004945150293263443 0.42752753184976305</stand>
        <channel-parameters>0.27285575721868227 3.383224514699098 0.4096197837099584 0.205497946599413 0.2081469952980699 0.00036706091460455913 2.727916034688159</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.61464855464199" sigma-channel="4.717326673288311" sigma-noise="0.15527535281058666" total="8.958803156025875">
        <stand>3.189691948767816e-08 3.468448750344803e-09 0.0005595951874493079 8.347127127251221e-09 3.2208958475437735e-20 4.396739742397988 6.217037231033057 5.5959518744930784e-05</stand>
        <channel-parameters>0.24148000893621457 0.0003343927564245432 3.435606078669995e-05 0.3496151231568935 0.32751803252391193 4.686721605051904 0.00018861081487603893</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.147444040272754" sigma-channel="3.3757414072563665" sigma-noise="0.15443319089880647" total="7.015023014032198">
        <stand>2.700215922498817e-07 3.375122862754991e-05 4.27573016822956 8.122530166481155e-05 1.5678882243742868e-21 4.396177946591575 0.0007254148162619929 0.427573016822956</stand>
        <channel-parameters>0.2710539062347345 3.1943671954296344 0.37526894261166227 0.21051578620837075 0.21005588753887575 0.0005521973008060718 0.9428205518547464</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614788306173813" sigma-channel="4.844130210244451" sigma-noise="0.15308884479350324" total="9.026296839570733">
        <stand>1.6477732117639245e-08 2.7925382292489425e-09 0.00023708383108728232 6.720488980848126e-09 3.685944980611592e-20 4.395717219256766 6.217931409994821 2.3708383108728248e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002598908585183749 2.743466998455366e-05 0.32595890412791245 0.3497100579833891 4.81442175606224 0.00010892114271415622</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147790664830856" sigma-channel="4.383057846561632" sigma-noise="0.14934059247053816" total="7.551743425027518">
        <stand>4.963699805393929e-08 3.3747637844676e-05 4.275038371399861 8.121666012985107e-05 5.021506277605382e-22 4.397342060437539 0.0004966313684848174 0.427503837139986</stand>
        <channel-parameters>0.27285575721868227 3.3828369563658063 0.4096197837099584 0.205497946599413 0.2081469952980699 0.0003686317978761572 2.7276027694478637</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.230614946999777" sigma-channel="9.389592838616458" sigma-noise="0.15527535281058666" total="17.89302086775626">
        <stand>3.189691948767816e-08 3.46844875034395e-09 0.000763831301366554 8.347127127255012e-09 3.1347756377164e-20 8.794240691023917 12.435150250111157 7.63831301366554e-05</stand>
        <channel-parameters>0.24148000893621457 0.0006641264813127538 3.435606078669995e-05 0.3496151231568936 0.327518032523912 9.374254194321177 0.00037725428388567516</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.295180835262787" sigma-channel="6.684459613014722" sigma-noise="0.15443319089880647" total="13.995617946353402">
        <stand>2.700215922498817e-07 3.375122862754991e-05 8.551105022865368 8.122530166481156e-05 3.1357764487485736e-21 8.793114270861876 0.0014492921570676378 0.8551105022865365</stand>
        <channel-parameters>0.2710539062347345 6.389288376082383 0.37526894261166227 0.21051578620837078 0.21005588753887575 0.0011032242508307445 1.8858037481861858</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.230893977321895" sigma-channel="9.64456450862297" sigma-noise="0.15308884479350324" total="18.02834413094587">
        <stand>1.6477732117639245e-08 2.792538229249709e-09 0.000829444035439523 6.720488980852145e-09 1.8601965322712703e-20 8.792193368236191 12.436939592564832 8.29444035439523e-05</stand>
        <channel-parameters>0.24164899454121 0.0005259044621363003 2.743466998455366e-05 0.3259589041279125 0.34971005798338917 9.629677235909853 0.00021786109089019922</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296372801461638" sigma-channel="8.71059115857021" sigma-noise="0.14934059247053816" total="15.069753979970825">
        <stand>4.963699805393929e-08 3.3747637844676e-05 8.550432150453348 8.121666012985105e-05 1.0043012555210764e-21 8.79544167312901 0.0009900882282319252 0.8550432150453346</stand>
        <channel-parameters>0.2728557572186822 6.76625525023155 0.4096197837099583 0.205497946599413 0.20814699529806996 0.0007349072708449173 5.455675436756172</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.22973638759049" sigma-channel="9.389053065946376" sigma-noise="0.15527535281058666" total="17.89198978162701">
        <stand>3.189691948767816e-08 3.468448750345192e-09 0.0010007200287181562 8.347127127255012e-09 2.0324369519260175e-20 8.793733220205288 12.434433058081126 0.00010007200287181562</stand>
        <channel-parameters>0.24148000893621457 0.0006672325023369755 3.435606078669995e-05 0.3496151231568936 0.327518032523912 9.373713538176263 0.0003772325144632769</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294985647080226" sigma-channel="6.684076008346763" sigma-noise="0.15443319089880647" total="13.99526326146517">
        <stand>2.700215922498817e-07 3.375122862754991e-05 8.551341881275084 8.122530166481156e-05 3.1357764487485736e-21 8.792608685742726 0.0014503171407052031 0.8551341881275081</stand>
        <channel-parameters>0.2710539062347345 6.388919052600308 0.37526894261166227 0.21051578620837078 0.21005588753887575 0.0011040044846850107 1.8856953185350576</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230015733076604" sigma-channel="9.644009550546368" sigma-noise="0.15308884479350324" total="18.027305279358607">
        <stand>1.6477732117639245e-08 2.7925382292472252e-09 0.0005926104375681702 6.720488980852145e-09 2.962535218061653e-20 8.79168741508775 12.43622174418137 5.926104375681701e-05</stand>
        <channel-parameters>0.24164899454121 0.0005218226320699333 2.743466998455366e-05 0.3259589041279125 0.34971005798338917 9.629121420052936 0.0002178485539156081</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.295845164454922" sigma-channel="8.71009390295198" sigma-noise="0.14934059247053816" total="15.069036024877311">
        <stand>4.963699805393929e-08 3.3747637844676e-05 8.550195229341636 8.121666012985105e-05 1.0043012555210764e-21 8.794936638293056 0.000992204567390398 0.8550195229341634</stand>
        <channel-parameters>0.2728557572186822 6.765867691898257 0.4096197837099583 0.205497946599413 0.20814699529806996 0.0007364781541165151 5.4553621715158735</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.38406539136847" sigma-channel="15.632784913751783" sigma-noise="0.15527535281058666" total="29.81205880827566">
        <stand>3.189691948767817e-08 3.4684487503419064e-09 0.0013520458744176657 8.347127127260868e-09 2.2965389287299634e-21 14.656898661433653 20.72501135284192 0.00013520458744176655</stand>
        <channel-parameters>0.24148000893621457 0.0011079128091959968 3.435606078669995e-05 0.3496151231568935 0.327518032523912 15.623576771820325 0.0006287498833353258</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.491903014364844" sigma-channel="11.116457110721253" sigma-noise="0.15443319089880647" total="23.313463008637118">
        <stand>2.7002159224988164e-07 3.375122862754991e-05 14.251920688371266 8.122530166481156e-05 1.1968382350439937e-21 14.655021923063414 0.0024158285896585855 1.4251920688371265</stand>
        <channel-parameters>0.2710539062347346 10.648690852309945 0.37526894261166227 0.21051578620837078 0.21005588753887577 0.0018389671626693298 3.142970103759934</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.38453054695735" sigma-channel="16.058213688994684" sigma-noise="0.15308884479350324" total="30.037710534680023">
        <stand>1.6477732117639245e-08 2.7925382292507048e-09 0.0013034314039195695 6.720488980844145e-09 2.2965389287299634e-21 14.653486962677505 20.727993371480235 0.00013034314039195693</stand>
        <channel-parameters>0.24164899454121 0.0008751468268717115 2.743466998455366e-05 0.32595890412791245 0.34971005798338917 16.04927678789745 0.0003630976391588017</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.493778767771506" sigma-channel="14.497401887106404" sigma-noise="0.14934059247053816" total="25.103623887223893">
        <stand>4.963699805393929e-08 3.3747637844676e-05 14.25064124625111 8.121666012985105e-05 2.319736999573763e-21 14.658901110269701 0.0016508524934393662 1.425064124625111</stand>
        <channel-parameters>0.2728557572186822 11.276962897608156 0.4096197837099583 0.205497946599413 0.20814699529806996 0.0012253690791653945 9.092687972846855</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.383186831955555" sigma-channel="15.632244576298843" sigma-noise="0.15527535281058666" total="29.811027400517027">
        <stand>3.189691948767817e-08 3.4684487503419713e-09 0.0015888730090568516 8.347127127258762e-09 5.7413473218249085e-22 14.656391190615023 20.724294160811887 0.00015888730090568516</stand>
        <channel-parameters>0.24148000893621457 0.0011110188302202188 3.435606078669995e-05 0.3496151231568935 0.327518032523912 15.62303611567541 0.0006287281139129276</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.49170778292171" sigma-channel="11.11607267158947" sigma-noise="0.15443319089880647" total="23.31310809632992">
        <stand>2.7002159224988164e-07 3.375122862754991e-05 14.252157485196156 8.122530166481156e-05 4.5803925075423206e-21 14.65451633794426 0.00241685357329615 1.4252157485196153</stand>
        <channel-parameters>0.2710539062347346 10.64832152882787 0.37526894261166227 0.21051578620837078 0.21005588753887577 0.0018397473965235955 3.1428616741088056</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.38365230271495" sigma-channel="16.057658182255256" sigma-noise="0.15308884479350324" total="30.036671365477158">
        <stand>1.6477732117639245e-08 2.7925382292507697e-09 0.0010666593844265856 6.720488980844145e-09 1.7224041965474727e-21 14.652981009529068 20.727275523096775 0.00010666593844265857</stand>
        <channel-parameters>0.24164899454121 0.0008710649968053445 2.743466998455366e-05 0.32595890412791245 0.34971005798338917 16.048720972040535 0.0003630851021842106</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.493251174028554" sigma-channel="14.496903942580612" sigma-noise="0.14934059247053816" total="25.102905612992124">
        <stand>4.963699805393929e-08 3.3747637844676e-05 14.25040438674053 8.121666012985105e-05 8.664584587368328e-22 14.65839607543375 0.0016529688325978397 1.425040438674053</stand>
        <channel-parameters>0.2728557572186822 11.276575339274864 0.4096197837099583 0.205497946599413 0.20814699529806996 0.001226939962436993 9.09237470760656</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.5388019074941535" sigma-channel="1.6521299003499392" sigma-noise="0.15527535281058666" total="3.033011501514082">
        <stand>3.189691948767817e-08 3.468448750343549e-09 0.0002655071482524166 8.347127127273785e-09 1.8085244063748462e-20 1.465918228011748 2.0728238716977048 2.6550714825241657e-05</stand>
        <channel-parameters>0.24148000893621457 0.00011277507758234962 3.435606078671194e-05 0.3496151231568935 0.3275180325239118 1.5626009724472427 6.288478457379267e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.049444531769846" sigma-channel="1.2392914616919957" sigma-noise="0.15443319089880647" total="2.3999824637432656">
        <stand>2.7002159224988164e-07 3.375122862754991e-05 1.4253223547214768 8.122530166481158e-05 4.894687820832406e-22 1.4657297056099596 0.00024112161632870008 0.14253223547214766</stand>
        <channel-parameters>0.2710539062347346 1.0650317542267413 0.3752689426116624 0.2105157862083707 0.21005588753887597 0.00018354561103231976 0.3143458037190013</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.538848256201611" sigma-channel="1.692198668684488" sigma-noise="0.15308884479350324" total="3.0549505718940404">
        <stand>1.647773211763927e-08 2.792538229257994e-09 7.090399824170485e-08 6.720488980857676e-09 2.698433241257707e-20 1.4655763751845472 2.07312236892058 7.090399824168368e-09</stand>
        <channel-parameters>0.24164899454121003 8.541958571148615e-05 2.7434669984622962e-05 0.32595890412791256 0.3497100579833891 1.6051777959253566 3.63154055544239e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.049448927616359" sigma-channel="1.5578564885484483" sigma-noise="0.14934059247053816" total="2.578654757500468">
        <stand>4.9636998053939266e-08 3.374763784467601e-05 1.4249338042510205 8.121666012985105e-05 1.3422992502594184e-22 1.4661173767031503 0.00016413289672236983 0.14249338042510204</stand>
        <channel-parameters>0.27285575721868227 1.12787299428723 0.4096197837099582 0.2054979465994129 0.20814699529807001 0.00012183001044413189 0.9094097666428179</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.537923320363713" sigma-channel="1.6516185514487205" sigma-noise="0.15527535281058666" total="3.031997535408958">
        <stand>3.189691948767817e-08 3.4684487503427216e-09 2.8584740095137426e-05 8.347127127268887e-09 1.073631949181258e-20 1.4654107571931196 2.0721066796676766 2.858474009513744e-06</stand>
        <channel-parameters>0.24148000893621457 0.00010911808635934937 3.435606078671194e-05 0.3496151231568935 0.3275180325239118 1.5620603163023308 6.286301515139436e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.048916555453716" sigma-channel="1.2389526393950832" sigma-noise="0.15443319089880647" total="2.3993566438375833">
        <stand>2.7002159224988164e-07 3.37512286275499e-05 1.4250854626352656 8.122530166481158e-05 4.894687820832406e-22 1.4652241204908085 0.00024214659996626563 0.14250854626352652</stand>
        <channel-parameters>0.2710539062347346 1.0646694838870403 0.3752689426116624 0.2105157862083707 0.21005588753887597 0.00018432584488658622 0.3142373740678727</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.5379700342929294" sigma-channel="1.6916714448568444" sigma-noise="0.15308884479350324" total="3.053928677410968">
        <stand>1.647773211763927e-08 2.7925382292588215e-09 0.0002369381748369698 6.720488980857676e-09 1.2286483268705305e-20 1.46507042203611 2.07240452053712 2.3693817483696975e-05</stand>
        <channel-parameters>0.24164899454121003 8.920159665666062e-05 2.7434669984622962e-05 0.32595890412791256 0.3497100579833891 1.6046219800684418 3.630286857983278e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.049254103662506" sigma-channel="1.5573897052180552" sigma-noise="0.14934059247053816" total="2.578217928697311">
        <stand>4.9636998053939266e-08 3.374763784467601e-05 1.4251707590481435 8.121666012985104e-05 7.214694646909941e-21 1.465612341867194 0.00016624923588084306 0.14251707590481433</stand>
        <channel-parameters>0.27285575721868227 1.127480829401072 0.4096197837099582 0.2054979465994129 0.20814699529807001 0.00012340089371573007 0.9090965014025228</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.615527127910458" sigma-channel="4.717863822185788" sigma-noise="0.15527535281058666" total="8.959832750437927">
        <stand>3.1896919487678175e-08 3.468448750339332e-09 0.0005595951874494611 8.34712712727505e-09 3.2208958475437735e-20 4.397247213216617 6.217754423063086 5.5959518744946105e-05</stand>
        <channel-parameters>0.24148000893621457 0.0003346682415240487 3.435606078671194e-05 0.3496151231568935 0.32751803252391176 4.687262261196817 0.00018863258429897966</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805605800916" sigma-channel="3.3761178344483445" sigma-noise="0.15443319089880647" total="7.0155210076835015">
        <stand>2.700215922498817e-07 3.3751228627549905e-05 4.27573016822956 8.12253016648116e-05 9.554980511654104e-21 4.3966835317107265 0.000724389832623666 0.427573016822956</stand>
        <channel-parameters>0.2710539062347345 3.1947329923405228 0.37526894261166227 0.21051578620837066 0.21005588753887589 0.0005514170669512258 0.9429289815058753</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.615666539252625" sigma-channel="4.844682617749348" sigma-noise="0.15308884479350324" total="9.027334196661544">
        <stand>1.6477732117639262e-08 2.7925382292590026e-09 0.0002370838310881762 6.720488980855418e-09 3.685944980611592e-20 4.396223172405205 6.218649258378281 2.370838310881761e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002600407680796329 2.7434669984622972e-05 0.3259589041279125 0.3497100579833891 4.8149775719191545 0.00010893367968868056</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.148151912029848" sigma-channel="4.3835536882845965" sigma-noise="0.14934059247053816" total="7.552325303112228">
        <stand>4.9636998053939266e-08 3.374763784467601e-05 4.275038371399861 8.121666012985104e-05 1.0620697082826e-20 4.397847095273495 0.0004945150293255827 0.427503837139986</stand>
        <channel-parameters>0.27285575721868227 3.383226817975532 0.4096197837099584 0.20549794659941292 0.20814699529807001 0.00036706091460399383 2.7279160346881586</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.6146485407796085" sigma-channel="4.717326673049822" sigma-noise="0.15527535281058666" total="8.95880314411779">
        <stand>3.1896919487678175e-08 3.4684487503418154e-09 0.0003226804775932007 8.34712712727505e-09 3.2208958475437735e-20 4.396739742397988 6.217037231033057 3.226804775932006e-05</stand>
        <channel-parameters>0.24148000893621457 0.00033101125030104837 3.435606078671194e-05 0.3496151231568935 0.32751803252391176 4.686721605051904 0.00018861081487658139</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.147277634890898" sigma-channel="3.3757447443496456" sigma-noise="0.15443319089880647" total="7.01487879509584">
        <stand>2.700215922498817e-07 3.375122862754991e-05 4.275493283840665 8.122530166481158e-05 1.4684063462497219e-21 4.396177946591575 0.0007254148162612313 0.4275493283840664</stand>
        <channel-parameters>0.2710539062347345 3.1943707220008215 0.37526894261166227 0.21051578620837066 0.21005588753887589 0.0005521973008054921 0.9428205518547469</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.614788317342722" sigma-channel="4.8441302104569965" sigma-noise="0.15308884479350324" total="9.026296849107144">
        <stand>1.6477732117639262e-08 2.792538229257761e-09 0.000473943405417458 6.72048898084072e-09 2.583606294821209e-20 4.395717219256767 6.217931409994821 4.739434054174579e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002638227790248073 2.7434669984622972e-05 0.3259589041279125 0.3497100579833891 4.81442175606224 0.00010892114271408944</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.147957082667005" sigma-channel="4.383056068896852" sigma-noise="0.14934059247053816" total="7.551877872818678">
        <stand>4.9636998053939266e-08 3.374763784467601e-05 4.275275318497631 8.121666012985104e-05 4.0268977507782555e-22 4.3973420604375395 0.0004966313684840559 0.42752753184976305</stand>
        <channel-parameters>0.27285575721868227 3.3828346530893736 0.4096197837099584 0.20549794659941292 0.20814699529807001 0.000368631797875592 2.7276027694478633</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.23061496085944" sigma-channel="9.38959283885624" sigma-noise="0.15527535281058666" total="17.89302087967949">
        <stand>3.189691948767817e-08 3.468448750342941e-09 0.001000720028718463 8.347127127280618e-09 2.0324369519260175e-20 8.794240691023917 12.435150250111157 0.00010007200287184626</stand>
        <channel-parameters>0.24148000893621457 0.000667507987436597 3.4356060786711935e-05 0.3496151231568936 0.32751803252391176 9.374254194321177 0.00037725428388676034</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295347215055502" sigma-channel="6.6844562421693485" sigma-noise="0.15443319089880647" total="13.995762501653886">
        <stand>2.700215922498817e-07 3.375122862754991e-05 8.551341881275084 8.122530166481158e-05 1.9109961023308207e-20 8.793114270861878 0.0014492921570661147 0.8551341881275081</stand>
        <channel-parameters>0.2710539062347345 6.389284849511196 0.37526894261166227 0.2105157862083707 0.21005588753887586 0.0011032242508295848 1.8858037481861867</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230893966155175" sigma-channel="9.644564508409369" sigma-noise="0.15308884479350324" total="18.028344121397616">
        <stand>1.6477732117639262e-08 2.792538229259895e-09 0.0005926104375699576 6.720488980844681e-09 2.962535218061653e-20 8.792193368236191 12.436939592564832 5.926104375699574e-05</stand>
        <channel-parameters>0.24164899454121 0.000521972541631853 2.743466998462297e-05 0.3259589041279125 0.34971005798338917 9.629677235909853 0.00021786109089006557</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.296206409209276" sigma-channel="8.710592947720572" sigma-noise="0.14934059247053816" total="15.069619244404223">
        <stand>4.963699805393926e-08 3.3747637844676e-05 8.550195229341636 8.121666012985103e-05 2.28521532659633e-20 8.795441673129012 0.0009900882282304025 0.8550195229341634</stand>
        <channel-parameters>0.2728557572186822 6.766257553507985 0.4096197837099583 0.20549794659941295 0.20814699529807004 0.000734907270843787 5.45567543675617</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736373730029" sigma-channel="9.38905306570668" sigma-noise="0.15527535281058666" total="17.891989769703144">
        <stand>3.189691948767817e-08 3.468448750342941e-09 0.0007638313013668607 8.347127127273269e-09 3.1347756377164e-20 8.79373322020529 12.434433058081126 7.638313013668604e-05</stand>
        <channel-parameters>0.24148000893621457 0.0006638509962135967 3.4356060786711935e-05 0.3496151231568936 0.32751803252391176 9.373713538176263 0.0003772325144643619</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.29481926239459" sigma-channel="6.6840793791908935" sigma-noise="0.15443319089880647" total="13.99511870091587">
        <stand>2.700215922498817e-07 3.375122862754991e-05 8.551105022865368 8.12253016648116e-05 2.9368126924994437e-21 8.792608685742728 0.00145031714070368 0.8551105022865365</stand>
        <channel-parameters>0.2710539062347345 6.388922579171494 0.37526894261166227 0.2105157862083707 0.21005588753887586 0.0011040044846838512 1.8856953185350582</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.230015744243968" sigma-channel="9.64400955075992" sigma-noise="0.15308884479350324" total="18.027305288907378">
        <stand>1.6477732117639262e-08 2.792538229259895e-09 0.0008294440354413106 6.720488980852031e-09 1.8601965322712703e-20 8.791687415087754 12.43622174418137 8.294440354413105e-05</stand>
        <channel-parameters>0.24164899454121 0.0005257545525770275 2.743466998462297e-05 0.3259589041279125 0.34971005798338917 9.629121420052936 0.00021784855391547445</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.296011561595726" sigma-channel="8.710092113802206" sigma-noise="0.14934059247053816" total="15.069170765718152">
        <stand>4.963699805393926e-08 3.374763784467601e-05 8.550432150453348 8.121666012985103e-05 1.0218007307748174e-20 8.794936638293052 0.0009922045673888753 0.8550432150453346</stand>
        <channel-parameters>0.2728557572186822 6.765865388621826 0.4096197837099583 0.20549794659941295 0.20814699529807004 0.0007364781541153849 5.4553621715158735</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.384065405224685" sigma-channel="15.632784913991799" sigma-noise="0.15527535281058666" total="29.812058820199663">
        <stand>3.189691948767817e-08 3.4684487503437816e-09 0.0015888730090573623 8.347127127273497e-09 5.7413473218249085e-22 14.656898661433651 20.72501135284192 0.00015888730090573623</stand>
        <channel-parameters>0.24148000893621457 0.001111294315319995 3.435606078671194e-05 0.3496151231568935 0.32751803252391176 15.623576771820325 0.0006287498833371345</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.492069351875983" sigma-channel="11.116453732543707" sigma-noise="0.15443319089880647" total="23.31360760415108">
        <stand>2.7002159224988164e-07 3.375122862754991e-05 14.252157485196156 8.122530166481156e-05 4.0926022565669624e-22 14.655021923063416 0.0024158285896560463 1.4252157485196153</stand>
        <channel-parameters>0.2710539062347346 10.64868732573876 0.37526894261166227 0.2105157862083707 0.21005588753887589 0.001838967162667397 3.1429701037599354</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.38453053579341" sigma-channel="16.05821368878088" sigma-noise="0.15308884479350324" total="30.037710525131203">
        <stand>1.6477732117639265e-08 2.79253822925714e-09 0.0010666593844295648 6.720488980858307e-09 1.7224041965474727e-21 14.653486962677505 20.727993371480235 0.00010666593844295646</stand>
        <channel-parameters>0.24164899454121 0.0008712149063681467 2.743466998462297e-05 0.32595890412791245 0.34971005798338917 16.04927678789745 0.0003630976391585789</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.493612417804854" sigma-channel="14.497403678735283" sigma-noise="0.14934059247053816" total="25.10348911940275">
        <stand>4.9636998053939266e-08 3.3747637844676e-05 14.25040438674053 8.121666012985104e-05 1.0432123399092256e-22 14.6589011102697 0.0016508524934368278 1.425040438674053</stand>
        <channel-parameters>0.2728557572186822 11.276965200884588 0.4096197837099583 0.20549794659941292 0.20814699529807001 0.0012253690791635108 9.092687972846852</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.38318681809886" sigma-channel="15.632244576058877" sigma-noise="0.15527535281058666" total="29.81102738859264">
        <stand>3.189691948767817e-08 3.4684487503434263e-09 0.0013520458744181764 8.347127127270053e-09 2.2965389287299634e-21 14.656391190615025 20.724294160811887 0.00013520458744181762</stand>
        <channel-parameters>0.24148000893621457 0.0011076373240969948 3.435606078671194e-05 0.3496151231568935 0.32751803252391176 15.62303611567541 0.0006287281139147359</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491541442475583" sigma-channel="11.116076049766772" sigma-noise="0.15443319089880647" total="23.312963497662494">
        <stand>2.7002159224988164e-07 3.375122862754991e-05 14.251920688371266 8.122530166481156e-05 7.516595462228044e-23 14.65451633794426 0.002416853573293612 1.4251920688371265</stand>
        <channel-parameters>0.2710539062347346 10.648325055399056 0.37526894261166227 0.2105157862083707 0.21005588753887589 0.0018397473965216635 3.142861674108807</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.38365231387928" sigma-channel="16.05765818246903" sigma-noise="0.15308884479350324" total="30.03667137502629">
        <stand>1.6477732117639265e-08 2.792538229256752e-09 0.0013034314039225485 6.72048898085869e-09 2.2965389287299634e-21 14.652981009529068 20.727275523096775 0.00013034314039225484</stand>
        <channel-parameters>0.24164899454121 0.000874996917313321 2.743466998462297e-05 0.32595890412791245 0.34971005798338917 16.048720972040535 0.00036308510218398786</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.4934175269275" sigma-channel="14.496902150951911" sigma-noise="0.14934059247053816" total="25.103040383981636">
        <stand>4.9636998053939266e-08 3.3747637844676e-05 14.25064124625111 8.121666012985104e-05 3.921244905470015e-23 14.658396075433744 0.0016529688325953012 1.425064124625111</stand>
        <channel-parameters>0.2728557572186822 11.276573035998432 0.4096197837099583 0.20549794659941292 0.20814699529807001 0.0012269399624351088 9.092374707606556</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.51979540825266" sigma-channel="1.194413980290859" sigma-noise="0.15527535281058666" total="2.792866643962059">
        <stand>7.176370757832199e-09 6.986305863356417e-06 0.2952110375306056 1.681315982703416e-05 9.607505569641673e-22 2.502268535574876 0.00015081435282863896 0.029521103753060548</stand>
        <channel-parameters>0.24148000893621457 0.223513916917475 0.06920152673217285 0.3445383020226265 0.3228480114623164 0.00011369159609109386 1.0443310520371294</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.9328949105642768" sigma-channel="1.3989323267862868" sigma-noise="0.15443319089880647" total="2.3910131745066074">
        <stand>2.7163793658879783e-08 1.6869757102994576e-05 0.712271440478149 4.0598554939251764e-05 1.6075772501109746e-20 1.036597912953361 1.465995767130029 0.07122714404781491</stand>
        <channel-parameters>0.2710539062347346 0.532334289913711 0.18756934688264457 0.04727840268710011 0.4675020242578379 1.1159393045950148 0.31442877913582296</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.7813081491243115" sigma-channel="1.3653908925904183" sigma-noise="0.15308884479350324" total="2.2496193469353316">
        <stand>9.015543192185144e-08 4.073520922832337e-05 1.7201492650181414 9.803286554282609e-05 3.21167128535507e-22 0.4295998920534688 0.0001213781025068753 0.17201492650181416</stand>
        <channel-parameters>0.24164899454121003 1.2738320921193573 0.40019399205530415 0.05517204165553817 0.059156910220801946 9.398067281336255e-05 0.1286511553623312</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329145940653" sigma-channel="1.6297753275534952" sigma-noise="0.14934059247053816" total="2.5327117993984585">
        <stand>1.69280584991621e-07 1.687890757924841e-05 0.7126566666353514 4.062057636556181e-05 1.366440662594328e-20 1.0365854795979412 1.46584141357705 0.07126566666353513</stand>
        <channel-parameters>0.27285575721868227 0.5641063859278252 0.2048716566087854 0.4570353562187024 0.04680537299583307 1.0880419360879636 0.9091873455274563</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.5188876281882813" sigma-channel="1.194082904012347" sigma-noise="0.15527535281058666" total="2.7919060335700765">
        <stand>7.176370757832199e-09 6.986305863356417e-06 0.2948066196663844 1.681315982703416e-05 1.37370985869076e-20 2.5014025681699232 0.00015044033869876378 0.02948066196663843</stand>
        <channel-parameters>0.24148000893621457 0.22343329893263097 0.06920152673217285 0.3445383020226265 0.3228480114623164 0.00011340964505269074 1.0439696373157552</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.9323840794657718" sigma-channel="1.3985309506709542" sigma-noise="0.15443319089880647" total="2.390365382323081">
        <stand>2.7163793658879783e-08 1.6869757102994576e-05 0.7124389760981552 4.0598554939251764e-05 1.6075772501109746e-20 1.0362411350600231 1.4654922555370382 0.0712438976098155</stand>
        <channel-parameters>0.2710539062347346 0.5321467393665075 0.18756934688264457 0.04727840268710011 0.4675020242578379 1.1155560235586461 0.31432078526134527</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.781204299807142" sigma-channel="1.3649793476153618" sigma-noise="0.15308884479350324" total="2.2492873474654407">
        <stand>9.015543192185144e-08 4.073520922832337e-05 1.7200798329672606 9.803286554282605e-05 1.5160640144484638e-21 0.429450059495883 0.00012116987884915233 0.17200798329672606</stand>
        <channel-parameters>0.24164899454121003 1.2733954892036452 0.40019399205530415 0.05517204165553817 0.059156910220801946 9.381944933858167e-05 0.12860628539432903</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.93240045506445" sigma-channel="1.629281171367559" sigma-noise="0.14934059247053816" total="2.532001434965152">
        <stand>1.69280584991621e-07 1.6878907579248415e-05 0.7128242000974433 4.06205763655618e-05 6.315482054007399e-21 1.0362268695629309 1.4653347289773553 0.07128242000974432</stand>
        <channel-parameters>0.27285575721868227 0.5639106007349887 0.2048716566087854 0.4570353562187024 0.04680537299583307 1.0876658421341898 0.9088730746929571</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.558478431698288" sigma-channel="3.247912991436144" sigma-noise="0.15527535281058666" total="8.228222495629195">
        <stand>7.1763707578321984e-09 6.986305863356417e-06 0.8852286881572369 1.681315982703416e-05 8.141135187011324e-21 7.505939639319673 0.00045206904435604166 0.08852286881572366</stand>
        <channel-parameters>0.24148000893621457 0.6704611327675807 0.06920152673217284 0.34453830202262653 0.32284801146231645 0.00034079283723487835 3.132631741390014</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.79817387471179" sigma-channel="3.8696471469461167" sigma-noise="0.15443319089880647" total="6.972577639131008">
        <stand>2.7163793658879786e-08 1.6869757102994576e-05 2.136981859776314 4.0598554939251764e-05 3.7203930645425406e-20 3.109436960966744 4.397483789797096 0.2136981859776314</stand>
        <channel-parameters>0.2710539062347345 1.5968153191939296 0.1875693468826445 0.04727840268710011 0.4675020242578379 3.3474346327486755 0.9431783435329909</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.343820585425728" sigma-channel="3.869691914612019" sigma-noise="0.15308884479350324" total="6.599573483008855">
        <stand>9.015543192185144e-08 4.073520922832337e-05 5.160378361875519 9.803286554282608e-05 9.635013856065212e-22 1.2886498436028204 0.0003639260838629029 0.5160378361875517</stand>
        <channel-parameters>0.24164899454120994 3.8210596734423596 0.40019399205530404 0.05517204165553816 0.05915691022080196 0.0002817807949653067 0.3859085961189915</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.798229617117839" sigma-channel="4.613102947172096" sigma-noise="0.14934059247053816" total="7.41097079380224">
        <stand>1.6928058499162101e-07 1.6878907579248415e-05 2.1381375360899715 4.062057636556179e-05 3.548152644887794e-20 3.109397828758814 4.397017556131455 0.21381375360899715</stand>
        <channel-parameters>0.27285575721868227 1.6921233725906388 0.20487165660878534 0.4570353562187023 0.04680537299583307 3.2637497143101166 2.7272477657478693</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.557570653186577" sigma-channel="3.247547763461009" sigma-noise="0.15527535281058666" total="8.22724444082331">
        <stand>7.1763707578321984e-09 6.9863058633564155e-06 0.8848242834337332 1.6813159827034155e-05 1.9164522044915148e-20 7.505073671914722 0.00045169503022616657 0.0884824283433733</stand>
        <channel-parameters>0.24148000893621457 0.6703805147827371 0.06920152673217284 0.34453830202262653 0.32284801146231645 0.0003405108861964754 3.13227032666864</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.797663041584339" sigma-channel="3.8692118754390985" sigma-noise="0.15443319089880647" total="6.971911279645138">
        <stand>2.7163793658879786e-08 1.6869757102994576e-05 2.1371493899525986 4.0598554939251744e-05 1.515715692961776e-20 3.1090801830734067 4.396980278204105 0.21371493899525984</stand>
        <channel-parameters>0.2710539062347345 1.5966277686467263 0.1875693468826445 0.04727840268710011 0.4675020242578379 3.3470513517123073 0.9430703496585136</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.343716738308731" sigma-channel="3.8692563243543874" sigma-noise="0.15308884479350324" total="6.599233991702184">
        <stand>9.015543192185144e-08 4.0735209228323376e-05 5.160308932080688 9.803286554282608e-05 1.792345328869435e-21 1.2885000110452354 0.00036371786020518 0.5160308932080687</stand>
        <channel-parameters>0.24164899454120994 3.820623070526647 0.40019399205530404 0.05517204165553816 0.05915691022080196 0.0002816195714905259 0.38586372615098935</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.7977154760869585" sigma-channel="4.612579251614015" sigma-noise="0.14934059247053816" total="7.410242553833024">
        <stand>1.6928058499162101e-07 1.6878907579248415e-05 2.1383050641084123 4.06205763655618e-05 3.548152644887794e-20 3.109039218723803 4.39651087153176 0.21383050641084117</stand>
        <channel-parameters>0.27285575721868227 1.6919275873978026 0.20487165660878534 0.4570353562187023 0.04680537299583307 3.2633736203563433 2.7269334949133706</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.116502969227056" sigma-channel="6.429250811306755" sigma-noise="0.15527535281058666" total="16.427660772262417">
        <stand>7.1763707578321984e-09 6.986305863356417e-06 1.7702551517771303 1.681315982703416e-05 5.258883516118821e-21 15.011446294936873 0.0009039510816471458 0.17702551517771295</stand>
        <channel-parameters>0.24148000893621457 1.3408819565427395 0.06920152673217285 0.3445383020226265 0.32284801146231656 0.0006814446989505553 6.26508277541934</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596092331236722" sigma-channel="7.674957322830804" sigma-noise="0.15443319089880647" total="13.906767304887664">
        <stand>2.7163793658879786e-08 1.6869757102994576e-05 4.274047493827313 4.059855493925175e-05 2.4802620430283605e-20 6.218695532986819 8.794715823797697 0.4274047493827312</stand>
        <channel-parameters>0.2710539062347345 3.1935368631142573 0.18756934688264448 0.04727840268710011 0.46750202425783777 6.694677624979167 1.8863026901287434</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.687589241417827" sigma-channel="7.6954149995292" sigma-noise="0.15308884479350324" total="13.170702790764405">
        <stand>9.015543192185144e-08 4.0735209228323376e-05 10.320722005046429 9.803286554282608e-05 3.58469065773887e-21 2.5772247709268488 0.0007277480558969441 1.0320722005046425</stand>
        <channel-parameters>0.24164899454121 7.641901045426865 0.40019399205530404 0.05517204165553817 0.05915691022080193 0.0005634809781932228 0.771794757253982</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.596202162062276" sigma-channel="9.172543779564233" sigma-noise="0.14934059247053816" total="14.786134267752331">
        <stand>1.69280584991621e-07 1.6878907579248415e-05 4.2763588453755865 4.062057636556179e-05 3.7892892324044393e-20 6.218616352500122 8.793781769963063 0.4276358845375586</stand>
        <channel-parameters>0.2728557572186822 3.38414885258486 0.20487165660878534 0.4570353562187023 0.04680537299583307 6.527311381643346 5.45433839607849</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.115595195960559" sigma-channel="6.428881811538491" sigma-noise="0.15527535281058666" total="16.42668103757015">
        <stand>7.1763707578321984e-09 6.986305863356417e-06 1.7698507914048098 1.6813159827034155e-05 1.6282270374022647e-20 15.01058032753192 0.0009035770675172704 0.17698507914048087</stand>
        <channel-parameters>0.24148000893621457 1.340801338557896 0.06920152673217285 0.3445383020226265 0.32284801146231656 0.0006811627479121523 6.264721360697967</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.59558149126916" sigma-channel="7.674518414703014" sigma-noise="0.15443319089880647" total="13.906099116169521">
        <stand>2.7163793658879786e-08 1.6869757102994576e-05 4.274215005630515 4.0598554939251764e-05 3.582600728818743e-20 6.218338755093483 8.794212312204708 0.4274215005630513</stand>
        <channel-parameters>0.2710539062347345 3.193349312567055 0.18756934688264448 0.04727840268710011 0.46750202425783777 6.6942943439428 1.8861946962542657</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687485401727361" sigma-channel="7.694976932653182" sigma-noise="0.15308884479350324" total="13.170362576656736">
        <stand>9.015543192185144e-08 4.0735209228323376e-05 10.320652582865984 9.803286554282608e-05 3.58469065773887e-21 2.577074938369263 0.0007275398322392215 1.0320652582865983</stand>
        <channel-parameters>0.24164899454121 7.64146444251115 0.40019399205530404 0.05517204165553817 0.05915691022080193 0.0005633197547184422 0.7717498872859795</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595688014187736" sigma-channel="9.172017035006366" sigma-noise="0.14934059247053816" total="14.78540427669746">
        <stand>1.69280584991621e-07 1.6878907579248415e-05 4.276526355021181 4.062057636556179e-05 3.238119889509249e-20 6.218257742465113 8.79327508536337 0.427652635502118</stand>
        <channel-parameters>0.2728557572186822 3.383953067392023 0.20487165660878534 0.4570353562187023 0.04680537299583307 6.526935287689573 5.454024125243991</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.19386901725784" sigma-channel="10.691540286400919" sigma-noise="0.15527535281058666" total="27.369036888236838">
        <stand>7.1763707578321984e-09 6.986305863356419e-06 2.95029041360286 1.681315982703414e-05 3.2746424837029667e-21 25.01878850242647 0.0015064604647019517 0.29502904136028574</stand>
        <channel-parameters>0.24148000893621457 2.234776388242953 0.06920152673217284 0.3445383020226265 0.32284801146231645 0.0011356471812381248 10.44168415412511</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.326650278386047" sigma-channel="12.76853523287381" sigma-noise="0.15443319089880647" total="23.164169585517858">
        <stand>2.7163793658879783e-08 1.6869757102994576e-05 7.1234683487570365 4.059855493925175e-05 5.7413473218249085e-22 10.36437362901359 14.657691869131837 0.7123468348757035</stand>
        <channel-parameters>0.2710539062347346 5.322498921674694 0.18756934688264454 0.04727840268710011 0.46750202425783777 11.15766828128649 3.1438018189230803</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.81261411289507" sigma-channel="12.809935823009527" sigma-noise="0.15308884479350324" total="21.94099162569759">
        <stand>9.015543192185144e-08 4.0735209228323376e-05 17.20118019199211 9.803286554282605e-05 9.911743713245699e-22 4.29532467402555 0.0012128440186089998 1.7201180191992111</stand>
        <channel-parameters>0.24164899454121 12.736356208072868 0.40019399205530404 0.05517204165553817 0.059156910220801946 0.0009390812224971115 1.286309638767302</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.3268322271175" sigma-channel="15.268343261588441" sigma-noise="0.14934059247053816" total="24.630693301273517">
        <stand>1.69280584991621e-07 1.6878907579248415e-05 7.127320600618011 4.06205763655618e-05 3.4448083930949455e-21 10.36424105082187 14.656134055071877 0.7127320600618011</stand>
        <channel-parameters>0.2728557572186822 5.640182825910488 0.20487165660878537 0.4570353562187024 0.04680537299583307 10.878726938087654 9.090459236519315</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.192961256425658" sigma-channel="10.69117046675138" sigma-noise="0.15527535281058666" total="27.368056804458945">
        <stand>7.1763707578321984e-09 6.9863058633564206e-06 2.949886158367041 1.681315982703414e-05 5.786481937001364e-21 25.017922535021523 0.0015060864505720762 0.29498861583670394</stand>
        <channel-parameters>0.24148000893621457 2.234695770258108 0.06920152673217284 0.3445383020226265 0.32284801146231645 0.0011353652301997214 10.441322739403736</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.326139422204157" sigma-channel="12.768095537068515" sigma-noise="0.15443319089880647" total="23.16350099230757">
        <stand>2.7163793658879783e-08 1.6869757102994576e-05 7.123635817006009 4.0598554939251764e-05 5.7413473218249085e-22 10.364016851120253 14.657188357538839 0.7123635817006007</stand>
        <channel-parameters>0.2710539062347346 5.322311371127491 0.18756934688264454 0.04727840268710011 0.46750202425783777 11.157285000250118 3.1436938250486013</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.81251029080958" sigma-channel="12.809497222299507" sigma-noise="0.15308884479350324" total="21.940651269793616">
        <stand>9.015543192185144e-08 4.0735209228323376e-05 17.201110787861914 9.803286554282605e-05 1.9916349794672772e-21 4.295174841467966 0.001212635794951277 1.7201110787861913</stand>
        <channel-parameters>0.24164899454121 12.735919605157157 0.40019399205530404 0.05517204165553817 0.059156910220801946 0.0009389199990223308 1.2862647687992996</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.326318063020228" sigma-channel="15.267815859657224" sigma-noise="0.14934059247053816" total="24.629962923439045">
        <stand>1.69280584991621e-07 1.6878907579248415e-05 7.127488066709936 4.06205763655618e-05 1.1482694643649817e-21 10.36388244078686 14.65562737047218 0.7127488066709934</stand>
        <channel-parameters>0.2728557572186822 5.63998704071765 0.20487165660878537 0.4570353562187024 0.04680537299583307 10.87835084413388 9.090144965684821</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.7812193238231249" sigma-channel="1.3993668872674903" sigma-noise="0.15527535281058666" total="2.2704802135081614">
        <stand>1.3208284886100606e-07 4.073570343797159e-05 1.720170097327448 9.803405490183297e-05 9.276004436435718e-22 0.4291470961907264 0.00015081435282845947 0.1720170097327448</stand>
        <channel-parameters>0.24148000893621457 1.30325217211111 0.40349977878900684 0.059119209402523895 0.05534159927725993 0.00011369159609095854 0.17910613728469255</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.9327990981334113" sigma-channel="1.3992614003841681" sigma-noise="0.15443319089880647" total="2.391128275689445">
        <stand>8.264000572284894e-08 1.6875321135980726e-05 0.7125052493537557 4.061194527424548e-05 8.726847929173862e-21 1.0362569154933676 1.465995767130029 0.07125052493537554</stand>
        <channel-parameters>0.2710539062347346 0.5325094627272655 0.1876312115572141 0.46830170139555144 0.04722880845219385 1.1159393045950148 0.3143769578987281</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.5198017574880947" sigma-channel="0.9457588146060208" sigma-noise="0.15308884479350324" total="2.695792430222565">
        <stand>1.0392173861352568e-07 6.993665918315127e-06 0.29552182611867805 1.6830872446947572e-05 7.636934578670177e-21 2.502237878533055 0.0001213781025066958 0.029552182611867803</stand>
        <channel-parameters>0.24164899454121003 0.21870178604524537 0.06870771344917066 0.32122415253035097 0.344704154017177 9.398067281322352e-05 0.7493386143376755</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.932979710183046" sigma-channel="1.6314698982268958" sigma-noise="0.14934059247053816" total="2.5338522453685535">
        <stand>4.601928567232494e-08 1.6875103776263126e-05 0.7124971951242117 4.0611422178958305e-05 1.366440662594328e-20 1.0368175985665182 1.46584141357705 0.07124971951242118</stand>
        <channel-parameters>0.27285575721868227 0.5639800960911817 0.20482548706757828 0.04617377580212679 0.46307821773384816 1.0880419360879636 0.9092898479781799</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.781115948116603" sigma-channel="1.3989420806501882" sigma-noise="0.15527535281058666" total="2.270137308807473">
        <stand>1.3208284886100606e-07 4.073570343797159e-05 1.720100738346073 9.803405490183297e-05 9.09630699340399e-22 0.42899880089998726 0.00015044033869858437 0.17201007383460723</stand>
        <channel-parameters>0.24148000893621457 1.3028045327337547 0.40349977878900684 0.059119209402523895 0.05534159927725993 0.00011340964505255552 0.17904424567954466</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.932287527463384" sigma-channel="1.3988603865866587" sigma-noise="0.15443319089880647" total="2.390480094124007">
        <stand>8.264000572284894e-08 1.6875321135980726e-05 0.7126727297348888 4.061194527424549e-05 1.6075772501109746e-20 1.0358986880542678 1.4654922555370382 0.07126727297348885</stand>
        <channel-parameters>0.2710539062347346 0.5323226568219999 0.1876312115572141 0.46830170139555144 0.04722880845219385 1.1155560235586461 0.3142689818993377</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.518894545253406" sigma-channel="0.9455349535716492" sigma-noise="0.15308884479350324" total="2.6948659100098675">
        <stand>1.0392173861352568e-07 6.993665918315125e-06 0.295117413160895 1.6830872446947575e-05 7.636934578670177e-21 2.5013725201710235 0.00012116987884897285 0.0295117413160895</stand>
        <channel-parameters>0.24164899454121003 0.21862157767776416 0.06870771344917066 0.32122415253035097 0.344704154017177 9.38194493384427e-05 0.7490794677346363</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324671507784423" sigma-channel="1.630975668306585" sigma-noise="0.14934059247053816" total="2.5331430145187843">
        <stand>4.601928567232494e-08 1.687510377626312e-05 0.7126647663498807 4.061142217895831e-05 6.315482054007399e-21 1.036461981487048 1.4653347289773553 0.07126647663498806</stand>
        <channel-parameters>0.27285575721868227 0.563782682509814 0.20482548706757828 0.04617377580212679 0.46307821773384816 1.0876658421341898 0.9089755418345644</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.343554583202418" sigma-channel="3.974798487957106" sigma-noise="0.15527535281058666" total="6.661584574162525">
        <stand>1.320828488610061e-07 4.07357034379716e-05 5.16044093187413 9.803405490183297e-05 2.7828013309307152e-21 1.2872929932814403 0.0004520690443555032 0.516044093187413</stand>
        <channel-parameters>0.24148000893621457 3.909308876955976 0.40349977878900695 0.05911920940252389 0.05534159927725991 0.00034079283723447253 0.5372565202489298</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.797885697800378" sigma-channel="3.869925538313202" sigma-noise="0.15443319089880647" total="6.972492513247905">
        <stand>8.264000572284893e-08 1.6875321135980726e-05 2.137683231163363 4.0611945274245504e-05 2.6180543787521586e-20 3.1084125190410012 4.397483789797096 0.21376832311633623</stand>
        <channel-parameters>0.2710539062347345 1.5973415822765307 0.18763121155721416 0.46830170139555133 0.047228808452193856 3.3474346327486755 0.9430228976967937</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558498047236831" sigma-channel="2.4016452983737104" sigma-noise="0.15308884479350324" total="7.932353311828952">
        <stand>1.039217386135257e-07 6.993665918315122e-06 0.8861610588279718 1.6830872446947572e-05 8.640300202028822e-22 7.505848277237133 0.0003639260838623644 0.08861610588279714</stand>
        <channel-parameters>0.24164899454120994 0.6560251497682547 0.06870771344917065 0.32122415253035097 0.344704154017177 0.00028178079496488974 2.2477566964099873</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.7984265451555945" sigma-channel="4.613739364619881" sigma-noise="0.14934059247053816" total="7.4115210272094325">
        <stand>4.601928567232495e-08 1.6875103776263126e-05 2.1376591593207435 4.0611422178958305e-05 4.099321987782985e-20 3.110097178620084 4.397017556131455 0.21376591593207434</stand>
        <channel-parameters>0.27285575721868227 1.6917428746921772 0.20482548706757836 0.046173775802126796 0.4630782177338482 3.2637497143101166 2.7275552377909245</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.3434512096938915" sigma-channel="3.9743498587021264" sigma-noise="0.15527535281058666" total="6.661233974642775">
        <stand>1.320828488610061e-07 4.073570343797159e-05 5.1603715751464305 9.803405490183297e-05 2.695461645475903e-23 1.287144697990701 0.0004516950302256281 0.5160371575146431</stand>
        <channel-parameters>0.24148000893621457 3.9088612375786203 0.40349977878900695 0.05911920940252389 0.05534159927725991 0.0003405108861960696 0.537194628643782</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.797374125101299" sigma-channel="3.869490588663793" sigma-noise="0.15443319089880647" total="6.971825713011112">
        <stand>8.264000572284893e-08 1.6875321135980723e-05 2.1378507061025696 4.061194527424549e-05 4.271562407437732e-20 3.1080542916019027 4.396980278204105 0.21378507061025687</stand>
        <channel-parameters>0.2710539062347345 1.5971547763712652 0.18763121155721416 0.46830170139555133 0.047228808452193856 3.3470513517123073 0.9429149216974037</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.557590836556424" sigma-channel="2.401380848233536" sigma-noise="0.15308884479350324" total="7.931408791977921">
        <stand>1.039217386135257e-07 6.993665918315124e-06 0.885756659010747 1.6830872446947572e-05 8.640300202028822e-22 7.504982918875102 0.00036371786020464146 0.08857566590107464</stand>
        <channel-parameters>0.24164899454120994 0.6559449414007738 0.06870771344917065 0.32122415253035097 0.344704154017177 0.0002816195714901089 2.2474975498069485</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797913983721043" sigma-channel="4.6132151185486645" sigma-noise="0.14934059247053816" total="7.410793675794343">
        <stand>4.601928567232495e-08 1.6875103776263126e-05 2.137826725101534 4.06114221789583e-05 2.445813959097411e-20 3.1097415615406145 4.39651087153176 0.21378267251015334</stand>
        <channel-parameters>0.27285575721868227 1.69154546111081 0.20482548706757836 0.046173775802126796 0.4630782177338482 3.2633736203563433 2.727240931647309</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.687057473791967" sigma-channel="7.906293593499831" sigma-noise="0.15527535281058666" total="13.294614935000551">
        <stand>1.320828488610061e-07 4.073570343797159e-05 10.320847181581225 9.803405490183299e-05 5.457784196042394e-21 2.5745118389175112 0.0009039510816460691 1.0320847181581225</stand>
        <channel-parameters>0.24148000893621457 7.818393934223273 0.403499778789007 0.059119209402523874 0.055341599277259915 0.0006814446989497437 1.074482094695286</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515607619372" sigma-channel="7.675369051738762" sigma-noise="0.15443319089880647" total="13.906513649990957">
        <stand>8.264000572284894e-08 1.6875321135980726e-05 4.2754502089798425 4.061194527424548e-05 1.9290927001331693e-20 6.216645924362454 8.794715823797697 0.427545020897984</stand>
        <channel-parameters>0.2710539062347345 3.1945897616004277 0.18763121155721418 0.46830170139555144 0.04722880845219386 6.694677624979167 1.8859918073938928</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116542484217698" sigma-channel="4.713275681670285" sigma-noise="0.15308884479350324" total="15.835032697250211">
        <stand>1.0392173861352571e-07 6.993665918315124e-06 1.772119895572009 1.6830872446947575e-05 9.295326817498061e-21 15.01126387529325 0.0007277480558958674 0.1772119895572008</stand>
        <channel-parameters>0.24164899454121 1.3120101953527687 0.06870771344917066 0.321224152530351 0.3447041540171771 0.0005634809781923892 4.495383819518455</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.596596807952398" sigma-channel="9.172927270037416" sigma-noise="0.14934059247053816" total="14.78668167102299">
        <stand>4.6019285672324955e-08 1.6875103776263126e-05 4.275402110720376 4.06114221789583e-05 2.6869505466140573e-20 6.220016548700435 8.793781769963063 0.4275402110720375</stand>
        <channel-parameters>0.2728557572186822 3.383387042593671 0.20482548706757836 0.046173775802126796 0.4630782177338482 6.527311381643346 5.454953322510041</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.686954107702617" sigma-channel="7.905842519656933" sigma-noise="0.15527535281058666" total="13.29426359302943">
        <stand>1.320828488610061e-07 4.07357034379716e-05 10.3207778324599 9.803405490183295e-05 5.457784196042394e-21 2.574363543626771 0.0009035770675161939 1.03207778324599</stand>
        <channel-parameters>0.24148000893621457 7.817946294845917 0.403499778789007 0.059119209402523874 0.055341599277259915 0.0006811627479113405 1.074420203090138</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.595004028079853" sigma-channel="7.6749304601232105" sigma-noise="0.15443319089880647" total="13.905845015293615">
        <stand>8.264000572284894e-08 1.6875321135980726e-05 4.275617665552025 4.061194527424549e-05 3.582600728818743e-20 6.216287696923355 8.794212312204708 0.4275617665552022</stand>
        <channel-parameters>0.2710539062347345 3.194402955695163 0.18763121155721418 0.46830170139555144 0.04722880845219386 6.6942943439428 1.885883831394502</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115635278787954" sigma-channel="4.713006188150936" sigma-noise="0.15308884479350324" total="15.834086440501965">
        <stand>1.0392173861352571e-07 6.993665918315124e-06 1.771715540105429 1.6830872446947575e-05 1.2751446898309588e-20 15.01039851693122 0.0007275398322381444 0.1771715540105428</stand>
        <channel-parameters>0.24164899454121 1.311929986985288 0.06870771344917066 0.321224152530351 0.3447041540171771 0.0005633197547176083 4.4951246729154155</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.59608423967441" sigma-channel="9.172399921074195" sigma-noise="0.14934059247053816" total="14.785952543488925">
        <stand>4.6019285672324955e-08 1.6875103776263126e-05 4.275569658124179 4.06114221789583e-05 2.6869505466140573e-20 6.219660931620965 8.79327508536337 0.4275569658124177</stand>
        <channel-parameters>0.2728557572186822 3.3831896290123034 0.20482548706757836 0.046173775802126796 0.4630782177338482 6.526935287689573 5.454639016366425</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.811727991398968" sigma-channel="13.161637763709297" sigma-noise="0.15527535281058666" total="22.147471031652227">
        <stand>1.320828488610061e-07 4.07357034379716e-05 17.201388843912646 9.803405490183295e-05 6.995865352350615e-22 4.290803633098937 0.001506460464700157 1.7201388843912644</stand>
        <channel-parameters>0.24148000893621457 13.030507343913007 0.40349977878900695 0.05911920940252389 0.05534159927725993 0.0011356471812367722 1.7907828606237592</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.325688825830376" sigma-channel="12.769169401789469" sigma-noise="0.15443319089880647" total="23.163717003427422">
        <stand>8.264000572284894e-08 1.6875321135980723e-05 7.125806188927065 4.0611945274245504e-05 2.2965389287299634e-21 10.360957131457726 14.657691869131837 0.7125806188927064</stand>
        <channel-parameters>0.2710539062347346 5.324254000698961 0.18763121155721416 0.46830170139555144 0.04722880845219385 11.15766828128649 3.1432836869900243</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.193935064848258" sigma-channel="7.82303972634126" sigma-noise="0.15308884479350324" total="26.381011178613008">
        <stand>1.039217386135257e-07 6.993665918315128e-06 2.9533983215635415 1.6830872446947565e-05 3.4542347995254315e-21 25.01848467270141 0.0012128440186072046 0.2953398321563542</stand>
        <channel-parameters>0.24164899454121 2.186656922798789 0.06870771344917065 0.321224152530351 0.344704154017177 0.0009390812224957216 7.4922199836630785</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.327490496805513" sigma-channel="15.268663840647699" sigma-noise="0.14934059247053816" total="24.63140854671875">
        <stand>4.6019285672324955e-08 1.6875103776263123e-05 7.125726055450305 4.061142217895831e-05 2.2965389287299634e-21 10.366575708807567 14.656134055071877 0.7125726055450303</stand>
        <channel-parameters>0.2728557572186822 5.638912599795662 0.2048254870675783 0.04617377580212679 0.46307821773384816 10.878726938087654 9.09148410213553</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.81162464289715" sigma-channel="13.16118616316289" sigma-noise="0.15527535281058666" total="22.1471195435452">
        <stand>1.320828488610061e-07 4.07357034379716e-05 17.201319512822568 9.803405490183297e-05 1.2964287446181295e-21 4.2906553378081975 0.0015060864505702816 1.7201319512822564</stand>
        <channel-parameters>0.24148000893621457 13.030059704535647 0.40349977878900695 0.05911920940252389 0.05534159927725993 0.0011353652301983688 1.7907209690186117</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.32517723007575" sigma-channel="12.768730021312201" sigma-noise="0.15443319089880647" total="23.163047963112472">
        <stand>8.264000572284894e-08 1.687532113598072e-05 7.125973601959377 4.061194527424549e-05 1.1482694643649817e-21 10.360598904018627 14.657188357538839 0.7125973601959376</stand>
        <channel-parameters>0.2710539062347346 5.3240671947936935 0.18763121155721416 0.46830170139555144 0.04722880845219385 11.157285000250118 3.143175710990634</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.193027871865745" sigma-channel="7.822769119060147" sigma-noise="0.15308884479350324" total="26.3800645608976">
        <stand>1.039217386135257e-07 6.993665918315128e-06 2.952994071232188 1.6830872446947565e-05 7.078460296427406e-21 25.01761931433938 0.0012126357949494818 0.2952994071232187</stand>
        <channel-parameters>0.24164899454121 2.186576714431308 0.06870771344917065 0.321224152530351 0.344704154017177 0.0009389199990209409 7.491960837060039</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.32697791230532" sigma-channel="15.26813582257438" sigma-noise="0.14934059247053816" total="24.630679027015805">
        <stand>4.6019285672324955e-08 1.6875103776263123e-05 7.1258935592906205 4.0611422178958305e-05 8.037886250554873e-21 10.366220091728099 14.65562737047218 0.7125893559290619</stand>
        <channel-parameters>0.2728557572186822 5.638715186214296 0.2048254870675783 0.04617377580212679 0.46307821773384816 10.87835084413388 9.091169795991918</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.9326919481659863" sigma-channel="1.4669168355001108" sigma-noise="0.15527535281058666" total="2.431306974441884">
        <stand>8.500776712028551e-08 1.6877151350939154e-05 0.7125836905136177 4.0616349847594523e-05 1.073631949181258e-20 1.0364099053392462 1.4657078158828007 0.07125836905136178</stand>
        <channel-parameters>0.24148000893621457 0.5399476760759697 0.1671734194319742 0.04538646867703413 0.4206850271283224 1.1049257439061384 0.6116741284033054</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.781426263074508" sigma-channel="1.395446054938135" sigma-noise="0.15443319089880647" total="2.2681708122328876">
        <stand>2.186722049786647e-07 4.0738261755405716e-05 1.7202781609670872 9.804021171785987e-05 5.226294081247623e-22 0.42956835290666523 0.0001704987299968643 0.1720278160967087</stand>
        <channel-parameters>0.2710539062347346 1.2855142987444215 0.45295549330934115 0.06165450937946926 0.061604665395924144 0.00012978634621811834 0.09212681907003432</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.932736594165592" sigma-channel="1.422149764538855" sigma-noise="0.15308884479350324" total="2.4044577121681603">
        <stand>1.8534669464795186e-08 1.6868797032285496e-05 0.7122297430032063 4.0596244444608e-05 4.937558696769422e-21 1.0364403713422998 1.4659188852932619 0.07122297430032061</stand>
        <channel-parameters>0.24164899454121003 0.5275033621249271 0.16572374006188098 0.4186858485899272 0.04535182133020562 1.1350321045088958 0.4390205637195324</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.520067278242795" sigma-channel="1.6718324683945553" sigma-noise="0.14934059247053816" total="3.0278813553056754">
        <stand>9.672930758133197e-08 6.986177891242393e-06 0.29520565606103394 1.681285185088072e-05 7.516308114522728e-21 2.50254295265928 0.00011605948428835847 0.029520565606103392</stand>
        <channel-parameters>0.27285575721868227 0.2334825872369806 0.08479635493129657 0.35073978176864373 0.3553185742278774 8.614682653720681e-05 1.552288409623231</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.9321775411589897" sigma-channel="1.4664730163705555" sigma-noise="0.15527535281058666" total="2.430630287290234">
        <stand>8.500776712028551e-08 1.6877151350939154e-05 0.7127511956063624 4.0616349847594523e-05 1.073631949181258e-20 1.0360514432962693 1.4652006845349552 0.07127511956063624</stand>
        <channel-parameters>0.24148000893621457 0.5397639705823319 0.1671734194319742 0.04538646867703413 0.4206850271283224 1.1045434422797815 0.6114624906333506</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.7813233447327232" sigma-channel="1.3950332849617821" sigma-noise="0.15443319089880647" total="2.2678360467838554">
        <stand>2.186722049786647e-07 4.0738261755405716e-05 1.7202087337054193 9.804021171785983e-05 5.226294081247623e-22 0.4294223439798928 0.00017122350287759216 0.1720208733705419</stand>
        <channel-parameters>0.2710539062347346 1.2850684630419615 0.45295549330934115 0.06165450937946926 0.061604665395924144 0.00013033805486738147 0.0920955054746949</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.9322220201032474" sigma-channel="1.42172311439231" sigma-noise="0.15308884479350324" total="2.4037917429281292">
        <stand>1.8534669464795186e-08 1.6868797032285496e-05 0.7123972530604115 4.0596244444608e-05 4.937558696769422e-21 1.0360824002164193 1.4654112898334535 0.07123972530604111</stand>
        <channel-parameters>0.24164899454121003 0.5273252708528782 0.16572374006188098 0.4186858485899272 0.04535182133020562 1.13463908334738 0.43886854656903196</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.5191616517097657" sigma-channel="1.6713239474176311" sigma-noise="0.14934059247053816" total="3.026846837422762">
        <stand>9.672930758133197e-08 6.9861778912423925e-06 0.29480119366238583 1.681285185088072e-05 7.181541029349037e-21 2.501679154502345 0.00011755596205860546 0.029480119366238577</stand>
        <channel-parameters>0.27285575721868227 0.23340351283612162 0.08479635493129657 0.35073978176864373 0.3553185742278774 8.725760875100633e-05 1.5517526091584504</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.797561411400147" sigma-channel="4.15214835040013" sigma-noise="0.15527535281058666" total="7.13275295225322">
        <stand>8.500776712028551e-08 1.6877151350939158e-05 2.137918579354962 4.061634984759452e-05 2.669726504648583e-20 3.1088712539747605 4.396616316300557 0.21379185793549624</stand>
        <channel-parameters>0.24148000893621457 1.6196593227342715 0.16717341943197414 0.04538646867703414 0.4206850271283224 3.314394930092059 1.8348107474399613</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175858426925" sigma-channel="3.90283087691113" sigma-noise="0.15443319089880647" total="6.619377166321258">
        <stand>2.186722049786647e-07 4.0738261755405716e-05 5.160765054511647 9.804021171785987e-05 1.5678882243742868e-21 1.2885590497932233 0.0005122209628713208 0.5160765054511646</stand>
        <channel-parameters>0.2710539062347345 3.856097060530805 0.45295549330934115 0.06165450937946927 0.06160466539592412 0.00038991074730361817 0.27634914361476354</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.797695182353864" sigma-channel="4.011638488617145" sigma-noise="0.15308884479350324" total="7.051946467837363">
        <stand>1.8534669464795182e-08 1.68687970322855e-05 2.1368567417882693 4.0596244444608e-05 9.300982661356351e-21 3.1089631429010196 4.397249060419977 0.21368567417882697</stand>
        <channel-parameters>0.24164899454120994 1.5823319951027324 0.16572374006188104 0.4186858485899272 0.04535182133020565 3.4047032923651708 1.316909674008097</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.5592961951760556" sigma-channel="4.743714839777406" sigma-noise="0.14934059247053816" total="8.925698407412554">
        <stand>9.672930758133197e-08 6.9861778912423925e-06 0.8852124992133713 1.6812851850880725e-05 5.021506277605382e-22 7.506765059820903 0.00034967493063532234 0.0885212499213371</stand>
        <channel-parameters>0.27285575721868227 0.7003686873100828 0.08479635493129656 0.35073978176864373 0.35531857422787744 0.0002595512618254199 4.656329428404911</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.797047002363436" sigma-channel="4.151678002945123" sigma-noise="0.15527535281058666" total="7.132061036119906">
        <stand>8.500776712028551e-08 1.687715135093915e-05 2.138086079004977 4.061634984759451e-05 2.1185571617533912e-20 3.108512791931785 4.396109184952711 0.21380860790049772</stand>
        <channel-parameters>0.24148000893621457 1.6194756172406333 0.16717341943197414 0.04538646867703414 0.4206850271283224 3.314012628465701 1.8345991096700072</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.344072942285185" sigma-channel="3.902388163099292" sigma-noise="0.15443319089880647" total="6.619033056150519">
        <stand>2.186722049786647e-07 4.0738261755405716e-05 5.160695629505873 9.804021171785984e-05 1.1879584901016693e-21 1.2884130408664511 0.0005129457357520486 0.5160695629505871</stand>
        <channel-parameters>0.2710539062347345 3.8556512248283443 0.45295549330934115 0.06165450937946927 0.06160466539592412 0.00039046245595288125 0.2763178300194243</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.7971806062627955" sigma-channel="4.011184780960957" sigma-noise="0.15308884479350324" total="7.0512653136187184">
        <stand>1.8534669464795182e-08 1.68687970322855e-05 2.1370242464025835 4.0596244444608e-05 3.1347756377164e-20 3.1086051717751384 4.396741464960167 0.21370242464025832</stand>
        <channel-parameters>0.24164899454120994 1.5821539038306833 0.16572374006188104 0.4186858485899272 0.04535182133020565 3.404310271203656 1.3167576568575965</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.55839057019567" sigma-channel="4.743177235316496" sigma-noise="0.14934059247053816" total="8.92464570220056">
        <stand>9.672930758133197e-08 6.986177891242389e-06 0.8848080499568879 1.681285185088073e-05 2.1544623088047112e-20 7.505901261663971 0.0003511714084055694 0.08848080499568875</stand>
        <channel-parameters>0.27285575721868227 0.7002896129092236 0.08479635493129656 0.35073978176864373 0.35531857422787744 0.0002606620440392195 4.655793627940131</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865616620924" sigma-channel="8.256000952725376" sigma-noise="0.15527535281058666" total="14.234696021836607">
        <stand>8.500776712028551e-08 1.6877151350939154e-05 4.275920917719799 4.061634984759451e-05 2.583606294821209e-20 6.217563276928035 8.792979066927193 0.42759209177198</stand>
        <channel-parameters>0.24148000893621457 3.239226792721724 0.16717341943197417 0.04538646867703414 0.4206850271283225 6.628598709370938 3.669515675994945</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.688300252940913" sigma-channel="7.7502383092398315" sigma-noise="0.15443319089880647" total="13.203401295025333">
        <stand>2.186722049786647e-07 4.0738261755405716e-05 10.321495392713475 9.804021171785984e-05 3.799297342726176e-22 2.5770450951230606 0.0010248043121830056 1.0321495392713471</stand>
        <channel-parameters>0.2710539062347345 7.711971203210379 0.45295549330934115 0.06165450937946926 0.06160466539592411 0.0007800973489318678 0.5526826304318574</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.595133075001513" sigma-channel="7.973687579397421" sigma-noise="0.15308884479350324" total="14.073032396581446">
        <stand>1.853466946479519e-08 1.68687970322855e-05 4.273797245068836 4.0596244444608e-05 1.8601965322712703e-20 6.217747300239098 8.794244323110048 0.42737972450688355</stand>
        <channel-parameters>0.24164899454121 3.1645749445694413 0.16572374006188104 0.4186858485899272 0.045351821330205634 6.809210074149584 2.6337433394409433</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139572943797" sigma-channel="9.434696094718966" sigma-noise="0.14934059247053816" total="17.821165426516696">
        <stand>9.672930758133197e-08 6.986177891242391e-06 1.7702227516204678 1.6812851850880725e-05 1.0019085602382749e-20 15.01309822056334 0.0007000981001557684 0.17702227516204672</stand>
        <channel-parameters>0.2728557572186822 1.4006978374197354 0.08479635493129659 0.35073978176864373 0.3553185742278773 0.0005196579147577396 9.312390956577433</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.594351200741619" sigma-channel="8.255527867085068" sigma-noise="0.15527535281058666" total="14.23400261927569">
        <stand>8.500776712028551e-08 1.687715135093915e-05 4.27608839900008 4.061634984759451e-05 3.685944980611592e-20 6.217204814885058 8.792471935579346 0.427608839900008</stand>
        <channel-parameters>0.24148000893621457 3.239043087228086 0.16717341943197417 0.04538646867703414 0.4206850271283225 6.628216407744583 3.6693040382249906</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.688197344225252" sigma-channel="7.7497924419600945" sigma-noise="0.15443319089880647" total="13.203056273947208">
        <stand>2.186722049786647e-07 4.0738261755405716e-05 10.32142597532156 9.804021171785987e-05 2.3759169802033387e-21 2.5768990861962884 0.0010255290850637333 1.032142597532156</stand>
        <channel-parameters>0.2710539062347345 7.711525367507918 0.45295549330934115 0.06165450937946926 0.06160466539592411 0.0007806490575811308 0.5526513168365182</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.59461849207121" sigma-channel="7.973231062822237" sigma-noise="0.15308884479350324" total="14.072349759447897">
        <stand>1.853466946479519e-08 1.68687970322855e-05 4.27396473131287 4.0596244444608e-05 2.4113658751664618e-20 6.217389329113217 8.79373672765024 0.42739647313128704</stand>
        <channel-parameters>0.24164899454121 3.164396853297391 0.16572374006188104 0.4186858485899272 0.045351821330205634 6.80881705298807 2.6335913222904432</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117233953208538" sigma-channel="9.434155500557845" sigma-noise="0.14934059247053816" total="17.820110970959366">
        <stand>9.672930758133197e-08 6.986177891242391e-06 1.769818346720051 1.6812851850880725e-05 1.0043012555210764e-21 15.012234422406408 0.0007015945779260154 0.17698183467200504</stand>
        <channel-parameters>0.2728557572186822 1.4006187630188773 0.08479635493129659 0.35073978176864373 0.3553185742278773 0.0005207686969715392 9.311855156112653</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.32460456204482" sigma-channel="13.742695068139763" sigma-noise="0.15527535281058666" total="23.713416448299196">
        <stand>8.500776712028551e-08 1.687715135093915e-05 7.1265907117329075 4.061634984759452e-05 5.7413473218249085e-22 10.362485974199066 14.654796067762705 0.7126590711732906</stand>
        <channel-parameters>0.24148000893621457 5.398650086038326 0.16717341943197417 0.045386468677034136 0.4206850271283225 11.047537081742782 6.115788914068259</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.813799442437364" sigma-channel="12.89720264963259" sigma-noise="0.15443319089880647" total="21.99302472084099">
        <stand>2.186722049786647e-07 4.0738261755405716e-05 17.20246917303399 9.804021171785984e-05 1.0393576755696216e-22 4.295026488896174 0.0017082487779319186 1.720246917303398</stand>
        <channel-parameters>0.2710539062347346 12.853136726783148 0.45295549330934115 0.06165450937946926 0.06160466539592412 0.0013003461511028676 0.9211272795213159</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.32505027032555" sigma-channel="13.271709794362057" sigma-noise="0.15308884479350324" total="23.44396052314488">
        <stand>1.8534669464795186e-08 1.68687970322855e-05 7.1230512589698645 4.0596244444608004e-05 2.2965389287299634e-21 10.362792843356539 14.656904673363481 0.7123051258969865</stand>
        <channel-parameters>0.24164899454121 5.274232210525051 0.16572374006188104 0.4186858485899272 0.04535182133020564 11.348552449862138 4.389521560018072</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.196597407961324" sigma-channel="15.705595927524522" sigma-noise="0.14934059247053816" total="29.691018288198162">
        <stand>9.672930758133197e-08 6.986177891242393e-06 2.9502363984932676 1.6812851850880712e-05 9.711721676423333e-21 25.02154243488659 0.0011673289928496961 0.29502363984932656</stand>
        <channel-parameters>0.2728557572186822 2.3344700375659415 0.08479635493129659 0.35073978176864373 0.3553185742278774 0.000866466785334166 15.520472994140789</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.324090129945326" sigma-channel="13.742221392139117" sigma-noise="0.15527535281058666" total="23.71272271536963">
        <stand>8.500776712028551e-08 1.6877151350939154e-05 7.126758149466894 4.061634984759452e-05 1.1482694643649817e-21 10.362127512156091 14.65428893641486 0.7126758149466893</stand>
        <channel-parameters>0.24148000893621457 5.39846638054469 0.16717341943197417 0.045386468677034136 0.4206850271283225 11.047154780116424 6.115577276298303</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.813696551325613" sigma-channel="12.896756100848707" sigma-noise="0.15443319089880647" total="21.99267951746534">
        <stand>2.186722049786647e-07 4.0738261755405716e-05 17.202399773691077 9.804021171785984e-05 7.348391927408956e-22 4.294880479969404 0.0017089735508126465 1.7202399773691077</stand>
        <channel-parameters>0.2710539062347346 12.852690891080686 0.45295549330934115 0.06165450937946926 0.06160466539592412 0.0013008978597521307 0.9210959659259761</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.324535671183003" sigma-channel="13.271252671769915" sigma-noise="0.15308884479350324" total="23.443277556245942">
        <stand>1.8534669464795186e-08 1.68687970322855e-05 7.123218701666313 4.0596244444608004e-05 4.0189431252774365e-21 10.362434872230656 14.656397077903673 0.7123218701666313</stand>
        <channel-parameters>0.24164899454121 5.274054119253003 0.16572374006188104 0.4186858485899272 0.04535182133020564 11.348159428700619 4.389369542867571</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.195691800660175" sigma-channel="15.705054689080495" sigma-noise="0.14934059247053816" total="29.68996346770105">
        <stand>9.672930758133197e-08 6.9861778912423925e-06 2.9498320987409303 1.681285185088072e-05 2.4632706826193856e-21 25.02067863672966 0.0011688254706199433 0.29498320987409293</stand>
        <channel-parameters>0.2728557572186822 2.3343909631650828 0.08479635493129659 0.35073978176864373 0.3553185742278774 0.0008675775675479656 15.519937193676014</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.307171614282371" sigma-channel="1.4998078395622025" sigma-noise="0.15527535281058666" total="2.756188463903188">
        <stand>4.7075081740720564e-08 2.385855208703244e-05 1.0075866072550381 5.741770505423845e-05 1.1281747487385945e-20 1.4659182280117482 1.4658586302356293 0.10075866072550377</stand>
        <channel-parameters>0.24148000893621457 0.7633061867882026 0.2363263593570327 0.10450567807955799 0.36534342785106244 1.1050394355022297 0.432567991118613</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.307224923449482" sigma-channel="1.477531095081948" sigma-noise="0.15443319089880647" total="2.744127292013203">
        <stand>1.3603219925581585e-07 2.3862940619425004e-05 1.00753584043841 5.7428266443614364e-05 2.009471562638718e-22 1.4657297056099594 1.466166265860026 0.100753584043841</stand>
        <channel-parameters>0.2710539062347346 0.7530065993027504 0.265324281752127 0.40664719201608224 0.108833473848118 1.116069090941233 0.22225013882869385</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.3070381910178357" sigma-channel="1.4888325963655877" sigma-noise="0.15308884479350324" total="2.7499970744013083">
        <stand>8.538706914873046e-08 2.3862462950600628e-05 1.0075148553315734 5.742711689155556e-05 1.820007101018496e-20 1.4655763751845472 1.4660402633957685 0.10075148553315733</stand>
        <channel-parameters>0.24164899454121003 0.7462031822099198 0.2344314535110517 0.09746169605957629 0.3900559753473829 1.135126085181709 0.31031805061814316</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.30741216121107" sigma-channel="1.6002807123102767" sigma-noise="0.14934059247053816" total="2.8120013962401367">
        <stand>1.427485932536569e-07 2.386128166750552e-05 1.0077027117114423 5.742427402983904e-05 1.2688377581233049e-20 1.4661173767031508 1.4659574730613383 0.1007702711711442</stand>
        <channel-parameters>0.27285575721868227 0.7974615316899459 0.28962184199887503 0.3969135575707704 0.10775964350597105 1.0881280829145008 0.6429985616450508</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.3064222362283413" sigma-channel="1.4993467304816175" sigma-noise="0.15527535281058666" total="2.7553102520705197">
        <stand>4.7075081740720564e-08 2.385855208703244e-05 1.0073496848468808 5.7417705054238445e-05 1.863067205932183e-20 1.4654107571931196 1.4653511248736544 0.10073496848468803</stand>
        <channel-parameters>0.24148000893621457 0.7630388713983609 0.2363263593570327 0.10450567807955799 0.36534342785106244 1.1046568519248343 0.432418244953806</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.3066887740116266" sigma-channel="1.4770966670015175" sigma-noise="0.15443319089880647" total="2.7434425954026156">
        <stand>1.3603219925581585e-07 2.3862940619425004e-05 1.0077727325246215 5.742826644361436e-05 7.549871728199755e-21 1.4652241204908083 1.465663479039916 0.10077727325246216</stand>
        <channel-parameters>0.2710539062347346 0.7527440429343676 0.265324281752127 0.40664719201608224 0.108833473848118 1.1156863616135135 0.22217347642464277</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.3064986246722463" sigma-channel="1.4883830149532553" sigma-noise="0.15308884479350324" total="2.749301020117025">
        <stand>8.538706914873046e-08 2.3862462950600628e-05 1.0077517226024122 5.742711689155556e-05 1.0851146438249078e-20 1.4650704220361095 1.4655324597123025 0.1007751722602412</stand>
        <channel-parameters>0.24164899454121003 0.7459488144908955 0.2344314535110517 0.09746169605957629 0.3900559753473829 1.1347329027967188 0.3102109211656043</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.3066657893598306" sigma-channel="1.5998001184622168" sigma-noise="0.14934059247053816" total="2.8111154539424708">
        <stand>1.427485932536569e-07 2.3861281667505523e-05 1.0074657569143195 5.7424274029839027e-05 5.339453009297165e-21 1.465612341867194 1.4654522849394138 0.10074657569143192</stand>
        <channel-parameters>0.27285575721868227 0.7971873469841522 0.28962184199887503 0.3969135575707704 0.10775964350597105 1.0877530997429405 0.642777067323886</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.920765459384868" sigma-channel="4.26288431802307" sigma-noise="0.15527535281058666" total="8.129777837545877">
        <stand>4.707508174072055e-08 2.3858552087032443e-05 3.0225228955078056 5.741770505423846e-05 3.3845242462157836e-20 4.397247213216618 4.397068385344913 0.3022522895507805</stand>
        <channel-parameters>0.24148000893621457 2.289651244974766 0.23632635935703272 0.10450567807955803 0.36534342785106244 3.3147357229292935 1.297554227191032</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.921138580259281" sigma-channel="4.132244088023054" sigma-noise="0.15443319089880647" total="8.062347676738217">
        <stand>1.3603219925581585e-07 2.3862940619425e-05 3.0228444172500994 5.742826644361437e-05 3.367300204250309e-20 4.3966835317107265 4.397996010759968 0.30228444172500984</stand>
        <channel-parameters>0.2710539062347345 2.2587572415398673 0.2653242817521269 0.4066471920160822 0.108833473848118 3.3478245434959786 0.6666737540820304</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574965799623" sigma-channel="4.212556020229926" sigma-noise="0.15308884479350324" total="8.103297000309691">
        <stand>8.538706914873048e-08 2.3862462950600628e-05 3.0227814371138133 5.742711689155557e-05 1.0506665598939583e-20 4.396223172405205 4.397612986503839 0.3022781437113813</stand>
        <channel-parameters>0.24164899454120994 2.238355178910734 0.23443145351105166 0.0974616960595763 0.3900559753473829 3.4049850731601365 0.9308470224018904</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.92149010641687" sigma-channel="4.519247964877827" sigma-noise="0.14934059247053816" total="8.267583085390703">
        <stand>1.4274859325365694e-07 2.386128166750552e-05 3.022871176487528 5.742427402983905e-05 2.704174588579532e-20 4.397847095273496 4.39736723106209 0.30228711764875266</stand>
        <channel-parameters>0.27285575721868227 2.392110410364044 0.289621841998875 0.3969135575707705 0.10775964350597105 3.264009265571942 1.9287741906139875</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016084726204" sigma-channel="4.262397669930392" sigma-noise="0.15527535281058666" total="8.128884729450151">
        <stand>4.707508174072055e-08 2.3858552087032433e-05 3.0222859807979496 5.741770505423846e-05 1.1798468746350187e-20 4.396739742397988 4.396560879982937 0.3022285980797949</stand>
        <channel-parameters>0.24148000893621457 2.2893839295849245 0.23632635935703272 0.10450567807955803 0.36534342785106244 3.3143531393518986 1.297404481026225</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.920602427422417" sigma-channel="4.131778126085703" sigma-noise="0.15443319089880647" total="8.061648593935148">
        <stand>1.3603219925581585e-07 2.3862940619425004e-05 3.023081301638995 5.742826644361436e-05 1.162622832669544e-20 4.396177946591574 4.397493223939858 0.30230813016389946</stand>
        <channel-parameters>0.2710539062347345 2.258494685171486 0.2653242817521269 0.4066471920160822 0.108833473848118 3.3474418141682603 0.6665970916779794</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.920035396055132" sigma-channel="4.212079382107766" sigma-noise="0.15308884479350324" total="8.102588401136606">
        <stand>8.538706914873048e-08 2.3862462950600628e-05 3.023018296688144 5.742711689155556e-05 2.153005245684341e-20 4.395717219256765 4.397105182820373 0.30230182966881425</stand>
        <channel-parameters>0.24164899454120994 2.2381008111917104 0.23443145351105166 0.0974616960595763 0.3900559753473829 3.404591890775147 0.9307398929493516</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920743737961503" sigma-channel="4.51873747307483" sigma-noise="0.14934059247053816" total="8.266679191166396">
        <stand>1.4274859325365694e-07 2.3861281667505523e-05 3.0226342293897583 5.742427402983905e-05 2.704174588579532e-20 4.3973420604375395 4.396862042940166 0.30226342293897573</stand>
        <channel-parameters>0.27285575721868227 2.39183622565825 0.289621841998875 0.3969135575707705 0.10775964350597105 3.2636342824003823 1.9285526962928226</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.84115622501417" sigma-channel="8.479911664833397" sigma-noise="0.15527535281058666" total="16.233010131328584">
        <stand>4.707508174072056e-08 2.3858552087032443e-05 6.04492732066943 5.741770505423845e-05 2.3596937492700374e-20 8.794240691023917 8.793883018008838 0.6044927320669431</stand>
        <channel-parameters>0.24148000893621457 4.579168832254611 0.2363263593570327 0.104505678079558 0.3653434278510624 6.62928015406989 2.5950335812996603</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.842009081889957" sigma-channel="8.20577189246102" sigma-noise="0.15443319089880647" total="16.092226613637983">
        <stand>1.3603219925581585e-07 2.3862940619425004e-05 6.045807289684236 5.742826644361436e-05 1.2229069795487056e-20 8.793114270861876 8.795740628109879 0.6045807289684235</stand>
        <channel-parameters>0.2710539062347345 4.517383204895544 0.26532428175212697 0.4066471920160822 0.10883347384811799 6.695457722328099 1.3333091769620353</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.840880144468407" sigma-channel="8.375769388637753" sigma-noise="0.15308884479350324" total="16.178594259687127">
        <stand>8.538706914873046e-08 2.3862462950600628e-05 6.04568131700302 5.742711689155556e-05 4.306010491368682e-20 8.792193368236191 8.794972071165947 0.604568131700302</stand>
        <channel-parameters>0.24164899454121 4.4765831739619575 0.23443145351105166 0.0974616960595763 0.3900559753473829 6.809773555127778 1.8616404800775113</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607022187114" sigma-channel="8.983726614852221" sigma-noise="0.14934059247053816" total="16.502951726090323">
        <stand>1.4274859325365692e-07 2.386128166750552e-05 6.045623866433142 5.742427402983904e-05 9.98994433997534e-21 8.795441673129012 8.794481868063217 0.604562386643314</stand>
        <channel-parameters>0.2728557572186822 4.78408372837519 0.289621841998875 0.39691355757077057 0.10775964350597099 6.527831039558103 3.8574376340673924</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840406861816522" sigma-channel="8.479422398898382" sigma-noise="0.15527535281058666" total="16.23211559701162">
        <stand>4.707508174072056e-08 2.3858552087032443e-05 6.044690431942079 5.741770505423845e-05 1.5501637768927253e-21 8.79373322020529 8.793375512646865 0.6044690431942078</stand>
        <channel-parameters>0.24148000893621457 4.57890151686477 0.2363263593570327 0.104505678079558 0.3653434278510624 6.628897570492495 2.5948838351348535</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.841472917591881" sigma-channel="8.205302609380162" sigma-noise="0.15443319089880647" total="16.091526125584906">
        <stand>1.3603219925581585e-07 2.3862940619425004e-05 6.046044148093952 5.7428266443614364e-05 1.2229069795487056e-20 8.792608685742724 8.795237841289769 0.6046044148093953</stand>
        <channel-parameters>0.2710539062347345 4.517120648527164 0.26532428175212697 0.4066471920160822 0.10883347384811799 6.695074993000379 1.3332325145579842</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840340563263203" sigma-channel="8.375289955986307" sigma-noise="0.15308884479350324" total="16.17788443982569">
        <stand>8.538706914873046e-08 2.3862462950600628e-05 6.045918150600892 5.742711689155557e-05 3.203671805578299e-20 8.791687415087752 8.79446426748248 0.6045918150600891</stand>
        <channel-parameters>0.24164899454121 4.4763288062429325 0.23443145351105166 0.0974616960595763 0.3900559753473829 6.8093803727427895 1.8615333506249725</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841860665194442" sigma-channel="8.983213025162032" sigma-noise="0.14934059247053816" total="16.502046101700763">
        <stand>1.4274859325365692e-07 2.386128166750552e-05 6.045386945321427 5.7424274029839027e-05 3.203671805578299e-20 8.794936638293056 8.793976679941293 0.6045386945321427</stand>
        <channel-parameters>0.2728557572186822 4.783809543669397 0.289621841998875 0.39691355757077057 0.10775964350597099 6.527456056386543 3.857216139746228</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.068343906792567" sigma-channel="14.116751660520839" sigma-noise="0.15527535281058666" total="27.045429900115508">
        <stand>4.707508174072056e-08 2.3858552087032443e-05 10.074799874076913 5.7417705054238445e-05 4.306010491368681e-21 14.656898661433653 14.656302528227405 1.007479987407691</stand>
        <channel-parameters>0.24148000893621457 7.631858948627739 0.23632635935703272 0.10450567807955802 0.3653434278510624 11.04867272892402 4.325006053444499</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.069836425811523" sigma-channel="13.655245711448782" sigma-noise="0.15443319089880647" total="26.808710110040575">
        <stand>1.3603219925581585e-07 2.3862940619425004e-05 10.076424466402715 5.7428266443614364e-05 8.037886250554873e-21 14.655021923063414 14.659400117909769 1.0076424466402714</stand>
        <channel-parameters>0.2710539062347346 7.528884489369782 0.2653242817521269 0.4066471920160822 0.108833473848118 11.158968627437593 2.2221564074687086</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.067953724455496" sigma-channel="13.941934142558656" sigma-noise="0.15308884479350324" total="26.9542473993147">
        <stand>8.538706914873046e-08 2.3862462950600628e-05 10.07621450366018 5.742711689155557e-05 4.0189431252774365e-21 14.653486962677505 14.65811751738209 1.0076214503660181</stand>
        <channel-parameters>0.24164899454121 7.46088716736359 0.23443145351105166 0.09746169605957629 0.39005597534738295 11.349491531084633 3.102698423645007</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.070762904150026" sigma-channel="14.953252045435521" sigma-noise="0.14934059247053816" total="27.493311010614672">
        <stand>1.427485932536569e-07 2.3861281667505526e-05 10.075960772884098 5.742427402983902e-05 1.1482694643649817e-21 14.658901110269701 14.657301384064723 1.0075960772884098</stand>
        <channel-parameters>0.2728557572186822 7.9733814857233885 0.28962184199887503 0.39691355757077046 0.10775964350597102 10.879593404872987 6.428988892005266</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.06759457076385" sigma-channel="14.116261830624795" sigma-noise="0.15527535281058666" total="27.04453508173285">
        <stand>4.707508174072056e-08 2.3858552087032443e-05 10.074563046942274 5.741770505423843e-05 5.167212589642418e-21 14.656391190615025 14.65579502286543 1.007456304694227</stand>
        <channel-parameters>0.24148000893621457 7.631591633237897 0.23632635935703272 0.10450567807955802 0.3653434278510624 11.048290145346622 4.324856307279691</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.06930023434478" sigma-channel="13.654775710621163" sigma-noise="0.15443319089880647" total="26.80800929983726">
        <stand>1.3603219925581585e-07 2.3862940619425e-05 10.076661263227601 5.7428266443614364e-05 2.583606294821209e-21 14.65451633794426 14.658897331089655 1.00766612632276</stand>
        <channel-parameters>0.2710539062347346 7.528621933001397 0.2653242817521269 0.4066471920160822 0.108833473848118 11.158585898109875 2.2220797450646574</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067414116082823" sigma-channel="13.941454107353696" sigma-noise="0.15308884479350324" total="26.953537297073023">
        <stand>8.538706914873046e-08 2.3862462950600628e-05 10.076451275679675 5.7427116891555576e-05 5.7413473218249085e-22 14.652981009529066 14.657609713698623 1.0076451275679674</stand>
        <channel-parameters>0.24164899454121 7.4606327996445625 0.23443145351105166 0.09746169605957629 0.39005597534738295 11.349098348699645 3.1025912941924676</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.07001657433028" sigma-channel="14.952737787532959" sigma-noise="0.14934059247053816" total="27.492405036576">
        <stand>1.427485932536569e-07 2.3861281667505526e-05 10.075723913373519 5.742427402983902e-05 2.870673660912454e-21 14.658396075433744 14.656796195942798 1.007572391337352</stand>
        <channel-parameters>0.2728557572186822 7.973107301017593 0.28962184199887503 0.39691355757077046 0.10775964350597102 10.87921842170143 6.428767397684101</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801712934924213" sigma-channel="1.3590923634324938" sigma-noise="0.15527535281058666" total="2.745260984659994">
        <stand>1.2556212865291093e-08 5.702292340926163e-06 0.24095382695238352 1.3723068297270909e-05 1.863067205932183e-20 2.0430569504372933 1.1968685597107915 0.024095382695238345</stand>
        <channel-parameters>0.24148000893621457 0.1824345246471851 0.05648297449085428 0.07946396013272204 0.45269692176043375 0.9022609208778752 0.8526564267976697</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836469774984173" sigma-channel="1.497104370697775" sigma-noise="0.15443319089880647" total="2.411077983610752">
        <stand>1.3371789432497895e-07 3.326037992927283e-05 1.404449066890616 8.004403107969303e-05 3.875409442231813e-21 0.3504686798990201 1.1971197431462828 0.14044490668906157</stand>
        <channel-parameters>0.2710539062347346 1.0495468392257898 0.36981135545187527 0.16014399998181006 0.26043798116787964 0.9112665968326321 0.07524238871388388</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835023756707308" sigma-channel="1.4815042740299562" sigma-noise="0.15308884479350324" total="2.4012230857474535">
        <stand>6.409817884250056e-08 3.325854678560322e-05 1.4043708408720628 8.003961945814279e-05 1.0851146438249078e-20 0.35035951407256855 1.197016862565028 0.14043708408720626</stand>
        <channel-parameters>0.24164899454121003 1.0400287350625537 0.3267411868068727 0.23324024441755478 0.15360378118149612 0.9268265674727402 0.10506419519491765</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.3804364591299114" sigma-channel="1.6612652910161243" sigma-noise="0.14934059247053816" total="2.906644580207441">
        <stand>1.6687495305131077e-07 5.702637465886286e-06 0.24096924850842752 1.3723898870857049e-05 2.0094715626387183e-21 2.0433167530603646 1.196949264540032 0.02409692485084274</stand>
        <channel-parameters>0.27285575721868227 0.1905859652456915 0.0692170852402684 0.49181210050274243 0.08195729674620784 0.8884528593111312 1.2673963326208288</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.3793223757939495" sigma-channel="1.3586909716875022" sigma-noise="0.15527535281058666" total="2.7443262487702413">
        <stand>1.2556212865291093e-08 5.702292340926163e-06 0.24062362707922358 1.3723068297270907e-05 3.932822915450062e-21 2.0423500257659275 1.1964541833179363 0.024062362707922353</stand>
        <channel-parameters>0.24148000893621457 0.18236823887165987 0.05648297449085428 0.07946396013272204 0.45269692176043375 0.9019485426950128 0.8523613454819527</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.8834061245864462" sigma-channel="1.4966570173496845" sigma-noise="0.15443319089880647" total="2.410612052604686">
        <stand>1.3371789432497895e-07 3.326037992927283e-05 1.404505709777712 8.004403107969301e-05 2.009471562638718e-22 0.35034699237943645 1.1967092194267268 0.1404505709777712</stand>
        <channel-parameters>0.2710539062347346 1.0491818647624065 0.36981135545187527 0.16014399998181006 0.26043798116787964 0.9109540996451282 0.07521681397287885</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.8832591978865674" sigma-channel="1.4810511587847344" sigma-noise="0.15308884479350324" total="2.4007527852242867">
        <stand>6.409817884250056e-08 3.325854678560321e-05 1.4044274662354157 8.003961945814279e-05 1.820007101018496e-20 0.35023934521413447 1.1966022425936957 0.14044274662354153</stand>
        <channel-parameters>0.24164899454121003 1.039673058345833 0.3267411868068727 0.23324024441755478 0.15360378118149612 0.9265055353997148 0.10502755178123185</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.3795894914182347" sigma-channel="1.6607603776307127" sigma-noise="0.14934059247053816" total="2.905662367195413">
        <stand>1.6687495305131077e-07 5.702637465886287e-06 0.240639006544254 1.3723898870857044e-05 2.0094715626387183e-21 2.0426109953616853 1.1965367801657552 0.024063900654425388</stand>
        <channel-parameters>0.27285575721868227 0.19052115914001774 0.0692170852402684 0.49181210050274243 0.08195729674620784 0.8881466868336468 1.2669588677881627</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.13966495357535" sigma-channel="3.799855240025408" sigma-noise="0.15527535281058666" total="8.089364989271477">
        <stand>1.2556212865291091e-08 5.702292340926162e-06 0.7225312756194114 1.3723068297270917e-05 2.282185560425401e-20 6.128463926640515 3.5901913027395187 0.07225312756194115</stand>
        <channel-parameters>0.24148000893621457 0.54723728816603 0.05648297449085428 0.07946396013272206 0.45269692176043375 2.7064703844507627 2.5576741990772915</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650700052205243" sigma-channel="4.211678713829048" sigma-noise="0.15443319089880647" total="7.04929062239345">
        <stand>1.3371789432497895e-07 3.326037992927283e-05 4.213403844479191 8.004403107969301e-05 1.989376847012331e-20 1.0512843521774766 3.590948705719292 0.421340384447919</stand>
        <channel-parameters>0.2710539062347345 3.1482755432139857 0.36981135545187527 0.16014399998181003 0.26043798116787975 2.7334872933103918 0.22570159140064644</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.65026392151454" sigma-channel="4.21953471882657" sigma-noise="0.15308884479350324" total="7.053608425518949">
        <stand>6.409817884250055e-08 3.325854678560321e-05 4.213169148899502 8.003961945814279e-05 1.3262512313415538e-20 1.050958373359272 3.5906359677237516 0.4213169148899501</stand>
        <channel-parameters>0.24164899454120994 3.11973052847094 0.32674118680687264 0.23324024441755478 0.1536037811814961 2.780158670345195 0.3151559421710671</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.140462400458417" sigma-channel="4.712800594262461" sigma-noise="0.14934059247053816" total="8.556809881386897">
        <stand>1.6687495305131075e-07 5.702637465886285e-06 0.722577498195846 1.3723898870857059e-05 1.6018359027891494e-20 6.1292445014824155 3.590435309245817 0.07225774981958462</stand>
        <channel-parameters>0.27285575721868227 0.5716930896314008 0.0692170852402684 0.4918121005027423 0.08195729674620782 2.6650524054559077 3.80175153302982</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.138816036972306" sigma-channel="3.799424582454872" sigma-noise="0.15527535281058666" total="8.088413441626598">
        <stand>1.2556212865291091e-08 5.70229234092616e-06 0.7222010864754099 1.3723068297270914e-05 1.1798468746350187e-20 6.127757001969148 3.589776926346663 0.072220108647541</stand>
        <channel-parameters>0.24148000893621457 0.5471710023905049 0.05648297449085428 0.07946396013272206 0.45269692176043375 2.706158006267901 2.557379117761575</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650459197905963" sigma-channel="4.211201702718564" sigma-noise="0.15443319089880647" total="7.048812562313672">
        <stand>1.3371789432497895e-07 3.326037992927285e-05 4.213460485525794 8.004403107969301e-05 1.989376847012331e-20 1.0511626646578933 3.590538181999736 0.4213460485525793</stand>
        <channel-parameters>0.2710539062347345 3.147910568750603 0.36981135545187527 0.16014399998181003 0.26043798116787975 2.733174796122888 0.22567601665964157</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.6500207423434405" sigma-channel="4.219057490280092" sigma-noise="0.15308884479350324" total="7.053128149239874">
        <stand>6.409817884250055e-08 3.325854678560321e-05 4.213225772422932 8.003961945814279e-05 2.704174588579532e-20 1.050838204500838 3.5902213477524194 0.42132257724229316</stand>
        <channel-parameters>0.24164899454120994 3.1193748517542192 0.32674118680687264 0.23324024441755478 0.1536037811814961 2.77983763827217 0.31511929875738137</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.139615433842259" sigma-channel="4.7122666982674355" sigma-noise="0.14934059247053816" total="8.55580905533301">
        <stand>1.6687495305131075e-07 5.702637465886285e-06 0.7222472669621983 1.3723898870857059e-05 2.704174588579532e-20 6.128538743783736 3.5900228248715425 0.07222472669621985</stand>
        <channel-parameters>0.27285575721868227 0.5716282835257273 0.0692170852402684 0.4918121005027423 0.08195729674620782 2.664746232978425 3.8013140681971542</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905445375951" sigma-channel="7.54546689849338" sigma-noise="0.15527535281058666" total="16.150706543970042">
        <stand>1.2556212865291091e-08 5.702292340926163e-06 1.4448974385608526 1.3723068297270915e-05 1.5501637768927253e-21 12.256574390945346 7.180175417282611 0.1444897438560853</stand>
        <channel-parameters>0.24148000893621457 1.0944414334442978 0.056482974490854286 0.07946396013272206 0.45269692176043375 5.412784579810095 5.115200857496725</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279674336593" sigma-channel="8.368860033988618" sigma-noise="0.15443319089880647" total="14.063448729117498">
        <stand>1.3371789432497893e-07 3.326037992927283e-05 8.426836012587604 8.004403107969301e-05 1.498491650996301e-20 2.102507860595162 7.181692149578806 0.8426836012587601</stand>
        <channel-parameters>0.2710539062347345 6.29636859919628 0.3698113554518753 0.16014399998181 0.2604379811678797 5.466818338027032 0.4513903954307904</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300406250455742" sigma-channel="8.395499874603683" sigma-noise="0.15308884479350324" total="14.078602052910291">
        <stand>6.409817884250055e-08 3.325854678560321e-05 8.42636661266568 8.003961945814278e-05 1.825748448340321e-20 2.1018566622893267 7.181064625461837 0.8426366612665678</stand>
        <channel-parameters>0.24164899454121 6.23928321858352 0.3267411868068726 0.23324024441755478 0.15360378118149606 5.560156824653877 0.6302935626352912</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.280501314132351" sigma-channel="9.373015166581789" sigma-noise="0.14934059247053816" total="17.08240128636684">
        <stand>1.6687495305131075e-07 5.702637465886283e-06 1.444989862666591 1.3723898870857057e-05 2.1013331197879165e-20 12.258136124115492 7.180664376304499 0.1444989862666591</stand>
        <channel-parameters>0.2728557572186822 1.1433537762099648 0.0692170852402684 0.4918121005027422 0.08195729674620782 5.329951724673076 7.603284333643307</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056532473466" sigma-channel="7.545033157083335" sigma-noise="0.15527535281058666" total="16.149753376481808">
        <stand>1.2556212865291091e-08 5.702292340926162e-06 1.4445672856287894 1.3723068297270909e-05 1.2573550634796551e-20 12.25586746627398 7.179761040889755 0.14445672856287903</stand>
        <channel-parameters>0.24148000893621457 1.0943751476687722 0.056482974490854286 0.07946396013272206 0.45269692176043375 5.4124722016272315 5.114905776181007</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.301038815358936" sigma-channel="8.368379930034846" sigma-noise="0.15443319089880647" total="14.06296947910044">
        <stand>1.3371789432497893e-07 3.326037992927283e-05 8.426892647422365 8.004403107969301e-05 2.325245665339088e-20 2.1023861730755775 7.18128162585925 0.8426892647422366</stand>
        <channel-parameters>0.2710539062347345 6.296003624732897 0.3698113554518753 0.16014399998181 0.2604379811678797 5.466505840839528 0.4513648206897857</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.30016306660761" sigma-channel="8.39502018283946" sigma-noise="0.15308884479350324" total="14.07812080487324">
        <stand>6.409817884250055e-08 3.325854678560321e-05 8.426423229979191 8.003961945814279e-05 1.9635407840641187e-20 2.101736493430892 7.180650005490504 0.842642322997919</stand>
        <channel-parameters>0.24164899454121 6.238927541866798 0.3267411868068726 0.23324024441755478 0.15360378118149606 5.55983579258085 0.6302569192216055</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279654351217044" sigma-channel="9.372478290271552" sigma-noise="0.14934059247053816" total="17.081398663587326">
        <stand>1.6687495305131075e-07 5.702637465886284e-06 1.444659667649498 1.372389887085706e-05 2.1013331197879165e-20 12.257430366416811 7.180251891930221 0.1444659667649498</stand>
        <channel-parameters>0.2728557572186822 1.143288970104291 0.0692170852402684 0.4918121005027422 0.08195729674620782 5.329645552195591 7.602846868810641</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.79789276636243" sigma-channel="12.556339740702748" sigma-noise="0.15527535281058666" total="26.90772153561923">
        <stand>1.2556212865291091e-08 5.702292340926164e-06 2.40805230370304 1.3723068297270902e-05 2.8706736609124542e-22 20.427388343351787 11.966820903340066 0.24080523037030394</stand>
        <channel-parameters>0.24148000893621457 1.8240469604819873 0.05648297449085428 0.07946396013272203 0.45269692176043363 9.021203506955871 8.525236402055969</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.835385841242022" sigma-channel="13.928571764092565" sigma-noise="0.15443319089880647" total="23.426496126958217">
        <stand>1.3371789432497893e-07 3.326037992927283e-05 14.044745573286987 8.004403107969303e-05 1.435336830456227e-21 3.504139205152076 11.969350074724828 1.4044745573286985</stand>
        <channel-parameters>0.2710539062347346 10.493826007172672 0.3698113554518753 0.16014399998181 0.2604379811678797 9.111259730982555 0.7523088008043162</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.833929359793164" sigma-channel="13.976884864145955" sigma-noise="0.15308884479350324" total="23.454075164663205">
        <stand>6.409817884250056e-08 3.3258546785603203e-05 14.043963234241083 8.003961945814279e-05 3.4448083930949455e-21 3.5030543808627317 11.968302835779285 1.4043963234241084</stand>
        <channel-parameters>0.24164899454121 10.398686805400292 0.32674118680687264 0.2332402444175548 0.1536037811814961 9.26682103039879 1.0504770565875905</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.800553197617404" sigma-channel="15.602847364977245" sigma-noise="0.14934059247053816" total="28.459400573799037">
        <stand>1.6687495305131075e-07 5.702637465886286e-06 2.408206329845456 1.3723898870857044e-05 3.4448083930949455e-21 20.429991620959594 11.967636465716073 0.2408206329845456</stand>
        <channel-parameters>0.2728557572186822 1.9055680249813824 0.0692170852402684 0.4918121005027423 0.08195729674620783 8.883150816962631 12.67199473446129</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.797043862232496" sigma-channel="12.555905332790516" sigma-noise="0.15527535281058666" total="26.906768028550086">
        <stand>1.2556212865291091e-08 5.702292340926164e-06 2.40772223661303 1.3723068297270902e-05 2.8706736609124542e-22 20.426681418680424 11.966406526947209 0.240772223661303</stand>
        <channel-parameters>0.24148000893621457 1.8239806747064624 0.05648297449085428 0.07946396013272203 0.45269692176043363 9.020891128773009 8.524941320740254</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.83514497117431" sigma-channel="13.928090992511265" sigma-noise="0.15443319089880647" total="23.426016613826548">
        <stand>1.3371789432497893e-07 3.326037992927283e-05 14.0448021933963 8.004403107969304e-05 8.612020982737364e-22 3.504017517632491 11.968939551005272 1.4044802193396297</stand>
        <channel-parameters>0.2710539062347346 10.49346103270929 0.3698113554518753 0.16014399998181 0.2604379811678797 9.11094723379505 0.7522832260633114</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.83368616485816" sigma-channel="13.976404641941292" sigma-noise="0.15308884479350324" total="23.453593700455546">
        <stand>6.409817884250056e-08 3.325854678560321e-05 14.044019836833701 8.003961945814279e-05 2.0094715626387183e-21 3.5029342120042997 11.967888215807951 1.4044019836833699</stand>
        <channel-parameters>0.24164899454121 10.398331128683575 0.32674118680687264 0.2332402444175548 0.1536037811814961 9.266499998325761 1.050440413173905</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.79970624347534" sigma-channel="15.60230984638203" sigma-noise="0.14934059247053816" total="28.458397573138026">
        <stand>1.6687495305131075e-07 5.702637465886286e-06 2.407876220681359 1.3723898870857044e-05 6.0284146879161544e-21 20.429285863260912 11.967223981341796 0.24078762206813584</stand>
        <channel-parameters>0.2728557572186822 1.905503218875709 0.0692170852402684 0.4918121005027423 0.08195729674620783 8.882844644485147 12.671557269628625</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.88342541727983" sigma-channel="1.4875826653521513" sigma-noise="0.15527535281058666" total="2.4050579876382114">
        <stand>1.262608895467359e-07 3.3262565088609296e-05 1.4045413279460006 8.004928985792147e-05 2.2965389287299633e-22 0.35060334633074636 1.1966222809039129 0.1404541327946</stand>
        <channel-parameters>0.24148000893621457 1.0641647669210512 0.3294760252672615 0.1535797531230856 0.23427885083509203 0.9020752632788982 0.14620324216882175</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772925047984" sigma-channel="1.4971207512605922" sigma-noise="0.15443319089880647" total="2.411033714228396">
        <stand>2.2337232109303442e-07 3.326492294318219e-05 1.4046400923802134 8.005496424243286e-05 5.167212589642418e-21 0.3502718049236998 1.1968413198860928 0.14046400923802135</stand>
        <channel-parameters>0.2710539062347346 1.0496898672291286 0.3698618677471417 0.26082539219603607 0.15983798383794254 0.9110546566167558 0.07520007685097653</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.3801877762873374" sigma-channel="1.23926884033152" sigma-noise="0.15308884479350324" total="2.6878462201927587">
        <stand>9.43651673357621e-08 5.7119165831534485e-06 0.24136105418351697 1.3746229883085548e-05 1.9319633737940818e-20 2.04305684014101 1.1968186529536353 0.024136105418351685</stand>
        <channel-parameters>0.24164899454121003 0.17862007337764382 0.05611545252871055 0.4504708832954439 0.07954456707157997 0.9266730976766895 0.6118533832730045</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.3804695357541243" sigma-channel="1.6631425983291266" sigma-noise="0.14934059247053816" total="2.9077450241707687">
        <stand>8.91665521998283e-09 5.705743258018299e-06 0.2410995798700666 1.3731373232919974e-05 1.0908559911467327e-20 2.043450767009356 1.1967597401958205 0.024109957987006655</stand>
        <channel-parameters>0.27285575721868227 0.19068908046551683 0.06925478251280696 0.08094356471612657 0.4982755052481447 0.8883121821324803 1.2674800255213812</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.8831826604225441" sigma-channel="1.4871274276477973" sigma-noise="0.15527535281058666" total="2.404586316556122">
        <stand>1.262608895467359e-07 3.3262565088609296e-05 1.4045979926298198 8.004928985792148e-05 7.119270679062887e-21 0.3504820064997675 1.196208515273574 0.1404597992629819</stand>
        <channel-parameters>0.24148000893621457 1.06379973236649 0.3294760252672615 0.1535797531230856 0.23427885083509203 0.9017633455201531 0.1461527204534123</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.8833355783984624" sigma-channel="1.4966732916789862" sigma-noise="0.15443319089880647" total="2.4105670397933077">
        <stand>2.2337232109303442e-07 3.3264922943182185e-05 1.4046967033751314 8.005496424243289e-05 1.2516137161578302e-20 0.35014928050848054 1.1964296126173788 0.14046967033751315</stand>
        <channel-parameters>0.2710539062347346 1.0493255007633415 0.3698618677471417 0.26082539219603607 0.15983798383794254 0.9107412584928002 0.07517451670491908</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793394097265015" sigma-channel="1.2389149668010488" sigma-noise="0.15308884479350324" total="2.686931803384952">
        <stand>9.43651673357621e-08 5.711916583153451e-06 0.2410308542768579 1.3746229883085543e-05 4.621784594069051e-21 2.042350550531856 1.1964043730101122 0.02410308542768578</stand>
        <channel-parameters>0.24164899454121003 0.17855377544865214 0.05611545252871055 0.4504708832954439 0.07954456707157997 0.9263523288804957 0.6116417837194382</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379622807202789" sigma-channel="1.6626374165887658" sigma-noise="0.14934059247053816" total="2.906762889566347">
        <stand>8.91665521998283e-09 5.705743258018298e-06 0.24076931610308172 1.3731373232919974e-05 1.0908559911467327e-20 2.0427467372943644 1.1963448120835782 0.02407693161030816</stand>
        <channel-parameters>0.27285575721868227 0.19062560393351108 0.06925478251280696 0.08094356471612657 0.4982755052481447 0.8880041957552366 1.267042531858943</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.6500334673050645" sigma-channel="4.236665396022674" sigma-noise="0.15527535281058666" total="7.063732886704713">
        <stand>1.2626088954673588e-07 3.3262565088609296e-05 4.213680649442421 8.004928985792147e-05 1.8601965322712703e-20 1.0516886991612608 3.5894530770814 0.42136806494424206</stand>
        <channel-parameters>0.24148000893621457 3.192129266208592 0.32947602526726144 0.1535797531230856 0.23427885083509212 2.7059138720779496 0.4385592047910559</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.6504901358930315" sigma-channel="4.211596719204724" sigma-noise="0.15443319089880647" total="7.049073365449648">
        <stand>2.233723210930344e-07 3.326492294318219e-05 4.213976889055286 8.005496424243286e-05 1.2745791054451298e-20 1.0506928903558803 3.590112252389564 0.42139768890552853</stand>
        <channel-parameters>0.2710539062347345 3.148705235221598 0.36986186774714164 0.26082539219603607 0.1598379838379425 2.7328505717263103 0.225574670406872</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.139714953102323" sigma-channel="3.4136634059442654" sigma-noise="0.15308884479350324" total="7.915305657713802">
        <stand>9.436516733576214e-08 5.711916583153448e-06 0.7237529572793121 1.3746229883085551e-05 1.3865353782207152e-20 6.128464230813876 3.5900416789173835 0.07237529572793121</stand>
        <channel-parameters>0.24164899454120994 0.5357939222039396 0.05611545252871054 0.45047088329544366 0.07954456707157999 2.7796985242338748 1.8353485502654472</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.140561869490305" sigma-channel="4.713463072861957" sigma-noise="0.14934059247053816" total="8.557257771261282">
        <stand>8.916655219982831e-09 5.705743258018298e-06 0.7229684704775978 1.3731373232919986e-05 2.1702292876498155e-20 6.129648271313077 3.5898642924752187 0.07229684704775977</stand>
        <channel-parameters>0.27285575721868227 0.5720037648645447 0.06925478251280695 0.08094356471612656 0.49827550524814473 2.664628560020197 3.802002582901705</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.649790709059659" sigma-channel="4.236185911557045" sigma-noise="0.15527535281058666" total="7.063251133057757">
        <stand>1.2626088954673588e-07 3.3262565088609296e-05 4.213737312285039 8.004928985792147e-05 1.8601965322712703e-20 1.0515673593302812 3.5890393114510615 0.4213737312285038</stand>
        <channel-parameters>0.24148000893621457 3.191764231654031 0.32947602526726144 0.1535797531230856 0.23427885083509212 2.705601954319205 0.4385086830756462</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.650248420399918" sigma-channel="4.211119580316664" sigma-noise="0.15443319089880647" total="7.048594536672495">
        <stand>2.233723210930344e-07 3.326492294318219e-05 4.214033498210748 8.005496424243285e-05 9.98994433997534e-21 1.0505703659406607 3.589700545120851 0.4214033498210748</stand>
        <channel-parameters>0.2710539062347345 3.148340868755811 0.36986186774714164 0.26082539219603607 0.1598379838379425 2.7325371736023563 0.22554911026081473</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866587638764" sigma-channel="3.4132780370377165" sigma-noise="0.15308884479350324" total="7.914374220911555">
        <stand>9.436516733576214e-08 5.711916583153448e-06 0.7234227681018125 1.3746229883085551e-05 2.488874064011098e-20 6.127757941204721 3.5896273989738603 0.07234227681018124</stand>
        <channel-parameters>0.24164899454120994 0.5357276242749481 0.05611545252871054 0.45047088329544366 0.07954456707157999 2.7793777554376815 1.8351369507118809</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.1397151420351355" sigma-channel="4.712928364533594" sigma-noise="0.14934059247053816" total="8.556256698532984">
        <stand>8.916655219982831e-09 5.705743258018298e-06 0.7226382174418472 1.3731373232919981e-05 3.2725679734401976e-20 6.128944241598084 3.589449364362976 0.0722638217441847</stand>
        <channel-parameters>0.27285575721868227 0.5719402883325393 0.06925478251280695 0.08094356471612656 0.49827550524814473 2.6643205736429527 3.801565089239267</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945552508344" sigma-channel="8.429546300759112" sigma-noise="0.15527535281058666" total="14.098586126327888">
        <stand>1.2626088954673585e-07 3.32625650886093e-05 8.427389633413265 8.004928985792148e-05 1.7913003644093716e-20 2.103316728407031 7.178699271347629 0.8427389633413266</stand>
        <channel-parameters>0.24148000893621457 6.384076015139905 0.32947602526726144 0.1535797531230856 0.23427885083509212 5.411671785276527 0.877093148724407</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859411088705" sigma-channel="8.368669575199998" sigma-noise="0.15443319089880647" total="14.062997671141153">
        <stand>2.233723210930344e-07 3.32649229431822e-05 8.427982085792475 8.005496424243289e-05 1.4468195250998772e-20 2.1013245185041507 7.1800186511447714 0.8427982085792475</stand>
        <channel-parameters>0.2710539062347345 6.297228287210304 0.3698618677471417 0.26082539219603607 0.1598379838379425 5.465544444390645 0.45113656074071534</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.279005719997555" sigma-channel="6.767375915748857" sigma-noise="0.15308884479350324" total="15.802240895872357">
        <stand>9.436516733576215e-08 5.711916583153449e-06 1.447340801863903 1.3746229883085553e-05 3.8754094422318134e-20 12.256575316823174 7.179876217863006 0.1447340801863903</stand>
        <channel-parameters>0.24164899454121 1.0715546954433837 0.05611545252871054 0.45047088329544377 0.07954456707157997 5.559236664069654 3.6705913007541113</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700371775382" sigma-channel="9.373348680293955" sigma-noise="0.14934059247053816" total="17.08275069195103">
        <stand>8.91665521998283e-09 5.705743258018298e-06 1.4457717963278476 1.373137323291998e-05 1.0334425179284836e-20 12.25894452776866 7.179521120894317 0.14457717963278474</stand>
        <channel-parameters>0.2728557572186822 1.143975791463087 0.06925478251280695 0.08094356471612656 0.4982755052481447 5.329103126851773 7.603786418972192</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299702789581902" sigma-channel="8.429064339265567" sigma-noise="0.15527535281058666" total="14.09810339029878">
        <stand>1.2626088954673585e-07 3.32625650886093e-05 8.427446290041654 8.004928985792147e-05 1.2401310215141802e-20 2.1031953885760526 7.17828550571729 0.8427446290041652</stand>
        <channel-parameters>0.24148000893621457 6.383710980585342 0.32947602526726144 0.1535797531230856 0.23427885083509212 5.411359867517781 0.8770426270089973</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.300617690919038" sigma-channel="8.368189341064106" sigma-noise="0.15443319089880647" total="14.062517649932477">
        <stand>2.233723210930344e-07 3.326492294318219e-05 8.428038688739594 8.005496424243289e-05 1.7224041965474725e-20 2.101201994088931 7.179606943876057 0.8428038688739594</stand>
        <channel-parameters>0.2710539062347345 6.296863920744516 0.3698618677471417 0.26082539219603607 0.1598379838379425 5.46523104626669 0.451111000594658</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278157358240788" sigma-channel="6.766987143710246" sigma-noise="0.15308884479350324" total="15.801307817526546">
        <stand>9.436516733576215e-08 5.711916583153448e-06 1.4470106488983456 1.3746229883085543e-05 5.68393384860666e-21 12.255869027214022 7.1794619379194815 0.1447010648898346</stand>
        <channel-parameters>0.24164899454121 1.071488397514392 0.05611545252871054 0.45047088329544377 0.07954456707157997 5.55891589527346 3.670379701200545</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.27985364802326" sigma-channel="9.372810930684157" sigma-noise="0.14934059247053816" total="17.08174779007918">
        <stand>8.91665521998283e-09 5.705743258018295e-06 1.4454415795110427 1.3731373232919984e-05 2.135781203718866e-20 12.258240498053665 7.179106192782074 0.14454415795110429</stand>
        <channel-parameters>0.2728557572186822 1.143912314931081 0.06925478251280695 0.08094356471612656 0.4982755052481447 5.328795140474527 7.603348925309752</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.8331616701952" sigma-channel="14.033551851483516" sigma-noise="0.15527535281058666" total="23.48728733802983">
        <stand>1.262608895467359e-07 3.32625650886093e-05 14.045668281930464 8.004928985792147e-05 1.435336830456227e-21 3.5054874340680597 11.964360863702602 1.4045668281930463</stand>
        <channel-parameters>0.24148000893621457 10.640005013714985 0.32947602526726144 0.1535797531230856 0.2342788508350921 9.019349002874629 1.461805073968875</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.83468511542026" sigma-channel="13.92824482477194" sigma-noise="0.15443319089880647" total="23.425738342820082">
        <stand>2.2337232109303442e-07 3.326492294318219e-05 14.046655684661744 8.005496424243289e-05 5.7413473218249085e-22 3.50216668936851 11.966560516151718 1.4046655684661746</stand>
        <channel-parameters>0.2710539062347346 10.495259023195242 0.3698618677471417 0.26082539219603607 0.1598379838379425 9.109136274609758 0.7518857478525065</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798060074439995" sigma-channel="11.257468619848371" sigma-noise="0.15308884479350324" total="26.32682470842099">
        <stand>9.436516733576214e-08 5.711916583153449e-06 2.412124575863622 1.3746229883085544e-05 5.741347321824908e-21 20.427390098168907 11.966322269790503 0.24121245758636228</stand>
        <channel-parameters>0.24164899454121 1.7859023930959756 0.05611545252871054 0.45047088329544377 0.07954456707157997 9.265287517184026 6.117581634738996</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.800885040074192" sigma-channel="15.603048145705472" sigma-noise="0.14934059247053816" total="28.459788171042135">
        <stand>8.91665521998283e-09 5.7057432580183e-06 2.4095095453448123 1.3731373232919972e-05 2.0094715626387183e-21 20.431339536376104 11.965730225453111 0.24095095453448123</stand>
        <channel-parameters>0.2728557572186822 1.9066051602611422 0.06925478251280695 0.08094356471612657 0.4982755052481447 8.881735882627204 12.672831533732838</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.83291889617239" sigma-channel="14.033069356571211" sigma-noise="0.15527535281058666" total="23.486804383554087">
        <stand>1.262608895467359e-07 3.3262565088609296e-05 14.045724923827738 8.004928985792147e-05 3.73187575918619e-21 3.5053660942370786 11.963947098072266 1.4045724923827736</stand>
        <channel-parameters>0.24148000893621457 10.639639979160425 0.32947602526726144 0.1535797531230856 0.2342788508350921 9.019037085115887 1.4617545522534667</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.83444338416486" sigma-channel="13.927763922485465" sigma-noise="0.15443319089880647" total="23.425258057964918">
        <stand>2.2337232109303442e-07 3.32649229431822e-05 14.046712272891707 8.005496424243289e-05 5.7413473218249085e-22 3.502044164953292 11.966148808883002 1.4046712272891704</stand>
        <channel-parameters>0.2710539062347346 10.494894656729457 0.3698618677471417 0.26082539219603607 0.1598379838379425 9.108822876485803 0.7518601877064496</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.79721172147055" sigma-channel="11.257079110068513" sigma-noise="0.15308884479350324" total="26.325891285979978">
        <stand>9.436516733576214e-08 5.711916583153449e-06 2.411794508740126 1.3746229883085543e-05 9.473223081011098e-21 20.42668380855975 11.965907989846977 0.24117945087401266</stand>
        <channel-parameters>0.24164899454121 1.7858360951669845 0.05611545252871054 0.45047088329544377 0.07954456707157997 9.264966748387831 6.117370035185432</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.80003832510052" sigma-channel="15.602509740546335" sigma-noise="0.14934059247053816" total="28.45878488433152">
        <stand>8.91665521998283e-09 5.7057432580183e-06 2.409179414386671 1.3731373232919969e-05 1.1482694643649817e-21 20.430635506661105 11.96531529734087 0.2409179414386671</stand>
        <channel-parameters>0.2728557572186822 1.9065416837291367 0.06925478251280695 0.08094356471612657 0.4982755052481447 8.881427896249965 12.672394040070404</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.3802143352624348" sigma-channel="1.3692053610520027" sigma-noise="0.15527535281058666" total="2.750318897457673">
        <stand>2.4275177239770537e-08 5.706297360565526e-06 0.24112378677997084 1.3732706729458672e-05 1.4496901987607894e-20 2.0432310958517 1.1966222809039126 0.024112378677997082</stand>
        <channel-parameters>0.24148000893621457 0.1825627937765146 0.05652264545274135 0.48316473106751545 0.07451167327615962 0.9020752632788981 0.8527290398922729</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.380370144549459" sigma-channel="1.1797991330397322" sigma-noise="0.15443319089880647" total="2.6611910171641013">
        <stand>1.780761836199821e-07 5.712181937920251e-06 0.24137144841563762 1.3746868482682016e-05 1.9836354996905058e-20 2.0432547814657687 1.196841319886093 0.02413714484156376</stand>
        <channel-parameters>0.2710539062347346 0.1802479368376515 0.06351189461882355 0.08293869169032692 0.5029896275987511 0.9110546566167558 0.4382176575054732</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834535283779452" sigma-channel="1.4832029062144738" sigma-noise="0.15308884479350324" total="2.402233179556598">
        <stand>8.31250249900077e-08 3.326177133099997e-05 1.4045078412065595 8.004737961038714e-05 8.324953616646118e-21 0.35021935871225635 1.1968186529536353 0.14045078412065595</stand>
        <channel-parameters>0.24164899454121003 1.0401296391995252 0.32677286563507413 0.14314467766845684 0.25020661104856246 0.9266730976766894 0.10502226177657242</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.88363395962441" sigma-channel="1.549095760119733" sigma-noise="0.14934059247053816" total="2.4433741384468157">
        <stand>1.0955908467489715e-07 3.326577812238911e-05 1.4046761684269142 8.005702230644666e-05 1.0879853174858202e-20 0.35070888362434244 1.1967597401958205 0.14046761684269143</stand>
        <channel-parameters>0.27285575721868227 1.1117682586839228 0.40377109954041307 0.2545235109285695 0.1583901507864972 0.8883121821324805 0.21730038547101735</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.379365333696733" sigma-channel="1.3688072006300886" sigma-noise="0.15527535281058666" total="2.749385927600015">
        <stand>2.4275177239770537e-08 5.706297360565528e-06 0.24079355879137876 1.3732706729458675e-05 2.009471562638718e-22 2.0425237393060174 1.1962085152735735 0.024079355879137874</stand>
        <channel-parameters>0.24148000893621457 0.18249618989819671 0.05652264545274135 0.48316473106751545 0.07451167327615962 0.9017633455201529 0.852433933439392</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.37952581334171" sigma-channel="1.179492360606723" sigma-noise="0.15443319089880647" total="2.660299783020766">
        <stand>1.780761836199821e-07 5.712181937920251e-06 0.24104121625367456 1.3746868482682016e-05 1.9836354996905058e-20 2.042551688838678 1.1964296126173792 0.024104121625367455</stand>
        <channel-parameters>0.2710539062347346 0.18019052541109465 0.06351189461882355 0.08293869169032692 0.5029896275987511 0.9107412584928005 0.4380668789879337</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832106446955383" sigma-channel="1.482750364237509" sigma-noise="0.15308884479350324" total="2.4017633458234933">
        <stand>8.31250249900077e-08 3.326177133099997e-05 1.4045644439334473 8.004737961038714e-05 1.5673878188582e-20 0.350099430289792 1.1964043730101115 0.14045644439334473</stand>
        <channel-parameters>0.24164899454121003 1.039773789382154 0.32677286563507413 0.14314467766845684 0.25020661104856246 0.9263523288804952 0.10498563283933797</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833905924220113" sigma-channel="1.548631961848486" sigma-noise="0.14934059247053816" total="2.4428924842165847">
        <stand>1.0955908467489715e-07 3.3265778122389094e-05 1.4047328502233 8.005702230644666e-05 1.0879853174858202e-20 0.35058819490571874 1.1963448120835785 0.14047328502233</stand>
        <channel-parameters>0.27285575721868227 1.1113828913789534 0.40377109954041307 0.2545235109285695 0.1583901507864972 0.8880041957552368 0.2172246481799755</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.13979399502033" sigma-channel="3.803311530301494" sigma-noise="0.15527535281058666" total="8.091102973207244">
        <stand>2.4275177239770544e-08 5.706297360565527e-06 0.7230411269862845 1.3732706729458687e-05 1.0420545389112209e-20 6.128985931009417 3.5894530770813984 0.07230411269862845</stand>
        <channel-parameters>0.24148000893621457 0.5476217774512258 0.05652264545274135 0.48316473106751545 0.07451167327615964 2.7059138720779488 2.5578920132239373</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.140266093211379" sigma-channel="3.134662887850004" sigma-noise="0.15443319089880647" total="7.799574405874938">
        <stand>1.780761836199821e-07 5.712181937920253e-06 0.7237841077198462 1.3746868482682016e-05 2.6438904417003706e-20 6.129061251770215 3.5901122523895643 0.0723784107719846</stand>
        <channel-parameters>0.2710539062347345 0.5406863990863974 0.06351189461882355 0.08293869169032694 0.502989627598751 2.7328505717263116 1.3145021939988797</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.650117673771238" sigma-channel="4.220052454454588" sigma-noise="0.15308884479350324" total="7.053801006564511">
        <stand>8.31250249900077e-08 3.326177133099997e-05 4.213580127266159 8.004737961038715e-05 1.946316742098644e-20 1.0505381477143048 3.5900416789173826 0.42135801272661594</stand>
        <channel-parameters>0.24164899454120994 3.1200330677812045 0.32677286563507413 0.14314467766845684 0.25020661104856246 2.7796985242338734 0.3150301563924828</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.6506584839055725" sigma-channel="4.35593390965451" sigma-noise="0.14934059247053816" total="7.136273827395604">
        <stand>1.0955908467489713e-07 3.32657781223891e-05 4.214085187998007 8.005702230644664e-05 1.3348632523242915e-20 1.0520059621544038 3.58986429247522 0.42140851879980057</stand>
        <channel-parameters>0.27285575721868227 3.334919408746799 0.40377109954041296 0.2545235109285694 0.1583901507864972 2.6646285600201973 0.6518254191220102</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.138944994550904" sigma-channel="3.802881551115417" sigma-noise="0.15527535281058666" total="8.090151677331388">
        <stand>2.4275177239770544e-08 5.706297360565527e-06 0.7227109097277643 1.3732706729458678e-05 1.0420545389112209e-20 6.1282785744637325 3.5890393114510597 0.07227109097277644</stand>
        <channel-parameters>0.24148000893621457 0.5475551735729082 0.05652264545274135 0.48316473106751545 0.07451167327615964 2.705601954319204 2.5575969067710567</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.1394217631009775" sigma-channel="3.1343165321468542" sigma-noise="0.15443319089880647" total="7.798662247179329">
        <stand>1.780761836199821e-07 5.712181937920253e-06 0.7234538862880905 1.3746868482682014e-05 1.541551755909988e-20 6.128358159143124 3.589700545120852 0.07234538862880904</stand>
        <channel-parameters>0.2710539062347345 0.5406289876598407 0.06351189461882355 0.08293869169032694 0.502989627598751 2.732537173602357 1.314351415481341</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874788702281" sigma-channel="4.219575341581" sigma-noise="0.15308884479350324" total="7.053321018193647">
        <stand>8.31250249900077e-08 3.326177133099997e-05 4.21363672815386 8.004737961038714e-05 1.1195627277558573e-20 1.0504182192918399 3.589627398973859 0.42136367281538595</stand>
        <channel-parameters>0.24164899454120994 3.1196772179638335 0.32677286563507413 0.14314467766845684 0.25020661104856246 2.7793777554376806 0.3149935274552482</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415115314648" sigma-channel="4.355439135493836" sigma-noise="0.14934059247053816" total="7.135779120105036">
        <stand>1.0955908467489713e-07 3.3265778122389094e-05 4.214141867952636 8.005702230644666e-05 1.3348632523242915e-20 1.0518852734357802 3.5894493643629772 0.4214141867952635</stand>
        <channel-parameters>0.27285575721868227 3.3345340414418296 0.40377109954041296 0.2545235109285694 0.1583901507864972 2.664320573642954 0.6517496818309682</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.279163486331775" sigma-channel="7.5469146733532195" sigma-noise="0.15527535281058666" total="16.151611108228654">
        <stand>2.4275177239770544e-08 5.7062973605655246e-06 1.4459171272357978 1.373270672945868e-05 2.0841090778224418e-20 12.257618183745992 7.178699271347627 0.1445917127235798</stand>
        <channel-parameters>0.24148000893621457 1.095210252963293 0.05652264545274135 0.48316473106751534 0.07451167327615964 5.411671785276525 5.115636473221435</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280110017886434" sigma-channel="6.187901920135108" sigma-noise="0.15443319089880647" total="15.563917305954933">
        <stand>1.780761836199821e-07 5.712181937920253e-06 1.4474030866160743 1.3746868482682028e-05 8.784261402392111e-21 12.257770957226882 7.180018651144773 0.14474030866160745</stand>
        <channel-parameters>0.2710539062347345 1.0813440924595168 0.06351189461882353 0.08293869169032696 0.5029896275987511 5.4655444443906465 2.6289289987389903</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113902025842" sigma-channel="8.395626157557839" sigma-noise="0.15308884479350324" total="14.078442704028998">
        <stand>8.312502499000768e-08 3.326177133099997e-05 8.427188558079887 8.004737961038714e-05 1.825748448340321e-20 2.101016331217377 7.1798762178630025 0.8427188558079888</stand>
        <channel-parameters>0.24164899454121 6.239888210653724 0.3267728656350741 0.14314467766845684 0.2502066110485625 5.559236664069651 0.6300419983163482</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195280520714" sigma-channel="8.655072355812026" sigma-noise="0.14934059247053816" total="14.235504728156451">
        <stand>1.0955908467489715e-07 3.32657781223891e-05 8.428198719081381 8.005702230644664e-05 1.5673878188582e-20 2.1039515799494954 7.17952112089432 0.8428198719081379</stand>
        <channel-parameters>0.2728557572186822 6.669646133841114 0.4037710995404129 0.2545235109285695 0.1583901507864972 5.329103126851774 1.3036129695984993</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314489565771" sigma-channel="7.546481304386405" sigma-noise="0.15527535281058666" total="16.150658041565606">
        <stand>2.4275177239770544e-08 5.706297360565526e-06 1.4455869461922999 1.3732706729458673e-05 9.817703920320594e-21 12.25691082720031 7.178285505717288 0.14455869461923</stand>
        <channel-parameters>0.24148000893621457 1.095143649084975 0.05652264545274135 0.48316473106751534 0.07451167327615964 5.4113598675177785 5.115341366768554</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.27926569148306" sigma-channel="6.187551016328" sigma-noise="0.15443319089880647" total="15.563003112448381">
        <stand>1.780761836199821e-07 5.7121819379202515e-06 1.4470729013997983 1.3746868482682028e-05 1.9807648260295937e-20 12.257067864599794 7.17960694387606 0.14470729013997988</stand>
        <channel-parameters>0.2710539062347345 1.0812866810329596 0.06351189461882353 0.08293869169032696 0.5029896275987511 5.465231046266692 2.6287782202214514</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.299871012281145" sigma-channel="8.395146530426363" sigma-noise="0.15308884479350324" total="14.077961725900582">
        <stand>8.312502499000768e-08 3.326177133099997e-05 8.42724515276015 8.004737961038715e-05 1.4123714411689276e-20 2.1008964027949126 7.179461937919478 0.8427245152760151</stand>
        <channel-parameters>0.24164899454121 6.239532360836351 0.3267728656350741 0.14314467766845684 0.2502066110485625 5.558915895273457 0.6300053693791139</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300951907247402" sigma-channel="8.654574348849746" sigma-noise="0.14934059247053816" total="14.235008738397253">
        <stand>1.0955908467489715e-07 3.3265778122389094e-05 8.428255392819903 8.005702230644664e-05 1.7051801545819978e-20 2.1038308912308716 7.179106192782074 0.8428255392819901</stand>
        <channel-parameters>0.2728557572186822 6.669260766536142 0.4037710995404129 0.2545235109285695 0.1583901507864972 5.328795140474528 1.3035372323074572</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.798322806664423" sigma-channel="12.556791878651948" sigma-noise="0.15527535281058666" total="26.908312862927207">
        <stand>2.427517723977054e-08 5.706297360565526e-06 2.4097517754538167 1.3732706729458672e-05 6.602549420098645e-21 20.42912785406143 11.9643608637026 0.24097517754538172</stand>
        <channel-parameters>0.24148000893621457 1.8253282203127146 0.056522645452741355 0.48316473106751545 0.07451167327615965 9.019349002874627 8.525962419884763</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.799901916036962" sigma-channel="10.283932661623385" sigma-noise="0.15443319089880647" total="25.927175932064703">
        <stand>1.780761836199821e-07 5.712181937920255e-06 2.412228373029476 1.3746868482682007e-05 8.612020982737364e-22 20.42938389783578 11.96656051615172 0.2412228373029475</stand>
        <channel-parameters>0.2710539062347346 1.8022210169570085 0.06351189461882355 0.08293869169032696 0.5029896275987511 9.109136274609758 4.3814980717258045</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.83344221044518" sigma-channel="13.976770017643235" sigma-noise="0.15308884479350324" total="23.45361553822074">
        <stand>8.31250249900077e-08 3.326177133099997e-05 14.045333135717406 8.004737961038715e-05 0.0 3.5016539092214733 11.966322269790501 1.40453331357174</stand>
        <channel-parameters>0.24164899454121 10.399695067817081 0.3267728656350741 0.14314467766845684 0.25020661104856246 9.26528751718402 1.0500577875481691</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.835244346762565" sigma-channel="14.40476857050556" sigma-noise="0.14934059247053816" total="23.712572399143777">
        <stand>1.0955908467489715e-07 3.32657781223891e-05 14.047016763749594 8.005702230644664e-05 2.583606294821209e-21 3.5065457370096182 11.965730225453116 1.4047016763749591</stand>
        <channel-parameters>0.2728557572186822 11.115948433966865 0.40377109954041296 0.2545235109285695 0.15839015078649718 8.881735882627208 2.1726630369004853</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.797473818677748" sigma-channel="12.556357776099404" sigma-noise="0.15527535281058666" total="26.9073594242775">
        <stand>2.427517723977054e-08 5.706297360565526e-06 2.4094216802596797 1.3732706729458672e-05 8.612020982737364e-22 20.428420497515745 11.963947098072266 0.2409421680259681</stand>
        <channel-parameters>0.24148000893621457 1.8252616164343978 0.056522645452741355 0.48316473106751545 0.07451167327615965 9.019037085115885 8.525667313431885</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.799057598421463" sigma-channel="10.28358076415445" sigma-noise="0.15443319089880647" total="25.926261310036992">
        <stand>1.780761836199821e-07 5.712181937920254e-06 2.411898273663647 1.3746868482682013e-05 6.0284146879161544e-21 20.42868080520869 11.966148808883004 0.24118982736636452</stand>
        <channel-parameters>0.2710539062347346 1.8021636055304524 0.06351189461882355 0.08293869169032696 0.5029896275987511 9.108822876485803 4.381347293208265</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.833199309616674" sigma-channel="13.97628984897369" sigma-noise="0.15308884479350324" total="23.453134340055087">
        <stand>8.31250249900077e-08 3.326177133099997e-05 14.045389715682658 8.004737961038714e-05 3.4448083930949455e-21 3.5015339807990102 11.965907989846976 1.404538971568266</stand>
        <channel-parameters>0.24164899454121 10.399339217999712 0.3267728656350741 0.14314467766845684 0.25020661104856246 9.26496674838783 1.0500211586109351</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.835000962389696" sigma-channel="14.40426986564062" sigma-noise="0.14934059247053816" total="23.712076126479996">
        <stand>1.0955908467489715e-07 3.32657781223891e-05 14.047073422752549 8.005702230644664e-05 1.1482694643649817e-21 3.5064250482909927 11.965315297340874 1.404707342275255</stand>
        <channel-parameters>0.2728557572186822 11.115563066661899 0.40377109954041296 0.2545235109285695 0.15839015078649718 8.881427896249965 2.1725872996094435</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="3.742315746007012e-08" sigma-stand="4.794384647190975e-07" bound="8.177254365596999e-12" sigma-canonical="9.307099518252169e-08" sigma-bias-instability="4.483237759658187e-08" sigma-total="4.829820661758043e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="9.851167057953701e-08" sigma-stand="7.574024162936643e-06" bound="9.158803358360886e-06" sigma-canonical="7.962619074794601e-06" sigma-bias-instability="8.57229709286631e-08" sigma-total="7.575149833352032e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="9.299718432090594e-08" sigma-stand="6.068956178228697e-06" bound="8.635415459783058e-06" sigma-bias-instability="8.092437050737895e-08" sigma-total="6.070208095551084e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="1.023589789203703e-07" sigma-stand="8.950845407969317e-06" bound="1.5372124318099049e-09" sigma-bias-instability="8.907082501237625e-08" sigma-total="8.95187379769171e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.936938165382521e-09" sigma-stand="8.291120909205584e-08" bound="2.407005160962362e-13" sigma-canonical="1.6423378482299507e-08" sigma-bias-instability="7.037449130159686e-09" sigma-total="8.342086979974354e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.221077739082525e-09" sigma-stand="1.0028506567150762e-07" bound="1.1495157319512286e-13" sigma-canonical="1.64233143578472e-08" sigma-bias-instability="7.3079197962454835e-09" sigma-total="1.0074324740012436e-07"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.840137371476361e-09" sigma-stand="9.395541634981653e-08" bound="1.34707209382625e-13" sigma-canonical="1.6423314386725986e-08" sigma-bias-instability="6.869599104673036e-09" sigma-total="9.438706933602722e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.2536841428103908e-07" sigma-stand="1.0963063180969616e-05" bound="1.8827830694369065e-09" sigma-canonical="1.2060569412833978e-05" sigma-bias-instability="1.0909319542150914e-07" sigma-total="1.0964322727579585e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="9.299827603316967e-08" sigma-stand="6.0689116653357765e-06" bound="8.635415444583574e-06" sigma-canonical="2.9264461071121693e-06" sigma-bias-instability="8.092532049449762e-08" sigma-total="6.070163621228916e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="3.772250257017449e-08" sigma-stand="5.396155691931006e-07" bound="9.095871255896359e-12" sigma-canonical="8.280302528441888e-08" sigma-bias-instability="3.531808906139022e-08" sigma-total="5.420842343498832e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="9.177595388144725e-08" sigma-stand="7.470742393609544e-06" bound="9.635898715502271e-06" sigma-canonical="9.63219551886116e-06" sigma-bias-instability="6.241425535898016e-08" sigma-total="7.471566788609852e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="1.082726044737047e-07" sigma-stand="3.1165607824830262e-06" bound="9.084260432118755e-06" sigma-bias-instability="7.363316523486557e-08" sigma-total="3.119310165856104e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="9.564346579903067e-08" sigma-stand="9.039577904273016e-06" bound="1.834374822265236e-09" sigma-bias-instability="6.504444186714034e-08" sigma-total="9.040317867165333e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.947314854971518e-09" sigma-stand="9.328996295089064e-08" bound="4.685498732753368e-13" sigma-canonical="1.4611498167442458e-08" sigma-bias-instability="5.476475916776422e-09" sigma-total="9.363962585267916e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.114420185717806e-09" sigma-stand="1.0472695195717239e-07" bound="2.1243957928254005e-13" sigma-canonical="1.4611427017207256e-08" sigma-bias-instability="5.635604475720163e-09" sigma-total="1.0505655923479583e-07"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.08565043240136e-09" sigma-stand="1.0454252907297523e-07" bound="3.181979140795534e-13" sigma-canonical="1.4611426991226097e-08" sigma-bias-instability="5.60483451734777e-09" sigma-total="1.04869393514629e-07"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.1713204894253366e-07" sigma-stand="1.1070530436295572e-05" bound="2.2465046792691837e-09" sigma-canonical="1.2060150765709387e-05" sigma-bias-instability="7.965822531180933e-08" sigma-total="1.1071436649807282e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.0827237299144365e-07" sigma-stand="3.116498550034116e-06" bound="9.08426041153524e-06" sigma-canonical="8.205779394958447e-06" sigma-bias-instability="7.363300781026528e-08" sigma-total="3.1192479765092634e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="3.724297807754902e-08" sigma-stand="4.807731281270497e-07" bound="9.672934547055562e-12" sigma-canonical="7.971717351337402e-08" sigma-bias-instability="3.255563784791268e-08" sigma-total="4.833111934363178e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="9.193004107615354e-08" sigma-stand="7.403437409621592e-06" bound="9.107350334031536e-06" sigma-canonical="7.962527696423196e-06" sigma-bias-instability="5.837104215390826e-08" sigma-total="7.404238231526511e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="9.862007001454397e-08" sigma-stand="4.353921307722212e-06" bound="8.585824727204686e-06" sigma-bias-instability="6.26188805540418e-08" sigma-total="4.355488238561667e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="1.0186455422407426e-07" sigma-stand="9.194900422785033e-06" bound="1.230674163350163e-09" sigma-bias-instability="6.46789680010326e-08" sigma-total="9.195692118663028e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.834701457893692e-09" sigma-stand="8.237944997468454e-08" bound="2.0410581367142712e-13" sigma-canonical="1.4066962834755731e-08" sigma-bias-instability="5.022882628298401e-09" sigma-total="8.273842438149255e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.883784663113608e-09" sigma-stand="9.360377194565743e-08" bound="1.334829693197722e-13" sigma-canonical="1.4066888630372828e-08" sigma-bias-instability="5.0795048312246e-09" sigma-total="9.39259624052209e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.193188468783509e-09" sigma-stand="1.0044914686655581e-07" bound="1.122741272298097e-13" sigma-canonical="1.4066888574378456e-08" sigma-bias-instability="5.303870592739731e-09" sigma-total="1.0077955017211228e-07"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.2474920735578728e-07" sigma-stand="1.1260480809511194e-05" bound="1.5071447376599501e-09" sigma-canonical="1.206007066619621e-05" sigma-bias-instability="7.920959407499067e-08" sigma-total="1.1261450376656609e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="9.86193849930743e-08" sigma-stand="4.354009563868457e-06" bound="8.585824717401515e-06" sigma-canonical="2.925464954731995e-06" sigma-bias-instability="6.261844559919654e-08" sigma-total="4.35557644119394e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="3.7202517970151106e-08" sigma-stand="5.434345787226992e-07" bound="5.40906531535382e-12" sigma-canonical="7.85162291002136e-08" sigma-bias-instability="3.255276940816739e-08" sigma-total="5.456783406833904e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.0850580453124969e-07" sigma-stand="7.912187361860535e-06" bound="9.29236924008135e-06" sigma-canonical="9.632529649074142e-06" sigma-bias-instability="6.896468604613558e-08" sigma-total="7.913231861049187e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="8.843402896241336e-08" sigma-stand="9.021076689618884e-06" bound="8.761481087525202e-06" sigma-bias-instability="5.6207362147973656e-08" sigma-total="9.021685235310714e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="9.432573735719594e-08" sigma-stand="8.81345470760234e-06" bound="1.2093252502235678e-09" sigma-bias-instability="5.995204493756553e-08" sigma-total="8.814163345172248e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.259100055172995e-09" sigma-stand="1.0188933221213664e-07" bound="9.351973015238295e-14" sigma-canonical="1.3855052773538718e-08" sigma-bias-instability="5.358681249909979e-09" sigma-total="1.0222195369329402e-07"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.764377326305484e-09" sigma-stand="1.0224947934172052e-07" bound="3.3122048203660287e-13" sigma-canonical="1.3854977369164283e-08" sigma-bias-instability="4.959409159334822e-09" sigma-total="1.0253184778800512e-07"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.863571257144506e-09" sigma-stand="1.0359200283229825e-07" bound="2.0005762553703964e-13" sigma-canonical="1.3854977380950431e-08" sigma-bias-instability="5.082972501871989e-09" sigma-total="1.0388224645313213e-07"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.1553185219123731e-07" sigma-stand="1.079493052034998e-05" bound="1.4812081350667098e-09" sigma-canonical="1.2060501822921101e-05" sigma-bias-instability="7.343033819137092e-08" sigma-total="1.0795798468043998e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="8.843436266126164e-08" sigma-stand="9.021062667103266e-06" bound="8.7614810782542e-06" sigma-canonical="8.20420892608764e-06" sigma-bias-instability="5.6207574242030115e-08" sigma-total="9.021671218333426e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9566348202774528e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333318795446157" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.39416934116367564" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0034458915176110317" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.002908879060963358" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.003333317029505061" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
