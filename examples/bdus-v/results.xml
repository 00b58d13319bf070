<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="0bdc0272ac2f6956f7eb105e675aec9a65f775bb908adfef3095ad719fd6a765">
    <service-file path="service.xml" sha256="09f2045854fe39b9a91c562d0e530183f9c8ee7548ab78a79a652cc58c77b357"/>
    <raw-files>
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
      <plan-position index="25" name="D001" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="26" name="D002" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="27" name="D003" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="28" name="D004" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="29" name="D005" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="30" name="D006" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="31" name="D007" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="32" name="D008" kind="dynamic" psi-i="0.0" psi-m="0.0" psi-o="0.0" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="33" name="D009" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="34" name="D010" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="35" name="D011" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="36" name="D012" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="37" name="D013" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="38" name="D014" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="39" name="D015" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="40" name="D016" kind="dynamic" psi-i="0.0" psi-m="3.141592653589793" psi-o="0.0" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="41" name="D017" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="42" name="D018" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="43" name="D019" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="44" name="D020" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="45" name="D021" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="46" name="D022" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="47" name="D023" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="48" name="D024" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="1.5707963267948966" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="49" name="D025" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="50" name="D026" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="51" name="D027" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="52" name="D028" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="53" name="D029" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="54" name="D030" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="55" name="D031" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="56" name="D032" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="-1.5707963267948966" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="57" name="D033" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="58" name="D034" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="59" name="D035" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="60" name="D036" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="61" name="D037" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="62" name="D038" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="63" name="D039" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="64" name="D040" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.0" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="65" name="D041" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="66" name="D042" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="67" name="D043" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="68" name="D044" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="69" name="D045" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="70" name="D046" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="71" name="D047" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="72" name="D048" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="3.141592653589793" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="73" name="D049" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="74" name="D050" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="75" name="D051" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="76" name="D052" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="77" name="D053" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="78" name="D054" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="79" name="D055" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="80" name="D056" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="1.5707963267948966" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="81" name="D057" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="82" name="D058" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="83" name="D059" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="84" name="D060" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="85" name="D061" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="86" name="D062" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="87" name="D063" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="88" name="D064" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="-1.5707963267948966" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="89" name="D065" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="90" name="D066" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="91" name="D067" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="92" name="D068" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="93" name="D069" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="94" name="D070" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="95" name="D071" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="96" name="D072" kind="dynamic" psi-i="0.0" psi-m="0.7853981633974483" psi-o="0.0" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="97" name="D073" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="98" name="D074" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="99" name="D075" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="100" name="D076" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="101" name="D077" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="102" name="D078" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="103" name="D079" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="104" name="D080" kind="dynamic" psi-i="0.0" psi-m="1.5707963267948966" psi-o="0.7853981633974483" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="105" name="D081" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="106" name="D082" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="107" name="D083" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="108" name="D084" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="109" name="D085" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="110" name="D086" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="111" name="D087" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="112" name="D088" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="0.7853981633974483" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="113" name="D089" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="114" name="D090" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="115" name="D091" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="116" name="D092" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="117" name="D093" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="118" name="D094" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="119" name="D095" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="120" name="D096" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="-0.7853981633974483" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="121" name="D097" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="122" name="D098" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-0.3490658503988659" total-angle="0.0" duration="18.0"/>
      <plan-position index="123" name="D099" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="124" name="D100" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-1.0471975511965976" total-angle="0.0" duration="6.0"/>
      <plan-position index="125" name="D101" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="126" name="D102" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-2.0943951023931953" total-angle="0.0" duration="3.0"/>
      <plan-position index="127" name="D103" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="3.490658503988659" total-angle="0.0" duration="1.8"/>
      <plan-position index="128" name="D104" kind="dynamic" psi-i="0.0" psi-m="0.9553166181245093" psi-o="2.356194490192345" rate="-3.490658503988659" total-angle="0.0" duration="1.8"/>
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
    <position-quality position="S01" source="pos001.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S02" source="pos002.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S03" source="pos003.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S04" source="pos004.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S05" source="pos005.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S06" source="pos006.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S07" source="pos007.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S08" source="pos008.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S09" source="pos009.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S10" source="pos010.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S11" source="pos011.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S12" source="pos012.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S13" source="pos013.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S14" source="pos014.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S15" source="pos015.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S16" source="pos016.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S17" source="pos017.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S18" source="pos018.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S19" source="pos019.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S20" source="pos020.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S21" source="pos021.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S22" source="pos022.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S23" source="pos023.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="S24" source="pos024.bin" frames="500" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="500"/>
    <position-quality position="D001" source="pos025.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D002" source="pos026.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D003" source="pos027.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D004" source="pos028.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D005" source="pos029.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D006" source="pos030.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D007" source="pos031.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D008" source="pos032.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D009" source="pos033.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D010" source="pos034.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D011" source="pos035.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D012" source="pos036.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D013" source="pos037.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D014" source="pos038.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D015" source="pos039.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D016" source="pos040.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D017" source="pos041.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D018" source="pos042.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D019" source="pos043.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D020" source="pos044.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D021" source="pos045.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D022" source="pos046.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D023" source="pos047.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D024" source="pos048.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D025" source="pos049.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D026" source="pos050.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D027" source="pos051.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D028" source="pos052.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D029" source="pos053.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D030" source="pos054.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D031" source="pos055.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D032" source="pos056.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D033" source="pos057.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D034" source="pos058.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D035" source="pos059.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D036" source="pos060.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D037" source="pos061.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D038" source="pos062.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D039" source="pos063.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D040" source="pos064.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D041" source="pos065.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D042" source="pos066.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D043" source="pos067.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D044" source="pos068.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D045" source="pos069.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D046" source="pos070.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D047" source="pos071.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D048" source="pos072.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D049" source="pos073.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D050" source="pos074.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D051" source="pos075.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D052" source="pos076.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D053" source="pos077.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D054" source="pos078.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D055" source="pos079.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D056" source="pos080.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D057" source="pos081.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D058" source="pos082.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D059" source="pos083.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D060" source="pos084.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D061" source="pos085.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D062" source="pos086.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D063" source="pos087.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D064" source="pos088.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D065" source="pos089.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D066" source="pos090.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D067" source="pos091.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D068" source="pos092.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D069" source="pos093.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D070" source="pos094.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D071" source="pos095.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D072" source="pos096.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D073" source="pos097.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D074" source="pos098.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D075" source="pos099.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D076" source="pos100.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D077" source="pos101.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D078" source="pos102.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D079" source="pos103.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D080" source="pos104.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D081" source="pos105.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D082" source="pos106.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D083" source="pos107.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D084" source="pos108.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D085" source="pos109.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D086" source="pos110.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D087" source="pos111.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D088" source="pos112.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D089" source="pos113.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D090" source="pos114.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D091" source="pos115.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D092" source="pos116.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D093" source="pos117.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D094" source="pos118.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D095" source="pos119.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D096" source="pos120.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D097" source="pos121.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D098" source="pos122.bin" frames="900" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="900"/>
    <position-quality position="D099" source="pos123.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D100" source="pos124.bin" frames="300" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="300"/>
    <position-quality position="D101" source="pos125.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D102" source="pos126.bin" frames="150" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="150"/>
    <position-quality position="D103" source="pos127.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
    <position-quality position="D104" source="pos128.bin" frames="90" bad-checksums="0" resyncs="0" counter-gaps="0" missing-frames="0" nonfinite="0" malformed="0" truncated-bytes="0" samples-kept="90"/>
  </quality>
  <fits>
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.034188230334176" noise-sigma="3.5624526819267235" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417">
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
      <coefficients>-0.2231973095026598 -0.004415778805996018 0.004924018672000828 -0.0015943398952747083 288689.5621981204 -408210.1300313991 41.958053888014646 2.8747518355133135 -8.130941887373801 -0.03528046783399168 5.721581215284882 0.014992112470444453 0.016744123435432846 2.5344434671555507 -10.583154293623101 -0.503614677584587 13.845351066842639 0.5621554146085452 0.1982158395479265 -6.498352703788114 0.005656218047886231 -0.48896981805593276 0.055240222120472575</coefficients>
      <covariance>
        <row>0.000719841841584554 3.550023570635852e-05 1.0734347084280227e-05 1.692959679395037e-05 -7.642940443036184e-09 -1.6547478567781326e-09 -1.6066996212700732e-09 -7.710397109739531e-05 2.8790444450683106e-05 5.892579382662028e-05 -7.509786599739261e-05 -2.430948100043076e-06 -8.195138076516028e-05 1.4633468335097605e-09 -7.709708365195702e-10 1.4896672395772437e-09 3.187454215286703e-09 -2.953315378953079e-09 1.2096826602668065e-10 3.8094221701042574e-10 -2.915787246472035e-10 3.194382054062741e-09 5.066539749655755e-10</row>
        <row>3.550023570635852e-05 1.8565329780728488e-05 -2.6791887773852033e-07 -1.2612983761093616e-06 1.5819151444789666e-08 -1.1944683987036217e-09 -3.111743790228164e-09 2.478273772229538e-06 7.100183377628615e-06 1.612363293426719e-05 2.2330198144406534e-06 -1.467092724223918e-05 -1.900863100089425e-06 -1.0920850562743914e-09 -1.7782546263590233e-10 -3.0074969924575797e-11 -1.4954644173358789e-09 2.600910918064695e-10 -1.6801368344744512e-09 1.0631112473495971e-10 2.2897664748240326e-10 5.014629612237799e-10 2.651075895219163e-10</row>
        <row>1.0734347084280227e-05 -2.679188777385204e-07 1.7304030329351314e-05 -2.1810097673613169e-07 -1.23331441174271e-09 1.679541103603105e-08 -7.380759559061258e-10 -8.125138731738083e-07 2.950211309073599e-05 -7.23609717766315e-06 1.5953789210159844e-07 1.4832825189840463e-05 1.201320470667715e-06 1.0996074291021001e-10 -2.390997150991371e-09 -1.0484862634316e-10 7.110353689941569e-11 -2.4112519568234705e-10 4.885359717717708e-10 -1.2101491939228099e-09 1.0285861209736518e-10 -1.961538983313269e-09 6.462781586293102e-11</row>
        <row>1.692959679395037e-05 -1.2612983761093616e-06 -2.181009767361317e-07 1.901735480856658e-05 -3.286460567795263e-09 -7.454760252291332e-10 1.9140651198379765e-08 -2.4543030735994143e-06 -4.748008580991115e-06 3.0807895933698716e-05 -6.553995084053213e-07 1.644034099033577e-05 -1.2698973176677634e-10 2.8152633370629926e-10 2.553687236578541e-10 -3.019825619657446e-09 3.03452887167702e-10 -3.5955249551337353e-10 6.699904759510503e-10 6.532225560217778e-11 -1.7246788743770043e-09 -3.3828166313743014e-10 -1.3939987551240497e-09</row>
        <row>-7.642940443036184e-09 1.5819151444789666e-08 -1.2333144117427097e-09 -3.2864605677952627e-09 0.00397022977688225 -0.00026386380099457696 -0.0008161368705363424 1.3456408689026272e-08 1.0525975289492639e-08 2.212270895137665e-08 1.2458697659381857e-08 -3.210279328784931e-08 4.759545215739124e-09 -0.0003724414774489314 2.4752679069819896e-05 7.656061743200445e-05 -0.0003724414779649325 -3.0468411917249767e-12 -0.00037244148359651607 2.4752679120389688e-05 7.656060975943206e-05 2.475268283180005e-05 7.656061204145624e-05</row>
        <row>-1.6547478567781326e-09 -1.1944683987036219e-09 1.6795411036031052e-08 -7.454760252291331e-10 -0.0002638638009945771 0.00382295696168446 -0.00010431824776681451 5.680561117213635e-10 5.730588056253279e-08 -1.732108529078764e-08 2.4115845057090416e-09 2.97860776136001e-08 4.847354536719744e-09 2.4752679201818543e-05 -0.00035862603141169656 9.78593805495534e-06 2.4752678658223727e-05 2.5646959480047877e-12 2.4752683879167695e-05 -0.00035862602888056614 9.785945194185231e-06 -0.0003586260331377019 9.785943038897169e-06</row>
        <row>-1.6066996212700732e-09 -3.111743790228166e-09 -7.380759559061259e-10 1.9140651198379772e-08 -0.0008161368705363428 -0.00010431824776681454 0.004448866440274976 -2.0540319777712213e-09 -1.2701862132607064e-08 5.9557828143888313e-08 1.6271541701307951e-09 3.618483760754179e-08 3.854428782657432e-09 7.656061212070331e-05 9.785943133073535e-06 -0.0004173416937913783 7.65606118047949e-05 2.238877681266907e-12 7.656061664177196e-05 9.785943042115286e-06 -0.0004173416854312683 9.785939974313402e-06 -0.0004173416861528641</row>
        <row>-7.710397109739531e-05 2.478273772229539e-06 -8.125138731738086e-07 -2.454303073599413e-06 1.3456408689026272e-08 5.68056111721364e-10 -2.054031977771222e-09 0.00022311383185309692 -4.967158191498809e-05 -0.00013899789962211232 -4.109471913616066e-05 8.824485889643769e-05 -8.547507695321952e-06 -1.210304056934097e-09 1.9128690804025763e-09 -1.162935220106688e-08 -8.012559436559756e-09 5.729742222326001e-09 8.008380160959441e-09 -7.03232943855436e-11 8.664422506104007e-09 -9.669103693059447e-09 1.412351704012445e-10</row>
        <row>2.8790444450683106e-05 7.100183377628615e-06 2.9502113090735998e-05 -4.748008580991115e-06 1.0525975289492639e-08 5.7305880562532764e-08 -1.2701862132607057e-08 -4.967158191498809e-05 0.0007630373827018353 0.000210728895211865 -4.017773504122053e-06 -0.00016093114670603516 -3.4895435424471744e-05 -8.385266690955863e-10 -3.522721933736247e-08 1.1541946330773358e-08 1.1311947515566687e-09 -9.834718269440482e-09 -1.6498592249933466e-08 -4.756716419521018e-09 -1.9587935685250973e-09 6.097752284244959e-09 1.0919761143028e-09</row>
        <row>5.892579382662028e-05 1.612363293426719e-05 -7.236097177663152e-06 3.080789593369871e-05 2.2122708951376645e-08 -1.7321085290787642e-08 5.955782814388833e-08 -0.00013899789962211234 0.000210728895211865 0.0012386024865939196 2.2986303233391267e-05 -0.0002601260067516521 -0.00012302359623751188 -1.7369934287101649e-09 -6.939626545779279e-09 -2.067617093171068e-08 2.5392224974225236e-09 -1.7657853566557245e-08 -2.5355029362331592e-08 1.4730295885551002e-09 -1.9403494669688462e-08 2.9959672333516245e-08 -4.940753968400263e-09</row>
        <row>-7.509786599739261e-05 2.2330198144406534e-06 1.5953789210159878e-07 -6.553995084053212e-07 1.2458697659381857e-08 2.4115845057090395e-09 1.627154170130794e-09 -4.109471913616066e-05 -4.017773504122051e-06 2.2986303233391267e-05 0.0002054174080652635 -5.4392743362350425e-05 -1.986508095497624e-05 -1.1218481119273576e-09 -6.25973824208833e-11 3.242519531370161e-10 -7.229627393977292e-09 4.262338652892288e-09 3.5672981118703577e-10 -2.2286378033599273e-10 -3.383525887005435e-09 -1.7891466219239088e-09 -1.6635708214698427e-10</row>
        <row>-2.430948100043076e-06 -1.467092724223918e-05 1.4832825189840463e-05 1.6440340990335772e-05 -3.210279328784932e-08 2.978607761360012e-08 3.6184837607541793e-08 8.824485889643769e-05 -0.00016093114670603519 -0.0002601260067516521 -5.4392743362350425e-05 0.0010752258012854108 -1.5750248919323877e-05 2.7038511443926604e-09 3.941138410272255e-09 -4.327710017849831e-08 1.3673399775847224e-09 -5.3281654511487376e-09 5.0436999065288816e-08 -2.482925866862447e-09 2.6427032673769374e-09 -4.8293803340286224e-08 -3.0496172331883056e-09</row>
        <row>-8.195138076516028e-05 -1.900863100089425e-06 1.201320470667715e-06 -1.2698973176631312e-10 4.759545215739123e-09 4.847354536719746e-09 3.854428782657432e-09 -8.547507695321955e-06 -3.489543542447174e-05 -0.00012302359623751185 -1.986508095497624e-05 -1.5750248919323877e-05 0.00022703690410917813 -4.86307419902414e-10 9.636085394978907e-10 3.9329438922758433e-10 1.1427240642556716e-09 7.131358086864265e-09 -4.558159793465869e-09 -4.2949725136785695e-10 -1.4617839536793712e-09 -6.477806011935349e-09 -3.6155911482865427e-10</row>
        <row>1.4633468335097605e-09 -1.0920850562743914e-09 1.0996074291021001e-10 2.815263337062992e-10 -0.0003724414774489314 2.4752679201818532e-05 7.65606121207033e-05 -1.210304056934097e-09 -8.385266690955864e-10 -1.7369934287101657e-09 -1.1218481119273572e-09 2.7038511443926587e-09 -4.863074199024142e-10 6.005040818503771e-05 -2.321880953178333e-06 -5.741002464049971e-05 9.82201336515553e-06 2.511419589388237e-05 6.0050406099261216e-05 -2.321881071561316e-06 1.7932564293515673e-05 -2.7436077274692477e-05 -7.181632117347438e-06</row>
        <row>-7.709708365195702e-10 -1.7782546263590226e-10 -2.390997150991372e-09 2.553687236578538e-10 2.475267906981989e-05 -0.0003586260314116965 9.785943133073521e-06 1.912869080402577e-09 -3.5227219337362485e-08 -6.939626545779281e-09 -6.259738242088386e-11 3.941138410272264e-09 9.636085394978915e-10 -2.3218809531783326e-06 0.0002596680561564052 0.00022510981191613724 -2.321882252482161e-06 -0.00022602776936551505 -0.00022834964757207786 8.526079724688656e-06 -9.179474764119362e-07 5.875446779611513e-05 -9.179529046150376e-07</row>
        <row>1.4896672395772437e-09 -3.0074969924579105e-11 -1.0484862634315922e-10 -3.0198256196574478e-09 7.656061743200443e-05 9.785938054955899e-06 -0.00041734169379137776 -1.1629352201066847e-08 1.154194633077334e-08 -2.0676170931710746e-08 3.2425195313701464e-10 -4.327710017849817e-08 3.9329438922760657e-10 -5.741002464049971e-05 0.0002251098119161373 0.005313129139011465 0.00044487389297458374 -0.0032899596589571873 -0.0043770517145962995 -2.6032148646490344e-05 -0.0022336867294597846 0.0027490864938521813 -1.1080397067160516e-05</row>
        <row>3.187454215286703e-09 -1.4954644173358793e-09 7.11035368994153e-11 3.0345288716770197e-10 -0.0003724414779649324 2.4752678658223717e-05 7.656061180479496e-05 -8.012559436559752e-09 1.1311947515566641e-09 2.5392224974225183e-09 -7.22962739397729e-09 1.3673399775847317e-09 1.1427240642556735e-09 9.822013365155533e-06 -2.321882252482139e-06 0.00044487389297458374 0.00026096398656648407 -0.00022602775845382875 -0.00039200512137556223 -2.3218808853797907e-06 -0.00023320939632311732 0.00022370588034261905 -7.1816318403449926e-06</row>
        <row>-2.953315378953079e-09 2.600910918064693e-10 -2.4112519568234415e-10 -3.595524955133731e-10 -3.0468414602299963e-12 2.5646961128303564e-12 2.2388769195613877e-12 5.729742222325982e-09 -9.834718269440457e-09 -1.7657853566557298e-08 4.262338652892295e-09 -5.3281654511488195e-09 7.131358086864256e-09 2.511419589388237e-05 -0.0002260277693655151 -0.003289959658957187 -0.0002260277584538287 0.0026369906037544966 0.0028379041362328384 2.511419638867072e-05 0.0013059381749834572 -0.001757993710037688 2.5114195733506104e-05</row>
        <row>1.2096826602668065e-10 -1.680136834474452e-09 4.885359717717728e-10 6.699904759510485e-10 -0.0003724414835965166 2.4752683879167667e-05 7.656061664177062e-05 8.008380160959426e-09 -1.649859224993342e-08 -2.53550293623315e-08 3.567298111870453e-10 5.043699906528869e-08 -4.5581597934658735e-09 6.00504060992612e-05 -0.00022834964757207786 -0.0043770517145962995 -0.0003920051213755621 0.0028379041362328384 0.003952750782334566 2.279231483586492e-05 0.0018387117577386024 -0.0023002708007948116 1.7932562891007724e-05</row>
        <row>3.8094221701042574e-10 1.0631112473495969e-10 -1.2101491939228103e-09 6.53222556021777e-11 2.4752679120389688e-05 -0.00035862602888056614 9.785943042115274e-06 -7.03232943855437e-11 -4.756716419521019e-09 1.4730295885550994e-09 -2.2286378033599273e-10 -2.482925866862448e-09 -4.2949725136785695e-10 -2.3218810715613162e-06 8.526079724688654e-06 -2.6032148646490337e-05 -2.321880885379791e-06 2.511419638867072e-05 2.2792314835864923e-05 5.87544746057788e-05 -9.179538175953689e-07 8.526080594988477e-06 -9.179530007383071e-07</row>
        <row>-2.915787246472035e-10 2.2897664748240367e-10 1.0285861209736613e-10 -1.7246788743770074e-09 7.656060975943188e-05 9.785945194185072e-06 -0.00041734168543126876 8.664422506104012e-09 -1.9587935685251155e-09 -1.940349466968857e-08 -3.383525887005428e-09 2.642703267376913e-09 -1.4617839536793845e-09 1.7932564293515676e-05 -9.179474764119202e-07 -0.0022336867294597846 -0.0002332093963231174 0.0013059381749834572 0.0018387117577386026 -9.179538175953681e-07 0.0013450861993572559 -0.0013068561424853453 3.914799364173157e-05</row>
        <row>3.194382054062741e-09 5.0146296122378e-10 -1.9615389833132697e-09 -3.382816631374287e-10 2.475268283180041e-05 -0.00035862603313770186 9.785939974313846e-06 -9.669103693059446e-09 6.097752284244951e-09 2.995967233351627e-08 -1.7891466219239142e-09 -4.829380334028611e-08 -6.477806011935341e-09 -2.743607727469248e-05 5.875446779611521e-05 0.0027490864938521813 0.000223705880342619 -0.0017579937100376884 -0.0023002708007948116 8.526080594988475e-06 -0.0013068561424853453 0.0017916340073149614 -2.6032148901646036e-05</row>
        <row>5.066539749655755e-10 2.651075895219163e-10 6.462781586293102e-11 -1.3939987551240499e-09 7.656061204145625e-05 9.78594303889717e-06 -0.0004173416861528641 1.4123517040124429e-10 1.0919761143028006e-09 -4.940753968400262e-09 -1.663570821469842e-10 -3.049617233188307e-09 -3.615591148286544e-10 -7.181632117347438e-06 -9.179529046150377e-07 -1.1080397067160512e-05 -7.1816318403449926e-06 2.5114195733506104e-05 1.7932562891007724e-05 -9.179530007383071e-07 3.914799364173157e-05 -2.603214890164604e-05 6.426219243297606e-05</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="29.98264194389902" rms-held-out="31.887904092107338" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="27.954754649373214" rms-held-out="35.112975652556884" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.033249748102507" rms-held-out="4.399337687742713" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.3059171599989199" rms="3.4027467300376317" flagged="false"/>
        <position-residual position="S02" samples="500" mean="0.20424793724513635" rms="3.68140478891807" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.041360596943501804" rms="3.588184317866004" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.31502980048276186" rms="3.7051720304450413" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.23352256176731956" rms="3.5829201479874384" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.3553647381380074" rms="3.546574135290544" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.01303400093902951" rms="3.5466116061926667" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.3581466818247201" rms="3.5421277568295104" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.02738382946328244" rms="3.500749330374294" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.46983060783878017" rms="3.3912004954089863" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.023720833030358435" rms="3.5672716013670245" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.5072740450322151" rms="3.2975553000311235" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.20188455900166957" rms="3.719852332440537" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.2542251852810615" rms="3.8240405914204403" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.09177835698215375" rms="3.4913497772079993" flagged="false"/>
        <position-residual position="S16" samples="500" mean="0.15366862232616185" rms="3.4360672352978807" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.16118731856303903" rms="3.484233251615846" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.050372159806723715" rms="3.7181314331910844" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.03714972504998215" rms="3.5242820690278593" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.19040974373262287" rms="3.609786679363245" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.28154433442707294" rms="3.4472643084405323" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.13123324065195163" rms="3.4934707904105924" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.07920729046497499" rms="3.6092129051723747" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.1000151440429633" rms="3.4597021590070334" flagged="false"/>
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
        <position-residual position="D017" samples="900" mean="-0.381789994018618" rms="3.624021595229368" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.13021262554684654" rms="3.56267462959249" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-1.080943638982717" rms="3.5731033920978814" flagged="false"/>
        <position-residual position="D020" samples="300" mean="0.7415845908690244" rms="3.5139309346821497" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-3.2377622491912916" rms="4.868231298032643" flagged="false"/>
        <position-residual position="D022" samples="150" mean="3.5029733668779954" rms="4.99159314856051" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.882739089196548" rms="11.477217684064358" flagged="true"/>
        <position-residual position="D024" samples="90" mean="10.992363436846063" rms="11.5253517911701" flagged="true"/>
        <position-residual position="D025" samples="900" mean="-1.7599449794506654" rms="4.0557661909641345" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.6701266464660875" rms="3.8479817305369663" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-5.139604966447223" rms="6.1020798733417045" flagged="false"/>
        <position-residual position="D028" samples="300" mean="4.857422873436008" rms="6.045907791588432" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-8.054059820133261" rms="8.797227716871562" flagged="true"/>
        <position-residual position="D030" samples="150" mean="8.804316703346558" rms="9.520821300153335" flagged="true"/>
        <position-residual position="D031" samples="90" mean="-9.15159100620076" rms="9.951976159651563" flagged="true"/>
        <position-residual position="D032" samples="90" mean="8.316271144663915" rms="8.973459431838306" flagged="true"/>
        <position-residual position="D033" samples="900" mean="-0.8821632875331478" rms="3.5835590899826517" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.998118000494415" rms="3.6775366482062055" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.73183101228755" rms="4.506454515246107" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.4751227191824583" rms="4.551679100097915" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.992714169859241" rms="6.234291129838436" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.249101564613397" rms="6.404933585236047" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.74321411522746" rms="10.450832498391415" flagged="true"/>
        <position-residual position="D040" samples="90" mean="10.156075239228613" rms="10.715843097657705" flagged="true"/>
        <position-residual position="D041" samples="900" mean="-1.059968403138427" rms="3.613823634967853" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.289753127422328" rms="3.7815098370904296" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.635169249930499" rms="5.064154615101018" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.4012188076977736" rms="4.981819161009507" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.687795569808458" rms="7.585967580835314" flagged="true"/>
        <position-residual position="D046" samples="150" mean="6.690405607248792" rms="7.5998885200880615" flagged="true"/>
        <position-residual position="D047" samples="90" mean="-9.629560618615528" rms="10.326686732215256" flagged="true"/>
        <position-residual position="D048" samples="90" mean="8.971178212811566" rms="9.731879087210586" flagged="true"/>
        <position-residual position="D049" samples="900" mean="-0.6792758539922943" rms="3.592457065238892" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.96168571151793" rms="3.721687213369619" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7604374844231643" rms="3.973362433771783" flagged="false"/>
        <position-residual position="D052" samples="300" mean="2.012616124775377" rms="4.152217634879682" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-2.7095912142831367" rms="4.572001648173987" flagged="false"/>
        <position-residual position="D054" samples="150" mean="2.6443228305724915" rms="4.726294008679824" flagged="false"/>
        <position-residual position="D055" samples="90" mean="1.5559270674712025" rms="3.8193788147815795" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.7274896323215216" rms="3.513431375683512" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.06098984499112703" rms="3.502300967257229" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.10615251213312149" rms="3.6714404427026404" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.6438182933488861" rms="3.5746756254302348" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.5818270311574452" rms="3.773518843901143" flagged="false"/>
        <position-residual position="D061" samples="150" mean="0.7381581491790712" rms="3.471468528232139" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.5107723756227642" rms="3.4104982878132337" flagged="false"/>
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
      <flagged-positions>
        <item>D023</item>
        <item>D024</item>
        <item>D029</item>
        <item>D030</item>
        <item>D031</item>
        <item>D032</item>
        <item>D039</item>
        <item>D040</item>
        <item>D045</item>
        <item>D046</item>
        <item>D047</item>
        <item>D048</item>
      </flagged-positions>
      <parameters>
        <physical-parameter name="mu" value="4.4641499800900635e-07" sigma="5.366218661800012e-08" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000913048805656e-06" sigma="2.5679657666426333e-13" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="0.00010278542998687357" sigma="1.633954116398755e-07" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552489934778394" sigma="1.2120669853679773e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="1.3140761525666736e-08" sigma="8.480259762517846e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.1763793943984647e-09" sigma="8.857194021990612e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.3318690746757937e-09" sigma="8.318786825866909e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.1022848579050315" noise-sigma="3.5527352456245485" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417">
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
      <coefficients>0.23599944206040258 0.0019625426339791633 -0.0038805767153621135 0.013501363141419276 288652.61495744454 -47.594279076437395 408290.8445445646 -2.3844745168743047 0.006359533809506474 -6.732817178585217 0.029378167662841997 0.01464127441057383 -4.822542964107752 2.2803223289705348 0.10027104035044063 7.680213023771716 -0.9844986013078799 1.1496650863700455 12.338335406626483 0.09753745485171024 0.39111754131132603 -1.047215384177582 5.585875347395441</coefficients>
      <covariance>
        <row>0.000735328397659736 3.631378375165425e-05 1.0977899260561815e-05 1.7311724532252558e-05 -7.79728070516946e-09 -1.6877694648729362e-09 -1.6381416517447863e-09 -7.881516989806001e-05 2.9478189132669817e-05 6.033036661519819e-05 -7.676167526843888e-05 -2.4968676415810786e-06 -8.377996682513219e-05 1.4959432452485355e-09 -7.901653093790411e-10 1.5194910746493242e-09 3.257233032968796e-09 -3.0193078732572245e-09 1.224067915699047e-10 3.8945459569350045e-10 -2.9859893215843803e-10 3.265912472714802e-09 5.180846053039484e-10</row>
        <row>3.631378375165425e-05 1.897346543327152e-05 -2.730401805417463e-07 -1.2896289800075312e-06 1.628006634162434e-08 -1.2279915678500178e-09 -3.2037177649043337e-09 2.530681935141716e-06 7.264912756599492e-06 1.6492726887766535e-05 2.2797777062572414e-06 -1.5007889333310832e-05 -1.949067168999214e-06 -1.1266139022184933e-09 -1.8140675760348094e-10 -2.8591857498258027e-11 -1.5391777456356422e-09 2.659350274679942e-10 -1.7283113025933185e-09 1.0936620594485091e-10 2.3619579232490054e-10 5.138085705688862e-10 2.731733907557633e-10</row>
        <row>1.0977899260561815e-05 -2.7304018054174637e-07 1.7677362273967342e-05 -2.2203545763000689e-07 -1.26764538693306e-09 1.7270599004432518e-08 -7.565161385771701e-10 -8.321935643590107e-07 3.0167010604572292e-05 -7.397035209706856e-06 1.6183746690569307e-07 1.5167236867138609e-05 1.226953704681621e-06 1.1309217403907342e-10 -2.45443186094173e-09 -1.0706841884408702e-10 7.338159254984516e-11 -2.4665159726430435e-10 5.002332056900528e-10 -1.2467974857096696e-09 1.0535705420966064e-10 -2.01518109975084e-09 6.628359798078595e-11</row>
        <row>1.7311724532252558e-05 -1.2896289800075312e-06 -2.2203545763000694e-07 1.9430766070545692e-05 -3.3819224132551774e-09 -7.64099703569238e-10 1.968544791751364e-08 -2.512330852082098e-06 -4.854734098599504e-06 3.1506302923951635e-05 -6.725138463149423e-07 1.681521018722481e-05 -2.0889288613253146e-09 2.899217916019601e-10 2.613414504154534e-10 -3.0992309585594906e-09 3.1243806074146754e-10 -3.6787744572207855e-10 6.872939842541915e-10 6.699538084203314e-11 -1.774585150474217e-09 -3.4581359395847053e-10 -1.4363389227373966e-09</row>
        <row>-7.79728070516946e-09 1.628006634162434e-08 -1.2676453869330593e-09 -3.381922413255177e-09 0.004073621514278926 -0.0002707352765468185 -0.0008373905041701643 1.3798840812624408e-08 1.0798820052797188e-08 2.2693122341727385e-08 1.2775463774475121e-08 -3.2929794945064595e-08 4.877821829256892e-09 -0.00038221356417770136 2.540213768760969e-05 7.85694081940036e-05 -0.00038221356470571986 -3.1350657232539084e-12 -0.00038221357049671536 2.5402137738724518e-05 7.856940030233863e-05 2.5402141553982693e-05 7.856940264941079e-05</row>
        <row>-1.6877694648729362e-09 -1.227991567850018e-09 1.7270599004432524e-08 -7.640997035692379e-10 -0.0002707352765468187 0.003922513456999714 -0.00010703487765516556 5.816389971955913e-10 5.8770460635453875e-08 -1.7761240493129936e-08 2.4724283611359614e-09 3.0548555547579316e-08 4.970458159761136e-09 2.5402137822417794e-05 -0.00036803562967984316 1.0042700629302786e-05 2.540213726404725e-05 2.6373517189005916e-12 2.5402142628500317e-05 -0.00036803562708302825 1.0042707966812065e-05 -0.00036803563145554384 1.0042705751687774e-05</row>
        <row>-1.6381416517447863e-09 -3.2037177649043354e-09 -7.565161385771702e-10 1.9685447917513646e-08 -0.0008373905041701647 -0.00010703487765516559 0.004564722714744321 -2.108376290804732e-09 -1.3025297903476974e-08 6.108049510498317e-08 1.6671758167141487e-09 3.7114160574122646e-08 3.952001916675877e-09 7.85694027308602e-05 1.0042705847403734e-05 -0.0004282918684547218 7.856940240594511e-05 2.303189231860786e-12 7.856940737725366e-05 1.0042705754983529e-05 -0.0004282918598654362 1.0042702603041427e-05 -0.00042829186060934043</row>
        <row>-7.881516989806001e-05 2.5306819351417166e-06 -8.32193564359011e-07 -2.512330852082097e-06 1.3798840812624408e-08 5.816389971955917e-10 -2.108376290804733e-09 0.0002299638113163546 -5.121957835853085e-05 -0.00014331593180042282 -4.2454831005129324e-05 9.102037465356019e-05 -8.890501963608023e-06 -1.241508963517537e-09 1.9735130733744423e-09 -1.1992108772792414e-08 -8.254016771845314e-09 5.905779986204863e-09 8.266513658650758e-09 -7.204271797966456e-11 8.934953883370998e-09 -9.969790996406068e-09 1.4508701332716783e-10</row>
        <row>2.9478189132669817e-05 7.26491275659949e-06 3.0167010604572292e-05 -4.854734098599504e-06 1.0798820052797188e-08 5.877046063545385e-08 -1.3025297903476964e-08 -5.121957835853085e-05 0.0007863503371972407 0.00021737624568894393 -4.155749093950233e-06 -0.00016605789173373232 -3.599441334289726e-05 -8.606681420456616e-10 -3.629012421060334e-08 1.1898472206948319e-08 1.172588293610876e-09 -1.0141445084644356e-08 -1.701460078047242e-08 -4.880423092232992e-09 -2.0272062501419497e-09 6.322649788875778e-09 1.120183194007667e-09</row>
        <row>6.033036661519819e-05 1.6492726887766535e-05 -7.397035209706858e-06 3.1506302923951635e-05 2.2693122341727372e-08 -1.7761240493129942e-08 6.108049510498319e-08 -0.00014331593180042285 0.00021737624568894393 0.0012765867415699805 2.3685425176438383e-05 -0.0002682669291956701 -0.0001268388466364348 -1.7827357795748188e-09 -7.16938650353549e-09 -2.1275850911916422e-08 2.6303140751399948e-09 -1.821001471819246e-08 -2.6141098455239572e-08 1.5110683612763126e-09 -1.9981055308634142e-08 3.0891364919546245e-08 -5.069208957807435e-09</row>
        <row>-7.676167526843888e-05 2.2797777062572414e-06 1.6183746690569344e-07 -6.725138463149422e-07 1.2775463774475121e-08 2.4724283611359597e-09 1.6671758167141475e-09 -4.2454831005129324e-05 -4.155749093950231e-06 2.3685425176438383e-05 0.000211719402029303 -5.60687621391782e-05 -2.0560701559213033e-05 -1.150752267178456e-09 -6.27385864973056e-11 3.3921733105754885e-10 -7.447009828971472e-09 4.392711907928713e-09 3.739649534657581e-10 -2.2856354315789665e-10 -3.488986717535274e-09 -1.8412743933885263e-09 -1.7051858208289634e-10</row>
        <row>-2.4968676415810786e-06 -1.5007889333310832e-05 1.5167236867138609e-05 1.681521018722481e-05 -3.2929794945064615e-08 3.0548555547579336e-08 3.711416057412265e-08 9.102037465356022e-05 -0.00016605789173373237 -0.0002682669291956701 -5.60687621391782e-05 0.0011083783571313414 -1.6256624181463333e-05 2.7745562556308215e-09 4.0830141171857604e-09 -4.460880989614083e-08 1.3941706570958702e-09 -5.490171510017374e-09 5.199685124792112e-08 -2.547588965876125e-09 2.7432529906608345e-09 -4.9785813137927904e-08 -3.129154139231316e-09</row>
        <row>-8.377996682513219e-05 -1.949067168999214e-06 1.226953704681621e-06 -2.088928861324838e-09 4.87782182925689e-09 4.970458159761138e-09 3.952001916675877e-09 -8.890501963608027e-06 -3.599441334289725e-05 -0.00012683884663643478 -2.0560701559213033e-05 -1.6256624181463333e-05 0.00023401284168973727 -4.985534112551203e-10 9.96814819200664e-10 4.1124085793391306e-10 1.1839843757443772e-09 7.352309793959564e-09 -4.699468806679706e-09 -4.4056498602736086e-10 -1.5059811084042784e-09 -6.67489017126633e-09 -3.7082468537200634e-10</row>
        <row>1.4959432452485355e-09 -1.1266139022184933e-09 1.1309217403907342e-10 2.8992179160196004e-10 -0.00038221356417770136 2.5402137822417783e-05 7.856940273086018e-05 -1.241508963517537e-09 -8.606681420456617e-10 -1.7827357795748197e-09 -1.1507522671784557e-09 2.77455625563082e-09 -4.985534112551205e-10 6.17616280284486e-05 -2.383264636200483e-06 -5.917510471418592e-05 9.958014235817388e-06 2.5901805335567884e-05 6.176162588083373e-05 -2.383264758015138e-06 1.8530312581505158e-05 -2.828507041165384e-05 -7.37149328620391e-06</row>
        <row>-7.901653093790411e-10 -1.8140675760348087e-10 -2.454431860941731e-09 2.6134145041545306e-10 2.5402137687609684e-05 -0.0003680356296798431 1.004270584740372e-05 1.973513073374443e-09 -3.6290124210603356e-08 -7.169386503535492e-09 -6.27385864973062e-11 4.083014117185769e-09 9.968148192006647e-10 -2.383264636200483e-06 0.0002676458912963313 0.00023217402897888234 -2.3832659736803888e-06 -0.00023311625452779192 -0.00023549951633625515 8.627819931989223e-06 -9.422152845078318e-07 6.043142677742197e-05 -9.422208713339291e-07</row>
        <row>1.5194910746493242e-09 -2.8591857498261452e-11 -1.0706841884408621e-10 -3.0992309585594923e-09 7.856940819400357e-05 1.0042700629303362e-05 -0.00042829186845472125 -1.199210877279238e-08 1.1898472206948299e-08 -2.1275850911916488e-08 3.3921733105754735e-10 -4.460880989614068e-08 4.112408579339361e-10 -5.917510471418592e-05 0.0002321740289788824 0.005479562079572325 0.0004588610017386487 -0.0033931364957966188 -0.004514285618625827 -2.684402605212934e-05 -0.002303930426361013 0.002835305459706099 -1.1620658453402307e-05</row>
        <row>3.257233032968796e-09 -1.5391777456356426e-09 7.338159254984475e-11 3.124380607414675e-10 -0.00038221356470571975 2.5402137264047237e-05 7.85694024059452e-05 -8.254016771845309e-09 1.1725882936108713e-09 2.630314075139989e-09 -7.44700982897147e-09 1.3941706570958797e-09 1.183984375744379e-09 9.958014235817391e-06 -2.3832659736803663e-06 0.0004588610017386487 0.00026897608227498097 -0.0002331162433017663 -0.00040447087159557873 -2.3832645665528763e-06 -0.00024048774250672985 0.00023073298159039982 -7.3714930012099015e-06</row>
        <row>-3.0193078732572245e-09 2.6593502746799405e-10 -2.4665159726430135e-10 -3.6787744572207813e-10 -3.1350660009001e-12 2.6373518893375964e-12 2.3031884442232326e-12 5.905779986204842e-09 -1.0141445084644332e-08 -1.8210014718192513e-08 4.39271190792872e-09 -5.490171510017459e-09 7.352309793959555e-09 2.5901805335567884e-05 -0.00023311625452779197 -0.0033931364957966183 -0.00023311624330176625 0.0027196895962043263 0.0029269040032105648 2.5901805845812925e-05 0.0013468938656458422 -0.001813126370920404 2.59018051715131e-05</row>
        <row>1.224067915699047e-10 -1.7283113025933194e-09 5.002332056900549e-10 6.872939842541894e-10 -0.00038221357049671596 2.540214262850029e-05 7.856940737725228e-05 8.266513658650741e-09 -1.701460078047238e-08 -2.6141098455239473e-08 3.739649534657679e-10 5.1996851247920986e-08 -4.69946880667971e-09 6.176162588083371e-05 -0.00023549951633625515 -0.004514285618625827 -0.0004044708715955786 0.0029269040032105648 0.004076541466034728 2.351854059306208e-05 0.001896411190332537 -0.0023723984483159334 1.853031113956368e-05</row>
        <row>3.8945459569350045e-10 1.0936620594485089e-10 -1.24679748570967e-09 6.699538084203306e-11 2.5402137738724518e-05 -0.00036803562708302825 1.0042705754983515e-05 -7.204271797966468e-11 -4.880423092232993e-09 1.5110683612763117e-09 -2.285635431578967e-10 -2.547588965876126e-09 -4.4056498602736086e-10 -2.383264758015138e-06 8.627819931989223e-06 -2.6844026052129332e-05 -2.3832645665528767e-06 2.5901805845812925e-05 2.3518540593062083e-05 6.043143378804661e-05 -9.422218104184447e-07 8.627820827225736e-06 -9.422209702901646e-07</row>
        <row>-2.9859893215843803e-10 2.3619579232490095e-10 1.0535705420966165e-10 -1.7745851504742202e-09 7.856940030233846e-05 1.00427079668119e-05 -0.0004282918598654367 8.934953883371005e-09 -2.0272062501419687e-09 -1.9981055308634258e-08 -3.488986717535267e-09 2.7432529906608093e-09 -1.505981108404292e-09 1.853031258150516e-05 -9.422152845078151e-07 -0.002303930426361013 -0.00024048774250672993 0.0013468938656458422 0.0018964111903325372 -9.422218104184439e-07 0.0013870768483817927 -0.0013478361015392733 4.0182951110341766e-05</row>
        <row>3.265912472714802e-09 5.138085705688864e-10 -2.0151810997508404e-09 -3.4581359395846914e-10 2.540214155398306e-05 -0.0003680356314555438 1.0042702603041886e-05 -9.969790996406066e-09 6.3226497888757705e-09 3.089136491954628e-08 -1.8412743933885318e-09 -4.97858131379278e-08 -6.674890171266321e-09 -2.8285070411653844e-05 6.0431426777422055e-05 0.002835305459706099 0.00023073298159039977 -0.0018131263709204046 -0.0023723984483159334 8.627820827225734e-06 -0.0013478361015392733 0.0018476560184810076 -2.6844026314276796e-05</row>
        <row>5.180846053039484e-10 2.731733907557633e-10 6.628359798078596e-11 -1.4363389227373968e-09 7.85694026494108e-05 1.0042705751687776e-05 -0.00042829186060934043 1.4508701332716763e-10 1.1201831940076674e-09 -5.069208957807435e-09 -1.7051858208289626e-10 -3.129154139231317e-09 -3.708246853720065e-10 -7.37149328620391e-06 -9.422208713339293e-07 -1.1620658453402304e-05 -7.3714930012099015e-06 2.59018051715131e-05 1.853031113956368e-05 -9.422209702901646e-07 4.018295111034176e-05 -2.68440263142768e-05 6.608475942794345e-05</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="26.641258000709072" rms-held-out="28.18417891530914" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="24.80743027069153" rms-held-out="30.55699882335278" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.101330534202638" rms-held-out="4.499289245584524" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.023354782973285637" rms="3.476105499821281" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.16477113460301496" rms="3.383880838149943" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.33919697017707273" rms="3.860084271693738" flagged="false"/>
        <position-residual position="S04" samples="500" mean="-0.15667712858337524" rms="3.6541898859557267" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.0666463997831599" rms="3.63706169078888" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.1413217382760621" rms="3.411895050219068" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.21680414596358816" rms="3.475446451566618" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.010772267680646763" rms="3.560715102581359" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.027432086487243268" rms="3.7337161808805224" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.05529921758184031" rms="3.3834322814953994" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.30787275044359497" rms="3.726918516746206" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.0068585618362178025" rms="3.5280338773700093" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.022126125892160786" rms="3.5562527420653036" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.049300349560475354" rms="3.6368137874335527" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.280569037239923" rms="3.4920542642773658" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.2028574300024495" rms="3.626239806867054" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.07539182687716384" rms="3.591207029337054" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.1026924179855655" rms="3.506093229324019" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.44391297671829477" rms="3.4040568048872104" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.10278642404582783" rms="3.451690172794789" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.1260858310174271" rms="3.585540633821263" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.5106912672305626" rms="3.559677172220193" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.17939070122866596" rms="3.6932501978186263" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.11078527314596798" rms="3.4014022662346264" flagged="false"/>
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
        <position-residual position="D017" samples="900" mean="-0.7987477126961728" rms="3.606811688872247" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.7346990286556121" rms="3.572417859700467" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.6048577709483425" rms="4.259773798658611" flagged="false"/>
        <position-residual position="D020" samples="300" mean="1.7512782267253542" rms="4.051260642061357" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-4.7750281656373375" rms="5.989550699035086" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.108031968298761" rms="6.199312199840701" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.142559743697802" rms="10.753295143464458" flagged="true"/>
        <position-residual position="D024" samples="90" mean="9.71709444267745" rms="10.325994438152014" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.382635135726428" rms="3.7573864820761043" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.299478623869577" rms="3.821491544832557" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.841582051085979" rms="4.988538249017178" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.7689634540836963" rms="5.150953220238926" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-7.101386336392721" rms="7.769817480606657" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.835583202024566" rms="7.637241410021438" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-8.945391985983719" rms="9.602986804895421" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.150558837118979" rms="10.014988582437656" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-1.1215669609664474" rms="3.585000771066657" flagged="false"/>
        <position-residual position="D034" samples="900" mean="1.292690782691352" rms="3.740536407938581" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.5412101217661984" rms="4.318563232077234" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.602160408801865" rms="4.306612512169015" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-5.9406207877909765" rms="6.789255224594922" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.549318727222271" rms="6.712466127308114" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.96592545742169" rms="10.534534605174043" flagged="true"/>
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
      <flagged-positions>
        <item>D023</item>
        <item>D039</item>
      </flagged-positions>
      <parameters>
        <physical-parameter name="mu" value="-4.7197835527787396e-07" sigma="5.423151980802413e-08" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9999130131717603e-06" sigma="2.4036734631349653e-13" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57067975724773" sigma="1.5339499715950787e-07" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554025292247761" sigma="1.4179245128731297e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-2.4314527682473684e-08" sigma="8.499661855999929e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="3.27067929548817e-09" sigma="8.741357341835012e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.4241678961555209e-08" sigma="8.697774556753595e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.011496300686348" noise-sigma="3.525014612384052" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417">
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
      <coefficients>-0.2655182331526831 0.00048595703224929104 -0.006861785868336943 0.0008233188470266646 288622.37746672635 408268.8599056856 -33.781519618991226 1.8965296546215231 5.403911164673497 -0.00804310547215291 3.828325932459209 -0.05699262313672969 -0.010537001761956226 -2.621814257897682 -11.05768961096568 -0.61959822025274 -16.981858246596467 0.7211710707788772 0.3072559812168055 -7.906054442930033 0.07925487559168634 -0.8143331691628589 0.10950074677112616</coefficients>
      <covariance>
        <row>0.0007147388191086553 3.5232161000774315e-05 1.0654093461487308e-05 1.6803680713722215e-05 -7.592083311032225e-09 -1.6438668056599857e-09 -1.5963390616064896e-09 -7.654010874490514e-05 2.8563823596258125e-05 5.8462968749543566e-05 -7.454961911380277e-05 -2.4092267502196344e-06 -8.134883777769091e-05 1.452605890143844e-09 -7.64646007039123e-10 1.4798398964319059e-09 3.1644611835729574e-09 -2.9315699902404554e-09 1.2049425307353665e-10 3.78137277065598e-10 -2.8926547459074234e-10 3.1708118469540806e-09 5.028874329889583e-10</row>
        <row>3.5232161000774315e-05 1.843084375310351e-05 -2.6623134158239414e-07 -1.251963072136916e-06 1.5667273966891707e-08 -1.183422076668759e-09 -3.08143716442371e-09 2.46100459811729e-06 7.045902895948355e-06 1.6002011656348345e-05 2.2176124784450103e-06 -1.4559893832621392e-05 -1.8849792298549939e-06 -1.0807073506008897e-09 -1.766453791735976e-10 -3.05636748379886e-11 -1.481060304779988e-09 2.581654386861958e-10 -1.6642627180872055e-09 1.053044355779847e-10 2.2659784497723753e-10 4.973949217151312e-10 2.624498026787578e-10</row>
        <row>1.0654093461487308e-05 -2.662313415823942e-07 1.7181012578012803e-05 -2.1680451389862482e-07 -1.2220019070666942e-09 1.6638830394650398e-08 -7.319996748935371e-10 -8.06029157918247e-07 2.928302067659278e-05 -7.1830659943090865e-06 1.587801521719887e-07 1.472263217486858e-05 1.1928739852988627e-06 1.0892889545782983e-10 -2.3700945856271085e-09 -1.041171757243736e-10 7.035288781197142e-11 -2.3930417418817737e-10 4.846815804338221e-10 -1.1980731031648817e-09 1.0203534279256422e-10 -1.9438632053993926e-09 6.408221403114959e-11</row>
        <row>1.6803680713722215e-05 -1.251963072136916e-06 -2.1680451389862485e-07 1.8881130398734756e-05 -3.255004643017165e-09 -7.393392799971984e-10 1.8961133564566312e-08 -2.4351821627664266e-06 -4.7128411291403885e-06 3.0577761709453916e-05 -6.497601105567007e-07 1.6316816694297314e-05 5.194948336768638e-10 2.7875992068786994e-10 2.534006321894562e-10 -2.993660523482651e-09 3.0049215513185207e-10 -3.568093156986024e-10 6.642887439872642e-10 6.477093898520196e-11 -1.7082341046440735e-09 -3.357997935674565e-10 -1.380047116947342e-09</row>
        <row>-7.592083311032225e-09 1.5667273966891707e-08 -1.2220019070666938e-09 -3.2550046430171645e-09 0.003936160849149313 -0.00026159956006099254 -0.0008091335206888109 1.3343572832254257e-08 1.0436069376724486e-08 2.1934750289852276e-08 1.235431908760149e-08 -3.183028544143804e-08 4.7205715269328945e-09 -0.0003692214472516908 2.4538673973550707e-05 7.589869464180534e-05 -0.000369221447763732 -3.0177700564039826e-12 -0.0003692214533427873 2.4538674023940903e-05 7.58986870414268e-05 2.4538677701132057e-05 7.589868930201683e-05</row>
        <row>-1.6438668056599857e-09 -1.1834220766687592e-09 1.6638830394650404e-08 -7.393392799971983e-10 -0.00026159956006099265 0.0037901517963043006 -0.00010342308274034552 5.635803735697662e-10 5.682328230159039e-08 -1.7176048403339427e-08 2.3915356607459266e-09 2.953483117665288e-08 4.806790285236387e-09 2.4538674104623604e-05 -0.0003555254458962067 9.701331433476442e-06 2.4538673565897585e-05 2.5407549226350988e-12 2.453867873955342e-05 -0.0003555254433867202 9.701338507370686e-06 -0.0003555254476058368 9.70133637179944e-06</row>
        <row>-1.5963390616064896e-09 -3.0814371644237117e-09 -7.319996748935372e-10 1.896113356456632e-08 -0.0008091335206888114 -0.00010342308274034554 0.004410690284794002 -2.036124816908536e-09 -1.2595285822144866e-08 5.9056089494697756e-08 1.613966514912562e-09 3.587861355341325e-08 3.822277160726591e-09 7.589868938053821e-05 9.70133646546849e-06 -0.0004137334682342702 7.589868906759759e-05 2.2176861854593663e-12 7.589869386031069e-05 9.701336374991977e-06 -0.00041373345994967655 9.701333334915393e-06 -0.00041373346066392135</row>
        <row>-7.654010874490514e-05 2.4610045981172905e-06 -8.060291579182473e-07 -2.4351821627664258e-06 1.3343572832254257e-08 5.635803735697667e-10 -2.0361248169085363e-09 0.00022085667416156423 -4.916149687053657e-05 -0.00013757505162733543 -4.064654451273959e-05 8.733029020717919e-05 -8.434486604533844e-06 -1.2000216326894446e-09 1.892886092728537e-09 -1.1509819173206543e-08 -7.932996091232939e-09 5.6717354801349204e-09 7.923321802334946e-09 -6.975672185619658e-11 8.575278884247262e-09 -9.570023299733381e-09 1.3996593785340137e-10</row>
        <row>2.8563823596258125e-05 7.045902895948355e-06 2.928302067659278e-05 -4.7128411291403885e-06 1.0436069376724486e-08 5.6823282301590365e-08 -1.2595285822144859e-08 -4.916149687053657e-05 0.000755355459736386 0.0002085385064175435 -3.972308745359648e-06 -0.00015924181726587207 -3.4533307848074746e-05 -8.312307645984716e-10 -3.4876978300455446e-08 1.142446639846769e-08 1.1175550388643036e-09 -9.73364777808349e-09 -1.632856070022593e-08 -4.715953455295582e-09 -1.9362506964861178e-09 6.023645619384602e-09 1.0826815131652316e-09</row>
        <row>5.8462968749543566e-05 1.6002011656348345e-05 -7.183065994309088e-06 3.0577761709453916e-05 2.1934750289852263e-08 -1.717604840333943e-08 5.905608949469777e-08 -0.00013757505162733546 0.0002085385064175435 0.0012260861785179271 2.2755933422863747e-05 -0.000257443466488685 -0.00012176642140520129 -1.7219207267208018e-09 -6.863917639112131e-09 -2.0478568546617422e-08 2.509206632939763e-09 -1.747590925605762e-08 -2.5096009330424877e-08 1.4604953161700972e-09 -1.9213180896411424e-08 2.9652667458832795e-08 -4.898426371812365e-09</row>
        <row>-7.454961911380277e-05 2.2176124784450103e-06 1.5878015217198905e-07 -6.497601105567006e-07 1.235431908760149e-08 2.391535660745925e-09 1.613966514912561e-09 -4.064654451273959e-05 -3.972308745359647e-06 2.2755933422863747e-05 0.0002033408187522264 -5.38404732871536e-05 -1.963586488131301e-05 -1.1123238152937375e-09 -6.255085383362519e-11 3.1932066566948267e-10 -7.157997042706447e-09 4.21937896272766e-09 3.5105060672113254e-10 -2.2098563404922208e-10 -3.348775166063471e-09 -1.7719698404554483e-09 -1.6498581357033521e-10</row>
        <row>-2.4092267502196344e-06 -1.4559893832621392e-05 1.472263217486858e-05 1.6316816694297318e-05 -3.183028544143805e-08 2.95348311766529e-08 3.5878613553413257e-08 8.733029020717919e-05 -0.0001592418172658721 -0.000257443466488685 -5.38404732871536e-05 0.0010643016011731346 -1.5583391657361172e-05 2.6805528868551127e-09 3.894388511996041e-09 -4.2838284434861594e-08 1.3584989182863001e-09 -5.274782339007795e-09 4.992300739997539e-08 -2.4616185312594804e-09 2.6095708204098924e-09 -4.780216662682556e-08 -3.0234087839223403e-09</row>
        <row>-8.134883777769091e-05 -1.8849792298549939e-06 1.1928739852988627e-06 5.194948336773204e-10 4.720571526932893e-09 4.806790285236388e-09 3.822277160726591e-09 -8.434486604533847e-06 -3.453330784807474e-05 -0.00012176642140520127 -1.963586488131301e-05 -1.5583391657361172e-05 0.00022473824157302467 -4.82272205823238e-10 9.526666366731696e-10 3.873807934141049e-10 1.1291282527745851e-09 7.058551613822629e-09 -4.511596628164521e-09 -4.2585028825672067e-10 -1.447220413997788e-09 -6.412864207584067e-09 -3.5850598832943706e-10</row>
        <row>1.452605890143844e-09 -1.0807073506008897e-09 1.0892889545782983e-10 2.787599206878699e-10 -0.0003692214472516908 2.4538674104623594e-05 7.58986893805382e-05 -1.2000216326894446e-09 -8.312307645984717e-10 -1.7219207267208027e-09 -1.112323815293737e-09 2.680552886855111e-09 -4.822722058232382e-10 5.948653889868785e-05 -2.301654227972626e-06 -5.682840770487795e-05 9.777199302147585e-06 2.4854668296937026e-05 5.948653683328791e-05 -2.3016543452248277e-06 1.773559842623491e-05 -2.7156322948503672e-05 -7.119070382687292e-06</row>
        <row>-7.64646007039123e-10 -1.7664537917359756e-10 -2.3700945856271097e-09 2.5340063218945587e-10 2.45386739735507e-05 -0.00035552544589620666 9.701336465468477e-06 1.8928860927285374e-09 -3.487697830045546e-08 -6.863917639112132e-09 -6.255085383362576e-11 3.894388511996049e-09 9.526666366731705e-10 -2.3016542279726255e-06 0.00025703925529000087 0.00022278206013770366 -2.3016555146969376e-06 -0.00022369202093135268 -0.00022599367243944044 8.492554997690803e-06 -9.09950916715064e-07 5.820188791126371e-05 -9.099562926498165e-07</row>
        <row>1.4798398964319059e-09 -3.056367483799188e-11 -1.0411717572437282e-10 -2.9936605234826525e-09 7.589869464180531e-05 9.701331433476995e-06 -0.00041373346823426967 -1.150981917320651e-08 1.1424466398467671e-08 -2.0478568546617485e-08 3.193206656694812e-10 -4.2838284434861455e-08 3.8738079341412694e-10 -5.682840770487795e-05 0.00022278206013770372 0.005258287311539374 0.0004402649579699671 -0.0032559615437643893 -0.0043318313509907135 -2.5764624438491016e-05 -0.00221054051397217 0.0027206762186131063 -1.0902373884764896e-05</row>
        <row>3.1644611835729574e-09 -1.4810603047799884e-09 7.035288781197104e-11 3.00492155131852e-10 -0.0003692214477637319 2.4538673565897574e-05 7.589868906759767e-05 -7.932996091232934e-09 1.117555038864299e-09 2.5092066329397577e-09 -7.157997042706445e-09 1.3584989182863092e-09 1.129128252774587e-09 9.777199302147588e-06 -2.301655514696916e-06 0.0004402649579699671 0.0002583238963953043 -0.00022369201012324529 -0.00038789749387963186 -2.3016541607833743e-06 -0.00023081108620290482 0.00022139035870993607 -7.119070108318171e-06</row>
        <row>-2.9315699902404554e-09 2.5816543868619565e-10 -2.393041741881745e-10 -3.56809315698602e-10 -3.0177703218968664e-12 2.5407550856116256e-12 2.2176854322987907e-12 5.671735480134901e-09 -9.733647778083467e-09 -1.7475909256057674e-08 4.219378962727666e-09 -5.274782339007877e-09 7.0585516138226205e-09 2.4854668296937026e-05 -0.00022369202093135273 -0.003255961543764389 -0.00022369201012324523 0.0026097402057217167 0.002808577517755851 2.4854668786632194e-05 0.001292442740042887 -0.0017398267782631357 2.485466813777288e-05</row>
        <row>1.2049425307353665e-10 -1.6642627180872064e-09 4.84681580433824e-10 6.642887439872624e-10 -0.0003692214533427878 2.4538678739553393e-05 7.589869386030938e-05 7.923321802334932e-09 -1.632856070022589e-08 -2.509600933042478e-08 3.5105060672114194e-10 4.9923007399975266e-08 -4.511596628164525e-09 5.94865368332879e-05 -0.00022599367243944044 -0.0043318313509907135 -0.00038789749387963175 0.002808577517755851 0.0039119601353913664 2.2553013964608416e-05 0.001819699041164043 -0.0022765037989741915 1.773559703672083e-05</row>
        <row>3.78137277065598e-10 1.0530443557798467e-10 -1.198073103164882e-09 6.477093898520189e-11 2.4538674023940903e-05 -0.0003555254433867202 9.701336374991965e-06 -6.97567218561967e-11 -4.715953455295583e-09 1.4604953161700964e-09 -2.2098563404922208e-10 -2.4616185312594812e-09 -4.2585028825672067e-10 -2.301654345224828e-06 8.492554997690803e-06 -2.576462443849101e-05 -2.3016541607833747e-06 2.4854668786632194e-05 2.255301396460842e-05 5.8201894654708105e-05 -9.099571970284781e-07 8.492555859773659e-06 -9.099563878395865e-07</row>
        <row>-2.8926547459074234e-10 2.2659784497723794e-10 1.0203534279256518e-10 -1.7082341046440766e-09 7.589868704142662e-05 9.701338507370528e-06 -0.000413733459949677 8.575278884247267e-09 -1.936250696486136e-09 -1.9213180896411536e-08 -3.3487751660634643e-09 2.6095708204098685e-09 -1.447220413997801e-09 1.7735598426234912e-05 -9.09950916715048e-07 -0.00221054051397217 -0.0002308110862029049 0.001292442740042887 0.0018196990411640432 -9.099571970284774e-07 0.0013312497321201545 -0.0012933527107928248 3.88069616396339e-05</row>
        <row>3.1708118469540806e-09 4.973949217151314e-10 -1.9438632053993935e-09 -3.3579979356745515e-10 2.453867770113241e-05 -0.00035552544760583676 9.701333334915831e-06 -9.57002329973338e-09 6.023645619384595e-09 2.965266745883282e-08 -1.7719698404554537e-09 -4.780216662682545e-08 -6.412864207584061e-09 -2.7156322948503676e-05 5.820188791126379e-05 0.0027206762186131063 0.00022139035870993607 -0.001739826778263136 -0.0022765037989741915 8.492555859773657e-06 -0.0012933527107928248 0.0017731740230074414 -2.5764624691342833e-05</row>
        <row>5.028874329889583e-10 2.624498026787578e-10 6.40822140311496e-11 -1.3800471169473423e-09 7.589868930201684e-05 9.701336371799442e-06 -0.00041373346066392135 1.3996593785340116e-10 1.0826815131652322e-09 -4.898426371812365e-09 -1.6498581357033514e-10 -3.0234087839223415e-09 -3.585059883294372e-10 -7.119070382687292e-06 -9.099562926498166e-07 -1.0902373884764892e-05 -7.119070108318171e-06 2.485466813777288e-05 1.773559703672083e-05 -9.099563878395865e-07 3.88069616396339e-05 -2.5764624691342836e-05 6.366163280603263e-05</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="35.19999599259761" rms-held-out="37.27862735466739" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="34.346771758064875" rms-held-out="41.73073458834855" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.010563097327166" rms-held-out="4.385738666842019" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.21950898982938227" rms="3.5958960213854834" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.10889621678703776" rms="3.5709766711686215" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.1587365890743726" rms="3.5735491188328417" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.03114178276645685" rms="3.3630542384317663" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.16152746276848973" rms="3.6747891260898795" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.05610531640256322" rms="3.479612594316878" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.19029986344391503" rms="3.349822986073557" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.23193262968359107" rms="3.328872593643671" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.03711905809393734" rms="3.442112988336352" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.07967879732733962" rms="3.597331331799107" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.054295741828156" rms="3.703086284112306" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.12490639633037759" rms="3.4029113429303814" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.2672593364650879" rms="3.5719058712300575" flagged="false"/>
        <position-residual position="S14" samples="500" mean="-0.16128476443559947" rms="3.4734387536329216" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.07208259926354543" rms="3.372182068203998" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.11005716486866035" rms="3.444620237346771" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.03504752834668601" rms="3.6455688622275684" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.21861689407462492" rms="3.5915703176152394" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.16177576115080505" rms="3.5898935077375085" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.17865486661555252" rms="3.3297774041766557" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.0911877788142661" rms="3.6041941139462885" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.03158044030309526" rms="3.8057058903979617" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.009988931608665652" rms="3.7406544586147863" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.07161841340792918" rms="3.474716275775487" flagged="false"/>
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
        <position-residual position="D023" samples="90" mean="-9.346043213503435" rms="9.801497792056237" flagged="true"/>
        <position-residual position="D024" samples="90" mean="8.940096074482426" rms="9.538076158092279" flagged="true"/>
        <position-residual position="D025" samples="900" mean="-0.7463003775628749" rms="3.526839946538641" flagged="false"/>
        <position-residual position="D026" samples="900" mean="0.4174479909706861" rms="3.7253288004330805" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-2.245788058382459" rms="4.293740255287243" flagged="false"/>
        <position-residual position="D028" samples="300" mean="2.356185379147064" rms="4.091616865192749" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-4.296124008717015" rms="5.482984885454537" flagged="false"/>
        <position-residual position="D030" samples="150" mean="5.031072425772436" rms="6.091083251802217" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-10.220123942475766" rms="10.859020742764534" flagged="true"/>
        <position-residual position="D032" samples="90" mean="9.93351446185261" rms="10.762656362128006" flagged="true"/>
        <position-residual position="D033" samples="900" mean="-0.43243133222692975" rms="3.5283043627796307" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.516266073943406" rms="3.619910019604295" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.975986636392527" rms="3.9940003896579594" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.6436585336304574" rms="3.916845659121631" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.605700232813746" rms="6.07803472169732" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.615905863270044" rms="5.89286575787541" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.489370774023826" rms="11.180261015437292" flagged="true"/>
        <position-residual position="D040" samples="90" mean="9.874718093096277" rms="10.517387474092468" flagged="true"/>
        <position-residual position="D041" samples="900" mean="-1.0961857429858064" rms="3.5839908883834606" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.6273372993942434" rms="3.816671042908192" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.9731973488098085" rms="5.057082188412102" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.273818826818385" rms="5.423972685663107" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.284150399238115" rms="8.021838179465778" flagged="true"/>
        <position-residual position="D046" samples="150" mean="7.754232862647115" rms="8.442632801849266" flagged="true"/>
        <position-residual position="D047" samples="90" mean="-9.000581335531237" rms="9.819005519821804" flagged="true"/>
        <position-residual position="D048" samples="90" mean="8.83531206063033" rms="9.523852698545063" flagged="true"/>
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
      <flagged-positions>
        <item>D023</item>
        <item>D024</item>
        <item>D031</item>
        <item>D032</item>
        <item>D039</item>
        <item>D040</item>
        <item>D045</item>
        <item>D046</item>
        <item>D047</item>
        <item>D048</item>
      </flagged-positions>
      <parameters>
        <physical-parameter name="mu" value="5.310509749389464e-07" sigma="5.347066017535653e-08" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000546427015878e-06" sigma="2.397550157871682e-13" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="3.1416753969064146" sigma="1.626695185055545e-07" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554265263162465" sigma="1.2859695233919824e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="1.0645474603054468e-08" sigma="8.330084545113284e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-7.3267337813308425e-09" sigma="8.40881859075052e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-4.999578738132502e-09" sigma="8.825265947415081e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="4.71238898038469" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="3.9562258180812733" noise-sigma="3.5538395734504102" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417">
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
      <coefficients>0.14553323302117205 0.004358165439585765 0.007612197706106072 0.002480856056379117 288729.02809922583 32.537416885067046 -408247.40660669433 -3.34169844859497 0.001771391908187476 9.501878266770488 -0.019796903783893597 0.002181121742530729 -6.690315696400566 2.2069196464215364 -0.0005015407808351621 -9.78302493419364 0.21540444829786048 0.27285600372496494 13.28459934361739 0.013396533738004878 -0.3906273906629349 -0.20932577951176023 -6.108159413945348</coefficients>
      <covariance>
        <row>0.0007024298838137282 3.4585541429563945e-05 1.0460514723630094e-05 1.6499960145874583e-05 -7.469411472905151e-09 -1.617620761323198e-09 -1.571348488055112e-09 -7.518002357090747e-05 2.8017194329627896e-05 5.734659429626361e-05 -7.322719981276605e-05 -2.356832959920264e-06 -7.989545153841786e-05 1.4266977979255635e-09 -7.493899666838316e-10 1.4561354876294146e-09 3.1089999856387168e-09 -2.8791182160437165e-09 1.193508924873815e-10 3.713715172732194e-10 -2.8368571369404913e-10 3.1139584516263585e-09 4.93802205225457e-10</row>
        <row>3.4585541429563945e-05 1.810645172466823e-05 -2.6216085718776116e-07 -1.2294455047348506e-06 1.5300932243524438e-08 -1.156777384466007e-09 -3.008334939654674e-09 2.4193498439498495e-06 6.9149736398192e-06 1.570865052626127e-05 2.1804486402034067e-06 -1.4292071564345031e-05 -1.8466659494663565e-06 -1.0532633321586253e-09 -1.7379891493623134e-10 -3.174247371373756e-11 -1.4463163289757118e-09 2.5352059540559704e-10 -1.625972964828704e-09 1.0287621352843799e-10 2.208599658568172e-10 4.875824556079064e-10 2.560389890022252e-10</row>
        <row>1.0460514723630094e-05 -2.6216085718776126e-07 1.6884283032237793e-05 -2.1367733245772027e-07 -1.1947151591171637e-09 1.626114423075532e-08 -7.173431551209928e-10 -7.903874591282237e-07 2.875455066454895e-05 -7.0551501547058885e-06 1.569524173720737e-07 1.4456837011776934e-05 1.1725003258909762e-06 1.0643998940547195e-10 -2.319675774857248e-09 -1.0235285303510492e-10 6.854225674181919e-11 -2.349117115156593e-10 4.753844523486118e-10 -1.168944518986184e-09 1.0004954542424878e-10 -1.9012276873986455e-09 6.276617482577487e-11</row>
        <row>1.6499960145874583e-05 -1.2294455047348506e-06 -2.136773324577203e-07 1.8552545240795745e-05 -3.179130208882421e-09 -7.245369152539325e-10 1.8528121374370333e-08 -2.389060858121015e-06 -4.628014167988936e-06 3.002265788838394e-05 -6.36157391080378e-07 1.601886531852546e-05 2.0788719915862436e-09 2.720870912022634e-10 2.486534239117304e-10 -2.930548029402489e-09 2.933506112278199e-10 -3.5019252672660784e-10 6.505356691884122e-10 6.344111521949768e-11 -1.668567885743682e-09 -3.298133076972619e-10 -1.3463945488102437e-09</row>
        <row>-7.469411472905151e-09 1.5300932243524438e-08 -1.1947151591171633e-09 -3.1791302088824205e-09 0.0038539836239826885 -0.00025613801344322905 -0.0007922408300279066 1.3071402904233356e-08 1.0219208473579116e-08 2.1481377604595352e-08 1.2102548868620598e-08 -3.1172972747896464e-08 4.626563590266692e-09 -0.00036145445356652883 2.4022475015932338e-05 7.430207913927153e-05 -0.0003614544540690185 -2.947647942439913e-12 -0.00036145445952137086 2.4022475065889332e-05 7.430207171303088e-05 2.402247866054077e-05 7.430207392191985e-05</row>
        <row>-1.617620761323198e-09 -1.1567773844660072e-09 1.6261144230755325e-08 -7.245369152539324e-10 -0.0002561380134432292 0.003711022876157297 -0.00010126386662065798 5.527845027764783e-10 5.565921320421921e-08 -1.682620678076982e-08 2.343176098044698e-09 2.8928802857148053e-08 4.708945772664874e-09 2.4022475144772243e-05 -0.00034804656320133276 9.497252883122278e-06 2.4022474617790183e-05 2.483007081319193e-12 2.402247967738294e-05 -0.00034804656074405315 9.497259799421241e-06 -0.00034804656487146424 9.497257711408682e-06</row>
        <row>-1.571348488055112e-09 -3.008334939654676e-09 -7.173431551209929e-10 1.852812137437034e-08 -0.000792240830027907 -0.000101263866620658 0.004318606068068773 -1.992931183054155e-09 -1.233821446577774e-08 5.784585211145698e-08 1.5821567403055148e-09 3.513997442614692e-08 3.744724644381075e-09 7.43020739986908e-05 9.497257803854039e-06 -0.0004050301134829033 7.43020736929088e-05 2.1665704492599488e-12 7.430207837885332e-05 9.497257714539512e-06 -0.00040503010538046164 9.49725474133877e-06 -0.0004050301060769754</row>
        <row>-7.518002357090747e-05 2.4193498439498495e-06 -7.90387459128224e-07 -2.389060858121014e-06 1.3071402904233356e-08 5.527845027764787e-10 -1.9929311830541555e-09 0.0002154122129414264 -4.793112725395794e-05 -0.00013414301816384557 -3.9565508231482274e-05 8.512427076046562e-05 -8.16186987591011e-06 -1.1752195285834617e-09 1.8446853835525985e-09 -1.1221495084396714e-08 -7.741082362829606e-09 5.531818158651094e-09 7.71815362258532e-09 -6.839009949923998e-11 8.360256693266833e-09 -9.331032749288735e-09 1.3690443824617795e-10</row>
        <row>2.8017194329627896e-05 6.914973639819198e-06 2.8754550664548956e-05 -4.628014167988936e-06 1.0219208473579116e-08 5.565921320421918e-08 -1.2338214465777733e-08 -4.793112725395794e-05 0.0007368259915302566 0.00020325509760102872 -3.8626437818112886e-06 -0.00015516700731373284 -3.3659824549219725e-05 -8.136324066063024e-10 -3.403216637158825e-08 1.114109455520568e-08 1.0846548622014239e-09 -9.4898569376129e-09 -1.591842977226493e-08 -4.617629630258548e-09 -1.8818753229501144e-09 5.844893880195309e-09 1.0602621245509702e-09</row>
        <row>5.734659429626361e-05 1.570865052626127e-05 -7.05515015470589e-06 3.002265788838394e-05 2.1481377604595346e-08 -1.6826206780769825e-08 5.7845852111456996e-08 -0.0001341430181638456 0.00020325509760102872 0.0011958957517725249 2.2200261347132118e-05 -0.0002509729454045932 -0.00011873400605951023 -1.6855640548889556e-09 -6.681301152938129e-09 -2.0001934358991633e-08 2.4368057498387087e-09 -1.7037043710041097e-08 -2.4471230421868695e-08 1.4302615579445235e-09 -1.875412747619543e-08 2.8912144924285238e-08 -4.7963285170506285e-09</row>
        <row>-7.322719981276605e-05 2.1804486402034067e-06 1.5695241737207404e-07 -6.361573910803779e-07 1.2102548868620598e-08 2.343176098044696e-09 1.5821567403055138e-09 -3.9565508231482274e-05 -3.862643781811287e-06 2.2200261347132118e-05 0.00019833190421010335 -5.2508349697060086e-05 -1.90829757195264e-05 -1.0893503811090736e-09 -6.243862282295863e-11 3.0742597019337413e-10 -6.9852183878778835e-09 4.115756443127961e-09 3.3735187021201087e-10 -2.164553813945548e-10 -3.2649533962110147e-09 -1.7305379454032631e-09 -1.6167819416210065e-10</row>
        <row>-2.356832959920264e-06 -1.4292071564345031e-05 1.4456837011776934e-05 1.601886531852546e-05 -3.1172972747896484e-08 2.8928802857148066e-08 3.513997442614693e-08 8.512427076046565e-05 -0.00015516700731373287 -0.0002509729454045932 -5.2508349697060086e-05 0.0010379514776990735 -1.5180917388300481e-05 2.6243554576122194e-09 3.781623679851148e-09 -4.177982258792092e-08 1.3371735121457511e-09 -5.146017616475593e-09 4.868321467314435e-08 -2.4102233793700074e-09 2.5296524685299854e-09 -4.6616295993651045e-08 -2.9601917184050416e-09</row>
        <row>-7.989545153841786e-05 -1.8466659494663565e-06 1.1725003258909762e-06 2.078871991586687e-09 4.62656359026669e-09 4.708945772664876e-09 3.744724644381075e-09 -8.161869875910114e-06 -3.365982454921972e-05 -0.00011873400605951021 -1.90829757195264e-05 -1.5180917388300481e-05 0.00021919366704762985 -4.725389175149188e-10 9.262738127126701e-10 3.7311668453113373e-10 1.0963339696623509e-09 6.882936050702166e-09 -4.399282212241763e-09 -4.1705349514636773e-10 -1.4120918860611872e-09 -6.256218911297196e-09 -3.511415809211642e-10</row>
        <row>1.4266977979255635e-09 -1.0532633321586253e-09 1.0643998940547195e-10 2.7208709120226334e-10 -0.00036145445356652883 2.4022475144772233e-05 7.430207399869077e-05 -1.1752195285834617e-09 -8.136324066063025e-10 -1.6855640548889565e-09 -1.0893503811090732e-09 2.6243554576122177e-09 -4.72538917514919e-10 5.8126436999615855e-05 -2.2528656026116395e-06 -5.542549692782106e-05 9.66910387351234e-06 2.422866509723811e-05 5.812643498336594e-05 -2.2528657171363e-06 1.7260499575089624e-05 -2.6481531113704353e-05 -6.968166022083925e-06</row>
        <row>-7.493899666838316e-10 -1.7379891493623129e-10 -2.319675774857249e-09 2.4865342391173003e-10 2.402247501593233e-05 -0.0003480465632013327 9.497257803854027e-06 1.8446853835525991e-09 -3.403216637158826e-08 -6.68130115293813e-09 -6.243862282295919e-11 3.781623679851156e-09 9.262738127126707e-10 -2.2528656026116395e-06 0.0002506983583175414 0.0002171673198227801 -2.252866858993061e-06 -0.00021805799198534694 -0.00022031085493255038 8.41169043216212e-06 -8.906625172702846e-07 5.686901703326186e-05 -8.906677671292211e-07</row>
        <row>1.4561354876294146e-09 -3.1742473713740745e-11 -1.0235285303510417e-10 -2.9305480294024907e-09 7.430207913927152e-05 9.497252883122816e-06 -0.0004050301134829028 -1.1221495084396683e-08 1.1141094555205664e-08 -2.0001934358991696e-08 3.0742597019337273e-10 -4.177982258792079e-08 3.7311668453115513e-10 -5.542549692782106e-05 0.00021716731982278015 0.005126004040400024 0.0004291478047498339 -0.003173955124620817 -0.004222755889876624 -2.5119332715469492e-05 -0.002154709823414746 0.00265214815680651 -1.0472966441734045e-05</row>
        <row>3.1089999856387168e-09 -1.4463163289757122e-09 6.854225674181882e-11 2.9335061122781986e-10 -0.0003614544540690184 2.4022474617790173e-05 7.430207369290887e-05 -7.741082362829603e-09 1.0846548622014195e-09 2.4368057498387038e-09 -6.985218387877882e-09 1.33717351214576e-09 1.0963339696623527e-09 9.669103873512343e-06 -2.25286685899304e-06 0.0004291478047498339 0.0002519557686350791 -0.0002180579814270809 -0.00037798953809423927 -2.252865536892051e-06 -0.00022502615301354733 0.00021580511857327008 -6.96816575406661e-06</row>
        <row>-2.8791182160437165e-09 2.535205954055969e-10 -2.349117115156565e-10 -3.501925267266075e-10 -2.947648200667263e-12 2.4830072398356696e-12 2.1665697167105238e-12 5.531818158651075e-09 -9.489856937612877e-09 -1.7037043710041143e-08 4.1157564431279675e-09 -5.146017616475673e-09 6.882936050702158e-09 2.422866509723811e-05 -0.000218057991985347 -0.0031739551246208167 -0.00021805798142708084 0.002544009868900613 0.0027378391561364117 2.4228665574648078e-05 0.0012598905739011697 -0.0016960065543122444 2.4228664940997702e-05</row>
        <row>1.193508924873815e-10 -1.6259729648287047e-09 4.753844523486137e-10 6.505356691884104e-10 -0.0003614544595213714 2.4022479677382912e-05 7.430207837885204e-05 7.718153622585306e-09 -1.5918429772264894e-08 -2.4471230421868603e-08 3.373518702120201e-10 4.8683214673144225e-08 -4.399282212241767e-09 5.812643498336593e-05 -0.00022031085493255038 -0.004222755889876624 -0.00037798953809423916 0.0027378391561364117 0.0038135695372246165 2.1975799391435844e-05 0.0017738387105066086 -0.0022191757176368847 1.7260498216917873e-05</row>
        <row>3.713715172732194e-10 1.0287621352843796e-10 -1.1689445189861845e-09 6.34411152194976e-11 2.4022475065889332e-05 -0.00034804656074405315 9.4972577145395e-06 -6.839009949924008e-11 -4.6176296302585495e-09 1.4302615579445229e-09 -2.1645538139455485e-10 -2.4102233793700082e-09 -4.1705349514636773e-10 -2.2528657171363004e-06 8.41169043216212e-06 -2.5119332715469485e-05 -2.2528655368920515e-06 2.4228665574648078e-05 2.1975799391435847e-05 5.686902361697961e-05 -8.906686507599053e-07 8.41169127442494e-06 -8.906678600673094e-07</row>
        <row>-2.8368571369404913e-10 2.208599658568176e-10 1.0004954542424974e-10 -1.6685678857436852e-09 7.430207171303072e-05 9.497259799421089e-06 -0.0004050301053804621 8.360256693266838e-09 -1.881875322950132e-09 -1.8754127476195535e-08 -3.264953396211008e-09 2.529652468529962e-09 -1.4120918860612e-09 1.7260499575089627e-05 -8.90662517270269e-07 -0.002154709823414746 -0.0002250261530135474 0.0012598905739011697 0.0017738387105066089 -8.906686507599046e-07 0.0012978749663345379 -0.0012607812557879306 3.7984362705934264e-05</row>
        <row>3.1139584516263585e-09 4.875824556079065e-10 -1.901227687398646e-09 -3.298133076972606e-10 2.402247866054111e-05 -0.0003480465648714642 9.497254741339197e-06 -9.331032749288733e-09 5.8448938801953015e-09 2.8912144924285264e-08 -1.7305379454032683e-09 -4.661629599365094e-08 -6.256218911297188e-09 -2.6481531113704356e-05 5.686901703326194e-05 0.00265214815680651 0.00021580511857327008 -0.0016960065543122449 -0.0022191757176368847 8.411691274424938e-06 -0.0012607812557879306 0.001728646930787137 -2.5119332962764153e-05</row>
        <row>4.93802205225457e-10 2.560389890022252e-10 6.276617482577488e-11 -1.346394548810244e-09 7.430207392191986e-05 9.497257711408683e-06 -0.0004050301060769754 1.3690443824617774e-10 1.0602621245509709e-09 -4.7963285170506285e-09 -1.6167819416210058e-10 -2.9601917184050424e-09 -3.5114158092116435e-10 -6.968166022083925e-06 -8.906677671292212e-07 -1.0472966441734041e-05 -6.96816575406661e-06 2.4228664940997702e-05 1.7260498216917873e-05 -8.906678600673094e-07 3.798436270593426e-05 -2.5119332962764156e-05 6.22130306053358e-05</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="21.172323000376636" rms-held-out="22.62606502058386" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="18.522341555702944" rms-held-out="23.068737311663828" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="3.9553054724195054" rms-held-out="4.314965368965501" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.1607888315947973" rms="3.3862659447192884" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.008684971355435778" rms="3.613595913868545" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.052511547157749305" rms="3.6804094150766584" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.0919853276468352" rms="3.6901026138174378" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.1998552978280293" rms="3.365567729235284" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.130948230671585" rms="3.4260898177245758" flagged="false"/>
        <position-residual position="S07" samples="500" mean="-0.013577919377596004" rms="3.606363869591452" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.11761852965634034" rms="3.4658093020993697" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.08698892817495718" rms="3.5409777002439613" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.08091556501258523" rms="3.7144328407795033" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.031435118303006604" rms="3.4523447346206284" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.20536176641756043" rms="3.62760216328998" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.2825015729566598" rms="3.468149814919043" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.013849121655372443" rms="3.3802058810330795" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.09807752646116263" rms="3.339550149525641" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.12042820979635849" rms="3.5701544719682303" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.3297713035918264" rms="3.5483394866715683" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.2773518517666318" rms="3.483852472433122" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.07980469693203673" rms="3.5955484685444614" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.02731844723760446" rms="3.339656014855343" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.07873824375753813" rms="3.5597892790206047" flagged="false"/>
        <position-residual position="S22" samples="500" mean="0.23228543440113114" rms="3.407030455254976" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.07083766275293613" rms="3.4825108721243523" flagged="false"/>
        <position-residual position="S24" samples="500" mean="0.13361513541846648" rms="3.485463671366103" flagged="false"/>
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
        <position-residual position="D017" samples="900" mean="-1.1619683891923263" rms="3.658552764336859" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.9945717133122542" rms="3.6440748127244347" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.3762215957859105" rms="4.142301901857884" flagged="false"/>
        <position-residual position="D020" samples="300" mean="2.5074152800659135" rms="4.352496911610239" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-5.941891385750054" rms="7.0613299257353015" flagged="true"/>
        <position-residual position="D022" samples="150" mean="5.94999420223693" rms="6.7634479587103105" flagged="true"/>
        <position-residual position="D023" samples="90" mean="-10.222823830060136" rms="10.858857399472072" flagged="true"/>
        <position-residual position="D024" samples="90" mean="9.748538416716613" rms="10.338289982642058" flagged="true"/>
        <position-residual position="D025" samples="900" mean="-0.9976053414999946" rms="3.6141870100393256" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.1269623346122835" rms="3.5861117961929687" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.154753719209509" rms="4.729255514905484" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.2149327407892514" rms="4.626382848772278" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-5.975487191361694" rms="6.989710860092962" flagged="true"/>
        <position-residual position="D030" samples="150" mean="6.065940559019168" rms="7.109642626886187" flagged="true"/>
        <position-residual position="D031" samples="90" mean="-9.730231860886278" rms="10.317357815771887" flagged="true"/>
        <position-residual position="D032" samples="90" mean="10.053928122950026" rms="10.820313068401905" flagged="true"/>
        <position-residual position="D033" samples="900" mean="-0.5140051103953738" rms="3.593397851066065" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.27063025897950865" rms="3.6756458840851542" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.9375690596643835" rms="3.9143982506932176" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.2661292616976425" rms="3.726792931362621" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-3.5402431963011622" rms="4.99483653640878" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.393250871333294" rms="5.842229898515982" flagged="true"/>
        <position-residual position="D039" samples="90" mean="-10.554230484878644" rms="11.16600692031425" flagged="true"/>
        <position-residual position="D040" samples="90" mean="10.518274141708389" rms="11.115541265049956" flagged="true"/>
        <position-residual position="D041" samples="900" mean="-1.6883310570847243" rms="4.145510558421444" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.490351813059533" rms="3.7794403982953884" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-4.238303768797778" rms="5.4873757572128135" flagged="true"/>
        <position-residual position="D044" samples="300" mean="4.131285961775575" rms="5.430496388639438" flagged="true"/>
        <position-residual position="D045" samples="150" mean="-7.700094163650647" rms="8.615962104714784" flagged="true"/>
        <position-residual position="D046" samples="150" mean="8.0129878729349" rms="8.634866586413441" flagged="true"/>
        <position-residual position="D047" samples="90" mean="-9.314490724820644" rms="9.97119176862448" flagged="true"/>
        <position-residual position="D048" samples="90" mean="8.468409266322851" rms="9.276913083771557" flagged="true"/>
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
      <flagged-positions>
        <item>D021</item>
        <item>D022</item>
        <item>D023</item>
        <item>D024</item>
        <item>D029</item>
        <item>D030</item>
        <item>D031</item>
        <item>D032</item>
        <item>D038</item>
        <item>D039</item>
        <item>D040</item>
        <item>D043</item>
        <item>D044</item>
        <item>D045</item>
        <item>D046</item>
        <item>D047</item>
        <item>D048</item>
      </flagged-positions>
      <parameters>
        <physical-parameter name="mu" value="-2.9104877213800294e-07" sigma="5.3003565356021824e-08" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9998784201795436e-06" sigma="2.802704204696631e-13" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="4.712309280143391" sigma="1.4921841944557302e-07" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552275967190085" sigma="1.1421989322769246e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-9.82974486184573e-10" sigma="8.845482426899661e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.7821898614417367e-08" sigma="8.161049177621011e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.707898164363048e-09" sigma="8.324770183574006e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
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
        <coefficients>-0.2231973095026598 -0.004415778805996018 0.004924018672000828 -0.0015943398952747083 288689.5621981204 -408210.1300313991 41.958053888014646 2.8747518355133135 -8.130941887373801 -0.03528046783399168 5.721581215284882 0.014992112470444453 0.016744123435432846 2.5344434671555507 -10.583154293623101 -0.503614677584587 13.845351066842639 0.5621554146085452 0.1982158395479265 -6.498352703788114 0.005656218047886231 -0.48896981805593276 0.055240222120472575</coefficients>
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
        <coefficients>0.23599944206040258 0.0019625426339791633 -0.0038805767153621135 0.013501363141419276 288652.61495744454 -47.594279076437395 408290.8445445646 -2.3844745168743047 0.006359533809506474 -6.732817178585217 0.029378167662841997 0.01464127441057383 -4.822542964107752 2.2803223289705348 0.10027104035044063 7.680213023771716 -0.9844986013078799 1.1496650863700455 12.338335406626483 0.09753745485171024 0.39111754131132603 -1.047215384177582 5.585875347395441</coefficients>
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
        <coefficients>-0.2655182331526831 0.00048595703224929104 -0.006861785868336943 0.0008233188470266646 288622.37746672635 408268.8599056856 -33.781519618991226 1.8965296546215231 5.403911164673497 -0.00804310547215291 3.828325932459209 -0.05699262313672969 -0.010537001761956226 -2.621814257897682 -11.05768961096568 -0.61959822025274 -16.981858246596467 0.7211710707788772 0.3072559812168055 -7.906054442930033 0.07925487559168634 -0.8143331691628589 0.10950074677112616</coefficients>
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
        <coefficients>0.14553323302117205 0.004358165439585765 0.007612197706106072 0.002480856056379117 288729.02809922583 32.537416885067046 -408247.40660669433 -3.34169844859497 0.001771391908187476 9.501878266770488 -0.019796903783893597 0.002181121742530729 -6.690315696400566 2.2069196464215364 -0.0005015407808351621 -9.78302493419364 0.21540444829786048 0.27285600372496494 13.28459934361739 0.013396533738004878 -0.3906273906629349 -0.20932577951176023 -6.108159413945348</coefficients>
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
        <coefficients>-0.180583333333333 -0.008984720700270633 0.021322292805299355 -0.0033045421772977404 288720.16999516287 -408289.6261341599 42.53813741488632</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="3.6112350980007245e-07" sigma-noise="8.040670785762696e-08" sigma-stand="1.586257657438389e-10" sigma-total="8.040686432535053e-08" unit="rad/s">
            <stand-contributions>1.0501659232047544e-29 1.5302696358584882e-28 3.6112350980007253e-12 5.188702681884395e-27 7.033584316001256e-11 9.831201102568579e-11 1.0264784354165677e-10 3.6112350980007247e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9997610141213092e-06" sigma-noise="2.2084241786595055e-13" sigma-stand="2.123447198419352e-11" sigma-total="2.12356203540426e-11" unit="rad/s per reading unit">
            <stand-contributions>5.702697468113179e-36 2.3333926122473618e-34 1.9997610141213103e-11 1.5237663003726318e-33 0.0 6.855606678734411e-12 1.4284407708406613e-15 1.99976101412131e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.518872505607375e-08" sigma-noise="1.4188601667582768e-08" sigma-stand="7.351890706401023e-11" sigma-total="1.4188792137142203e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>9.207606944119874e-14 8.421833149199672e-12 6.186486308533693e-11 2.0267882561053646e-11 1.0134126300952625e-11 2.8302486278366896e-11 1.2411355201927902e-11 6.186486308533692e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.1704810933138742e-08" sigma-noise="1.4188601667589043e-08" sigma-stand="4.4680170044660686e-11" sigma-total="1.4188672016757093e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>2.3849599273678296e-14 3.294972800796132e-28 1.1704810933139032e-13 3.2974799787152975e-27 1.3406219877094375e-11 2.6947613470000638e-11 3.302124446522801e-11 1.1704810933139029e-14</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.3655536810858423e-09" sigma-noise="1.418860166761385e-08" sigma-stand="4.470410094732247e-11" sigma-total="1.4188672092160565e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>4.820027224407566e-15 1.4032141441334974e-28 2.365553681085143e-14 2.2804900322981696e-27 1.3405528679264565e-11 2.6954249964791124e-11 3.304869532614627e-11 2.365553681085143e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00010418618191154749" sigma-noise="1.3525643942960138e-07" sigma-stand="8.906758512982781e-06" sigma-total="8.907785443812532e-06" unit="rad">
            <stand-contributions>3.0612040711689006e-31 6.339628332348809e-33 6.122901542450105e-22 6.26888366486543e-32 0.0 5.142507134432364e-06 7.272205138807863e-06 6.122901542450104e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552908115872578" sigma-noise="1.1043440506464131e-07" sigma-stand="2.4242454501510407e-06" sigma-total="2.4267595184525397e-06" unit="rad">
            <stand-contributions>1.162483985138168e-31 1.1268525408391378e-28 1.5288440935259175e-21 2.5653971576453286e-28 0.0 2.4242453975275985e-06 5.051180836739165e-10 1.5288440935259173e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.18933333333333321 0.003553832169508877 0.0016499423157736346 0.004190894668810077 288679.8982241376 -46.53213071177744 408358.8895696188</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.785962024669021e-07" sigma-noise="8.013066150881845e-08" sigma-stand="1.789219349930055e-10" sigma-total="8.013086126393289e-08" unit="rad/s">
            <stand-contributions>7.91442442535056e-30 4.657310695739591e-27 3.785962024669023e-12 4.246930412816813e-27 7.033584316001257e-11 1.2906611986265212e-10 1.0194796637831556e-10 3.7859620246690225e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9996278299308222e-06" sigma-noise="2.1973404108893112e-13" sigma-stand="2.2311800727928933e-11" sigma-total="2.2312882708687e-11" unit="rad/s per reading unit">
            <stand-contributions>1.1690819380280877e-36 3.627537083336166e-34 1.9996278299308227e-11 1.1743298710265704e-33 0.0 9.693646991702594e-12 1.5625128445441584e-15 1.9996278299308224e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-1.0944854423212579e-08" sigma-noise="1.4139890411803695e-08" sigma-stand="7.737810172593243e-11" sigma-total="1.4140102129349871e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>2.2301119906459516e-14 8.421833149199672e-12 6.130352729054407e-11 2.026788256105365e-11 1.0133081867820149e-11 3.812087288131901e-11 1.2412566698650315e-11 6.130352729054406e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.6508964063213563e-09" sigma-noise="1.413989041181158e-08" sigma-stand="5.126349401669918e-11" sigma-total="1.413998333817476e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>3.363849100855292e-15 7.779653501888777e-28 1.6508964063209147e-14 2.4814365870612125e-27 1.3405891046398071e-11 3.710360273105652e-11 3.273454263986833e-11 1.6508964063211262e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-3.0163272131675718e-09" sigma-noise="1.4139890411799362e-08" sigma-stand="5.124781546533146e-11" sigma-total="1.4139983281329773e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>6.146036507831625e-15 4.464912870669003e-28 3.016327213167718e-14 5.923699649630291e-29 1.3406646991675576e-11 3.7092002268497635e-11 3.2722817993382674e-11 3.016327213167506e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5706823776886107" sigma-noise="1.3457270463676253e-07" sigma-stand="8.90584090825238e-06" sigma-total="8.906857588169626e-06" unit="rad">
            <stand-contributions>5.384401183037329e-31 3.707605492226397e-32 1.4843938035781877e-25 3.52313756685699e-33 0.0 5.140917712604606e-06 7.272205123298559e-06 1.4843938035781875e-26</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554365287412014" sigma-noise="1.0988746895792751e-07" sigma-stand="5.420749507970528e-06" sigma-total="5.4218631930358315e-06" unit="rad">
            <stand-contributions>9.25573521554622e-31 1.4788927115688468e-28 1.7157166715793834e-21 3.755879328177915e-29 0.0 5.420749479825054e-06 5.523939967941163e-10 1.9932724277356725e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.25758333333333416 0.003181214326702678 -0.01378837458410983 -0.004963245776785933 288590.192927788 408172.66077915754 -32.628354883269466</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.152808433671577e-07" sigma-noise="7.973222408197594e-08" sigma-stand="1.5822798252900823e-10" sigma-total="7.973238108292565e-08" unit="rad/s">
            <stand-contributions>2.100579778926871e-29 4.143416000851567e-27 5.152808433671577e-12 6.474090025486482e-27 7.033584316001257e-11 9.78133685225292e-11 1.0244360210059232e-10 5.152808433671576e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000443261211864e-06" sigma-noise="2.1819075499600223e-13" sigma-stand="2.124159553650312e-11" sigma-total="2.1242716119695122e-11" unit="rad/s per reading unit">
            <stand-contributions>3.3206226579597414e-36 5.211638659458075e-34 2.0004432612118653e-11 9.70392330342636e-34 0.0 6.857571170611824e-12 1.096475534231411e-15 2.000443261211865e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.8847584998734435e-08" sigma-noise="1.4069581975064935e-08" sigma-stand="7.324013822045112e-11" sigma-total="1.4069772601961933e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>3.840364035473295e-14 8.421833149199675e-12 6.160145168476356e-11 2.0267882561053652e-11 1.0133573025080476e-11 2.8159630289331444e-11 1.2412160011703696e-11 6.160145168476355e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.911606707640702e-09" sigma-noise="1.4069581975122004e-08" sigma-stand="4.458383287456904e-11" sigma-total="1.4069652613793696e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.6120606361437175e-14 4.7897329704670036e-29 7.911606707641014e-14 1.8627672366289128e-27 1.3406348555428637e-11 2.685088544358371e-11 3.2969855038714745e-11 7.911606707641013e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.1956015146260964e-08" sigma-noise="1.4069581975085517e-08" sigma-stand="4.454240195204863e-11" sigma-total="1.4069652482532145e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>4.4737344829944723e-14 7.548765287050237e-28 2.1956015146260816e-13 2.0216798953006297e-28 1.3405818236980654e-11 2.684170877079829e-11 3.292083822082631e-11 2.1956015146260813e-14</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1416725912190095" sigma-noise="1.335795435977798e-07" sigma-stand="8.90627236465834e-06" sigma-total="8.90727404585402e-06" unit="rad">
            <stand-contributions>5.005959726561209e-31 5.128372690684657e-33 6.121689953494338e-22 9.2941016594551e-32 0.0 5.1416650396961766e-06 7.272205171269782e-06 6.121689953494337e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9553680105417663" sigma-noise="1.090712039809731e-07" sigma-stand="2.423716112408377e-06" sigma-total="2.4261690627583714e-06" unit="rad">
            <stand-contributions>5.10338019016132e-31 2.1255569695039126e-29 9.720457623080438e-22 2.3589810577304456e-29 0.0 2.4237160814264103e-06 3.875344919654249e-10 9.720457623080436e-23</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>0.15749999999999886 0.0011935257904892034 0.0005318503672622466 0.006783520191587221 288755.9161953813 32.68724221221346 -408322.06827775977</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.149326798482968e-07" sigma-noise="7.850379129466857e-08" sigma-stand="1.7930520001788912e-10" sigma-total="7.850399606384145e-08" unit="rad/s">
            <stand-contributions>8.301792743479233e-30 4.635474679885068e-28 3.149326798482969e-12 1.0510731851181402e-26 7.033584316001256e-11 1.2938295432848772e-10 1.0224117374023694e-10 3.1493267984829685e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.999572570465391e-06" sigma-noise="2.1321054647907538e-13" sigma-stand="2.2311680483447375e-11" sigma-total="2.2312699180793353e-11" unit="rad/s per reading unit">
            <stand-contributions>1.535078845015222e-36 9.04343420550912e-35 1.999572570465392e-11 1.30291678429631e-33 0.0 9.694521539034086e-12 1.0974222706363027e-15 1.999572570465392e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="9.69667793232932e-09" sigma-noise="1.385281220572473e-08" sigma-stand="7.760569005441719e-11" sigma-total="1.3853029583820461e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.9757848656677026e-14 8.421833149199675e-12 6.150994261409952e-11 2.0267882561053655e-11 1.0134276036417547e-11 3.82476406717013e-11 1.2411086286883233e-11 6.150994261409951e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.668450263957983e-09" sigma-noise="1.385281220574027e-08" sigma-stand="5.142019582323192e-11" sigma-total="1.3852907638616706e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.5625153357046758e-14 7.161329539463262e-28 7.668450263957335e-14 7.44305812765552e-28 1.3405552137606201e-11 3.72145663535734e-11 3.2854186613541814e-11 7.668450263957334e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.162936138516421e-09" sigma-noise="1.3852812205744064e-08" sigma-stand="5.1427660567173587e-11" sigma-total="1.3852907666330674e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.2557533657954785e-14 4.051699021563673e-28 6.162936138515328e-14 9.022176203476624e-29 1.3406083229297806e-11 3.721802643813469e-11 3.2861766812821405e-11 6.162936138515327e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="4.712308927787287" sigma-noise="1.3059648502639418e-07" sigma-stand="8.906890220136665e-06" sigma-total="8.907847598352109e-06" unit="rad">
            <stand-contributions>5.121745458849078e-32 4.7293925073415574e-32 1.2605377206617453e-25 3.719609769888503e-32 0.0 5.142735200509282e-06 7.272205171129932e-06 9.47149949451355e-28</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552699051007358" sigma-noise="1.0662806123083175e-07" sigma-stand="5.420238519477054e-06" sigma-total="5.4212872227419065e-06" unit="rad">
            <stand-contributions>1.1439106712521739e-30 2.4173777624714154e-29 1.1307633874641569e-21 1.979081988174577e-28 0.0 5.4202385055813395e-06 3.88118760611155e-10 8.532076313078676e-23</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.007205733339537023"/>
      <normalised-error channel="G1" parameter="beta" value="0.951638306235746"/>
      <normalised-error channel="G1" parameter="tau" value="0.001271541346727186"/>
      <normalised-error channel="G1" parameter="rho" value="0.0012715305820310248"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.0012715305887883745"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.7982791903711355"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.2174762331036349"/>
      <normalised-error channel="G2" parameter="mu" value="0.007180999077379702"/>
      <normalised-error channel="G2" parameter="beta" value="0.9999805901638888"/>
      <normalised-error channel="G2" parameter="tau" value="0.0012671779479627237"/>
      <normalised-error channel="G2" parameter="rho" value="0.00126716730238491"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.0012671672972906953"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.7981960397546246"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.48588513804473166"/>
      <normalised-error channel="G3" parameter="mu" value="0.007145288918184707"/>
      <normalised-error channel="G3" parameter="beta" value="0.9516316281878903"/>
      <normalised-error channel="G3" parameter="tau" value="0.0012608753042207346"/>
      <normalised-error channel="G3" parameter="rho" value="0.001260864551373307"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.0012608645396101853"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.7982333609839265"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.21742331888646343"/>
      <normalised-error channel="G4" parameter="mu" value="0.007035206091798302"/>
      <normalised-error channel="G4" parameter="beta" value="1.0"/>
      <normalised-error channel="G4" parameter="tau" value="0.001241451684048029"/>
      <normalised-error channel="G4" parameter="rho" value="0.0012414407558191062"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.0012414407583027185"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.7982847604060049"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.48583352194970864"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.0003900901154546158" sigma-channel="0.04982684966915258" sigma-noise="0.15527535281058666" total="0.16307452992022595">
        <stand>8.831557611992036e-08 2.3866788954823823e-05 0.0 5.741958361519738e-05 0.00024362773300550872 0.00017203114136513448 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0001766148167767561 0.024030598154414877 0.025094561212726702 0.02356927806931603 0.0002454626587215109 0.00019630717702580707</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.0001994836238536087" sigma-channel="0.05036458086342255" sigma-noise="0.15443319089880647" total="0.16243842294990313">
        <stand>3.9250852679583266e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.00018376293511959566 2.840519002927512e-08 0.0</stand>
        <channel-parameters>0.02711767157871658 0.000347097587614362 0.02408270423425511 0.02477120685520333 0.0246477698367158 2.9278094888654892e-08 2.2950801989525695e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00039029851460747" sigma-channel="0.04964829587412463" sigma-noise="0.15308884479350324" total="0.16093880829788831">
        <stand>9.71914064498584e-09 2.3856973124312122e-05 0.0 5.742835247215843e-05 0.00024366278413501165 0.0001724025951984615 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017219776632209472 0.02359961679588015 0.0238276877316343 0.02500763453885205 0.00025360320922928904 0.00012772264536774756</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0005592639255062236" sigma-channel="0.04921625887149754" sigma-noise="0.14934059247053816" total="0.15724237810748093">
        <stand>8.71633087917153e-08 8.947412312123196e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305990655448727 1.9418962270732205e-08 0.0</stand>
        <channel-parameters>0.026503603744815533 7.922668196989892e-06 0.025069150104320082 0.023124300066636103 0.023588193692272125 1.943965927977401e-08 0.00044792955484877295</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.0001767320358753305" sigma-channel="0.04982639323431023" sigma-noise="0.15527535281058666" total="0.16307401965796017">
        <stand>8.831557611992036e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381899463e-08 2.64395679159276e-07 2.5041381381899463e-08 0.0</stand>
        <channel-parameters>0.026830345653890676 4.83732021945254e-06 0.024030598154414877 0.025094561212726702 0.02356927806931603 2.5229985011277016e-08 0.000290641713395029</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004993858587107336" sigma-channel="0.05036433962963214" sigma-noise="0.15443319089880647" total="0.16243899329825956">
        <stand>3.9250852679583266e-08 2.385869542322915e-05 0.0 5.7438404634050903e-05 0.00024367590499443435 0.00035603642133314215 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00017788564996760518 0.02408270423425511 0.02477120685520333 0.0246477698367158 0.00025116418024850537 4.446916121093265e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.761777221555127e-05" sigma-channel="0.04964839837230443" sigma-noise="0.15308884479350324" total="0.160938385370498">
        <stand>9.71914064498584e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.016146694255683e-08 1.4715530658498546e-07 2.016146694255683e-08 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0003406544074786629 0.02359961679588015 0.0238276877316343 0.02500763453885205 2.0983970685361428e-08 6.64231679682992e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0005009622282688254" sigma-channel="0.04921609632230623" sigma-noise="0.14934059247053816" total="0.15724213067690235">
        <stand>8.71633087917153e-08 2.3869521271319652e-05 0.0 5.743018809580081e-05 0.0002436499803895526 0.0003582799744843751 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00018367776790239142 0.025069150104320082 0.023124300066636103 0.023588193692272125 0.00024390966603994178 0.00030244686774884814</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00039032692260165775" sigma-channel="0.04982684962040844" sigma-noise="0.15527535281058666" total="0.16307453047197">
        <stand>8.831557611992036e-08 2.3862066817118552e-05 0.0 5.744410774766515e-05 0.00024362773300550872 0.00017255993272345305 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00017657950795817238 0.024030598154414877 0.025094561212726702 0.02356927806931603 0.0002454626587215109 0.00019632656746458742</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005570917531238416" sigma-channel="0.05036342355006827" sigma-noise="0.15443319089880647" total="0.16243889692463492">
        <stand>3.9250852679583266e-08 8.859802188633969e-07 0.0 0.00017674579166508412 2.8405190029245275e-08 0.0005283099075466887 2.8405190029245275e-08 0.0</stand>
        <channel-parameters>0.02711767157871658 8.713157640797357e-06 0.02408270423425511 0.02477120685520333 0.0246477698367158 2.927809488862413e-08 6.5982504246271e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00039016592785342977" sigma-channel="0.04964829594471946" sigma-noise="0.15308884479350324" total="0.16093880799817994">
        <stand>9.71914064498584e-09 2.3860775040100673e-05 0.0 5.7408607455759254e-05 0.00024366278413501165 0.0001721082845852916 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017222564133807948 0.02359961679588015 0.0238276877316343 0.02500763453885205 0.00025360320922928904 0.000127712501962889</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00020150251954454638" sigma-channel="0.049215782535024365" sigma-noise="0.14934059247053816" total="0.15724136355695836">
        <stand>8.71633087917153e-08 4.684063941224749e-05 0.0 6.186890468424795e-05 1.9418962270702367e-08 0.0001859608834238775 1.9418962270702367e-08 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0003594048543926815 0.025069150104320082 0.023124300066636103 0.023588193692272125 1.943965927974414e-08 0.0001569873688114038</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.759514961270976e-05" sigma-channel="0.04982686746838382" sigma-noise="0.15527535281058666" total="0.16307408725230163">
        <stand>8.831557611992036e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.50413813819293e-08 2.6439567915931817e-07 2.50413813819293e-08 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0003483570045154759 0.024030598154414877 0.025094561212726702 0.02356927806931603 2.5229985011307076e-08 0.00010199203109536547</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004993829157904886" sigma-channel="0.05036433976453873" sigma-noise="0.15443319089880647" total="0.1624389933310401">
        <stand>3.9250852679583266e-08 2.3864051885670918e-05 0.0 5.741058617498008e-05 0.00024367590499443435 0.0003560364213331422 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0001779250952875541 0.02408270423425511 0.02477120685520333 0.0246477698367158 0.00025116418024850537 4.446414502486406e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.0001767356295468616" sigma-channel="0.04964754518811749" sigma-noise="0.15308884479350324" total="0.16093820049602345">
        <stand>9.71914064498584e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942586672e-08 1.4715530658494327e-07 2.0161466942586672e-08 0.0</stand>
        <channel-parameters>0.026735007063671656 3.769000181511209e-06 0.02359961679588015 0.0238276877316343 0.02500763453885205 2.0983970685392487e-08 0.00018901197936233735</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005009642343609507" sigma-channel="0.04921609636027031" sigma-noise="0.14934059247053816" total="0.15724213069517623">
        <stand>8.71633087917153e-08 2.3865859372140164e-05 0.0 5.74492059445309e-05 0.0002436499803895526 0.00035827997448437506 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00018364975468727998 0.025069150104320082 0.023124300066636103 0.023588193692272125 0.00024390966603994178 0.00030247005591132857</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0003900901154546158" sigma-channel="0.04982686610398362" sigma-noise="0.15527535281058666" total="0.16307453494183158">
        <stand>8.831557611992036e-08 2.3866788954823826e-05 0.0 5.741958361519737e-05 0.00024362773300550872 0.00017203114136513448 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0001811921231347007 0.024030598154414877 0.025094561212726706 0.023569278069316028 0.0002454626587215109 0.0001963071770258071</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00019948362385360872" sigma-channel="0.05036454823927977" sigma-noise="0.15443319089880647" total="0.1624384128346806">
        <stand>3.925085267958323e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.00018376293511959568 2.840519002927518e-08 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0003423310296157804 0.024082704234255105 0.024771206855203332 0.024647769836715808 2.9278094888654955e-08 2.2950801989525702e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00039029851460746994" sigma-channel="0.04964831467975604" sigma-noise="0.15308884479350324" total="0.1609388140992716">
        <stand>9.71914064498584e-09 2.3856973124312126e-05 0.0 5.742835247215841e-05 0.00024366278413501165 0.00017240259519846147 0.0002436627841350116 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017753705580735184 0.02359961679588015 0.023827687731634295 0.025007634538852054 0.000253603209229289 0.00012772264536774756</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.0005592639255062236" sigma-channel="0.04921625847468062" sigma-noise="0.14934059247053816" total="0.15724237798327875">
        <stand>8.71633087917153e-08 8.947412312123279e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305990655448727 1.9418962270732335e-08 0.0</stand>
        <channel-parameters>0.026503603744815533 4.869187090659201e-06 0.025069150104320086 0.0231243000666361 0.023588193692272122 1.943965927977414e-08 0.00044792955484877295</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.759514961270976e-05" sigma-channel="0.04982689968016355" sigma-noise="0.15527535281058666" total="0.16307409709453088">
        <stand>8.831557611992036e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.504138138189073e-08 2.6439567915930705e-07 2.5041381381913545e-08 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0003529343108734206 0.024030598154414877 0.025094561212726706 0.023569278069316028 2.5229985011291204e-08 0.00010199203109536547</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004993829157904886" sigma-channel="0.05036432315099053" sigma-noise="0.15443319089880647" total="0.16243898817999694">
        <stand>3.925085267958323e-08 2.386405188567092e-05 0.0 5.7410586174980036e-05 0.00024367590499443435 0.0003560364213331422 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00017315853728897245 0.024082704234255105 0.024771206855203332 0.024647769836715808 0.00025116418024850537 4.446414502486405e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.0001767356295468616" sigma-channel="0.049647545880554325" sigma-noise="0.15308884479350324" total="0.16093820070963208">
        <stand>9.71914064498584e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942505893e-08 1.471553065849545e-07 2.016146694257095e-08 0.0</stand>
        <channel-parameters>0.026735007063671656 9.108289666768292e-06 0.02359961679588015 0.023827687731634295 0.025007634538852054 2.098397068537612e-08 0.00018901197936233735</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005009642343609507" sigma-channel="0.04921608506093355" sigma-noise="0.14934059247053816" total="0.1572421271585338">
        <stand>8.71633087917153e-08 2.3865859372140164e-05 0.0 5.744920594453093e-05 0.0002436499803895526 0.0003582799744843751 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00018059627358094925 0.025069150104320086 0.0231243000666361 0.023588193692272122 0.00024390966603994178 0.00030247005591132857</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.0003903269226016578" sigma-channel="0.04982686605199588" sigma-noise="0.15527535281058666" total="0.16307453549258452">
        <stand>8.831557611992036e-08 2.3862066817118556e-05 0.0 5.744410774766512e-05 0.00024362773300550872 0.00017255993272345308 0.00024362773300550878 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00018115681431611706 0.024030598154414877 0.025094561212726706 0.023569278069316028 0.00024546265872151093 0.0001963265674645874</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005570917531238416" sigma-channel="0.050363422950987995" sigma-noise="0.15443319089880647" total="0.1624388967388929">
        <stand>3.925085267958323e-08 8.859802188633913e-07 0.0 0.00017674579166508412 2.8405190029304964e-08 0.0005283099075466887 2.8405190029304898e-08 0.0</stand>
        <channel-parameters>0.02711767157871658 3.946599642215662e-06 0.024082704234255105 0.024771206855203332 0.024647769836715808 2.927809488868559e-08 6.5982504246271e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00039016592785342977" sigma-channel="0.049648314753348584" sigma-noise="0.15308884479350324" total="0.16093881380048802">
        <stand>9.71914064498584e-09 2.3860775040100663e-05 0.0 5.740860745575929e-05 0.00024366278413501165 0.00017210828458529164 0.0002436627841350117 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017756493082333644 0.02359961679588015 0.023827687731634295 0.025007634538852054 0.0002536032092292891 0.00012771250196288897</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.0002015025195445463" sigma-channel="0.049215760331287085" sigma-noise="0.14934059247053816" total="0.15724135660729793">
        <stand>8.71633087917153e-08 4.68406394122475e-05 0.0 6.186890468424792e-05 1.9418962270762044e-08 0.00018596088342387742 1.9418962270761915e-08 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0003563513732863508 0.025069150104320086 0.0231243000666361 0.023588193692272122 1.943965927980375e-08 0.00015698736881140373</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.0001767320358753305" sigma-channel="0.04982639388893845" sigma-noise="0.15527535281058666" total="0.16307401985797831">
        <stand>8.831557611992036e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381860897e-08 2.6439567915934925e-07 2.5041381381795877e-08 0.0</stand>
        <channel-parameters>0.026830345653890676 9.414626577397124e-06 0.024030598154414877 0.025094561212726706 0.023569278069316028 2.522998501117265e-08 0.000290641713395029</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004993858587107336" sigma-channel="0.05036432301981707" sigma-noise="0.15443319089880647" total="0.1624389881483739">
        <stand>3.925085267958323e-08 2.3858695423229135e-05 0.0 5.7438404634050924e-05 0.00024367590499443435 0.0003560364213331422 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0001731190919690235 0.024082704234255105 0.024771206855203332 0.024647769836715808 0.00025116418024850537 4.4469161210932655e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.761777221555127e-05" sigma-channel="0.0496484352940558" sigma-noise="0.15308884479350324" total="0.16093839676061128">
        <stand>9.71914064498584e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.0161466942476055e-08 1.471553065849123e-07 2.0161466942453195e-08 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00034599369696392 0.02359961679588015 0.023827687731634295 0.025007634538852054 2.0983970685253567e-08 6.64231679682992e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0005009622282688253" sigma-channel="0.04921608502123146" sigma-noise="0.14934059247053816" total="0.15724212713971594">
        <stand>8.71633087917153e-08 2.3869521271319666e-05 0.0 5.74301880958008e-05 0.0002436499803895526 0.00035827997448437506 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00018062428679606077 0.025069150104320086 0.0231243000666361 0.023588193692272122 0.00024390966603994178 0.00030244686774884814</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.109987681923709e-05" sigma-channel="0.04967291055511631" sigma-noise="0.15527535281058666" total="0.16302710156494274">
        <stand>9.848037344001655e-08 4.9989731515502807e-05 0.0 3.159076038999217e-06 2.5041381381899463e-08 1.0107628900938063e-05 2.6439567915930843e-07 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00037657223484099993 0.033979522926478226 0.017743920745456464 0.01667135435525297 2.663870223652081e-07 5.533516793622137e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0005073539988321769" sigma-channel="0.050665387579707157" sigma-noise="0.15443319089880647" total="0.16253261013676387">
        <stand>7.761153430724226e-08 1.6247030392396213e-05 0.0 8.434805430051871e-05 0.00024367590499443435 0.0002527639884477776 0.00035603642133314215 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00011687619848284259 3.9708593889153e-06 0.03033452411739955 0.030187427167295482 0.0003669775881402496 3.042987435300861e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005238039976916541" sigma-channel="0.04924948272425742" sigma-noise="0.15308884479350324" total="0.1608166046135916">
        <stand>1.3723571736673885e-07 1.7508016775510247e-05 0.0 0.00016556961396166283 2.016146694255683e-08 0.0004966394661966784 1.471553065849969e-07 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00012637341895089683 0.03338268060859495 0.016842377038319256 0.01768147947094103 1.5315862919959472e-07 0.0001767213914844772</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.000508812005599372" sigma-channel="0.04836879681525641" sigma-noise="0.14934059247053816" total="0.15697901756115037">
        <stand>1.5224395412212152e-07 1.6244706261920795e-05 0.0 8.438632710657077e-05 0.0002436499803895526 0.0002525368054747795 0.0003582799744843751 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00012352770934459824 2.8250896464170263e-06 0.028321847356287178 0.028892667515250426 0.0003586618344297223 0.00020570533813368022</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.0004012790973719616" sigma-channel="0.049672937417689876" sigma-noise="0.15527535281058666" total="0.16302759559984895">
        <stand>9.848037344001655e-08 3.3746917457669215e-05 0.0 8.119698226893569e-05 0.0001722955370442938 0.0002537353619064468 0.00024336333732634944 0.0</stand>
        <channel-parameters>0.026830345653890676 0.000255119915859103 0.033979522926478226 0.017743920745456464 0.01667135435525297 0.0002451962716991457 0.00013891954811806292</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.0004848579417617255" sigma-channel="0.05066552142104443" sigma-noise="0.15443319089880647" total="0.16253258319265465">
        <stand>7.761153430724226e-08 2.2979327801041887e-05 0.0 0.00011931182786389222 0.00017227348621354644 0.00025279239363780687 0.00035600801614311283 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00016645325202544937 3.9708593889153e-06 0.03033452411739955 0.030187427167295482 0.0003669483100453609 2.1519531479049605e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00040087829222275995" sigma-channel="0.04925034967158153" sigma-noise="0.15308884479350324" total="0.1608165167089113">
        <stand>1.3723571736673885e-07 3.375131223248847e-05 0.0 8.121105553680429e-05 0.00017225543989187652 0.0002529766820616668 0.00024351562882842667 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00024546656716627956 0.03338268060859495 0.016842377038319256 0.01768147947094103 0.00025345005060008945 9.002286964196979e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00048638505975230655" sigma-channel="0.048368742368148455" sigma-noise="0.14934059247053816" total="0.15697892969489258">
        <stand>1.5224395412212152e-07 2.2975638785402787e-05 0.0 0.00011930212871699024 0.00017231909106049762 0.0002525173865125088 0.0003582605555221044 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00017650457136664734 2.8250896464170263e-06 0.028321847356287178 0.028892667515250426 0.00035864239477044246 0.00014548808305197558</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005244924086109936" sigma-channel="0.04967240887158442" sigma-noise="0.15527535281058666" total="0.16302778439838012">
        <stand>9.848037344001655e-08 1.749938126213035e-05 0.0 0.0001655775647093384 2.5041381381920566e-08 0.0004973630949119556 2.6439567915927857e-07 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00013363228805862232 0.033979522926478226 0.017743920745456464 0.01667135435525297 2.66387022365178e-07 0.00027228618900372337</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005073852007023501" sigma-channel="0.0506654005168809" sigma-noise="0.15443319089880647" total="0.1625326142669989">
        <stand>7.761153430724226e-08 1.6239161661485713e-05 0.0 8.436699109387155e-05 0.00024367590499443435 0.0002528207988278362 0.00035603642133314215 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00012235412440550838 3.9708593889153e-06 0.03033452411739955 0.030187427167295482 0.0003669775881402496 3.0437235054362523e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.0947552645878765e-05" sigma-channel="0.04925035271307502" sigma-noise="0.15308884479350324" total="0.16081602606153636">
        <stand>1.3723571736673885e-07 4.999080577367814e-05 0.0 3.127757871655077e-06 2.0161466942535734e-08 9.313897926655063e-06 1.4715530658496704e-07 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00036453184036567757 0.03338268060859495 0.016842377038319256 0.01768147947094103 1.5315862919956364e-07 3.3142043946037566e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.000508790755205775" sigma-channel="0.04836880059450962" sigma-noise="0.14934059247053816" total="0.15697901865674718">
        <stand>1.5224395412212152e-07 1.6250085651691182e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.0002524979675502381 0.0003582799744843751 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00012505466588220144 2.8250896464170263e-06 0.028321847356287178 0.028892667515250426 0.0003586618344297223 0.00020567135806709834</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00040160457535618746" sigma-channel="0.04967293981487543" sigma-noise="0.15527535281058666" total="0.16302759713171064">
        <stand>9.848037344001655e-08 3.374219531996394e-05 0.0 8.122150640140348e-05 0.0001722955370442938 0.00025373536190644686 0.0002438921286846681 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00025508460704051935 0.033979522926478226 0.017743920745456464 0.01667135435525297 0.00024572904574387606 0.0001389001576792826</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0004849039434458342" sigma-channel="0.05066554013500722" sigma-noise="0.15443319089880647" total="0.16253258916350777">
        <stand>7.761153430724226e-08 2.2971459070131394e-05 0.0 0.00011933076465724509 0.00017227348621354642 0.00025279239363780687 0.0003560648265231714 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00017193117794811523 3.9708593889153e-06 0.03033452411739955 0.030187427167295482 0.00036700686623513827 2.1512170777695703e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.0004010608196452512" sigma-channel="0.049250351091428425" sigma-noise="0.15308884479350324" total="0.16081651759884413">
        <stand>1.3723571736673885e-07 3.374751031669992e-05 0.0 8.123080055320347e-05 0.00017225543989187652 0.0002529766820616667 0.00024380993944159664 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0002454386921502949 0.03338268060859495 0.016842377038319256 0.01768147947094103 0.0002537563678584886 9.001272623711121e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00048641658896762666" sigma-channel="0.04836873700626385" sigma-noise="0.14934059247053816" total="0.1569789281404689">
        <stand>1.5224395412212152e-07 2.2970259395632387e-05 0.0 0.00011931507469183737 0.00017231909106049764 0.0002525173865125088 0.0003582993934466458 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00017497761482904422 2.8250896464170263e-06 0.028321847356287178 0.028892667515250426 0.000358681274089002 0.00014545410298539367</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005244924086109936" sigma-channel="0.04967239676828317" sigma-noise="0.15527535281058666" total="0.16302778071066476">
        <stand>9.848037344001655e-08 1.749938126213035e-05 0.0 0.00016557756470933835 2.504138138186963e-08 0.0004973630949119556 2.6439567915926454e-07 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0001290549817006778 0.033979522926478226 0.017743920745456464 0.01667135435525297 2.663870223651639e-07 0.0002722861890037233</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005073852007023501" sigma-channel="0.05066538923012405" sigma-noise="0.15443319089880647" total="0.16253261074864042">
        <stand>7.761153430724229e-08 1.623916166148571e-05 0.0 8.436699109387158e-05 0.00024367590499443435 0.0002528207988278362 0.00035603642133314215 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00011758756640692668 3.9708593889224214e-06 0.03033452411739955 0.030187427167295482 0.0003669775881402496 3.043723505436251e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.094755264587879e-05" sigma-channel="0.04925039252180994" sigma-noise="0.15308884479350324" total="0.160816038253076">
        <stand>1.3723571736673885e-07 4.999080577367814e-05 0.0 3.12775787165511e-06 2.016146694252699e-08 9.313897926655212e-06 1.4715530658495298e-07 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0003698711298509346 0.03338268060859495 0.016842377038319256 0.01768147947094103 1.53158629199549e-07 3.314204394603792e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.000508790755205775" sigma-channel="0.04836879279629648" sigma-noise="0.14934059247053816" total="0.15697901625394078">
        <stand>1.5224395412212152e-07 1.6250085651691186e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.0002524979675502381 0.0003582799744843751 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0001220011847758707 2.8250896464182973e-06 0.028321847356287178 0.028892667515250426 0.0003586618344297223 0.00020567135806709826</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00040127909737196167" sigma-channel="0.04967291411956261" sigma-noise="0.15527535281058666" total="0.16302758850113558">
        <stand>9.848037344001655e-08 3.3746917457669215e-05 0.0 8.119698226893572e-05 0.00017229553704429376 0.0002537353619064468 0.0002433633373263495 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00025054260950115845 0.033979522926478226 0.017743920745456464 0.01667135435525297 0.00024519627169914575 0.00013891954811806292</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.0004848579417617255" sigma-channel="0.05066553730500197" sigma-noise="0.15443319089880647" total="0.16253258814408708">
        <stand>7.761153430724229e-08 2.2979327801041887e-05 0.0 0.00011931182786389218 0.0001722734862135465 0.00025279239363780687 0.00035600801614311283 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00017121981002403116 3.9708593889224214e-06 0.03033452411739955 0.030187427167295482 0.0003669483100453609 2.1519531479049615e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.0004008782922227601" sigma-channel="0.049250376572318566" sigma-noise="0.15308884479350324" total="0.16081652494731283">
        <stand>1.3723571736673885e-07 3.375131223248847e-05 0.0 8.12110555368043e-05 0.00017225543989187657 0.00025297668206166683 0.00024351562882842675 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00025080585665153665 0.03338268060859495 0.016842377038319256 0.01768147947094103 0.00025345005060008956 9.00228696419698e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00048638505975230655" sigma-channel="0.048368731321932756" sigma-noise="0.14934059247053816" total="0.1569789262913052">
        <stand>1.5224395412212152e-07 2.2975638785402787e-05 0.0 0.00011930212871699026 0.0001723190910604976 0.0002525173865125088 0.0003582605555221044 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0001734510902603167 2.8250896464182973e-06 0.028321847356287178 0.028892667515250426 0.00035864239477044246 0.0001454880830519756</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.1099876819237076e-05" sigma-channel="0.04967287606526674" sigma-noise="0.15527535281058666" total="0.1630270910561951">
        <stand>9.848037344001655e-08 4.9989731515502807e-05 0.0 3.1590760389992e-06 2.504138138184853e-08 1.0107628900938015e-05 2.643956791592347e-07 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0003719949284830554 0.033979522926478226 0.017743920745456464 0.01667135435525297 2.6638702236513376e-07 5.53351679362211e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0005073539988321769" sigma-channel="0.05066539879953948" sigma-noise="0.15443319089880647" total="0.16253261363426022">
        <stand>7.761153430724229e-08 1.624703039239622e-05 0.0 8.434805430051873e-05 0.00024367590499443435 0.0002527639884477776 0.00035603642133314215 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00012164275648142432 3.9708593889224214e-06 0.03033452411739955 0.030187427167295482 0.0003669775881402496 3.0429874353008618e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.0005238039976916542" sigma-channel="0.049249496714215024" sigma-noise="0.15308884479350324" total="0.16081660889796426">
        <stand>1.3723571736673885e-07 1.7508016775510247e-05 0.0 0.00016556961396166288 2.0161466942548086e-08 0.0004966394661966785 1.4715530658492312e-07 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00013171270843615382 0.03338268060859495 0.016842377038319256 0.01768147947094103 1.5315862919951793e-07 0.00017672139148447726</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.000508812005599372" sigma-channel="0.048368804709837086" sigma-noise="0.14934059247053816" total="0.15697901999365">
        <stand>1.5224395412212152e-07 1.624470626192079e-05 0.0 8.438632710657074e-05 0.0002436499803895526 0.0002525368054747795 0.0003582799744843751 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00012658119045092894 2.8250896464182973e-06 0.028321847356287178 0.028892667515250426 0.0003586618344297223 0.00020570533813368035</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00040160457535618735" sigma-channel="0.04967291652000296" sigma-noise="0.15527535281058666" total="0.1630275900339887">
        <stand>9.848037344001655e-08 3.3742195319963955e-05 0.0 8.122150640140342e-05 0.00017229553704429376 0.00025373536190644676 0.00024389212868466804 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0002505073006825748 0.033979522926478226 0.017743920745456464 0.01667135435525297 0.000245729045743876 0.00013890015767928254</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0004849039434458343" sigma-channel="0.050665524184125836" sigma-noise="0.15443319089880647" total="0.16253258419121322">
        <stand>7.761153430724229e-08 2.297145907013138e-05 0.0 0.00011933076465724505 0.00017227348621354652 0.00025279239363780687 0.0003560648265231714 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00016716461994953347 3.9708593889224214e-06 0.03033452411739955 0.030187427167295482 0.00036700686623513827 2.1512170777695713e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00040106081964525126" sigma-channel="0.049250377989142724" sigma-noise="0.15308884479350324" total="0.1608165258363201">
        <stand>1.3723571736673885e-07 3.3747510316699916e-05 0.0 8.123080055320346e-05 0.00017225543989187657 0.0002529766820616669 0.00024380993944159653 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00025077798163555186 0.03338268060859495 0.016842377038319256 0.01768147947094103 0.0002537563678584885 9.001272623711127e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0004864165889676266" sigma-channel="0.048368748148846556" sigma-noise="0.14934059247053816" total="0.1569789315737495">
        <stand>1.5224395412212152e-07 2.29702593956324e-05 0.0 0.00011931507469183741 0.00017231909106049756 0.0002525173865125088 0.0003582993934466458 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00017803109593537492 2.8250896464182973e-06 0.028321847356287178 0.028892667515250426 0.000358681274089002 0.0001454541029853935</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0005096304346268944" sigma-channel="0.049980857518145384" sigma-noise="0.15527535281058666" total="0.16312198206214026">
        <stand>3.188679790549418e-08 1.6241706677935874e-05 0.0 8.437666750129609e-05 0.00024362773300550872 0.00025376040328782865 0.00035859608093311354 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00012357222513073224 3.492599887047956e-06 0.030737728919053547 0.028866019476775896 0.00036129691126324216 0.00013339061401406048</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236461726364927" sigma-channel="0.05006102639562079" sigma-noise="0.15443319089880647" total="0.16234528333242196">
        <stand>2.700272628283856e-07 1.750813260060889e-05 0.0 0.00016558282436200656 2.840519002927512e-08 0.0004964682986322411 5.122671356325291e-07 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00012997594363335426 0.03406429438434362 0.017516232557676436 0.017421910293723575 5.280093458248685e-07 6.200569982852452e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0005094728477365004" sigma-channel="0.05004344979061662" sigma-noise="0.15308884479350324" total="0.16106148152099517">
        <stand>1.6466376940533275e-08 1.6244187037313205e-05 0.0 8.434196542767813e-05 0.00024366278413501165 0.00025295652059472427 0.0003589242091042013 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00012185058308062692 2.762193717569695e-06 0.029181964395337757 0.030624129288783126 0.00037356681949621804 8.669614517376324e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.0884798456355296e-05" sigma-channel="0.05004805178813876" sigma-noise="0.14934059247053816" total="0.1575037226115697">
        <stand>4.961712112758244e-08 4.999503380148193e-05 0.0 3.1631939892963266e-06 1.9418962270732205e-08 8.867406122956196e-06 1.0581978144051774e-06 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00038118644344325655 0.03544643773193949 0.016356694728258927 0.016680218995680167 1.0593256568422454e-06 7.4858277621085685e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.0004872760324231558" sigma-channel="0.049980918317295016" sigma-noise="0.15527535281058666" total="0.16312193238257094">
        <stand>3.188679790549418e-08 2.2967383009663097e-05 0.0 0.00011930605490789863 0.00017229553704429376 0.0002537353619064468 0.00035862112231449544 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00017386209388755514 3.492599887047956e-06 0.030737728919053547 0.028866019476775896 0.0003613221412482534 9.43105632408219e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.000400561543417912" sigma-channel="0.050062078722907445" sigma-noise="0.15443319089880647" total="0.16234525748168885">
        <stand>2.700272628283856e-07 3.374855039632896e-05 0.0 8.123921089434688e-05 0.00017227348621354644 0.00025279239363780687 0.0002431636378588018 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0002495713824175553 0.03406429438434362 0.017516232557676436 0.017421910293723575 0.00025063617090268045 3.156963703180466e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0004871093568243042" sigma-channel="0.05004353826338818" sigma-noise="0.15308884479350324" total="0.16106143982236726">
        <stand>1.6466376940533275e-08 2.297136377501057e-05 0.0 0.0001193215918305391 0.00017225543989187657 0.0002529766820616668 0.0003589443705711438 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00016567133127533935 2.762193717569695e-06 0.029181964395337757 0.030624129288783126 0.00037358780346690335 6.12869573258456e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.0004000576772067931" sigma-channel="0.05004830196993765" sigma-noise="0.14934059247053816" total="0.15750430195924972">
        <stand>4.961712112758244e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.00017231909106049762 0.0002525173865125088 0.00024259178257514746 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00025688124922230104 0.03544643773193949 0.016356694728258927 0.016680218995680167 0.00024285034038309955 0.0002131625817812576</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.0005096029560471306" sigma-channel="0.049980847223611145" sigma-noise="0.15527535281058666" total="0.1631219788220304">
        <stand>3.188679790549418e-08 1.6248643575436583e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.0002537103205250649 0.00035859608093311354 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00011936772165164541 3.492599887047956e-06 0.030737728919053547 0.028866019476775896 0.00036129691126324216 0.00013336205819604075</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.091846237500515e-05" sigma-channel="0.05006218073450191" sigma-noise="0.15443319089880647" total="0.16234480276180988">
        <stand>2.700272628283856e-07 4.9994324654490814e-05 0.0 3.1322210323836914e-06 2.8405190029296216e-08 9.1164886433725e-06 5.122671356324993e-07 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0003692062665217052 0.03406429438434362 0.017516232557676436 0.017421910293723575 5.280093458248377e-07 1.1385904211533889e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.0005094949167004383" sigma-channel="0.05004343662737232" sigma-noise="0.15308884479350324" total="0.1610614775008515">
        <stand>1.6466376940533275e-08 1.62386019608547e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.0002529968435286093 0.0003589242091042013 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00011630783833415391 2.762193717569695e-06 0.029181964395337757 0.030624129288783126 0.00037356681949621804 8.671104191611025e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005233656872566702" sigma-channel="0.05004852803328811" sigma-noise="0.14934059247053816" total="0.15750473526022252">
        <stand>4.961712112758244e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270711102e-08 0.0004961673669020615 1.0581978144051473e-06 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0001326040682164569 0.03544643773193949 0.016356694728258927 0.016680218995680167 1.0593256568422155e-06 0.00041886252396288706</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.0004872354136652081" sigma-channel="0.0499809035576128" sigma-noise="0.15527535281058666" total="0.16312192773884165">
        <stand>3.188679790549418e-08 2.2974319907163813e-05 0.0 0.00011928936065364405 0.00017229553704429374 0.0002537353619064468 0.0003585710395517317 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00016965759040846832 3.492599887047956e-06 0.030737728919053547 0.028866019476775896 0.0003612716812782309 9.433911905884162e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0004011791384727696" sigma-channel="0.05006208422083388" sigma-noise="0.15443319089880647" total="0.16234526070206734">
        <stand>2.700272628283856e-07 3.3753906858770756e-05 0.0 8.121139243527599e-05 0.00017227348621354644 0.0002527923936378068 0.0002441881721300668 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00024961082773750423 0.03406429438434362 0.017516232557676436 0.017421910293723575 0.0002516921895943302 3.157465321787325e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00048707661508145427" sigma-channel="0.05004355662479967" sigma-noise="0.15308884479350324" total="0.1610614454284383">
        <stand>1.6466376940533275e-08 2.297694885146907e-05 0.0 0.0001193081508525774 0.0001722554398918766 0.0002529766820616668 0.0003589040476372587 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017121407602181243 2.762193717569695e-06 0.029181964395337757 0.030624129288783126 0.0003735458355255327 6.130185406819255e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.0004013410303315477" sigma-channel="0.05004831253770992" sigma-noise="0.14934059247053816" total="0.15750430858216635">
        <stand>4.961712112758244e-08 3.374946879426568e-05 0.0 8.120715120548583e-05 0.00017231909106049762 0.00025251738651250886 0.00024470817820395783 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00025690926243741245 0.03544643773193949 0.016356694728258927 0.016680218995680167 0.0002449689916967841 0.00021318576994373804</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.0005096029560471306" sigma-channel="0.04998085836504765" sigma-noise="0.15527535281058666" total="0.16312198223578553">
        <stand>3.188679790549418e-08 1.6248643575436586e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.00025371032052506486 0.00035859608093311354 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00012394502800959 3.4925998870491744e-06 0.03073772891905355 0.028866019476775893 0.00036129691126324216 0.0001333620581960407</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.091846237500517e-05" sigma-channel="0.05006214580826359" sigma-noise="0.15443319089880647" total="0.16234479199162768">
        <stand>2.700272628283856e-07 4.9994324654490814e-05 0.0 3.1322210323837245e-06 2.8405190029245275e-08 9.116488643372598e-06 5.122671356325727e-07 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00036443970852312357 0.03406429438434362 0.017516232557676432 0.017421910293723582 5.280093458249135e-07 1.1385904211534011e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0005094949167004384" sigma-channel="0.050043449321447435" sigma-noise="0.15308884479350324" total="0.16106148144503002">
        <stand>1.6466376940533292e-08 1.6238601960854697e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.00025299684352860934 0.0003589242091042013 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00012164712781941085 2.7621937175766727e-06 0.02918196439533776 0.030624129288783122 0.00037356681949621804 8.671104191611022e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005233656872566701" sigma-channel="0.05004853621666278" sigma-noise="0.14934059247053816" total="0.15750473786056268">
        <stand>4.9617121127582414e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270702367e-08 0.0004961673669020614 1.058197814405221e-06 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00013565754932278766 0.03544643773193949 0.016356694728258923 0.01668021899568017 1.0593256568422892e-06 0.00041886252396288706</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.0004872760324231559" sigma-channel="0.04998090260441196" sigma-noise="0.15527535281058666" total="0.16312192756810975">
        <stand>3.188679790549418e-08 2.296738300966309e-05 0.0 0.00011930605490789863 0.0001722955370442938 0.0002537353619064468 0.0003586211223144955 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00016928478752961058 3.4925998870491744e-06 0.03073772891905355 0.028866019476775893 0.00036132214124825346 9.431056324082186e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.000400561543417912" sigma-channel="0.050062055187394365" sigma-noise="0.15443319089880647" total="0.16234525022409182">
        <stand>2.700272628283856e-07 3.3748550396328966e-05 0.0 8.123921089434684e-05 0.0001722734862135465 0.00025279239363780687 0.00024316363785880174 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00024480482441897357 0.03406429438434362 0.017516232557676432 0.017421910293723582 0.0002506361709026804 3.156963703180466e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00048710935682430426" sigma-channel="0.05004355622416939" sigma-noise="0.15308884479350324" total="0.1610614454029779">
        <stand>1.6466376940533292e-08 2.2971363775010566e-05 0.0 0.00011932159183053913 0.00017225543989187652 0.0002529766820616668 0.00035894437057114385 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017101062076059636 2.7621937175766727e-06 0.02918196439533776 0.030624129288783122 0.0003735878034669034 6.128695732584559e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.0004000576772067931" sigma-channel="0.050048317735583214" sigma-noise="0.14934059247053816" total="0.15750430696891543">
        <stand>4.9617121127582414e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.0001723190910604976 0.0002525173865125088 0.0002425917825751474 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00025993473032863174 0.03544643773193949 0.016356694728258923 0.01668021899568017 0.0002428503403830995 0.0002131625817812576</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0005096304346268944" sigma-channel="0.049980846410850426" sigma-noise="0.15527535281058666" total="0.1631219786588462">
        <stand>3.188679790549418e-08 1.6241706677935874e-05 0.0 8.43766675012961e-05 0.00024362773300550872 0.0002537604032878287 0.00035859608093311354 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00011899491877278771 3.4925998870491744e-06 0.03073772891905355 0.028866019476775893 0.00036129691126324216 0.0001333906140140605</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236461726364929" sigma-channel="0.05006101424689045" sigma-noise="0.15443319089880647" total="0.1623452795862223">
        <stand>2.700272628283856e-07 1.750813260060889e-05 0.0 0.00016558282436200664 2.8405190029224178e-08 0.0004964682986322412 5.122671356325429e-07 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00012520938563477258 0.03406429438434362 0.017516232557676432 0.017421910293723582 5.280093458248827e-07 6.200569982852453e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0005094728477365003" sigma-channel="0.05004343707483434" sigma-noise="0.15308884479350324" total="0.161061477570072">
        <stand>1.6466376940533292e-08 1.6244187037313205e-05 0.0 8.434196542767812e-05 0.00024366278413501165 0.0002529565205947242 0.0003589242091042013 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00011651129359536994 2.7621937175766727e-06 0.02918196439533776 0.030624129288783122 0.00037356681949621804 8.669614517376327e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.088479845635528e-05" sigma-channel="0.05004807513784294" sigma-noise="0.14934059247053816" total="0.15750373003112417">
        <stand>4.9617121127582414e-08 4.999503380148193e-05 0.0 3.163193989296294e-06 1.941896227072347e-08 8.867406122956098e-06 1.0581978144051911e-06 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00038423992454958726 0.03544643773193949 0.016356694728258923 0.01668021899568017 1.0593256568422593e-06 7.485827762108485e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.000487235413665208" sigma-channel="0.049980919304637245" sigma-noise="0.15527535281058666" total="0.16312193256376395">
        <stand>3.188679790549418e-08 2.297431990716381e-05 0.0 0.000119289360653644 0.00017229553704429382 0.0002537353619064468 0.00035857103955173165 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00017423489676641284 3.4925998870491744e-06 0.03073772891905355 0.028866019476775893 0.00036127168127823086 9.43391190588417e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0004011791384727697" sigma-channel="0.05006206068156769" sigma-noise="0.15443319089880647" total="0.16234525344331233">
        <stand>2.700272628283856e-07 3.3753906858770735e-05 0.0 8.121139243527604e-05 0.0001722734862135465 0.0002527923936378069 0.0002441881721300669 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00024484426973892247 0.03406429438434362 0.017516232557676432 0.017421910293723582 0.00025169218959433023 3.157465321787326e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00048707661508145427" sigma-channel="0.050043538642311376" sigma-noise="0.15308884479350324" total="0.16106143984108298">
        <stand>1.6466376940533292e-08 2.2976948851469084e-05 0.0 0.00011930815085257744 0.00017225543989187652 0.0002529766820616668 0.0003589040476372587 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00016587478653655547 2.7621937175766727e-06 0.02918196439533776 0.030624129288783122 0.0003735458355255327 6.130185406819251e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00040134103033154765" sigma-channel="0.05004832830506127" sigma-noise="0.14934059247053816" total="0.15750431359237493">
        <stand>4.9617121127582414e-08 3.3749468794265687e-05 0.0 8.120715120548582e-05 0.0001723190910604976 0.00025251738651250875 0.0002447081782039579 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00025996274354374326 0.03544643773193949 0.016356694728258923 0.01668021899568017 0.00024496899169678413 0.0002131857699437379</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.0127433541032702" sigma-channel="1.5356801812481131" sigma-noise="0.15527535281058666" total="1.846096735154751">
        <stand>8.831557611992032e-08 2.386442788597119e-05 1.007717277223307 5.743184568143127e-05 1.7798176697657218e-20 0.00021328363092324107 1.0449252125721334e-20 0.10077172772233069</stand>
        <channel-parameters>0.026830345653890666 1.0334838433683946 0.02403059815441487 0.02509456121272671 0.023569278069316038 1.7932226839312242e-20 1.1347872838589594</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.3073823956378368" sigma-channel="1.0513372976998492" sigma-noise="0.15443319089880647" total="2.5403096747612115">
        <stand>3.925085267958325e-08 2.3861373654450037e-05 1.0077552436985708 5.7424495404515504e-05 1.4175268795111327e-20 2.073231096216357 1.4175268795111327e-20 0.1007755243698571</stand>
        <channel-parameters>0.027117671578716585 1.017706843806856 0.0240827042342551 0.024771206855203336 0.02464776983671581 1.4610881477213245e-20 0.2589332415921839</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.0125064509986417" sigma-channel="1.2542349839295155" sigma-noise="0.15308884479350324" total="1.6191698189586992">
        <stand>9.719140644985841e-09 2.3858874082206396e-05 1.0074815576930236 5.7418479963958854e-05 1.940575394776819e-20 0.00017165447768641365 1.940575394776819e-20 0.10074815576930238</stand>
        <channel-parameters>0.02673500706367166 1.0131419840785911 0.023599616795880143 0.02382768773163431 0.025007634538852058 1.2548697716376822e-20 0.7376881942978994</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.3071561182024967" sigma-channel="2.0453140464826918" sigma-noise="0.14934059247053816" total="3.08684005336494">
        <stand>8.716330879171535e-08 2.3867690321729908e-05 1.00768691653008 5.743969702016586e-05 7.516266063639025e-21 2.073012807226926 2.1879432224104508e-20 0.10076869165300799</stand>
        <channel-parameters>0.026503603744815533 1.0574901010227276 0.02506915010432009 0.023124300066636114 0.02358819369227214 2.1902751637379972e-20 1.7500291984834688</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.0127433193860713" sigma-channel="1.5351523524290471" sigma-noise="0.15527535281058666" total="1.8456576636310449">
        <stand>8.831557611992032e-08 2.3864427885971186e-05 1.0077172427890755 5.743184568143125e-05 1.0449252125721334e-20 0.0002127548395649225 1.0449252125721334e-20 0.10077172427890754</stand>
        <channel-parameters>0.026830345653890666 1.0331306490436598 0.02403059815441487 0.02509456121272671 0.023569278069316038 1.0527952531467187e-20 1.1343946501144693</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.306594774159908" sigma-channel="1.0509709655388249" sigma-noise="0.15443319089880647" total="2.539442661892289">
        <stand>3.925085267958325e-08 2.3861373654450037e-05 1.00742016663731 5.7424495404515504e-05 5.225803487604401e-22 2.072519023373691 5.225803487604401e-22 0.10074201666373099</stand>
        <channel-parameters>0.027117671578716585 1.0173510330616007 0.0240827042342551 0.024771206855203336 0.02464776983671581 5.386394888464325e-22 0.2588443082859482</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125064788109575" sigma-channel="1.2538065305990722" sigma-noise="0.15308884479350324" total="1.618837972190934">
        <stand>9.719140644985841e-09 2.3858874082206396e-05 1.0074815854169183 5.7418479963958854e-05 1.940575394776819e-20 0.00017136016707324373 1.940575394776819e-20 0.10074815854169183</stand>
        <channel-parameters>0.02673500706367166 1.0127975606709314 0.023599616795880143 0.02382768773163431 0.025007634538852058 2.019742775302555e-20 0.737432759150569</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.306660159347854" sigma-channel="2.0446065427356253" sigma-noise="0.14934059247053816" total="3.086000586176134">
        <stand>8.716330879171535e-08 2.3867690321729908e-05 1.008021957942595 5.743969702016586e-05 7.516266063639025e-21 2.072296247277958 7.516266063639025e-21 0.1008021957942595</stand>
        <channel-parameters>0.026503603744815533 1.0571227735001378 0.02506915010432009 0.023124300066636114 0.02358819369227214 7.524277008019621e-21 1.7494242815598084</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.038230022499603" sigma-channel="4.6043564927605125" sigma-noise="0.15527535281058666" total="5.518609500339219">
        <stand>8.831557611992036e-08 2.386442788597119e-05 3.0231517972351294 5.743184568143125e-05 2.0324369519260175e-20 0.0006393221014114047 2.0324369519260175e-20 0.3023151797235129</stand>
        <channel-parameters>0.02683034565389067 3.1000983357804497 0.024030598154414877 0.025094561212726706 0.023569278069316035 3.1583857594401563e-20 3.403969217832388</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359560785028" sigma-channel="3.1504267271892457" sigma-noise="0.15443319089880647" total="7.606198547468363">
        <stand>3.9250852679583266e-08 2.386137365445003e-05 3.022930648590635 5.74244954045155e-05 1.56774104628132e-21 6.218981215806404 1.56774104628132e-21 0.3022930648590636</stand>
        <channel-parameters>0.027117671578716585 3.0527647206753135 0.024082704234255105 0.024771206855203332 0.024647769836715808 1.6159184665392975e-21 0.776710791470316</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.0375193757174994" sigma-channel="3.7596549982967464" sigma-noise="0.15308884479350324" total="4.83580043617157">
        <stand>9.719140644985843e-09 2.3858874082206396e-05 3.022444700803416 5.7418479963958834e-05 2.5147101269593102e-20 0.000514669122446071 2.5147101269593102e-20 0.30224447008034155</stand>
        <channel-parameters>0.026735007063671656 3.0390815288281146 0.023599616795880154 0.0238276877316343 0.02500763453885205 2.617299809415737e-20 2.2128091477463676</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972340888796" sigma-channel="6.133655330963029" sigma-noise="0.14934059247053816" total="9.248993916905686">
        <stand>8.71633087917153e-08 2.3867690321729908e-05 3.0233957964459917 5.743969702016585e-05 5.020244751094239e-22 6.218321861731812 1.1525411333013249e-20 0.3023395796445991</stand>
        <channel-parameters>0.026503603744815533 3.172102975545592 0.025069150104320086 0.023124300066636107 0.02358819369227213 1.1537695282034017e-20 5.249482678526745</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.038229987783529" sigma-channel="4.603828416730633" sigma-noise="0.15527535281058666" total="5.518168897791553">
        <stand>8.831557611992036e-08 2.386442788597119e-05 3.023151762802017 5.743184568143125e-05 2.583606294821209e-20 0.0006387933100530859 3.1347756377164e-20 0.3023151762802017</stand>
        <channel-parameters>0.02683034565389067 3.0997451414557147 0.024030598154414877 0.025094561212726706 0.023569278069316035 3.1583857594401563e-20 3.4035765840878978</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.920571944109619" sigma-channel="3.1500600206981293" sigma-noise="0.15443319089880647" total="7.6053299585257355">
        <stand>3.9250852679583266e-08 2.3861373654450026e-05 3.0225955824170065 5.742449540451552e-05 1.56774104628132e-21 6.218269142963738 9.455645811622505e-21 0.30225955824170075</stand>
        <channel-parameters>0.027117671578716585 3.052408909930057 0.024082704234255105 0.024771206855203332 0.024647769836715808 9.746222258005458e-21 0.7766218581640801</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.037519403528911" sigma-channel="3.7592262461839585" sigma-noise="0.15308884479350324" total="4.835467122338149">
        <stand>9.719140644985843e-09 2.3858874082206396e-05 3.02244472852641 5.741847996395885e-05 1.9635407840641187e-20 0.0005143748118329011 1.9635407840641187e-20 0.30224447285264094</stand>
        <channel-parameters>0.026735007063671656 3.038737105420454 0.023599616795880154 0.0238276877316343 0.02500763453885205 2.617299809415737e-20 2.2125537125990378</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920476377226344" sigma-channel="6.1329476450255935" sigma-noise="0.14934059247053816" total="9.248153476069279">
        <stand>8.71633087917153e-08 2.3867690321729908e-05 3.023730826972032 5.743969702016585e-05 1.05213623827944e-20 6.217605301782841 5.020244751094239e-22 0.30237308269720325</stand>
        <channel-parameters>0.026503603744815533 3.1717356480230037 0.025069150104320086 0.023124300066636107 0.02358819369227213 5.025595400091691e-22 5.248877761603086</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.076460026684437" sigma-channel="9.20804454072054" sigma-noise="0.15527535281058666" total="11.033383939434792">
        <stand>8.831557611992036e-08 2.3864427885971186e-05 6.046303577251813 5.743184568143125e-05 2.4802620430283605e-20 0.00127837980714365 2.4113658751664618e-20 0.6046303577251813</stand>
        <channel-parameters>0.02683034565389067 6.200020074398531 0.02403059815441488 0.025094561212726706 0.023569278069316035 2.290697363989564e-20 6.8077421187925315</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.842325304705708" sigma-channel="6.30006621499145" sigma-noise="0.15443319089880647" total="15.209360728348312">
        <stand>3.925085267958326e-08 2.3861373654450033e-05 6.045693745721053 5.74244954045155e-05 3.13548209256264e-21 12.437606395191475 3.13548209256264e-21 0.6045693745721054</stand>
        <channel-parameters>0.027117671578716585 6.105351535977998 0.024082704234255105 0.02477120685520333 0.0246477698367158 3.231836933078595e-21 1.553377116287514</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.075038764387636" sigma-channel="7.518603887806238" sigma-noise="0.15308884479350324" total="9.667416232114336">
        <stand>9.71914064498584e-09 2.385887408220639e-05 6.04488941546985 5.741847996395885e-05 2.6180543787521586e-20 0.001029191089585557 2.3424697073045627e-20 0.604488941546985</stand>
        <channel-parameters>0.026735007063671663 6.077990845952397 0.02359961679588015 0.023827687731634295 0.025007634538852044 2.653153231462528e-20 4.425490577919071</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.841696697315294" sigma-channel="12.266660649086086" sigma-noise="0.14934059247053816" total="18.49556253680503">
        <stand>8.716330879171533e-08 2.3867690321729908e-05 6.046959126526451 5.743969702016585e-05 1.0019337907684977e-20 12.436285443489137 1.0040489502188477e-21 0.604695912652645</stand>
        <channel-parameters>0.026503603744815533 6.34402228732989 0.025069150104320086 0.023124300066636103 0.023588193692272125 1.0051190800183383e-21 10.498662898591661</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.076459991972158" sigma-channel="9.207516441496834" sigma-noise="0.15527535281058666" total="11.032943192533136">
        <stand>8.831557611992036e-08 2.3864427885971186e-05 6.046303542822478 5.743184568143126e-05 2.4113658751664618e-20 0.0012778510157853311 2.4113658751664618e-20 0.6046303542822477</stand>
        <channel-parameters>0.02683034565389067 6.199666880073796 0.02403059815441488 0.025094561212726706 0.023569278069316035 2.151867220717469e-20 6.80734948504804</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.841537704240105" sigma-channel="6.299699473348026" sigma-noise="0.15443319089880647" total="15.20849200554917">
        <stand>3.925085267958326e-08 2.386137365445003e-05 6.04535871629423 5.742449540451552e-05 7.887904765341185e-21 12.436894322348811 3.13548209256264e-21 0.604535871629423</stand>
        <channel-parameters>0.027117671578716585 6.10499572523274 0.024082704234255105 0.02477120685520333 0.0246477698367158 3.231836933078595e-21 1.5532881829812781</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.075038792195991" sigma-channel="7.518175107650547" sigma-noise="0.15308884479350324" total="9.667082779741914">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 6.0448894431898035 5.7418479963958834e-05 2.962535218061653e-20 0.001028896778972387 2.7558467144759564e-20 0.6044889443189801</stand>
        <channel-parameters>0.026735007063671663 6.077646422544737 0.02359961679588015 0.023827687731634295 0.025007634538852044 2.5097395432753644e-20 4.425235142771739</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.8412007174395" sigma-channel="12.265952946061086" sigma-noise="0.14934059247053816" total="18.494721992719754">
        <stand>8.716330879171533e-08 2.3867690321729908e-05 6.047294120309598 5.743969702016585e-05 1.2027435808122673e-20 12.435568883540167 1.0040489502188477e-21 0.6047294120309599</stand>
        <channel-parameters>0.026503603744815533 6.343654959807299 0.025069150104320086 0.023124300066636103 0.023588193692272125 1.0051190800183383e-21 10.498057981668</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.127433365892642" sigma-channel="15.34642107356682" sigma-noise="0.15527535281058666" total="18.387540803027516">
        <stand>8.831557611992035e-08 2.386442788597119e-05 10.077172617272105 5.743184568143125e-05 2.2965389287299634e-21 0.002130456748119977 1.7224041965474727e-21 1.00771726172721</stand>
        <channel-parameters>0.026830345653890666 10.333249059222643 0.02403059815441488 0.02509456121272671 0.023569278069316038 4.0492125121027645e-21 11.34610598673939</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.070279621657964" sigma-channel="10.499773381046353" sigma-noise="0.15443319089880647" total="25.347719670322764">
        <stand>3.925085267958326e-08 2.3861373654450033e-05 10.07604452283783 5.742449540451548e-05 5.369337170650023e-21 20.72910663437157 5.189920066842994e-21 1.0076044522837828</stand>
        <channel-parameters>0.027117671578716585 10.175467289714913 0.0240827042342551 0.024771206855203332 0.024647769836715808 5.349408753293281e-21 2.588932216043778</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125064616246386" sigma-channel="12.530688705723108" sigma-noise="0.15308884479350324" total="16.110820249673864">
        <stand>9.719140644985841e-09 2.3858874082206396e-05 10.074815701693337 5.741847996395885e-05 5.7413473218249085e-22 0.001715220379104872 1.7224041965474727e-21 1.0074815701693336</stand>
        <channel-parameters>0.02673500706367166 10.129869935451445 0.023599616795880154 0.0238276877316343 0.02500763453885205 5.97557034113182e-22 7.375732484816008</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.06932918429919" sigma-channel="20.444093206534717" sigma-noise="0.14934059247053816" total="30.824944422717078">
        <stand>8.716330879171533e-08 2.3867690321729908e-05 10.078376919022155 5.743969702016586e-05 3.0728683267262343e-21 20.72690355249891 7.307742739827676e-22 1.0078376919022154</stand>
        <channel-parameters>0.026503603744815533 10.573248036375622 0.02506915010432009 0.023124300066636107 0.02358819369227213 7.31553143705324e-22 17.497569858678215</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433331189357" sigma-channel="15.345892969394702" sigma-noise="0.15527535281058666" total="18.38710002531648">
        <stand>8.831557611992035e-08 2.3864427885971186e-05 10.077172582851718 5.743184568143125e-05 4.0189431252774365e-21 0.0021299279567616584 1.1482694643649817e-21 1.0077172582851717</stand>
        <channel-parameters>0.026830345653890666 10.332895864897907 0.02403059815441488 0.02509456121272671 0.023569278069316038 1.1569178606007898e-21 11.345713352994899</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.069492059618483" sigma-channel="10.499406631902463" sigma-noise="0.15443319089880647" total="25.346850950784575">
        <stand>3.925085267958326e-08 2.3861373654450033e-05 10.075709580520979 5.742449540451548e-05 3.2163319249656824e-21 20.728394561528905 3.3957490287727116e-21 1.007570958052098</stand>
        <channel-parameters>0.027117671578716585 10.175111478969656 0.0240827042342551 0.024771206855203332 0.024647769836715808 3.500101994741075e-21 2.588843282737542</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125064644047498" sigma-channel="12.530259919584218" sigma-noise="0.15308884479350324" total="16.11048676771995">
        <stand>9.719140644985841e-09 2.3858874082206396e-05 10.074815729406085 5.741847996395885e-05 1.7224041965474727e-21 0.001714926068491702 5.167212589642418e-21 1.0074815729406081</stand>
        <channel-parameters>0.02673500706367166 10.129525512043783 0.023599616795880154 0.0238276877316343 0.02500763453885205 1.792671102339546e-21 7.375477049668677</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.068833165989755" sigma-channel="20.44338549986421" sigma-noise="0.14934059247053816" total="30.82410383042606">
        <stand>8.716330879171533e-08 2.386769032172991e-05 10.078711825704593 5.743969702016586e-05 1.914927159109155e-21 20.72618699254994 7.404459772348652e-22 1.0078711825704594</stand>
        <channel-parameters>0.026503603744815533 10.57288070885303 0.02506915010432009 0.023124300066636107 0.02358819369227213 7.412351551977317e-22 17.496964941754555</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127421788576594" sigma-channel="1.5356832616928282" sigma-noise="0.15527535281058666" total="1.846098652908705">
        <stand>8.831557611992032e-08 2.386442788597119e-05 1.0077161078101884 5.743184568143127e-05 3.1003275537854506e-21 0.0002132836309234206 2.538597576626495e-16 0.10077161078101883</stand>
        <channel-parameters>0.026830345653890666 1.0334884206747526 0.02403059815441487 0.02509456121272671 0.023569278069316035 2.5577915197128865e-16 1.1347872838589597</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.307382395577692" sigma-channel="1.0513326836164412" sigma-noise="0.15443319089880647" total="2.540307765116893">
        <stand>3.925085267958323e-08 2.3861373654450033e-05 1.0077552435622257 5.742449540451548e-05 1.5220429492632207e-20 2.073231096216357 2.890592814099374e-20 0.10077552435622256</stand>
        <channel-parameters>0.027117671578716585 1.0177020772488572 0.0240827042342551 0.02477120685520334 0.024647769836715815 2.979422091823449e-20 0.2589332415921839</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.0125076264133461" sigma-channel="1.2542392968879046" sigma-noise="0.15308884479350324" total="1.6191738948622112">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 1.0074827272743876 5.7418479963958854e-05 1.2056829375832309e-20 0.0001716544776862342 2.539128651253763e-16 0.10074827272743875</stand>
        <channel-parameters>0.02673500706367166 1.0131473233680766 0.023599616795880143 0.023827687731634288 0.025007634538852058 2.6426380203332383e-16 0.7376881942978994</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.3071561182436153" sigma-channel="2.0453124677409655" sigma-noise="0.14934059247053816" total="3.086839007335018">
        <stand>8.716330879171535e-08 2.3867690321729915e-05 1.0076869166232914 5.7439697020165866e-05 7.181583080232742e-21 2.073012807226926 2.190176825183236e-20 0.1007686916623291</stand>
        <channel-parameters>0.026503603744815533 1.0574870475416212 0.02506915010432009 0.023124300066636103 0.023588193692272125 2.1925111471167148e-20 1.7500291984834684</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.0127421441404605" sigma-channel="1.5351492719857611" sigma-noise="0.15527535281058666" total="1.8456544565511395">
        <stand>8.831557611992032e-08 2.386442788597119e-05 1.0077160733759571 5.743184568143126e-05 1.0449252125721334e-20 0.00021275483956510199 2.537506720635348e-16 0.1007716073375957</stand>
        <channel-parameters>0.026830345653890666 1.033126071737302 0.02403059815441487 0.02509456121272671 0.023569278069316035 2.5563956983140714e-16 1.1343946501144693</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.3065947740997634" sigma-channel="1.0509755796181652" sigma-noise="0.15443319089880647" total="2.5394445714189677">
        <stand>3.925085267958323e-08 2.386137365445003e-05 1.0074201665009648 5.742449540451548e-05 1.4175268795111327e-20 2.072519023373691 1.5253383368495513e-20 0.10074201665009645</stand>
        <channel-parameters>0.027117671578716585 1.0173557996195994 0.0240827042342551 0.02477120685520334 0.024647769836715815 1.5722119795030927e-20 0.2588443082859482</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.012507654225662" sigma-channel="1.2538022176414656" sigma-noise="0.15308884479350324" total="1.618835366931554">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 1.007482754998282 5.7418479963958854e-05 1.940575394776819e-20 0.00017136016707306433 2.5380785588286016e-16 0.1007482754998282</stand>
        <channel-parameters>0.02673500706367166 1.012792221381446 0.023599616795880143 0.023827687731634288 0.025007634538852058 2.641315029059712e-16 0.737432759150569</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.306660159388995" sigma-channel="2.0446081214784124" sigma-noise="0.14934059247053816" total="3.0860016321913046">
        <stand>8.716330879171535e-08 2.386769032172991e-05 1.0080219580358063 5.7439697020165866e-05 7.516266063639025e-21 2.0722962472779574 2.2236738582943958e-20 0.10080219580358063</stand>
        <channel-parameters>0.026503603744815533 1.0571258269812445 0.02506915010432009 0.023124300066636103 0.023588193692272125 2.2260435310496044e-20 1.7494242815598084</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.038226496762765" sigma-channel="4.604359574647323" sigma-noise="0.15527535281058666" total="5.518610130591604">
        <stand>8.831557611992036e-08 2.386442788597119e-05 3.0231482889957744 5.743184568143127e-05 3.1347756377164e-20 0.0006393221014119432 7.614745508127983e-16 0.30231482889957745</stand>
        <channel-parameters>0.02683034565389067 3.100102913086807 0.024030598154414877 0.02509456121272671 0.02356927806931603 7.672041789763247e-16 3.403969217832388</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.921359560604595" sigma-channel="3.1504221083929154" sigma-noise="0.15443319089880647" total="7.606196634236764">
        <stand>3.925085267958324e-08 2.3861373654450026e-05 3.0229306481816005 5.74244954045155e-05 1.56774104628132e-21 6.218981215806404 8.691506614388217e-20 0.30229306481816004</stand>
        <channel-parameters>0.027117671578716585 3.052759954117314 0.0240827042342551 0.02477120685520334 0.024647769836715815 8.958600703574443e-20 0.7767107914703161</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.037522901961619" sigma-channel="3.759659314262174" sigma-noise="0.15308884479350324" total="4.835806006619772">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 3.022448209547507 5.741847996395885e-05 1.9635407840641187e-20 0.0005146691224455327 7.615956358278156e-16 0.3022448209547507</stand>
        <channel-parameters>0.026735007063671656 3.0390868681175998 0.023599616795880154 0.023827687731634288 0.025007634538852058 7.926712971361147e-16 2.212809147746368</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972341012174" sigma-channel="6.133653751814452" sigma-noise="0.14934059247053816" total="9.248992869754117">
        <stand>8.71633087917153e-08 2.3867690321729915e-05 3.0233957967256253 5.743969702016586e-05 5.020244751094239e-22 6.218321861731811 5.481679610707631e-20 0.3023395796725625</stand>
        <channel-parameters>0.026503603744815533 3.172099922064487 0.02506915010432009 0.0231243000666361 0.023588193692272122 5.487522063609353e-20 5.249482678526745</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.0382264620466906" sigma-channel="4.6038253348439655" sigma-noise="0.15527535281058666" total="5.518164385338874">
        <stand>8.831557611992036e-08 2.386442788597119e-05 3.023148254562662 5.743184568143125e-05 2.583606294821209e-20 0.0006387933100536243 7.613512266723255e-16 0.30231482545626615</stand>
        <channel-parameters>0.02683034565389067 3.0997405641493567 0.024030598154414877 0.02509456121272671 0.02356927806931603 7.670630928432245e-16 3.403576584087898</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.9205719439291835" sigma-channel="3.1500646394941842" sigma-noise="0.15443319089880647" total="7.605331871426951">
        <stand>3.925085267958324e-08 2.3861373654450026e-05 3.022595582007971 5.742449540451548e-05 1.2591127904185145e-20 6.218269142963738 9.005096874528185e-20 0.3022595582007972</stand>
        <channel-parameters>0.027117671578716585 3.0524136764880554 0.0240827042342551 0.02477120685520334 0.024647769836715815 9.281825572853097e-20 0.77662185816408</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.0375229297730297" sigma-channel="3.7592219302180987" sigma-noise="0.15308884479350324" total="4.835465982087954">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 3.0224482372705013 5.7418479963958834e-05 3.0658794698545013e-20 0.0005143748118323628 7.614680056768514e-16 0.3022448237270501</stand>
        <channel-parameters>0.026735007063671656 3.038731766130968 0.023599616795880154 0.023827687731634288 0.025007634538852058 7.925038616551562e-16 2.2125537125990373</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.920476377349745" sigma-channel="6.1329492241746175" sigma-noise="0.14934059247053816" total="9.248154523380292">
        <stand>8.71633087917153e-08 2.3867690321729915e-05 3.0237308272516668 5.743969702016586e-05 5.020244751094239e-22 6.21760530178284 6.684507293287308e-20 0.30237308272516655</stand>
        <channel-parameters>0.026503603744815533 3.17173870150411 0.02506915010432009 0.0231243000666361 0.023588193692272122 6.6916306848254e-20 5.248877761603085</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.076452975210761" sigma-channel="9.208047622742667" sigma-noise="0.15527535281058666" total="11.033382628089857">
        <stand>8.831557611992036e-08 2.3864427885971186e-05 6.046296560773104 5.743184568143126e-05 2.824742882337855e-20 0.001278379807144727 1.5228833057852886e-15 0.6046296560773103</stand>
        <channel-parameters>0.02683034565389067 6.200024651704888 0.02403059815441488 0.02509456121272671 0.02356927806931603 1.5343587261764296e-15 6.8077421187925315</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325304344842" sigma-channel="6.300061595752458" sigma-noise="0.15443319089880647" total="15.209358814625674">
        <stand>3.925085267958323e-08 2.3861373654450026e-05 6.045693744902984 5.742449540451548e-05 3.13548209256264e-21 12.437606395191477 1.8544534328292913e-19 0.6045693744902984</stand>
        <channel-parameters>0.027117671578716585 6.10534676942 0.024082704234255098 0.024771206855203336 0.02464776983671581 1.911441659675929e-19 1.553377116287514</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.075045816875875" sigma-channel="7.518608204054047" sigma-noise="0.15308884479350324" total="9.667424020782894">
        <stand>9.719140644985836e-09 2.3858874082206396e-05 6.044896432958033 5.741847996395885e-05 2.6869505466140573e-20 0.0010291910895844803 1.5231058404074825e-15 0.6044896432958031</stand>
        <channel-parameters>0.026735007063671663 6.077996185241883 0.02359961679588015 0.023827687731634288 0.025007634538852054 1.5852379022798529e-15 4.425490577919071</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.84169669756206" sigma-channel="12.26665906989927" sigma-noise="0.14934059247053816" total="18.495561489638586">
        <stand>8.716330879171533e-08 2.3867690321729915e-05 6.046959127085718 5.7439697020165866e-05 2.3050822666026497e-20 12.436285443489135 9.901477690837241e-20 0.6046959127085718</stand>
        <channel-parameters>0.026503603744815533 6.344019233848783 0.025069150104320096 0.023124300066636096 0.02358819369227212 9.912030828045986e-20 10.498662898591661</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.0764529404984815" sigma-channel="9.207513359474762" sigma-noise="0.15527535281058666" total="11.032936736798108">
        <stand>8.831557611992036e-08 2.3864427885971186e-05 6.0462965263437685 5.743184568143125e-05 2.5491582108902595e-20 0.0012778510157864082 1.522751369623833e-15 0.6046296526343767</stand>
        <channel-parameters>0.02683034565389067 6.199662302767438 0.02403059815441488 0.02509456121272671 0.02356927806931603 1.5342237138620976e-15 6.80734948504804</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537703879235" sigma-channel="6.299704092586933" sigma-noise="0.15443319089880647" total="15.208493918613971">
        <stand>3.925085267958323e-08 2.3861373654450026e-05 6.045358715476159 5.742449540451548e-05 3.13548209256264e-21 12.436894322348811 1.917171484857285e-19 0.6045358715476159</stand>
        <channel-parameters>0.027117671578716585 6.105000491790741 0.024082704234255098 0.024771206855203336 0.02464776983671581 1.9760870669629318e-19 1.5532881829812786</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.0750458446842295" sigma-channel="7.518170791402491" sigma-noise="0.15308884479350324" total="9.667083854922998">
        <stand>9.719140644985836e-09 2.385887408220639e-05 6.044896460677986 5.741847996395885e-05 3.238119889509249e-20 0.0010288967789713105 1.5229656367058835e-15 0.6044896460677984</stand>
        <channel-parameters>0.026735007063671663 6.077641083255252 0.02359961679588015 0.023827687731634288 0.025007634538852054 1.58509771539965e-15 4.425235142771739</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.841200717686293" sigma-channel="12.265954525248128" sigma-noise="0.14934059247053816" total="18.494723040242967">
        <stand>8.716330879171533e-08 2.3867690321729908e-05 6.047294120868866 5.7439697020165866e-05 1.0019337907684977e-20 12.435568883540167 1.2307137261084965e-19 0.6047294120868866</stand>
        <channel-parameters>0.026503603744815533 6.34365801328841 0.025069150104320096 0.023124300066636096 0.02358819369227212 1.23202543848334e-19 10.498057981667998</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421613436512" sigma-channel="15.346424155617813" sigma-noise="0.15527535281058666" total="18.387536902359198">
        <stand>8.831557611992035e-08 2.3864427885971186e-05 10.07716092314092 5.743184568143125e-05 1.7224041965474727e-21 0.002130456748121772 2.538075114020209e-15 1.007716092314092</stand>
        <channel-parameters>0.026830345653890666 10.333253636528998 0.02403059815441488 0.02509456121272671 0.02356927806931603 2.5571899224253742e-15 11.34610598673939</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.070279621056514" sigma-channel="10.499768761712913" sigma-noise="0.15443319089880647" total="25.347717756311493">
        <stand>3.925085267958323e-08 2.386137365445003e-05 10.076044521474376 5.742449540451548e-05 2.4268966682147575e-21 20.729106634371572 2.985850680955795e-19 1.0076044521474379</stand>
        <channel-parameters>0.027117671578716585 10.175462523156915 0.024082704234255098 0.024771206855203336 0.02464776983671581 3.077607277764425e-19 2.588932216043778</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125076370393451" sigma-channel="12.530693022031192" sigma-noise="0.15308884479350324" total="16.11083099387121">
        <stand>9.719140644985838e-09 2.3858874082206396e-05 10.074827397506976 5.741847996395885e-05 4.0189431252774365e-21 0.0017152203791030774 2.538440837844609e-15 1.0074827397506976</stand>
        <channel-parameters>0.02673500706367166 10.129875274740929 0.023599616795880154 0.023827687731634288 0.025007634538852058 2.6419998294208053e-15 7.375732484816008</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.06932918471047" sigma-channel="20.444091627339724" sigma-noise="0.14934059247053816" total="30.82494337565206">
        <stand>8.716330879171533e-08 2.386769032172991e-05 10.07837691995427 5.743969702016587e-05 1.1710470263717334e-21 20.726903552498904 2.0302716818392526e-19 1.0078376919954268</stand>
        <channel-parameters>0.026503603744815533 10.573244982894519 0.025069150104320096 0.0231243000666361 0.023588193692272122 2.0324355745730924e-19 17.497569858678215</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.12742157873323" sigma-channel="15.345889887343738" sigma-noise="0.15527535281058666" total="18.38709097989839">
        <stand>8.831557611992035e-08 2.386442788597119e-05 10.077160888720536 5.743184568143125e-05 0.0 0.0021299279567634534 2.537993586888239e-15 1.0077160888720533</stand>
        <channel-parameters>0.026830345653890666 10.332891287591549 0.02403059815441488 0.02509456121272671 0.02356927806931603 2.5571008397501077e-15 11.345713352994899</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.069492059017033" sigma-channel="10.499411251235857" sigma-noise="0.15443319089880647" total="25.34685286370044">
        <stand>3.925085267958323e-08 2.386137365445003e-05 10.075709579157525 5.742449540451547e-05 2.713964034306003e-21 20.728394561528905 2.9084521748328217e-19 1.007570957915753</stand>
        <channel-parameters>0.027117671578716585 10.17511624552765 0.024082704234255098 0.024771206855203336 0.02464776983671581 2.9978302791182953e-19 2.5888432827375425</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.125076398194565" sigma-channel="12.53025560327598" sigma-noise="0.15308884479350324" total="16.110490797834373">
        <stand>9.719140644985838e-09 2.3858874082206396e-05 10.074827425219723 5.741847996395885e-05 1.7224041965474727e-21 0.0017149260684899072 2.538355865904246e-15 1.007482742521972</stand>
        <channel-parameters>0.02673500706367166 10.129520172754297 0.023599616795880154 0.023827687731634288 0.025007634538852058 2.641904220295347e-15 7.375477049668677</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.068833166401067" sigma-channel="20.443387079059345" sigma-noise="0.14934059247053816" total="30.824104878099153">
        <stand>8.716330879171533e-08 2.3867690321729918e-05 10.078711826636708 5.743969702016587e-05 4.292904632614027e-21 20.72618699254994 2.0730984043483784e-19 1.0078711826636704</stand>
        <channel-parameters>0.026503603744815533 10.57288376233414 0.025069150104320096 0.0231243000666361 0.023588193692272122 2.0753079424184953e-19 17.496964941754555</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.049381489410126" sigma-channel="1.667964004253662" sigma-noise="0.15527535281058666" total="2.646918745223062">
        <stand>9.848037344001655e-08 3.374455638881658e-05 1.4250406229523986 8.12092443351696e-05 1.0809950589179636e-21 1.4659182279643388 0.00021328363092336795 0.14250406229523985</stand>
        <channel-parameters>0.026830345653890666 1.4613626051599233 0.03397952292647822 0.017743920745456467 0.016671354355252972 0.00021489001462343197 0.8025309672172881</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.5390255668661768" sigma-channel="2.137542970985959" sigma-noise="0.15443319089880647" total="3.322587905904489">
        <stand>7.761153430724227e-08 3.934365455246369e-09 0.0002839965959329183 9.468396676427128e-09 3.117551595750926e-20 1.465729705444022 2.073231096216357 2.8399659593291834e-05</stand>
        <channel-parameters>0.027117671578716585 0.00016503556515529944 3.9708593889153004e-06 0.030334524117399547 0.030187427167295493 2.136942463633345 2.133924694501739e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491145746600634" sigma-channel="1.5258658147861146" sigma-noise="0.15308884479350324" total="2.5594087636048672">
        <stand>1.372357173667388e-07 3.3749411274594206e-05 1.425008734059729 8.122092804500388e-05 3.211881539773594e-22 1.4655763752923885 0.00017165447768654064 0.14250087340597287</stand>
        <channel-parameters>0.02673500706367166 1.4331350910432397 0.033382680608594964 0.01684237703831926 0.017681479470941033 0.00017865726427784424 0.5215024441812983</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.5390711414089857" sigma-channel="2.075785822809181" sigma-noise="0.14934059247053816" total="3.2829973584928407">
        <stand>1.5224395412212152e-07 2.689694885196106e-09 5.485147566105468e-06 6.472987423571255e-09 2.899380397521579e-20 1.4661173766716828 2.0730128072269265 5.485147566105487e-07</stand>
        <channel-parameters>0.026503603744815533 0.00011991332804702 2.8250896464170267e-06 0.028321847356287174 0.028892667515250416 2.0752222540664014 9.864422954050737e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.048852113103806" sigma-channel="1.6673833246418635" sigma-noise="0.15527535281058666" total="2.6461429605851112">
        <stand>9.848037344001655e-08 3.374455638881657e-05 1.4248037005442413 8.12092443351696e-05 8.429919630853846e-21 1.4654107572405266 0.00021275483956504935 0.1424803700544241</stand>
        <channel-parameters>0.026830345653890666 1.4608524006370238 0.03397952292647822 0.017743920745456467 0.016671354355252972 0.00021435724057870155 0.8022531475114907</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.538152246860145" sigma-channel="2.1368092225030955" sigma-noise="0.15443319089880647" total="3.3214484930624275">
        <stand>7.761153430724227e-08 3.934365455248025e-09 4.710450972136209e-05 9.468396676436926e-09 2.3826591385573373e-20 1.4652241206567467 2.0725190233736908 4.710450972136213e-06</stand>
        <channel-parameters>0.027117671578716585 0.00017051349107796528 3.9708593889153004e-06 0.030334524117399547 0.030187427167295493 2.1362085084570643 2.1331886243663484e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.0489191425389395" sigma-channel="1.525343211513637" sigma-noise="0.15308884479350324" total="2.558940749601961">
        <stand>1.372357173667388e-07 3.3749411274594206e-05 1.4252456013305674 8.122092804500388e-05 7.027736417958523e-21 1.465070421928265 0.0001713601670733706 0.14252456013305673</stand>
        <channel-parameters>0.02673500706367166 1.4326441857839232 0.033382680608594964 0.01684237703831926 0.017681479470941033 0.00017835094701944507 0.5213224085854192</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.538194501475799" sigma-channel="2.0750686938692624" sigma-noise="0.14934059247053816" total="3.2818659363474487">
        <stand>1.5224395412212152e-07 2.689694885196106e-09 0.00023146964955688044 6.4729874235663546e-09 2.1644879403279904e-20 1.4656123418986584 2.072296247277958 2.3146964955688035e-05</stand>
        <channel-parameters>0.026503603744815533 0.00011838637150941683 2.8250896464170267e-06 0.028321847356287174 0.028892667515250416 2.074504930397542 9.861024947392548e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.147615078661209" sigma-channel="5.001338445472957" sigma-noise="0.15527535281058666" total="7.926579832231488">
        <stand>9.848037344001653e-08 3.374455638881658e-05 4.274884942599889 8.12092443351696e-05 1.880378853905376e-20 4.397247213169204 0.0006393221014117853 0.42748849425998875</stand>
        <channel-parameters>0.02683034565389067 4.383577610956872 0.03397952292647822 0.017743920745456464 0.01667135435525297 0.0006441372698255653 2.407315081946067</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203373153447" sigma-channel="6.410293670467142" sigma-noise="0.15443319089880647" total="9.956016692097108">
        <stand>7.761153430724226e-08 3.934365455245425e-09 0.0006150938529293137 9.46839667642885e-09 1.6362839867200988e-20 4.396683531544791 6.218981215806405 6.150938529293136e-05</stand>
        <channel-parameters>0.027117671578716585 0.0005005846213885642 3.9708593889153e-06 0.03033452411739955 0.03018742716729549 6.410093435723755 6.401038013369826e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.147148244879716" sigma-channel="4.574954686720368" sigma-noise="0.15308884479350324" total="7.664272837293349">
        <stand>1.372357173667388e-07 3.37494112745942e-05 4.275263073298281 8.122092804500387e-05 9.63564461932078e-22 4.396223172513042 0.0005146691224464518 0.4275263073298279</stand>
        <channel-parameters>0.026735007063671656 4.298914367870402 0.03338268060859496 0.01684237703831926 0.017681479470941033 0.0005356654755751334 1.5643272969480162</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.616336776845439" sigma-channel="6.22513735450272" sigma-noise="0.14934059247053816" total="9.837846491652172">
        <stand>1.5224395412212157e-07 2.689694885199715e-09 0.0002205032041013849 6.472987423571178e-09 3.186447763612825e-20 4.397847095242024 6.21832186173181 2.2050320410138485e-05</stand>
        <channel-parameters>0.026503603744815533 0.0003582130276034569 2.8250896464170267e-06 0.028321847356287178 0.028892667515250416 6.224949438530343 0.00029589870855494026</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.147085707760783" sigma-channel="5.000757536772741" sigma-noise="0.15527535281058666" total="7.925802740122713">
        <stand>9.848037344001653e-08 3.374455638881658e-05 4.274648027890032 8.12092443351696e-05 3.2429851767538905e-21 4.396739742445392 0.0006387933100534664 0.4274648027890032</stand>
        <channel-parameters>0.02683034565389067 4.3830674064339705 0.03397952292647822 0.017743920745456464 0.01667135435525297 0.0006436044957808349 2.4070372622402694</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.6153300531470665" sigma-channel="6.40955973864972" sigma-noise="0.15443319089880647" total="9.954876065131879">
        <stand>7.761153430724226e-08 3.934365455246666e-09 0.00037820946403352765 9.468396676436198e-09 2.7386226725104817e-20 4.396177946757514 6.218269142963736 3.7820946403352754e-05</stand>
        <channel-parameters>0.027117671578716585 0.0005060625473112298 3.9708593889153e-06 0.03033452411739955 0.03018742716729549 6.409359480547471 6.400301943234434e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.1469528073504245" sigma-channel="4.5744318412321086" sigma-noise="0.15308884479350324" total="7.6638039954236605">
        <stand>1.372357173667388e-07 3.37494112745942e-05 4.275499932872609 8.122092804500387e-05 1.0059822395971746e-20 4.39571721914892 0.0005143748118332819 0.42754999328726084</stand>
        <channel-parameters>0.026735007063671656 4.298423462611085 0.03338268060859496 0.01684237703831926 0.017681479470941033 0.0005353591583167342 1.564147261352137</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.61546013691105" sigma-channel="6.224420052400644" sigma-noise="0.14934059247053816" total="9.836713917674334">
        <stand>1.5224395412212157e-07 2.689694885198473e-09 0.00045745030187093985 6.472987423563828e-09 4.2887864494032064e-20 4.397342060468999 6.217605301782843 4.574503018709398e-05</stand>
        <channel-parameters>0.026503603744815533 0.00035668607106585366 2.8250896464170267e-06 0.028321847356287178 0.028892667515250416 6.224232114861485 0.0002958647284883583</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.294965460768022" sigma-channel="10.002016429618097" sigma-noise="0.15527535281058666" total="15.850256110707468">
        <stand>9.848037344001653e-08 3.374455638881658e-05 8.549651414853596 8.120924433516957e-05 4.537416504396044e-21 8.794240690976503 0.0012783798071444113 0.8549651414853595</stand>
        <channel-parameters>0.02683034565389067 8.766900119652291 0.03397952292647822 0.017743920745456464 0.01667135435525297 0.0012880081526287657 4.814491254039235</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.231970084908033" sigma-channel="12.81992004528314" sigma-noise="0.15443319089880647" total="19.90947292736392">
        <stand>7.761153430724227e-08 3.934365455245871e-09 0.0011117325218210597 9.468396676435108e-09 3.2725679734401976e-20 8.793114270695941 12.437606395191477 0.00011117325218210595</stand>
        <channel-parameters>0.027117671578716585 0.0010039082057384612 3.9708593889153e-06 0.030334524117399547 0.030187427167295486 12.819819893859368 0.00012801707991671958</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.29419877080309" sigma-channel="9.149250309649302" sigma-noise="0.15308884479350324" total="15.325780268522522">
        <stand>1.3723571736673885e-07 3.37494112745942e-05 8.550644589371954 8.122092804500387e-05 1.927128923864156e-21 8.792193368344023 0.0010291910895863184 0.8550644589371952</stand>
        <channel-parameters>0.026735007063671663 8.597583283111147 0.03338268060859496 0.01684237703831926 0.017681479470941033 0.001071177792521067 3.1285645760980922</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235232327634" sigma-channel="12.449634202947736" sigma-noise="0.14934059247053816" total="19.673247941626947">
        <stand>1.5224395412212157e-07 2.689694885196436e-09 0.0005594929501158723 6.472987423563714e-09 3.0658794698545013e-20 8.795441673097537 12.436285443489137 5.5949295011587224e-05</stand>
        <channel-parameters>0.026503603744815533 0.0007156625769381123 2.8250896464170267e-06 0.02832184735628718 0.028892667515250416 12.449540215226259 0.0005917804270765893</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.294436108115995" sigma-channel="10.00143549942694" sigma-noise="0.15527535281058666" total="15.849478909444759">
        <stand>9.848037344001653e-08 3.374455638881657e-05 8.549414526126244 8.120924433516957e-05 1.7509357211411606e-20 8.793733220252689 0.0012778510157860925 0.8549414526126242</stand>
        <channel-parameters>0.02683034565389067 8.766389915129391 0.03397952292647822 0.017743920745456464 0.01667135435525297 0.0012874753785840354 4.814213434333437</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231096764903285" sigma-channel="12.81918609627106" sigma-noise="0.15443319089880647" total="19.908332186376832">
        <stand>7.761153430724227e-08 3.934365455247112e-09 0.0008748741121046232 9.468396676442457e-09 3.2725679734401976e-20 8.792608685908666 12.436894322348808 8.748741121046231e-05</stand>
        <channel-parameters>0.027117671578716585 0.001009386131661127 3.9708593889153e-06 0.030334524117399547 0.030187427167295486 12.819085938683086 0.00012800971921536562</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.294003315025899" sigma-channel="9.148727441436042" sigma-noise="0.15308884479350324" total="15.325311334584784">
        <stand>1.3723571736673885e-07 3.3749411274594206e-05 8.550881422969825 8.122092804500387e-05 9.096257934039667e-21 8.7916874149799 0.0010288967789731486 0.8550881422969824</stand>
        <channel-parameters>0.026735007063671663 8.59709237785183 0.03338268060859496 0.01684237703831926 0.017681479470941033 0.0010708714752626681 3.1283845405022133</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231358592391995" sigma-channel="12.448916884605277" sigma-noise="0.14934059247053816" total="19.672115259483494">
        <stand>1.5224395412212157e-07 2.6896948851976778e-09 0.0007964140618287774 6.472987423563714e-09 3.0658794698545013e-20 8.794936638324511 12.435568883540167 7.964140618287773e-05</stand>
        <channel-parameters>0.026503603744815533 0.0007141356204005087 2.8250896464170267e-06 0.02832184735628718 0.028892667515250416 12.4488228915574 0.0005917464470100076</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.49143262806261" sigma-channel="16.66970217678279" sigma-noise="0.15527535281058666" total="26.4159401166844">
        <stand>9.848037344001653e-08 3.374455638881658e-05 14.24934003105052 8.120924433516957e-05 1.8831787419120518e-22 14.656898661386233 0.0021304567481212457 1.424934003105052</stand>
        <channel-parameters>0.026830345653890666 14.611330131246184 0.03397952292647822 0.017743920745456467 0.01667135435525297 0.0021465026630330328 8.02405948349679</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325701013842" sigma-channel="21.366181972486014" sigma-noise="0.15443319089880647" total="33.18136697439986">
        <stand>7.761153430724227e-08 3.9343654552473324e-09 0.0017739039407148102 9.468396676426151e-09 8.037886250554873e-21 14.65502192289748 20.729106634371572 0.00017739039407148102</stand>
        <channel-parameters>0.027117671578716585 0.0016750063182049905 3.9708593889153e-06 0.03033452411739955 0.030187427167295493 21.36612183804019 0.00021335934629408134</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490266151062446" sigma-channel="15.248434837850706" sigma-noise="0.15308884479350324" total="25.541910816145975">
        <stand>1.3723571736673883e-07 3.374941127459419e-05 14.251153290941735 8.122092804500388e-05 2.8738274771903124e-22 14.653486962785339 0.0017152203791061412 1.4251153290941736</stand>
        <channel-parameters>0.02673500706367166 14.329141836765473 0.033382680608594964 0.01684237703831926 0.017681479470941033 0.001785194215115646 5.214214281631528</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.38676650673898" sigma-channel="20.749051014487552" sigma-noise="0.14934059247053816" total="32.78770096060489">
        <stand>1.5224395412212155e-07 2.6896948851963195e-09 0.0010114927546637103 6.472987423572748e-09 5.7413473218249085e-22 14.658901110238222 20.726903552498907 0.00010114927546637098</stand>
        <channel-parameters>0.026503603744815533 0.001192261976050986 2.8250896464170267e-06 0.028321847356287178 0.028892667515250412 20.74899458415415 0.0009862893851054553</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.490903318669435" sigma-channel="16.66912124200659" sigma-noise="0.15527535281058666" total="26.41516292266553">
        <stand>9.848037344001653e-08 3.374455638881658e-05 14.249103203915881 8.120924433516957e-05 1.8211536884475128e-21 14.656391190662422 0.002129927956762927 1.4249103203915878</stand>
        <channel-parameters>0.026830345653890666 14.610819926723286 0.03397952292647822 0.017743920745456467 0.01667135435525297 0.0021459698889883024 8.023781663790993</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.38545238101313" sigma-channel="21.365448019805584" sigma-noise="0.15443319089880647" total="33.1802262090865">
        <stand>7.761153430724227e-08 3.934365455246848e-09 0.001537107115827995 9.468396676423473e-09 5.7413473218249085e-22 14.654516338110202 20.728394561528905 0.0001537107115827995</stand>
        <channel-parameters>0.027117671578716585 0.0016804842441276563 3.9708593889153e-06 0.03033452411739955 0.030187427167295493 21.365387882863907 0.0002133519855927274</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.490070652028088" sigma-channel="15.247911964789065" sigma-noise="0.15308884479350324" total="25.541441830982457">
        <stand>1.3723571736673883e-07 3.37494112745942e-05 14.251390062961232 8.122092804500388e-05 7.718089279980079e-22 14.652981009421211 0.0017149260684929714 1.425139006296123</stand>
        <channel-parameters>0.02673500706367166 14.328650931506157 0.033382680608594964 0.01684237703831926 0.017681479470941033 0.0017848878978572469 5.214034246035649</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.385889866800554" sigma-channel="20.74833369268033" sigma-noise="0.14934059247053816" total="32.78656825538013">
        <stand>1.5224395412212155e-07 2.6896948851961255e-09 0.00124835226524404 6.472987423574852e-09 4.0189431252774365e-21 14.658396075465193 20.72618699254994 0.000124835226524404</stand>
        <channel-parameters>0.026503603744815533 0.0011907350195133825 2.8250896464170267e-06 0.028321847356287178 0.028892667515250412 20.74827726048529 0.0009862554050388732</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.049215104677171" sigma-channel="1.6679599939141747" sigma-noise="0.15527535281058666" total="2.6467873963969404">
        <stand>9.848037344001655e-08 3.374455638881658e-05 1.4248037005442413 8.120924433516957e-05 1.047844945597368e-21 1.4659182279643388 0.0002132836309231141 0.1424803700544241</stand>
        <channel-parameters>0.026830345653890666 1.4613580278535654 0.03397952292647822 0.017743920745456467 0.016671354355252972 0.0002148900146231762 0.802530967217288</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.5390255512657856" sigma-channel="2.13754297135929" sigma-noise="0.15443319089880647" total="3.322587894223299">
        <stand>7.761153430724229e-08 3.9343654552539424e-09 4.710450972166002e-05 9.46839667642822e-09 2.3826591385573373e-20 1.4657297054440221 2.073231096216357 4.710450972165999e-06</stand>
        <channel-parameters>0.027117671578716585 0.00016980212315418207 3.970859388922422e-06 0.030334524117399547 0.030187427167295493 2.136942463633345 2.133924694500809e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.049280952766011" sigma-channel="1.525870829594578" sigma-noise="0.15308884479350324" total="2.5595449608040535">
        <stand>1.372357173667388e-07 3.3749411274594186e-05 1.4252456013305674 8.12209280450039e-05 7.636955604112029e-21 1.465576375292389 0.0001716544776862867 0.14252456013305673</stand>
        <channel-parameters>0.02673500706367166 1.4331404303327246 0.033382680608594964 0.01684237703831926 0.017681479470941033 0.00017865726427757994 0.5215024441812985</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.539071152059257" sigma-channel="2.075785822635034" sigma-noise="0.14934059247053816" total="3.2829973666196537">
        <stand>1.5224395412212152e-07 2.6896948851958766e-09 0.00023146964955693148 6.472987423576326e-09 2.1644879403279904e-20 1.466117376671683 2.0730128072269265 2.314696495569314e-05</stand>
        <channel-parameters>0.026503603744815533 0.00011685984694074287 2.8250896464182977e-06 0.028321847356287174 0.028892667515250416 2.0752222540664014 9.864422954087329e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.049018527312461" sigma-channel="1.6673873349802886" sigma-noise="0.15527535281058666" total="2.6462743405234552">
        <stand>9.848037344001655e-08 3.374455638881658e-05 1.4250406229523986 8.120924433516957e-05 1.047844945597368e-21 1.4654107572405264 0.0002127548395647956 0.14250406229523985</stand>
        <channel-parameters>0.026830345653890666 1.460856977943382 0.03397952292647822 0.017743920745456467 0.016671354355252972 0.0002143572405784459 0.8022531475114907</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.538152262465904" sigma-channel="2.1368092221280492" sigma-noise="0.15443319089880647" total="3.3214485047466042">
        <stand>7.761153430724229e-08 3.9343654552539424e-09 0.00028399659593321625 9.46839667642822e-09 3.117551595750926e-20 1.4652241206567462 2.0725190233736908 2.8399659593321622e-05</stand>
        <channel-parameters>0.027117671578716585 0.00016574693307968438 3.970859388922422e-06 0.030334524117399547 0.030187427167295493 2.1362085084570643 2.1331886243654197e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527350505794" sigma-channel="1.5253381967075923" sigma-noise="0.15308884479350324" total="2.5588045212779753">
        <stand>1.372357173667388e-07 3.37494112745942e-05 1.425008734059729 8.122092804500388e-05 7.060893539759737e-21 1.4650704219282655 0.00017136016707311686 0.14250087340597287</stand>
        <channel-parameters>0.02673500706367166 1.432638846494438 0.033382680608594964 0.01684237703831926 0.017681479470941033 0.00017835094701918087 0.5213224085854195</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.5381944908218492" sigma-channel="2.0750686940457155" sigma-noise="0.14934059247053816" total="3.2818659282192546">
        <stand>1.5224395412212152e-07 2.6896948851958766e-09 5.48514756605439e-06 6.472987423571426e-09 2.899380397521579e-20 1.4656123418986584 2.072296247277958 5.485147566054407e-07</stand>
        <channel-parameters>0.026503603744815533 0.00012143985261580115 2.8250896464182977e-06 0.028321847356287174 0.028892667515250416 2.074504930397542 9.861024947429122e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.147448689510007" sigma-channel="5.001334433551856" sigma-noise="0.15527535281058666" total="7.926448255150614">
        <stand>9.848037344001653e-08 3.3744556388816585e-05 4.274648027890032 8.120924433516956e-05 1.4166921694695928e-20 4.397247213169204 0.0006393221014110239 0.4274648027890032</stand>
        <channel-parameters>0.02683034565389067 4.383573033650513 0.03397952292647822 0.017743920745456464 0.01667135435525297 0.0006441372698247983 2.407315081946067</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203357551773" sigma-channel="6.4102936708411375" sigma-noise="0.15443319089880647" total="9.956016680402863">
        <stand>7.761153430724229e-08 3.9343654552532435e-09 0.0003782094640344215 9.468396676424773e-09 2.7386226725104817e-20 4.39668353154479 6.218981215806405 3.782094640344214e-05</stand>
        <channel-parameters>0.027117671578716585 0.0005053511793880484 3.9708593889224214e-06 0.03033452411739955 0.03018742716729549 6.410093435723755 6.401038013367038e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147314627373032" sigma-channel="4.5749597038520164" sigma-noise="0.15308884479350324" total="7.664409280184898">
        <stand>1.372357173667388e-07 3.3749411274594186e-05 4.275499932872609 8.12209280450039e-05 1.0159293761375385e-20 4.396223172513042 0.0005146691224456901 0.42754999328726084</stand>
        <channel-parameters>0.026735007063671656 4.298919707159887 0.03338268060859496 0.01684237703831926 0.017681479470941033 0.0005356654755743408 1.5643272969480162</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.61633678749659" sigma-channel="6.225137354327762" sigma-noise="0.14934059247053816" total="9.83784649978745">
        <stand>1.5224395412212157e-07 2.689694885194059e-09 0.0004574503018710932 6.472987423586392e-09 4.2887864494032064e-20 4.397847095242024 6.21832186173181 4.5745030187109306e-05</stand>
        <channel-parameters>0.026503603744815533 0.00035515954649728695 2.8250896464182977e-06 0.028321847356287178 0.028892667515250416 6.224949438530343 0.00029589870855603774</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252106736898" sigma-channel="5.000761548693853" sigma-noise="0.15527535281058666" total="7.925934327627666">
        <stand>9.848037344001653e-08 3.3744556388816585e-05 4.274884942599889 8.120924433516956e-05 3.1435348367921044e-21 4.396739742445392 0.0006387933100527051 0.42748849425998875</stand>
        <channel-parameters>0.02683034565389067 4.383071983740329 0.03397952292647822 0.017743920745456464 0.01667135435525297 0.0006436044957800678 2.4070372622402685</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615330068750529" sigma-channel="6.409559738275152" sigma-noise="0.15443319089880647" total="9.954876076827123">
        <stand>7.761153430724229e-08 3.9343654552532435e-09 0.0006150938529302075 9.468396676424773e-09 1.6362839867200988e-20 4.396177946757514 6.218269142963736 6.150938529302075e-05</stand>
        <channel-parameters>0.027117671578716585 0.0005012959893135508 3.9708593889224214e-06 0.03033452411739955 0.03018742716729549 6.409359480547471 6.400301943231648e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786415063288" sigma-channel="4.574426824100731" sigma-noise="0.15308884479350324" total="7.663667542101439">
        <stand>1.372357173667388e-07 3.3749411274594186e-05 4.275263073298281 8.122092804500388e-05 1.0159293761375385e-20 4.395717219148921 0.0005143748118325204 0.4275263073298279</stand>
        <channel-parameters>0.026735007063671656 4.2984181233216 0.03338268060859496 0.01684237703831926 0.017681479470941033 0.0005353591583159417 1.5641472613521377</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.615460126258673" sigma-channel="6.22442005257637" sigma-noise="0.14934059247053816" total="9.836713909538593">
        <stand>1.5224395412212157e-07 2.689694885195301e-09 0.00022050320410153817 6.472987423571694e-09 3.186447763612825e-20 4.397342060469 6.217605301782843 2.205032041015381e-05</stand>
        <channel-parameters>0.026503603744815533 0.00035973955217234515 2.8250896464182977e-06 0.028321847356287178 0.028892667515250416 6.224232114861485 0.0002958647284894557</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.294799087408842" sigma-channel="10.002012417548581" sigma-noise="0.15527535281058666" total="15.85012452429746">
        <stand>9.848037344001653e-08 3.374455638881658e-05 8.549414526126244 8.120924433516957e-05 6.287069673584209e-21 8.794240690976503 0.0012783798071428882 0.8549414526126242</stand>
        <channel-parameters>0.02683034565389067 8.766895542345935 0.03397952292647822 0.017743920745456464 0.01667135435525297 0.0012880081526272312 4.814491254039235</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.231970069307625" sigma-channel="12.81992004565729" sigma-noise="0.15443319089880647" total="19.909472915669568">
        <stand>7.76115343072423e-08 3.9343654552528175e-09 0.000874874112106411 9.468396676426955e-09 3.2725679734401976e-20 8.793114270695943 12.437606395191477 8.748741121064107e-05</stand>
        <channel-parameters>0.027117671578716585 0.0010086747637388482 3.970859388922421e-06 0.030334524117399547 0.030187427167295486 12.819819893859368 0.00012801707991666383</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294365137497346" sigma-channel="9.149255326998933" sigma-noise="0.15308884479350324" total="15.32591672191679">
        <stand>1.3723571736673885e-07 3.374941127459419e-05 8.550881422969825 8.12209280450039e-05 1.728186193056879e-21 8.792193368344023 0.0010291910895847956 0.8550881422969824</stand>
        <channel-parameters>0.026735007063671663 8.59758862240063 0.03338268060859496 0.01684237703831926 0.017681479470941033 0.0010711777925194819 3.128564576098093</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235242977923" sigma-channel="12.449634202772582" sigma-noise="0.14934059247053816" total="19.673247949762214">
        <stand>1.5224395412212157e-07 2.689694885193817e-09 0.0007964140618290841 6.4729874235794455e-09 3.0658794698545013e-20 8.795441673097535 12.436285443489137 7.96414061829084e-05</stand>
        <channel-parameters>0.026503603744815533 0.0007126090958321029 2.8250896464182973e-06 0.02832184735628718 0.028892667515250416 12.449540215226259 0.0005917804270787845</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.294602486387095" sigma-channel="10.001439511496477" sigma-noise="0.15527535281058666" total="15.84961050106876">
        <stand>9.848037344001653e-08 3.3744556388816585e-05 8.549651414853596 8.120924433516957e-05 6.287069673584209e-21 8.793733220252687 0.0012778510157845696 0.8549651414853595</stand>
        <channel-parameters>0.02683034565389067 8.766394492435747 0.03397952292647822 0.017743920745456464 0.01667135435525297 0.001287475378582501 4.814213434333436</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.231096780504588" sigma-channel="12.819186095896628" sigma-noise="0.15443319089880647" total="19.908332198071687">
        <stand>7.76115343072423e-08 3.934365455254058e-09 0.0011117325218228476 9.468396676426955e-09 3.2725679734401976e-20 8.792608685908665 12.436894322348808 0.0001111732521822847</stand>
        <channel-parameters>0.027117671578716585 0.0010046195736643506 3.970859388922421e-06 0.030334524117399547 0.030187427167295486 12.819085938683086 0.00012800971921530992</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.293836943435268" sigma-channel="9.148722424086516" sigma-noise="0.15308884479350324" total="15.325174875973111">
        <stand>1.3723571736673885e-07 3.37494112745942e-05 8.550644589371954 8.122092804500388e-05 1.728186193056879e-21 8.791687414979899 0.0010288967789716258 0.8550644589371952</stand>
        <channel-parameters>0.026735007063671663 8.597087038562343 0.03338268060859496 0.01684237703831926 0.017681479470941033 0.001070871475261083 3.1283845405022137</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.231358581741091" sigma-channel="12.448916884780814" sigma-noise="0.14934059247053816" total="19.672115251347993">
        <stand>1.5224395412212157e-07 2.689694885193817e-09 0.000559492950116179 6.4729874235794455e-09 3.0658794698545013e-20 8.794936638324511 12.435568883540167 5.5949295011617886e-05</stand>
        <channel-parameters>0.026503603744815533 0.0007171891015071611 2.8250896464182973e-06 0.02832184735628718 0.028892667515250416 12.4488228915574 0.0005917464470122024</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.491266296979536" sigma-channel="16.669698164681602" sigma-noise="0.15527535281058666" total="26.41580855833319">
        <stand>9.848037344001653e-08 3.374455638881658e-05 14.249103203915881 8.12092443351696e-05 1.6860301821428446e-21 14.656898661386233 0.0021304567481187087 1.4249103203915878</stand>
        <channel-parameters>0.026830345653890666 14.611325553939826 0.03397952292647822 0.017743920745456467 0.01667135435525297 0.0021465026630304762 8.02405948349679</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.386325685417308" sigma-channel="21.366181972860222" sigma-noise="0.15443319089880647" total="33.18136696270825">
        <stand>7.761153430724229e-08 3.934365455252798e-09 0.0015371071158309746 9.468396676429596e-09 5.7413473218249085e-22 14.655021922897483 20.729106634371572 0.00015371071158309745</stand>
        <channel-parameters>0.027117671578716585 0.0016797728762065812 3.9708593889224214e-06 0.03033452411739955 0.030187427167295493 21.36612183804019 0.00021335934629398843</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.490432475479217" sigma-channel="15.24843985524684" sigma-noise="0.15308884479350324" total="25.542047240690277">
        <stand>1.3723571736673883e-07 3.374941127459419e-05 14.251390062961232 8.122092804500388e-05 1.407758459226514e-21 14.653486962785335 0.0017152203791036024 1.425139006296123</stand>
        <channel-parameters>0.02673500706367166 14.329147176054958 0.033382680608594964 0.01684237703831926 0.017681479470941033 0.0017851942151130037 5.21421428163153</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.386766517386622" sigma-channel="20.74905101431232" sigma-noise="0.14934059247053816" total="32.78770096873822">
        <stand>1.5224395412212155e-07 2.6896948851966752e-09 0.0012483522652445508 6.472987423574087e-09 4.0189431252774365e-21 14.658901110238222 20.726903552498907 0.0001248352265244551</stand>
        <channel-parameters>0.026503603744815533 0.0011892084949451911 2.8250896464182977e-06 0.028321847356287178 0.028892667515250412 20.74899458415415 0.0009862893851091134</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.491069652698894" sigma-channel="16.669125254107794" sigma-noise="0.15527535281058666" total="26.41529448414464">
        <stand>9.848037344001653e-08 3.3744556388816585e-05 14.24934003105052 8.12092443351696e-05 1.920253604378426e-21 14.656391190662417 0.00212992795676039 1.424934003105052</stand>
        <channel-parameters>0.026830345653890666 14.610824504029644 0.03397952292647822 0.017743920745456467 0.01667135435525297 0.002145969888985746 8.023781663790997</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.385452396610198" sigma-channel="21.365448019431202" sigma-noise="0.15443319089880647" total="33.180226220778394">
        <stand>7.761153430724229e-08 3.934365455252668e-09 0.00177390394071779 9.468396676430746e-09 8.037886250554873e-21 14.654516338110202 20.728394561528905 0.000177390394071779</stand>
        <channel-parameters>0.027117671578716585 0.0016757176861320836 3.9708593889224214e-06 0.03033452411739955 0.030187427167295493 21.365387882863907 0.0002133519855926345</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.48990432467425" sigma-channel="15.247906947392995" sigma-noise="0.15308884479350324" total="25.54130540330819">
        <stand>1.3723571736673883e-07 3.374941127459419e-05 14.251153290941735 8.12209280450039e-05 3.491975467650465e-22 14.652981009421211 0.0017149260684904328 1.4251153290941736</stand>
        <channel-parameters>0.02673500706367166 14.328645592216674 0.033382680608594964 0.01684237703831926 0.017681479470941033 0.0017848878978546047 5.21403424603565</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.385889856152545" sigma-channel="20.748333692855795" sigma-noise="0.14934059247053816" total="32.78656824724666">
        <stand>1.5224395412212155e-07 2.6896948851962227e-09 0.001011492754664221 6.472987423574661e-09 5.7413473218249085e-22 14.658396075465198 20.72618699254994 0.0001011492754664221</stand>
        <channel-parameters>0.026503603744815533 0.0011937885006202493 2.8250896464182977e-06 0.028321847356287178 0.028892667515250412 20.74827726048529 0.0009862554050425313</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.538801893660968" sigma-channel="2.089033672392529" sigma-noise="0.15527535281058666" total="3.291456694966043">
        <stand>3.188679790549418e-08 3.468448750356992e-09 2.8584740095719402e-05 8.347127127290283e-09 3.1003275537854506e-21 1.4659182279643392 2.0728238717636263 2.85847400957194e-06</stand>
        <channel-parameters>0.026830345653890666 0.0001480783117318647 3.4925998870479577e-06 0.030737728919053534 0.028866019476775903 2.088435714389753 8.248849083363369e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.0492781404362934" sigma-channel="1.4519713781764547" sigma-noise="0.15443319089880647" total="2.5162693397895333">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481143e-05 1.4175268795111327e-20 1.465729705444022 0.0002411218410121038 0.14250854626352624</stand>
        <channel-parameters>0.027117671578716585 1.439515089126268 0.03406429438434362 0.01751623255767644 0.017421910293723586 0.0002485316286778487 0.18306021913131326</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.5388482674447475" sigma-channel="2.158277330009256" sigma-noise="0.15308884479350324" total="3.3357679404807654">
        <stand>1.6466376940533282e-08 2.7925382292496605e-09 0.00023693817483667187 6.720488980845542e-09 1.940575394776819e-20 1.4655763752923887 2.0731223689379563 2.3693817483667177e-05</stand>
        <channel-parameters>0.02673500706367166 0.0001213334136785016 2.762193717569696e-06 0.029181964395337753 0.030624129288783126 2.1576971130575995 4.3150841956238987e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.0496153312813647" sigma-channel="1.9416745643910884" sigma-noise="0.14934059247053816" total="2.8272470236585967">
        <stand>4.9617121127582414e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985088e-05 1.673414917031413e-22 1.466117376671683 0.00016413286848745477 0.14251707590481402</stand>
        <channel-parameters>0.026503603744815533 1.495231660495587 0.035446437731939485 0.01635669472825893 0.016680218995680167 0.0001643078036573048 1.2376904727476712</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.5379233342016994" sigma-channel="2.0883112857756356" sigma-noise="0.15527535281058666" total="3.2903205484836597">
        <stand>3.188679790549418e-08 3.468448750356992e-09 0.00026550714825299837 8.347127127295181e-09 1.7798176697657218e-20 1.4654107572405262 2.07210667960176 2.6550714825299835e-05</stand>
        <channel-parameters>0.026830345653890666 0.00015228281521095148 3.4925998870479577e-06 0.030737728919053534 0.028866019476775903 2.0877131205672277 8.245993501561397e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.0490829761489473" sigma-channel="1.4514685176320687" sigma-noise="0.15443319089880647" total="2.5158202462162613">
        <stand>2.7002726282838563e-07 3.3751228627549864e-05 1.4253223547214746 8.122530166481143e-05 5.225803487604401e-22 1.4652241206567462 0.00024214637528336886 0.1425322354721474</stand>
        <channel-parameters>0.027117671578716585 1.4390159069161135 0.03406429438434362 0.01751623255767644 0.017421910293723586 0.0002495876473694984 0.18299707484106353</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.53797002304593" sigma-channel="2.157530396989371" sigma-noise="0.15308884479350324" total="3.334616236722463">
        <stand>1.6466376940533282e-08 2.792538229250488e-09 7.090399794402121e-08 6.720488980850442e-09 1.940575394776819e-20 1.4650704219282653 2.0724045205197483 7.0903997943948e-09</stand>
        <channel-parameters>0.02673500706367166 0.00011579066893202856 2.762193717569696e-06 0.029181964395337753 0.030624129288783126 2.156949979418608 4.3135945213892006e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.0490876706626757" sigma-channel="1.9410071391398451" sigma-noise="0.14934059247053816" total="2.8264061294890173">
        <stand>4.9617121127582414e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 1.673414917031413e-22 1.4656123418986586 0.00016624926411626514 0.14249338042510176</stand>
        <channel-parameters>0.026503603744815533 1.4947178699839276 0.035446437731939485 0.01635669472825893 0.016680218995680167 0.0001664264549709893 1.2372641243959461</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.6155271140761265" sigma-channel="6.264783935680177" sigma-noise="0.15527535281058666" total="9.862448044029206">
        <stand>3.188679790549418e-08 3.468448750354825e-09 0.00032268047759494644 8.347127127287794e-09 2.0324369519260175e-20 4.397247213169205 6.217754423129012 3.226804775949464e-05</stand>
        <channel-parameters>0.02683034565389067 0.00044843943867468086 3.4925998870479572e-06 0.030737728919053537 0.0288660194767759 6.264584549346734 0.0002474369166828813</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147639210087326" sigma-channel="4.353109082018289" sigma-noise="0.15443319089880647" total="7.5343796126691425">
        <stand>2.7002726282838563e-07 3.375122862754986e-05 4.275493283840658 8.122530166481143e-05 1.56774104628132e-21 4.39668353154479 0.0007243900573075764 0.42754932838406573</stand>
        <channel-parameters>0.027117671578716585 4.31804608516865 0.03406429438434362 0.01751623255767644 0.01742191029372358 0.0007466509047251957 0.5491175131036901</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615666550496687" sigma-channel="6.472537666565096" sigma-noise="0.15308884479350324" total="9.995776960689863">
        <stand>1.646637694053328e-08 2.7925382292489036e-09 0.0004739434054165646 6.720488980855763e-09 2.5147101269593102e-20 4.396223172513042 6.218649258395661 4.7394340541656445e-05</stand>
        <channel-parameters>0.026735007063671656 0.00035845749628903175 2.7621937175696953e-06 0.029181964395337757 0.030624129288783126 6.472344205533809 0.00012943762912637</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318320065523" sigma-channel="5.822635884035606" sigma-noise="0.14934059247053816" total="8.469191780534427">
        <stand>4.961712112758244e-08 3.3747637844675936e-05 4.275275318497622 8.12166601298509e-05 5.020244751094239e-22 4.3978470952420246 0.0004945150010911748 0.4275275318497621</stand>
        <channel-parameters>0.026503603744815533 4.485181190975103 0.03544643773193948 0.01635669472825893 0.016680218995680167 0.0004950420622855991 3.7126450698912885</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.614648554615546" sigma-channel="6.264061365159238" sigma-noise="0.15527535281058666" total="9.861310654876444">
        <stand>3.188679790549418e-08 3.468448750357309e-09 0.0005595951874512065 8.347127127280446e-09 9.300982661356351e-21 4.396739742445392 6.2170372309671444 5.595951874512066e-05</stand>
        <channel-parameters>0.02683034565389067 0.0004526439421537676 3.4925998870479572e-06 0.030737728919053537 0.0288660194767759 6.263861955524207 0.0002474083608648616</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.147444040391389" sigma-channel="4.352605955499567" sigma-noise="0.15443319089880647" total="7.533929681384417">
        <stand>2.7002726282838563e-07 3.375122862754986e-05 4.275730168229553 8.122530166481143e-05 1.56774104628132e-21 4.396177946757513 0.0007254145915788415 0.42757301682295534</stand>
        <channel-parameters>0.027117671578716585 4.317546902958493 0.03406429438434362 0.01751623255767644 0.01742191029372358 0.0007477069234168455 0.5490543688134402</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614788306097376" sigma-channel="6.471790554955222" sigma-noise="0.15308884479350324" total="9.994624061378454">
        <stand>1.646637694053328e-08 2.7925382292489036e-09 0.0002370838310872828 6.720488980855763e-09 2.5147101269593102e-20 4.395717219148921 6.217931409977452 2.3708383108728285e-05</stand>
        <channel-parameters>0.026735007063671656 0.0003529147515425586 2.7621937175696953e-06 0.029181964395337757 0.030624129288783126 6.471597071894816 0.00012942273238402302</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147790664853355" sigma-channel="5.82196826156109" sigma-noise="0.14934059247053816" total="8.468349727664899">
        <stand>4.961712112758244e-08 3.374763784467593e-05 4.2750383713998525 8.12166601298509e-05 1.05213623827944e-20 4.397342060469001 0.0004966313967199852 0.4275038371399852</stand>
        <channel-parameters>0.026503603744815533 4.484667400463443 0.03544643773193948 0.01635669472825893 0.016680218995680167 0.0004971607135992836 3.712218721539563</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.230614947026233" sigma-channel="12.528907530569906" sigma-noise="0.15527535281058666" total="19.72230377033425">
        <stand>3.188679790549418e-08 3.468448750357784e-09 0.0007638313013703519 8.34712712729876e-09 2.962535218061653e-20 8.794240690976501 12.435150250177092 7.638313013703518e-05</stand>
        <channel-parameters>0.02683034565389067 0.0008989811290889049 3.4925998870479572e-06 0.030737728919053537 0.028866019476775903 12.528807801782206 0.0004948595554567528</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.295180835144132" sigma-channel="8.70553480246602" sigma-noise="0.15443319089880647" total="15.065910446312026">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 8.551105022865352 8.122530166481143e-05 1.4158868950466463e-20 8.793114270695943 0.0014492923817507855 0.8551105022865353</stand>
        <channel-parameters>0.027117671578716585 8.635842579232223 0.03406429438434362 0.01751623255767644 0.017421910293723575 0.0014938298187962167 1.0982034540622552</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.230893977398338" sigma-channel="12.944411595317378" sigma-noise="0.15308884479350324" total="19.989030969362577">
        <stand>1.6466376940533275e-08 2.7925382292483895e-09 0.0008294440354395237 6.720488980852719e-09 2.824742882337855e-20 8.792193368344023 12.436939592582219 8.294440354395233e-05</stand>
        <channel-parameters>0.026735007063671663 0.0007141436202048267 2.7621937175696953e-06 0.029181964395337767 0.030624129288783133 12.944314844248124 0.0002588678098815665</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296372801439112" sigma-channel="11.64461532349183" sigma-noise="0.14934059247053816" total="16.93576548953816">
        <stand>4.961712112758244e-08 3.374763784467593e-05 8.550432150453332 8.121666012985088e-05 1.2027435808122673e-20 8.795441673097537 0.0009900881999967547 0.8550432150453329</stand>
        <channel-parameters>0.026503603744815533 8.970105486694374 0.035446437731939485 0.01635669472825893 0.01668021899568017 0.0009911434502280403 7.4250769656067135</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.22973638756405" sigma-channel="12.52818494280076" sigma-noise="0.15527535281058666" total="19.721166264470835">
        <stand>3.188679790549418e-08 3.4684487503590257e-09 0.0010007200287219542 8.347127127291413e-09 4.064873903852035e-20 8.793733220252687 12.434433058015221 0.00010007200287219539</stand>
        <channel-parameters>0.02683034565389067 0.0009031856325679919 3.4925998870479572e-06 0.030737728919053537 0.028866019476775903 12.528085207959675 0.0004948309996387329</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294985647198859" sigma-channel="8.705031650990561" sigma-noise="0.15443319089880647" total="15.065460421773526">
        <stand>2.7002726282838563e-07 3.3751228627549864e-05 8.551341881275068 8.122530166481143e-05 1.891129162324501e-20 8.792608685908665 0.0014503169160220504 0.855134188127507</stand>
        <channel-parameters>0.027117671578716585 8.635343397022066 0.03406429438434362 0.01751623255767644 0.017421910293723575 0.0014948858374878658 1.0981403097720057</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230015733000167" sigma-channel="12.94366446695812" sigma-noise="0.15308884479350324" total="19.987877957777986">
        <stand>1.6466376940533275e-08 2.7925382292483895e-09 0.000592610437568171 6.720488980860068e-09 1.7224041965474725e-20 8.791687414979899 12.436221744164008 5.9261043756817086e-05</stand>
        <channel-parameters>0.026735007063671663 0.0007086008754583537 2.7621937175696953e-06 0.029181964395337767 0.030624129288783133 12.943567710609127 0.00025885291313921947</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.295845164477415" sigma-channel="11.643947682518672" sigma-noise="0.14934059247053816" total="16.934923340676626">
        <stand>4.961712112758244e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 1.0040489502188477e-21 8.794936638324511 0.0009922045956255647 0.8550195229341615</stand>
        <channel-parameters>0.026503603744815533 8.969591696182716 0.035446437731939485 0.01635669472825893 0.01668021899568017 0.0009932621015417244 7.424650617254988</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.384065391394927" sigma-channel="20.881165354739004" sigma-noise="0.15527535281058666" total="32.86940755173048">
        <stand>3.188679790549418e-08 3.4684487503551326e-09 0.0013520458744239955 8.347127127294741e-09 3.4448083930949455e-21 14.656898661386235 20.725011352907863 0.00013520458744239954</stand>
        <channel-parameters>0.026830345653890666 0.001499703382974538 3.4925998870479572e-06 0.030737728919053537 0.028866019476775903 20.881105471696163 0.0008247564071552482</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.491903014246184" sigma-channel="14.508903418935535" sigma-noise="0.15443319089880647" total="25.108767735110426">
        <stand>2.7002726282838563e-07 3.375122862754986e-05 14.251920688371241 8.122530166481144e-05 6.1312991833804975e-21 14.65502192289748 0.0024158288143417313 1.4251920688371242</stand>
        <channel-parameters>0.027117671578716585 14.392904571316985 0.03406429438434362 0.01751623255767644 0.01742191029372358 0.002490068370890911 1.8303180420070093</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.3845305470338" sigma-channel="21.57366710432352" sigma-noise="0.15308884479350324" total="33.31397513980976">
        <stand>1.646637694053328e-08 2.79253822925119e-09 0.0013034314039195704 6.720488980845868e-09 2.2965389287299634e-21 14.653486962785333 20.72799337149763 0.00013034314039195703</stand>
        <channel-parameters>0.02673500706367166 0.0011883917854258873 2.7621937175696953e-06 0.029181964395337757 0.030624129288783136 21.57360902920054 0.0004314413842218284</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.493778767748967" sigma-channel="19.407354941508082" sigma-noise="0.14934059247053816" total="28.225213845419773">
        <stand>4.9617121127582434e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985086e-05 1.4581143924629788e-21 14.65890111023822 0.0016508524652041944 1.4250641246251081</stand>
        <channel-parameters>0.026503603744815533 14.950004547653405 0.03544643773193949 0.01635669472825893 0.016680218995680167 0.0016526119674846284 12.37498615989395</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.383186831929127" sigma-channel="20.880442763290084" sigma-noise="0.15527535281058666" total="32.86827002096161">
        <stand>3.188679790549418e-08 3.468448750356523e-09 0.001588873009063181 8.347127127297039e-09 1.1482694643649817e-21 14.656391190662422 20.724294160745995 0.0001588873009063181</stand>
        <channel-parameters>0.026830345653890666 0.0015039078864536243 3.4925998870479572e-06 0.030737728919053537 0.028866019476775903 20.88038287787364 0.0008247278513372285</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.49170778304034" sigma-channel="14.508400262135495" sigma-noise="0.15443319089880647" total="25.108317658542965">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 5.441104012172835e-21 14.6545163381102 0.0024168533486129966 1.425215748519613</stand>
        <channel-parameters>0.027117671578716585 14.39240538910683 0.03406429438434362 0.01751623255767644 0.01742191029372358 0.002491124389582561 1.8302548977167588</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.383652302638517" sigma-channel="21.572919972390917" sigma-noise="0.15308884479350324" total="33.31282210427133">
        <stand>1.646637694053328e-08 2.792538229250511e-09 0.001066659384426587 6.72048898084625e-09 1.1482694643649817e-21 14.65298100942121 20.727275523079417 0.00010666593844265867</stand>
        <channel-parameters>0.02673500706367166 0.0011828490406794144 2.7621937175696953e-06 0.029181964395337757 0.030624129288783136 21.572861895561545 0.0004314264874794815</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.49325117405103" sigma-channel="19.40668729658834" sigma-noise="0.14934059247053816" total="28.224371704660967">
        <stand>4.9617121127582434e-08 3.3747637844675936e-05 14.250404386740504 8.121666012985086e-05 4.526146867563165e-21 14.658396075465195 0.0016529688608330048 1.42504043867405</stand>
        <channel-parameters>0.026503603744815533 14.949490757141746 0.03544643773193949 0.01635669472825893 0.016680218995680167 0.0016547306187983128 12.374559811542223</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.538801907520601" sigma-channel="2.089033672722" sigma-noise="0.15527535281058666" total="3.2914567058655146">
        <stand>3.188679790549418e-08 3.4684487503567944e-09 0.00026550714825304944 8.347127127317995e-09 1.7798176697657218e-20 1.4659182279643388 2.0728238717636263 2.6550714825304937e-05</stand>
        <channel-parameters>0.026830345653890666 0.00015265561808986162 3.492599887049175e-06 0.03073772891905355 0.028866019476775903 2.088435714389753 8.248849083387096e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.0494445316511953" sigma-channel="1.4519666525103214" sigma-noise="0.15443319089880647" total="2.51640212580744">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 1.4253223547214746 8.122530166481144e-05 4.894197227189184e-22 1.4657297054440221 0.00024112184101184996 0.1425322354721474</stand>
        <channel-parameters>0.027117671578716585 1.4395103225682693 0.03406429438434362 0.01751623255767644 0.017421910293723586 0.000248531628677587 0.18306021913131326</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.5388482562780523" sigma-channel="2.1582773297156974" sigma-noise="0.15308884479350324" total="3.335767931791874">
        <stand>1.6466376940533285e-08 2.792538229258838e-09 7.090399824195896e-08 6.7204889808526816e-09 1.940575394776819e-20 1.465576375292389 2.0731223689379563 7.090399824194655e-09</stand>
        <channel-parameters>0.02673500706367166 0.00011599412419354414 2.762193717576673e-06 0.029181964395337753 0.030624129288783115 2.1576971130575995 4.31508419562125e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.0494489275938443" sigma-channel="1.941676915796214" sigma-noise="0.14934059247053816" total="2.8271280064247013">
        <stand>4.961712112758241e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 7.214736697793646e-21 1.4661173766716828 0.00016413286848720093 0.14249338042510176</stand>
        <channel-parameters>0.026503603744815533 1.495234713976694 0.035446437731939485 0.016356694728258927 0.016680218995680167 0.0001643078036570507 1.237690472747671</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.5379233203372684" sigma-channel="2.088311285446868" sigma-noise="0.15527535281058666" total="3.2903205375809432">
        <stand>3.188679790549418e-08 3.4684487503576224e-09 2.858474009577051e-05 8.347127127308196e-09 3.1003275537854506e-21 1.4654107572405266 2.07210667960176 2.8584740095770487e-06</stand>
        <channel-parameters>0.026830345653890666 0.00014770550885305936 3.492599887049175e-06 0.03073772891905355 0.028866019476775903 2.0877131205672277 8.245993501585114e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.048916555572353" sigma-channel="1.4514732432963817" sigma-noise="0.15443319089880647" total="2.5156874285481057">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481144e-05 4.894197227189184e-22 1.4652241206567467 0.00024214637528311504 0.14250854626352624</stand>
        <channel-parameters>0.027117671578716585 1.439020673474112 0.03406429438434362 0.01751623255767644 0.017421910293723586 0.0002495876473692368 0.1829970748410636</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.5379700342164897" sigma-channel="2.1575303972825277" sigma-noise="0.15308884479350324" total="3.33461624541403">
        <stand>1.6466376940533285e-08 2.79253822925801e-09 0.00023693817483696984 6.7204889808526816e-09 1.940575394776819e-20 1.4650704219282655 2.0724045205197483 2.3693817483696982e-05</stand>
        <channel-parameters>0.02673500706367166 0.00012112995841758508 2.762193717576673e-06 0.029181964395337753 0.030624129288783115 2.156949979418608 4.3135945213865544e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.0492541036850094" sigma-channel="1.941004787736398" sigma-noise="0.14934059247053816" total="2.8265251776775173">
        <stand>4.961712112758241e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985086e-05 7.483112446078121e-21 1.4656123418986584 0.00016624926411601136 0.14251707590481402</stand>
        <channel-parameters>0.026503603744815533 1.4947148165028217 0.035446437731939485 0.016356694728258927 0.016680218995680167 0.00016642645497073528 1.2372641243959461</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.6155271279369074" sigma-channel="6.264783936009498" sigma-noise="0.15527535281058666" total="9.862448054941332">
        <stand>3.188679790549418e-08 3.468448750356717e-09 0.0005595951874513599 8.347127127319485e-09 9.300982661356351e-21 4.397247213169204 6.217754423129012 5.5959518745135996e-05</stand>
        <channel-parameters>0.02683034565389067 0.0004530167450327826 3.492599887049174e-06 0.030737728919053554 0.0288660194767759 6.264584549346734 0.000247436916683593</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805605682266" sigma-channel="4.353104353853537" sigma-noise="0.15443319089880647" total="7.534512651210302">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 4.275730168229553 8.122530166481144e-05 1.4682591681567552e-21 4.396683531544791 0.0007243900573068149 0.42757301682295534</stand>
        <channel-parameters>0.027117671578716585 4.318041318610651 0.03406429438434362 0.01751623255767644 0.01742191029372358 0.0007466509047244108 0.5491175131036902</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.615666539329068" sigma-channel="6.472537666271601" sigma-noise="0.15308884479350324" total="9.995776951991337">
        <stand>1.6466376940533285e-08 2.792538229256568e-09 0.00023708383108817662 6.720488980855131e-09 2.5147101269593102e-20 4.396223172513042 6.218649258395661 2.3708383108817657e-05</stand>
        <channel-parameters>0.026735007063671656 0.00035311820680467335 2.762193717576673e-06 0.02918196439533776 0.030624129288783126 6.472344205533809 0.00012943762912629057</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.148151912007327" sigma-channel="5.822638236134929" sigma-noise="0.14934059247053816" total="8.469072592355039">
        <stand>4.9617121127582414e-08 3.3747637844675936e-05 4.2750383713998525 8.121666012985088e-05 1.1425950480330535e-20 4.397847095242024 0.0004945150010904133 0.4275038371399852</stand>
        <channel-parameters>0.026503603744815533 4.485184244456209 0.03544643773193948 0.016356694728258927 0.016680218995680167 0.0004950420622848367 3.7126450698912885</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.614648540753165" sigma-channel="6.264061364830152" sigma-noise="0.15527535281058666" total="9.861310643963233">
        <stand>3.188679790549418e-08 3.468448750356717e-09 0.0003226804775950997 8.347127127304788e-09 2.0324369519260175e-20 4.396739742445392 6.2170372309671444 3.226804775950997e-05</stand>
        <channel-parameters>0.02683034565389067 0.0004480666357959802 3.492599887049174e-06 0.030737728919053554 0.0288660194767759 6.263861955524207 0.00024740836086557317</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.147277635009537" sigma-channel="4.352610683664284" sigma-noise="0.15443319089880647" total="7.533796632235841">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 4.275493283840658 8.122530166481144e-05 1.4682591681567552e-21 4.396177946757515 0.00072541459157808 0.42754932838406573</stand>
        <channel-parameters>0.027117671578716585 4.317551669516491 0.03406429438434362 0.01751623255767644 0.01742191029372358 0.0007477069234160607 0.5490543688134404</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.614788317266283" sigma-channel="6.471790555248582" sigma-noise="0.15308884479350324" total="9.994624070077876">
        <stand>1.6466376940533285e-08 2.7925382292590514e-09 0.00047394340541745823 6.720488980847781e-09 2.5147101269593102e-20 4.39571721914892 6.217931409977452 4.739434054174582e-05</stand>
        <channel-parameters>0.026735007063671656 0.00035825404102871424 2.762193717576673e-06 0.02918196439533776 0.030624129288783126 6.471597071894816 0.0001294227323839436</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.147957082689502" sigma-channel="5.8219659094621665" sigma-noise="0.14934059247053816" total="8.468468926204494">
        <stand>4.9617121127582414e-08 3.374763784467594e-05 4.275275318497622 8.121666012985088e-05 4.0256362242671125e-22 4.397342060468999 0.0004966313967192236 0.4275275318497621</stand>
        <channel-parameters>0.026503603744815533 4.484664346982337 0.03544643773193948 0.016356694728258927 0.016680218995680167 0.0004971607135985212 3.7122187215395623</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.230614960885895" sigma-channel="12.528907530899177" sigma-noise="0.15527535281058666" total="19.722303781246598">
        <stand>3.1886797905494186e-08 3.4684487503566004e-09 0.0010007200287222605 8.347127127318051e-09 4.064873903852035e-20 8.794240690976501 12.435150250177092 0.00010007200287222604</stand>
        <channel-parameters>0.02683034565389067 0.0009035584354471638 3.4925998870491744e-06 0.030737728919053558 0.028866019476775903 12.528807801782206 0.000494859555458176</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295347214936848" sigma-channel="8.705530074066758" sigma-noise="0.15443319089880647" total="15.06604349578174">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 8.551341881275068 8.122530166481144e-05 2.9365183363135104e-21 8.793114270695945 0.0014492923817492624 0.855134188127507</stand>
        <channel-parameters>0.027117671578716585 8.635837812674223 0.03406429438434362 0.01751623255767644 0.017421910293723575 0.0014938298187946466 1.0982034540622552</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230893966231621" sigma-channel="12.94441159502391" sigma-noise="0.15308884479350324" total="19.989030960663914">
        <stand>1.6466376940533285e-08 2.7925382292587504e-09 0.0005926104375699585 6.720488980858805e-09 1.7224041965474725e-20 8.792193368344023 12.436939592582219 5.926104375699583e-05</stand>
        <channel-parameters>0.026735007063671663 0.000708804330721367 2.7621937175766727e-06 0.029181964395337767 0.030624129288783122 12.944314844248124 0.0002588678098814076</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.296206409186746" sigma-channel="11.644617675656225" sigma-noise="0.14934059247053816" total="16.935646296557152">
        <stand>4.9617121127582414e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 2.285190096066107e-20 8.795441673097535 0.0009900881999952318 0.8550195229341615</stand>
        <channel-parameters>0.026503603744815533 8.970108540175483 0.035446437731939485 0.016356694728258927 0.01668021899568017 0.0009911434502265157 7.425076965606711</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736373703586" sigma-channel="12.528184942471608" sigma-noise="0.15527535281058666" total="19.721166253557946">
        <stand>3.1886797905494186e-08 3.4684487503566004e-09 0.0007638313013706587 8.347127127303354e-09 2.962535218061653e-20 8.793733220252685 12.434433058015221 7.638313013706584e-05</stand>
        <channel-parameters>0.02683034565389067 0.000898608326210362 3.4925998870491744e-06 0.030737728919053558 0.028866019476775903 12.528085207959675 0.0004948309996401563</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.294819262513224" sigma-channel="8.705036379389833" sigma-noise="0.15443319089880647" total="15.065327366997964">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 8.551105022865352 8.122530166481144e-05 2.9365183363135104e-21 8.792608685908666 0.0014503169160205278 0.8551105022865353</stand>
        <channel-parameters>0.027117671578716585 8.635348163580064 0.03406429438434362 0.01751623255767644 0.017421910293723575 0.0014948858374862965 1.0981403097720057</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.23001574416753" sigma-channel="12.943664467251521" sigma-noise="0.15308884479350324" total="19.9878779664771">
        <stand>1.6466376940533285e-08 2.792538229259992e-09 0.0008294440354413112 6.720488980844107e-09 2.824742882337855e-20 8.7916874149799 12.436221744164008 8.29444035441311e-05</stand>
        <channel-parameters>0.026735007063671663 0.000713940164945408 2.7621937175766727e-06 0.029181964395337767 0.030624129288783122 12.943567710609127 0.0002588529131390607</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.296011561618219" sigma-channel="11.643945330354473" sigma-noise="0.14934059247053816" total="16.935042538839166">
        <stand>4.9617121127582414e-08 3.374763784467594e-05 8.550432150453332 8.121666012985088e-05 1.1828514102757247e-20 8.794936638324511 0.0009922045956240418 0.8550432150453329</stand>
        <channel-parameters>0.026503603744815533 8.969588642701611 0.035446437731939485 0.016356694728258927 0.01668021899568017 0.0009932621015402 7.424650617254988</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.384065405251146" sigma-channel="20.88116535506825" sigma-noise="0.15527535281058666" total="32.86940756264039">
        <stand>3.1886797905494186e-08 3.468448750357655e-09 0.0015888730090636916 8.34712712730718e-09 1.1482694643649817e-21 14.656898661386233 20.725011352907863 0.00015888730090636916</stand>
        <channel-parameters>0.026830345653890666 0.001504280689333006 3.4925998870491744e-06 0.030737728919053554 0.028866019476775903 20.881105471696163 0.0008247564071576206</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.492069351757323" sigma-channel="14.50889869048623" sigma-noise="0.15443319089880647" total="25.108900755279514">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 2.759133691885546e-21 14.65502192289748 0.002415828814339192 1.425215748519613</stand>
        <channel-parameters>0.027117671578716585 14.392899804758983 0.03406429438434362 0.01751623255767644 0.01742191029372358 0.0024900683708882943 1.8303180420070093</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.38453053586986" sigma-channel="21.573667104030065" sigma-noise="0.15308884479350324" total="33.31397513111305">
        <stand>1.6466376940533285e-08 2.792538229257787e-09 0.0010666593844295665 6.720488980859647e-09 1.1482694643649817e-21 14.653486962785335 20.72799337149763 0.0001066659384429566</stand>
        <channel-parameters>0.02673500706367166 0.0011830524959436253 2.762193717576673e-06 0.029181964395337757 0.030624129288783122 21.57360902920054 0.0004314413842215637</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.493612417782316" sigma-channel="19.40735729368634" sigma-noise="0.14934059247053816" total="28.22509467951598">
        <stand>4.9617121127582414e-08 3.374763784467594e-05 14.250404386740504 8.121666012985086e-05 1.2237858430181354e-21 14.65890111023822 0.001650852465201656 1.42504043867405</stand>
        <channel-parameters>0.026503603744815533 14.950007601134514 0.03544643773193949 0.016356694728258927 0.016680218995680167 0.0016526119674820873 12.374986159893947</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.383186818072428" sigma-channel="20.880442762960907" sigma-noise="0.15527535281058666" total="32.86827001005138">
        <stand>3.1886797905494186e-08 3.4684487503577514e-09 0.001352045874424506 8.347127127306416e-09 3.4448083930949455e-21 14.65639119066242 20.724294160745995 0.0001352045874424506</stand>
        <channel-parameters>0.026830345653890666 0.0014993305800962038 3.4925998870491744e-06 0.030737728919053554 0.028866019476775903 20.88038287787364 0.0008247278513396006</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491541442594215" sigma-channel="14.508404990584804" sigma-noise="0.15443319089880647" total="25.10818463519084">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 14.251920688371241 8.122530166481144e-05 3.610173493263962e-21 14.654516338110206 0.0024168533486104574 1.4251920688371242</stand>
        <channel-parameters>0.027117671578716585 14.392410155664829 0.03406429438434362 0.01751623255767644 0.01742191029372358 0.0024911243895799446 1.8302548977167594</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.383652313802845" sigma-channel="21.572919972684332" sigma-noise="0.15308884479350324" total="33.31282211296832">
        <stand>1.6466376940533285e-08 2.792538229257043e-09 0.00130343140392255 6.720488980859073e-09 2.2965389287299634e-21 14.65298100942121 20.727275523079417 0.00013034314039225495</stand>
        <channel-parameters>0.02673500706367166 0.0011881883301676664 2.762193717576673e-06 0.029181964395337757 0.030624129288783122 21.572861895561545 0.0004314264874792168</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.49341752694998" sigma-channel="19.406684944410202" sigma-noise="0.14934059247053816" total="28.224490873673126">
        <stand>4.9617121127582414e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985088e-05 3.213388363106348e-23 14.658396075465193 0.0016529688608304667 1.4250641246251081</stand>
        <channel-parameters>0.026503603744815533 14.94948770366064 0.03544643773193949 0.016356694728258927 0.016680218995680167 0.001654730618795772 12.374559811542223</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.5197954082656557" sigma-channel="1.4037938416444307" sigma-noise="0.15527535281058666" total="2.8886184387256764">
        <stand>7.187597114426842e-09 6.986305863356461e-06 0.2952110375306075 1.681315982703426e-05 1.0809950589179636e-21 2.5022685355879655 0.0001508143017420023 0.029521103753060742</stand>
        <channel-parameters>0.026830345653890666 0.3025550259973069 0.007034952171840822 0.030291381088368888 0.028454424066648023 0.0001519501865495051 1.3698908726524772</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.9328949105648447" sigma-channel="1.6843481571705596" sigma-noise="0.15443319089880647" total="2.568454994797948">
        <stand>2.7125098109855873e-08 1.686975710299458e-05 0.7122714404781494 4.059855493925177e-05 2.3826591385573373e-20 1.0365979129949006 1.4659957671014052 0.07122714404781492</stand>
        <channel-parameters>0.027117671578716585 0.7195097255620437 0.017026235651750734 0.003933859361991125 0.03877433964923662 1.5110465070406252 0.18310854013066807</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.781308149108881" sigma-channel="1.7372096103316839" sigma-noise="0.15308884479350324" total="2.4928682569904645">
        <stand>9.016783611364623e-08 4.073520922832339e-05 1.7201492650181422 9.803286554282609e-05 1.5160429890066113e-21 0.4295998919895002 0.00012137804519318774 0.17201492650181416</stand>
        <channel-parameters>0.02673500706367166 1.729780214282899 0.04029256890229294 0.004939360559937973 0.005180373928544074 0.00012632976307910078 0.15286640990334918</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329145939879884" sigma-channel="2.0605884752535912" sigma-noise="0.14934059247053816" total="2.829220087684788">
        <stand>1.692864990716847e-07 1.6878907579248395e-05 0.7126566666353508 4.062057636556175e-05 1.4295954831344022e-20 1.0365854795956557 1.4658414134767206 0.07126566666353505</stand>
        <channel-parameters>0.026503603744815533 0.7478425806015911 0.017728563677394615 0.03637791970867187 0.0037508294108544874 1.4674037283195844 1.2373877615184863</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.518887628175287" sigma-channel="1.4033076892972078" sigma-noise="0.15527535281058666" total="2.887590308441564">
        <stand>7.187597114426842e-09 6.986305863356461e-06 0.2948066196663864 1.6813159827034253e-05 2.8314703228825574e-20 2.501402568156835 0.00015044038978670235 0.02948066196663862</stand>
        <channel-parameters>0.026830345653890666 0.3024458990038419 0.007034952171840822 0.030291381088368888 0.028454424066648023 0.00015157345840963608 1.3694167904713088</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.932384079465201" sigma-channel="1.6837674470918054" sigma-noise="0.15443319089880647" total="2.5676897509060193">
        <stand>2.7125098109855873e-08 1.6869757102994576e-05 0.7124389760981552 4.059855493925177e-05 2.3826591385573373e-20 1.0362411350184841 1.4654922555656573 0.07124389760981552</stand>
        <channel-parameters>0.027117671578716585 0.7192562302656569 0.017026235651750734 0.003933859361991125 0.03877433964923662 1.5105275223583905 0.18304564958195355</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.781204299822571" sigma-channel="1.7366145762238137" sigma-noise="0.15308884479350324" total="2.4923794130227526">
        <stand>9.016783611364623e-08 4.073520922832339e-05 1.7200798329672617 9.803286554282609e-05 3.211881539773594e-22 0.42945005955985677 0.0001211699361628401 0.1720079832967261</stand>
        <channel-parameters>0.02673500706367166 1.7291873361118422 0.04029256890229294 0.004939360559937973 0.005180373928544074 0.00012611316406849223 0.1528130943692193</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.9324004551417489" sigma-channel="2.0598762221601135" sigma-noise="0.14934059247053816" total="2.8283500812686024">
        <stand>1.692864990716847e-07 1.6878907579248395e-05 0.7128242000974424 4.062057636556176e-05 1.4295954831344022e-20 1.036226869565214 1.4653347290776784 0.07128242000974423</stand>
        <channel-parameters>0.026503603744815533 0.7475830258914157 0.017728563677394615 0.03637791970867187 0.0037508294108544874 1.4668965038890287 1.236960044687247</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.558478431711288" sigma-channel="4.208523161168543" sigma-noise="0.15527535281058666" total="8.652535688220375">
        <stand>7.187597114426845e-09 6.9863058633564595e-06 0.8852286881572424 1.681315982703426e-05 1.880378853905376e-20 7.505939639332767 0.0004520689932707071 0.08852286881572423</stand>
        <channel-parameters>0.02683034565389067 0.9075559509984555 0.007034952171840821 0.03029138108836889 0.028454424066648012 0.00045547383150864636 4.109198535776262</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.798173874712355" sigma-channel="5.050449145977482" sigma-noise="0.15443319089880647" total="7.690884634939777">
        <stand>2.7125098109855866e-08 1.6869757102994576e-05 2.136981859776315 4.0598554939251764e-05 2.7386226725104817e-20 3.109436961008285 4.397483789768468 0.21369818597763143</stand>
        <channel-parameters>0.027117671578716585 2.158275681389745 0.017026235651750727 0.0039338593619911225 0.03877433964923662 4.532620536439641 0.5492627298432898</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.3438205854103" sigma-channel="5.209199300237187" sigma-noise="0.15308884479350324" total="7.464289115049516">
        <stand>9.016783611364622e-08 4.073520922832338e-05 5.1603783618755195 9.803286554282609e-05 4.5481289670198335e-21 1.2886498435388574 0.0003639260265492156 0.516037836187552</stand>
        <channel-parameters>0.026735007063671656 5.18874776467764 0.04029256890229294 0.004939360559937975 0.005180373928544073 0.0003787726902266937 0.4585459141759177</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.798229617040524" sigma-channel="6.179529513224649" sigma-noise="0.14934059247053816" total="8.475161019667993">
        <stand>1.6928649907168464e-07 1.6878907579248395e-05 2.1381375360899697 4.062057636556175e-05 2.6352784207176333e-20 3.1093978287565256 4.39701755603112 0.2138137536089969</stand>
        <channel-parameters>0.026503603744815533 2.2432681870945976 0.01772856367739462 0.03637791970867187 0.003750829410854487 4.401703960528198 3.7117355677242196</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.557570653173584" sigma-channel="4.20803673476095" sigma-noise="0.15527535281058666" total="8.65150609859339">
        <stand>7.187597114426845e-09 6.986305863356458e-06 0.8848242834337388 1.681315982703426e-05 3.2429851767538905e-21 7.505073671901635 0.00045169508131540705 0.08848242834337387</stand>
        <channel-parameters>0.02683034565389067 0.9074468240049903 0.007034952171840821 0.03029138108836889 0.028454424066648012 0.0004550971033687772 4.108724453595094</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.797663041583765" sigma-channel="5.049868204227835" sigma-noise="0.15443319089880647" total="7.690118024729449">
        <stand>2.7125098109855866e-08 1.686975710299458e-05 2.137149389952599 4.0598554939251764e-05 3.289792015405673e-20 3.1090801830318684 4.3969802782327205 0.2137149389952599</stand>
        <channel-parameters>0.027117671578716585 2.1580221860933575 0.017026235651750727 0.0039338593619911225 0.03877433964923662 4.532101551757406 0.5491998392945752</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.343716738324165" sigma-channel="5.208604056555305" sigma-noise="0.15308884479350324" total="7.463799367065707">
        <stand>9.016783611364622e-08 4.073520922832338e-05 5.1603089320806905 9.803286554282609e-05 1.7922822525438777e-21 1.2885000111092137 0.00036371791751886796 0.5160308932080689</stand>
        <channel-parameters>0.026735007063671656 5.188154886506584 0.04029256890229294 0.004939360559937975 0.005180373928544073 0.00037855609121608525 0.45849259864178793</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.797715476164253" sigma-channel="6.178817084493809" sigma-noise="0.14934059247053816" total="8.474289817957994">
        <stand>1.6928649907168464e-07 1.6878907579248395e-05 2.1383050641084096 4.062057636556176e-05 3.737617106508016e-20 3.109039218726084 4.396510871632077 0.21383050641084095</stand>
        <channel-parameters>0.026503603744815533 2.2430086323844227 0.01772856367739462 0.03637791970867187 0.003750829410854487 4.401196736097642 3.71130785089298</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.116502969240056" sigma-channel="8.416358169530646" sigma-noise="0.15527535281058666" total="17.302250064429746">
        <stand>7.187597114426843e-09 6.9863058633564595e-06 1.7702551517771419 1.681315982703426e-05 2.6584190220203693e-20 15.011446294949964 0.0009039510305637641 0.17702551517771417</stand>
        <channel-parameters>0.02683034565389067 1.815057338500178 0.007034952171840821 0.030291381088368888 0.028454424066648016 0.0009107592989473579 8.218160030461942</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596092331237283" sigma-channel="10.100229987420288" sigma-noise="0.15443319089880647" total="15.378811812484582">
        <stand>2.7125098109855866e-08 1.686975710299458e-05 4.2740474938273145 4.0598554939251764e-05 2.7213986305450064e-20 6.21869553302836 8.794715823769062 0.4274047493827313</stand>
        <channel-parameters>0.027117671578716585 4.316424615131295 0.017026235651750724 0.0039338593619911225 0.038774339649236614 9.064981580538163 1.0984940144122222</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.687589241402405" sigma-channel="10.417756934444872" sigma-noise="0.15308884479350324" total="14.925738157039834">
        <stand>9.016783611364622e-08 4.073520922832338e-05 10.320722005046434 9.803286554282609e-05 1.927128923864156e-21 2.577224770862893 0.0007277479985832575 1.032072200504643</stand>
        <channel-parameters>0.026735007063671663 10.377199090269754 0.04029256890229294 0.004939360559937974 0.005180373928544073 0.0007574370809480833 0.9170651705847704</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.596202161984952" sigma-channel="12.358417079187378" sigma-noise="0.14934059247053816" total="16.94770426628144">
        <stand>1.6928649907168467e-07 1.6878907579248395e-05 4.276358845375582 4.0620576365561744e-05 1.9635407840641187e-20 6.218616352497831 8.793781769862719 0.42763588453755813</stand>
        <channel-parameters>0.026503603744815533 4.486406596834108 0.01772856367739462 0.03637791970867187 0.003750829410854487 8.803154308841115 7.423257277032818</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.115595195947568" sigma-channel="8.415871717406125" sigma-noise="0.15527535281058666" total="17.30122034212558">
        <stand>7.187597114426843e-09 6.9863058633564595e-06 1.7698507914048214 1.681315982703426e-05 2.6584190220203693e-20 15.010580327518836 0.0009035771186084639 0.1769850791404821</stand>
        <channel-parameters>0.02683034565389067 1.8149482115067135 0.007034952171840821 0.030291381088368888 0.028454424066648016 0.0009103825708074888 8.217685948280776</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.595581491268579" sigma-channel="10.099649023937278" sigma-noise="0.15443319089880647" total="15.378045068792678">
        <stand>2.7125098109855866e-08 1.6869757102994576e-05 4.2742150056305155 4.059855493925177e-05 2.7213986305450064e-20 6.218338755051944 8.794212312233313 0.4274215005630514</stand>
        <channel-parameters>0.027117671578716585 4.316171119834909 0.017026235651750724 0.0039338593619911225 0.038774339649236614 9.064462595855929 1.0984311238635078</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687485401742796" sigma-channel="10.41716167110407" sigma-noise="0.15308884479350324" total="14.92524832921668">
        <stand>9.016783611364622e-08 4.073520922832338e-05 10.320652582865986 9.803286554282609e-05 6.340411219563713e-21 2.57707493843325 0.0007275398895529096 1.032065258286599</stand>
        <channel-parameters>0.026735007063671663 10.376606212098695 0.04029256890229294 0.004939360559937974 0.005180373928544073 0.0007572204819374746 0.9170118550506406</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595688014265018" sigma-channel="12.357704633983877" sigma-noise="0.14934059247053816" total="16.946832947707822">
        <stand>1.6928649907168467e-07 1.6878907579248395e-05 4.276526355021176 4.0620576365561744e-05 2.5147101269593102e-20 6.21825774246739 8.793275085463675 0.4276526355021175</stand>
        <channel-parameters>0.026503603744815533 4.486147042123934 0.01772856367739462 0.03637791970867187 0.003750829410854487 8.80264708441056 7.42282956020158</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.193869017270842" sigma-channel="14.026943257526293" sigma-noise="0.15527535281058666" total="28.83592002424151">
        <stand>7.187597114426845e-09 6.986305863356461e-06 2.9502904136028785 1.6813159827034243e-05 3.3281171908142023e-21 25.018788502439566 0.0015064604136211736 0.2950290413602878</stand>
        <channel-parameters>0.026830345653890666 3.0250591885024782 0.007034952171840821 0.030291381088368888 0.028454424066648016 0.0015178065888656403 13.696775356709514</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.326650278386595" sigma-channel="16.83338864575531" sigma-noise="0.15443319089880647" total="25.630182088556367">
        <stand>2.7125098109855866e-08 1.6869757102994576e-05 7.123468348757038 4.059855493925177e-05 5.7413473218249085e-22 10.364373629055128 14.657691869103187 0.7123468348757037</stand>
        <channel-parameters>0.027117671578716585 7.193956526786696 0.017026235651750727 0.003933859361991123 0.038774339649236614 15.108129639336196 1.8308023938374653</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.812614112879654" sigma-channel="17.36260747229006" sigma-noise="0.15308884479350324" total="24.87514413959409">
        <stand>9.016783611364623e-08 4.073520922832338e-05 17.201180191992115 9.803286554282609e-05 2.1561590619621986e-22 4.2953246739616056 0.0012128439612953132 1.7201180191992116</stand>
        <channel-parameters>0.02673500706367166 17.295134191059237 0.04029256890229294 0.004939360559937973 0.005180373928544074 0.0012623229352432693 1.5284241791299065</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.326832227040157" sigma-channel="20.59702272039624" sigma-noise="0.14934059247053816" total="28.24510739029392">
        <stand>1.6928649907168467e-07 1.6878907579248395e-05 7.127320600618002 4.062057636556175e-05 5.7413473218249085e-22 10.36424105081957 14.656134054971517 0.7127320600618001</stand>
        <channel-parameters>0.026503603744815533 7.477257809820121 0.017728563677394615 0.03637791970867187 0.003750829410854487 14.671754773258343 12.371952889444284</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.192961256412673" sigma-channel="14.026456799914964" sigma-noise="0.15527535281058666" total="28.83489028351211">
        <stand>7.187597114426845e-09 6.986305863356461e-06 2.9498861583670597 1.6813159827034247e-05 4.574435299017478e-22 25.01792253500844 0.0015060865016658734 0.29498861583670594</stand>
        <channel-parameters>0.026830345653890666 3.024950061509012 0.007034952171840821 0.030291381088368888 0.028454424066648016 0.001517429860725771 13.696301274528347</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.326139422203575" sigma-channel="16.832807677635536" sigma-noise="0.15443319089880647" total="25.629415305253612">
        <stand>2.7125098109855866e-08 1.6869757102994576e-05 7.123635817006011 4.059855493925177e-05 5.7413473218249085e-22 10.364016851078713 14.657188357567442 0.7123635817006009</stand>
        <channel-parameters>0.027117671578716585 7.193703031490311 0.017026235651750727 0.003933859361991123 0.038774339649236614 15.107610654653962 1.830739503288751</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.81251029082502" sigma-channel="17.362012204755104" sigma-noise="0.15308884479350324" total="24.874654306205194">
        <stand>9.016783611364623e-08 4.0735209228323396e-05 17.201110787861918 9.803286554282609e-05 1.5298461915827028e-21 4.295174841531961 0.0012126358522649653 1.720111078786192</stand>
        <channel-parameters>0.02673500706367166 17.294541312888178 0.04029256890229294 0.004939360559937973 0.005180373928544074 0.0012621063362326609 1.528370863595778</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.3263180630975" sigma-channel="20.59631027167842" sigma-noise="0.14934059247053816" total="28.24423603668214">
        <stand>1.6928649907168467e-07 1.6878907579248395e-05 7.127488066709927 4.062057636556175e-05 5.7413473218249085e-22 10.363882440789132 14.655627370572477 0.7127488066709925</stand>
        <channel-parameters>0.026503603744815533 7.476998255109947 0.017728563677394615 0.03637791970867187 0.003750829410854487 14.67124754882779 12.371525172613044</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.7812193238424285" sigma-channel="1.7803852785731415" sigma-noise="0.15527535281058666" total="2.523217084394463">
        <stand>1.3208468263201167e-07 4.0735703437971604e-05 1.7201700973274487 9.803405490183299e-05 1.047844945597368e-21 0.42914709627086334 0.00015081430174182284 0.17201700973274486</stand>
        <channel-parameters>0.026830345653890666 1.7641205531203696 0.04101934999375219 0.005197687720471037 0.004877568634321489 0.00015195018654932423 0.23494069458939082</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.9327990979636123" sigma-channel="1.6844504628835566" sigma-noise="0.15443319089880647" total="2.5684499850004414">
        <stand>8.263418630403087e-08 1.6875321135980726e-05 0.7125052493537558 4.061194527424551e-05 1.647766681363749e-20 1.0362569152171568 1.4659957671014052 0.07125052493537555</stand>
        <channel-parameters>0.027117671578716585 0.7197464915620443 0.017031851294952813 0.03896563605296905 0.003917129263902657 1.5110465070406252 0.18307836187822762</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.5198017575760177" sigma-channel="0.9399362003228016" sigma-noise="0.15308884479350324" total="2.6937552139273273">
        <stand>1.0391277662839677e-07 6.993665918315166e-06 0.2955218261186799 1.6830872446947663e-05 7.060893539759737e-21 2.5022378786215973 0.00012137804519300823 0.029552182611867976</stand>
        <channel-parameters>0.02673500706367166 0.29698264363105226 0.006917670762751358 0.02875807859013027 0.030185761999170325 0.00012632976307891392 0.8903822392752593</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.9329797100843185" sigma-channel="2.060624372298364" sigma-noise="0.14934059247053816" total="2.8292907195739243">
        <stand>4.601896563712684e-08 1.6875103776263106e-05 0.7124971951242111 4.0611422178958264e-05 2.1644879403279904e-20 1.0368175985243018 1.4658414134767206 0.07124971951242111</stand>
        <channel-parameters>0.026503603744815533 0.7476751566839542 0.017724568397301736 0.0036752209340500325 0.03710957284234922 1.4674037283195844 1.2375272655257525</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.7811159480973071" sigma-channel="1.7797741629752182" sigma-noise="0.15527535281058666" total="2.522712929952824">
        <stand>1.3208468263201167e-07 4.073570343797161e-05 1.7201007383460734 9.803405490183299e-05 7.893861973866027e-22 0.42899880081985553 0.00015044038978652294 0.17201007383460729</stand>
        <channel-parameters>0.026830345653890666 1.7635146152466963 0.04101934999375219 0.005197687720471037 0.004877568634321489 0.00015157345840945526 0.23485950880405546</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.9322875276331661" sigma-channel="1.683870184562145" sigma-noise="0.15443319089880647" total="2.567684462381473">
        <stand>8.263418630403087e-08 1.6875321135980726e-05 0.7126727297348889 4.0611945274245504e-05 1.647766681363749e-20 1.0358986883304786 1.4654922555656573 0.07126727297348888</stand>
        <channel-parameters>0.027117671578716585 0.7194940022918234 0.017031851294952813 0.03896563605296905 0.003917129263902657 1.5105275223583905 0.18301548173911678</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.518894545165484" sigma-channel="0.9396100964475609" sigma-noise="0.15308884479350324" total="2.6927927988263103">
        <stand>1.0391277662839677e-07 6.993665918315167e-06 0.29511741316089685 1.683087244694767e-05 7.636955604112029e-21 2.5013725200824823 0.00012116993616266068 0.02951174131608968</stand>
        <channel-parameters>0.02673500706367166 0.29687372603094003 0.006917670762751358 0.02875807859013027 0.030185761999170325 0.00012611316406830545 0.8900743149597273</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324671508771551" sigma-channel="2.0599113115800463" sigma-noise="0.14934059247053816" total="2.828421205081405">
        <stand>4.601896563712684e-08 1.6875103776263106e-05 0.71266476634988 4.0611422178958264e-05 1.4295954831344022e-20 1.0364619815292617 1.4653347290776784 0.07126647663498799</stand>
        <channel-parameters>0.026503603744815533 0.7474134431420306 0.017724568397301736 0.0036752209340500325 0.03710957284234922 1.4668965038890287 1.2370995006394423</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.343554583221722" sigma-channel="5.338706942490505" sigma-noise="0.15527535281058666" total="7.555096150073581">
        <stand>1.3208468263201167e-07 4.073570343797161e-05 5.160440931874132 9.803405490183302e-05 3.1435348367921044e-21 1.287292993361582 0.0004520689932701685 0.5160440931874132</stand>
        <channel-parameters>0.02683034565389067 5.291755721487436 0.0410193499937522 0.005197687720471038 0.004877568634321492 0.0004554738315081037 0.7047408979828369</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.797885697630581" sigma-channel="5.050744792464137" sigma-noise="0.15443319089880647" total="7.690861533784368">
        <stand>8.263418630403088e-08 1.687532113598073e-05 2.1376832311633636 4.061194527424549e-05 3.289792015405673e-20 3.1084125187647915 4.397483789768468 0.21376832311633634</stand>
        <channel-parameters>0.027117671578716585 2.158986985415911 0.017031851294952813 0.03896563605296905 0.003917129263902657 4.532620536439641 0.5491722054955719</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558498047324755" sigma-channel="2.815932345436602" sigma-noise="0.15308884479350324" total="8.067453371410858">
        <stand>1.0391277662839676e-07 6.993665918315165e-06 0.8861610588279774 1.6830872446947673e-05 8.640930965284395e-22 7.5058482773256765 0.00036392602654867703 0.08861610588279777</stand>
        <channel-parameters>0.026735007063671656 0.8908390132930445 0.006917670762751357 0.028758078590130267 0.030185761999170325 0.00037877269022613323 2.6708387935102453</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.798426545056864" sigma-channel="6.179602075184561" sigma-noise="0.14934059247053816" total="8.475348654692906">
        <stand>4.601896563712683e-08 1.6875103776263106e-05 2.137659159320741 4.061142217895825e-05 1.5329397349272507e-20 3.110097178577866 4.39701755603112 0.21376591593207409</stand>
        <channel-parameters>0.026503603744815533 2.2427637565099388 0.017724568397301743 0.0036752209340500325 0.03710957284234922 4.401703960528198 3.712154031690947</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.343451209674597" sigma-channel="5.338095616500219" sigma-noise="0.15527535281058666" total="7.554591059499">
        <stand>1.3208468263201167e-07 4.073570343797161e-05 5.160371575146433 9.8034054901833e-05 3.87688122316148e-22 1.287144697910575 0.00045169508131486874 0.5160371575146433</stand>
        <channel-parameters>0.02683034565389067 5.291149783613763 0.0410193499937522 0.005197687720471038 0.004877568634321492 0.0004550971033682348 0.7046597121975021</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.797374125271084" sigma-channel="5.0501642813130125" sigma-noise="0.15443319089880647" total="7.690094643569975">
        <stand>8.263418630403088e-08 1.6875321135980726e-05 2.13785070610257 4.0611945274245504e-05 1.6362839867200988e-20 3.108054291878114 4.3969802782327205 0.21378507061025698</stand>
        <channel-parameters>0.027117671578716585 2.1587344961456916 0.017031851294952813 0.03896563605296905 0.003917129263902657 4.532101551757406 0.5491093253564612</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.557590836468505" sigma-channel="2.815605830382313" sigma-noise="0.15308884479350324" total="8.066489424647862">
        <stand>1.0391277662839676e-07 6.993665918315167e-06 0.8857566590107525 1.6830872446947673e-05 2.291086681233609e-20 7.504982918786563 0.00036371791751832954 0.08857566590107528</stand>
        <channel-parameters>0.026735007063671656 0.8907300956929322 0.006917670762751357 0.028758078590130267 0.030185761999170325 0.0003785560912155248 2.6705308691947143</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797913983819751" sigma-channel="6.178888834670967" sigma-noise="0.14934059247053816" total="8.474477943068447">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 2.1378267251015313 4.0611422178958244e-05 3.737617106508016e-20 3.1097415615828257 4.396510871632077 0.21378267251015312</stand>
        <channel-parameters>0.026503603744815533 2.2425020429680154 0.017724568397301743 0.0036752209340500325 0.03710957284234922 4.401196736097642 3.711726266804637</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.687057473811274" sigma-channel="10.676763563950832" sigma-noise="0.15527535281058666" total="15.10730247543366">
        <stand>1.3208468263201167e-07 4.0735703437971604e-05 10.320847181581229 9.8034054901833e-05 3.531222959108252e-21 2.574511838997661 0.0009039510305626871 1.0320847181581227</stand>
        <channel-parameters>0.02683034565389067 10.583208474038033 0.04101934999375221 0.005197687720471038 0.004877568634321492 0.0009107592989462729 1.4094412030730068</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515607449572" sigma-channel="10.10081930048142" sigma-noise="0.15443319089880647" total="15.378764006058347">
        <stand>8.263418630403089e-08 1.687532113598073e-05 4.275450208979844 4.061194527424549e-05 2.7213986305450064e-20 6.216645924086245 8.794715823769062 0.42754502089798424</stand>
        <channel-parameters>0.027117671578716585 4.317847726196714 0.017031851294952813 0.03896563605296906 0.003917129263902658 9.064981580538163 1.0983129709215884</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116542484305624" sigma-channel="5.6310353016165084" sigma-noise="0.15308884479350324" total="16.1320132482672">
        <stand>1.0391277662839676e-07 6.993665918315166e-06 1.7721198955720199 1.6830872446947673e-05 9.295200664846946e-21 15.011263875381797 0.0007277479985821805 0.17721198955720202</stand>
        <channel-parameters>0.026735007063671663 1.7816235677860328 0.006917670762751357 0.028758078590130267 0.030185761999170328 0.0007574370809469625 5.341523624862724</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.59659680785366" sigma-channel="12.35855535997582" sigma-noise="0.14934059247053816" total="16.948075133243545">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 4.275402110720371 4.061142217895825e-05 3.0658794698545013e-20 6.2200165486582115 8.793781769862719 0.427540211072037</stand>
        <channel-parameters>0.026503603744815533 4.485396656248915 0.017724568397301736 0.003675220934050034 0.03710957284234922 8.803154308841115 7.424094180938741</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.686954107683324" sigma-channel="10.676152218225122" sigma-noise="0.15527535281058666" total="15.106797301931111">
        <stand>1.3208468263201167e-07 4.073570343797161e-05 10.320777832459903 9.803405490183302e-05 1.98047046984366e-21 2.574363543546653 0.0009035771186073871 1.0320777832459902</stand>
        <channel-parameters>0.02683034565389067 10.582602536164362 0.04101934999375221 0.005197687720471038 0.004877568634321492 0.0009103825708064039 1.4093600172876717</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.595004028249631" sigma-channel="10.10023876748814" sigma-noise="0.15443319089880647" total="15.377996982242086">
        <stand>8.263418630403089e-08 1.687532113598073e-05 4.2756176655520255 4.061194527424549e-05 2.7213986305450064e-20 6.216287697199568 8.794212312233313 0.4275617665552024</stand>
        <channel-parameters>0.027117671578716585 4.3175952369264925 0.017031851294952813 0.03896563605296906 0.003917129263902658 9.064462595855929 1.0982500907824777</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115635278700038" sigma-channel="5.630708747934396" sigma-noise="0.15308884479350324" total="16.13104916231881">
        <stand>1.0391277662839676e-07 6.993665918315165e-06 1.77171554010544 1.683087244694767e-05 1.728186193056879e-21 15.010398516842685 0.0007275398895518326 0.17717155401054405</stand>
        <channel-parameters>0.026735007063671663 1.7815146501859205 0.006917670762751357 0.028758078590130267 0.030185761999170328 0.0007572204819363537 5.341215700547195</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.596084239773107" sigma-channel="12.357842102599447" sigma-noise="0.14934059247053816" total="16.94720430458231">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 4.275569658124174 4.0611422178958244e-05 2.5147101269593102e-20 6.219660931663172 8.793275085463675 0.4275569658124173</stand>
        <channel-parameters>0.026503603744815533 4.485134942706993 0.017724568397301736 0.003675220934050034 0.03710957284234922 8.80264708441056 7.42366641605243</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.811727991418273" sigma-channel="17.794279609127305" sigma-noise="0.15527535281058666" total="25.177731257666316">
        <stand>1.3208468263201167e-07 4.073570343797162e-05 17.201388843912646 9.8034054901833e-05 1.681544754547669e-21 4.290803633179096 0.001506460413619379 1.720138884391265</stand>
        <channel-parameters>0.026830345653890666 17.638478810772163 0.0410193499937522 0.005197687720471037 0.004877568634321491 0.0015178065888638325 2.3490416098598983</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.325688825660567" sigma-channel="16.8343701971244" sigma-noise="0.15443319089880647" total="25.63010179711628">
        <stand>8.263418630403088e-08 1.6875321135980726e-05 7.1258061889270685 4.0611945274245504e-05 4.593077857459927e-21 10.360957131181516 14.657691869103187 0.7125806188927066</stand>
        <channel-parameters>0.027117671578716585 7.196328713904448 0.017031851294952816 0.03896563605296905 0.003917129263902657 15.108129639336196 1.8305006581562775</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.19393506493618" sigma-channel="9.384713118218132" sigma-noise="0.15308884479350324" total="26.885509862412437">
        <stand>1.0391277662839677e-07 6.993665918315169e-06 2.9533983215635606 1.6830872446947663e-05 1.2296729667368034e-21 25.01848467278995 0.0012128439612935184 0.29533983215635606</stand>
        <channel-parameters>0.02673500706367166 2.9693363071100185 0.006917670762751358 0.028758078590130267 0.030185761999170325 0.0012623229352414012 8.902436733332701</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.32749049670676" sigma-channel="20.597250628763582" sigma-noise="0.14934059247053816" total="28.245724012263366">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 7.125726055450296 4.0611422178958264e-05 1.7224041965474727e-21 10.36657570876534 14.656134054971517 0.7125726055450295</stand>
        <channel-parameters>0.026503603744815533 7.475573855900885 0.01772456839730174 0.003675220934050033 0.03710957284234922 14.671754773258343 12.373347713269125</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.811624642877863" sigma-channel="17.793668259191133" sigma-noise="0.15527535281058666" total="25.177226077789236">
        <stand>1.3208468263201167e-07 4.0735703437971604e-05 17.201319512822575 9.8034054901833e-05 2.126583273756509e-21 4.29065533772809 0.001506086501664079 1.720131951282257</stand>
        <channel-parameters>0.026830345653890666 17.6378728728985 0.0410193499937522 0.005197687720471037 0.004877568634321491 0.0015174298607239633 2.348960424074563</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.32517723024553" sigma-channel="16.833789659471137" sigma-noise="0.15443319089880647" total="25.62933473366347">
        <stand>8.263418630403088e-08 1.6875321135980726e-05 7.12597360195938 4.0611945274245504e-05 4.0189431252774365e-21 10.360598904294838 14.657188357567442 0.7125973601959378</stand>
        <channel-parameters>0.027117671578716585 7.196076224634227 0.017031851294952816 0.03896563605296905 0.003917129263902657 15.107610654653962 1.8304377780171661</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.19302787177783" sigma-channel="9.384386556293641" sigma-noise="0.15308884479350324" total="26.88454575737741">
        <stand>1.0391277662839677e-07 6.993665918315167e-06 2.9529940712322067 1.6830872446947663e-05 4.136230048410664e-21 25.017619314250844 0.001212635852263171 0.2952994071232207</stand>
        <channel-parameters>0.02673500706367166 2.9692273895099066 0.006917670762751358 0.028758078590130267 0.030185761999170325 0.001262106336230793 8.90212880901717</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.326977912404004" sigma-channel="20.59653736778967" sigma-noise="0.14934059247053816" total="28.244853148527216">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 7.1258935592906125 4.0611422178958264e-05 1.7224041965474727e-21 10.3662200917703 14.655627370572477 0.7125893559290611</stand>
        <channel-parameters>0.026503603744815533 7.475312142358961 0.01772456839730174 0.003675220934050033 0.03710957284234922 14.67124754882779 12.372919948382822</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.9326919482107556" sigma-channel="1.8333459991194765" sigma-noise="0.15527535281058666" total="2.6684388983742027">
        <stand>8.499591378809235e-08 1.687715135093915e-05 0.7125836905136176 4.06163498475945e-05 3.1003275537854506e-21 1.0364099053568094 1.4657078159294146 0.07125836905136176</stand>
        <channel-parameters>0.026830345653890666 0.7308890890620862 0.01699466855201979 0.003990322152516643 0.03707735446837592 1.4767470557171665 0.8023574554496957</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.7814262630959135" sigma-channel="1.7390581073309215" sigma-noise="0.15443319089880647" total="2.4943240050106694">
        <stand>2.1869265274828115e-07 4.0738261755405676e-05 1.7202781609670859 9.804021171785977e-05 3.1518819372075017e-21 0.4295683529953768 0.00017049888887184317 0.17202781609670859</stand>
        <channel-parameters>0.027117671578716585 1.7375173044708432 0.04111613702885596 0.005130041523115377 0.00510945428275133 0.00017573839997744382 0.053650328691200906</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.9327365941850685" sigma-channel="1.7650702928449074" sigma-noise="0.15308884479350324" total="2.6219039028129756">
        <stand>1.8515957053600154e-08 1.6868797032285483e-05 0.7122297430032055 4.059624444460795e-05 1.2056829375832309e-20 1.0364403713612416 1.4659188853055485 0.07122297430032053</stand>
        <channel-parameters>0.02673500706367166 0.7163148773702277 0.016685495903862146 0.03748348448732183 0.0039714615241749065 1.5257222603896656 0.5216548368422654</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.5200672781210667" sigma-channel="2.13574111034834" sigma-noise="0.14934059247053816" total="3.30672523643074">
        <stand>9.671836952954677e-08 6.986177891242365e-06 0.29520565606103255 1.6812851850880647e-05 7.181583080232742e-21 2.5025429525367002 0.00011605946432307904 0.02952056560610325</stand>
        <channel-parameters>0.026503603744815533 0.309530657507077 0.007337850451812942 0.02791727914746106 0.028474067679269476 0.00011618316216794804 2.112636839811981</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.9321775411142252" sigma-channel="1.8327137997337881" sigma-noise="0.15527535281058666" total="2.6676319756127014">
        <stand>8.499591378809235e-08 1.687715135093915e-05 0.7127511956063622 4.061634984759452e-05 1.7798176697657218e-20 1.036051443278703 1.4652006844883452 0.07127511956063623</stand>
        <channel-parameters>0.026830345653890666 0.7306404200105385 0.01699466855201979 0.003990322152516643 0.03707735446837592 1.4762361047252144 0.8020798416584564</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.7813233447113197" sigma-channel="1.7384554818766436" sigma-noise="0.15443319089880647" total="2.4938303734078753">
        <stand>2.1869265274828115e-07 4.0738261755405676e-05 1.7202087337054177 9.804021171785976e-05 5.225803487604401e-22 0.429422343891176 0.00017122334400261274 0.17202087337054175</stand>
        <channel-parameters>0.027117671578716585 1.736914707527175 0.04111613702885596 0.005130041523115377 0.00510945428275133 0.00017648511795536912 0.053632093103116986</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.932222020083773" sigma-channel="1.7644621008248607" sigma-noise="0.15308884479350324" total="2.621115150950852">
        <stand>1.8515957053600154e-08 1.6868797032285483e-05 0.7123972530604107 4.059624444460795e-05 4.7079048038964255e-21 1.0360824001974753 1.4654112898211695 0.07123972530604104</stand>
        <channel-parameters>0.02673500706367166 0.7160730409493501 0.016685495903862146 0.03748348448732183 0.0039714615241749065 1.5251939571270818 0.5214742063838468</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.5191616518314874" sigma-channel="2.1350045915461826" sigma-noise="0.14934059247053816" total="3.3055593545633215">
        <stand>9.671836952954677e-08 6.986177891242365e-06 0.2948011936623845 1.681285185088064e-05 7.516266063639025e-21 2.5016791546249166 0.00011755598202388445 0.02948011936623844</stand>
        <channel-parameters>0.026503603744815533 0.3094258277410261 0.007337850451812942 0.02791727914746106 0.028474067679269476 0.00011768127487882412 2.1119076251425546</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.797561411444916" sigma-channel="5.497660358501262" sigma-noise="0.15527535281058666" total="7.991251352078837">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 2.137918579354962 4.061634984759451e-05 3.685944980611592e-20 3.1088712539923224 4.396616316347174 0.21379185793549618</stand>
        <channel-parameters>0.02683034565389067 2.1924185981347106 0.016994668552019792 0.003990322152516644 0.03707735446837593 4.429730216159547 2.4067947525578477</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175858448324" sigma-channel="5.214670999693842" sigma-noise="0.15443319089880647" total="7.468390646686945">
        <stand>2.186926527482811e-07 4.073826175540568e-05 5.160765054511643 9.804021171785976e-05 1.1881056681946362e-21 1.2885590498819295 0.000512221121746299 0.5160765054511641</stand>
        <channel-parameters>0.027117671578716585 5.2119493164688615 0.04111613702885596 0.005130041523115377 0.00510945428275133 0.0005279619179102567 0.1609327504855188</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.797695182373339" sigma-channel="5.292778665641778" sigma-noise="0.15308884479350324" total="7.851764873300015">
        <stand>1.8515957053600157e-08 1.6868797032285483e-05 2.136856741788267 4.059624444460796e-05 3.0658794698545013e-20 3.1089631429199587 4.397249060432266 0.2136856741788267</stand>
        <channel-parameters>0.026735007063671656 2.1487027956898053 0.016685495903862146 0.03748348448732183 0.0039714615241749065 4.576638477906413 1.5647838800683773</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.5592961950543165" sigma-channel="6.405021609514144" sigma-noise="0.14934059247053816" total="9.90906470841044">
        <stand>9.671836952954677e-08 6.986177891242362e-06 0.8852124992133672 1.681285185088066e-05 1.05213623827944e-20 7.5067650596983135 0.00034967491067004254 0.0885212499213367</stand>
        <channel-parameters>0.026503603744815533 0.9284871427551799 0.007337850451812943 0.02791727914746106 0.028474067679269483 0.0003500475992147202 6.337181304766515</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.79704700231867" sigma-channel="5.497027958376966" sigma-noise="0.15527535281058666" total="7.99044308893195">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 2.1380860790049767 4.061634984759451e-05 1.4812676090308266e-20 3.1085127919142157 4.396109184906104 0.21380860790049766</stand>
        <channel-parameters>0.02683034565389067 2.192169929083164 0.016994668552019792 0.003990322152516644 0.03707735446837593 4.429219265167595 2.406517138766609</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.344072942263775" sigma-channel="5.214068154563058" sigma-noise="0.15443319089880647" total="7.467896085452422">
        <stand>2.186926527482811e-07 4.073826175540569e-05 5.160695629505868 9.804021171785976e-05 1.1881056681946362e-21 1.288413040777729 0.0005129455768770686 0.5160695629505868</stand>
        <channel-parameters>0.027117671578716585 5.211346719525193 0.04111613702885596 0.005130041523115377 0.00510945428275133 0.000528708635888182 0.16091451489743488</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.797180606243322" sigma-channel="5.292170263999807" sigma-noise="0.15308884479350324" total="7.850974798008696">
        <stand>1.8515957053600157e-08 1.6868797032285483e-05 2.1370242464025813 4.059624444460794e-05 2.5147101269593102e-20 3.1086051717561927 4.396741464947887 0.2137024246402581</stand>
        <channel-parameters>0.026735007063671656 2.1484609592689288 0.016685495903862146 0.03748348448732183 0.0039714615241749065 4.576110174643829 1.5646032496099593</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.558390570317383" sigma-channel="6.40428492220772" sigma-noise="0.14934059247053816" total="9.907897657466963">
        <stand>9.671836952954677e-08 6.986177891242362e-06 0.8848080499568838 1.6812851850880658e-05 5.020244751094239e-22 7.505901261786534 0.0003511714283708479 0.08848080499568836</stand>
        <channel-parameters>0.026503603744815533 0.928382312989129 0.007337850451812943 0.02791727914746106 0.028474067679269483 0.0003515457119255963 6.33645209009709</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865616665691" sigma-channel="10.994677180810138" sigma-noise="0.15527535281058666" total="15.979610302318198">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 4.275920917719799 4.061634984759451e-05 2.4113658751664618e-20 6.21756327694559 8.792979066973814 0.4275920917719799</stand>
        <channel-parameters>0.02683034565389067 4.384712861743648 0.016994668552019795 0.003990322152516645 0.037077354468375935 8.859204956823119 4.813450698220075</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.688300252962303" sigma-channel="10.428684114830837" sigma-noise="0.15443319089880647" total="14.933889790501679">
        <stand>2.1869265274828105e-07 4.073826175540568e-05 10.321495392713464 9.804021171785976e-05 3.7963537808668415e-22 2.577045095211759 0.001024804471057983 1.0321495392713465</stand>
        <channel-parameters>0.027117671578716585 10.423597334465889 0.04111613702885596 0.005130041523115377 0.00510945428275133 0.0010562971948094764 0.3218563831769956</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.595133075020993" sigma-channel="10.584911052268838" sigma-noise="0.15308884479350324" total="15.70066524725271">
        <stand>1.8515957053600154e-08 1.6868797032285483e-05 4.273797245068831 4.059624444460795e-05 3.9270815681282374e-20 6.217747300258035 8.794244323122344 0.42737972450688305</stand>
        <channel-parameters>0.026735007063671663 4.297284673169172 0.01668549590386215 0.03748348448732183 0.0039714615241749065 9.153012804181532 3.129477444907546</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139572822043" sigma-channel="12.809400107600265" sigma-noise="0.14934059247053816" total="19.81568010118444">
        <stand>9.67183695295468e-08 6.986177891242363e-06 1.7702227516204596 1.681285185088066e-05 1.0019337907684977e-20 15.013098220440737 0.0007000980801904878 0.17702227516204583</stand>
        <channel-parameters>0.026503603744815533 1.8569218706273352 0.007337850451812942 0.027917279147461064 0.028474067679269473 0.0007008442547848786 12.673998002198319</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.594351200696854" sigma-channel="10.994044761856793" sigma-noise="0.15527535281058666" total="15.978801908340996">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 4.27608839900008 4.061634984759451e-05 2.4113658751664618e-20 6.217204814867484 8.792471935532744 0.4276088399000078</stand>
        <channel-parameters>0.02683034565389067 4.384464192692101 0.016994668552019795 0.003990322152516645 0.037077354468375935 8.858694005831167 4.813173084428836</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.688197344203838" sigma-channel="10.428081249093067" sigma-noise="0.15443319089880647" total="14.933395147011398">
        <stand>2.1869265274828105e-07 4.0738261755405676e-05 10.321425975321553 9.804021171785976e-05 3.7963537808668415e-22 2.576899086107558 0.0010255289261887526 1.0321425975321552</stand>
        <channel-parameters>0.027117671578716585 10.422994737522224 0.04111613702885596 0.005130041523115377 0.00510945428275133 0.0010570439127874016 0.3218381475889119</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.594618492051735" sigma-channel="10.584302630963702" sigma-noise="0.15308884479350324" total="15.699875042638187">
        <stand>1.8515957053600154e-08 1.6868797032285486e-05 4.273964731312866 4.059624444460796e-05 1.7224041965474725e-20 6.217389329094269 8.793736727637963 0.42739647313128654</stand>
        <channel-parameters>0.026735007063671663 4.297042836748295 0.01668549590386215 0.03748348448732183 0.0039714615241749065 9.152484500918952 3.129296814449128</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117233953330237" sigma-channel="12.808663404490632" sigma-noise="0.14934059247053816" total="19.814512944350096">
        <stand>9.67183695295468e-08 6.986177891242365e-06 1.7698183467200428 1.6812851850880658e-05 1.0040489502188477e-21 15.012234422528957 0.0007015945978912932 0.1769818346720042</stand>
        <channel-parameters>0.026503603744815533 1.856817040861283 0.007337850451812942 0.027917279147461064 0.028474067679269473 0.0007023423674957545 12.67326878752889</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.324604562089593" sigma-channel="18.32413477207864" sigma-noise="0.15527535281058666" total="26.63152956669267">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 7.1265907117329075 4.061634984759451e-05 5.7413473218249085e-22 10.362485974216614 14.654796067809336 0.7126590711732905</stand>
        <channel-parameters>0.026830345653890666 7.307771879888897 0.016994668552019792 0.003990322152516644 0.03707735446837593 14.765171277707882 8.02232529243638</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.813799442458745" sigma-channel="17.38081249000411" sigma-noise="0.15443319089880647" total="24.888711155848902">
        <stand>2.1869265274828105e-07 4.073826175540568e-05 17.20246917303397 9.804021171785976e-05 1.1241602910409124e-22 4.295026488984863 0.0017082489368068952 1.7202469173033967</stand>
        <channel-parameters>0.027117671578716585 17.372461358461926 0.04111613702885596 0.005130041523115377 0.00510945428275133 0.0017607442306751026 0.5364212267656311</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.325050270345027" sigma-channel="17.64119398176151" sigma-noise="0.15308884479350324" total="26.1666338921899">
        <stand>1.8515957053600154e-08 1.6868797032285483e-05 7.123051258969857 4.059624444460796e-05 1.1482694643649817e-21 10.36279284337547 14.656904673375779 0.7123051258969856</stand>
        <channel-parameters>0.02673500706367166 7.162060509808327 0.016685495903862146 0.03748348448732183 0.0039714615241749065 15.254845239215035 5.21573553135977</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.19659740783956" sigma-channel="21.348656914026865" sigma-noise="0.14934059247053816" total="33.02508100789662">
        <stand>9.671836952954677e-08 6.986177891242366e-06 2.9502363984932543 1.681285185088064e-05 9.916299225647049e-22 25.021542434763976 0.001167328972884415 0.29502363984932545</stand>
        <channel-parameters>0.026503603744815533 3.0948348411235425 0.007337850451812944 0.027917279147461064 0.028474067679269483 0.0011685731288784231 21.123086932107388</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.32409012990056" sigma-channel="18.32350234910821" sigma-noise="0.15527535281058666" total="26.630721134086563">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 7.126758149466892 4.061634984759452e-05 2.2965389287299634e-21 10.36212751213851 14.654288936368262 0.7126758149466892</stand>
        <channel-parameters>0.026830345653890666 7.307523210837351 0.016994668552019792 0.003990322152516644 0.03707735446837593 14.764660326715926 8.02204767864514</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.81369655130419" sigma-channel="17.38020961986991" sigma-noise="0.15443319089880647" total="24.888216506270922">
        <stand>2.1869265274828105e-07 4.0738261755405676e-05 17.202399773691063 9.804021171785976e-05 7.089778992624607e-22 4.294880479880663 0.0017089733919376645 1.7202399773691062</stand>
        <channel-parameters>0.027117671578716585 17.37185876151826 0.04111613702885596 0.005130041523115377 0.00510945428275133 0.0017614909486530275 0.5364029911775475</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.324535671163535" sigma-channel="17.640585556261314" sigma-noise="0.15308884479350324" total="26.165843649082813">
        <stand>1.8515957053600154e-08 1.686879703228548e-05 7.123218701666308 4.059624444460796e-05 8.037886250554873e-21 10.362434872211706 14.656397077891404 0.7123218701666306</stand>
        <channel-parameters>0.02673500706367166 7.161818673387452 0.016685495903862146 0.03748348448732183 0.0039714615241749065 15.254316935952449 5.2155549009013535</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.19569180078185" sigma-channel="21.347920207545762" sigma-noise="0.14934059247053816" total="33.023913837101226">
        <stand>9.671836952954677e-08 6.986177891242366e-06 2.9498320987409166 1.681285185088064e-05 1.1613753231196358e-21 25.02067863685219 0.00116882549058522 0.29498320987409177</stand>
        <channel-parameters>0.026503603744815533 3.094730011357491 0.007337850451812944 0.027917279147461064 0.028474067679269483 0.0011700712415892989 21.122357717437968</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.3071716142494068" sigma-channel="1.890286417553241" sigma-noise="0.15527535281058666" total="2.9866928253797598">
        <stand>4.708876884391934e-08 2.3858552087032457e-05 1.0075866072550383 5.741770505423848e-05 1.09946801212947e-20 1.4659182279643392 1.4658586302311567 0.10075866072550387</stand>
        <channel-parameters>0.026830345653890666 1.0332337527114626 0.0240246814417324 0.009188009872987684 0.032199785834054445 1.476899005903716 0.5674167608603048</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.307224923426835" sigma-channel="1.827278938029551" sigma-noise="0.15443319089880647" total="2.9472164452410947">
        <stand>1.360584664442502e-07 2.3862940619424966e-05 1.0075358404384083 5.742826644361427e-05 7.836939094291e-21 1.4657297054440221 1.466166265990277 0.10075358404384084</stand>
        <channel-parameters>0.027117671578716585 1.0177731961877992 0.02408428573390316 0.0338355945298537 0.009026583546653992 1.5112222454406026 0.1294280331870267</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.3070381910577313" sigma-channel="1.869078647855154" sigma-noise="0.15308884479350324" total="2.973098787673761">
        <stand>8.539681957479661e-08 2.386246295060065e-05 1.0075148553315747 5.7427116891555616e-05 1.8027830590530213e-20 1.4655763752923887 1.466040263350742 0.10075148553315745</stand>
        <channel-parameters>0.02673500706367166 1.0132948513565374 0.02360316666661352 0.008725405897191571 0.03415722352334525 1.525848590152745 0.36872740243299384</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.307412161114649" sigma-channel="2.0098546183411776" sigma-noise="0.14934059247053816" total="3.063652898206092">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 1.0077027117114403 5.742427402983892e-05 1.3061565157151667e-20 1.466117376671683 1.4659574729410438 0.10077027117114402</stand>
        <channel-parameters>0.026503603744815533 1.0572042874504781 0.025062418849114684 0.031592500081511106 0.008635505163079742 1.4675199114817525 0.875109574286229</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.3064222362613065" sigma-channel="1.8896301638690352" sigma-noise="0.15527535281058666" total="2.985698598873432">
        <stand>4.708876884391934e-08 2.3858552087032457e-05 1.0073496848468815 5.741770505423849e-05 1.8343604693230583e-20 1.4654107572405264 1.4653511248781317 0.10073496848468814</stand>
        <channel-parameters>0.026830345653890666 1.032871906582979 0.0240246814417324 0.009188009872987684 0.032199785834054445 1.476387678183624 0.5672203328544009</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.3066887740342668" sigma-channel="1.826649514524169" sigma-noise="0.15443319089880647" total="2.946406482415194">
        <stand>1.360584664442502e-07 2.3862940619424966e-05 1.0077727325246197 5.742826644361427e-05 4.880145223551172e-22 1.4652241206567462 1.46566347890966 0.10077727325246198</stand>
        <channel-parameters>0.027117671578716585 1.0174183219563526 0.02408428573390316 0.0338355945298537 0.009026583546653992 1.5107040074763458 0.1293833886359998</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.306498624632357" sigma-channel="1.8684348093365215" sigma-noise="0.15308884479350324" total="2.9722753466951155">
        <stand>8.539681957479661e-08 2.3862462950600655e-05 1.0077517226024135 5.742711689155561e-05 3.329981446658447e-21 1.465070421928265 1.4655324597573325 0.10077517226024131</stand>
        <channel-parameters>0.02673500706367166 1.0129494366250327 0.02360316666661352 0.008725405897191571 0.03415722352334525 1.5253200702911505 0.3686001085758804</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.3066657894562423" sigma-channel="2.0091629026914006" sigma-noise="0.14934059247053816" total="3.0626369759340686">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 1.0074657569143175 5.7424274029838905e-05 1.3061565157151667e-20 1.4656123418986586 1.465452285059702 0.10074657569143172</stand>
        <channel-parameters>0.026503603744815533 1.0568407976236098 0.025062418849114684 0.031592500081511106 0.008635505163079742 1.4670141851639074 0.874808124503112</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.920765459351904" sigma-channel="5.668496772600982" sigma-noise="0.15527535281058666" total="8.947232009931149">
        <stand>4.708876884391933e-08 2.3858552087032453e-05 3.0225228955078074 5.7417705054238485e-05 1.0937266648076451e-20 4.397247213169205 4.397068385340444 0.30225228955078076</stand>
        <channel-parameters>0.02683034565389067 3.0993394120059037 0.024024681441732407 0.00918800987298768 0.03219978583405445 4.430185689991055 1.7020538545750103</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.92113858023663" sigma-channel="5.4793521950265855" sigma-noise="0.15443319089880647" total="8.828890606097335">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 3.0228444172500946 5.742826644361426e-05 1.2487430424969176e-20 4.39668353154479 4.397996010890213 0.3022844417250094</stand>
        <channel-parameters>0.027117671578716585 3.0529647143319507 0.024084285733903164 0.033835594529853685 0.009026583546653989 4.5331484983575505 0.3882394550100532</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574965839517" sigma-channel="5.60479770215506" sigma-noise="0.15308884479350324" total="8.90682610890588">
        <stand>8.539681957479661e-08 2.3862462950600648e-05 3.0227814371138177 5.742711689155563e-05 3.203671805578299e-20 4.396223172513042 4.397612986458816 0.3022781437113817</stand>
        <channel-parameters>0.026735007063671656 3.0395391393381077 0.023603166666613513 0.008725405897191571 0.03415722352334524 4.577017250596639 1.106054913441868</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.92149010632044" sigma-channel="6.02727745184005" sigma-noise="0.14934059247053816" total="9.179183045669733">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 3.022871176487521 5.742427402983892e-05 6.114534897743528e-21 4.397847095242024 4.39736723094179 0.30228711764875205</stand>
        <channel-parameters>0.026503603744815533 3.1712493725245663 0.025062418849114684 0.031592500081511106 0.008635505163079744 4.402054008127412 2.62502727307557</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016084759172" sigma-channel="5.6678403213605195" sigma-noise="0.15527535281058666" total="8.94623646887093">
        <stand>4.708876884391933e-08 2.3858552087032453e-05 3.0222859807979514 5.7417705054238506e-05 1.0937266648076451e-20 4.396739742445391 4.39656087998742 0.30222859807979513</stand>
        <channel-parameters>0.02683034565389067 3.098977565877421 0.024024681441732407 0.00918800987298768 0.03219978583405445 4.429674362270965 1.7018574265691069</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.920602427445054" sigma-channel="5.4787225583869095" sigma-noise="0.15443319089880647" total="8.828079544328267">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 3.02308130163899 5.742826644361424e-05 1.2487430424969176e-20 4.396177946757514 4.3974932238095965 0.302308130163899</stand>
        <channel-parameters>0.027117671578716585 3.052609840100504 0.024084285733903164 0.033835594529853685 0.009026583546653989 4.532630260393294 0.3881948104590263</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.920035396015244" sigma-channel="5.604153657484751" sigma-noise="0.15308884479350324" total="8.906001588434833">
        <stand>8.539681957479661e-08 2.3862462950600648e-05 3.023018296688147 5.742711689155563e-05 2.1013331197879165e-20 4.395717219148921 4.397105182865407 0.30230182966881464</stand>
        <channel-parameters>0.026735007063671656 3.0391937246066028 0.023603166666613513 0.008725405897191571 0.03415722352334524 4.576488730735047 1.1059276195847547</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920743738057906" sigma-channel="6.026585553156234" sigma-noise="0.14934059247053816" total="9.178165934975167">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 3.022634229389752 5.742427402983892e-05 3.9184695471455e-20 4.397342060468999 4.396862043060448 0.3022634229389751</stand>
        <channel-parameters>0.026503603744815533 3.1708858826976987 0.025062418849114684 0.031592500081511106 0.008635505163079744 4.401548281809568 2.6247258232924535</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.841156224981214" sigma-channel="11.336345340217695" sigma-noise="0.15527535281058666" total="17.89174227827469">
        <stand>4.7088768843919325e-08 2.3858552087032457e-05 6.0449273206694345 5.741770505423849e-05 2.1874533296152902e-20 8.794240690976503 8.793883018004378 0.6044927320669434</stand>
        <channel-parameters>0.02683034565389067 6.198497900947565 0.024024681441732403 0.00918800987298768 0.032199785834054445 8.860115716122065 3.4040094951470694</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.842009081867303" sigma-channel="10.958041648170278" sigma-noise="0.15443319089880647" total="17.65513358193538">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 6.045807289684226 5.742826644361427e-05 1.395147399203453e-20 8.793114270695943 8.79574062824012 0.6045807289684225</stand>
        <channel-parameters>0.027117671578716585 6.105751991548177 0.02408428573390316 0.033835594529853685 0.009026583546653989 9.066037877732974 0.7764565877445929</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.840880144508299" sigma-channel="11.208936862864942" sigma-noise="0.15308884479350324" total="17.811054571943146">
        <stand>8.539681957479661e-08 2.3862462950600648e-05 6.0456813170030275 5.7427116891555616e-05 8.956501822046858e-21 8.792193368344023 8.794972071120926 0.6045681317003028</stand>
        <channel-parameters>0.026735007063671663 6.078905571310463 0.023603166666613513 0.008725405897191571 0.03415722352334524 9.153770241262482 2.2120461799551796</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607022090677" sigma-channel="12.053909898586449" sigma-noise="0.14934059247053816" total="18.355838733869774">
        <stand>1.4273733516667362e-07 2.386128166750547e-05 6.0456238664331305 5.742427402983892e-05 1.2056829375832308e-21 8.795441673097537 8.79448186794291 0.604562386643313</stand>
        <channel-parameters>0.026503603744815533 6.342317000135698 0.025062418849114688 0.031592500081511106 0.008635505163079742 8.803855153095903 5.249903821259582</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840406861849493" sigma-channel="11.335688870447187" sigma-noise="0.15527535281058666" total="17.890746622326894">
        <stand>4.7088768843919325e-08 2.3858552087032457e-05 6.044690431942084 5.741770505423849e-05 1.0851146438249078e-20 8.79373322025269 8.793375512651354 0.6044690431942082</stand>
        <channel-parameters>0.02683034565389067 6.1981360548190825 0.024024681441732403 0.00918800987298768 0.032199785834054445 8.859604388401975 3.4038130671411655</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.841472917614515" sigma-channel="10.957411991538162" sigma-noise="0.15443319089880647" total="17.654322408175613">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 6.0460441480939435 5.742826644361425e-05 2.9280871341307034e-21 8.792608685908666 8.795237841159501 0.6046044148093941</stand>
        <channel-parameters>0.027117671578716585 6.105397117316732 0.02408428573390316 0.033835594529853685 0.009026583546653989 9.065519639768718 0.7764119431935661</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840340563223313" sigma-channel="11.20829279885776" sigma-noise="0.15308884479350324" total="17.81022994139412">
        <stand>8.539681957479661e-08 2.3862462950600648e-05 6.0459181506009 5.7427116891555616e-05 1.997988867995068e-20 8.791687414979899 8.794464267527518 0.6045918150600899</stand>
        <channel-parameters>0.026735007063671663 6.07856015657896 0.023603166666613513 0.008725405897191571 0.03415722352334524 9.153241721400889 2.2119188860980663</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841860665290838" sigma-channel="12.05321798273574" sigma-noise="0.14934059247053816" total="18.354821519950267">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 6.045386945321416 5.742427402983892e-05 1.2229069795487056e-20 8.794936638324511 8.793976680061569 0.6045386945321415</stand>
        <channel-parameters>0.026503603744815533 6.341953510308827 0.025062418849114688 0.031592500081511106 0.008635505163079742 8.803349426778059 5.249602371476464</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.068343906759615" sigma-channel="18.893576303399843" sigma-noise="0.15527535281058666" total="29.818447755845977">
        <stand>4.708876884391933e-08 2.385855208703246e-05 10.07479987407692 5.741770505423848e-05 2.0094715626387183e-21 14.656898661386233 14.656302528222955 1.0074799874076916</stand>
        <channel-parameters>0.026830345653890666 10.330709219536448 0.0240246814417324 0.009188009872987683 0.032199785834054445 14.766689084296747 5.673283682576482</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.06983642578885" sigma-channel="18.26306915144643" sigma-noise="0.15443319089880647" total="29.424154994725328">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 10.076424466402697 5.7428266443614276e-05 1.435336830456227e-21 14.655021922897479 14.659400118039992 1.0076424466402698</stand>
        <channel-parameters>0.027117671578716585 10.176135027836478 0.02408428573390316 0.033835594529853685 0.00902658354665399 15.109890383566869 1.2940794313906456</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.067953724495396" sigma-channel="18.681227095312654" sigma-noise="0.15308884479350324" total="29.684038994323277">
        <stand>8.539681957479661e-08 2.386246295060065e-05 10.076214503660195 5.742711689155563e-05 5.7413473218249085e-22 14.653486962785333 14.658117517337077 1.0076214503660192</stand>
        <channel-parameters>0.02673500706367166 10.131394147273607 0.023603166666613513 0.008725405897191573 0.034157223523345256 15.256107562150277 3.686701201972929</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.070762904053577" sigma-channel="20.089512858605637" sigma-noise="0.14934059247053816" total="30.592007624274927">
        <stand>1.4273733516667362e-07 2.386128166750547e-05 10.075960772884079 5.742427402983892e-05 1.7224041965474727e-21 14.658901110238222 14.657301383944404 1.0075960772884078</stand>
        <channel-parameters>0.026503603744815533 10.57040717028387 0.025062418849114688 0.03159250008151111 0.008635505163079742 14.672923346387226 8.749739218838265</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.067594570796825" sigma-channel="18.892919829676053" sigma-noise="0.15527535281058666" total="29.817452094510223">
        <stand>4.708876884391933e-08 2.385855208703246e-05 10.07456304694228 5.741770505423848e-05 2.0094715626387183e-21 14.656391190662422 14.655795022869928 1.0074563046942278</stand>
        <channel-parameters>0.026830345653890666 10.330347373407967 0.0240246814417324 0.009188009872987683 0.032199785834054445 14.766177756576656 5.673087254570578</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.0693002343674" sigma-channel="18.262439490549017" sigma-noise="0.15443319089880647" total="29.4233437776844">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 10.076661263227582 5.742826644361426e-05 2.8706736609124542e-22 14.6545163381102 14.658897330959377 1.0076661263227584</stand>
        <channel-parameters>0.027117671578716585 10.175780153605036 0.02408428573390316 0.033835594529853685 0.00902658354665399 15.109372145602615 1.2940347868396191</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067414116042933" sigma-channel="18.68058302718004" sigma-noise="0.15308884479350324" total="29.68321432107352">
        <stand>8.539681957479661e-08 2.386246295060065e-05 10.076451275679686 5.742711689155563e-05 8.612020982737364e-22 14.65298100942121 14.657609713743668 1.0076451275679685</stand>
        <channel-parameters>0.02673500706367166 10.131048732542101 0.023603166666613513 0.008725405897191573 0.034157223523345256 15.25557904228868 3.686573908115815</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.07001657442666" sigma-channel="20.088820939092496" sigma-noise="0.14934059247053816" total="30.590990406977696">
        <stand>1.4273733516667362e-07 2.386128166750547e-05 10.0757239133735 5.742427402983892e-05 9.186155714919854e-21 14.658396075465193 14.656796196063064 1.00757239133735</stand>
        <channel-parameters>0.026503603744815533 10.570043680457008 0.025062418849114688 0.03159250008151111 0.008635505163079742 14.672417620069382 8.749437769055147</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801712935057755" sigma-channel="1.663878548631003" sigma-noise="0.15527535281058666" total="2.9082327359091846">
        <stand>1.2541202885316738e-08 5.702292340926189e-06 0.24095382695238457 1.3723068297270968e-05 3.645755549358817e-21 2.0430569504549907 1.1968685597071391 0.02409538269523846</stand>
        <channel-parameters>0.026830345653890666 0.2469487498373154 0.0057419979418131565 0.006986373024538659 0.03989874407803526 1.205882988695942 1.1184635890124583</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836469775609377" sigma-channel="1.88130966679153" sigma-noise="0.15443319089880647" total="2.666702384760793">
        <stand>1.337527630184798e-07 3.32603799292728e-05 1.404449066890615 8.004403107969296e-05 1.518586366622688e-20 0.35046867987178515 1.197119743252632 0.14044490668906146</stand>
        <channel-parameters>0.027117671578716585 1.4185807164283073 0.033568892728279676 0.013324984301278861 0.021600571153453246 1.2339077964241725 0.043817630161982195</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835023756562703" sigma-channel="1.8880429962823864" sigma-noise="0.15308884479350324" total="2.67127755003369">
        <stand>6.411486273724895e-08 3.3258546785603224e-05 1.4043708408720628 8.00396194581428e-05 3.329981446658447e-21 0.35035951412043675 1.1970168625282638 0.1404370840872063</stand>
        <channel-parameters>0.02673500706367166 1.41229063027054 0.03289714999223062 0.020881186008288956 0.013451091687993477 1.2458501568731073 0.12483981417500002</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.380436459018643" sigma-channel="2.1159367324475347" sigma-noise="0.14934059247053816" total="3.188411611399227">
        <stand>1.6686830592867914e-07 5.7026374658862625e-06 0.2409692485084266 1.3723898870856994e-05 1.3061565157151667e-20 2.0433167529882743 1.1969492644418118 0.024096924850842655</stand>
        <channel-parameters>0.026503603744815533 0.25266209285657015 0.005989698738996404 0.03914598916780674 0.006567789537692011 1.1982249901682105 1.7249038041759595</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.3793223757805957" sigma-channel="1.6633024643181726" sigma-noise="0.15527535281058666" total="2.9072083672980127">
        <stand>1.2541202885316738e-08 5.702292340926189e-06 0.2406236270792247 1.3723068297270976e-05 3.645755549358817e-21 2.042350025748229 1.196454183321592 0.024062362707922464</stand>
        <channel-parameters>0.026830345653890666 0.24685902330673978 0.0057419979418131565 0.006986373024538659 0.03989874407803526 1.205465491360753 1.118076519019165</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.8834061245239362" sigma-channel="1.8806598222796498" sigma-noise="0.15443319089880647" total="2.666073818835927">
        <stand>1.337527630184798e-07 3.32603799292728e-05 1.4045057097777112 8.004403107969296e-05 1.1511401380258942e-20 0.3503469924066747 1.1967092193203737 0.14045057097777108</stand>
        <channel-parameters>0.027117671578716585 1.4180874126959724 0.033568892728279676 0.013324984301278861 0.021600571153453246 1.23348465689825 0.04380273661695753</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.8832591979010254" sigma-channel="1.8873940813857941" sigma-noise="0.15308884479350324" total="2.670647453208519">
        <stand>6.411486273724895e-08 3.3258546785603224e-05 1.4044274662354157 8.00396194581428e-05 1.8027830590530213e-20 0.35023934516626215 1.1966022426304623 0.1404427466235416</stand>
        <channel-parameters>0.02673500706367166 1.4118076445137913 0.03289714999223062 0.020881186008288956 0.013451091687993477 1.2454186222131631 0.12479627362303441</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.3795894915294973" sigma-channel="2.1152072877446546" sigma-noise="0.14934059247053816" total="3.1872951904216777">
        <stand>1.6686830592867914e-07 5.702637465886261e-06 0.24063900654425313 1.3723898870856994e-05 1.6334133130591866e-20 2.0426109954337703 1.1965367802639701 0.024063900654425308</stand>
        <channel-parameters>0.026503603744815533 0.25257617869586235 0.005989698738996404 0.03914598916780674 0.006567789537692011 1.1978120663588043 1.7243084225100105</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.139664953588706" sigma-channel="4.989140916954398" sigma-noise="0.15527535281058666" total="8.711512680006948">
        <stand>1.2541202885316735e-08 5.702292340926188e-06 0.7225312756194147 1.3723068297270976e-05 2.1960653505980276e-20 6.128463926658211 3.590191302735871 0.07225312756194145</stand>
        <channel-parameters>0.02683034565389067 0.7407565229813704 0.005741997941813156 0.0069863730245386625 0.03989874407803524 3.6172314687526366 3.355003697044081</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650700052267756" sigma-channel="5.64150233554346" sigma-noise="0.15443319089880647" total="7.986288831058661">
        <stand>1.337527630184798e-07 3.326037992927281e-05 4.2134038444791875 8.004403107969295e-05 2.3510817282873e-20 1.051284352150245 3.5909487058256384 0.4213403844479187</stand>
        <channel-parameters>0.027117671578716585 4.255248845552586 0.033568892728279676 0.013324984301278858 0.02160057115345325 3.7013002497465957 0.13143799694092187</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.650263921500082" sigma-channel="5.661774901602297" sigma-noise="0.15308884479350324" total="8.00028834564226">
        <stand>6.411486273724892e-08 3.325854678560322e-05 4.213169148899503 8.00396194581428e-05 2.3769177912355124e-20 1.0509583734071357 3.5906359676869903 0.4213169148899502</stand>
        <channel-parameters>0.026735007063671656 4.236388905054872 0.03289714999223061 0.020881186008288952 0.013451091687993477 3.737118935959378 0.3744759019730344</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.140462400347141" sigma-channel="6.345622363908619" sigma-noise="0.14934059247053816" total="9.55381751388773">
        <stand>1.668683059286792e-07 5.702637465886259e-06 0.7225774981958433 1.3723898870857003e-05 6.114534897743528e-21 6.1292445014103185 3.590435309147594 0.07225774981958431</stand>
        <channel-parameters>0.026503603744815533 0.7579003644090028 0.005989698738996403 0.03914598916780675 0.006567789537692011 3.5942620466952238 5.174116030861929</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.138816036958955" sigma-channel="4.988564611074619" sigma-noise="0.15527535281058666" total="8.71048688212082">
        <stand>1.2541202885316735e-08 5.702292340926187e-06 0.7222010864754129 1.3723068297270976e-05 1.0937266648076451e-20 6.12775700195145 3.5897769263503236 0.07222010864754129</stand>
        <channel-parameters>0.02683034565389067 0.7406667964507951 0.005741997941813156 0.0069863730245386625 0.03989874407803524 3.616813971417448 3.3546166270507887</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650459197843445" sigma-channel="5.640852286336109" sigma-noise="0.15443319089880647" total="7.9856592259630075">
        <stand>1.337527630184798e-07 3.326037992927281e-05 4.2134604855257916 8.004403107969296e-05 2.0754970568397045e-20 1.0511626646851346 3.5905381818933786 0.42134604855257907</stand>
        <channel-parameters>0.027117671578716585 4.254755541820252 0.033568892728279676 0.013324984301278858 0.02160057115345325 3.7008771102206723 0.13142310339589724</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.6500207423579" sigma-channel="5.6611257912478115" sigma-noise="0.15308884479350324" total="7.999657230644691">
        <stand>6.411486273724892e-08 3.325854678560322e-05 4.213225772422933 8.00396194581428e-05 2.6525024626831077e-20 1.0508382044529612 3.590221347789188 0.4213225772422932</stand>
        <channel-parameters>0.026735007063671656 4.235905919298122 0.03289714999223061 0.020881186008288952 0.013451091687993477 3.736687401299434 0.3744323614210689</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.139615433953511" sigma-channel="6.344892751541138" sigma-noise="0.14934059247053816" total="9.552699889867048">
        <stand>1.668683059286792e-07 5.702637465886262e-06 0.7222472669621958 1.3723898870856998e-05 2.816130861355118e-20 6.128538743855814 3.590022824969751 0.07222472669621957</stand>
        <channel-parameters>0.026503603744815533 0.7578144502482952 0.005989698738996403 0.03914598916780675 0.006567789537692011 3.593849122885819 5.17352064919598</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905445389311" sigma-channel="9.97763384905922" sigma-noise="0.15527535281058666" total="17.42023043416623">
        <stand>1.2541202885316733e-08 5.702292340926187e-06 1.4448974385608593 1.3723068297270983e-05 2.1874533296152902e-20 12.256574390963044 7.18017541727897 0.1444897438560859</stand>
        <channel-parameters>0.02683034565389067 1.4814681826974532 0.0057419979418131565 0.006986373024538662 0.03989874407803524 7.234254188837679 6.709813859091517</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279674399098" sigma-channel="11.282346425698524" sigma-noise="0.15443319089880647" total="15.969787498865148">
        <stand>1.337527630184798e-07 3.3260379929272806e-05 8.426836012587597 8.004403107969296e-05 1.8085244063748462e-20 2.1025078605679353 7.181692149685146 0.8426836012587596</stand>
        <channel-parameters>0.027117671578716585 8.510251039239007 0.03356889272827968 0.013324984301278863 0.021600571153453246 7.40238892973023 0.26286854710933133</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300406250441286" sigma-channel="11.322905466394053" sigma-noise="0.15308884479350324" total="15.997837535751794">
        <stand>6.411486273724893e-08 3.325854678560321e-05 8.42636661266568 8.00396194581428e-05 1.7224041965474725e-20 2.101856662337184 7.181064625425079 0.842636661266568</stand>
        <channel-parameters>0.026735007063671663 8.472536317231368 0.032897149992230625 0.020881186008288956 0.013451091687993477 7.474022104588784 0.748930033670086</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.280501314021063" sigma-channel="12.69060643152275" sigma-noise="0.14934059247053816" total="19.105143600405714">
        <stand>1.668683059286792e-07 5.70263746588626e-06 1.4449898626665856 1.3723898870857003e-05 2.325245665339088e-20 12.258136124043386 7.180664376206265 0.14449898626665852</stand>
        <channel-parameters>0.026503603744815533 1.5157577717376518 0.005989698738996402 0.03914598916780675 0.006567789537692011 7.188317631485746 10.347934370890883</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056532460113" sigma-channel="9.977057522394428" sigma-noise="0.15527535281058666" total="17.419204504927446">
        <stand>1.2541202885316733e-08 5.702292340926188e-06 1.4445672856287965 1.3723068297270971e-05 3.289792015405673e-20 12.255867466256277 7.179761040893419 0.1444567285628796</stand>
        <channel-parameters>0.02683034565389067 1.4813784561668784 0.0057419979418131565 0.006986373024538662 0.03989874407803524 7.233836691502488 6.709426789098224</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.301038815296412" sigma-channel="11.281696357291054" sigma-noise="0.15443319089880647" total="15.969157792864392">
        <stand>1.337527630184798e-07 3.3260379929272806e-05 8.42689264742236 8.004403107969296e-05 1.6707320706510482e-20 2.102386173102824 7.181281625752888 0.8426892647422358</stand>
        <channel-parameters>0.027117671578716585 8.509757735506671 0.03356889272827968 0.013324984301278863 0.021600571153453246 7.401965790204307 0.26285365356430684</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.300163066622071" sigma-channel="11.322256337706332" sigma-noise="0.15308884479350324" total="15.997206321835726">
        <stand>6.411486273724893e-08 3.325854678560322e-05 8.426423229979191 8.00396194581428e-05 1.8601965322712703e-20 2.10173649338301 7.180650005527277 0.842642322997919</stand>
        <channel-parameters>0.026735007063671663 8.472053331474617 0.032897149992230625 0.020881186008288956 0.013451091687993477 7.473590569928839 0.7488864931181204</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279654351328286" sigma-channel="12.689876803430785" sigma-noise="0.14934059247053816" total="19.10402586608956">
        <stand>1.668683059286792e-07 5.702637465886262e-06 1.444659667649493 1.3723898870857006e-05 1.2229069795487056e-20 12.25743036648888 7.180251892028426 0.14446596676494922</stand>
        <channel-parameters>0.026503603744815533 1.515671857576944 0.005989698738996402 0.03914598916780675 0.006567789537692011 7.18790470767634 10.347338989224934</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.797892766375796" sigma-channel="16.629069695032268" sigma-noise="0.15527535281058666" total="29.03256394942328">
        <stand>1.2541202885316733e-08 5.702292340926189e-06 2.4080523037030517 1.3723068297270963e-05 3.1577410270036996e-21 20.427388343369486 11.966820903336432 0.2408052303703051</stand>
        <channel-parameters>0.026830345653890666 2.469083728985564 0.0057419979418131565 0.006986373024538661 0.03989874407803524 12.056951148951066 11.182894075154765</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.835385841304518" sigma-channel="18.803575538039215" sigma-noise="0.15443319089880647" total="26.615222381487115">
        <stand>1.3375276301847983e-07 3.3260379929272806e-05 14.044745573286978 8.004403107969296e-05 3.4448083930949455e-21 3.5041392051248543 11.969350074831157 1.4044745573286972</stand>
        <channel-parameters>0.027117671578716585 14.183587297487568 0.033568892728279676 0.013324984301278861 0.02160057115345325 12.337173836375076 0.43810928066721105</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.833929359778715" sigma-channel="18.871179031039716" sigma-noise="0.15308884479350324" total="26.66199034852965">
        <stand>6.411486273724893e-08 3.325854678560322e-05 14.043963234241089 8.00396194581428e-05 2.583606294821209e-21 3.503054380910582 11.968302835742533 1.4043963234241086</stand>
        <channel-parameters>0.02673500706367166 14.12073286680003 0.03289714999223062 0.020881186008288956 0.013451091687993473 12.456559662761324 1.2482022092661549</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.800553197506098" sigma-channel="21.150670266523058" sigma-noise="0.14934059247053816" total="31.840846217446224">
        <stand>1.668683059286792e-07 5.702637465886264e-06 2.4082063298454472 1.3723898870856988e-05 2.8706736609124542e-22 20.429991620887474 11.967636465617833 0.2408206329845447</stand>
        <channel-parameters>0.026503603744815533 2.5262343148425153 0.005989698738996403 0.03914598916780674 0.006567789537692011 11.980391744539775 17.246358824262824</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.79704386221915" sigma-channel="16.628493363933053" sigma-noise="0.15527535281058666" total="29.03153799869959">
        <stand>1.2541202885316733e-08 5.702292340926191e-06 2.4077222366130413 1.3723068297270971e-05 2.870673660912454e-21 20.42668141866272 11.966406526950884 0.2407722236613041</stand>
        <channel-parameters>0.026830345653890666 2.4689940024549877 0.0057419979418131565 0.006986373024538661 0.03989874407803524 12.056533651615881 11.18250700516147</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.835144971111777" sigma-channel="18.802925465535502" sigma-noise="0.15443319089880647" total="26.61459264681186">
        <stand>1.3375276301847983e-07 3.32603799292728e-05 14.044802193396292 8.004403107969296e-05 2.583606294821209e-21 3.504017517659745 11.968939550898902 1.4044802193396284</stand>
        <channel-parameters>0.027117671578716585 14.183093993755232 0.033568892728279676 0.013324984301278861 0.02160057115345325 12.336750696849156 0.4380943871221864</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.833686164872628" sigma-channel="18.870529898440708" sigma-noise="0.15308884479350324" total="26.66135910637827">
        <stand>6.411486273724893e-08 3.325854678560322e-05 14.044019836833703 8.00396194581428e-05 2.2965389287299634e-21 3.502934211956407 11.96788821584473 1.4044019836833703</stand>
        <channel-parameters>0.02673500706367166 14.120249881043286 0.03289714999223062 0.020881186008288956 0.013451091687993473 12.456128128101382 1.2481586687141895</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.799706243586567" sigma-channel="21.14994063507641" sigma-noise="0.14934059247053816" total="31.839728465563727">
        <stand>1.668683059286792e-07 5.702637465886264e-06 2.4078762206813495 1.3723898870856986e-05 1.1769762009741063e-20 20.429285863332968 11.967223981439988 0.2407876220681349</stand>
        <channel-parameters>0.026503603744815533 2.5261484006818087 0.005989698738996403 0.03914598916780674 0.006567789537692011 11.97997882073037 17.24576344259688</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.8834254173237879" sigma-channel="1.888857343245927" sigma-noise="0.15527535281058666" total="2.6719251114029747">
        <stand>1.2625654311629355e-07 3.326256508860933e-05 1.4045413279460015 8.004928985792151e-05 3.3012747100493223e-21 0.3506033462946196 1.1966222809836846 0.14045413279460012</stand>
        <channel-parameters>0.026830345653890666 1.440484794399096 0.03349417547526137 0.013502541813198692 0.020648322228513358 1.2056348550803642 0.19178064910063464</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772923683416" sigma-channel="1.8812674422792788" sigma-noise="0.15443319089880647" total="2.666623373511314">
        <stand>2.233708434674921e-07 3.326492294318217e-05 1.4046400923802123 8.00549642424328e-05 9.128742241701605e-21 0.35027180471301184 1.1968413197330006 0.14046400923802121</stand>
        <channel-parameters>0.027117671578716585 1.418774035057788 0.033573477881753876 0.021702307028560793 0.013256867248907282 1.2336208168187346 0.043792989722046184</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.3801877763691786" sigma-channel="1.4633657918626126" sigma-noise="0.15308884479350324" total="2.798244000435122">
        <stand>9.435129399098719e-08 5.7119165831534815e-06 0.24136105418351841 1.374622988308563e-05 4.4495441744143044e-21 2.0430568402030653 1.1968186530104645 0.02413610541835184</stand>
        <channel-parameters>0.02673500706367166 0.24255431356750784 0.005649849279056568 0.04032908784202254 0.00696572217644381 1.2456438612338612 0.7270189672372408</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.3804695356394614" sigma-channel="2.115952764794363" sigma-noise="0.14934059247053816" total="3.1884469456943947">
        <stand>8.927869861120596e-09 5.705743258018274e-06 0.24109957987006575 1.3731373232919922e-05 1.131045422399507e-20 2.0434507669142112 1.1967597401302035 0.02410995798700657</stand>
        <channel-parameters>0.026503603744815533 0.2527987939128862 0.005992960871532092 0.006442736777606973 0.03993016827276439 1.1980352638588672 1.7250177087209182</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.8831826603785966" sigma-channel="1.888207695688382" sigma-noise="0.15527535281058666" total="2.671294755282144">
        <stand>1.2625654311629355e-07 3.326256508860932e-05 1.4045979926298204 8.004928985792152e-05 1.799912385392109e-20 0.35048200653588946 1.1962085151938036 0.14045979926298202</stand>
        <channel-parameters>0.026830345653890666 1.4399906729105114 0.03349417547526137 0.013502541813198692 0.020648322228513358 1.2052179729396515 0.19171437767119778</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.8833355785348864" sigma-channel="1.8806174173080605" sigma-noise="0.15443319089880647" total="2.6659940701563767">
        <stand>2.233708434674921e-07 3.3264922943182165e-05 1.4046967033751305 8.00549642424328e-05 9.128742241701605e-21 0.3501492807191717 1.1964296127704674 0.14046967033751304</stand>
        <channel-parameters>0.027117671578716585 1.4182815527423775 0.033573477881753876 0.021702307028560793 0.013256867248907282 1.23319645790746 0.04377810467642733</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793394096446603" sigma-channel="1.4628589280309083" sigma-noise="0.15308884479350324" total="2.797257311011654">
        <stand>9.435129399098719e-08 5.711916583153484e-06 0.24103085427685933 1.374622988308563e-05 1.914739331828607e-20 2.0423505504698 1.196404372953286 0.02410308542768593</stand>
        <channel-parameters>0.02673500706367166 0.2424642854765874 0.005649849279056568 0.04032908784202254 0.00696572217644381 1.2452126802786192 0.7267675394857863</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379622807317445" sigma-channel="2.1152221185152666" sigma-noise="0.14934059247053816" total="3.1873299057865068">
        <stand>8.927869861120596e-09 5.705743258018274e-06 0.2407693161030808 1.3731373232919923e-05 1.131045422399507e-20 2.042746737389503 1.1963448121491898 0.024076931610308078</stand>
        <channel-parameters>0.026503603744815533 0.25271464243091984 0.005992960871532092 0.006442736777606973 0.03993016827276439 1.1976198936416487 1.7244222878181676</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.65003346734902" sigma-channel="5.664192197270317" sigma-noise="0.15527535281058666" total="8.001878645978854">
        <stand>1.262565431162936e-07 3.326256508860932e-05 4.213680649442423 8.004928985792152e-05 1.541551755909988e-20 1.0516886991251293 3.589453077161173 0.4213680649442422</stand>
        <channel-parameters>0.02683034565389067 4.320960261708702 0.03349417547526137 0.01350254181319869 0.020648322228513358 3.6164876831003787 0.5752756758724671</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.6504901357565815" sigma-channel="5.641373383488926" sigma-noise="0.15443319089880647" total="7.9860492132637715">
        <stand>2.2337084346749218e-07 3.3264922943182165e-05 4.2139768890552824 8.005496424243282e-05 1.9118686581676947e-20 1.050692890145195 3.590112252236468 0.42139768890552826</stand>
        <channel-parameters>0.027117671578716585 4.255829622857952 0.033573477881753896 0.021702307028560786 0.013256867248907284 3.7004380915449278 0.13136408412051967</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.139714953184166" sigma-channel="4.3873832470113605" sigma-noise="0.15308884479350324" total="8.381413816491687">
        <stand>9.43512939909872e-08 5.7119165831534815e-06 0.7237529572793165 1.3746229883085634e-05 1.3348632523242915e-20 6.128464230875931 3.5900416789742144 0.07237529572793161</stand>
        <channel-parameters>0.026735007063671656 0.7275729126116025 0.005649849279056569 0.04032908784202252 0.006965722176443809 3.736500402746341 2.180805473960268</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.140561869375632" sigma-channel="6.3456311829824" sigma-noise="0.14934059247053816" total="9.553897714199126">
        <stand>8.927869861120594e-09 5.705743258018274e-06 0.722968470477595 1.3731373232919925e-05 3.393136267198521e-20 6.129648271217926 3.5898642924095965 0.07229684704775947</stand>
        <channel-parameters>0.026503603744815533 0.7583122302566925 0.005992960871532091 0.006442736777606973 0.039930168272764396 3.5936904213593825 5.174457705260003</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.64979070901571" sigma-channel="5.663542351248577" sigma-noise="0.15527535281058666" total="8.001247243727503">
        <stand>1.262565431162936e-07 3.3262565088609316e-05 4.2137373122850414 8.004928985792151e-05 1.541551755909988e-20 1.0515673593663983 3.589039311371292 0.4213737312285041</stand>
        <channel-parameters>0.02683034565389067 4.320466140220119 0.03349417547526137 0.01350254181319869 0.020648322228513358 3.6160708009596667 0.5752094044430303</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.650248420536348" sigma-channel="5.640723153518933" sigma-noise="0.15443319089880647" total="7.985418869343627">
        <stand>2.2337084346749218e-07 3.3264922943182165e-05 4.214033498210744 8.00549642424328e-05 1.6362839867200988e-20 1.0505703661513555 3.589700545273936 0.4214033498210744</stand>
        <channel-parameters>0.027117671578716585 4.255337140542543 0.033573477881753896 0.021702307028560786 0.013256867248907284 3.7000137326336544 0.13134919907490086</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866587556925" sigma-channel="4.386876128150201" sigma-noise="0.15308884479350324" total="8.380425676125942">
        <stand>9.43512939909872e-08 5.711916583153481e-06 0.7234227681018167 1.3746229883085634e-05 2.4372019381146738e-20 6.127757941142665 3.5896273989170364 0.07234227681018164</stand>
        <channel-parameters>0.026735007063671656 0.7274828845206829 0.005649849279056569 0.04032908784202252 0.006965722176443809 3.7360692217911002 2.180554046208813</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.139715142149784" sigma-channel="6.344900364378037" sigma-noise="0.14934059247053816" total="9.552779467646415">
        <stand>8.927869861120594e-09 5.705743258018273e-06 0.7226382174418443 1.3731373232919934e-05 8.612020982737364e-22 6.128944241693217 3.5894493644285834 0.07226382174418443</stand>
        <channel-parameters>0.026503603744815533 0.7582280787747261 0.005992960871532091 0.006442736777606973 0.039930168272764396 3.593275051142165 5.173862284357254</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945552552304" sigma-channel="11.327734998367118" sigma-noise="0.15527535281058666" total="16.000951850407784">
        <stand>1.262565431162936e-07 3.326256508860932e-05 8.427389633413272 8.004928985792152e-05 1.5673878188582e-20 2.1033167283708925 7.178699271427404 0.842738963341327</stand>
        <channel-parameters>0.02683034565389067 8.641673462673115 0.03349417547526138 0.01350254181319869 0.020648322228513358 7.2327669251304005 1.1505182160302159</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859410952254" sigma-channel="11.28208803767105" sigma-noise="0.15443319089880647" total="15.96930754686375">
        <stand>2.233708434674922e-07 3.326492294318217e-05 8.42798208579247 8.005496424243282e-05 2.1702292876498155e-20 2.1013245182934708 7.180018650991671 0.8427982085792467</stand>
        <channel-parameters>0.027117671578716585 8.511413004558202 0.03357347788175389 0.021702307028560786 0.013256867248907284 7.40066400363422 0.26272072571822985</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.279005720079397" sigma-channel="8.774098946629215" sigma-noise="0.15308884479350324" total="16.760019477127713">
        <stand>9.43512939909872e-08 5.711916583153482e-06 1.4473408018639113 1.3746229883085634e-05 2.669726504648583e-20 12.256575316885227 7.179876217919838 0.14473408018639114</stand>
        <channel-parameters>0.026735007063671663 1.4551008111777457 0.005649849279056569 0.04032908784202253 0.00696572217644381 7.472785215015062 4.361485234044808</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700371660696" sigma-channel="12.690616325192197" sigma-noise="0.14934059247053816" total="19.105298962092796">
        <stand>8.927869861120594e-09 5.705743258018274e-06 1.445771796327842 1.3731373232919923e-05 2.3769177912355124e-20 12.2589445276735 7.179521120828685 0.14457717963278416</stand>
        <channel-parameters>0.026503603744815533 1.5165823847724018 0.005992960871532092 0.006442736777606973 0.03993016827276439 7.1871731576101565 10.348617700068635</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299702789537955" sigma-channel="11.327085133730032" sigma-noise="0.15527535281058666" total="16.000320346600883">
        <stand>1.262565431162936e-07 3.326256508860932e-05 8.42744629004166 8.004928985792152e-05 1.4295954831344022e-20 2.1031953886121624 7.1782855056375245 0.8427446290041658</stand>
        <channel-parameters>0.02683034565389067 8.641179341184527 0.03349417547526138 0.01350254181319869 0.020648322228513358 7.23235004298969 1.1504519446007788</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.300617691055466" sigma-channel="11.281437788472475" sigma-noise="0.15443319089880647" total="15.968677101908652">
        <stand>2.233708434674922e-07 3.326492294318217e-05 8.428038688739587 8.005496424243282e-05 1.8946446162022197e-20 2.1012019942996303 7.179606944029136 0.8428038688739585</stand>
        <channel-parameters>0.027117671578716585 8.51092052224279 0.03357347788175389 0.021702307028560786 0.013256867248907284 7.400239644722944 0.26270584067261105</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278157358158948" sigma-channel="8.773591803839302" sigma-noise="0.15308884479350324" total="16.75903120347787">
        <stand>9.43512939909872e-08 5.711916583153481e-06 1.4470106488983545 1.3746229883085634e-05 1.5673878188582e-20 12.255869027151961 7.17946193786266 0.14470106488983542</stand>
        <channel-parameters>0.026735007063671663 1.4550107830868257 0.005649849279056569 0.04032908784202253 0.00696572217644381 7.472354034059819 4.361233806293353</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.279853648137895" sigma-channel="12.689885490426084" sigma-noise="0.14934059247053816" total="19.104180604907476">
        <stand>8.927869861120594e-09 5.705743258018274e-06 1.4454415795110374 1.3731373232919925e-05 4.5815951628162773e-20 12.258240498148787 7.179106192847675 0.14454415795110367</stand>
        <channel-parameters>0.026503603744815533 1.5164982332904353 0.005992960871532092 0.006442736777606973 0.03993016827276439 7.186757787392939 10.348022279165882</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.83316167023916" sigma-channel="18.87922633750226" sigma-noise="0.15527535281058666" total="26.667157254480554">
        <stand>1.262565431162936e-07 3.3262565088609316e-05 14.045668281930475 8.004928985792152e-05 8.612020982737364e-22 3.50548743403191 11.96436086378238 1.404566828193047</stand>
        <channel-parameters>0.026830345653890666 14.402624397292326 0.03349417547526138 0.013502541813198687 0.020648322228513358 12.05447258117043 1.917508269573881</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.834685115283804" sigma-channel="18.80314469113167" sigma-noise="0.15443319089880647" total="26.614422091752765">
        <stand>2.2337084346749218e-07 3.326492294318217e-05 14.046655684661735 8.00549642424328e-05 1.7224041965474727e-21 3.5021666891578374 11.966560515998605 1.4046655684661729</stand>
        <channel-parameters>0.027117671578716585 14.185524180158534 0.03357347788175388 0.021702307028560786 0.013256867248907284 12.334298553086606 0.4378629145151771</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798060074521842" sigma-channel="14.623181995150517" sigma-noise="0.15308884479350324" total="27.932213502840142">
        <stand>9.435129399098719e-08 5.711916583153485e-06 2.4121245758636363 1.3746229883085627e-05 2.0094715626387183e-21 20.427390098230962 11.96632226984734 0.24121245758636364</stand>
        <channel-parameters>0.02673500706367166 2.425138009265936 0.005649849279056569 0.04032908784202253 0.006965722176443811 12.454498298040022 7.269058247490862</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.80088503995949" sigma-channel="21.150683814498958" sigma-noise="0.14934059247053816" total="31.84110326478709">
        <stand>8.927869861120596e-09 5.705743258018275e-06 2.4095095453448034 1.3731373232919913e-05 6.602549420098645e-21 20.431339536280927 11.965730225387475 0.24095095453448026</stand>
        <channel-parameters>0.026503603744815533 2.5276092574600133 0.005992960871532091 0.006442736777606974 0.039930168272764396 11.978483472611186 17.247497693146805</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.832918896128444" sigma-channel="18.8785764688937" sigma-noise="0.15527535281058666" total="26.66652572187103">
        <stand>1.262565431162936e-07 3.3262565088609316e-05 14.045724923827745 8.004928985792152e-05 1.7224041965474727e-21 3.505366094273181 11.9639470979925 1.404572492382774</stand>
        <channel-parameters>0.026830345653890666 14.402130275803746 0.03349417547526138 0.013502541813198687 0.020648322228513358 12.054055699029723 1.9174419981444442</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.83444338430128" sigma-channel="18.802494437830777" sigma-noise="0.15443319089880647" total="26.61379161809829">
        <stand>2.2337084346749218e-07 3.3264922943182165e-05 14.046712272891694 8.005496424243282e-05 8.612020982737364e-22 3.5020441651639986 11.966148809036076 1.404671227289169</stand>
        <channel-parameters>0.027117671578716585 14.185031697843122 0.03357347788175388 0.021702307028560786 0.013256867248907284 12.333874194175335 0.43784802946955825</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.797211721388713" sigma-channel="14.622674847255368" sigma-noise="0.15308884479350324" total="27.931225207562154">
        <stand>9.435129399098719e-08 5.711916583153482e-06 2.41179450874014 1.3746229883085622e-05 1.7224041965474727e-21 20.426683808497692 11.96590798979016 0.2411794508740141</stand>
        <channel-parameters>0.02673500706367166 2.425047981175016 0.005649849279056569 0.04032908784202253 0.006965722176443811 12.454067117084783 7.2688068197394085</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.800038325215148" sigma-channel="21.149952976284872" sigma-noise="0.14934059247053816" total="31.83998488996706">
        <stand>8.927869861120596e-09 5.705743258018275e-06 2.409179414386662 1.3731373232919918e-05 1.7224041965474727e-21 20.43063550675622 11.965315297406464 0.24091794143866613</stand>
        <channel-parameters>0.026503603744815533 2.5275251059780466 0.005992960871532091 0.006442736777606974 0.039930168272764396 11.978068102393973 17.246902272244053</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.3802143352670937" sigma-channel="1.6638507285514816" sigma-noise="0.15527535281058666" total="2.908252046144337">
        <stand>2.427849982334779e-08 5.7062973605655695e-06 0.2411237867799726 1.3732706729458777e-05 1.435336830456227e-20 2.043231095810408 1.1966222809836844 0.02411237867799726</stand>
        <channel-parameters>0.026830345653890666 0.24712237865265252 0.005746030848783073 0.04247924515592528 0.006567135847336154 1.2056348550803635 1.1185588385172345</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.380370144420736" sigma-channel="1.2840778529522698" sigma-noise="0.15443319089880647" total="2.7090344345067474">
        <stand>1.7804786274653263e-07 5.71218193792022e-06 0.2413714484156361 1.374686848268194e-05 5.425573219124539e-21 2.043254781405482 1.1968413197330008 0.024137144841563613</stand>
        <channel-parameters>0.027117671578716585 0.24362538001730719 0.005765166336831224 0.006901018863446287 0.0417176603492109 1.2336208168187348 0.25519736374873336</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834535284352634" sigma-channel="1.888013384122194" sigma-noise="0.15308884479350324" total="2.671222178479355">
        <stand>8.31285970556384e-08 3.326177133099998e-05 1.40450784120656 8.004737961038717e-05 8.15271319699137e-21 0.35021935882630467 1.1968186530104639 0.14045078412065595</stand>
        <channel-parameters>0.02673500706367166 1.412427651388417 0.032900339498803416 0.012815243989971721 0.021910606889160206 1.2456438612338605 0.1247899878745616</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.8836339595908664" sigma-channel="1.9229097831502624" sigma-noise="0.14934059247053816" total="2.695915714635457">
        <stand>1.0957538944983118e-07 3.3265778122389047e-05 1.404676168426912 8.005702230644652e-05 7.607285201418004e-21 0.35070888366810116 1.196759740130204 0.14046761684269116</stand>
        <channel-parameters>0.026503603744815533 1.4738844734475258 0.03494032199370076 0.020258904958981108 0.012692868316903706 1.1980352638588676 0.2957419489473534</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.3793653336920757" sigma-channel="1.663275025025344" sigma-noise="0.15527535281058666" total="2.9072278265108698">
        <stand>2.427849982334779e-08 5.7062973605655695e-06 0.24079355879138054 1.3732706729458775e-05 3.4448083930949457e-22 2.0425237393473097 1.1962085151938033 0.02407935587913805</stand>
        <channel-parameters>0.026830345653890666 0.2470322216463921 0.005746030848783073 0.04247924515592528 0.006567135847336154 1.2052179729396513 1.1181717355505225</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.3795258134704302" sigma-channel="1.283637995927384" sigma-noise="0.15443319089880647" total="2.7080840481808854">
        <stand>1.7804786274653263e-07 5.7121819379202184e-06 0.24104121625367309 1.3746868482681933e-05 5.425573219124539e-21 2.0425516888989623 1.1964296127704679 0.024104121625367316</stand>
        <channel-parameters>0.027117671578716585 0.24354778172991398 0.005765166336831224 0.006901018863446287 0.0417176603492109 1.23319645790746 0.25510955745776187</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832106446382342" sigma-channel="1.8873645310438079" sigma-noise="0.15308884479350324" total="2.6705923312106576">
        <stand>8.31285970556384e-08 3.326177133099998e-05 1.4045644439334477 8.004737961038717e-05 2.2850562340863138e-20 0.35009943017573963 1.1964043729532856 0.14045644439334473</stand>
        <channel-parameters>0.02673500706367166 1.4119444307017681 0.032900339498803416 0.012815243989971721 0.021910606889160206 1.245212680278619 0.12474646452387242</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833905924555414" sigma-channel="1.9222435537823546" sigma-noise="0.14934059247053816" total="2.695270490390028">
        <stand>1.0957538944983118e-07 3.3265778122389047e-05 1.4047328502232979 8.005702230644652e-05 1.1281747487385945e-20 0.3505881948619606 1.1963448121491904 0.14047328502232972</stand>
        <channel-parameters>0.026503603744815533 1.4733735875715281 0.03494032199370076 0.020258904958981108 0.012692868316903706 1.1976198936416493 0.2956388719526782</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.1397939950249905" sigma-channel="4.988891887143486" sigma-noise="0.15527535281058666" total="8.711475821477752">
        <stand>2.42784998233478e-08 5.706297360565568e-06 0.72304112698629 1.3732706729458787e-05 9.98994433997534e-21 6.128985930968126 3.589453077161172 0.07230411269862894</stand>
        <channel-parameters>0.02683034565389067 0.7412769789516973 0.005746030848783074 0.0424792451559253 0.006567135847336155 3.616487683100377 3.3552894125849906</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.140266093082651" sigma-channel="3.849137823043981" sigma-noise="0.15443319089880647" total="8.113144364009846">
        <stand>1.7804786274653266e-07 5.712181937920217e-06 0.7237841077198416 1.3746868482681943e-05 1.6276719657373617e-20 6.129061251709926 3.5901122522364695 0.07237841077198413</stand>
        <channel-parameters>0.027117671578716585 0.7307985417645284 0.005765166336831224 0.006901018863446287 0.04171766034921091 3.7004380915449286 0.7655042849552285</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.650117673828554" sigma-channel="5.6616666294766915" sigma-noise="0.15308884479350324" total="8.000108433380134">
        <stand>8.312859705563841e-08 3.326177133099998e-05 4.2135801272661615 8.004737961038715e-05 2.445813959097411e-20 1.050538147828349 3.590041678974213 0.42135801272661594</stand>
        <channel-parameters>0.026735007063671656 4.236799733478602 0.0329003394988034 0.012815243989971727 0.021910606889160203 3.7365004027463398 0.3743264402729954</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.650658483872024" sigma-channel="5.766332782858633" sigma-noise="0.14934059247053816" total="8.074827408470384">
        <stand>1.0957538944983121e-07 3.3265778122389047e-05 4.214085187998 8.005702230644652e-05 1.4554315460826143e-20 1.0520059621981632 3.5898642924095983 0.4214085187997999</stand>
        <channel-parameters>0.026503603744815533 4.42114253446658 0.03494032199370076 0.020258904958981104 0.012692868316903704 3.5936904213593843 0.8871227698473845</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.13894499454625" sigma-channel="4.98831594303342" sigma-noise="0.15527535281058666" total="8.710450161608687">
        <stand>2.42784998233478e-08 5.7062973605655695e-06 0.7227109097277696 1.3732706729458787e-05 2.1013331197879165e-20 6.128278574505027 3.5890393113712906 0.07227109097277694</stand>
        <channel-parameters>0.02683034565389067 0.7411868219454365 0.005746030848783074 0.0424792451559253 0.006567135847336155 3.6160708009596654 3.3549023096182795</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.139421763229694" sigma-channel="3.8486976624860585" sigma-noise="0.15443319089880647" total="8.112192454629923">
        <stand>1.7804786274653266e-07 5.712181937920218e-06 0.7234538862880862 1.3746868482681941e-05 5.770054058434033e-21 6.128358159203406 3.5897005452739372 0.07234538862880856</stand>
        <channel-parameters>0.027117671578716585 0.7307209434771353 0.005765166336831224 0.006901018863446287 0.04171766034921091 3.7000137326336557 0.7654164786642568</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874788644974" sigma-channel="5.661017578720544" sigma-noise="0.15308884479350324" total="7.999477567213331">
        <stand>8.312859705563841e-08 3.326177133099998e-05 4.213636728153861 8.004737961038717e-05 1.6190599447546244e-20 1.0504182191777836 3.5896273989170355 0.421363672815386</stand>
        <channel-parameters>0.026735007063671656 4.236316512791954 0.0329003394988034 0.012815243989971727 0.021910606889160203 3.736069221791099 0.3742829169223063</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415115348174" sigma-channel="5.7656663535482755" sigma-noise="0.14934059247053816" total="8.074181202372984">
        <stand>1.0957538944983121e-07 3.326577812238904e-05 4.214141867952629 8.005702230644652e-05 2.0066008889778054e-20 1.0518852733920228 3.5894493644285848 0.42141418679526277</stand>
        <channel-parameters>0.026503603744815533 4.420631648590582 0.03494032199370076 0.020258904958981104 0.012692868316903704 3.593275051142166 0.88701969285271</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.27916348633644" sigma-channel="9.977104840079207" sigma-noise="0.15527535281058666" total="17.420138957386254">
        <stand>2.4278499823347793e-08 5.706297360565568e-06 1.4459171272358085 1.3732706729458784e-05 1.997988867995068e-20 12.257618183704702 7.178699271427404 0.1445917127235808</stand>
        <channel-parameters>0.02683034565389067 1.482508879400264 0.005746030848783075 0.04247924515592528 0.006567135847336154 7.2327669251304005 6.710385273686627</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280110017757703" sigma-channel="7.697557386387366" sigma-noise="0.15443319089880647" total="16.223371457451186">
        <stand>1.7804786274653266e-07 5.712181937920216e-06 1.4474030866160652 1.3746868482681957e-05 4.357682617265106e-20 12.257770957166594 7.180018650991671 0.1447403086616065</stand>
        <channel-parameters>0.027117671578716585 1.4615582843853603 0.005765166336831224 0.0069010188634462885 0.0417176603492109 7.4006640036342235 1.5309646667649712</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113902083156" sigma-channel="11.322685294851391" sigma-noise="0.15308884479350324" total="15.997475197064603">
        <stand>8.312859705563841e-08 3.326177133099997e-05 8.427188558079889 8.004737961038717e-05 1.7224041965474725e-20 2.101016331331415 7.179876217919836 0.8427188558079888</stand>
        <channel-parameters>0.026735007063671663 8.47335785661388 0.0329003394988034 0.012815243989971727 0.021910606889160203 7.472785215015059 0.7486311188706465</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195280487155" sigma-channel="11.532007850221998" sigma-noise="0.14934059247053816" total="16.147028285038903">
        <stand>1.0957538944983121e-07 3.3265778122389047e-05 8.428198719081369 8.005702230644652e-05 2.3596937492700374e-20 2.1039515799932555 7.179521120828688 0.8428198719081366</stand>
        <channel-parameters>0.026503603744815533 8.842029625995162 0.03494032199370075 0.0202589049589811 0.012692868316903706 7.187173157610159 1.7741940011974318</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314489561119" sigma-channel="9.976528873398927" sigma-noise="0.15527535281058666" total="17.41911316513455">
        <stand>2.4278499823347793e-08 5.706297360565568e-06 1.4455869461923103 1.3732706729458784e-05 8.956501822046858e-21 12.256910827241605 7.178285505637522 0.14455869461923102</stand>
        <channel-parameters>0.02683034565389067 1.482418722394004 0.005746030848783075 0.04247924515592528 0.006567135847336154 7.232350042989688 6.709998170719913</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.27926569161177" sigma-channel="7.697117197340991" sigma-noise="0.15443319089880647" total="16.222419408081354">
        <stand>1.7804786274653266e-07 5.712181937920218e-06 1.4470729013997898 1.374686848268194e-05 3.2553439314747235e-20 12.25706786466007 7.179606944029139 0.1447072901399789</stand>
        <channel-parameters>0.027117671578716585 1.4614806860979672 0.005765166336831224 0.0069010188634462885 0.0417176603492109 7.400239644722947 1.530876860474</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.29987101222384" sigma-channel="11.322036225553687" sigma-noise="0.15308884479350324" total="15.996844231911705">
        <stand>8.312859705563841e-08 3.326177133099998e-05 8.427245152760154 8.004737961038717e-05 1.5846118608236747e-20 2.10089640268085 7.179461937862658 0.8427245152760152</stand>
        <channel-parameters>0.026735007063671663 8.47287463592723 0.0329003394988034 0.012815243989971727 0.021910606889160203 7.4723540340598165 0.7485875955199571</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300951907280924" sigma-channel="11.531341402157805" sigma-noise="0.14934059247053816" total="16.14638198347712">
        <stand>1.0957538944983121e-07 3.3265778122389047e-05 8.42825539281989 8.005702230644652e-05 1.946316742098644e-20 2.103830891187116 7.179106192847677 0.8428255392819886</stand>
        <channel-parameters>0.026503603744815533 8.841518740119161 0.03494032199370075 0.0202589049589811 0.012692868316903706 7.186757787392942 1.774090924202757</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.798322806669088" sigma-channel="16.628177064230492" sigma-noise="0.15527535281058666" total="29.03240519359389">
        <stand>2.4278499823347793e-08 5.706297360565572e-06 2.4097517754538345 1.3732706729458773e-05 2.870673660912454e-21 20.42912785402014 11.96436086378238 0.24097517754538336</stand>
        <channel-parameters>0.026830345653890666 2.4708180799983537 0.005746030848783075 0.042479245155925285 0.006567135847336156 12.054472581170428 11.18384642182214</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.79990191590822" sigma-channel="12.828938441522137" sigma-noise="0.15443319089880647" total="27.037766963151142">
        <stand>1.7804786274653266e-07 5.712181937920219e-06 2.412228373029461 1.3746868482681933e-05 4.880145223551172e-21 20.429383897775484 11.96656051599861 0.241222837302946</stand>
        <channel-parameters>0.027117671578716585 2.4359046078798023 0.005765166336831224 0.006901018863446288 0.04171766034921091 12.33429855308661 2.5515785091779617</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.833442210502497" sigma-channel="18.870810797906735" sigma-noise="0.15308884479350324" total="26.661385595297382">
        <stand>8.31285970556384e-08 3.326177133099998e-05 14.04533313571741 8.004737961038717e-05 1.1482694643649817e-21 3.5016539093355035 11.966322269847337 1.4045333135717406</stand>
        <channel-parameters>0.02673500706367166 14.12210202079425 0.03290033949880341 0.012815243989971721 0.021910606889160203 12.454498298040019 1.2477040236675145</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.83524434672899" sigma-channel="19.219675552969157" sigma-noise="0.14934059247053816" total="26.910679303483704">
        <stand>1.0957538944983121e-07 3.326577812238905e-05 14.047016763749571 8.005702230644652e-05 2.2965389287299634e-21 3.506545737053379 11.965730225387476 1.4047016763749567</stand>
        <channel-parameters>0.026503603744815533 14.736545748033269 0.03494032199370076 0.020258904958981104 0.012692868316903704 11.97848347261119 2.9569556429974955</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.797473818673097" sigma-channel="16.627601092734896" sigma-noise="0.15527535281058666" total="29.031379379642654">
        <stand>2.4278499823347793e-08 5.706297360565572e-06 2.409421680259698 1.373270672945877e-05 5.7413473218249085e-22 20.428420497557042 11.9639470979925 0.24094216802596974</stand>
        <channel-parameters>0.026830345653890666 2.470727922992092 0.005746030848783075 0.042479245155925285 0.006567135847336156 12.05405569902972 11.18345931885543</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.799057598550164" sigma-channel="12.828498246397514" sigma-noise="0.15443319089880647" total="27.036814890947927">
        <stand>1.7804786274653266e-07 5.712181937920219e-06 2.411898273663631 1.3746868482681928e-05 3.73187575918619e-21 20.42868080526896 11.966148809036076 0.24118982736636313</stand>
        <channel-parameters>0.027117671578716585 2.43582700959241 0.005765166336831224 0.006901018863446288 0.04171766034921091 12.333874194175337 2.55149070288699</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.833199309559372" sigma-channel="18.870161724653297" sigma-noise="0.15308884479350324" total="26.660754601896738">
        <stand>8.31285970556384e-08 3.326177133099998e-05 14.045389715682665 8.004737961038717e-05 5.7413473218249085e-22 3.501533980684939 11.965907989790159 1.4045389715682661</stand>
        <channel-parameters>0.02673500706367166 14.121618800107605 0.03290033949880341 0.012815243989971721 0.021910606889160203 12.45406711708478 1.2476605003168255</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.8350009624232" sigma-channel="19.21900910090395" sigma-noise="0.14934059247053816" total="26.910032974481307">
        <stand>1.0957538944983121e-07 3.3265778122389047e-05 14.047073422752527 8.005702230644652e-05 3.4448083930949455e-21 3.506425048247238 11.965315297406464 1.4047073422752523</stand>
        <channel-parameters>0.026503603744815533 14.736034862157277 0.03494032199370076 0.020258904958981104 0.012692868316903704 11.978068102393975 2.9568525660028198</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="5.366218661800012e-08" sigma-stand="3.2005413695170563e-10" bound="8.177254365976048e-12" sigma-canonical="8.040686432535053e-08"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="1.2839242690452964e-07" sigma-stand="1.0253142239921186e-05" bound="9.158803358361935e-06" sigma-canonical="1.0619079081993949e-05"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.633954116398755e-07" sigma-stand="1.465304327505131e-05" bound="1.8827830694471177e-09" sigma-canonical="8.907785443812532e-06"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="1.2120669853679773e-07" sigma-stand="7.961554196311547e-06" bound="8.635415444584554e-06" sigma-canonical="2.4267595184525397e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="8.480259762517846e-09" sigma-stand="6.044392684900598e-11" bound="2.4071220009702504e-13" sigma-canonical="1.4188792137142203e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="8.85719402199061e-09" sigma-stand="2.2112415385526466e-11" bound="1.880033478665953e-13" sigma-canonical="1.4188672016757093e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="8.318786825866909e-09" sigma-stand="3.654298622447643e-11" bound="1.7427144839012523e-13" sigma-canonical="1.4188672092160565e-08"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="5.423151980802413e-08" sigma-stand="3.9855102832689835e-10" bound="9.09587125470476e-12" sigma-canonical="8.013086126393289e-08"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="1.2018890058237393e-07" sigma-stand="1.009794846489508e-05" bound="9.635898715471422e-06" sigma-canonical="1.115851778751195e-05"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.5339499715950784e-07" sigma-stand="1.4990582205292911e-05" bound="2.2465046792618983e-09" sigma-canonical="8.906857588169626e-06"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.4179245128731297e-07" sigma-stand="1.8109609238140126e-06" bound="9.08426041150616e-06" sigma-canonical="5.4218631930358315e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="8.49966185599993e-09" sigma-stand="7.01601822643408e-11" bound="4.685988798801091e-13" sigma-canonical="1.4140102129349871e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="8.741357341835012e-09" sigma-stand="1.0820806154725375e-11" bound="3.47686485191203e-13" sigma-canonical="1.413998333817476e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="8.697774556753597e-09" sigma-stand="2.3043943956856803e-11" bound="3.8285630983232944e-13" sigma-canonical="1.4139983281329773e-08"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="5.347066017535653e-08" sigma-stand="2.9519336927474485e-10" bound="9.672934547988125e-12" sigma-canonical="7.973238108292565e-08"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="1.198742327676195e-07" sigma-stand="1.0053753992921645e-05" bound="9.107350334024146e-06" sigma-canonical="1.0619004563431772e-05"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.626695185055545e-07" sigma-stand="1.5136887659538235e-05" bound="1.5071447376640683e-09" sigma-canonical="8.90727404585402e-06"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="1.2859695233919824e-07" sigma-stand="5.173803203701385e-06" bound="8.585824717394545e-06" sigma-canonical="2.4261690627583714e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="8.330084545113282e-09" sigma-stand="6.2515406426982e-11" bound="2.0412575186309312e-13" sigma-canonical="1.4069772601961933e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="8.408818590750522e-09" sigma-stand="2.7631282471805002e-11" bound="1.5361302314115085e-13" sigma-canonical="1.4069652613793696e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="8.825265947415081e-09" sigma-stand="9.284575846670581e-12" bound="1.465731423108532e-13" sigma-canonical="1.4069652482532145e-08"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="5.300356535602183e-08" sigma-stand="2.1096249368649652e-10" bound="5.409065315166953e-12" sigma-canonical="7.850399606384145e-08"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.4014372955957052e-07" sigma-stand="1.0489729969121879e-05" bound="9.292369240098022e-06" sigma-canonical="1.115873437671741e-05"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.4921841944557302e-07" sigma-stand="1.4559147416419416e-05" bound="1.4812081350746352e-09" sigma-canonical="8.907847598352109e-06"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="1.1421989322769246e-07" sigma-stand="1.2277802343631509e-05" bound="8.761481078269922e-06" sigma-canonical="5.4212872227419065e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="8.845482426899661e-09" sigma-stand="7.184645986361563e-11" bound="1.7491782982980446e-13" sigma-canonical="1.3853029583820461e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="8.161049177621008e-09" sigma-stand="1.615565262977511e-11" bound="3.31215324969515e-13" sigma-canonical="1.3852907638616706e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="8.324770183574006e-09" sigma-stand="1.475122545687297e-11" bound="2.000812335738776e-13" sigma-canonical="1.3852907666330674e-08"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.956621598602198e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333318728314965" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.39416667784096776" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0034458915165470035" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088790590899513" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170227919117" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
