<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="6cd9237827d416b44e6a80dd1905b492e0cba42f770debf66f4ae3d766281f5d">
    <service-file path="service.xml" sha256="d769405f524c17963ab779194f0938cb13c8e20d7955f3f8be919c6553c9ffaf"/>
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
        <physical-parameter name="delta_1" value="-6.744706704551671e-05" sigma="1.2120527568419555e-07" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="8.391993904051049e-05" sigma="1.3340670847314506e-07" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="1.3140391123045933e-08" sigma="8.480259783214431e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.1763347215665905e-09" sigma="8.85717435305021e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.333345352795285e-09" sigma="8.318807746464687e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="0.00010278542998687357" sigma="1.633954116398755e-07" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552489934778394" sigma="1.2120669853679773e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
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
        <physical-parameter name="delta_1" value="8.608796753196767e-05" sigma="1.4179275443424024e-07" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-9.518441857388764e-05" sigma="1.2525375673882156e-07" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-2.431272300218476e-08" sigma="8.499620524976065e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="3.269564471224326e-09" sigma="8.741315683190004e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.4245015532011947e-08" sigma="8.697856813636134e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57067975724773" sigma="1.5339499715950787e-07" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554025292247761" sigma="1.4179245128731297e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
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
        <physical-parameter name="delta_1" value="0.00011008664803848305" sigma="1.2859784558826027e-07" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="6.756488561239573e-05" sigma="1.3282856332028288e-07" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="1.0644403796241396e-08" sigma="8.330081803505383e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-7.3283097960984015e-09" sigma="8.408828472862038e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-4.999548813695976e-09" sigma="8.825259119167038e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.1416753969064146" sigma="1.626695185055545e-07" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554265263162465" sigma="1.2859695233919824e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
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
        <physical-parameter name="delta_1" value="-8.884283290503886e-05" sigma="1.1421946222954161e-07" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-6.507087817940566e-05" sigma="1.218290642322665e-07" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-9.810971567546222e-10" sigma="8.845473739855864e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.7822176103404534e-08" sigma="8.161055178197285e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.707061527489482e-09" sigma="8.324773531372184e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="4.712309280143391" sigma="1.4921841944557302e-07" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552275967190085" sigma="1.1421989322769246e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.00039009008359439817" sigma-channel="0.04982684892294482" sigma-noise="0.15527535281058666" total="0.16307452969214858">
        <stand>8.832221788615835e-08 2.3866788954823823e-05 0.0 5.741958361519738e-05 0.00024362773300550872 0.00017203106911690903 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00017661485020071843 0.024030598169800466 0.025094505069544627 0.023569336252494997 0.0002454626587215109 0.00019630714094278048</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00019948366113765943" sigma-channel="0.05036458088924506" sigma-noise="0.15443319089880647" total="0.16243842295795527">
        <stand>3.922760557112027e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.0001837629755982135 2.840519002927512e-08 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00034709770283125726 0.02408258717873727 0.024771088592455057 0.024648003113147448 2.9278094888654892e-08 2.2950807041773767e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.0003902985504109734" sigma-channel="0.0496482954814823" sigma-noise="0.15308884479350324" total="0.16093880817684825">
        <stand>9.734248627619693e-09 2.3856973124312122e-05 0.0 5.742835247215843e-05 0.00024366278413501165 0.00017240267625237245 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017219769177187697 0.023599608905872538 0.023827715023370714 0.025007615201605167 0.00025360320922928904 0.00012772263918850668</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.000559264060117918" sigma-channel="0.049216258633343744" sigma-noise="0.14934059247053816" total="0.15724237803341848">
        <stand>8.715890039643101e-08 8.947412312123196e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305992074294947 1.9418962270732205e-08 0.0</stand>
        <channel-parameters>0.026503603744815533 7.922690893909006e-06 0.02506912494576993 0.023124317132710348 0.023588203200718253 1.943965927977401e-08 0.0004479296746291077</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.04982639248791208" sigma-noise="0.15527535281058666" total="0.16307401942990235">
        <stand>8.832221788615835e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381899463e-08 2.64467927384748e-07 2.5041381381899463e-08 0.0</stand>
        <channel-parameters>0.026830345653890676 4.837353643414854e-06 0.024030598169800466 0.025094505069544627 0.023569336252494997 2.5229985011277016e-08 0.00029064167731200245</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004993858875680793" sigma-channel="0.05036433965506984" sigma-noise="0.15443319089880647" total="0.16243899330623526">
        <stand>3.922760557112027e-08 2.385869542322915e-05 0.0 5.7438404634050903e-05 0.00024367590499443435 0.00035603646181175995 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00017788576518450053 0.02408258717873727 0.024771088592455057 0.024648003113147448 0.00025116418024850537 4.4469166263180724e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.761777237115672e-05" sigma-channel="0.04964839797941759" sigma-noise="0.15308884479350324" total="0.16093838524929518">
        <stand>9.734248627619693e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.016146694255683e-08 1.4723636049592158e-07 2.016146694255683e-08 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0003406543329284452 0.023599608905872538 0.023827715023370714 0.025007615201605167 2.0983970685361428e-08 6.642316178905834e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0005009623297416242" sigma-channel="0.04921609608387863" sigma-noise="0.14934059247053816" total="0.15724213060259884">
        <stand>8.715890039643101e-08 2.3869521271319652e-05 0.0 5.743018809580081e-05 0.0002436499803895526 0.0003582801163689971 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00018367779059931053 0.02506912494576993 0.023124317132710348 0.023588203200718253 0.00024390966603994178 0.0003024469875291829</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00039032695454344014" sigma-channel="0.049826848874200635" sigma-noise="0.15527535281058666" total="0.16307453024404525">
        <stand>8.832221788615835e-08 2.3862066817118552e-05 0.0 5.744410774766515e-05 0.00024362773300550872 0.00017256000497167852 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00017657954138213468 0.024030598169800466 0.025094505069544627 0.023569336252494997 0.0002454626587215109 0.00019632653138156083</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005570917915095163" sigma-channel="0.05036342357512157" sigma-noise="0.15443319089880647" total="0.16243889693253424">
        <stand>3.922760557112027e-08 8.859802188633969e-07 0.0 0.00017674579166508412 2.8405190029245275e-08 0.0005283099480253065 2.8405190029245275e-08 0.0</stand>
        <channel-parameters>0.02711767157871658 8.713272857692693e-06 0.02408258717873727 0.024771088592455057 0.024648003113147448 2.927809488862413e-08 6.598250929851908e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00039016589209966713" sigma-channel="0.049648295552077094" sigma-noise="0.15308884479350324" total="0.16093880787696635">
        <stand>9.734248627619693e-09 2.3860775040100673e-05 0.0 5.7408607455759254e-05 0.00024366278413501165 0.00017210820353138066 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0001722255667878617 0.023599608905872538 0.023827715023370714 0.025007615201605167 0.00025360320922928904 0.00012771249578364812</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00020150265048388634" sigma-channel="0.049215782296322265" sigma-noise="0.14934059247053816" total="0.15724136348241355">
        <stand>8.715890039643101e-08 4.684063941224749e-05 0.0 6.186890468424795e-05 1.9418962270702367e-08 0.0001859610253084995 1.9418962270702367e-08 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0003594048770896006 0.02506912494576993 0.023124317132710348 0.023588203200718253 1.943965927974414e-08 0.0001569874885917385</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.759514986647977e-05" sigma-channel="0.04982686672235982" sigma-noise="0.15527535281058666" total="0.16307408702435605">
        <stand>8.832221788615835e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.50413813819293e-08 2.6446792738479027e-07 2.50413813819293e-08 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0003483570379394382 0.024030598169800466 0.025094505069544627 0.023569336252494997 2.5229985011307076e-08 0.00010199199501233887</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004993829446480045" sigma-channel="0.050364339789976516" sigma-noise="0.15443319089880647" total="0.1624389933390158">
        <stand>3.922760557112027e-08 2.3864051885670918e-05 0.0 5.741058617498008e-05 0.00024367590499443435 0.00035603646181176 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00017792521050444943 0.02408258717873727 0.024771088592455057 0.024648003113147448 0.00025116418024850537 4.4464150077112135e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.00017673562961519954" sigma-channel="0.04964754479571451" sigma-noise="0.15308884479350324" total="0.1609382003749718">
        <stand>9.734248627619693e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942586672e-08 1.4723636049587942e-07 2.0161466942586672e-08 0.0</stand>
        <channel-parameters>0.026735007063671656 3.7689256312934414e-06 0.023599608905872538 0.023827715023370714 0.025007615201605167 2.0983970685392487e-08 0.00018901197318309647</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005009643358333431" sigma-channel="0.04921609612184274" sigma-noise="0.14934059247053816" total="0.15724213062087272">
        <stand>8.715890039643101e-08 2.3865859372140164e-05 0.0 5.74492059445309e-05 0.0002436499803895526 0.00035828011636899706 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0001836497773841991 0.02506912494576993 0.023124317132710348 0.023588203200718253 0.00024390966603994178 0.00030247017569166325</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0003900900835943981" sigma-channel="0.04982686535777917" sigma-noise="0.15527535281058666" total="0.16307453471375513">
        <stand>8.832221788615835e-08 2.3866788954823826e-05 0.0 5.741958361519737e-05 0.00024362773300550872 0.000172031069116909 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00018119215655866303 0.024030598169800466 0.025094505069544634 0.023569336252494993 0.0002454626587215109 0.0001963071409427805</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00019948366113765943" sigma-channel="0.050364548265091395" sigma-noise="0.15443319089880647" total="0.16243841284272936">
        <stand>3.922760557112023e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.0001837629755982135 2.840519002927518e-08 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00034233114483267566 0.024082587178737267 0.02477108859245506 0.024648003113147455 2.9278094888654955e-08 2.2950807041773777e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00039029855041097333" sigma-channel="0.04964831428710585" sigma-noise="0.15308884479350324" total="0.16093881397822904">
        <stand>9.734248627619691e-09 2.3856973124312126e-05 0.0 5.742835247215841e-05 0.00024366278413501165 0.00017240267625237243 0.0002436627841350116 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017753698125713406 0.023599608905872538 0.02382771502337071 0.025007615201605174 0.000253603209229289 0.00012772263918850668</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.000559264060117918" sigma-channel="0.04921625823652541" sigma-noise="0.14934059247053816" total="0.15724237790921586">
        <stand>8.715890039643101e-08 8.947412312123279e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305992074294947 1.9418962270732335e-08 0.0</stand>
        <channel-parameters>0.026503603744815533 4.869209787578314e-06 0.025069124945769933 0.023124317132710345 0.02358820320071825 1.943965927977414e-08 0.00044792967462910764</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.759514986647977e-05" sigma-channel="0.04982689893414311" sigma-noise="0.15527535281058666" total="0.16307409686658625">
        <stand>8.832221788615835e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.504138138189073e-08 2.644679273847791e-07 2.5041381381913545e-08 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0003529343442973829 0.024030598169800466 0.025094505069544634 0.023569336252494993 2.5229985011291204e-08 0.00010199199501233887</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004993829446480045" sigma-channel="0.050364323176417425" sigma-noise="0.15443319089880647" total="0.16243898818796929">
        <stand>3.922760557112023e-08 2.386405188567092e-05 0.0 5.7410586174980036e-05 0.00024367590499443435 0.00035603646181176 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0001731586525058678 0.024082587178737267 0.02477108859245506 0.024648003113147455 0.00025116418024850537 4.446415007711213e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.00017673562961519954" sigma-channel="0.04964754548814334" sigma-noise="0.15308884479350324" total="0.16093820058857797">
        <stand>9.734248627619691e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942505893e-08 1.4723636049589059e-07 2.016146694257095e-08 0.0</stand>
        <channel-parameters>0.026735007063671656 9.108215116550525e-06 0.023599608905872538 0.02382771502337071 0.025007615201605174 2.098397068537612e-08 0.00018901197318309647</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005009643358333431" sigma-channel="0.04921608482250452" sigma-noise="0.14934059247053816" total="0.15724212708422988">
        <stand>8.715890039643101e-08 2.3865859372140164e-05 0.0 5.744920594453093e-05 0.0002436499803895526 0.00035828011636899706 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00018059629627786836 0.025069124945769933 0.023124317132710345 0.02358820320071825 0.00024390966603994178 0.0003024701756916633</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00039032695454344014" sigma-channel="0.04982686530579139" sigma-noise="0.15527535281058666" total="0.16307453526466076">
        <stand>8.832221788615835e-08 2.3862066817118556e-05 0.0 5.744410774766512e-05 0.00024362773300550872 0.00017256000497167855 0.00024362773300550878 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00018115684774007933 0.024030598169800466 0.025094505069544634 0.023569336252494993 0.00024546265872151093 0.0001963265313815608</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005570917915095163" sigma-channel="0.05036342297603039" sigma-noise="0.15443319089880647" total="0.1624388967467888">
        <stand>3.922760557112023e-08 8.859802188633913e-07 0.0 0.00017674579166508412 2.8405190029304964e-08 0.0005283099480253065 2.8405190029304898e-08 0.0</stand>
        <channel-parameters>0.02711767157871658 3.946714859110999e-06 0.024082587178737267 0.02477108859245506 0.024648003113147455 2.927809488868559e-08 6.598250929851908e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.0003901658920996672" sigma-channel="0.04964831436069836" sigma-noise="0.15308884479350324" total="0.16093881367927193">
        <stand>9.734248627619691e-09 2.3860775040100663e-05 0.0 5.740860745575929e-05 0.00024366278413501165 0.00017210820353138069 0.0002436627841350117 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017756485627311872 0.023599608905872538 0.02382771502337071 0.025007615201605174 0.0002536032092292891 0.0001277124957836481</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00020150265048388623" sigma-channel="0.049215760092583466" sigma-noise="0.14934059247053816" total="0.15724135653275267">
        <stand>8.715890039643101e-08 4.68406394122475e-05 0.0 6.186890468424792e-05 1.9418962270762044e-08 0.00018596102530849941 1.9418962270761915e-08 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00035635139598326986 0.025069124945769933 0.023124317132710345 0.02358820320071825 1.943965927980375e-08 0.00015698748859173844</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.04982639314254338" sigma-noise="0.15527535281058666" total="0.16307401962992144">
        <stand>8.832221788615835e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381860897e-08 2.6446792738482134e-07 2.5041381381795877e-08 0.0</stand>
        <channel-parameters>0.026830345653890676 9.41466000135944e-06 0.024030598169800466 0.025094505069544634 0.023569336252494993 2.522998501117265e-08 0.00029064167731200245</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004993858875680794" sigma-channel="0.05036432304524387" sigma-noise="0.15443319089880647" total="0.16243898815634622">
        <stand>3.922760557112023e-08 2.3858695423229135e-05 0.0 5.7438404634050924e-05 0.00024367590499443435 0.00035603646181176006 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00017311920718591882 0.024082587178737267 0.02477108859245506 0.024648003113147455 0.00025116418024850537 4.446916626318073e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.761777237115672e-05" sigma-channel="0.04964843490116124" sigma-noise="0.15308884479350324" total="0.16093839663940596">
        <stand>9.734248627619691e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.0161466942476055e-08 1.472363604958484e-07 2.0161466942453195e-08 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00034599362241370234 0.023599608905872538 0.02382771502337071 0.025007615201605174 2.0983970685253567e-08 6.642316178905834e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0005009623297416242" sigma-channel="0.0492160847828024" sigma-noise="0.14934059247053816" total="0.15724212706541202">
        <stand>8.715890039643101e-08 2.3869521271319666e-05 0.0 5.74301880958008e-05 0.0002436499803895526 0.00035828011636899706 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0001806243094929799 0.025069124945769933 0.023124317132710345 0.02358820320071825 0.00024390966603994178 0.00030244698752918283</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.109988655294852e-05" sigma-channel="0.0496729102015374" sigma-noise="0.15527535281058666" total="0.16302710145721344">
        <stand>9.847113879097397e-08 4.9989731515502807e-05 0.0 3.159076038999217e-06 2.5041381381899463e-08 1.0107676310181486e-05 2.6446792738478053e-07 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00037657218836863854 0.03397952294823361 0.01774388104760462 0.01667139551020015 2.66459814741074e-07 5.533542748266281e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0005073541099138066" sigma-channel="0.050665471100868824" sigma-noise="0.15443319089880647" total="0.1625326361727177">
        <stand>7.764301112940046e-08 1.6247030392396213e-05 0.0 8.434805430051871e-05 0.00024367590499443435 0.0002527641543867438 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0001168760424779902 3.970840088300323e-06 0.030334379294250216 0.030187712873277678 0.00036697762986279435 3.0429874350592738e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005238038954649677" sigma-channel="0.049249476847541905" sigma-noise="0.15308884479350324" total="0.16081660281353663">
        <stand>1.3723328361940906e-07 1.7508016775510247e-05 0.0 0.00016556961396166283 2.016146694255683e-08 0.0004966393583551796 1.47236360495933e-07 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00012637340694159036 0.033382669447837285 0.016842396329226537 0.01768146579867094 1.5324298977196095e-07 0.0001767213531107656</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.0005088121211243205" sigma-channel="0.04836881601221997" sigma-noise="0.14934059247053816" total="0.1569790234765459">
        <stand>1.522399985249031e-07 1.6244706261920795e-05 0.0 8.438632710657077e-05 0.0002436499803895526 0.00025253683694211477 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00012352768897894037 2.82508681125272e-06 0.028321868258227918 0.02889267916194013 0.0003586619764655669 0.00020570533813579745</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00040127908353103766" sigma-channel="0.04967293706393476" sigma-noise="0.15527535281058666" total="0.16302759549202908">
        <stand>9.847113879097397e-08 3.3746917457669215e-05 0.0 8.119698226893569e-05 0.0001722955370442938 0.0002537354093156902 0.00024336326507812397 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0002551198693867416 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0002451961989067698 0.00013891957407270709</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.0004848580580045821" sigma-channel="0.05066560494183278" sigma-noise="0.15443319089880647" total="0.16253260922856522">
        <stand>7.764301112940046e-08 2.2979327801041887e-05 0.0 0.00011931182786389222 0.00017227348621354644 0.0002527925595767731 0.0003560080566217307 0.0</stand>
        <channel-parameters>0.02711767157871658 0.000166453096020597 3.970840088300323e-06 0.030334379294250216 0.030187712873277678 0.0003669483517679057 2.1519531481465478e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00040087817493127435" sigma-channel="0.04925034379457359" sigma-noise="0.15308884479350324" total="0.1608165149087747">
        <stand>1.3723328361940906e-07 3.375131223248847e-05 0.0 8.121105553680429e-05 0.00017225543989187652 0.00025297657422016797 0.00024351554777451566 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00024546655515697314 0.033382669447837285 0.016842396329226537 0.01768146579867094 0.00025344996623951705 9.002283126825815e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00048638518059712416" sigma-channel="0.0483687615652599" sigma-noise="0.14934059247053816" total="0.1569789356103303">
        <stand>1.522399985249031e-07 2.2975638785402787e-05 0.0 0.00011930212871699024 0.00017231909106049762 0.00025251741797984405 0.0003582606974067264 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0001765045917323052 2.82508681125272e-06 0.028321868258227918 0.02889267916194013 0.0003586425368062872 0.00014548808305409278</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005244924536026906" sigma-channel="0.0496724085183686" sigma-noise="0.15527535281058666" total="0.16302778429090467">
        <stand>9.847113879097397e-08 1.749938126213035e-05 0.0 0.0001655775647093384 2.5041381381920566e-08 0.0004973631423211991 2.6446792738475067e-07 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00013363224158626088 0.03397952294823361 0.01774388104760462 0.01667139551020015 2.6645981474104396e-07 0.00027228621495836757</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005073853117957284" sigma-channel="0.05066548403875786" sigma-noise="0.15443319089880647" total="0.16253264030318174">
        <stand>7.764301112940046e-08 1.6239161661485713e-05 0.0 8.436699109387155e-05 0.00024367590499443435 0.00025282096476680237 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00012235428041036076 3.970840088300323e-06 0.030334379294250216 0.030187712873277678 0.00036697762986279435 3.043723505677839e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.0947533158734994e-05" sigma-channel="0.04925034683654036" sigma-noise="0.15308884479350324" total="0.16081602426182529">
        <stand>1.3723328361940906e-07 4.999080577367814e-05 0.0 3.127757871655077e-06 2.0161466942535734e-08 9.313790085156288e-06 1.4723636049590319e-07 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0003645318283563712 0.033382669447837285 0.016842396329226537 0.01768146579867094 1.5324298977192993e-07 3.3141660208921196e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0005087908707331466" sigma-channel="0.04836881979157633" sigma-noise="0.14934059247053816" total="0.15697902457217489">
        <stand>1.522399985249031e-07 1.6250085651691182e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.00025249799901757333 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0001250546862478593 2.82508681125272e-06 0.028321868258227918 0.02889267916194013 0.0003586619764655669 0.00020567135806498114</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00040160464918320157" sigma-channel="0.04967293946183978" sigma-noise="0.15527535281058666" total="0.16302759702432593">
        <stand>9.847113879097397e-08 3.374219531996394e-05 0.0 8.122150640140348e-05 0.0001722955370442938 0.0002537354093156903 0.00024389220093289354 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00025508456056815785 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.00024572911853625197 0.00013890018363392674</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0004849040596824056" sigma-channel="0.05066562365680669" sigma-noise="0.15443319089880647" total="0.1625326151997422">
        <stand>7.764301112940046e-08 2.2971459070131394e-05 0.0 0.00011933076465724509 0.00017227348621354642 0.0002527925595767731 0.0003560648670017893 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0001719313339529676 3.970840088300323e-06 0.030334379294250216 0.030187712873277678 0.00036700690795768307 2.1512170775279833e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00040106080089507634" sigma-channel="0.049250345215289454" sigma-noise="0.15308884479350324" total="0.1608165157992192">
        <stand>1.3723328361940906e-07 3.374751031669992e-05 0.0 8.123080055320347e-05 0.00017225543989187652 0.0002529765742201679 0.00024381002049550765 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0002454386801409884 0.033382669447837285 0.016842396329226537 0.01768146579867094 0.000253756452219061 9.001268786339957e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.0004864167098159399" sigma-channel="0.04836875620322953" sigma-noise="0.14934059247053816" total="0.15697893405586114">
        <stand>1.522399985249031e-07 2.2970259395632387e-05 0.0 0.00011931507469183737 0.00017231909106049764 0.00025251741797984405 0.00035829953533126783 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00017497759446338636 2.82508681125272e-06 0.028321868258227918 0.02889267916194013 0.0003586814161248467 0.00014545410298327647</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005244924536026906" sigma-channel="0.04967239641507155" sigma-noise="0.15527535281058666" total="0.16302778060319062">
        <stand>9.847113879097397e-08 1.749938126213035e-05 0.0 0.00016557756470933835 2.504138138186963e-08 0.0004973631423211991 2.644679273847366e-07 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00012905493522831637 0.03397952294823361 0.01774388104760462 0.01667139551020015 2.664598147410297e-07 0.0002722862149583675</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005073853117957284" sigma-channel="0.05066547275200494" sigma-noise="0.15443319089880647" total="0.16253263678481925">
        <stand>7.764301112940048e-08 1.623916166148571e-05 0.0 8.436699109387158e-05 0.00024367590499443435 0.00025282096476680237 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00011758772241177904 3.970840088307444e-06 0.030334379294250216 0.030187712873277678 0.00036697762986279435 3.043723505677838e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.0947533158735014e-05" sigma-channel="0.049250386645278726" sigma-noise="0.15308884479350324" total="0.16081603645336465">
        <stand>1.3723328361940906e-07 4.999080577367814e-05 0.0 3.12775787165511e-06 2.016146694252699e-08 9.313790085156386e-06 1.4723636049588908e-07 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00036987111784162813 0.033382669447837285 0.016842396329226537 0.01768146579867094 1.5324298977191524e-07 3.3141660208921548e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0005087908707331466" sigma-channel="0.048368811993365" sigma-noise="0.14934059247053816" total="0.1569790221693682">
        <stand>1.522399985249031e-07 1.6250085651691186e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.00025249799901757333 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00012200120514152857 2.8250868112539913e-06 0.028321868258227918 0.02889267916194013 0.0003586619764655669 0.00020567135806498106</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00040127908353103766" sigma-channel="0.049672913765811615" sigma-noise="0.15527535281058666" total="0.16302758839331702">
        <stand>9.847113879097397e-08 3.3746917457669215e-05 0.0 8.119698226893572e-05 0.00017229553704429376 0.0002537354093156902 0.00024336326507812402 0.0</stand>
        <channel-parameters>0.026830345653890676 0.000250542563028797 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.00024519619890676984 0.00013891957407270709</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.0004848580580045821" sigma-channel="0.05066562082574946" sigma-noise="0.15443319089880647" total="0.1625326141799923">
        <stand>7.764301112940048e-08 2.2979327801041887e-05 0.0 0.00011931182786389218 0.0001722734862135465 0.0002527925595767731 0.0003560080566217307 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00017121965401917875 3.970840088307444e-06 0.030334379294250216 0.030187712873277678 0.0003669483517679057 2.1519531481465485e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00040087817493127446" sigma-channel="0.04925037069531253" sigma-noise="0.15308884479350324" total="0.1608165231471759">
        <stand>1.3723328361940906e-07 3.375131223248847e-05 0.0 8.12110555368043e-05 0.00017225543989187657 0.00025297657422016797 0.00024351554777451574 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0002508058446422302 0.033382669447837285 0.016842396329226537 0.01768146579867094 0.00025344996623951715 9.002283126825818e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00048638518059712416" sigma-channel="0.04836875051904729" sigma-noise="0.14934059247053816" total="0.15697893220674264">
        <stand>1.522399985249031e-07 2.2975638785402787e-05 0.0 0.00011930212871699026 0.0001723190910604976 0.00025251741797984405 0.0003582606974067264 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00017345111062597456 2.8250868112539913e-06 0.028321868258227918 0.02889267916194013 0.0003586425368062872 0.0001454880830540928</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.1099886552948505e-05" sigma-channel="0.04967287571169186" sigma-noise="0.15527535281058666" total="0.16302709094846707">
        <stand>9.847113879097397e-08 4.9989731515502807e-05 0.0 3.1590760389992e-06 2.504138138184853e-08 1.0107676310181438e-05 2.644679273847068e-07 0.0</stand>
        <channel-parameters>0.026830345653890676 0.000371994882010694 0.03397952294823361 0.01774388104760462 0.01667139551020015 2.6645981474099965e-07 5.533542748266255e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0005073541099138066" sigma-channel="0.050665482320667976" sigma-noise="0.15443319089880647" total="0.16253263967020892">
        <stand>7.764301112940048e-08 1.624703039239622e-05 0.0 8.434805430051873e-05 0.00024367590499443435 0.0002527641543867438 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00012164260047657195 3.970840088307444e-06 0.030334379294250216 0.030187712873277678 0.00036697762986279435 3.0429874350592744e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.0005238038954649679" sigma-channel="0.04924949083749988" sigma-noise="0.15308884479350324" total="0.16081660709790893">
        <stand>1.3723328361940906e-07 1.7508016775510247e-05 0.0 0.00016556961396166288 2.0161466942548086e-08 0.0004966393583551797 1.4723636049585922e-07 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00013171269642684735 0.033382669447837285 0.016842396329226537 0.01768146579867094 1.532429897718842e-07 0.00017672135311076563</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.0005088121211243205" sigma-channel="0.048368823906796234" sigma-noise="0.14934059247053816" total="0.156979025909045">
        <stand>1.522399985249031e-07 1.624470626192079e-05 0.0 8.438632710657074e-05 0.0002436499803895526 0.00025253683694211477 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00012658117008527108 2.8250868112539913e-06 0.028321868258227918 0.02889267916194013 0.0003586619764655669 0.00020570533813579756</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00040160464918320146" sigma-channel="0.04967291616697142" sigma-noise="0.15527535281058666" total="0.1630275899266053">
        <stand>9.847113879097397e-08 3.3742195319963955e-05 0.0 8.122150640140342e-05 0.00017229553704429376 0.00025373540931569017 0.00024389220093289348 0.0</stand>
        <channel-parameters>0.026830345653890676 0.0002505072542102134 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0002457291185362519 0.00013890018363392668</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0004849040596824056" sigma-channel="0.05066560770593692" sigma-noise="0.15443319089880647" total="0.16253261022744386">
        <stand>7.764301112940048e-08 2.297145907013138e-05 0.0 0.00011933076465724505 0.00017227348621354652 0.0002527925595767731 0.0003560648670017893 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00016716477595438584 3.970840088307444e-06 0.030334379294250216 0.030187712873277678 0.00036700690795768307 2.1512170775279843e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.0004010608008950764" sigma-channel="0.049250372113005654" sigma-noise="0.15308884479350324" total="0.16081652403669489">
        <stand>1.3723328361940906e-07 3.3747510316699916e-05 0.0 8.123080055320346e-05 0.00017225543989187657 0.000252976574220168 0.00024381002049550754 0.0</stand>
        <channel-parameters>0.026735007063671656 0.0002507779696262454 0.033382669447837285 0.016842396329226537 0.01768146579867094 0.0002537564522190609 9.001268786339963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0004864167098159399" sigma-channel="0.048368767345806515" sigma-noise="0.14934059247053816" total="0.1569789374891412">
        <stand>1.522399985249031e-07 2.29702593956324e-05 0.0 0.00011931507469183741 0.00017231909106049756 0.00025251741797984405 0.00035829953533126783 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00017803107556971706 2.8250868112539913e-06 0.028321868258227918 0.02889267916194013 0.0003586814161248467 0.0001454541029832763</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0005096304118519714" sigma-channel="0.04998085638060341" sigma-noise="0.15527535281058666" total="0.16312198171352427">
        <stand>3.1896919472311284e-08 1.6241706677935874e-05 0.0 8.437666750129609e-05 0.00024362773300550872 0.0002537604506970721 0.0003585960150157494 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00012357217419505407 3.492599889284093e-06 0.030737660150610194 0.028866090735503988 0.0003612968448494096 0.00013339061401672827</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236463301799516" sigma-channel="0.050060941854818734" sigma-noise="0.15443319089880647" total="0.162345257263826">
        <stand>2.700215920035007e-07 1.750813260060889e-05 0.0 0.00016558282436200656 2.840519002927512e-08 0.0004964684645712074 5.124918186865981e-07 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00012997597173899323 0.0340641288126711 0.017516148931641835 0.01742207518170706 5.282409334949431e-07 6.200572055323481e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0005094727819541445" sigma-channel="0.05004345479036665" sigma-noise="0.15308884479350324" total="0.16106148307426063">
        <stand>1.6477732133964905e-08 1.6244187037313205e-05 0.0 8.434196542767813e-05 0.00024366278413501165 0.00025295641275322546 0.000358924191731997 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00012185063911273682 2.7621927940915875e-06 0.02918199781975096 0.030624105608560687 0.00037356680141530037 8.669614517693842e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.088480337221443e-05" sigma-channel="0.05004803278067712" sigma-noise="0.14934059247053816" total="0.15750371657180126">
        <stand>4.963699835878719e-08 4.999503380148193e-05 0.0 3.1631939892963266e-06 1.9418962270732205e-08 8.867437590291464e-06 1.0581695791640455e-06 0.0</stand>
        <channel-parameters>0.026503603744815533 0.000381186545782516 0.035446402159094864 0.016356706799740696 0.016680225719508442 1.059297391507588e-06 7.48585432670816e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.0004872760085975806" sigma-channel="0.049980917179703134" sigma-noise="0.15527535281058666" total="0.16312193203393913">
        <stand>3.1896919472311284e-08 2.2967383009663097e-05 0.0 0.00011930605490789863 0.00017229553704429376 0.0002537354093156902 0.0003586210563971312 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00017386204295187694 3.492599889284093e-06 0.030737660150610194 0.028866090735503988 0.00036132207483442085 9.431056323815414e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00040056151174204773" sigma-channel="0.05006199418277513" sigma-noise="0.15443319089880647" total="0.16234523141216098">
        <stand>2.700215920035007e-07 3.374855039632896e-05 0.0 8.123921089434688e-05 0.00017227348621354644 0.0002527925595767731 0.00024316341317574773 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00024957141052319424 0.0340641288126711 0.017516148931641835 0.01742207518170706 0.0002506359393150104 3.1569657756514954e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.00048710928801665697" sigma-channel="0.05004354326280744" sigma-noise="0.15308884479350324" total="0.16106144137553308">
        <stand>1.6477732133964905e-08 2.297136377501057e-05 0.0 0.0001193215918305391 0.00017225543989187657 0.00025297657422016797 0.0003589443531989396 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00016567127524322943 2.7621927940915875e-06 0.02918199781975096 0.030624105608560687 0.0003735877853859857 6.128695732902077e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.0004000577141931434" sigma-channel="0.05004828296256376" sigma-noise="0.14934059247053816" total="0.15750429591959356">
        <stand>4.963699835878719e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.00017231909106049762 0.00025251741797984405 0.0002425918108103886 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00025688135156156044 0.035446402159094864 0.016356706799740696 0.016680225719508442 0.00024285036864843423 0.00021316260834585723</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.0005096029332663204" sigma-channel="0.049980846086316505" sigma-noise="0.15527535281058666" total="0.16312197847349025">
        <stand>3.1896919472311284e-08 1.6248643575436583e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.0002537103679343084 0.0003585960150157494 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00011936777258732358 3.492599889284093e-06 0.030737660150610194 0.028866090735503988 0.0003612968448494096 0.00013336205819337301</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.091849431598701e-05" sigma-channel="0.05006209619575832" sigma-noise="0.15443319089880647" total="0.16234477669267228">
        <stand>2.700215920035007e-07 4.9994324654490814e-05 0.0 3.1322210323836914e-06 2.8405190029296216e-08 9.116654582338688e-06 5.124918186865682e-07 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00036920629462734424 0.0340641288126711 0.017516148931641835 0.01742207518170706 5.282409334949123e-07 1.1386111458636812e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.0005094948509123971" sigma-channel="0.050043441626857" sigma-noise="0.15308884479350324" total="0.16106147905403412">
        <stand>1.6477732133964905e-08 1.62386019608547e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.00025299673568711053 0.000358924191731997 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00011630778230204401 2.7621927940915875e-06 0.02918199781975096 0.030624105608560687 0.00037356680141530037 8.671104191293508e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005233657170335044" sigma-channel="0.05004850902571738" sigma-noise="0.14934059247053816" total="0.15750472922049813">
        <stand>4.963699835878719e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270711102e-08 0.0004961673983693968 1.0581695791640156e-06 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0001326041705557164 0.035446402159094864 0.016356706799740696 0.016680225719508442 1.0592973915075582e-06 0.0004188625505274867</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00048723538984442213" sigma-channel="0.04998090242037074" sigma-noise="0.15527535281058666" total="0.16312192739031714">
        <stand>3.1896919472311284e-08 2.2974319907163813e-05 0.0 0.00011928936065364405 0.00017229553704429374 0.0002537354093156902 0.00035857097363436747 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00016965764134414652 3.492599889284093e-06 0.030737660150610194 0.028866090735503988 0.00036127161486439836 9.433911906150938e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0004011793797902313" sigma-channel="0.050061999683034666" sigma-noise="0.15443319089880647" total="0.16234523463393108">
        <stand>2.700215920035007e-07 3.3753906858770756e-05 0.0 8.121139243527599e-05 0.00017227348621354644 0.00025279255957677305 0.00024418839681312094 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00024961085584314314 0.0340641288126711 0.017516148931641835 0.01742207518170706 0.0002516924211820003 3.157467394258354e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00048707654627061985" sigma-channel="0.0500435616245943" sigma-noise="0.15308884479350324" total="0.16106144698172128">
        <stand>1.6477732133964905e-08 2.297694885146907e-05 0.0 0.0001193081508525774 0.0001722554398918766 0.00025297657422016797 0.0003589040302650545 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017121413205392229 2.7621927940915875e-06 0.02918199781975096 0.030624105608560687 0.000373545817444615 6.13018540650174e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00040134103291698526" sigma-channel="0.05004829353006461" sigma-noise="0.14934059247053816" total="0.15750430254233555">
        <stand>4.963699835878719e-08 3.374946879426568e-05 0.0 8.120715120548583e-05 0.00017231909106049762 0.0002525174179798441 0.0002447081499687167 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00025690936477667197 0.035446402159094864 0.016356706799740696 0.016680225719508442 0.0002449689634314494 0.00021318579650833765</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.0005096029332663204" sigma-channel="0.04998085722775793" sigma-noise="0.15527535281058666" total="0.1631219818872468">
        <stand>3.1896919472311284e-08 1.6248643575436586e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.00025371036793430833 0.0003585960150157494 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00012394507894526814 3.492599889285311e-06 0.030737660150610198 0.028866090735503985 0.0003612968448494096 0.00013336205819337296</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.091849431598703e-05" sigma-channel="0.050062061269458336" sigma-noise="0.15443319089880647" total="0.16234476592248753">
        <stand>2.700215920035007e-07 4.9994324654490814e-05 0.0 3.1322210323837245e-06 2.8405190029245275e-08 9.116654582338786e-06 5.124918186866417e-07 0.0</stand>
        <channel-parameters>0.02711767157871658 0.0003644397366287626 0.0340641288126711 0.01751614893164183 0.017422075181707065 5.28240933494988e-07 1.1386111458636935e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0005094948509123972" sigma-channel="0.050043454320924864" sigma-noise="0.15308884479350324" total="0.16106148299821071">
        <stand>1.6477732133964922e-08 1.6238601960854697e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.0002529967356871106 0.000358924191731997 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00012164707178730097 2.7621927940985653e-06 0.029181997819750963 0.030624105608560683 0.00037356680141530037 8.671104191293507e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005233657170335043" sigma-channel="0.050048517209101404" sigma-noise="0.14934059247053816" total="0.15750473182084038">
        <stand>4.963699835878716e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270702367e-08 0.0004961673983693967 1.0581695791640893e-06 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00013565765166204715 0.035446402159094864 0.01635670679974069 0.016680225719508446 1.0592973915076318e-06 0.0004188625505274867</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.0004872760085975806" sigma-channel="0.049980901466824386" sigma-noise="0.15527535281058666" total="0.16312192721947935">
        <stand>3.1896919472311284e-08 2.296738300966309e-05 0.0 0.00011930605490789863 0.0001722955370442938 0.0002537354093156902 0.00035862105639713126 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00016928473659393237 3.492599889285311e-06 0.030737660150610198 0.028866090735503985 0.0003613220748344209 9.43105632381541e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.0004005615117420477" sigma-channel="0.05006197064721963" sigma-noise="0.15443319089880647" total="0.16234522415456196">
        <stand>2.700215920035007e-07 3.3748550396328966e-05 0.0 8.123921089434684e-05 0.0001722734862135465 0.0002527925595767731 0.00024316341317574767 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00024480485252461253 0.0340641288126711 0.01751614893164183 0.017422075181707065 0.00025063593931501035 3.1569657756514954e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00048710928801665697" sigma-channel="0.050043561223580876" sigma-noise="0.15308884479350324" total="0.16106144695614183">
        <stand>1.6477732133964922e-08 2.2971363775010566e-05 0.0 0.00011932159183053913 0.00017225543989187652 0.00025297657422016797 0.00035894435319893964 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00017101056472848644 2.7621927940985653e-06 0.029181997819750963 0.030624105608560683 0.0003735877853859858 6.128695732902075e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.00040005771419314337" sigma-channel="0.05004829872822155" sigma-noise="0.14934059247053816" total="0.15750430092926146">
        <stand>4.963699835878716e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.0001723190910604976 0.00025251741797984405 0.00024259181081038854 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00025993483266789126 0.035446402159094864 0.01635670679974069 0.016680225719508446 0.00024285036864843417 0.00021316260834585723</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0005096304118519714" sigma-channel="0.04998084527331286" sigma-noise="0.15527535281058666" total="0.16312197831023165">
        <stand>3.1896919472311284e-08 1.6241706677935874e-05 0.0 8.43766675012961e-05 0.00024362773300550872 0.0002537604506970722 0.0003585960150157494 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00011899486783710954 3.492599889285311e-06 0.030737660150610198 0.028866090735503985 0.0003612968448494096 0.0001333906140167283</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236463301799519" sigma-channel="0.0500609297060652" sigma-noise="0.15443319089880647" total="0.16234525351762494">
        <stand>2.700215920035007e-07 1.750813260060889e-05 0.0 0.00016558282436200664 2.8405190029224178e-08 0.0004964684645712075 5.124918186866118e-07 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00012520941374041155 0.0340641288126711 0.01751614893164183 0.017422075181707065 5.282409334949572e-07 6.200572055323482e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0005094727819541445" sigma-channel="0.05004344207457967" sigma-noise="0.15308884479350324" total="0.16106147912333565">
        <stand>1.6477732133964922e-08 1.6244187037313205e-05 0.0 8.434196542767812e-05 0.00024366278413501165 0.0002529564127532254 0.000358924191731997 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00011651134962747985 2.7621927940985653e-06 0.029181997819750963 0.030624105608560683 0.00037356680141530037 8.669614517693846e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.088480337221441e-05" sigma-channel="0.0500480561303964" sigma-noise="0.14934059247053816" total="0.157503723991358">
        <stand>4.963699835878716e-08 4.999503380148193e-05 0.0 3.163193989296294e-06 1.941896227072347e-08 8.867437590291366e-06 1.0581695791640592e-06 0.0</stand>
        <channel-parameters>0.026503603744815533 0.0003842400268888467 0.035446402159094864 0.01635670679974069 0.016680225719508446 1.059297391507602e-06 7.485854326708077e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00048723538984442213" sigma-channel="0.04998091816740021" sigma-noise="0.15527535281058666" total="0.16312193221524085">
        <stand>3.1896919472311284e-08 2.297431990716381e-05 0.0 0.000119289360653644 0.00017229553704429382 0.0002537354093156902 0.0003585709736343674 0.0</stand>
        <channel-parameters>0.026830345653890676 0.00017423494770209106 3.492599889285311e-06 0.030737660150610198 0.028866090735503985 0.0003612716148643983 9.433911906150948e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0004011793797902314" sigma-channel="0.05006197614372604" sigma-noise="0.15443319089880647" total="0.16234522737517407">
        <stand>2.700215920035007e-07 3.3753906858770735e-05 0.0 8.121139243527604e-05 0.0001722734862135465 0.00025279255957677316 0.000244188396813121 0.0</stand>
        <channel-parameters>0.02711767157871658 0.00024484429784456144 0.0340641288126711 0.01751614893164183 0.017422075181707065 0.00025169242118200033 3.157467394258355e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.0004870765462706198" sigma-channel="0.050043543642101826" sigma-noise="0.15308884479350324" total="0.16106144139436415">
        <stand>1.6477732133964922e-08 2.2976948851469084e-05 0.0 0.00011930815085257744 0.00017225543989187652 0.00025297657422016797 0.0003589040302650545 0.0</stand>
        <channel-parameters>0.026735007063671656 0.00016587484256866536 2.7621927940985653e-06 0.029181997819750963 0.030624105608560683 0.000373545817444615 6.130185406501735e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00040134103291698526" sigma-channel="0.050048309297428185" sigma-noise="0.14934059247053816" total="0.15750430755254632">
        <stand>4.963699835878716e-08 3.3749468794265687e-05 0.0 8.120715120548582e-05 0.0001723190910604976 0.000252517417979844 0.00024470814996871676 0.0</stand>
        <channel-parameters>0.026503603744815533 0.00025996284588300267 0.035446402159094864 0.01635670679974069 0.016680225719508446 0.00024496896343144945 0.00021318579650833752</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.0127433541032855" sigma-channel="1.535680181219733" sigma-noise="0.15527535281058666" total="1.8460967351311515">
        <stand>8.832221788615837e-08 2.386442788597119e-05 1.007717277223307 5.743184568143127e-05 1.7798176697657218e-20 0.00021328370317146654 1.0449252125721334e-20 0.10077172772233069</stand>
        <channel-parameters>0.026830345653890666 1.0334838434018188 0.02403059816980046 0.025094505069544637 0.023569336252495004 1.7932226839312242e-20 1.1347872838228767</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.307382395674207" sigma-channel="1.0513372978138236" sigma-noise="0.15443319089880647" total="2.5403096748414162">
        <stand>3.922760557112028e-08 2.3861373654450037e-05 1.0077552436985708 5.7424495404515504e-05 1.4175268795111327e-20 2.073231096256835 1.4175268795111327e-20 0.1007755243698571</stand>
        <channel-parameters>0.027117671578716585 1.017706843922073 0.02408258717873726 0.024771088592455068 0.02464800311314746 1.4610881477213245e-20 0.25893324159723613</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.0125064509986552" sigma-channel="1.2542349838501294" sigma-noise="0.15308884479350324" total="1.619169818897214">
        <stand>9.734248627619696e-09 2.3858874082206396e-05 1.0074815576930236 5.7418479963958854e-05 1.940575394776819e-20 0.00017165455874032458 1.940575394776819e-20 0.10074815576930238</stand>
        <channel-parameters>0.02673500706367166 1.013141984004041 0.02359960890587253 0.02382771502337072 0.025007615201605177 1.2548697716376822e-20 0.7376881942917203</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.3071561183299822" sigma-channel="2.045314046591157" sigma-noise="0.14934059247053816" total="3.086840053532093">
        <stand>8.715890039643101e-08 2.3867690321729908e-05 1.00768691653008 5.743969702016586e-05 7.516266063639025e-21 2.0730128073688108 2.1879432224104508e-20 0.10076869165300799</stand>
        <channel-parameters>0.026503603744815533 1.0574901010454243 0.025069124945769936 0.02312431713271036 0.023588203200718267 2.1902751637379972e-20 1.7500291986032492</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.0127433193860562" sigma-channel="1.5351523524089978" sigma-noise="0.15527535281058666" total="1.8456576636143605">
        <stand>8.832221788615837e-08 2.3864427885971186e-05 1.0077172427890755 5.743184568143125e-05 1.0449252125721334e-20 0.000212754767316697 1.0449252125721334e-20 0.10077172427890754</stand>
        <channel-parameters>0.026830345653890666 1.033130649010236 0.02403059816980046 0.025094505069544637 0.023569336252495004 1.0527952531467187e-20 1.134394650150552</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.3065947741235373" sigma-channel="1.050970965427249" sigma-noise="0.15443319089880647" total="2.5394426618130765">
        <stand>3.922760557112028e-08 2.3861373654450037e-05 1.00742016663731 5.7424495404515504e-05 5.225803487604401e-22 2.0725190233332125 5.225803487604401e-22 0.10074201666373099</stand>
        <channel-parameters>0.027117671578716585 1.0173510329463842 0.02408258717873726 0.024771088592455068 0.02464800311314746 5.386394888464325e-22 0.2588443082808959</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125064788109437" sigma-channel="1.2538065306473898" sigma-noise="0.15308884479350324" total="1.618837972228348">
        <stand>9.734248627619696e-09 2.3858874082206396e-05 1.0074815854169183 5.7418479963958854e-05 1.940575394776819e-20 0.0001713600860193328 1.940575394776819e-20 0.10074815854169183</stand>
        <channel-parameters>0.02673500706367166 1.0127975607454818 0.02359960890587253 0.02382771502337072 0.025007615201605177 2.019742775302555e-20 0.7374327591567482</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.3066601592203857" sigma-channel="2.044606542615644" sigma-noise="0.14934059247053816" total="3.0860005860013646">
        <stand>8.715890039643101e-08 2.3867690321729908e-05 1.008021957942595 5.743969702016586e-05 7.516266063639025e-21 2.0722962471360735 7.516266063639025e-21 0.1008021957942595</stand>
        <channel-parameters>0.026503603744815533 1.0571227734774409 0.025069124945769936 0.02312431713271036 0.023588203200718267 7.524277008019621e-21 1.749424281440028</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.038230022499618" sigma-channel="4.604356492748266" sigma-noise="0.15527535281058666" total="5.518609500329009">
        <stand>8.832221788615836e-08 2.386442788597119e-05 3.0231517972351294 5.743184568143125e-05 2.0324369519260175e-20 0.0006393221736596301 2.0324369519260175e-20 0.3023151797235129</stand>
        <channel-parameters>0.02683034565389067 3.100098335813874 0.024030598169800466 0.025094505069544634 0.023569336252495 3.1583857594401563e-20 3.4039692177963055</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359560821399" sigma-channel="3.1504267273025355" sigma-noise="0.15443319089880647" total="7.6061985475483835">
        <stand>3.922760557112027e-08 2.386137365445003e-05 3.022930648590635 5.74244954045155e-05 1.56774104628132e-21 6.218981215846882 1.56774104628132e-21 0.3022930648590636</stand>
        <channel-parameters>0.027117671578716585 3.0527647207905293 0.024082587178737267 0.02477108859245506 0.024648003113147455 1.6159184665392975e-21 0.776710791475368</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.037519375717513" sigma-channel="3.759654998227666" sigma-noise="0.15308884479350324" total="4.835800436117871">
        <stand>9.734248627619694e-09 2.3858874082206396e-05 3.022444700803416 5.7418479963958834e-05 2.5147101269593102e-20 0.000514669203499982 2.5147101269593102e-20 0.30224447008034155</stand>
        <channel-parameters>0.026735007063671656 3.039081528753564 0.02359960890587254 0.023827715023370714 0.025007615201605167 2.617299809415737e-20 2.2128091477401886</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972341016275" sigma-channel="6.133655331075363" sigma-noise="0.14934059247053816" total="9.248993917075573">
        <stand>8.715890039643101e-08 2.3867690321729908e-05 3.0233957964459917 5.743969702016585e-05 5.020244751094239e-22 6.218321861873695 1.1525411333013249e-20 0.3023395796445991</stand>
        <channel-parameters>0.026503603744815533 3.17210297556829 0.025069124945769933 0.02312431713271035 0.023588203200718257 1.1537695282034017e-20 5.249482678646527</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.038229987783514" sigma-channel="4.603828416726728" sigma-noise="0.15527535281058666" total="5.518168897788287">
        <stand>8.832221788615836e-08 2.386442788597119e-05 3.023151762802017 5.743184568143125e-05 2.583606294821209e-20 0.0006387932378048605 3.1347756377164e-20 0.3023151762802017</stand>
        <channel-parameters>0.02683034565389067 3.0997451414222894 0.024030598169800466 0.025094505069544634 0.023569336252495 3.1583857594401563e-20 3.4035765841239813</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.920571944073247" sigma-channel="3.1500600205856397" sigma-noise="0.15443319089880647" total="7.605329958446047">
        <stand>3.922760557112027e-08 2.3861373654450026e-05 3.0225955824170065 5.742449540451552e-05 1.56774104628132e-21 6.218269142923258 9.455645811622505e-21 0.30225955824170075</stand>
        <channel-parameters>0.027117671578716585 3.052408909814841 0.024082587178737267 0.02477108859245506 0.024648003113147455 9.746222258005458e-21 0.7766218581590277</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.037519403528897" sigma-channel="3.7592262462426755" sigma-noise="0.15308884479350324" total="4.835467122383788">
        <stand>9.734248627619694e-09 2.3858874082206396e-05 3.02244472852641 5.741847996395885e-05 1.9635407840641187e-20 0.0005143747307789902 1.9635407840641187e-20 0.30224447285264094</stand>
        <channel-parameters>0.026735007063671656 3.0387371054950045 0.02359960890587254 0.023827715023370714 0.025007615201605167 2.617299809415737e-20 2.2125537126052164</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920476377098869" sigma-channel="6.132947644909422" sigma-noise="0.14934059247053816" total="9.24815347589685">
        <stand>8.715890039643101e-08 2.3867690321729908e-05 3.023730826972032 5.743969702016585e-05 1.05213623827944e-20 6.217605301640956 5.020244751094239e-22 0.30237308269720325</stand>
        <channel-parameters>0.026503603744815533 3.1717356480003054 0.025069124945769933 0.02312431713271035 0.023588203200718257 5.025595400091691e-22 5.248877761483306</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.076460026684452" sigma-channel="9.208044540712327" sigma-noise="0.15527535281058666" total="11.033383939427946">
        <stand>8.832221788615836e-08 2.3864427885971186e-05 6.046303577251813 5.743184568143125e-05 2.4802620430283605e-20 0.0012783798793918754 2.4113658751664618e-20 0.6046303577251813</stand>
        <channel-parameters>0.02683034565389067 6.200020074431953 0.02403059816980047 0.025094505069544634 0.023569336252495 2.290697363989564e-20 6.8077421187564475</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.842325304742076" sigma-channel="6.300066215104551" sigma-noise="0.15443319089880647" total="15.209360728428258">
        <stand>3.922760557112028e-08 2.3861373654450033e-05 6.045693745721053 5.74244954045155e-05 3.13548209256264e-21 12.43760639523195 3.13548209256264e-21 0.6045693745721054</stand>
        <channel-parameters>0.027117671578716585 6.105351536093215 0.024082587178737267 0.024771088592455057 0.024648003113147448 3.231836933078595e-21 1.5533771162925658</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.075038764387649" sigma-channel="7.518603887739744" sigma-noise="0.15308884479350324" total="9.66741623206263">
        <stand>9.734248627619694e-09 2.385887408220639e-05 6.04488941546985 5.741847996395885e-05 2.6180543787521586e-20 0.001029191170639468 2.3424697073045627e-20 0.604488941546985</stand>
        <channel-parameters>0.026735007063671663 6.077990845877847 0.023599608905872538 0.02382771502337071 0.025007615201605164 2.653153231462528e-20 4.425490577912891</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.841696697442774" sigma-channel="12.26666064919938" sigma-noise="0.14934059247053816" total="18.49556253697557">
        <stand>8.715890039643101e-08 2.3867690321729908e-05 6.046959126526451 5.743969702016585e-05 1.0019337907684977e-20 12.436285443631023 1.0040489502188477e-21 0.604695912652645</stand>
        <channel-parameters>0.026503603744815533 6.344022287352587 0.025069124945769933 0.023124317132710348 0.023588203200718253 1.0051190800183383e-21 10.49866289871144</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.0764599919721425" sigma-channel="9.207516441496969" sigma-noise="0.15527535281058666" total="11.03294319253324">
        <stand>8.832221788615836e-08 2.3864427885971186e-05 6.046303542822478 5.743184568143126e-05 2.4113658751664618e-20 0.0012778509435371057 2.4113658751664618e-20 0.6046303542822477</stand>
        <channel-parameters>0.02683034565389067 6.199666880040374 0.02403059816980047 0.025094505069544634 0.023569336252495 2.151867220717469e-20 6.807349485084124</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.841537704203732" sigma-channel="6.299699473235326" sigma-noise="0.15443319089880647" total="15.208492005469383">
        <stand>3.922760557112028e-08 2.386137365445003e-05 6.04535871629423 5.742449540451552e-05 7.887904765341185e-21 12.436894322308332 3.13548209256264e-21 0.604535871629423</stand>
        <channel-parameters>0.027117671578716585 6.104995725117526 0.024082587178737267 0.024771088592455057 0.024648003113147448 3.231836933078595e-21 1.553288182976226</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.0750387921959765" sigma-channel="7.51817510771186" sigma-noise="0.15308884479350324" total="9.667082779789588">
        <stand>9.734248627619694e-09 2.3858874082206396e-05 6.0448894431898035 5.7418479963958834e-05 2.962535218061653e-20 0.0010288966979184763 2.7558467144759564e-20 0.6044889443189801</stand>
        <channel-parameters>0.026735007063671663 6.077646422619287 0.023599608905872538 0.02382771502337071 0.025007615201605164 2.5097395432753644e-20 4.425235142777919</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.841200717312026" sigma-channel="12.26595294594587" sigma-noise="0.14934059247053816" total="18.49472199254794">
        <stand>8.715890039643101e-08 2.3867690321729908e-05 6.047294120309598 5.743969702016585e-05 1.2027435808122673e-20 12.435568883398282 1.0040489502188477e-21 0.6047294120309599</stand>
        <channel-parameters>0.026503603744815533 6.343654959784604 0.025069124945769933 0.023124317132710348 0.023588203200718253 1.0051190800183383e-21 10.498057981548218</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.127433365892658" sigma-channel="15.346421073560228" sigma-noise="0.15527535281058666" total="18.387540803022024">
        <stand>8.832221788615837e-08 2.386442788597119e-05 10.077172617272105 5.743184568143125e-05 2.2965389287299634e-21 0.002130456820368203 1.7224041965474727e-21 1.00771726172721</stand>
        <channel-parameters>0.026830345653890666 10.333249059256069 0.02403059816980047 0.025094505069544637 0.023569336252495004 4.0492125121027645e-21 11.346105986703307</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.070279621694336" sigma-channel="10.499773381159377" sigma-noise="0.15443319089880647" total="25.347719670402686">
        <stand>3.922760557112028e-08 2.3861373654450033e-05 10.07604452283783 5.742449540451548e-05 5.369337170650023e-21 20.72910663441205 5.189920066842994e-21 1.0076044522837828</stand>
        <channel-parameters>0.027117671578716585 10.175467289830129 0.02408258717873726 0.02477108859245506 0.024648003113147455 5.349408753293281e-21 2.5889322160488306</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125064616246398" sigma-channel="12.530688705657647" sigma-noise="0.15308884479350324" total="16.110820249622957">
        <stand>9.734248627619696e-09 2.3858874082206396e-05 10.074815701693337 5.741847996395885e-05 5.7413473218249085e-22 0.001715220460158783 1.7224041965474727e-21 1.0074815701693336</stand>
        <channel-parameters>0.02673500706367166 10.129869935376894 0.02359960890587254 0.023827715023370714 0.025007615201605167 5.97557034113182e-22 7.375732484809828</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.069329184426664" sigma-channel="20.4440932066484" sigma-noise="0.14934059247053816" total="30.824944422887878">
        <stand>8.715890039643101e-08 2.3867690321729908e-05 10.078376919022155 5.743969702016586e-05 3.0728683267262343e-21 20.726903552640792 7.307742739827676e-22 1.0078376919022154</stand>
        <channel-parameters>0.026503603744815533 10.573248036398322 0.025069124945769936 0.02312431713271035 0.023588203200718257 7.31553143705324e-22 17.497569858798</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433331189343" sigma-channel="15.345892969396452" sigma-noise="0.15527535281058666" total="18.387100025317935">
        <stand>8.832221788615837e-08 2.3864427885971186e-05 10.077172582851718 5.743184568143125e-05 4.0189431252774365e-21 0.0021299278845134328 1.1482694643649817e-21 1.0077172582851717</stand>
        <channel-parameters>0.026830345653890666 10.332895864864481 0.02403059816980047 0.025094505069544637 0.023569336252495004 1.1569178606007898e-21 11.345713353030984</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.069492059582114" sigma-channel="10.49940663178968" sigma-noise="0.15443319089880647" total="25.346850950704756">
        <stand>3.922760557112028e-08 2.3861373654450033e-05 10.075709580520979 5.742449540451548e-05 3.2163319249656824e-21 20.728394561488425 3.3957490287727116e-21 1.007570958052098</stand>
        <channel-parameters>0.027117671578716585 10.17511147885444 0.02408258717873726 0.02477108859245506 0.024648003113147455 3.500101994741075e-21 2.58884328273249</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125064644047484" sigma-channel="12.530259919646566" sigma-noise="0.15308884479350324" total="16.110486767768435">
        <stand>9.734248627619696e-09 2.3858874082206396e-05 10.074815729406085 5.741847996395885e-05 1.7224041965474727e-21 0.001714925987437791 5.167212589642418e-21 1.0074815729406081</stand>
        <channel-parameters>0.02673500706367166 10.129525512118331 0.02359960890587254 0.023827715023370714 0.025007615201605167 1.792671102339546e-21 7.375477049674857</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.068833165862277" sigma-channel="20.44338549974938" sigma-noise="0.14934059247053816" total="30.824103830254497">
        <stand>8.715890039643101e-08 2.386769032172991e-05 10.078711825704593 5.743969702016586e-05 1.914927159109155e-21 20.726186992408053 7.404459772348652e-22 1.0078711825704594</stand>
        <channel-parameters>0.026503603744815533 10.572880708830333 0.025069124945769936 0.02312431713271035 0.023588203200718257 7.412351551977317e-22 17.496964941634776</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127421788576745" sigma-channel="1.5356832616644478" sigma-noise="0.15527535281058666" total="1.8460986528851049">
        <stand>8.832221788615837e-08 2.386442788597119e-05 1.0077161078101884 5.743184568143127e-05 3.1003275537854506e-21 0.00021328370317164603 2.538597576626495e-16 0.10077161078101883</stand>
        <channel-parameters>0.026830345653890666 1.0334884207081763 0.02403059816980046 0.025094505069544637 0.023569336252495 2.5577915197128865e-16 1.1347872838228767</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.307382395614063" sigma-channel="1.0513326837304158" sigma-noise="0.15443319089880647" total="2.540307765197099">
        <stand>3.9227605571120225e-08 2.3861373654450033e-05 1.0077552435622257 5.742449540451548e-05 1.5220429492632207e-20 2.0732310962568357 2.890592814099374e-20 0.10077552435622256</stand>
        <channel-parameters>0.027117671578716585 1.0177020773640741 0.02408258717873726 0.02477108859245507 0.024648003113147462 2.979422091823449e-20 0.25893324159723613</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.01250762641336" sigma-channel="1.2542392968085185" sigma-noise="0.15308884479350324" total="1.619173894800726">
        <stand>9.73424862761969e-09 2.3858874082206396e-05 1.0074827272743876 5.7418479963958854e-05 1.2056829375832309e-20 0.00017165455874014514 2.539128651253763e-16 0.10074827272743875</stand>
        <channel-parameters>0.02673500706367166 1.0131473232935262 0.02359960890587253 0.023827715023370704 0.025007615201605177 2.6426380203332383e-16 0.7376881942917203</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.307156118371101" sigma-channel="2.0453124678494308" sigma-noise="0.14934059247053816" total="3.0868390075021708">
        <stand>8.715890039643101e-08 2.3867690321729915e-05 1.0076869166232914 5.7439697020165866e-05 7.181583080232742e-21 2.0730128073688108 2.190176825183236e-20 0.1007686916623291</stand>
        <channel-parameters>0.026503603744815533 1.0574870475643183 0.025069124945769936 0.023124317132710348 0.023588203200718253 2.1925111471167148e-20 1.7500291986032488</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.0127421441404454" sigma-channel="1.5351492719657116" sigma-noise="0.15527535281058666" total="1.8456544565344546">
        <stand>8.832221788615837e-08 2.386442788597119e-05 1.0077160733759571 5.743184568143126e-05 1.0449252125721334e-20 0.00021275476731687646 2.537506720635348e-16 0.1007716073375957</stand>
        <channel-parameters>0.026830345653890666 1.0331260717038782 0.02403059816980046 0.025094505069544637 0.023569336252495 2.5563956983140714e-16 1.134394650150552</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.3065947740633925" sigma-channel="1.050975579506589" sigma-noise="0.15443319089880647" total="2.5394445713397547">
        <stand>3.9227605571120225e-08 2.386137365445003e-05 1.0074201665009648 5.742449540451548e-05 1.4175268795111327e-20 2.0725190233332125 1.5253383368495513e-20 0.10074201665009645</stand>
        <channel-parameters>0.027117671578716585 1.0173557995043825 0.02408258717873726 0.02477108859245507 0.024648003113147462 1.5722119795030927e-20 0.2588443082808959</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.0125076542256481" sigma-channel="1.253802217689783" sigma-noise="0.15308884479350324" total="1.6188353669689675">
        <stand>9.73424862761969e-09 2.3858874082206396e-05 1.007482754998282 5.7418479963958854e-05 1.940575394776819e-20 0.0001713600860191534 2.5380785588286016e-16 0.1007482754998282</stand>
        <channel-parameters>0.02673500706367166 1.0127922214559961 0.02359960890587253 0.023827715023370704 0.025007615201605177 2.641315029059712e-16 0.7374327591567482</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.3066601592615266" sigma-channel="2.0446081213584306" sigma-noise="0.14934059247053816" total="3.086001632016534">
        <stand>8.715890039643101e-08 2.386769032172991e-05 1.0080219580358063 5.7439697020165866e-05 7.516266063639025e-21 2.0722962471360735 2.2236738582943958e-20 0.10080219580358063</stand>
        <channel-parameters>0.026503603744815533 1.0571258269585475 0.025069124945769936 0.023124317132710348 0.023588203200718253 2.2260435310496044e-20 1.7494242814400276</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.03822649676278" sigma-channel="4.604359574635077" sigma-noise="0.15527535281058666" total="5.518610130581394">
        <stand>8.832221788615836e-08 2.386442788597119e-05 3.0231482889957744 5.743184568143127e-05 3.1347756377164e-20 0.0006393221736601686 7.614745508127983e-16 0.30231482889957745</stand>
        <channel-parameters>0.02683034565389067 3.100102913120231 0.024030598169800466 0.025094505069544637 0.023569336252494997 7.672041789763247e-16 3.403969217796305</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.921359560640965" sigma-channel="3.150422108506206" sigma-noise="0.15443319089880647" total="7.606196634316784">
        <stand>3.9227605571120225e-08 2.3861373654450026e-05 3.0229306481816005 5.74244954045155e-05 1.56774104628132e-21 6.218981215846882 8.691506614388217e-20 0.30229306481816004</stand>
        <channel-parameters>0.027117671578716585 3.0527599542325308 0.02408258717873726 0.02477108859245507 0.024648003113147462 8.958600703574443e-20 0.7767107914753683</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.0375229019616325" sigma-channel="3.759659314193094" sigma-noise="0.15308884479350324" total="4.835806006566073">
        <stand>9.734248627619691e-09 2.3858874082206396e-05 3.022448209547507 5.741847996395885e-05 1.9635407840641187e-20 0.0005146692034994435 7.615956358278156e-16 0.3022448209547507</stand>
        <channel-parameters>0.026735007063671656 3.0390868680430496 0.02359960890587254 0.023827715023370704 0.025007615201605177 7.926712971361147e-16 2.2128091477401886</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972341139652" sigma-channel="6.1336537519267855" sigma-noise="0.14934059247053816" total="9.248992869924004">
        <stand>8.715890039643101e-08 2.3867690321729915e-05 3.0233957967256253 5.743969702016586e-05 5.020244751094239e-22 6.218321861873695 5.481679610707631e-20 0.3023395796725625</stand>
        <channel-parameters>0.026503603744815533 3.172099922087184 0.025069124945769936 0.023124317132710345 0.02358820320071825 5.487522063609353e-20 5.249482678646526</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.0382264620466755" sigma-channel="4.603825334840062" sigma-noise="0.15527535281058666" total="5.518164385335609">
        <stand>8.832221788615836e-08 2.386442788597119e-05 3.023148254562662 5.743184568143125e-05 2.583606294821209e-20 0.000638793237805399 7.613512266723255e-16 0.30231482545626615</stand>
        <channel-parameters>0.02683034565389067 3.0997405641159332 0.024030598169800466 0.025094505069544637 0.023569336252494997 7.670630928432245e-16 3.4035765841239813</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.9205719438928135" sigma-channel="3.1500646393816942" sigma-noise="0.15443319089880647" total="7.605331871347263">
        <stand>3.9227605571120225e-08 2.3861373654450026e-05 3.022595582007971 5.742449540451548e-05 1.2591127904185145e-20 6.218269142923259 9.005096874528185e-20 0.3022595582007972</stand>
        <channel-parameters>0.027117671578716585 3.0524136763728382 0.02408258717873726 0.02477108859245507 0.024648003113147462 9.281825572853097e-20 0.7766218581590278</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.037522929773016" sigma-channel="3.759221930276816" sigma-noise="0.15308884479350324" total="4.835465982133594">
        <stand>9.734248627619691e-09 2.3858874082206396e-05 3.0224482372705013 5.7418479963958834e-05 3.0658794698545013e-20 0.0005143747307784518 7.614680056768514e-16 0.3022448237270501</stand>
        <channel-parameters>0.026735007063671656 3.038731766205519 0.02359960890587254 0.023827715023370704 0.025007615201605177 7.925038616551562e-16 2.2125537126052164</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.92047637722227" sigma-channel="6.132949224058445" sigma-noise="0.14934059247053816" total="9.24815452320786">
        <stand>8.715890039643101e-08 2.3867690321729915e-05 3.0237308272516668 5.743969702016586e-05 5.020244751094239e-22 6.217605301640956 6.684507293287308e-20 0.30237308272516655</stand>
        <channel-parameters>0.026503603744815533 3.171738701481412 0.025069124945769936 0.023124317132710345 0.02358820320071825 6.6916306848254e-20 5.248877761483304</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.076452975210776" sigma-channel="9.208047622734458" sigma-noise="0.15527535281058666" total="11.033382628083015">
        <stand>8.832221788615836e-08 2.3864427885971186e-05 6.046296560773104 5.743184568143126e-05 2.824742882337855e-20 0.0012783798793929522 1.5228833057852886e-15 0.6046296560773103</stand>
        <channel-parameters>0.02683034565389067 6.200024651738313 0.02403059816980047 0.025094505069544637 0.023569336252494997 1.5343587261764296e-15 6.807742118756448</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325304381212" sigma-channel="6.300061595865557" sigma-noise="0.15443319089880647" total="15.209358814705624">
        <stand>3.9227605571120245e-08 2.3861373654450026e-05 6.045693744902984 5.742449540451548e-05 3.13548209256264e-21 12.437606395231954 1.8544534328292913e-19 0.6045693744902984</stand>
        <channel-parameters>0.027117671578716585 6.105346769535214 0.024082587178737257 0.024771088592455068 0.02464800311314746 1.911441659675929e-19 1.5533771162925663</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.075045816875888" sigma-channel="7.5186082039875535" sigma-noise="0.15308884479350324" total="9.667424020731188">
        <stand>9.734248627619694e-09 2.3858874082206396e-05 6.044896432958033 5.741847996395885e-05 2.6869505466140573e-20 0.0010291911706383915 1.5231058404074825e-15 0.6044896432958031</stand>
        <channel-parameters>0.026735007063671663 6.077996185167334 0.023599608905872538 0.023827715023370704 0.025007615201605174 1.5852379022798529e-15 4.425490577912891</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.841696697689542" sigma-channel="12.266659070012562" sigma-noise="0.14934059247053816" total="18.49556148980913">
        <stand>8.715890039643101e-08 2.3867690321729915e-05 6.046959127085718 5.7439697020165866e-05 2.3050822666026497e-20 12.436285443631023 9.901477690837241e-20 0.6046959127085718</stand>
        <channel-parameters>0.026503603744815533 6.34401923387148 0.02506912494576994 0.023124317132710338 0.023588203200718246 9.912030828045986e-20 10.498662898711439</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.076452940498466" sigma-channel="9.207513359474895" sigma-noise="0.15527535281058666" total="11.032936736798211">
        <stand>8.832221788615836e-08 2.3864427885971186e-05 6.0462965263437685 5.743184568143125e-05 2.5491582108902595e-20 0.0012778509435381828 1.522751369623833e-15 0.6046296526343767</stand>
        <channel-parameters>0.02683034565389067 6.199662302734013 0.02403059816980047 0.025094505069544637 0.023569336252494997 1.5342237138620976e-15 6.807349485084124</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537703842866" sigma-channel="6.2997040924742285" sigma-noise="0.15443319089880647" total="15.208493918534186">
        <stand>3.9227605571120245e-08 2.3861373654450026e-05 6.045358715476159 5.742449540451548e-05 3.13548209256264e-21 12.436894322308333 1.917171484857285e-19 0.6045358715476159</stand>
        <channel-parameters>0.027117671578716585 6.105000491675522 0.024082587178737257 0.024771088592455068 0.02464800311314746 1.9760870669629318e-19 1.5532881829762262</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.075045844684215" sigma-channel="7.518170791463804" sigma-noise="0.15308884479350324" total="9.667083854970672">
        <stand>9.734248627619694e-09 2.385887408220639e-05 6.044896460677986 5.741847996395885e-05 3.238119889509249e-20 0.0010288966979173995 1.5229656367058835e-15 0.6044896460677984</stand>
        <channel-parameters>0.026735007063671663 6.077641083329803 0.023599608905872538 0.023827715023370704 0.025007615201605174 1.58509771539965e-15 4.425235142777919</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.841200717558817" sigma-channel="12.265954525132916" sigma-noise="0.14934059247053816" total="18.494723040071154">
        <stand>8.715890039643101e-08 2.3867690321729908e-05 6.047294120868866 5.7439697020165866e-05 1.0019337907684977e-20 12.435568883398282 1.2307137261084965e-19 0.6047294120868866</stand>
        <channel-parameters>0.026503603744815533 6.3436580132657125 0.02506912494576994 0.023124317132710338 0.023588203200718246 1.23202543848334e-19 10.498057981548218</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421613436528" sigma-channel="15.34642415561122" sigma-noise="0.15527535281058666" total="18.387536902353705">
        <stand>8.832221788615837e-08 2.3864427885971186e-05 10.07716092314092 5.743184568143125e-05 1.7224041965474727e-21 0.002130456820369998 2.538075114020209e-15 1.007716092314092</stand>
        <channel-parameters>0.026830345653890666 10.333253636562423 0.02403059816980047 0.025094505069544637 0.023569336252494997 2.5571899224253742e-15 11.346105986703307</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.070279621092887" sigma-channel="10.499768761825937" sigma-noise="0.15443319089880647" total="25.347717756391418">
        <stand>3.922760557112023e-08 2.386137365445003e-05 10.076044521474376 5.742449540451548e-05 2.4268966682147575e-21 20.72910663441205 2.985850680955795e-19 1.0076044521474379</stand>
        <channel-parameters>0.027117671578716585 10.175462523272131 0.024082587178737257 0.024771088592455068 0.02464800311314746 3.077607277764425e-19 2.588932216048831</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125076370393465" sigma-channel="12.530693021965732" sigma-noise="0.15308884479350324" total="16.110830993820308">
        <stand>9.734248627619691e-09 2.3858874082206396e-05 10.074827397506976 5.741847996395885e-05 4.0189431252774365e-21 0.0017152204601569882 2.538440837844609e-15 1.0074827397506976</stand>
        <channel-parameters>0.02673500706367166 10.129875274666377 0.02359960890587254 0.023827715023370704 0.025007615201605177 2.6419998294208053e-15 7.375732484809828</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.069329184837947" sigma-channel="20.444091627453403" sigma-noise="0.14934059247053816" total="30.824943375822862">
        <stand>8.715890039643101e-08 2.386769032172991e-05 10.07837691995427 5.743969702016587e-05 1.1710470263717334e-21 20.72690355264079 2.0302716818392526e-19 1.0078376919954268</stand>
        <channel-parameters>0.026503603744815533 10.573244982917215 0.02506912494576994 0.023124317132710345 0.02358820320071825 2.0324355745730924e-19 17.497569858798</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.127421578733216" sigma-channel="15.34588988734549" sigma-noise="0.15527535281058666" total="18.387090979899842">
        <stand>8.832221788615837e-08 2.386442788597119e-05 10.077160888720536 5.743184568143125e-05 0.0 0.002129927884515228 2.537993586888239e-15 1.0077160888720533</stand>
        <channel-parameters>0.026830345653890666 10.332891287558125 0.02403059816980047 0.025094505069544637 0.023569336252494997 2.5571008397501077e-15 11.345713353030984</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.069492058980664" sigma-channel="10.499411251123075" sigma-noise="0.15443319089880647" total="25.346852863620622">
        <stand>3.922760557112023e-08 2.386137365445003e-05 10.075709579157525 5.742449540451547e-05 2.713964034306003e-21 20.728394561488425 2.9084521748328217e-19 1.007570957915753</stand>
        <channel-parameters>0.027117671578716585 10.175116245412436 0.024082587178737257 0.024771088592455068 0.02464800311314746 2.9978302791182953e-19 2.5888432827324905</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.125076398194551" sigma-channel="12.53025560333833" sigma-noise="0.15308884479350324" total="16.110490797882857">
        <stand>9.734248627619691e-09 2.3858874082206396e-05 10.074827425219723 5.741847996395885e-05 1.7224041965474727e-21 0.0017149259874359966 2.538355865904246e-15 1.007482742521972</stand>
        <channel-parameters>0.02673500706367166 10.12952017282885 0.02359960890587254 0.023827715023370704 0.025007615201605177 2.641904220295347e-15 7.375477049674857</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.06883316627358" sigma-channel="20.443387078944514" sigma-noise="0.14934059247053816" total="30.82410487792758">
        <stand>8.715890039643101e-08 2.3867690321729918e-05 10.078711826636708 5.743969702016587e-05 4.292904632614027e-21 20.72618699240805 2.0730984043483784e-19 1.0078711826636704</stand>
        <channel-parameters>0.026503603744815533 10.572883762311442 0.02506912494576994 0.023124317132710345 0.02358820320071825 2.0753079424184953e-19 17.496964941634776</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.0493814894440456" sigma-channel="1.667964004214924" sigma-noise="0.15527535281058666" total="2.6469187452249137">
        <stand>9.847113879097397e-08 3.374455638881658e-05 1.4250406229523986 8.12092443351696e-05 1.0809950589179636e-21 1.4659182280117482 0.00021328370317159347 0.14250406229523985</stand>
        <channel-parameters>0.026830345653890666 1.461362605113451 0.0339795229482336 0.017743881047604625 0.016671395510200155 0.00021489008741580785 0.8025309672432428</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.5390255669950226" sigma-channel="2.137542973007332" sigma-noise="0.15443319089880647" total="3.322587907303373">
        <stand>7.764301112940046e-08 3.934365455246369e-09 0.0002839965959329183 9.468396676427128e-09 3.117551595750926e-20 1.4657297056099605 2.0732310962568357 2.8399659593291834e-05</stand>
        <channel-parameters>0.027117671578716585 0.00016503540915044706 3.970840088300323e-06 0.03033437929425021 0.03018771287327769 2.1369424636750676 2.1339246947433256e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491145745829393" sigma-channel="1.525865814572056" sigma-noise="0.15308884479350324" total="2.5594087634155027">
        <stand>1.3723328361940903e-07 3.3749411274594206e-05 1.425008734059729 8.122092804500388e-05 3.211881539773594e-22 1.465576375184547 0.00017165455874045154 0.14250087340597287</stand>
        <channel-parameters>0.02673500706367166 1.4331350910312306 0.03338266944783729 0.016842396329226537 0.01768146579867094 0.00017865734863841656 0.5215024441429247</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.5390711415429967" sigma-channel="2.075785823398473" sigma-noise="0.14934059247053816" total="3.2829973589690846">
        <stand>1.5223999852490315e-07 2.689694885196106e-09 5.485147566105468e-06 6.472987423571255e-09 2.899380397521579e-20 1.4661173767031503 2.0730128073688108 5.485147566105487e-07</stand>
        <channel-parameters>0.026503603744815533 0.00011991334841267785 2.8250868112527207e-06 0.028321868258227915 0.02889267916194012 2.075222254208437 9.864422954262457e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.04885211306989" sigma-channel="1.6673833246595593" sigma-noise="0.15527535281058666" total="2.646142960570001">
        <stand>9.847113879097397e-08 3.374455638881657e-05 1.4248037005442413 8.12092443351696e-05 8.429919630853846e-21 1.4654107571931172 0.00021275476731682393 0.1424803700544241</stand>
        <channel-parameters>0.026830345653890666 1.4608524006834964 0.0339795229482336 0.017743881047604625 0.016671395510200155 0.00021435716778632572 0.8022531474855361</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.538152246731299" sigma-channel="2.136809224441751" sigma-noise="0.15443319089880647" total="3.3214484942111757">
        <stand>7.764301112940046e-08 3.934365455248025e-09 4.710450972136209e-05 9.468396676436926e-09 2.3826591385573373e-20 1.4652241204908074 2.072519023333212 4.710450972136213e-06</stand>
        <channel-parameters>0.027117671578716585 0.00017051364708281763 3.970840088300323e-06 0.03033437929425021 0.03018771287327769 2.1362085084153417 2.1331886241247607e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.048919142616045" sigma-channel="1.5253432113482825" sigma-noise="0.15308884479350324" total="2.5589407495651337">
        <stand>1.3723328361940903e-07 3.3749411274594206e-05 1.4252456013305674 8.122092804500388e-05 7.027736417958523e-21 1.465070422036107 0.00017136008601945966 0.14252456013305673</stand>
        <channel-parameters>0.02673500706367166 1.4326441857959324 0.03338266944783729 0.016842396329226537 0.01768146579867094 0.0001783508626588727 0.5213224086237931</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.5381945013417884" sigma-channel="2.075068694174713" sigma-noise="0.14934059247053816" total="3.2818659364369367">
        <stand>1.5223999852490315e-07 2.689694885196106e-09 0.00023146964955688044 6.4729874235663546e-09 2.1644879403279904e-20 1.465612341867191 2.0722962471360735 2.3146964955688035e-05</stand>
        <channel-parameters>0.026503603744815533 0.00011838635114375894 2.8250868112527207e-06 0.028321868258227915 0.02889267916194012 2.0745049302555065 9.861024947180828e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.147615078695128" sigma-channel="5.001338445441218" sigma-noise="0.15527535281058666" total="7.926579832237769">
        <stand>9.847113879097397e-08 3.374455638881658e-05 4.274884942599889 8.12092443351696e-05 1.880378853905376e-20 4.397247213216614 0.0006393221736600107 0.42748849425998875</stand>
        <channel-parameters>0.02683034565389067 4.3835776109103985 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0006441373426179413 2.4073150819720213</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203373282292" sigma-channel="6.410293671168981" sigma-noise="0.15443319089880647" total="9.956016692647559">
        <stand>7.764301112940047e-08 3.934365455245425e-09 0.0006150938529293137 9.46839667642885e-09 1.6362839867200988e-20 4.39668353171073 6.218981215846882 6.150938529293136e-05</stand>
        <channel-parameters>0.027117671578716585 0.0005005844653837116 3.970840088300323e-06 0.030334379294250216 0.030187712873277688 6.410093435765476 6.401038013611415e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.147148244802597" sigma-channel="4.5749546866327115" sigma-noise="0.15308884479350324" total="7.664272837179172">
        <stand>1.3723328361940906e-07 3.37494112745942e-05 4.275263073298281 8.122092804500387e-05 9.63564461932078e-22 4.3962231724052 0.0005146692035003628 0.4275263073298279</stand>
        <channel-parameters>0.026735007063671656 4.298914367858393 0.033382669447837285 0.01684239632922654 0.017681465798670942 0.0005356655599357057 1.5643272969096427</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.61633677697945" sigma-channel="6.225137354793904" sigma-noise="0.14934059247053816" total="9.837846491940175">
        <stand>1.5223999852490315e-07 2.689694885199715e-09 0.0002205032041013849 6.472987423571178e-09 3.186447763612825e-20 4.397847095273492 6.218321861873695 2.2050320410138485e-05</stand>
        <channel-parameters>0.026503603744815533 0.0003582130479691148 2.8250868112527207e-06 0.028321868258227918 0.02889267916194012 6.22494943867238 0.00029589870855705743</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.147085707726865" sigma-channel="5.000757536797462" sigma-noise="0.15527535281058666" total="7.925802740112005">
        <stand>9.847113879097397e-08 3.374455638881658e-05 4.274648027890032 8.12092443351696e-05 3.2429851767538905e-21 4.396739742397982 0.0006387932378052411 0.4274648027890032</stand>
        <channel-parameters>0.02683034565389067 4.383067406480443 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0006436044229884591 2.407037262214315</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.615330053018221" sigma-channel="6.409559739268221" sigma-noise="0.15443319089880647" total="9.954876065431543">
        <stand>7.764301112940047e-08 3.934365455246666e-09 0.00037820946403352765 9.468396676436198e-09 2.7386226725104817e-20 4.396177946591574 6.218269142923259 3.7820946403352754e-05</stand>
        <channel-parameters>0.027117671578716585 0.0005060627033160823 3.970840088300323e-06 0.030334379294250216 0.030187712873277688 6.409359480505751 6.400301942992847e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.146952807427536" sigma-channel="4.5744318411932365" sigma-noise="0.15308884479350324" total="7.663803995462307">
        <stand>1.3723328361940906e-07 3.37494112745942e-05 4.275499932872609 8.122092804500387e-05 1.0059822395971746e-20 4.3957172192567615 0.0005143747307793709 0.42754999328726084</stand>
        <channel-parameters>0.026735007063671656 4.298423462623094 0.033382669447837285 0.01684239632922654 0.017681465798670942 0.000535359073956162 1.5641472613905105</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.615460136777037" sigma-channel="6.224420052407777" sigma-noise="0.14934059247053816" total="9.836713917575096">
        <stand>1.5223999852490315e-07 2.689694885198473e-09 0.00045745030187093985 6.472987423563828e-09 4.2887864494032064e-20 4.3973420604375315 6.2176053016409565 4.574503018709398e-05</stand>
        <channel-parameters>0.026503603744815533 0.00035668605070019577 2.8250868112527207e-06 0.028321868258227918 0.02889267916194012 6.224232114719448 0.0002958647284862411</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.29496546080194" sigma-channel="10.00201642958811" sigma-noise="0.15527535281058666" total="15.850256110714854">
        <stand>9.8471138790974e-08 3.374455638881658e-05 8.549651414853596 8.120924433516957e-05 4.537416504396044e-21 8.794240691023912 0.0012783798793926367 0.8549651414853595</stand>
        <channel-parameters>0.02683034565389067 8.766900119605818 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0012880082254211416 4.81449125406519</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.231970085036878" sigma-channel="12.819920045654934" sigma-noise="0.15443319089880647" total="19.909472927701895">
        <stand>7.764301112940046e-08 3.934365455245871e-09 0.0011117325218210597 9.468396676435108e-09 3.2725679734401976e-20 8.793114270861883 12.437606395231953 0.00011117325218210595</stand>
        <channel-parameters>0.027117671578716585 0.001003908049733609 3.970840088300323e-06 0.03033437929425021 0.030187712873277685 12.819819893901089 0.00012801707991913543</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.294198770725975" sigma-channel="9.14925030959327" sigma-noise="0.15308884479350324" total="15.325780268427211">
        <stand>1.3723328361940906e-07 3.37494112745942e-05 8.550644589371954 8.122092804500387e-05 1.927128923864156e-21 8.792193368236182 0.0010291911706402294 0.8550644589371952</stand>
        <channel-parameters>0.026735007063671663 8.597583283099137 0.033382669447837285 0.016842396329226537 0.017681465798670942 0.0010711778768816395 3.128564576059719</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235232461646" sigma-channel="12.44963420316435" sigma-noise="0.14934059247053816" total="19.673247941867785">
        <stand>1.5223999852490315e-07 2.689694885196436e-09 0.0005594929501158723 6.472987423563714e-09 3.0658794698545013e-20 8.795441673129003 12.436285443631022 5.5949295011587224e-05</stand>
        <channel-parameters>0.026503603744815533 0.0007156625973037699 2.8250868112527207e-06 0.028321868258227925 0.02889267916194012 12.449540215368295 0.0005917804270787068</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.294436108082078" sigma-channel="10.001435499453414" sigma-noise="0.15527535281058666" total="15.849478909435156">
        <stand>9.8471138790974e-08 3.374455638881657e-05 8.549414526126244 8.120924433516957e-05 1.7509357211411606e-20 8.793733220205278 0.0012778509435378673 0.8549414526126242</stand>
        <channel-parameters>0.02683034565389067 8.766389915175862 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0012874753057916597 4.814213434307484</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231096764774438" sigma-channel="12.819186096559452" sigma-noise="0.15443319089880647" total="19.908332186463955">
        <stand>7.764301112940046e-08 3.934365455247112e-09 0.0008748741121046232 9.468396676442457e-09 3.2725679734401976e-20 8.792608685742726 12.43689432230833 8.748741121046231e-05</stand>
        <channel-parameters>0.027117671578716585 0.0010093862876659793 3.970840088300323e-06 0.03033437929425021 0.030187712873277685 12.819085938641363 0.00012800971921294978</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.29400331510301" sigma-channel="9.148727441428806" sigma-noise="0.15308884479350324" total="15.325311334642324">
        <stand>1.3723328361940906e-07 3.3749411274594206e-05 8.550881422969825 8.122092804500387e-05 9.096257934039667e-21 8.79168741508774 0.0010288966979192377 0.8550881422969824</stand>
        <channel-parameters>0.026735007063671663 8.59709237786384 0.033382669447837285 0.016842396329226537 0.017681465798670942 0.0010708713909020956 3.1283845405405875</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231358592257983" sigma-channel="12.448916884537825" sigma-noise="0.14934059247053816" total="19.672115259337048">
        <stand>1.5223999852490315e-07 2.6896948851976778e-09 0.0007964140618287774 6.472987423563714e-09 3.0658794698545013e-20 8.794936638293045 12.435568883398282 7.964140618287773e-05</stand>
        <channel-parameters>0.026503603744815533 0.000714135600034851 2.8250868112527207e-06 0.028321868258227925 0.02889267916194012 12.448822891415364 0.0005917464470078904</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.491432628096533" sigma-channel="16.669702176753507" sigma-noise="0.15527535281058666" total="26.415940116692237">
        <stand>9.847113879097397e-08 3.374455638881658e-05 14.24934003105052 8.120924433516957e-05 1.8831787419120518e-22 14.656898661433644 0.0021304568203694718 1.424934003105052</stand>
        <channel-parameters>0.026830345653890666 14.611330131199717 0.03397952294823361 0.017743881047604625 0.01667139551020015 0.002146502735825409 8.024059483522747</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325701142688" sigma-channel="21.366181972725773" sigma-noise="0.15443319089880647" total="33.18136697465282">
        <stand>7.764301112940046e-08 3.9343654552473324e-09 0.0017739039407148102 9.468396676426151e-09 8.037886250554873e-21 14.655021923063423 20.72910663441205 0.00017739039407148102</stand>
        <channel-parameters>0.027117671578716585 0.0016750061622001378 3.970840088300323e-06 0.030334379294250216 0.03018771287327769 21.36612183808191 0.00021335934629649716</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490266150985324" sigma-channel="15.24843483780733" sigma-noise="0.15308884479350324" total="25.541910816058213">
        <stand>1.3723328361940903e-07 3.374941127459419e-05 14.251153290941735 8.122092804500388e-05 2.8738274771903124e-22 14.653486962677489 0.001715220460160052 1.4251153290941736</stand>
        <channel-parameters>0.02673500706367166 14.329141836753466 0.03338266944783729 0.016842396329226537 0.017681465798670942 0.0017851942994762183 5.214214281593154</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.386766506872988" sigma-channel="20.749051014674336" sigma-noise="0.14934059247053816" total="32.78770096082685">
        <stand>1.5223999852490315e-07 2.6896948851963195e-09 0.0010114927546637103 6.472987423572748e-09 5.7413473218249085e-22 14.658901110269689 20.726903552640792 0.00010114927546637098</stand>
        <channel-parameters>0.026503603744815533 0.0011922619964166434 2.8250868112527207e-06 0.028321868258227918 0.02889267916194011 20.748994584296184 0.0009862893851075724</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.490903318635514" sigma-channel="16.669121242033764" sigma-noise="0.15527535281058666" total="26.415162922656368">
        <stand>9.847113879097397e-08 3.374455638881658e-05 14.249103203915881 8.120924433516957e-05 1.8211536884475128e-21 14.65639119061501 0.0021299278845147017 1.4249103203915878</stand>
        <channel-parameters>0.026830345653890666 14.610819926769755 0.03397952294823361 0.017743881047604625 0.01667139551020015 0.0021459698161959266 8.02378166376504</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.385452380884285" sigma-channel="21.36544801996193" sigma-noise="0.15443319089880647" total="33.1802262090886">
        <stand>7.764301112940046e-08 3.934365455246848e-09 0.001537107115827995 9.468396676423473e-09 5.7413473218249085e-22 14.654516337944264 20.728394561488425 0.0001537107115827995</stand>
        <channel-parameters>0.027117671578716585 0.001680484400132509 3.970840088300323e-06 0.030334379294250216 0.03018771287327769 21.365387882822183 0.00021335198559031162</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.4900706521052" sigma-channel="15.247911964794483" sigma-noise="0.15308884479350324" total="25.541441831047553">
        <stand>1.3723328361940903e-07 3.37494112745942e-05 14.251390062961232 8.122092804500388e-05 7.718089279980079e-22 14.65298100952905 0.00171492598743906 1.425139006296123</stand>
        <channel-parameters>0.02673500706367166 14.328650931518169 0.03338266944783729 0.016842396329226537 0.017681465798670942 0.0017848878134966739 5.214034246074022</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.38588986666654" sigma-channel="20.74833369258304" sigma-noise="0.14934059247053816" total="32.7865682552148">
        <stand>1.5223999852490315e-07 2.6896948851961255e-09 0.00124835226524404 6.472987423574852e-09 4.0189431252774365e-21 14.658396075433728 20.72618699240805 0.000124835226524404</stand>
        <channel-parameters>0.026503603744815533 0.0011907349991477246 2.8250868112527207e-06 0.028321868258227918 0.02889267916194011 20.748277260343247 0.000986255405036756</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.0492151047110934" sigma-channel="1.667959993875437" sigma-noise="0.15527535281058666" total="2.6467873963987922">
        <stand>9.847113879097397e-08 3.374455638881658e-05 1.4248037005442413 8.120924433516957e-05 1.047844945597368e-21 1.465918228011748 0.00021328370317133955 0.1424803700544241</stand>
        <channel-parameters>0.026830345653890666 1.4613580278070932 0.0339795229482336 0.017743881047604625 0.016671395510200155 0.0002148900874155521 0.8025309672432427</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.5390255513946314" sigma-channel="2.137542973380663" sigma-noise="0.15443319089880647" total="3.3225878956221826">
        <stand>7.764301112940048e-08 3.9343654552539424e-09 4.710450972166002e-05 9.46839667642822e-09 2.3826591385573373e-20 1.4657297056099607 2.0732310962568357 4.710450972165999e-06</stand>
        <channel-parameters>0.027117671578716585 0.00016980196714932967 3.970840088307446e-06 0.03033437929425021 0.03018771287327769 2.1369424636750676 2.1339246947423963e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.0492809526888927" sigma-channel="1.52587082938052" sigma-noise="0.15308884479350324" total="2.5595449606146987">
        <stand>1.3723328361940903e-07 3.3749411274594186e-05 1.4252456013305674 8.12209280450039e-05 7.636955604112029e-21 1.4655763751845472 0.00017165455874019762 0.14252456013305673</stand>
        <channel-parameters>0.02673500706367166 1.4331404303207156 0.03338266944783729 0.016842396329226537 0.01768146579867094 0.0001786573486381523 0.5215024441429248</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.539071152193268" sigma-channel="2.0757858232243263" sigma-noise="0.14934059247053816" total="3.282997367095897">
        <stand>1.5223999852490315e-07 2.6896948851958766e-09 0.00023146964955693148 6.472987423576326e-09 2.1644879403279904e-20 1.4661173767031506 2.0730128073688108 2.314696495569314e-05</stand>
        <channel-parameters>0.026503603744815533 0.00011685986730640073 2.8250868112539917e-06 0.028321868258227915 0.02889267916194012 2.075222254208437 9.864422954299052e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.0490185272785473" sigma-channel="1.6673873349979844" sigma-noise="0.15527535281058666" total="2.6462743405083455">
        <stand>9.847113879097397e-08 3.374455638881658e-05 1.4250406229523986 8.120924433516957e-05 1.047844945597368e-21 1.465410757193117 0.00021275476731657012 0.14250406229523985</stand>
        <channel-parameters>0.026830345653890666 1.4608569779898544 0.0339795229482336 0.017743881047604625 0.016671395510200155 0.00021435716778607 0.802253147485536</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.538152262337058" sigma-channel="2.1368092240667043" sigma-noise="0.15443319089880647" total="3.3214485058953516">
        <stand>7.764301112940048e-08 3.9343654552539424e-09 0.00028399659593321625 9.46839667642822e-09 3.117551595750926e-20 1.4652241204908074 2.072519023333212 2.8399659593321622e-05</stand>
        <channel-parameters>0.027117671578716585 0.00016574708908453678 3.970840088307446e-06 0.03033437929425021 0.03018771287327769 2.1362085084153417 2.1331886241238327e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527351276906" sigma-channel="1.525338196542237" sigma-noise="0.15308884479350324" total="2.558804521241145">
        <stand>1.3723328361940903e-07 3.37494112745942e-05 1.425008734059729 8.122092804500388e-05 7.060893539759737e-21 1.465070422036107 0.0001713600860192059 0.14250087340597287</stand>
        <channel-parameters>0.02673500706367166 1.432638846506447 0.03338266944783729 0.016842396329226537 0.01768146579867094 0.00017835086265860855 0.5213224086237932</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.5381944906878386" sigma-channel="2.075068694351166" sigma-noise="0.14934059247053816" total="3.281865928308742">
        <stand>1.5223999852490315e-07 2.6896948851958766e-09 5.48514756605439e-06 6.472987423571426e-09 2.899380397521579e-20 1.465612341867191 2.0722962471360735 5.485147566054407e-07</stand>
        <channel-parameters>0.026503603744815533 0.0001214398322501433 2.8250868112539917e-06 0.028321868258227915 0.02889267916194012 2.0745049302555065 9.861024947217399e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.147448689543926" sigma-channel="5.001334433520116" sigma-noise="0.15527535281058666" total="7.9264482551568936">
        <stand>9.847113879097397e-08 3.3744556388816585e-05 4.274648027890032 8.120924433516956e-05 1.4166921694695928e-20 4.3972472132166125 0.0006393221736592493 0.4274648027890032</stand>
        <channel-parameters>0.02683034565389067 4.38357303360404 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0006441373426171742 2.407315081972021</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203357680618" sigma-channel="6.410293671542977" sigma-noise="0.15443319089880647" total="9.956016680953315">
        <stand>7.76430111294005e-08 3.9343654552532435e-09 0.0003782094640344215 9.468396676424773e-09 2.7386226725104817e-20 4.39668353171073 6.218981215846882 3.782094640344214e-05</stand>
        <channel-parameters>0.027117671578716585 0.0005053510233831961 3.970840088307445e-06 0.030334379294250216 0.030187712873277688 6.410093435765476 6.401038013608626e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147314627295918" sigma-channel="4.57495970376436" sigma-noise="0.15308884479350324" total="7.664409280070725">
        <stand>1.3723328361940906e-07 3.3749411274594186e-05 4.275499932872609 8.12209280450039e-05 1.0159293761375385e-20 4.396223172405202 0.0005146692034996011 0.42754999328726084</stand>
        <channel-parameters>0.026735007063671656 4.298919707147879 0.033382669447837285 0.01684239632922654 0.017681465798670942 0.0005356655599349132 1.5643272969096427</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.616336787630601" sigma-channel="6.225137354618947" sigma-noise="0.14934059247053816" total="9.837846500075454">
        <stand>1.5223999852490315e-07 2.689694885194059e-09 0.0004574503018710932 6.472987423586392e-09 4.2887864494032064e-20 4.397847095273492 6.218321861873695 4.5745030187109306e-05</stand>
        <channel-parameters>0.026503603744815533 0.00035515956686294473 2.8250868112539917e-06 0.028321868258227918 0.02889267916194012 6.22494943867238 0.000295898708558155</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252106702982" sigma-channel="5.0007615487185735" sigma-noise="0.15527535281058666" total="7.925934327616958">
        <stand>9.847113879097397e-08 3.3744556388816585e-05 4.274884942599889 8.120924433516956e-05 3.1435348367921044e-21 4.396739742397982 0.0006387932378044796 0.42748849425998875</stand>
        <channel-parameters>0.02683034565389067 4.3830719837868015 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.000643604422987692 2.407037262214314</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615330068621684" sigma-channel="6.409559738893653" sigma-noise="0.15443319089880647" total="9.954876077126787">
        <stand>7.76430111294005e-08 3.9343654552532435e-09 0.0006150938529302075 9.468396676424773e-09 1.6362839867200988e-20 4.396177946591575 6.218269142923259 6.150938529302075e-05</stand>
        <channel-parameters>0.027117671578716585 0.0005012961453184032 3.970840088307445e-06 0.030334379294250216 0.030187712873277688 6.409359480505751 6.40030194299006e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786415140402" sigma-channel="4.574426824061858" sigma-noise="0.15308884479350324" total="7.663667542140086">
        <stand>1.3723328361940906e-07 3.3749411274594186e-05 4.275263073298281 8.122092804500388e-05 1.0159293761375385e-20 4.395717219256762 0.0005143747307786095 0.4275263073298279</stand>
        <channel-parameters>0.026735007063671656 4.298418123333609 0.033382669447837285 0.01684239632922654 0.017681465798670942 0.0005353590739553694 1.5641472613905105</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.615460126124661" sigma-channel="6.224420052583504" sigma-noise="0.14934059247053816" total="9.836713909439357">
        <stand>1.5223999852490315e-07 2.689694885195301e-09 0.00022050320410153817 6.472987423571694e-09 3.186447763612825e-20 4.3973420604375315 6.2176053016409565 2.205032041015381e-05</stand>
        <channel-parameters>0.026503603744815533 0.00035973953180668737 2.8250868112539917e-06 0.028321868258227918 0.02889267916194012 6.224232114719448 0.00029586472848733844</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.294799087442758" sigma-channel="10.002012417518594" sigma-noise="0.15527535281058666" total="15.850124524304846">
        <stand>9.8471138790974e-08 3.374455638881658e-05 8.549414526126244 8.120924433516957e-05 6.287069673584209e-21 8.79424069102391 0.0012783798793911136 0.8549414526126242</stand>
        <channel-parameters>0.02683034565389067 8.766895542299462 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0012880082254196072 4.814491254065189</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.231970069436471" sigma-channel="12.819920046029083" sigma-noise="0.15443319089880647" total="19.909472916007545">
        <stand>7.764301112940048e-08 3.9343654552528175e-09 0.000874874112106411 9.468396676426955e-09 3.2725679734401976e-20 8.793114270861885 12.437606395231953 8.748741121064107e-05</stand>
        <channel-parameters>0.027117671578716585 0.0010086746077339957 3.970840088307443e-06 0.03033437929425021 0.030187712873277685 12.819819893901089 0.00012801707991907967</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294365137420233" sigma-channel="9.149255326942905" sigma-noise="0.15308884479350324" total="15.325916721821482">
        <stand>1.3723328361940906e-07 3.374941127459419e-05 8.550881422969825 8.12209280450039e-05 1.728186193056879e-21 8.792193368236184 0.0010291911706387063 0.8550881422969824</stand>
        <channel-parameters>0.026735007063671663 8.597588622388622 0.033382669447837285 0.016842396329226537 0.017681465798670942 0.0010711778768800542 3.128564576059719</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235243111935" sigma-channel="12.449634202989198" sigma-noise="0.14934059247053816" total="19.67324795000305">
        <stand>1.5223999852490315e-07 2.689694885193817e-09 0.0007964140618290841 6.4729874235794455e-09 3.0658794698545013e-20 8.795441673129003 12.436285443631022 7.96414061829084e-05</stand>
        <channel-parameters>0.026503603744815533 0.0007126091161977611 2.8250868112539913e-06 0.028321868258227925 0.02889267916194012 12.449540215368295 0.0005917804270809018</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.294602486353178" sigma-channel="10.001439511522955" sigma-noise="0.15527535281058666" total="15.849610501059157">
        <stand>9.8471138790974e-08 3.3744556388816585e-05 8.549651414853596 8.120924433516957e-05 6.287069673584209e-21 8.793733220205278 0.0012778509435363444 0.8549651414853595</stand>
        <channel-parameters>0.02683034565389067 8.766394492482222 0.03397952294823361 0.01774388104760462 0.01667139551020015 0.0012874753057901254 4.814213434307483</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.231096780375742" sigma-channel="12.81918609618502" sigma-noise="0.15443319089880647" total="19.90833219815881">
        <stand>7.764301112940048e-08 3.934365455254058e-09 0.0011117325218228476 9.468396676426955e-09 3.2725679734401976e-20 8.792608685742726 12.43689432230833 0.0001111732521822847</stand>
        <channel-parameters>0.027117671578716585 0.0010046197296692029 3.970840088307443e-06 0.03033437929425021 0.030187712873277685 12.819085938641363 0.00012800971921289405</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.293836943512384" sigma-channel="9.14872242407928" sigma-noise="0.15308884479350324" total="15.325174876030653">
        <stand>1.3723328361940906e-07 3.37494112745942e-05 8.550644589371954 8.122092804500388e-05 1.728186193056879e-21 8.791687415087743 0.0010288966979177146 0.8550644589371952</stand>
        <channel-parameters>0.026735007063671663 8.597087038574353 0.033382669447837285 0.016842396329226537 0.017681465798670942 0.0010708713909005102 3.1283845405405875</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.231358581607083" sigma-channel="12.448916884713363" sigma-noise="0.14934059247053816" total="19.67211525120155">
        <stand>1.5223999852490315e-07 2.689694885193817e-09 0.000559492950116179 6.4729874235794455e-09 3.0658794698545013e-20 8.794936638293047 12.435568883398282 5.5949295011617886e-05</stand>
        <channel-parameters>0.026503603744815533 0.0007171890811415034 2.8250868112539913e-06 0.028321868258227925 0.02889267916194012 12.448822891415364 0.0005917464470100853</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.491266297013457" sigma-channel="16.669698164652317" sigma-noise="0.15527535281058666" total="26.415808558341023">
        <stand>9.847113879097397e-08 3.374455638881658e-05 14.249103203915881 8.12092443351696e-05 1.6860301821428446e-21 14.656898661433644 0.002130456820366934 1.4249103203915878</stand>
        <channel-parameters>0.026830345653890666 14.611325553893353 0.03397952294823361 0.017743881047604625 0.01667139551020015 0.002146502735822852 8.024059483522747</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.386325685546154" sigma-channel="21.36618197309998" sigma-noise="0.15443319089880647" total="33.181366962961214">
        <stand>7.764301112940048e-08 3.934365455252798e-09 0.0015371071158309746 9.468396676429596e-09 5.7413473218249085e-22 14.655021923063419 20.72910663441205 0.00015371071158309745</stand>
        <channel-parameters>0.027117671578716585 0.0016797727202017285 3.970840088307445e-06 0.030334379294250216 0.03018771287327769 21.36612183808191 0.00021335934629640427</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.490432475402105" sigma-channel="15.248439855203461" sigma-noise="0.15308884479350324" total="25.54204724060252">
        <stand>1.3723328361940903e-07 3.374941127459419e-05 14.251390062961232 8.122092804500388e-05 1.407758459226514e-21 14.653486962677494 0.0017152204601575136 1.425139006296123</stand>
        <channel-parameters>0.02673500706367166 14.329147176042948 0.03338266944783729 0.016842396329226537 0.017681465798670942 0.001785194299473576 5.214214281593156</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.386766517520634" sigma-channel="20.749051014499106" sigma-noise="0.14934059247053816" total="32.78770096896019">
        <stand>1.5223999852490315e-07 2.6896948851966752e-09 0.0012483522652445508 6.472987423574087e-09 4.0189431252774365e-21 14.658901110269689 20.726903552640792 0.0001248352265244551</stand>
        <channel-parameters>0.026503603744815533 0.0011892085153108489 2.8250868112539917e-06 0.028321868258227918 0.02889267916194011 20.748994584296184 0.0009862893851112307</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.491069652664972" sigma-channel="16.66912525413497" sigma-noise="0.15527535281058666" total="26.415294484135476">
        <stand>9.847113879097397e-08 3.3744556388816585e-05 14.24934003105052 8.12092443351696e-05 1.920253604378426e-21 14.656391190615006 0.002129927884512164 1.424934003105052</stand>
        <channel-parameters>0.026830345653890666 14.610824504076117 0.03397952294823361 0.017743881047604625 0.01667139551020015 0.0021459698161933696 8.023781663765039</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.38545239648135" sigma-channel="21.36544801958755" sigma-noise="0.15443319089880647" total="33.1802262207805">
        <stand>7.764301112940048e-08 3.934365455252668e-09 0.00177390394071779 9.468396676430746e-09 8.037886250554873e-21 14.654516337944264 20.728394561488425 0.000177390394071779</stand>
        <channel-parameters>0.027117671578716585 0.0016757178421369359 3.970840088307445e-06 0.030334379294250216 0.03018771287327769 21.365387882822183 0.00021335198559021865</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.489904324751368" sigma-channel="15.247906947398409" sigma-noise="0.15308884479350324" total="25.541305403373293">
        <stand>1.3723328361940903e-07 3.374941127459419e-05 14.251153290941735 8.12209280450039e-05 3.491975467650465e-22 14.652981009529055 0.001714925987436522 1.4251153290941736</stand>
        <channel-parameters>0.02673500706367166 14.32864559222868 0.03338266944783729 0.016842396329226537 0.017681465798670942 0.0017848878134940319 5.214034246074024</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.385889856018526" sigma-channel="20.7483336927585" sigma-noise="0.14934059247053816" total="32.78656824708132">
        <stand>1.5223999852490315e-07 2.6896948851962227e-09 0.001011492754664221 6.472987423574661e-09 5.7413473218249085e-22 14.658396075433727 20.72618699240805 0.0001011492754664221</stand>
        <channel-parameters>0.026503603744815533 0.0011937884802545912 2.8250868112539917e-06 0.028321868258227918 0.02889267916194011 20.748277260343247 0.0009862554050404145</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.538801893634523" sigma-channel="2.0890336722989367" sigma-noise="0.15527535281058666" total="3.2914566948862434">
        <stand>3.189691947231128e-08 3.468448750356992e-09 2.8584740095719402e-05 8.347127127290283e-09 3.1003275537854506e-21 1.4659182280117482 2.0728238716977083 2.85847400957194e-06</stand>
        <channel-parameters>0.026830345653890666 0.0001480783626675429 3.4925998892840946e-06 0.03073766015061018 0.028866090735504 2.0884357143233396 8.248849083630143e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.0492781405549536" sigma-channel="1.4519713752920969" sigma-noise="0.15443319089880647" total="2.5162693382218007">
        <stand>2.700215920035007e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481143e-05 1.4175268795111327e-20 1.4657297056099605 0.00024112161632904974 0.14250854626352624</stand>
        <channel-parameters>0.027117671578716585 1.4395150891543742 0.0340641288126711 0.017516148931641835 0.01742207518170707 0.00024853139709017863 0.18306021915203796</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.538848267368309" sigma-channel="2.158277330107112" sigma-noise="0.15308884479350324" total="3.335767940485902">
        <stand>1.6477732133964902e-08 2.7925382292496605e-09 0.00023693817483667187 6.720488980845542e-09 1.940575394776819e-20 1.4655763751845472 2.0731223689205835 2.3693817483667177e-05</stand>
        <channel-parameters>0.02673500706367166 0.00012133346971061148 2.7621927940915883e-06 0.029181997819750956 0.030624105608560687 2.1576971130395193 4.315084195306382e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.0496153313038765" sigma-channel="1.941674563996882" sigma-noise="0.14934059247053816" total="2.8272470234041864">
        <stand>4.9636998358787184e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985088e-05 1.673414917031413e-22 1.4661173767031508 0.0001641328967226959 0.14251707590481402</stand>
        <channel-parameters>0.026503603744815533 1.4952316605979268 0.035446402159094864 0.0163567067997407 0.016680225719508442 0.00016430783192263946 1.2376904727742357</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.537923334228144" sigma-channel="2.0883112858148154" sigma-noise="0.15527535281058666" total="3.2903205485289244">
        <stand>3.189691947231128e-08 3.468448750356992e-09 0.00026550714825299837 8.347127127295181e-09 1.7798176697657218e-20 1.465410757193117 2.0721066796676775 2.6550714825299835e-05</stand>
        <channel-parameters>0.026830345653890666 0.00015228276427527336 3.4925998892840946e-06 0.03073766015061018 0.028866090735504 2.0877131206336412 8.245993501294622e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.049082976030317" sigma-channel="1.451468514685825" sigma-noise="0.15443319089880647" total="2.5158202444198436">
        <stand>2.700215920035007e-07 3.3751228627549864e-05 1.4253223547214746 8.122530166481143e-05 5.225803487604401e-22 1.4652241204908074 0.00024214659996642292 0.1425322354721474</stand>
        <channel-parameters>0.027117671578716585 1.4390159068880075 0.0340641288126711 0.017516148931641835 0.01742207518170707 0.0002495878789571685 0.1829970748203388</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.537970023122368" sigma-channel="2.157530397123412" sigma-noise="0.15308884479350324" total="3.3346162368673653">
        <stand>1.6477732133964902e-08 2.792538229250488e-09 7.090399794402121e-08 6.720488980850442e-09 1.940575394776819e-20 1.465070422036107 2.07240452053712 7.0903997943948e-09</stand>
        <channel-parameters>0.02673500706367166 0.00011579061289991867 2.7621927940915883e-06 0.029181997819750956 0.030624105608560687 2.1569499794366886 4.31359452170672e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.049087670640166" sigma-channel="1.9410071385539813" sigma-noise="0.14934059247053816" total="2.826406129070362">
        <stand>4.9636998358787184e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 1.673414917031413e-22 1.465612341867191 0.000166249235881024 0.14249338042510176</stand>
        <channel-parameters>0.026503603744815533 1.4947178698815884 0.035446402159094864 0.0163567067997407 0.016680225719508442 0.00016642642670565465 1.2372641243693816</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.615527114049681" sigma-channel="6.264783935604699" sigma-noise="0.15527535281058666" total="9.86244804396084">
        <stand>3.1896919472311284e-08 3.468448750354825e-09 0.00032268047759494644 8.347127127287794e-09 2.0324369519260175e-20 4.397247213216613 6.217754423063094 3.226804775949464e-05</stand>
        <channel-parameters>0.02683034565389067 0.000448439489610359 3.4925998892840937e-06 0.030737660150610184 0.028866090735503995 6.264584549280319 0.00024743691668554905</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147639210205976" sigma-channel="4.353109081076517" sigma-noise="0.15443319089880647" total="7.534379612221831">
        <stand>2.700215920035007e-07 3.375122862754986e-05 4.275493283840658 8.122530166481143e-05 1.56774104628132e-21 4.396683531710729 0.0007243898326245225 0.42754932838406573</stand>
        <channel-parameters>0.027117671578716585 4.318046085196755 0.0340641288126711 0.017516148931641835 0.017422075181707065 0.0007466506731375258 0.5491175131244148</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615666550420251" sigma-channel="6.4725376665856755" sigma-noise="0.15308884479350324" total="9.995776960644951">
        <stand>1.64777321339649e-08 2.7925382292489036e-09 0.0004739434054165646 6.720488980855763e-09 2.5147101269593102e-20 4.396223172405202 6.2186492583782895 4.7394340541656445e-05</stand>
        <channel-parameters>0.026735007063671656 0.00035845755232114164 2.762192794091588e-06 0.02918199781975096 0.030624105608560687 6.4723442055157285 0.00012943762912319482</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318320088035" sigma-channel="5.822635883967995" sigma-noise="0.14934059247053816" total="8.469191780504286">
        <stand>4.9636998358787184e-08 3.3747637844675936e-05 4.275275318497622 8.12166601298509e-05 5.020244751094239e-22 4.397847095273493 0.0004945150293264159 0.4275275318497621</stand>
        <channel-parameters>0.026503603744815533 4.485181191077442 0.03544640215909486 0.0163567067997407 0.016680225719508442 0.0004950420905509337 3.7126450699178535</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.614648554641992" sigma-channel="6.264061365216575" sigma-noise="0.15527535281058666" total="9.861310654933288">
        <stand>3.1896919472311284e-08 3.468448750357309e-09 0.0005595951874512065 8.347127127280446e-09 9.300982661356351e-21 4.396739742397982 6.217037231033063 5.595951874512066e-05</stand>
        <channel-parameters>0.02683034565389067 0.0004526438912180894 3.4925998892840937e-06 0.030737660150610184 0.028866090735503995 6.263861955590621 0.0002474083608621938</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.147444040272749" sigma-channel="4.352605954496776" sigma-noise="0.15443319089880647" total="7.533929680708264">
        <stand>2.700215920035007e-07 3.375122862754986e-05 4.275730168229553 8.122530166481143e-05 1.56774104628132e-21 4.396177946591575 0.0007254148162618956 0.42757301682295534</stand>
        <channel-parameters>0.027117671578716585 4.317546902930388 0.0340641288126711 0.017516148931641835 0.017422075181707065 0.0007477071550045156 0.5490543687927155</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614788306173813" sigma-channel="6.4717905550119585" sigma-noise="0.15308884479350324" total="9.994624061473429">
        <stand>1.64777321339649e-08 2.7925382292489036e-09 0.0002370838310872828 6.720488980855763e-09 2.5147101269593102e-20 4.395717219256761 6.217931409994825 2.3708383108728285e-05</stand>
        <channel-parameters>0.026735007063671656 0.0003529146955104488 2.762192794091588e-06 0.02918199781975096 0.030624105608560687 6.471597071912896 0.00012942273238719814</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147790664830844" sigma-channel="5.821968261301914" sigma-noise="0.14934059247053816" total="8.468349727470374">
        <stand>4.9636998358787184e-08 3.374763784467593e-05 4.2750383713998525 8.12166601298509e-05 1.05213623827944e-20 4.3973420604375315 0.000496631368484744 0.4275038371399852</stand>
        <channel-parameters>0.026503603744815533 4.484667400361103 0.03544640215909486 0.0163567067997407 0.016680225719508442 0.0004971606853339488 3.7122187215129987</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.230614946999788" sigma-channel="12.528907530498962" sigma-noise="0.15527535281058666" total="19.72230377026876">
        <stand>3.1896919472311284e-08 3.468448750357784e-09 0.0007638313013703519 8.34712712729876e-09 2.962535218061653e-20 8.794240691023912 12.435150250111175 7.638313013703518e-05</stand>
        <channel-parameters>0.02683034565389067 0.0008989811800245832 3.4925998892840937e-06 0.030737660150610184 0.028866090735504 12.528807801715791 0.0004948595554594206</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.29518083526278" sigma-channel="8.705534802010325" sigma-noise="0.15443319089880647" total="15.065910446145539">
        <stand>2.700215920035007e-07 3.375122862754985e-05 8.551105022865352 8.122530166481143e-05 1.4158868950466463e-20 8.793114270861881 0.0014492921570677315 0.8551105022865353</stand>
        <channel-parameters>0.027117671578716585 8.635842579260329 0.0340641288126711 0.01751614893164184 0.01742207518170706 0.0014938295872085464 1.0982034540829797</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.2308939773219" sigma-channel="12.944411595318625" sigma-noise="0.15308884479350324" total="19.98903096930514">
        <stand>1.64777321339649e-08 2.7925382292483895e-09 0.0008294440354395237 6.720488980852719e-09 2.824742882337855e-20 8.792193368236182 12.436939592564846 8.294440354395233e-05</stand>
        <channel-parameters>0.026735007063671663 0.0007141436762369368 2.762192794091588e-06 0.029181997819750966 0.030624105608560694 12.944314844230039 0.0002588678098783913</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296372801461622" sigma-channel="11.644615323505908" sigma-noise="0.14934059247053816" total="16.935765489564186">
        <stand>4.9636998358787204e-08 3.374763784467593e-05 8.550432150453332 8.121666012985088e-05 1.2027435808122673e-20 8.795441673129003 0.0009900882282319959 0.8550432150453329</stand>
        <channel-parameters>0.026503603744815533 8.970105486796712 0.035446402159094864 0.0163567067997407 0.016680225719508446 0.0009911434784933748 7.425076965633277</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.229736387590496" sigma-channel="12.528184942862634" sigma-noise="0.15527535281058666" total="19.721166264530567">
        <stand>3.1896919472311284e-08 3.4684487503590257e-09 0.0010007200287219542 8.347127127291413e-09 4.064873903852035e-20 8.793733220205278 12.43443305808114 0.00010007200287219539</stand>
        <channel-parameters>0.02683034565389067 0.0009031855816323139 3.4925998892840937e-06 0.030737660150610184 0.028866090735504 12.52808520802609 0.0004948309996360653</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294985647080214" sigma-channel="8.705031650473927" sigma-noise="0.15443319089880647" total="15.065460421378182">
        <stand>2.700215920035007e-07 3.3751228627549864e-05 8.551341881275068 8.122530166481143e-05 1.891129162324501e-20 8.792608685742726 0.0014503171407051047 0.855134188127507</stand>
        <channel-parameters>0.027117671578716585 8.63534339699396 0.0340641288126711 0.01751614893164184 0.01742207518170706 0.0014948860690755363 1.0981403097512805</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230015733076607" sigma-channel="12.943664466995529" sigma-noise="0.15308884479350324" total="19.987877957860455">
        <stand>1.64777321339649e-08 2.7925382292483895e-09 0.000592610437568171 6.720488980860068e-09 1.7224041965474725e-20 8.791687415087742 12.436221744181381 5.9261043756817086e-05</stand>
        <channel-parameters>0.026735007063671663 0.0007086008194262439 2.762192794091588e-06 0.029181997819750966 0.030624105608560694 12.943567710627208 0.00025885291314239466</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.295845164454906" sigma-channel="11.643947682341194" sigma-noise="0.14934059247053816" total="16.934923340538255">
        <stand>4.9636998358787204e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 1.0040489502188477e-21 8.794936638293047 0.000992204567390324 0.8550195229341615</stand>
        <channel-parameters>0.026503603744815533 8.969591696080379 0.035446402159094864 0.0163567067997407 0.016680225719508446 0.0009932620732763901 7.424650617228421</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.38406539136848" sigma-channel="20.881165354669875" sigma-noise="0.15527535281058666" total="32.86940755166614">
        <stand>3.189691947231128e-08 3.4684487503551326e-09 0.0013520458744239955 8.347127127294741e-09 3.4448083930949455e-21 14.656898661433644 20.725011352841943 0.00013520458744239954</stand>
        <channel-parameters>0.026830345653890666 0.001499703433910216 3.4925998892840937e-06 0.030737660150610184 0.028866090735504 20.881105471629752 0.000824756407157916</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.49190301436483" sigma-channel="14.508903418674295" sigma-noise="0.15443319089880647" total="25.1087677350563">
        <stand>2.700215920035007e-07 3.375122862754986e-05 14.251920688371241 8.122530166481144e-05 6.1312991833804975e-21 14.65502192306342 0.002415828589658677 1.4251920688371242</stand>
        <channel-parameters>0.027117671578716585 14.392904571345092 0.034064128812671096 0.01751614893164184 0.017422075181707065 0.002490068139303241 1.8303180420277334</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.384530546957365" sigma-channel="21.57366710431704" sigma-noise="0.15308884479350324" total="33.31397513974733">
        <stand>1.64777321339649e-08 2.79253822925119e-09 0.0013034314039195704 6.720488980845868e-09 2.2965389287299634e-21 14.65348696267749 20.72799337148026 0.00013034314039195703</stand>
        <channel-parameters>0.02673500706367166 0.0011883918414579973 2.762192794091588e-06 0.02918199781975096 0.030624105608560697 21.57360902918246 0.00043144138421865333</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.49377876777148" sigma-channel="19.40735494155484" sigma-noise="0.14934059247053816" total="28.225213845468268">
        <stand>4.963699835878719e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985086e-05 1.4581143924629788e-21 14.658901110269689 0.0016508524934394358 1.4250641246251081</stand>
        <channel-parameters>0.026503603744815533 14.950004547755748 0.035446402159094864 0.0163567067997407 0.016680225719508442 0.0016526119957499632 12.37498615992051</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.38318683195557" sigma-channel="20.88044276335377" sigma-noise="0.15527535281058666" total="32.86827002102249">
        <stand>3.189691947231128e-08 3.468448750356523e-09 0.001588873009063181 8.347127127297039e-09 1.1482694643649817e-21 14.65639119061501 20.724294160811912 0.0001588873009063181</stand>
        <channel-parameters>0.026830345653890666 0.001503907835517946 3.4925998892840937e-06 0.030737660150610184 0.028866090735504 20.88038287794005 0.0008247278513345608</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.491707782921697" sigma-channel="14.508400261813332" sigma-noise="0.15443319089880647" total="25.10831765825998">
        <stand>2.700215920035007e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 5.441104012172835e-21 14.654516337944264 0.00241685357329605 1.425215748519613</stand>
        <channel-parameters>0.027117671578716585 14.392405389078725 0.034064128812671096 0.01751614893164184 0.017422075181707065 0.0024911246211702306 1.830254897696034</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.383652302714953" sigma-channel="21.572919972420593" sigma-noise="0.15308884479350324" total="33.3128221043488">
        <stand>1.64777321339649e-08 2.792538229250511e-09 0.001066659384426587 6.72048898084625e-09 1.1482694643649817e-21 14.65298100952905 20.72727552309679 0.00010666593844265867</stand>
        <channel-parameters>0.02673500706367166 0.0011828489846473042 2.762192794091588e-06 0.02918199781975096 0.030624105608560697 21.572861895579624 0.00043142648748265667</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.49325117402852" sigma-channel="19.406687296443547" sigma-noise="0.14934059247053816" total="28.224371704545064">
        <stand>4.963699835878719e-08 3.3747637844675936e-05 14.250404386740504 8.121666012985086e-05 4.526146867563165e-21 14.658396075433728 0.0016529688325977636 1.42504043867405</stand>
        <channel-parameters>0.026503603744815533 14.949490757039406 0.035446402159094864 0.0163567067997407 0.016680225719508442 0.0016547305905329783 12.37455981151566</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.5388019074941566" sigma-channel="2.0890336726284073" sigma-noise="0.15527535281058666" total="3.291456705785715">
        <stand>3.1896919472311284e-08 3.4684487503567944e-09 0.00026550714825304944 8.347127127317995e-09 1.7798176697657218e-20 1.4659182280117482 2.0728238716977083 2.6550714825304937e-05</stand>
        <channel-parameters>0.026830345653890666 0.00015265566902553977 3.4925998892853118e-06 0.030737660150610198 0.028866090735504 2.0884357143233396 8.248849083653872e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.0494445317698458" sigma-channel="1.4519666496259536" sigma-noise="0.15443319089880647" total="2.51640212423979">
        <stand>2.700215920035007e-07 3.375122862754985e-05 1.4253223547214746 8.122530166481144e-05 4.894197227189184e-22 1.4657297056099612 0.00024112161632879587 0.1425322354721474</stand>
        <channel-parameters>0.027117671578716585 1.439510322596375 0.0340641288126711 0.017516148931641835 0.01742207518170707 0.00024853139708991696 0.18306021915203796</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.5388482562016135" sigma-channel="2.1582773298135534" sigma-noise="0.15308884479350324" total="3.3357679317970104">
        <stand>1.6477732133964922e-08 2.792538229258838e-09 7.090399824195896e-08 6.7204889808526816e-09 1.940575394776819e-20 1.465576375184547 2.0731223689205835 7.090399824194655e-09</stand>
        <channel-parameters>0.02673500706367166 0.00011599418022565401 2.7621927940985657e-06 0.029181997819750956 0.030624105608560676 2.1576971130395193 4.3150841953037324e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.0494489276163574" sigma-channel="1.9416769154020075" sigma-noise="0.14934059247053816" total="2.8271280061702804">
        <stand>4.9636998358787164e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 7.214736697793646e-21 1.4661173767031503 0.000164132896722442 0.14249338042510176</stand>
        <channel-parameters>0.026503603744815533 1.495234714079033 0.035446402159094864 0.016356706799740696 0.016680225719508442 0.0001643078319223853 1.2376904727742355</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.5379233203637126" sigma-channel="2.0883112854860477" sigma-noise="0.15527535281058666" total="3.290320537626207">
        <stand>3.1896919472311284e-08 3.4684487503576224e-09 2.858474009577051e-05 8.347127127308196e-09 3.1003275537854506e-21 1.4654107571931172 2.0721066796676775 2.8584740095770487e-06</stand>
        <channel-parameters>0.026830345653890666 0.00014770545791738116 3.4925998892853118e-06 0.030737660150610198 0.028866090735504 2.0877131206336412 8.245993501318337e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.0489165554537134" sigma-channel="1.4514732403501474" sigma-noise="0.15443319089880647" total="2.5156874267515934">
        <stand>2.700215920035007e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481144e-05 4.894197227189184e-22 1.4652241204908079 0.0002421465999661691 0.14250854626352624</stand>
        <channel-parameters>0.027117671578716585 1.439020673446006 0.0340641288126711 0.017516148931641835 0.01742207518170707 0.0002495878789569069 0.18299707482033886</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.5379700342929277" sigma-channel="2.1575303974165685" sigma-noise="0.15308884479350324" total="3.3346162455589323">
        <stand>1.6477732133964922e-08 2.79253822925801e-09 0.00023693817483696984 6.7204889808526816e-09 1.940575394776819e-20 1.465070422036107 2.07240452053712 2.3693817483696982e-05</stand>
        <channel-parameters>0.02673500706367166 0.00012112990238547517 2.7621927940985657e-06 0.029181997819750956 0.030624105608560676 2.1569499794366886 4.313594521704072e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.0492541036625016" sigma-channel="1.9410047871505334" sigma-noise="0.14934059247053816" total="2.8265251772588798">
        <stand>4.9636998358787164e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985086e-05 7.483112446078121e-21 1.465612341867191 0.0001662492358807702 0.14251707590481402</stand>
        <channel-parameters>0.026503603744815533 1.494714816400482 0.035446402159094864 0.016356706799740696 0.016680225719508442 0.00016642642670540057 1.2372641243693814</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.615527127910464" sigma-channel="6.264783935934019" sigma-noise="0.15527535281058666" total="9.862448054872967">
        <stand>3.1896919472311284e-08 3.468448750356717e-09 0.0005595951874513599 8.347127127319485e-09 9.300982661356351e-21 4.397247213216613 6.217754423063094 5.5959518745135996e-05</stand>
        <channel-parameters>0.02683034565389067 0.0004530167959684608 3.4925998892853105e-06 0.0307376601506102 0.028866090735503995 6.264584549280319 0.00024743691668626083</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805605800913" sigma-channel="4.353104352911764" sigma-noise="0.15443319089880647" total="7.534512650762999">
        <stand>2.700215920035007e-07 3.375122862754985e-05 4.275730168229553 8.122530166481144e-05 1.4682591681567552e-21 4.39668353171073 0.0007243898326237609 0.42757301682295534</stand>
        <channel-parameters>0.027117671578716585 4.318041318638756 0.0340641288126711 0.017516148931641835 0.017422075181707065 0.0007466506731367408 0.5491175131244148</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.61566653925263" sigma-channel="6.472537666292181" sigma-noise="0.15308884479350324" total="9.995776951946425">
        <stand>1.647773213396492e-08 2.792538229256568e-09 0.00023708383108817662 6.720488980855131e-09 2.5147101269593102e-20 4.396223172405201 6.2186492583782895 2.3708383108817657e-05</stand>
        <channel-parameters>0.026735007063671656 0.0003531182628367832 2.7621927940985657e-06 0.029181997819750963 0.030624105608560687 6.4723442055157285 0.00012943762912311538</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.148151912029839" sigma-channel="5.822638236067317" sigma-noise="0.14934059247053816" total="8.469072592324896">
        <stand>4.963699835878716e-08 3.3747637844675936e-05 4.2750383713998525 8.121666012985088e-05 1.1425950480330535e-20 4.397847095273491 0.0004945150293256543 0.4275038371399852</stand>
        <channel-parameters>0.026503603744815533 4.485184244558549 0.03544640215909486 0.016356706799740692 0.016680225719508442 0.0004950420905501712 3.712645069917852</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.614648540779611" sigma-channel="6.264061364887489" sigma-noise="0.15527535281058666" total="9.861310644020076">
        <stand>3.1896919472311284e-08 3.468448750356717e-09 0.0003226804775950997 8.347127127304788e-09 2.0324369519260175e-20 4.396739742397982 6.217037231033063 3.226804775950997e-05</stand>
        <channel-parameters>0.02683034565389067 0.00044806658486030217 3.4925998892853105e-06 0.0307376601506102 0.028866090735503995 6.263861955590621 0.00024740836086290543</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.1472776348908935" sigma-channel="4.352610682661494" sigma-noise="0.15443319089880647" total="7.533796631559676">
        <stand>2.700215920035007e-07 3.375122862754985e-05 4.275493283840658 8.122530166481144e-05 1.4682591681567552e-21 4.396177946591575 0.0007254148162611341 0.42754932838406573</stand>
        <channel-parameters>0.027117671578716585 4.317551669488386 0.0340641288126711 0.017516148931641835 0.017422075181707065 0.0007477071550037307 0.5490543687927156</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.614788317342723" sigma-channel="6.471790555305319" sigma-noise="0.15308884479350324" total="9.994624070172852">
        <stand>1.647773213396492e-08 2.7925382292590514e-09 0.00047394340541745823 6.720488980847781e-09 2.5147101269593102e-20 4.395717219256762 6.217931409994825 4.739434054174582e-05</stand>
        <channel-parameters>0.026735007063671656 0.00035825398499660435 2.7621927940985657e-06 0.029181997819750963 0.030624105608560687 6.471597071912896 0.00012942273238711877</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.147957082666993" sigma-channel="5.821965909202991" sigma-noise="0.14934059247053816" total="8.468468926009974">
        <stand>4.963699835878716e-08 3.374763784467594e-05 4.275275318497622 8.121666012985088e-05 4.0256362242671125e-22 4.3973420604375315 0.0004966313684839825 0.4275275318497621</stand>
        <channel-parameters>0.026503603744815533 4.484664346879997 0.03544640215909486 0.016356706799740692 0.016680225719508442 0.0004971606853331865 3.712218721512998</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.230614960859452" sigma-channel="12.528907530828231" sigma-noise="0.15527535281058666" total="19.722303781181104">
        <stand>3.1896919472311284e-08 3.4684487503566004e-09 0.0010007200287222605 8.347127127318051e-09 4.064873903852035e-20 8.794240691023912 12.435150250111175 0.00010007200287222604</stand>
        <channel-parameters>0.02683034565389067 0.0009035584863828423 3.492599889285311e-06 0.030737660150610205 0.028866090735504 12.528807801715791 0.0004948595554608438</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295347215055497" sigma-channel="8.705530073611062" sigma-noise="0.15443319089880647" total="15.066043495615256">
        <stand>2.700215920035007e-07 3.375122862754985e-05 8.551341881275068 8.122530166481144e-05 2.9365183363135104e-21 8.793114270861885 0.0014492921570662082 0.855134188127507</stand>
        <channel-parameters>0.027117671578716585 8.635837812702329 0.0340641288126711 0.01751614893164184 0.01742207518170706 0.0014938295872069767 1.09820345408298</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230893966155183" sigma-channel="12.944411595025159" sigma-noise="0.15308884479350324" total="19.989030960606478">
        <stand>1.647773213396492e-08 2.7925382292587504e-09 0.0005926104375699585 6.720488980858805e-09 1.7224041965474725e-20 8.792193368236182 12.436939592564846 5.926104375699583e-05</stand>
        <channel-parameters>0.026735007063671663 0.000708804386753477 2.7621927940985653e-06 0.029181997819750966 0.030624105608560683 12.944314844230039 0.0002588678098782325</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.296206409209256" sigma-channel="11.644617675670302" sigma-noise="0.14934059247053816" total="16.935646296583176">
        <stand>4.9636998358787164e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 2.285190096066107e-20 8.795441673129002 0.0009900882282304728 0.8550195229341615</stand>
        <channel-parameters>0.026503603744815533 8.97010854027782 0.035446402159094864 0.016356706799740692 0.016680225719508446 0.0009911434784918502 7.425076965633277</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736373730033" sigma-channel="12.528184942533482" sigma-noise="0.15527535281058666" total="19.721166253617678">
        <stand>3.1896919472311284e-08 3.4684487503566004e-09 0.0007638313013706587 8.347127127303354e-09 2.962535218061653e-20 8.793733220205278 12.43443305808114 7.638313013706584e-05</stand>
        <channel-parameters>0.02683034565389067 0.0008986082752746838 3.492599889285311e-06 0.030737660150610205 0.028866090735504 12.52808520802609 0.0004948309996374884</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.294819262394581" sigma-channel="8.7050363788732" sigma-noise="0.15443319089880647" total="15.06532736660262">
        <stand>2.700215920035007e-07 3.375122862754985e-05 8.551105022865352 8.122530166481144e-05 2.9365183363135104e-21 8.792608685742728 0.0014503171407035814 0.8551105022865353</stand>
        <channel-parameters>0.027117671578716585 8.635348163551958 0.0340641288126711 0.01751614893164184 0.01742207518170706 0.0014948860690739663 1.0981403097512812</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.23001574424397" sigma-channel="12.94366446728893" sigma-noise="0.15308884479350324" total="19.987877966559566">
        <stand>1.647773213396492e-08 2.792538229259992e-09 0.0008294440354413112 6.720488980844107e-09 2.824742882337855e-20 8.791687415087742 12.436221744181381 8.29444035441311e-05</stand>
        <channel-parameters>0.026735007063671663 0.0007139401089132981 2.7621927940985653e-06 0.029181997819750966 0.030624105608560683 12.943567710627208 0.0002588529131422359</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.296011561595709" sigma-channel="11.643945330176994" sigma-noise="0.14934059247053816" total="16.93504253870079">
        <stand>4.9636998358787164e-08 3.374763784467594e-05 8.550432150453332 8.121666012985088e-05 1.1828514102757247e-20 8.794936638293043 0.0009922045673888007 0.8550432150453329</stand>
        <channel-parameters>0.026503603744815533 8.969588642599271 0.035446402159094864 0.016356706799740692 0.016680225719508446 0.000993262073274865 7.424650617228421</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.3840654052247" sigma-channel="20.881165354999123" sigma-noise="0.15527535281058666" total="32.86940756257605">
        <stand>3.1896919472311284e-08 3.468448750357655e-09 0.0015888730090636916 8.34712712730718e-09 1.1482694643649817e-21 14.656898661433644 20.725011352841943 0.00015888730090636916</stand>
        <channel-parameters>0.026830345653890666 0.0015042807402686844 3.492599889285311e-06 0.0307376601506102 0.028866090735504 20.881105471629752 0.0008247564071602882</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.49206935187597" sigma-channel="14.508898690224994" sigma-noise="0.15443319089880647" total="25.10890075522539">
        <stand>2.700215920035007e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 2.759133691885546e-21 14.65502192306342 0.0024158285896561382 1.425215748519613</stand>
        <channel-parameters>0.027117671578716585 14.392899804787092 0.034064128812671096 0.01751614893164184 0.017422075181707065 0.002490068139300624 1.830318042027734</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.384530535793424" sigma-channel="21.573667104023585" sigma-noise="0.15308884479350324" total="33.31397513105061">
        <stand>1.647773213396492e-08 2.792538229257787e-09 0.0010666593844295665 6.720488980859647e-09 1.1482694643649817e-21 14.65348696267749 20.72799337148026 0.0001066659384429566</stand>
        <channel-parameters>0.02673500706367166 0.0011830525519757357 2.7621927940985657e-06 0.02918199781975096 0.030624105608560683 21.57360902918246 0.00043144138421838857</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.493612417804826" sigma-channel="19.407357293733096" sigma-noise="0.14934059247053816" total="28.225094679564474">
        <stand>4.9636998358787164e-08 3.374763784467594e-05 14.250404386740504 8.121666012985086e-05 1.2237858430181354e-21 14.658901110269687 0.0016508524934368974 1.42504043867405</stand>
        <channel-parameters>0.026503603744815533 14.950007601236855 0.035446402159094864 0.016356706799740692 0.016680225719508442 0.0016526119957474222 12.37498615992051</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.383186818098874" sigma-channel="20.880442763024593" sigma-noise="0.15527535281058666" total="32.86827001011226">
        <stand>3.1896919472311284e-08 3.4684487503577514e-09 0.001352045874424506 8.347127127306416e-09 3.4448083930949455e-21 14.656391190615011 20.724294160811912 0.0001352045874424506</stand>
        <channel-parameters>0.026830345653890666 0.0014993305291605254 3.492599889285311e-06 0.0307376601506102 0.028866090735504 20.88038287794005 0.0008247278513369327</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491541442475572" sigma-channel="14.508404990262639" sigma-noise="0.15443319089880647" total="25.108184634907854">
        <stand>2.700215920035007e-07 3.375122862754985e-05 14.251920688371241 8.122530166481144e-05 3.610173493263962e-21 14.654516337944266 0.0024168535732935117 1.4251920688371242</stand>
        <channel-parameters>0.027117671578716585 14.39241015563672 0.034064128812671096 0.01751614893164184 0.017422075181707065 0.0024911246211676147 1.8302548976960347</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.383652313879285" sigma-channel="21.572919972714008" sigma-noise="0.15308884479350324" total="33.31282211304579">
        <stand>1.647773213396492e-08 2.792538229257043e-09 0.00130343140392255 6.720488980859073e-09 2.2965389287299634e-21 14.652981009529055 20.72727552309679 0.00013034314039225495</stand>
        <channel-parameters>0.02673500706367166 0.0011881882741355564 2.7621927940985657e-06 0.02918199781975096 0.030624105608560683 21.572861895579624 0.000431426487482392</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.493417526927473" sigma-channel="19.406684944265404" sigma-noise="0.14934059247053816" total="28.224490873557226">
        <stand>4.9636998358787164e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985088e-05 3.213388363106348e-23 14.658396075433727 0.0016529688325952255 1.4250641246251081</stand>
        <channel-parameters>0.026503603744815533 14.949487703558301 0.035446402159094864 0.016356706799740692 0.016680225719508442 0.0016547305905304374 12.374559811515658</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.5197954082526635" sigma-channel="1.4037938415867388" sigma-noise="0.15527535281058666" total="2.888618438686306">
        <stand>7.176370793521032e-09 6.986305863356461e-06 0.2952110375306075 1.681315982703426e-05 1.0809950589179636e-21 2.502268535574879 0.00015081435282921247 0.029521103753060742</stand>
        <channel-parameters>0.026830345653890666 0.30255502594081163 0.007034952176344949 0.030291313318523888 0.028454494309310654 0.0001519502380214877 1.3698908726453154</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.932894910564277" sigma-channel="1.6843481648468954" sigma-noise="0.15443319089880647" total="2.5684549998315283">
        <stand>2.7163793772291307e-08 1.686975710299458e-05 0.7122714404781494 4.059855493925177e-05 2.3826591385573373e-20 1.0365979129533625 1.465995767130028 0.07122714404781492</stand>
        <channel-parameters>0.027117671578716585 0.7195097257538264 0.01702615289464789 0.003933840580951421 0.03877470662522077 1.5110465070701276 0.18310854013424224</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.781308149124313" sigma-channel="1.7372096099644445" sigma-noise="0.15308884479350324" total="2.492868256745573">
        <stand>9.015543223743514e-08 4.073520922832339e-05 1.7201492650181422 9.803286554282609e-05 1.5160429890066113e-21 0.42959989205347154 0.00012137810250695783 0.17201492650181416</stand>
        <channel-parameters>0.02673500706367166 1.7297802142216923 0.04029255543136763 0.004939366217378509 0.005180369922800571 0.00012632982273103356 0.1528664099261141</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329145940652985" sigma-channel="2.0605884757106714" sigma-noise="0.14934059247053816" total="2.8292200880705085">
        <stand>1.6928058483586815e-07 1.6878907579248395e-05 0.7126566666353508 4.062057636556175e-05 1.4295954831344022e-20 1.036585479597941 1.4658414135770483 0.07126566666353505</stand>
        <channel-parameters>0.026503603744815533 0.7478425806320408 0.017728545885608432 0.03637794655611274 0.003750830922821018 1.4674037284200192 1.237387761603182</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.51888762818828" sigma-channel="1.4033076892778213" sigma-noise="0.15527535281058666" total="2.8875903084434764">
        <stand>7.176370793521032e-09 6.986305863356461e-06 0.2948066196663864 1.6813159827034253e-05 2.8314703228825574e-20 2.501402568169922 0.0001504403386994922 0.02948066196663862</stand>
        <channel-parameters>0.026830345653890666 0.3024458990603371 0.007034952176344949 0.030291313318523888 0.028454494309310654 0.00015157340693765348 1.3694167904784704</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.9323840794657687" sigma-channel="1.683767454553191" sigma-noise="0.15443319089880647" total="2.567689755799264">
        <stand>2.7163793772291307e-08 1.6869757102994576e-05 0.7124389760981552 4.059855493925177e-05 2.3826591385573373e-20 1.0362411350600225 1.4654922555370344 0.07124389760981552</stand>
        <channel-parameters>0.027117671578716585 0.7192562300738741 0.01702615289464789 0.003933840580951421 0.03877470662522077 1.5105275223288879 0.18304564957837935</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.7812042998071438" sigma-channel="1.7366145759743437" sigma-noise="0.15308884479350324" total="2.492379412837904">
        <stand>9.015543223743514e-08 4.073520922832339e-05 1.7200798329672617 9.803286554282609e-05 3.211881539773594e-22 0.42945005949588533 0.00012116987884907002 0.1720079832967261</stand>
        <channel-parameters>0.02673500706367166 1.729187336173049 0.04029255543136763 0.004939366217378509 0.005180369922800571 0.00012611310441655943 0.15281309434645438</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.9324004550644454" sigma-channel="2.059876222350439" sigma-noise="0.14934059247053816" total="2.8283500813544">
        <stand>1.6928058483586815e-07 1.6878907579248395e-05 0.7128242000974424 4.062057636556176e-05 1.4295954831344022e-20 1.0362268695629289 1.4653347289773508 0.07128242000974423</stand>
        <channel-parameters>0.026503603744815533 0.747583025860966 0.017728545885608432 0.03637794655611274 0.003750830922821018 1.4668965037885942 1.2369600446025513</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.558478431698295" sigma-channel="4.208523161136521" sigma-noise="0.15527535281058666" total="8.652535688193451">
        <stand>7.176370793521032e-09 6.9863058633564595e-06 0.8852286881572424 1.681315982703426e-05 1.880378853905376e-20 7.50593963931968 0.00045206904435791717 0.08852286881572423</stand>
        <channel-parameters>0.02683034565389067 0.9075559509419603 0.007034952176344948 0.03029131331852389 0.028454494309310643 0.00045547388298062885 4.1091985357691</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.798173874711787" sigma-channel="5.050449148610119" sigma-noise="0.15443319089880647" total="7.690884636668148">
        <stand>2.716379377229131e-08 1.6869757102994576e-05 2.136981859776315 4.0598554939251764e-05 2.7386226725104817e-20 3.109436960966746 4.39748378979709 0.21369818597763143</stand>
        <channel-parameters>0.027117671578716585 2.158275681581527 0.017026152894647883 0.003933840580951419 0.03877470662522077 4.532620536469142 0.5492627298468639</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.343820585425731" sigma-channel="5.209199300075413" sigma-noise="0.15308884479350324" total="7.464289114947665">
        <stand>9.015543223743514e-08 4.073520922832338e-05 5.1603783618755195 9.803286554282609e-05 4.5481289670198335e-21 1.2886498436028284 0.0003639260838629856 0.516037836187552</stand>
        <channel-parameters>0.026735007063671656 5.188747764616433 0.04029255543136763 0.004939366217378512 0.005180369922800569 0.00037877274987862646 0.45854591419868274</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.798229617117832" sigma-channel="6.1795295134660355" sigma-noise="0.14934059247053816" total="8.475161019896886">
        <stand>1.692805848358682e-07 1.6878907579248395e-05 2.1381375360899697 4.062057636556175e-05 2.6352784207176333e-20 3.1093978287588113 4.3970175561314475 0.2138137536089969</stand>
        <channel-parameters>0.026503603744815533 2.2432681871250475 0.017728545885608436 0.03637794655611274 0.0037508309228210177 4.401703960628631 3.711735567808915</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.557570653186578" sigma-channel="4.208036734767267" sigma-noise="0.15527535281058666" total="8.651506098607815">
        <stand>7.176370793521032e-09 6.986305863356458e-06 0.8848242834337388 1.681315982703426e-05 3.2429851767538905e-21 7.505073671914722 0.00045169503022819685 0.08848242834337387</stand>
        <channel-parameters>0.02683034565389067 0.9074468240614857 0.007034952176344948 0.03029131331852389 0.028454494309310643 0.00045509705189679454 4.108724453602258</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.797663041584332" sigma-channel="5.049868206643118" sigma-noise="0.15443319089880647" total="7.69011802631592">
        <stand>2.716379377229131e-08 1.686975710299458e-05 2.137149389952599 4.0598554939251764e-05 3.289792015405673e-20 3.1090801830734067 4.396980278204097 0.2137149389952599</stand>
        <channel-parameters>0.027117671578716585 2.158022185901575 0.017026152894647883 0.003933840580951419 0.03877470662522077 4.532101551727904 0.549199839291001</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.343716738308736" sigma-channel="5.2086040565114375" sigma-noise="0.15308884479350324" total="7.4637993670240474">
        <stand>9.015543223743514e-08 4.073520922832338e-05 5.1603089320806905 9.803286554282609e-05 1.7922822525438777e-21 1.2885000110452425 0.00036371786020509785 0.5160308932080689</stand>
        <channel-parameters>0.026735007063671656 5.188154886567792 0.04029255543136763 0.004939366217378512 0.005180369922800569 0.00037855603156415244 0.45849259861902286</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.797715476086947" sigma-channel="6.1788170844682755" sigma-noise="0.14934059247053816" total="8.474289817886486">
        <stand>1.692805848358682e-07 1.6878907579248395e-05 2.1383050641084096 4.062057636556176e-05 3.737617106508016e-20 3.1090392187237987 4.396510871531749 0.21383050641084095</stand>
        <channel-parameters>0.026503603744815533 2.243008632353973 0.017728545885608436 0.03637794655611274 0.0037508309228210177 4.401196735997206 3.7113078508082844</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.116502969227062" sigma-channel="8.416358169505049" sigma-noise="0.15527535281058666" total="17.302250064405943">
        <stand>7.176370793521031e-09 6.9863058633564595e-06 1.7702551517771419 1.681315982703426e-05 2.6584190220203693e-20 15.011446294936878 0.0009039510816509741 0.17702551517771417</stand>
        <channel-parameters>0.02683034565389067 1.815057338443683 0.007034952176344948 0.030291313318523888 0.028454494309310647 0.0009107593504193404 8.218160030454781</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596092331236715" sigma-channel="10.100229988791106" sigma-noise="0.15443319089880647" total="15.378811813384456">
        <stand>2.716379377229131e-08 1.686975710299458e-05 4.2740474938273145 4.0598554939251764e-05 2.7213986305450064e-20 6.218695532986824 8.794715823797684 0.4274047493827313</stand>
        <channel-parameters>0.027117671578716585 4.316424615323077 0.017026152894647883 0.003933840580951419 0.03877470662522076 9.064981580567666 1.0984940144157964</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.687589241417836" sigma-channel="10.4177569343345" sigma-noise="0.15308884479350324" total="14.925738156973846">
        <stand>9.015543223743514e-08 4.073520922832338e-05 10.320722005046434 9.803286554282609e-05 1.927128923864156e-21 2.5772247709268643 0.0007277480558970274 1.032072200504643</stand>
        <channel-parameters>0.026735007063671663 10.377199090208546 0.04029255543136763 0.00493936621737851 0.005180369922800569 0.000757437140600016 0.9170651706075351</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.59620216206226" sigma-channel="12.358417079374814" sigma-noise="0.14934059247053816" total="16.947704266471018">
        <stand>1.6928058483586825e-07 1.6878907579248395e-05 4.276358845375582 4.0620576365561744e-05 1.9635407840641187e-20 6.218616352500116 8.793781769963047 0.42763588453755813</stand>
        <channel-parameters>0.026503603744815533 4.486406596864558 0.017728545885608436 0.03637794655611274 0.0037508309228210177 8.803154308941552 7.423257277117513</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.115595195960559" sigma-channel="8.415871717418867" sigma-noise="0.15527535281058666" total="17.30122034214313">
        <stand>7.176370793521031e-09 6.9863058633564595e-06 1.7698507914048214 1.681315982703426e-05 2.6584190220203693e-20 15.01058032753192 0.0009035770675212538 0.1769850791404821</stand>
        <channel-parameters>0.02683034565389067 1.8149482115632092 0.007034952176344948 0.030291313318523888 0.028454494309310647 0.0009103825193355065 8.217685948287935</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.595581491269147" sigma-channel="10.099649025090516" sigma-noise="0.15443319089880647" total="15.378045069550506">
        <stand>2.716379377229131e-08 1.6869757102994576e-05 4.2742150056305155 4.059855493925177e-05 2.7213986305450064e-20 6.218338755093483 8.79421231220469 0.4274215005630514</stand>
        <channel-parameters>0.027117671578716585 4.316171119643126 0.017026152894647883 0.003933840580951419 0.03877470662522076 9.064462595826427 1.0984311238599334</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687485401727367" sigma-channel="10.417161671111614" sigma-noise="0.15308884479350324" total="14.925248329210897">
        <stand>9.015543223743514e-08 4.073520922832338e-05 10.320652582865986 9.803286554282609e-05 6.340411219563713e-21 2.577074938369278 0.0007275398322391397 1.032065258286599</stand>
        <channel-parameters>0.026735007063671663 10.376606212159901 0.04029255543136763 0.00493936621737851 0.005180369922800569 0.000757220422285542 0.917011855027876</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595688014187713" sigma-channel="12.357704633904374" sigma-noise="0.14934059247053816" total="16.946832947596953">
        <stand>1.6928058483586825e-07 1.6878907579248395e-05 4.276526355021176 4.0620576365561744e-05 2.5147101269593102e-20 6.218257742465105 8.793275085363348 0.4276526355021175</stand>
        <channel-parameters>0.026503603744815533 4.486147042093484 0.017728545885608436 0.03637794655611274 0.0037508309228210177 8.802647084310127 7.422829560116885</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.19386901725785" sigma-channel="14.026943257503266" sigma-noise="0.15527535281058666" total="28.835920024218957">
        <stand>7.176370793521032e-09 6.986305863356461e-06 2.9502904136028785 1.6813159827034243e-05 3.3281171908142023e-21 25.01878850242648 0.001506460464708384 0.2950290413602878</stand>
        <channel-parameters>0.026830345653890666 3.025059188445983 0.007034952176344948 0.030291313318523888 0.028454494309310647 0.0015178066403376234 13.696775356702354</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.326650278386033" sigma-channel="16.83338864662135" sigma-noise="0.15443319089880647" total="25.63018208912474">
        <stand>2.716379377229131e-08 1.6869757102994576e-05 7.123468348757038 4.059855493925177e-05 5.7413473218249085e-22 10.364373629013592 14.657691869131815 0.7123468348757037</stand>
        <channel-parameters>0.027117671578716585 7.193956526978479 0.017026152894647883 0.003933840580951419 0.03877470662522076 15.108129639365703 1.8308023938410396</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.812614112895087" sigma-channel="17.36260747220025" sigma-noise="0.15308884479350324" total="24.875144139542456">
        <stand>9.015543223743514e-08 4.073520922832338e-05 17.201180191992115 9.803286554282609e-05 2.1561590619621986e-22 4.2953246740255775 0.0012128440186090835 1.7201180191992116</stand>
        <channel-parameters>0.02673500706367166 17.295134190998027 0.04029255543136763 0.004939366217378509 0.005180369922800571 0.0012623229948952024 1.5284241791526716</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.326832227117468" sigma-channel="20.597022720562087" sigma-noise="0.14934059247053816" total="28.245107390467762">
        <stand>1.692805848358682e-07 1.6878907579248395e-05 7.127320600618002 4.062057636556175e-05 5.7413473218249085e-22 10.364241050821859 14.656134055071846 0.7127320600618001</stand>
        <channel-parameters>0.026503603744815533 7.477257809850573 0.017728545885608432 0.03637794655611274 0.0037508309228210177 14.671754773358778 12.37195288952898</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.19296125642566" sigma-channel="14.026456799930278" sigma-noise="0.15527535281058666" total="28.83489028353091">
        <stand>7.176370793521032e-09 6.986305863356461e-06 2.9498861583670597 1.6813159827034247e-05 4.574435299017478e-22 25.017922535021523 0.0015060864505786638 0.29498861583670594</stand>
        <channel-parameters>0.026830345653890666 3.0249500615655074 0.007034952176344948 0.030291313318523888 0.028454494309310647 0.001517429809253789 13.696301274535507</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.326139422204143" sigma-channel="16.83280767828394" sigma-noise="0.15443319089880647" total="25.6294153056799">
        <stand>2.716379377229131e-08 1.6869757102994576e-05 7.123635817006011 4.059855493925177e-05 5.7413473218249085e-22 10.364016851120253 14.657188357538818 0.7123635817006009</stand>
        <channel-parameters>0.027117671578716585 7.193703031298528 0.017026152894647883 0.003933840580951419 0.03877470662522076 15.10761065462446 1.8307395032851763</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.81251029080959" sigma-channel="17.362012204783216" sigma-noise="0.15308884479350324" total="24.87465430621377">
        <stand>9.015543223743514e-08 4.0735209228323396e-05 17.201110787861918 9.803286554282609e-05 1.5298461915827028e-21 4.29517484146799 0.0012126357949511955 1.720111078786192</stand>
        <channel-parameters>0.02673500706367166 17.294541312949388 0.04029255543136763 0.004939366217378509 0.005180369922800571 0.0012621062765807282 1.5283708635730124</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.326318063020196" sigma-channel="20.59631027157733" sigma-noise="0.14934059247053816" total="28.244236036555527">
        <stand>1.692805848358682e-07 1.6878907579248395e-05 7.127488066709927 4.062057636556175e-05 5.7413473218249085e-22 10.363882440786847 14.65562737047215 0.7127488066709925</stand>
        <channel-parameters>0.026503603744815533 7.476998255079497 0.017728545885608432 0.03637794655611274 0.0037508309228210177 14.671247548727356 12.371525172528349</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.7812193238231262" sigma-channel="1.7803852785578584" sigma-noise="0.15527535281058666" total="2.523217084370053">
        <stand>1.320828491869977e-07 4.0735703437971604e-05 1.7201700973274487 9.803405490183299e-05 1.047844945597368e-21 0.42914709619072927 0.00015081435282903298 0.17201700973274486</stand>
        <channel-parameters>0.026830345653890666 1.764120553111143 0.041019350020014826 0.005197676091866513 0.004877580675099656 0.00015195023802130685 0.23494069454552347</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.932799098133411" sigma-channel="1.684450457843916" sigma-noise="0.15443319089880647" total="2.568449981823102">
        <stand>8.264000559039199e-08 1.6875321135980726e-05 0.7125052493537558 4.061194527424551e-05 1.647766681363749e-20 1.0362569154933685 1.465995767130028 0.07125052493537555</stand>
        <channel-parameters>0.027117671578716585 0.7197464915332028 0.017031768510554778 0.038965450023146816 0.003917166337193387 1.5110465070701276 0.18307836188179835</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.5198017574880973" sigma-channel="0.9399362005481132" sigma-noise="0.15308884479350324" total="2.693755213923703">
        <stand>1.0392173866612664e-07 6.993665918315166e-06 0.2955218261186799 1.6830872446947663e-05 7.060893539759737e-21 2.5022378785330575 0.00012137810250677832 0.029552182611867976</stand>
        <channel-parameters>0.02673500706367166 0.2969826436752754 0.006917668449981813 0.028758111529033514 0.03018573865791703 0.0001263298227308467 0.8903822392437556</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.9329797101830444" sigma-channel="2.0606243725425792" sigma-noise="0.14934059247053816" total="2.8292907198192405">
        <stand>4.6019285813709716e-08 1.6875103776263106e-05 0.7124971951242111 4.0611422178958264e-05 2.1644879403279904e-20 1.036817598566518 1.4658414135770483 0.07124971951242111</stand>
        <channel-parameters>0.026503603744815533 0.7476751566856026 0.017724550609525082 0.0036752236464172457 0.037109587801289215 1.4674037284200192 1.2375272656104515</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.781115948116604" sigma-channel="1.7797741629897885" sigma-noise="0.15527535281058666" total="2.522712929976727">
        <stand>1.320828491869977e-07 4.073570343797161e-05 1.7201007383460734 9.803405490183299e-05 7.893861973866027e-22 0.42899880089998965 0.00015044033869931277 0.17201007383460729</stand>
        <channel-parameters>0.026830345653890666 1.7635146152559233 0.041019350020014826 0.005197676091866513 0.004877580675099656 0.00015157340693747266 0.23485950884792275</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.9322875274633808" sigma-channel="1.6838701794917028" sigma-noise="0.15443319089880647" total="2.567684458928541">
        <stand>8.264000559039199e-08 1.6875321135980726e-05 0.7126727297348889 4.0611945274245504e-05 1.647766681363749e-20 1.035898688054267 1.4654922555370344 0.07126727297348888</stand>
        <channel-parameters>0.027117671578716585 0.7194940023206648 0.017031768510554778 0.038965450023146816 0.003917166337193387 1.5105275223288879 0.183015481735546</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.5188945452534046" sigma-channel="0.9396100967046807" sigma-noise="0.15308884479350324" total="2.6927927989982714">
        <stand>1.0392173866612664e-07 6.993665918315167e-06 0.29511741316089685 1.683087244694767e-05 7.636955604112029e-21 2.5013725201710217 0.00012116987884889059 0.02951174131608968</stand>
        <channel-parameters>0.02673500706367166 0.29687372598671696 0.006917668449981813 0.028758111529033514 0.03018573865791703 0.00012611310441637267 0.890074314991231</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324671507784374" sigma-channel="2.0599113115783316" sigma-noise="0.14934059247053816" total="2.828421205012709">
        <stand>4.6019285813709716e-08 1.6875103776263106e-05 0.71266476634988 4.0611422178958264e-05 1.4295954831344022e-20 1.0364619814870455 1.4653347289773508 0.07126647663498799</stand>
        <channel-parameters>0.026503603744815533 0.7474134431403819 0.017724550609525082 0.0036752236464172457 0.037109587801289215 1.4668965037885942 1.2370995005547434</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.343554583202422" sigma-channel="5.338706942475454" sigma-noise="0.15527535281058666" total="7.555096150049295">
        <stand>1.3208284918699773e-07 4.073570343797161e-05 5.160440931874132 9.803405490183302e-05 3.1435348367921044e-21 1.2872929932814483 0.0004520690443573787 0.5160440931874132</stand>
        <channel-parameters>0.02683034565389067 5.291755721478209 0.04101935002001483 0.005197676091866514 0.004877580675099658 0.0004554738829800863 0.7047408979389697</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.797885697800375" sigma-channel="5.050744790793079" sigma-noise="0.15443319089880647" total="7.690861532814952">
        <stand>8.264000559039198e-08 1.687532113598073e-05 2.1376832311633636 4.061194527424549e-05 3.289792015405673e-20 3.108412519041003 4.39748378979709 0.21376832311633634</stand>
        <channel-parameters>0.027117671578716585 2.1589869853870702 0.017031768510554778 0.038965450023146816 0.003917166337193387 4.532620536469142 0.5491722054991427</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558498047236834" sigma-channel="2.815932345501222" sigma-noise="0.15308884479350324" total="8.06745337135104">
        <stand>1.039217386661266e-07 6.993665918315165e-06 0.8861610588279774 1.6830872446947673e-05 8.640930965284395e-22 7.505848277237136 0.00036392608386244714 0.08861610588279777</stand>
        <channel-parameters>0.026735007063671656 0.8908390133372676 0.006917668449981812 0.02875811152903351 0.03018573865791703 0.00037877274987806604 2.670838793478742</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.7984265451555865" sigma-channel="6.179602075348002" sigma-noise="0.14934059247053816" total="8.475348654879618">
        <stand>4.6019285813709716e-08 1.6875103776263106e-05 2.137659159320741 4.061142217895825e-05 1.5329397349272507e-20 3.1100971786200815 4.3970175561314475 0.21376591593207409</stand>
        <channel-parameters>0.026503603744815533 2.242763756511587 0.017724550609525085 0.0036752236464172457 0.037109587801289215 4.401703960628631 3.712154031775646</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.343451209693896" sigma-channel="5.338095616515034" sigma-noise="0.15527535281058666" total="7.554591059523118">
        <stand>1.3208284918699773e-07 4.073570343797161e-05 5.160371575146433 9.8034054901833e-05 3.87688122316148e-22 1.2871446979907086 0.0004516950302276586 0.5160371575146433</stand>
        <channel-parameters>0.02683034565389067 5.291149783622991 0.04101935002001483 0.005197676091866514 0.004877580675099658 0.0004550970518962522 0.7046597122413694</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.797374125101293" sigma-channel="5.050164279612691" sigma-noise="0.15443319089880647" total="7.690094642325356">
        <stand>8.264000559039198e-08 1.6875321135980726e-05 2.13785070610257 4.0611945274245504e-05 1.6362839867200988e-20 3.1080542916019027 4.396980278204097 0.21378507061025698</stand>
        <channel-parameters>0.027117671578716585 2.1587344961745325 0.017031768510554778 0.038965450023146816 0.003917166337193387 4.532101551727904 0.5491093253528904</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.557590836556424" sigma-channel="2.8156058304787064" sigma-noise="0.15308884479350324" total="8.06648942476388">
        <stand>1.039217386661266e-07 6.993665918315167e-06 0.8857566590107525 1.6830872446947673e-05 2.291086681233609e-20 7.504982918875102 0.00036371786020455944 0.08857566590107528</stand>
        <channel-parameters>0.026735007063671656 0.8907300956487093 0.006917668449981812 0.02875811152903351 0.03018573865791703 0.000378556031563592 2.670530869226218</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797913983721031" sigma-channel="6.178888834588378" sigma-noise="0.14934059247053816" total="8.47447794294069">
        <stand>4.6019285813709716e-08 1.6875103776263103e-05 2.1378267251015313 4.0611422178958244e-05 3.737617106508016e-20 3.1097415615406097 4.396510871531749 0.21378267251015312</stand>
        <channel-parameters>0.026503603744815533 2.242502042966367 0.017724550609525085 0.0036752236464172457 0.037109587801289215 4.401196735997206 3.7117262667199373</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.687057473791974" sigma-channel="10.676763563935843" sigma-noise="0.15527535281058666" total="15.107302475409414">
        <stand>1.320828491869977e-07 4.0735703437971604e-05 10.320847181581229 9.8034054901833e-05 3.531222959108252e-21 2.574511838917527 0.0009039510816498972 1.0320847181581227</stand>
        <channel-parameters>0.02683034565389067 10.583208474028812 0.04101935002001484 0.005197676091866514 0.004877580675099658 0.0009107593504182555 1.4094412030291397</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515607619365" sigma-channel="10.100819299653105" sigma-noise="0.15443319089880647" total="15.37876400564233">
        <stand>8.264000559039202e-08 1.687532113598073e-05 4.275450208979844 4.061194527424549e-05 2.7213986305450064e-20 6.2166459243624566 8.794715823797684 0.42754502089798424</stand>
        <channel-parameters>0.027117671578716585 4.317847726167871 0.017031768510554778 0.03896545002314682 0.0039171663371933875 9.064981580567666 1.0983129709251591</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116542484217703" sigma-channel="5.631035301640882" sigma-noise="0.15308884479350324" total="16.13201324819332">
        <stand>1.039217386661266e-07 6.993665918315166e-06 1.7721198955720199 1.6830872446947673e-05 9.295200664846946e-21 15.011263875293256 0.0007277480558959504 0.17721198955720202</stand>
        <channel-parameters>0.026735007063671663 1.7816235678302559 0.006917668449981812 0.02875811152903351 0.030185738657917034 0.0007574371405988951 5.341523624831221</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.596596807952382" sigma-channel="12.358555360119055" sigma-noise="0.14934059247053816" total="16.948075133415543">
        <stand>4.6019285813709716e-08 1.6875103776263103e-05 4.275402110720371 4.061142217895825e-05 3.0658794698545013e-20 6.2200165487004275 8.793781769963047 0.427540211072037</stand>
        <channel-parameters>0.026503603744815533 4.485396656250565 0.017724550609525082 0.0036752236464172466 0.037109587801289215 8.803154308941552 7.424094181023437</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.686954107702624" sigma-channel="10.67615221823999" sigma-noise="0.15527535281058666" total="15.106797301955273">
        <stand>1.320828491869977e-07 4.073570343797161e-05 10.320777832459903 9.803405490183302e-05 1.98047046984366e-21 2.5743635436267875 0.0009035770675201771 1.0320777832459902</stand>
        <channel-parameters>0.02683034565389067 10.582602536173587 0.04101935002001484 0.005197676091866514 0.004877580675099658 0.0009103825193344217 1.4093600173315382</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.59500402807984" sigma-channel="10.100238766630703" sigma-noise="0.15443319089880647" total="15.3779969815509">
        <stand>8.264000559039202e-08 1.687532113598073e-05 4.2756176655520255 4.061194527424549e-05 2.7213986305450064e-20 6.216287696923356 8.79421231220469 0.4275617665552024</stand>
        <channel-parameters>0.027117671578716585 4.317595236955333 0.017031768510554778 0.03896545002314682 0.0039171663371933875 9.064462595826427 1.0982500907789068</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115635278787954" sigma-channel="5.630708747990538" sigma-noise="0.15308884479350324" total="16.131049162420787">
        <stand>1.039217386661266e-07 6.993665918315165e-06 1.77171554010544 1.683087244694767e-05 1.728186193056879e-21 15.01039851693122 0.0007275398322380629 0.17717155401054405</stand>
        <channel-parameters>0.026735007063671663 1.7815146501416972 0.006917668449981812 0.02875811152903351 0.030185738657917034 0.0007572204222844212 5.341215700578698</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.596084239674386" sigma-channel="12.357842102496642" sigma-noise="0.14934059247053816" total="16.947204304439794">
        <stand>4.6019285813709716e-08 1.6875103776263103e-05 4.275569658124174 4.0611422178958244e-05 2.5147101269593102e-20 6.219660931620955 8.793275085363348 0.4275569658124173</stand>
        <channel-parameters>0.026503603744815533 4.485134942705344 0.017724550609525082 0.0036752236464172466 0.037109587801289215 8.802647084310127 7.423666415967731</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.811727991398975" sigma-channel="17.79427960911235" sigma-noise="0.15527535281058666" total="25.177731257642094">
        <stand>1.3208284918699773e-07 4.073570343797162e-05 17.201388843912646 9.8034054901833e-05 1.681544754547669e-21 4.290803633098963 0.0015064604647065892 1.720138884391265</stand>
        <channel-parameters>0.026830345653890666 17.638478810762948 0.04101935002001483 0.005197676091866513 0.004877580675099657 0.001517806640335815 2.3490416098160307</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.325688825830365" sigma-channel="16.83437019663322" sigma-noise="0.15443319089880647" total="25.630101796921693">
        <stand>8.264000559039199e-08 1.6875321135980726e-05 7.1258061889270685 4.0611945274245504e-05 4.593077857459927e-21 10.360957131457727 14.657691869131815 0.7125806188927066</stand>
        <channel-parameters>0.027117671578716585 7.196328713875606 0.01703176851055478 0.038965450023146816 0.003917166337193387 15.108129639365703 1.830500658159848</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.193935064848265" sigma-channel="9.384713118226403" sigma-noise="0.15308884479350324" total="26.885509862332942">
        <stand>1.039217386661266e-07 6.993665918315169e-06 2.9533983215635606 1.6830872446947663e-05 1.2296729667368034e-21 25.018484672701415 0.0012128440186072885 0.29533983215635606</stand>
        <channel-parameters>0.02673500706367166 2.969336307154242 0.006917668449981813 0.02875811152903351 0.03018573865791703 0.0012623229948933341 8.902436733301196</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.32749049680548" sigma-channel="20.597250628898735" sigma-noise="0.14934059247053816" total="28.245724012429474">
        <stand>4.6019285813709716e-08 1.6875103776263103e-05 7.125726055450296 4.0611422178958264e-05 1.7224041965474727e-21 10.366575708807558 14.656134055071846 0.7125726055450295</stand>
        <channel-parameters>0.026503603744815533 7.475573855902533 0.017724550609525085 0.003675223646417246 0.037109587801289215 14.671754773358778 12.37334771335383</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.81162464289716" sigma-channel="17.793668259206022" sigma-noise="0.15527535281058666" total="25.177226077813412">
        <stand>1.3208284918699773e-07 4.0735703437971604e-05 17.201319512822575 9.8034054901833e-05 2.126583273756509e-21 4.290655337808223 0.0015060864505768686 1.720131951282257</stand>
        <channel-parameters>0.026830345653890666 17.63787287290772 0.04101935002001483 0.005197676091866513 0.004877580675099657 0.0015174298092519804 2.348960424118431</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.325177230075735" sigma-channel="16.833789658950863" sigma-noise="0.15443319089880647" total="25.629334733193716">
        <stand>8.264000559039199e-08 1.6875321135980726e-05 7.12597360195938 4.0611945274245504e-05 4.0189431252774365e-21 10.360598904018628 14.657188357538818 0.7125973601959378</stand>
        <channel-parameters>0.027117671578716585 7.196076224663067 0.01703176851055478 0.038965450023146816 0.003917166337193387 15.10761065462446 1.8304377780135959</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.19302787186576" sigma-channel="9.384386556333677" sigma-noise="0.15308884479350324" total="26.88454575747378">
        <stand>1.039217386661266e-07 6.993665918315167e-06 2.9529940712322067 1.6830872446947663e-05 4.136230048410664e-21 25.01761931433939 0.001212635794949401 0.2952994071232207</stand>
        <channel-parameters>0.02673500706367166 2.969227389465683 0.006917668449981813 0.02875811152903351 0.03018573865791703 0.0012621062765788601 8.90212880904867</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.326977912305285" sigma-channel="20.596537367678774" sigma-noise="0.14934059247053816" total="28.2448531483788">
        <stand>4.6019285813709716e-08 1.6875103776263103e-05 7.1258935592906125 4.0611422178958264e-05 1.7224041965474727e-21 10.366220091728085 14.65562737047215 0.7125893559290611</stand>
        <channel-parameters>0.026503603744815533 7.475312142357313 0.017724550609525085 0.003675223646417246 0.037109587801289215 14.671247548727356 12.372919948298122</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.9326919481659883" sigma-channel="1.833346000926011" sigma-noise="0.15527535281058666" total="2.6684388995829553">
        <stand>8.500776725457087e-08 1.687715135093915e-05 0.7125836905136176 4.06163498475945e-05 3.1003275537854506e-21 1.0364099053392455 1.4657078158828039 0.07125836905136176</stand>
        <channel-parameters>0.026830345653890666 0.7308890891217376 0.016994668562900623 0.003990313225108778 0.03707744599762617 1.4767470556702047 0.802357455424179</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.7814262630745061" sigma-channel="1.7390581027767111" sigma-noise="0.15443319089880647" total="2.4943240018201567">
        <stand>2.1867220468151288e-07 4.0738261755405676e-05 1.7202781609670859 9.804021171785977e-05 3.1518819372075017e-21 0.42956835290666306 0.00017049872999693198 0.17202781609670859</stand>
        <channel-parameters>0.027117671578716585 1.737517304572188 0.041115937181253115 0.005130017031260264 0.005109502640686781 0.00017573823622023184 0.05365032868011879</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.932736594165594" sigma-channel="1.765070293647181" sigma-noise="0.15308884479350324" total="2.6219039033387124">
        <stand>1.853466934484779e-08 1.6868797032285483e-05 0.7122297430032055 4.059624444460795e-05 1.2056829375832309e-20 1.0364403713422998 1.4659188852932648 0.07122297430032053</stand>
        <channel-parameters>0.02673500706367166 0.716314877277892 0.016685490325437254 0.03748352742012295 0.003971458453227439 1.525722260376881 0.5216548368378937</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.5200672782427938" sigma-channel="2.1357411108559075" sigma-noise="0.14934059247053816" total="3.306725236851335">
        <stand>9.672930764832318e-08 6.986177891242365e-06 0.29520565606103255 1.6812851850880647e-05 7.181583080232742e-21 2.502542952659279 0.00011605948428840951 0.02952056560610325</stand>
        <channel-parameters>0.026503603744815533 0.3095306575633927 0.007337843087794702 0.027917299750824503 0.02847407915722078 0.00011618318215455783 2.112636839915463</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.9321775411589888" sigma-channel="1.8327138015913818" sigma-noise="0.15527535281058666" total="2.667631976921326">
        <stand>8.500776725457087e-08 1.687715135093915e-05 0.7127511956063622 4.061634984759452e-05 1.7798176697657218e-20 1.0360514432962669 1.4652006845349557 0.07127511956063623</stand>
        <channel-parameters>0.026830345653890666 0.7306404199508872 0.016994668562900623 0.003990313225108778 0.03707744599762617 1.4762361047721761 0.8020798416839727</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.781323344732721" sigma-channel="1.7384554771190273" sigma-noise="0.15443319089880647" total="2.4938303701066156">
        <stand>2.1867220468151288e-07 4.0738261755405676e-05 1.7202087337054177 9.804021171785976e-05 5.225803487604401e-22 0.42942234397988976 0.0001712235028775239 0.17202087337054175</stand>
        <channel-parameters>0.027117671578716585 1.7369147074258309 0.041115937181253115 0.005130017031260264 0.005109502640686781 0.00017648528171258104 0.0536320931141991</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.932222020103246" sigma-channel="1.7644621017270592" sigma-noise="0.15308884479350324" total="2.6211151515725417">
        <stand>1.853466934484779e-08 1.6868797032285483e-05 0.7123972530604107 4.059624444460795e-05 4.7079048038964255e-21 1.0360824002164173 1.4654112898334535 0.07123972530604104</stand>
        <channel-parameters>0.02673500706367166 0.7160730410416858 0.016685490325437254 0.03748352742012295 0.003971458453227439 1.5251939571398667 0.5214742063882185</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.519161651709759" sigma-channel="2.1350045918328355" sigma-noise="0.14934059247053816" total="3.305559354655697">
        <stand>9.672930764832318e-08 6.986177891242365e-06 0.2948011936623845 1.681285185088064e-05 7.516266063639025e-21 2.5016791545023382 0.00011755596205855395 0.02948011936623844</stand>
        <channel-parameters>0.026503603744815533 0.3094258276847104 0.007337843087794702 0.027917299750824503 0.02847407915722078 0.00011768125489221432 2.1119076250390725</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.79756141140015" sigma-channel="5.497660359086887" sigma-noise="0.15527535281058666" total="7.991251352449247">
        <stand>8.500776725457087e-08 1.6877151350939148e-05 2.137918579354962 4.061634984759451e-05 3.685944980611592e-20 3.108871253974758 4.396616316300563 0.21379185793549618</stand>
        <channel-parameters>0.02683034565389067 2.192418598194362 0.016994668562900626 0.003990313225108779 0.03707744599762618 4.429730216112585 2.4067947525323308</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175858426919" sigma-channel="5.214670998242328" sigma-noise="0.15443319089880647" total="7.4683906456581335">
        <stand>2.186722046815129e-07 4.073826175540568e-05 5.160765054511643 9.804021171785976e-05 1.1881056681946362e-21 1.288559049793216 0.000512220962871388 0.5160765054511641</stand>
        <channel-parameters>0.027117671578716585 5.211949316570206 0.041115937181253115 0.005130017031260264 0.005109502640686781 0.0005279617541530448 0.16093275047443667</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.797695182353865" sigma-channel="5.292778665876106" sigma-noise="0.15308884479350324" total="7.851764873443593">
        <stand>1.8534669344847786e-08 1.6868797032285483e-05 2.136856741788267 4.059624444460796e-05 3.0658794698545013e-20 3.108963142901017 4.397249060419982 0.2136856741788267</stand>
        <channel-parameters>0.026735007063671656 2.1487027955974694 0.016685490325437258 0.03748352742012295 0.003971458453227439 4.576638477893628 1.5647838800640064</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.559296195176046" sigma-channel="6.405021609757088" sigma-noise="0.14934059247053816" total="9.909064708660338">
        <stand>9.672930764832318e-08 6.986177891242362e-06 0.8852124992133672 1.681285185088066e-05 1.05213623827944e-20 7.506765059820894 0.000349674930635373 0.0885212499213367</stand>
        <channel-parameters>0.026503603744815533 0.9284871428114956 0.007337843087794703 0.027917299750824503 0.028474079157220788 0.00035004761920133 6.337181304869998</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.797047002363436" sigma-channel="5.497027959013105" sigma-noise="0.15527535281058666" total="7.990443089402059">
        <stand>8.500776725457087e-08 1.6877151350939148e-05 2.1380860790049767 4.061634984759451e-05 1.4812676090308266e-20 3.1085127919317794 4.396109184952715 0.21380860790049766</stand>
        <channel-parameters>0.02683034565389067 2.1921699290235126 0.016994668562900626 0.003990313225108779 0.03707744599762618 4.429219265214557 2.406517138792125</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.3440729422851785" sigma-channel="5.2140681529094985" sigma-noise="0.15443319089880647" total="7.467896084313226">
        <stand>2.186722046815129e-07 4.073826175540569e-05 5.160695629505868 9.804021171785976e-05 1.1881056681946362e-21 1.288413040866443 0.0005129457357519799 0.5160695629505868</stand>
        <channel-parameters>0.027117671578716585 5.211346719423849 0.041115937181253115 0.005130017031260264 0.005109502640686781 0.0005287087996453941 0.16091451490851705</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.797180606262796" sigma-channel="5.2921702643338335" sigma-noise="0.15308884479350324" total="7.850974798248235">
        <stand>1.8534669344847786e-08 1.6868797032285483e-05 2.1370242464025813 4.059624444460794e-05 2.5147101269593102e-20 3.1086051717751344 4.396741464960171 0.2137024246402581</stand>
        <channel-parameters>0.026735007063671656 2.1484609593612642 0.016685490325437258 0.03748352742012295 0.003971458453227439 4.576110174656615 1.564603249614331</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.558390570195654" sigma-channel="6.404284922229575" sigma-noise="0.14934059247053816" total="9.907897657388228">
        <stand>9.672930764832318e-08 6.986177891242362e-06 0.8848080499568838 1.6812851850880658e-05 5.020244751094239e-22 7.505901261663955 0.0003511714084055174 0.08848080499568836</stand>
        <channel-parameters>0.026503603744815533 0.9283823129328136 0.007337843087794703 0.027917299750824503 0.028474079157220788 0.0003515456919389865 6.336452089993607</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865616620927" sigma-channel="10.994677181090358" sigma-noise="0.15527535281058666" total="15.979610302478521">
        <stand>8.500776725457087e-08 1.6877151350939148e-05 4.275920917719799 4.061634984759451e-05 2.4113658751664618e-20 6.2175632769280265 8.792979066927204 0.4275920917719799</stand>
        <channel-parameters>0.02683034565389067 4.384712861803299 0.016994668562900633 0.00399031322510878 0.03707744599762619 8.859204956776157 4.813450698194558</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.688300252940898" sigma-channel="10.4286841141555" sigma-noise="0.15443319089880647" total="14.933889790014755">
        <stand>2.186722046815129e-07 4.073826175540568e-05 10.321495392713464 9.804021171785976e-05 3.7963537808668415e-22 2.5770450951230455 0.001024804312183072 1.0321495392713465</stand>
        <channel-parameters>0.027117671578716585 10.423597334567232 0.041115937181253115 0.005130017031260264 0.005109502640686781 0.0010562970310522644 0.32185638316591353</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.595133075001518" sigma-channel="10.584911052361095" sigma-noise="0.15308884479350324" total="15.700665247300524">
        <stand>1.8534669344847786e-08 1.6868797032285483e-05 4.273797245068831 4.059624444460795e-05 3.9270815681282374e-20 6.217747300239093 8.794244323110059 0.42737972450688305</stand>
        <channel-parameters>0.026735007063671663 4.297284673076837 0.01668549032543726 0.03748352742012295 0.003971458453227438 9.153012804168748 3.1294774449031744</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139572943772" sigma-channel="12.809400107777018" sigma-noise="0.14934059247053816" total="19.815680101391568">
        <stand>9.672930764832318e-08 6.986177891242363e-06 1.7702227516204596 1.681285185088066e-05 1.0019337907684977e-20 15.013098220563315 0.0007000981001558183 0.17702227516204583</stand>
        <channel-parameters>0.026503603744815533 1.85692187068365 0.007337843087794702 0.027917299750824506 0.028474079157220777 0.0007008442747714883 12.6739980023018</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.594351200741619" sigma-channel="10.994044762187473" sigma-noise="0.15527535281058666" total="15.978801908600998">
        <stand>8.500776725457087e-08 1.6877151350939148e-05 4.27608839900008 4.061634984759451e-05 2.4113658751664618e-20 6.217204814885048 8.792471935579353 0.4276088399000078</stand>
        <channel-parameters>0.02683034565389067 4.384464192632449 0.016994668562900633 0.00399031322510878 0.03707744599762619 8.858694005878128 4.813173084454353</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.688197344225241" sigma-channel="10.428081248215808" sigma-noise="0.15443319089880647" total="14.93339514641412">
        <stand>2.186722046815129e-07 4.0738261755405676e-05 10.321425975321553 9.804021171785976e-05 3.7963537808668415e-22 2.576899086196273 0.0010255290850636639 1.0321425975321552</stand>
        <channel-parameters>0.027117671578716585 10.422994737420876 0.041115937181253115 0.005130017031260264 0.005109502640686781 0.0010570440765446136 0.32183814759999385</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.59461849207121" sigma-channel="10.584302631155632" sigma-noise="0.15308884479350324" total="15.699875042781962">
        <stand>1.8534669344847786e-08 1.6868797032285486e-05 4.273964731312866 4.059624444460796e-05 1.7224041965474725e-20 6.217389329113209 8.793736727650248 0.42739647313128654</stand>
        <channel-parameters>0.026735007063671663 4.297042836840631 0.01668549032543726 0.03748352742012295 0.003971458453227438 9.152484500931735 3.1292968144535003</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117233953208514" sigma-channel="12.808663404446287" sigma-noise="0.14934059247053816" total="19.814512944228564">
        <stand>9.672930764832318e-08 6.986177891242365e-06 1.7698183467200428 1.6812851850880658e-05 1.0040489502188477e-21 15.012234422406383 0.0007015945779259627 0.1769818346720042</stand>
        <channel-parameters>0.026503603744815533 1.8568170408049678 0.007337843087794702 0.027917299750824506 0.028474079157220777 0.0007023423475091447 12.673268787425412</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.32460456204483" sigma-channel="18.324134772236686" sigma-noise="0.15527535281058666" total="26.631529566768933">
        <stand>8.500776725457087e-08 1.6877151350939148e-05 7.1265907117329075 4.061634984759451e-05 5.7413473218249085e-22 10.362485974199053 14.654796067762724 0.7126590711732905</stand>
        <channel-parameters>0.026830345653890666 7.307771879948548 0.016994668562900626 0.003990313225108779 0.03707744599762618 14.76517127766092 8.022325292410862</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.81379944243734" sigma-channel="17.38081248963928" sigma-noise="0.15443319089880647" total="24.888711155578804">
        <stand>2.1867220468151293e-07 4.073826175540568e-05 17.20246917303397 9.804021171785976e-05 1.1241602910409124e-22 4.295026488896149 0.0017082487779319841 1.7202469173033967</stand>
        <channel-parameters>0.027117671578716585 17.372461358563275 0.041115937181253115 0.005130017031260264 0.005109502640686781 0.0017607440669178904 0.5364212267545491</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.32505027032555" sigma-channel="17.641193981796924" sigma-noise="0.15308884479350324" total="26.166633892199393">
        <stand>1.8534669344847786e-08 1.6868797032285483e-05 7.123051258969857 4.059624444460796e-05 1.1482694643649817e-21 10.362792843356528 14.656904673363494 0.7123051258969856</stand>
        <channel-parameters>0.02673500706367166 7.1620605097159915 0.016685490325437258 0.03748352742012295 0.003971458453227438 15.254845239202243 5.215735531355398</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.196597407961285" sigma-channel="21.34865691417714" sigma-noise="0.14934059247053816" total="33.02508100808663">
        <stand>9.672930764832318e-08 6.986177891242366e-06 2.9502363984932543 1.681285185088064e-05 9.916299225647049e-22 25.021542434886552 0.0011673289928497454 0.29502363984932545</stand>
        <channel-parameters>0.026503603744815533 3.0948348411798574 0.007337843087794705 0.027917299750824506 0.028474079157220788 0.0011685731488650327 21.12308693221087</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.324090129945326" sigma-channel="18.32350234931671" sigma-noise="0.15527535281058666" total="26.630721134262508">
        <stand>8.500776725457087e-08 1.6877151350939148e-05 7.126758149466892 4.061634984759452e-05 2.2965389287299634e-21 10.362127512156073 14.654288936414872 0.7126758149466892</stand>
        <channel-parameters>0.026830345653890666 7.307523210777701 0.016994668562900626 0.003990313225108779 0.03707744599762618 14.764660326762888 8.022047678670658</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.81369655132559" sigma-channel="17.380209619303184" sigma-noise="0.15443319089880647" total="24.88821650589048">
        <stand>2.1867220468151293e-07 4.0738261755405676e-05 17.202399773691063 9.804021171785976e-05 7.089778992624607e-22 4.294880479969375 0.0017089735508125756 1.7202399773691062</stand>
        <channel-parameters>0.027117671578716585 17.371858761416917 0.041115937181253115 0.005130017031260264 0.005109502640686781 0.0017614911124102398 0.5364029911886293</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.324535671183003" sigma-channel="17.640585556396406" sigma-noise="0.15308884479350324" total="26.165843649188268">
        <stand>1.8534669344847786e-08 1.686879703228548e-05 7.123218701666308 4.059624444460796e-05 8.037886250554873e-21 10.362434872230645 14.656397077903684 0.7123218701666306</stand>
        <channel-parameters>0.02673500706367166 7.161818673479787 0.016685490325437258 0.03748352742012295 0.003971458453227438 15.254316935965235 5.215554900905724</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.19569180066013" sigma-channel="21.34792020747493" sigma-noise="0.14934059247053816" total="33.02391383696257">
        <stand>9.672930764832318e-08 6.986177891242366e-06 2.9498320987409166 1.681285185088064e-05 1.1613753231196358e-21 25.020678636729613 0.0011688254706198897 0.29498320987409177</stand>
        <channel-parameters>0.026503603744815533 3.0947300113011766 0.007337843087794705 0.027917299750824506 0.028474079157220788 0.0011700712216026893 21.122357717334488</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.3071716142823737" sigma-channel="1.8902864187789403" sigma-noise="0.15527535281058666" total="2.986692826180975">
        <stand>4.7075081932426824e-08 2.3858552087032457e-05 1.0075866072550383 5.741770505423848e-05 1.09946801212947e-20 1.4659182280117486 1.4658586302356331 0.10075866072550387</stand>
        <channel-parameters>0.026830345653890666 1.0332337526425845 0.0240246814571142 0.009187989316975296 0.03219986532252653 1.4768990059082263 0.5674167608786557</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.3072249234494815" sigma-channel="1.8272789338799744" sigma-noise="0.15443319089880647" total="2.9472164426860794">
        <stand>1.3603219909112094e-07 2.3862940619424966e-05 1.0075358404384083 5.742826644361427e-05 7.836939094291e-21 1.4657297056099607 1.4661662658600252 0.10075358404384084</stand>
        <channel-parameters>0.027117671578716585 1.0177731963179846 0.024084168670698344 0.03383543299188658 0.00902666897788017 1.511222245306348 0.1294280332016796</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.3070381910178384" sigma-channel="1.8690786473263006" sigma-noise="0.15308884479350324" total="2.9730987873103345">
        <stand>8.538706932127882e-08 2.386246295060065e-05 1.0075148553315747 5.7427116891555616e-05 1.8027830590530213e-20 1.465576375184547 1.4660402633957714 0.10075148553315745</stand>
        <channel-parameters>0.02673500706367166 1.0132948513084248 0.023603158775419086 0.008725415891089449 0.03415719711114449 1.5258485901996115 0.36872740240586194</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.3074121612110683" sigma-channel="2.009854618535587" sigma-noise="0.14934059247053816" total="3.0636528984062497">
        <stand>1.4274859346203292e-07 2.3861281667505472e-05 1.0077027117114403 5.742427402983892e-05 1.3061565157151667e-20 1.4661173767031506 1.4659574730613367 0.10077027117114402</stand>
        <channel-parameters>0.026503603744815533 1.0572042875084422 0.025062393697319787 0.031592523397241765 0.00863550864406844 1.4675199116021735 0.8751095743050115</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.306422236228341" sigma-channel="1.8896301651524026" sigma-noise="0.15527535281058666" total="2.985698599660202">
        <stand>4.7075081932426824e-08 2.3858552087032457e-05 1.0073496848468815 5.741770505423849e-05 1.8343604693230583e-20 1.4654107571931172 1.4653511248736553 0.10073496848468814</stand>
        <channel-parameters>0.026830345653890666 1.0328719066518566 0.0240246814571142 0.009187989316975296 0.03219986532252653 1.4763876781791139 0.5672203328360501</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.3066887740116226" sigma-channel="1.8266495104481428" sigma-noise="0.15443319089880647" total="2.9464064798705">
        <stand>1.3603219909112094e-07 2.3862940619424966e-05 1.0077727325246197 5.742826644361427e-05 4.880145223551172e-22 1.4652241204908074 1.465663479039912 0.10077727325246198</stand>
        <channel-parameters>0.027117671578716585 1.0174183218261668 0.024084168670698344 0.03383543299188658 0.00902666897788017 1.5107040076106006 0.12938338862134693</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.3064986246722454" sigma-channel="1.8684348087938354" sigma-noise="0.15308884479350324" total="2.972275346384925">
        <stand>8.538706932127882e-08 2.3862462950600655e-05 1.0077517226024135 5.742711689155561e-05 3.329981446658447e-21 1.465070422036107 1.4655324597123025 0.10077517226024131</stand>
        <channel-parameters>0.02673500706367166 1.0129494366731455 0.023603158775419086 0.008725415891089449 0.03415719711114449 1.5253200702442837 0.36860010860301234</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.306665789359825" sigma-channel="2.0091629026326445" sigma-noise="0.14934059247053816" total="3.062636975822905">
        <stand>1.4274859346203292e-07 2.3861281667505472e-05 1.0074657569143175 5.7424274029838905e-05 1.3061565157151667e-20 1.465612341867191 1.4654522849394092 0.10074657569143172</stand>
        <channel-parameters>0.026503603744815533 1.056840797565646 0.025062393697319787 0.031592523397241765 0.00863550864406844 1.4670141850434864 0.8748081244843295</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.920765459384872" sigma-channel="5.668496772990636" sigma-noise="0.15527535281058666" total="8.947232010203512">
        <stand>4.707508193242684e-08 2.3858552087032453e-05 3.0225228955078074 5.7417705054238485e-05 1.0937266648076451e-20 4.397247213216614 4.397068385344922 0.30225228955078076</stand>
        <channel-parameters>0.02683034565389067 3.099339411937025 0.024024681457114207 0.00918798931697529 0.032199865322526534 4.430185689995566 1.7020538545933612</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.921138580259276" sigma-channel="5.479352193617771" sigma-noise="0.15443319089880647" total="8.828890605240755">
        <stand>1.360321990911209e-07 2.3862940619424963e-05 3.0228444172500946 5.742826644361426e-05 1.2487430424969176e-20 4.396683531710729 4.397996010759962 0.3022844417250094</stand>
        <channel-parameters>0.027117671578716585 3.0529647144621364 0.024084168670698347 0.033835432991886565 0.009026668977880167 4.533148498223296 0.38823945502470614</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574965799625" sigma-channel="5.604797701983249" sigma-noise="0.15308884479350324" total="8.90682610876677">
        <stand>8.538706932127882e-08 2.3862462950600648e-05 3.0227814371138177 5.742711689155563e-05 3.203671805578299e-20 4.396223172405201 4.3976129865038445 0.3022781437113817</stand>
        <channel-parameters>0.026735007063671656 3.039539139289995 0.02360315877541908 0.008725415891089449 0.03415719711114448 4.577017250643506 1.1060549134147362</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.92149010641686" sigma-channel="6.027277451989292" sigma-noise="0.14934059247053816" total="9.179183045840434">
        <stand>1.4274859346203292e-07 2.3861281667505472e-05 3.022871176487521 5.742427402983892e-05 6.114534897743528e-21 4.397847095273493 4.397367231062082 0.30228711764875205</stand>
        <channel-parameters>0.026503603744815533 3.17124937258253 0.025062393697319787 0.031592523397241765 0.008635508644068443 4.402054008247833 2.6250272730943527</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016084726206" sigma-channel="5.667840321807471" sigma-noise="0.15527535281058666" total="8.946236469128596">
        <stand>4.707508193242684e-08 2.3858552087032453e-05 3.0222859807979514 5.7417705054238506e-05 1.0937266648076451e-20 4.3967397423979815 4.396560879982944 0.30222859807979513</stand>
        <channel-parameters>0.02683034565389067 3.0989775659462984 0.024024681457114207 0.00918798931697529 0.032199865322526534 4.4296743622664545 1.7018574265507558</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.920602427422409" sigma-channel="5.478722557052929" sigma-noise="0.15443319089880647" total="8.828079543482644">
        <stand>1.360321990911209e-07 2.3862940619424963e-05 3.02308130163899 5.742826644361424e-05 1.2487430424969176e-20 4.396177946591574 4.397493223939849 0.302308130163899</stand>
        <channel-parameters>0.027117671578716585 3.052609839970318 0.024084168670698347 0.033835432991886565 0.009026668977880167 4.53263026052755 0.3881948104443735</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.920035396055134" sigma-channel="5.604153657299268" sigma-noise="0.15308884479350324" total="8.906001588349111">
        <stand>8.538706932127882e-08 2.3862462950600648e-05 3.023018296688147 5.742711689155563e-05 2.1013331197879165e-20 4.395717219256761 4.397105182820377 0.30230182966881464</stand>
        <channel-parameters>0.026735007063671656 3.039193724654716 0.02360315877541908 0.008725415891089449 0.03415719711114448 4.57648873068818 1.1059276196118868</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920743737961489" sigma-channel="6.02658555305222" sigma-noise="0.14934059247053816" total="9.178165934834169">
        <stand>1.4274859346203292e-07 2.3861281667505472e-05 3.022634229389752 5.742427402983892e-05 3.9184695471455e-20 4.3973420604375315 4.396862042940155 0.3022634229389751</stand>
        <channel-parameters>0.026503603744815533 3.170885882639734 0.025062393697319787 0.031592523397241765 0.008635508644068443 4.401548281689146 2.6247258232736703</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.841156225014178" sigma-channel="11.336345340398221" sigma-noise="0.15527535281058666" total="17.891742278414576">
        <stand>4.707508193242684e-08 2.3858552087032457e-05 6.0449273206694345 5.741770505423849e-05 2.1874533296152902e-20 8.79424069102391 8.793883018008854 0.6044927320669434</stand>
        <channel-parameters>0.02683034565389067 6.198497900878687 0.024024681457114203 0.00918798931697529 0.03219986532252653 8.860115716126575 3.4040094951654196</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.84200908188995" sigma-channel="10.958041647447079" sigma-noise="0.15443319089880647" total="17.65513358150427">
        <stand>1.360321990911209e-07 2.3862940619424963e-05 6.045807289684226 5.742826644361427e-05 1.395147399203453e-20 8.793114270861883 8.795740628109867 0.6045807289684225</stand>
        <channel-parameters>0.027117671578716585 6.105751991678363 0.024084168670698344 0.033835432991886565 0.009026668977880167 9.066037877598719 0.7764565877592459</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.84088014446841" sigma-channel="11.208936862782446" sigma-noise="0.15308884479350324" total="17.811054571860232">
        <stand>8.538706932127882e-08 2.3862462950600648e-05 6.0456813170030275 5.7427116891555616e-05 8.956501822046858e-21 8.792193368236182 8.794972071165958 0.6045681317003028</stand>
        <channel-parameters>0.026735007063671663 6.07890557126235 0.02360315877541908 0.008725415891089449 0.03415719711114448 9.153770241309351 2.212046179928047</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607022187094" sigma-channel="12.053909898724388" sigma-noise="0.14934059247053816" total="18.355838734033068">
        <stand>1.4274859346203292e-07 2.386128166750547e-05 6.0456238664331305 5.742427402983892e-05 1.2056829375832308e-21 8.795441673129003 8.794481868063203 0.604562386643313</stand>
        <channel-parameters>0.026503603744815533 6.3423170001936615 0.02506239369731979 0.03159252339724176 0.00863550864406844 8.803855153216325 5.249903821278363</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840406861816524" sigma-channel="11.335688870684976" sigma-noise="0.15527535281058666" total="17.890746622452053">
        <stand>4.707508193242684e-08 2.3858552087032457e-05 6.044690431942084 5.741770505423849e-05 1.0851146438249078e-20 8.79373322020528 8.793375512646874 0.6044690431942082</stand>
        <channel-parameters>0.02683034565389067 6.198136054887961 0.024024681457114203 0.00918798931697529 0.03219986532252653 8.859604388397464 3.403813067122815</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.84147291759187" sigma-channel="10.957411990889913" sigma-noise="0.15443319089880647" total="17.654322407755515">
        <stand>1.360321990911209e-07 2.3862940619424963e-05 6.0460441480939435 5.742826644361425e-05 2.9280871341307034e-21 8.792608685742724 8.795237841289756 0.6046044148093941</stand>
        <channel-parameters>0.027117671578716585 6.105397117186545 0.024084168670698344 0.033835432991886565 0.009026668977880167 9.065519639902968 0.7764119431789132</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840340563263204" sigma-channel="11.208292798761605" sigma-noise="0.15308884479350324" total="17.810229941364607">
        <stand>8.538706932127882e-08 2.3862462950600648e-05 6.0459181506009 5.7427116891555616e-05 1.997988867995068e-20 8.79168741508774 8.794464267482489 0.6045918150600899</stand>
        <channel-parameters>0.026735007063671663 6.078560156627071 0.02360315877541908 0.008725415891089449 0.03415719711114448 9.153241721354023 2.2119188861251984</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841860665194417" sigma-channel="12.053217982620415" sigma-noise="0.14934059247053816" total="18.35482151980182">
        <stand>1.4274859346203292e-07 2.3861281667505472e-05 6.045386945321416 5.742427402983892e-05 1.2229069795487056e-20 8.794936638293045 8.793976679941272 0.6045386945321415</stand>
        <channel-parameters>0.026503603744815533 6.341953510250867 0.02506239369731979 0.03159252339724176 0.00863550864406844 8.803349426657634 5.249602371457682</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.068343906792585" sigma-channel="18.89357630349671" sigma-noise="0.15527535281058666" total="29.818447755932862">
        <stand>4.707508193242684e-08 2.385855208703246e-05 10.07479987407692 5.741770505423848e-05 2.0094715626387183e-21 14.656898661433644 14.656302528227432 1.0074799874076916</stand>
        <channel-parameters>0.026830345653890666 10.33070921946757 0.0240246814571142 0.009187989316975294 0.03219986532252653 14.766689084301257 5.673283682594832</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.069836425811502" sigma-channel="18.263069150997513" sigma-noise="0.15443319089880647" total="29.424154994464452">
        <stand>1.360321990911209e-07 2.3862940619424963e-05 10.076424466402697 5.7428266443614276e-05 1.435336830456227e-21 14.65502192306342 14.659400117909744 1.0076424466402698</stand>
        <channel-parameters>0.027117671578716585 10.176135027966668 0.024084168670698344 0.03383543299188657 0.009026668977880169 15.109890383432617 1.294079431405299</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.0679537244555" sigma-channel="18.681227095265882" sigma-noise="0.15308884479350324" total="29.68403899426284">
        <stand>8.538706932127882e-08 2.386246295060065e-05 10.076214503660195 5.742711689155563e-05 5.7413473218249085e-22 14.65348696267749 14.658117517382104 1.0076214503660192</stand>
        <channel-parameters>0.02673500706367166 10.131394147225492 0.02360315877541908 0.00872541589108945 0.03415719711114449 15.256107562197139 3.6867012019457954</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.070762904149994" sigma-channel="20.08951285873905" sigma-noise="0.14934059247053816" total="30.59200762443525">
        <stand>1.427485934620329e-07 2.386128166750547e-05 10.075960772884079 5.742427402983892e-05 1.7224041965474727e-21 14.658901110269692 14.657301384064693 1.0075960772884078</stand>
        <channel-parameters>0.026503603744815533 10.570407170341834 0.02506239369731979 0.031592523397241765 0.00863550864406844 14.672923346507643 8.749739218857046</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.06759457076386" sigma-channel="18.892919829830177" sigma-noise="0.15527535281058666" total="29.81745209458238">
        <stand>4.707508193242684e-08 2.385855208703246e-05 10.07456304694228 5.741770505423848e-05 2.0094715626387183e-21 14.65639119061501 14.655795022865457 1.0074563046942278</stand>
        <channel-parameters>0.026830345653890666 10.330347373476844 0.0240246814571142 0.009187989316975294 0.03219986532252653 14.766177756572144 5.673087254552227</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.069300234344755" sigma-channel="18.26243949017507" sigma-noise="0.15443319089880647" total="29.423343777434543">
        <stand>1.360321990911209e-07 2.3862940619424963e-05 10.076661263227582 5.742826644361426e-05 2.8706736609124542e-22 14.654516337944264 14.65889733108963 1.0076661263227584</stand>
        <channel-parameters>0.027117671578716585 10.175780153474847 0.024084168670698344 0.03383543299188657 0.009026668977880169 15.10937214573687 1.294034786824966</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067414116082823" sigma-channel="18.680583027119617" sigma-noise="0.15308884479350324" total="29.68321432106649">
        <stand>8.538706932127882e-08 2.386246295060065e-05 10.076451275679686 5.742711689155563e-05 8.612020982737364e-22 14.652981009529048 14.657609713698635 1.0076451275679685</stand>
        <channel-parameters>0.02673500706367166 10.131048732590212 0.02360315877541908 0.00872541589108945 0.03415719711114449 15.255579042241814 3.686573908142947</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.070016574330243" sigma-channel="20.08882093897265" sigma-noise="0.14934059247053816" total="30.59099040682628">
        <stand>1.427485934620329e-07 2.386128166750547e-05 10.0757239133735 5.742427402983892e-05 9.186155714919854e-21 14.658396075433727 14.65679619594277 1.00757239133735</stand>
        <channel-parameters>0.026503603744815533 10.570043680399046 0.02506239369731979 0.031592523397241765 0.00863550864406844 14.672417619948959 8.749437769036366</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801712934924235" sigma-channel="1.663878550914742" sigma-noise="0.15527535281058666" total="2.908232737204846">
        <stand>1.2556212827279206e-08 5.702292340926189e-06 0.24095382695238457 1.3723068297270968e-05 3.645755549358817e-21 2.0430569504372946 1.1968685597107942 0.02409538269523846</stand>
        <channel-parameters>0.026830345653890666 0.2469487497617795 0.00574199794548947 0.00698635739417121 0.03989884257217498 1.2058829886996245 1.1184635890066092</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836469774984161" sigma-channel="1.881309665835053" sigma-noise="0.15443319089880647" total="2.6667023840418533">
        <stand>1.3371789409013073e-07 3.32603799292728e-05 1.404449066890615 8.004403107969296e-05 1.518586366622688e-20 0.3504686798990219 1.1971197431462817 0.14044490668906146</stand>
        <channel-parameters>0.027117671578716585 1.4185807166011242 0.033568729564538456 0.013324920685110568 0.02160077558996793 1.2339077963145544 0.043817630152935085</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835023756707323" sigma-channel="1.888042996246062" sigma-noise="0.15308884479350324" total="2.6712775500182135">
        <stand>6.409817909074789e-08 3.3258546785603224e-05 1.4043708408720628 8.00396194581428e-05 3.329981446658447e-21 0.3503595140725669 1.1970168625650308 0.1404370840872063</stand>
        <channel-parameters>0.02673500706367166 1.412290630188215 0.03289713899379933 0.02088120992516377 0.013451081286886551 1.2458501569113742 0.12483981419358561</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.38043645912991" sigma-channel="2.1159367331018664" sigma-noise="0.14934059247053816" total="3.1884116119165347">
        <stand>1.668749531001431e-07 5.7026374658862625e-06 0.2409692485084266 1.3723898870856994e-05 1.3061565157151667e-20 2.0433167530603638 1.1969492645400306 0.024096924850842655</stand>
        <channel-parameters>0.026503603744815533 0.2526620928907935 0.005989692727937573 0.03914601805812366 0.0065677921851805725 1.1982249902665338 1.7249038042604508</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.3793223757939477" sigma-channel="1.6633024666276544" sigma-noise="0.15527535281058666" total="2.907208368630265">
        <stand>1.2556212827279206e-08 5.702292340926189e-06 0.2406236270792247 1.3723068297270976e-05 3.645755549358817e-21 2.0423500257659253 1.196454183317937 0.024062362707922464</stand>
        <channel-parameters>0.026830345653890666 0.24685902338227572 0.00574199794548947 0.00698635739417121 0.03989884257217498 1.2054654913570704 1.1180765190250144</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.8834061245864442" sigma-channel="1.8806598212064154" sigma-noise="0.15443319089880647" total="2.666073818123021">
        <stand>1.3371789409013073e-07 3.32603799292728e-05 1.4045057097777112 8.004403107969296e-05 1.1511401380258942e-20 0.3503469923794379 1.196709219426724 0.14045057097777108</stand>
        <channel-parameters>0.027117671578716585 1.4180874125231555 0.033568729564538456 0.013324920685110568 0.02160077558996793 1.2334846570078688 0.043802736626004646</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.883259197886567" sigma-channel="1.8873940814196717" sigma-noise="0.15308884479350324" total="2.6706474532222653">
        <stand>6.409817909074789e-08 3.3258546785603224e-05 1.4044274662354157 8.00396194581428e-05 1.8027830590530213e-20 0.3502393452141321 1.1966022425936957 0.1404427466235416</stand>
        <channel-parameters>0.02673500706367166 1.4118076445961165 0.03289713899379933 0.02088120992516377 0.013451081286886551 1.2454186221748966 0.12479627360444884</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.3795894914182285" sigma-channel="2.1152072881418817" sigma-noise="0.14934059247053816" total="3.1872951906022213">
        <stand>1.668749531001431e-07 5.702637465886261e-06 0.24063900654425313 1.3723898870856994e-05 1.6334133130591866e-20 2.0426109953616804 1.1965367801657514 0.024063900654425308</stand>
        <channel-parameters>0.026503603744815533 0.252576178661639 0.005989692727937573 0.03914601805812366 0.0065677921851805725 1.197812066260481 1.724308422425519</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.1396649535753545" sigma-channel="4.989140917707706" sigma-noise="0.15527535281058666" total="8.71151268042743">
        <stand>1.2556212827279207e-08 5.702292340926188e-06 0.7225312756194147 1.3723068297270976e-05 2.1960653505980276e-20 6.128463926640515 3.590191302739526 0.07225312756194145</stand>
        <channel-parameters>0.02683034565389067 0.7407565229058347 0.005741997945489469 0.0069863573941712125 0.039898842572174964 3.617231468756319 3.3550036970382324</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650700052205239" sigma-channel="5.64150233526331" sigma-noise="0.15443319089880647" total="7.986288830816529">
        <stand>1.3371789409013073e-07 3.326037992927281e-05 4.2134038444791875 8.004403107969295e-05 2.3510817282873e-20 1.0512843521774822 3.5909487057192875 0.4213403844479187</stand>
        <channel-parameters>0.027117671578716585 4.255248845725403 0.033568729564538456 0.013324920685110564 0.021600775589967935 3.7013002496369762 0.13143799693187477</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.650263921514543" sigma-channel="5.661774901566777" sigma-noise="0.15308884479350324" total="8.000288345627338">
        <stand>6.409817909074793e-08 3.325854678560322e-05 4.213169148899503 8.00396194581428e-05 2.3769177912355124e-20 1.0509583733592658 3.5906359677237565 0.4213169148899502</stand>
        <channel-parameters>0.026735007063671656 4.236388904972546 0.03289713899379932 0.020881209925163766 0.013451081286886551 3.7371189359976444 0.37447590199161995</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.140462400458408" sigma-channel="6.345622364212582" sigma-noise="0.14934059247053816" total="9.553817514172783">
        <stand>1.6687495310014307e-07 5.702637465886259e-06 0.7225774981958433 1.3723898870857003e-05 6.114534897743528e-21 6.129244501482408 3.590435309245812 0.07225774981958431</stand>
        <channel-parameters>0.026503603744815533 0.757900364443226 0.005989692727937571 0.03914601805812367 0.0065677921851805725 3.5942620467935473 5.17411603094642</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.1388160369723055" sigma-channel="4.988564611852972" sigma-noise="0.15527535281058666" total="8.71048688257753">
        <stand>1.2556212827279207e-08 5.702292340926187e-06 0.7222010864754129 1.3723068297270976e-05 1.0937266648076451e-20 6.127757001969144 3.589776926346669 0.07222010864754129</stand>
        <channel-parameters>0.02683034565389067 0.7406667965263307 0.005741997945489469 0.0069863573941712125 0.039898842572174964 3.6168139714137655 3.3546166270566378</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650459197905958" sigma-channel="5.640852285939476" sigma-noise="0.15443319089880647" total="7.985659225727068">
        <stand>1.3371789409013073e-07 3.326037992927281e-05 4.2134604855257916 8.004403107969296e-05 2.0754970568397045e-20 1.0511626646578978 3.5905381819997295 0.42134604855257907</stand>
        <channel-parameters>0.027117671578716585 4.254755541647435 0.033568729564538456 0.013324920685110564 0.021600775589967935 3.7008771103302913 0.13142310340494434</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.650020742343442" sigma-channel="5.661125791282516" sigma-noise="0.15308884479350324" total="7.999657230659039">
        <stand>6.409817909074793e-08 3.325854678560322e-05 4.213225772422933 8.00396194581428e-05 2.6525024626831077e-20 1.0508382045008315 3.590221347752422 0.4213225772422932</stand>
        <channel-parameters>0.026735007063671656 4.235905919380448 0.03289713899379932 0.020881209925163766 0.013451081286886551 3.7366874012611677 0.37443236140248337</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.139615433842243" sigma-channel="6.344892751587776" sigma-noise="0.14934059247053816" total="9.552699889814864">
        <stand>1.6687495310014307e-07 5.702637465886262e-06 0.7222472669621958 1.3723898870856998e-05 2.816130861355118e-20 6.128538743783723 3.5900228248715336 0.07222472669621957</stand>
        <channel-parameters>0.026503603744815533 0.7578144502140718 0.005989692727937571 0.03914601805812367 0.0065677921851805725 3.5938491227874954 5.173520649111489</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905445375955" sigma-channel="9.977633849429658" sigma-noise="0.15527535281058666" total="17.42023043436745">
        <stand>1.2556212827279207e-08 5.702292340926187e-06 1.4448974385608593 1.3723068297270983e-05 2.1874533296152902e-20 12.256574390945344 7.180175417282622 0.1444897438560859</stand>
        <channel-parameters>0.02683034565389067 1.4814681826219172 0.00574199794548947 0.006986357394171212 0.039898842572174964 7.23425418884136 6.709813859085667</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279674336582" sigma-channel="11.282346425587551" sigma-noise="0.15443319089880647" total="15.96978749874251">
        <stand>1.3371789409013073e-07 3.3260379929272806e-05 8.426836012587597 8.004403107969296e-05 1.8085244063748462e-20 2.1025078605951717 7.181692149578797 0.8426836012587596</stand>
        <channel-parameters>0.027117671578716585 8.510251039411823 0.03356872956453846 0.01332492068511057 0.02160077558996793 7.402388929620613 0.26286854710028423</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300406250455746" sigma-channel="11.322905466358735" sigma-noise="0.15308884479350324" total="15.99783753573701">
        <stand>6.409817909074793e-08 3.325854678560321e-05 8.42636661266568 8.00396194581428e-05 1.7224041965474725e-20 2.1018566622893147 7.181064625461846 0.842636661266568</stand>
        <channel-parameters>0.026735007063671663 8.472536317149041 0.032897138993799334 0.02088120992516377 0.013451081286886551 7.474022104627052 0.7489300336886715</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.28050131413233" sigma-channel="12.690606431739075" sigma-noise="0.14934059247053816" total="19.105143600632577">
        <stand>1.6687495310014307e-07 5.70263746588626e-06 1.4449898626665856 1.3723898870857003e-05 2.325245665339088e-20 12.258136124115476 7.180664376304484 0.14449898626665852</stand>
        <channel-parameters>0.026503603744815533 1.5157577717718755 0.00598969272793757 0.03914601805812367 0.0065677921851805725 7.188317631584069 10.347934370975373</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056532473466" sigma-channel="9.977057522789847" sigma-noise="0.15527535281058666" total="17.41920450516487">
        <stand>1.2556212827279207e-08 5.702292340926188e-06 1.4445672856287965 1.3723068297270971e-05 3.289792015405673e-20 12.255867466273974 7.179761040889765 0.1444567285628796</stand>
        <channel-parameters>0.02683034565389067 1.4813784562424135 0.00574199794548947 0.006986357394171212 0.039898842572174964 7.233836691498808 6.709426789104071</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.301038815358925" sigma-channel="11.281696357063625" sigma-noise="0.15443319089880647" total="15.96915779274796">
        <stand>1.3371789409013073e-07 3.3260379929272806e-05 8.42689264742236 8.004403107969296e-05 1.6707320706510482e-20 2.1023861730755877 7.181281625859237 0.8426892647422358</stand>
        <channel-parameters>0.027117671578716585 8.509757735333855 0.03356872956453846 0.01332492068511057 0.02160077558996793 7.401965790313924 0.26285365357335394</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.300163066607611" sigma-channel="11.322256337741242" sigma-noise="0.15308884479350324" total="15.997206321850221">
        <stand>6.409817909074793e-08 3.325854678560322e-05 8.426423229979191 8.00396194581428e-05 1.8601965322712703e-20 2.1017364934308795 7.18065000549051 0.842642322997919</stand>
        <channel-parameters>0.026735007063671663 8.472053331556944 0.032897138993799334 0.02088120992516377 0.013451081286886551 7.473590569890574 0.7488864930995348</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279654351217015" sigma-channel="12.689876803389764" sigma-noise="0.14934059247053816" total="19.10402586597914">
        <stand>1.6687495310014307e-07 5.702637465886262e-06 1.444659667649493 1.3723898870857006e-05 1.2229069795487056e-20 12.257430366416788 7.180251891930206 0.14446596676494922</stand>
        <channel-parameters>0.026503603744815533 1.51567185754272 0.00598969272793757 0.03914601805812367 0.0065677921851805725 7.187904707578016 10.347338989140443</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.797892766362438" sigma-channel="16.629069695249544" sigma-noise="0.15527535281058666" total="29.032563949536783">
        <stand>1.2556212827279207e-08 5.702292340926189e-06 2.4080523037030517 1.3723068297270963e-05 3.1577410270036996e-21 20.427388343351783 11.966820903340087 0.2408052303703051</stand>
        <channel-parameters>0.026830345653890666 2.4690837289100274 0.00574199794548947 0.006986357394171211 0.039898842572174964 12.056951148954752 11.182894075148914</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.835385841242005" sigma-channel="18.80357553799592" sigma-noise="0.15443319089880647" total="26.615222381412288">
        <stand>1.337178940901307e-07 3.3260379929272806e-05 14.044745573286978 8.004403107969296e-05 3.4448083930949455e-21 3.504139205152091 11.969350074724806 1.4044745573286972</stand>
        <channel-parameters>0.027117671578716585 14.183587297660381 0.033568729564538456 0.013324920685110568 0.021600775589967935 12.337173836265457 0.438109280658164</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.83392935979317" sigma-channel="18.87117903100448" sigma-noise="0.15308884479350324" total="26.661990348514916">
        <stand>6.409817909074792e-08 3.325854678560322e-05 14.043963234241089 8.00396194581428e-05 2.583606294821209e-21 3.5030543808627126 11.968302835779296 1.4043963234241086</stand>
        <channel-parameters>0.02673500706367166 14.120732866717708 0.03289713899379932 0.02088120992516377 0.013451081286886548 12.45655966279959 1.2482022092847405</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.800553197617365" sigma-channel="21.150670266704324" sigma-noise="0.14934059247053816" total="31.840846217649805">
        <stand>1.6687495310014307e-07 5.702637465886264e-06 2.4082063298454472 1.3723898870856988e-05 2.8706736609124542e-22 20.429991620959566 11.96763646571605 0.2408206329845447</stand>
        <channel-parameters>0.026503603744815533 2.526234314876738 0.005989692727937571 0.03914601805812366 0.0065677921851805725 11.980391744638098 17.246358824347315</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.7970438622325" sigma-channel="16.628493364175295" sigma-noise="0.15527535281058666" total="29.03153799884928">
        <stand>1.2556212827279207e-08 5.702292340926191e-06 2.4077222366130413 1.3723068297270971e-05 2.870673660912454e-21 20.426681418680417 11.966406526947228 0.2407722236613041</stand>
        <channel-parameters>0.026830345653890666 2.468994002530524 0.00574199794548947 0.006986357394171211 0.039898842572174964 12.056533651612197 11.182507005167322</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.83514497117429" sigma-channel="18.802925465375758" sigma-noise="0.15443319089880647" total="26.614592646743244">
        <stand>1.337178940901307e-07 3.32603799292728e-05 14.044802193396292 8.004403107969296e-05 2.583606294821209e-21 3.5040175176325072 11.96893955100525 1.4044802193396284</stand>
        <channel-parameters>0.027117671578716585 14.183093993582416 0.033568729564538456 0.013324920685110568 0.021600775589967935 12.336750696958775 0.43809438713123355</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.833686164858165" sigma-channel="18.8705298984757" sigma-noise="0.15308884479350324" total="26.66135910639282">
        <stand>6.409817909074792e-08 3.325854678560322e-05 14.044019836833703 8.00396194581428e-05 2.2965389287299634e-21 3.502934212004276 11.967888215807962 1.4044019836833703</stand>
        <channel-parameters>0.02673500706367166 14.120249881125611 0.03289713899379932 0.02088120992516377 0.013451081286886548 12.456128128063115 1.2481586686956039</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.799706243475303" sigma-channel="21.14994063500032" sigma-noise="0.14934059247053816" total="31.839728465430017">
        <stand>1.6687495310014307e-07 5.702637465886264e-06 2.4078762206813495 1.3723898870856986e-05 1.1769762009741063e-20 20.42928586326088 11.967223981341771 0.2407876220681349</stand>
        <channel-parameters>0.026503603744815533 2.526148400647586 0.005989692727937571 0.03914601805812366 0.0065677921851805725 11.979978820632047 17.245763442512384</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.8834254172798317" sigma-channel="1.8888573435493186" sigma-noise="0.15527535281058666" total="2.6719251115864657">
        <stand>1.2626088980403487e-07 3.326256508860933e-05 1.4045413279460015 8.004928985792151e-05 3.3012747100493223e-21 0.3506033463307445 1.196622280903915 0.14045413279460012</stand>
        <channel-parameters>0.026830345653890666 1.4404847944209698 0.03349417549670602 0.013502511604435245 0.02064837320101341 1.2056348549999933 0.1917806490648157</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772925047973" sigma-channel="1.8812674391536703" sigma-noise="0.15443319089880647" total="2.6666233714026246">
        <stand>2.2337232084263562e-07 3.326492294318217e-05 1.4046400923802123 8.00549642424328e-05 9.128742241701605e-21 0.3502718049237016 1.196841319886092 0.14046400923802121</stand>
        <channel-parameters>0.027117671578716585 1.4187740350504658 0.03357331469572623 0.02170220341736058 0.013256992717244058 1.2336208169765304 0.0437929897129963</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.3801877762873405" sigma-channel="1.4633657930509172" sigma-noise="0.15308884479350324" total="2.7982440009869447">
        <stand>9.436516738813626e-08 5.7119165831534815e-06 0.24136105418351841 1.374622988308563e-05 4.4495441744143044e-21 2.043056840141012 1.1968186529536375 0.02413610541835184</stand>
        <channel-parameters>0.02673500706367166 0.24255431363596597 0.005649847390154972 0.04032913403411837 0.006965716790173101 1.2456438611747163 0.7270189672115164</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.3804695357541235" sigma-channel="2.1159527652085246" sigma-noise="0.14934059247053816" total="3.188446946054851">
        <stand>8.916655159419006e-09 5.705743258018274e-06 0.24109957987006575 1.3731373232919922e-05 1.131045422399507e-20 2.0434507670093556 1.1967597401958192 0.02410995798700657</stand>
        <channel-parameters>0.026503603744815533 0.2527987939706259 0.0059929548571994945 0.006442741532441665 0.03993018436869182 1.1980352639245526 1.7250177088054117</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.883182660422544" sigma-channel="1.8882076960684004" sigma-noise="0.15527535281058666" total="2.671294755581742">
        <stand>1.2626088980403487e-07 3.326256508860932e-05 1.4045979926298204 8.004928985792152e-05 1.799912385392109e-20 0.3504820064997645 1.1962085152735737 0.14045979926298202</stand>
        <channel-parameters>0.026830345653890666 1.4399906728886371 0.03349417549670602 0.013502511604435245 0.02064837320101341 1.205217973020022 0.19171437770701671</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.8833355783984602" sigma-channel="1.8806174139858574" sigma-noise="0.15443319089880647" total="2.6659940677164875">
        <stand>2.2337232084263562e-07 3.3264922943182165e-05 1.4046967033751305 8.00549642424328e-05 9.128742241701605e-21 0.35014928050848193 1.196429612617376 0.14046967033751304</stand>
        <channel-parameters>0.027117671578716585 1.4182815527496997 0.03357331469572623 0.02170220341736058 0.013256992717244058 1.233196457749664 0.043778104685477236</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793394097264997" sigma-channel="1.4628589293231993" sigma-noise="0.15308884479350324" total="2.797257311757085">
        <stand>9.436516738813626e-08 5.711916583153484e-06 0.24103085427685933 1.374622988308563e-05 1.914739331828607e-20 2.042350550531854 1.1964043730101122 0.02410308542768593</stand>
        <channel-parameters>0.02673500706367166 0.24246428540812923 0.005649847390154972 0.04032913403411837 0.006965716790173101 1.2452126803377637 0.7267675395115106</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379622807202782" sigma-channel="2.1152221187035884" sigma-noise="0.14934059247053816" total="3.1873299058258775">
        <stand>8.916655159419006e-09 5.705743258018274e-06 0.2407693161030808 1.3731373232919923e-05 1.131045422399507e-20 2.0427467372943586 1.1963448120835745 0.024076931610308078</stand>
        <channel-parameters>0.026503603744815533 0.2527146423731802 0.0059929548571994945 0.006442741532441665 0.03993018436869182 1.1976198935759632 1.7244222877336741</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.650033467305066" sigma-channel="5.664192197345981" sigma-noise="0.15527535281058666" total="8.001878646001378">
        <stand>1.2626088980403487e-07 3.326256508860932e-05 4.213680649442423 8.004928985792152e-05 1.541551755909988e-20 1.051688699161254 3.5894530770814024 0.4213680649442422</stand>
        <channel-parameters>0.02683034565389067 4.320960261730576 0.03349417549670602 0.013502511604435243 0.02064837320101341 3.616487683020008 0.5752756758366481</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.650490135893027" sigma-channel="5.6413733825117856" sigma-noise="0.15443319089880647" total="7.986049212670058">
        <stand>2.2337232084263562e-07 3.3264922943182165e-05 4.2139768890552824 8.005496424243282e-05 1.9118686581676947e-20 1.0506928903558852 3.5901122523895594 0.42139768890552826</stand>
        <channel-parameters>0.027117671578716585 4.255829622850631 0.03357331469572624 0.021702203417360573 0.01325699271724406 3.7004380917027233 0.13136408411146974</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.1397149531023265" sigma-channel="4.387383247373172" sigma-noise="0.15308884479350324" total="8.381413816611367">
        <stand>9.436516738813623e-08 5.7119165831534815e-06 0.7237529572793165 1.3746229883085634e-05 1.3348632523242915e-20 6.128464230813876 3.5900416789173883 0.07237529572793161</stand>
        <channel-parameters>0.026735007063671656 0.7275729126800609 0.005649847390154973 0.04032913403411836 0.006965716790173099 3.7365004026871964 2.180805473934543</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.140561869490294" sigma-channel="6.34563118319583" sigma-noise="0.14934059247053816" total="9.553897714426583">
        <stand>8.91665515941901e-09 5.705743258018274e-06 0.722968470477595 1.3731373232919925e-05 3.393136267198521e-20 6.129648271313069 3.589864292475213 0.07229684704775947</stand>
        <channel-parameters>0.026503603744815533 0.758312230314432 0.005992954857199494 0.006442741532441665 0.03993018436869183 3.5936904214250673 5.174457705344497</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.649790709059661" sigma-channel="5.663542351400787" sigma-noise="0.15527535281058666" total="8.001247243866276">
        <stand>1.2626088980403487e-07 3.3262565088609316e-05 4.2137373122850414 8.004928985792151e-05 1.541551755909988e-20 1.0515673593302737 3.589039311451063 0.4213737312285041</stand>
        <channel-parameters>0.02683034565389067 4.320466140198244 0.03349417549670602 0.013502511604435243 0.02064837320101341 3.6160708010400384 0.5752094044788493</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.650248420399912" sigma-channel="5.640723152346125" sigma-noise="0.15443319089880647" total="7.985418868418644">
        <stand>2.2337232084263562e-07 3.3264922943182165e-05 4.214033498210744 8.00549642424328e-05 1.6362839867200988e-20 1.0505703659406658 3.5897005451208437 0.4214033498210744</stand>
        <channel-parameters>0.027117671578716585 4.255337140549865 0.03357331469572624 0.021702203417360573 0.01325699271724406 3.7000137324758584 0.1313491990839507</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866587638764" sigma-channel="4.386876128615669" sigma-noise="0.15308884479350324" total="8.380425676439314">
        <stand>9.436516738813623e-08 5.711916583153481e-06 0.7234227681018167 1.3746229883085634e-05 2.4372019381146738e-20 6.1277579412047185 3.5896273989738625 0.07234227681018164</stand>
        <channel-parameters>0.026735007063671656 0.7274828844522245 0.005649847390154973 0.04032913403411836 0.006965716790173099 3.736069221850244 2.1805540462345374</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.139715142035122" sigma-channel="6.344900364365482" sigma-noise="0.14934059247053816" total="9.552779467552378">
        <stand>8.91665515941901e-09 5.705743258018273e-06 0.7226382174418443 1.3731373232919934e-05 8.612020982737364e-22 6.128944241598073 3.589449364362969 0.07226382174418443</stand>
        <channel-parameters>0.026503603744815533 0.7582280787169864 0.005992954857199494 0.006442741532441665 0.03993018436869183 3.59327505107648 5.17386228427276</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945552508351" sigma-channel="11.32773499838582" sigma-noise="0.15527535281058666" total="16.000951850389985">
        <stand>1.2626088980403487e-07 3.326256508860932e-05 8.427389633413272 8.004928985792152e-05 1.5673878188582e-20 2.1033167284070173 7.178699271347637 0.842738963341327</stand>
        <channel-parameters>0.02683034565389067 8.641673462694989 0.033494175496706025 0.013502511604435243 0.02064837320101341 7.232766925050032 1.1505182159943967</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859411088695" sigma-channel="11.282088037231336" sigma-noise="0.15443319089880647" total="15.969307546649652">
        <stand>2.2337232084263565e-07 3.326492294318217e-05 8.42798208579247 8.005496424243282e-05 2.1702292876498155e-20 2.1013245185041605 7.180018651144759 0.8427982085792467</stand>
        <channel-parameters>0.027117671578716585 8.51141300455088 0.033573314695726234 0.021702203417360573 0.01325699271724406 7.400664003792015 0.2627207257091799</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.27900571999756" sigma-channel="8.774098946784232" sigma-noise="0.15308884479350324" total="16.760019477139142">
        <stand>9.436516738813623e-08 5.711916583153482e-06 1.4473408018639113 1.3746229883085634e-05 2.669726504648583e-20 12.256575316823174 7.179876217863014 0.14473408018639114</stand>
        <channel-parameters>0.026735007063671663 1.4551008112462038 0.005649847390154973 0.040329134034118364 0.006965716790173101 7.472785214955917 4.361485234019083</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700371775358" sigma-channel="12.690616325355412" sigma-noise="0.14934059247053816" total="19.10529896228692">
        <stand>8.91665515941901e-09 5.705743258018274e-06 1.445771796327842 1.3731373232919923e-05 2.3769177912355124e-20 12.258944527768643 7.179521120894304 0.14457717963278416</stand>
        <channel-parameters>0.026503603744815533 1.516582384830142 0.0059929548571994945 0.006442741532441665 0.03993018436869182 7.187173157675843 10.348617700153124</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299702789581906" sigma-channel="11.32708513382527" sigma-noise="0.15527535281058666" total="16.000320346699343">
        <stand>1.2626088980403487e-07 3.326256508860932e-05 8.42744629004166 8.004928985792152e-05 1.4295954831344022e-20 2.1031953885760375 7.1782855057172945 0.8427446290041658</stand>
        <channel-parameters>0.02683034565389067 8.641179341162651 0.033494175496706025 0.013502511604435243 0.02064837320101341 7.232350043070061 1.150451944636598</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.300617690919028" sigma-channel="11.281437787837183" sigma-noise="0.15443319089880647" total="15.96867710136328">
        <stand>2.2337232084263565e-07 3.326492294318217e-05 8.428038688739587 8.005496424243282e-05 1.8946446162022197e-20 2.101201994088941 7.179606943876045 0.8428038688739585</stand>
        <channel-parameters>0.027117671578716585 8.510920522250114 0.033573314695726234 0.021702203417360573 0.01325699271724406 7.400239644565148 0.26270584068166103</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278157358240788" sigma-channel="8.773591804097945" sigma-noise="0.15308884479350324" total="16.759031203682998">
        <stand>9.436516738813623e-08 5.711916583153481e-06 1.4470106488983545 1.3746229883085634e-05 1.5673878188582e-20 12.255869027214016 7.179461937919488 0.14470106488983542</stand>
        <channel-parameters>0.026735007063671663 1.4550107830183674 0.005649847390154973 0.040329134034118364 0.006965716790173101 7.472354034118964 4.3612338063190785</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.27985364802323" sigma-channel="12.689885490363304" sigma-noise="0.14934059247053816" total="19.10418060478007">
        <stand>8.91665515941901e-09 5.705743258018274e-06 1.4454415795110374 1.3731373232919925e-05 4.5815951628162773e-20 12.258240498053642 7.179106192782057 0.14454415795110367</stand>
        <channel-parameters>0.026503603744815533 1.5164982332326948 0.0059929548571994945 0.006442741532441665 0.03993018436869182 7.1867577873272515 10.34802227908139</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.83316167019521" sigma-channel="18.879226337498174" sigma-noise="0.15527535281058666" total="26.667157254446625">
        <stand>1.2626088980403487e-07 3.3262565088609316e-05 14.045668281930475 8.004928985792152e-05 8.612020982737364e-22 3.5054874340680353 11.964360863702613 1.404566828193047</stand>
        <channel-parameters>0.026830345653890666 14.4026243973142 0.033494175496706025 0.013502511604435241 0.02064837320101341 12.05447258109006 1.9175082695380614</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.834685115420246" sigma-channel="18.80314469090694" sigma-noise="0.15443319089880647" total="26.61442209169055">
        <stand>2.233723208426356e-07 3.326492294318217e-05 14.046655684661735 8.00549642424328e-05 1.7224041965474727e-21 3.502166689368529 11.966560516151695 1.4046655684661729</stand>
        <channel-parameters>0.027117671578716585 14.185524180151207 0.033573314695726234 0.021702203417360573 0.01325699271724406 12.3342985532444 0.43786291450612724</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798060074440002" sigma-channel="14.623181995222806" sigma-noise="0.15308884479350324" total="27.932213502808256">
        <stand>9.436516738813625e-08 5.711916583153485e-06 2.4121245758636363 1.3746229883085627e-05 2.0094715626387183e-21 20.427390098168907 11.966322269790515 0.24121245758636364</stand>
        <channel-parameters>0.02673500706367166 2.425138009334395 0.005649847390154973 0.040329134034118364 0.006965716790173102 12.454498297980876 7.2690582474651375</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.800885040074153" sigma-channel="21.150683814642093" sigma-noise="0.14934059247053816" total="31.841103264967877">
        <stand>8.916655159419008e-09 5.705743258018275e-06 2.4095095453448034 1.3731373232919913e-05 6.602549420098645e-21 20.431339536376072 11.965730225453093 0.24095095453448026</stand>
        <channel-parameters>0.026503603744815533 2.527609257517752 0.005992954857199494 0.0064427415324416655 0.03993018436869183 11.978483472676873 17.2474976932313</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.832918896172394" sigma-channel="18.878576468966152" sigma-noise="0.15527535281058666" total="26.66652572195336">
        <stand>1.2626088980403487e-07 3.3262565088609316e-05 14.045724923827745 8.004928985792152e-05 1.7224041965474727e-21 3.505366094237055 11.96394709807227 1.404572492382774</stand>
        <channel-parameters>0.026830345653890666 14.402130275781873 0.033494175496706025 0.013502511604435241 0.02064837320101341 12.054055699110092 1.9174419981802635</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.83444338416484" sigma-channel="18.802494437410495" sigma-noise="0.15443319089880647" total="26.613791617704802">
        <stand>2.233723208426356e-07 3.3264922943182165e-05 14.046712272891694 8.005496424243282e-05 8.612020982737364e-22 3.5020441649533085 11.96614880888298 1.404671227289169</stand>
        <channel-parameters>0.027117671578716585 14.185031697850446 0.033573314695726234 0.021702203417360573 0.01325699271724406 12.33387419401754 0.43784802947860807</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.797211721470557" sigma-channel="14.622674847431275" sigma-noise="0.15308884479350324" total="27.931225207723976">
        <stand>9.436516738813625e-08 5.711916583153482e-06 2.41179450874014 1.3746229883085622e-05 1.7224041965474727e-21 20.426683808559748 11.96590798984699 0.2411794508740141</stand>
        <channel-parameters>0.02673500706367166 2.4250479811065575 0.005649847390154973 0.040329134034118364 0.006965716790173102 12.454067117143925 7.268806819765134</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.800038325100484" sigma-channel="21.149952976202" sigma-noise="0.14934059247053816" total="31.8399848898263">
        <stand>8.916655159419008e-09 5.705743258018275e-06 2.409179414386662 1.3731373232919918e-05 1.7224041965474727e-21 20.43063550666108 11.965315297340846 0.24091794143866613</stand>
        <channel-parameters>0.026503603744815533 2.5275251059203074 0.005992954857199494 0.0064427415324416655 0.03993018436869183 11.978068102328287 17.24690227215956</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.380214335262438" sigma-channel="1.6638507261244653" sigma-noise="0.15527535281058666" total="2.9082520447519973">
        <stand>2.427517726003828e-08 5.7062973605655695e-06 0.2411237867799726 1.3732706729458777e-05 1.435336830456227e-20 2.0432310958517017 1.1966222809039146 0.02411237867799726</stand>
        <channel-parameters>0.026830345653890666 0.24712237863593212 0.005746030852461969 0.04247915011859927 0.006567152058984181 1.205634854999993 1.1185588385113885</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.380370144549459" sigma-channel="1.2840778656048688" sigma-noise="0.15443319089880647" total="2.709034440617165">
        <stand>1.7807618357033406e-07 5.71218193792022e-06 0.2413714484156361 1.374686848268194e-05 5.425573219124539e-21 2.043254781465769 1.1968413198860923 0.024137144841563613</stand>
        <channel-parameters>0.027117671578716585 0.24362537987694402 0.005765138314873041 0.006900985916587402 0.04171805518196889 1.2336208169765306 0.2551973637636171</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834535283779463" sigma-channel="1.8880133837825523" sigma-noise="0.15308884479350324" total="2.6712221781988834">
        <stand>8.312502525710627e-08 3.326177133099998e-05 1.40450784120656 8.004737961038717e-05 8.15271319699137e-21 0.3502193587122544 1.1968186529536373 0.14045078412065595</stand>
        <channel-parameters>0.02673500706367166 1.4124276513707918 0.03290032849930578 0.012815258668284826 0.02191058994670153 1.2456438611747158 0.12478998789315082</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.8836339596244078" sigma-channel="1.9229097828179542" sigma-noise="0.14934059247053816" total="2.6959157144218677">
        <stand>1.0955908437172149e-07 3.3265778122389047e-05 1.404676168426912 8.005702230644652e-05 7.607285201418004e-21 0.35070888362434294 1.1967597401958194 0.14046761684269116</stand>
        <channel-parameters>0.026503603744815533 1.4738844735314736 0.03494028692877675 0.020258919910351534 0.012692873433423273 1.1980352639245528 0.29574194900117023</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.379365333696731" sigma-channel="1.6632750227268107" sigma-noise="0.15527535281058666" total="2.9072278251996493">
        <stand>2.427517726003828e-08 5.7062973605655695e-06 0.24079355879138054 1.3732706729458775e-05 3.4448083930949457e-22 2.0425237393060156 1.1962085152735733 0.02407935587913805</stand>
        <channel-parameters>0.026830345653890666 0.24703222166311248 0.005746030852461969 0.04247915011859927 0.006567152058984181 1.2052179730200216 1.1181717355563685</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.3795258133417057" sigma-channel="1.2836380083284307" sigma-noise="0.15443319089880647" total="2.7080840539459023">
        <stand>1.7807618357033406e-07 5.7121819379202184e-06 0.24104121625367309 1.3746868482681933e-05 5.425573219124539e-21 2.042551688838675 1.1964296126173763 0.024104121625367316</stand>
        <channel-parameters>0.027117671578716585 0.2435477818702772 0.005765138314873041 0.006900985916587402 0.04171805518196889 1.2331964577496644 0.25510955744287805</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832106446955386" sigma-channel="1.8873645308060232" sigma-noise="0.15308884479350324" total="2.6705923310830193">
        <stand>8.312502525710627e-08 3.326177133099998e-05 1.4045644439334477 8.004737961038717e-05 2.2850562340863138e-20 0.3500994302897898 1.1964043730101122 0.14045644439334473</stand>
        <channel-parameters>0.02673500706367166 1.4119444307193931 0.03290032849930578 0.012815258668284826 0.02191058994670153 1.245212680337763 0.12474646450528318</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833905924220073" sigma-channel="1.9222435532228" sigma-noise="0.14934059247053816" total="2.695270489967526">
        <stand>1.0955908437172149e-07 3.3265778122389047e-05 1.4047328502232979 8.005702230644652e-05 1.1281747487385945e-20 0.3505881949057188 1.1963448120835747 0.14047328502232972</stand>
        <channel-parameters>0.026503603744815533 1.4733735874875806 0.03494028692877675 0.020258919910351534 0.012692873433423273 1.1976198935759637 0.2956388718988613</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.1397939950203355" sigma-channel="4.988891886290934" sigma-noise="0.15527535281058666" total="8.711475820985696">
        <stand>2.4275177260038272e-08 5.706297360565568e-06 0.72304112698629 1.3732706729458787e-05 9.98994433997534e-21 6.12898593100942 3.589453077081402 0.07230411269862894</stand>
        <channel-parameters>0.02683034565389067 0.741276978934977 0.00574603085246197 0.04247915011859928 0.006567152058984182 3.6164876830200066 3.3552894125791446</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.140266093211374" sigma-channel="3.8491378273502415" sigma-noise="0.15443319089880647" total="8.113144366166162">
        <stand>1.780761835703341e-07 5.712181937920217e-06 0.7237841077198416 1.3746868482681943e-05 1.6276719657373617e-20 6.129061251770214 3.59011225238956 0.07237841077198413</stand>
        <channel-parameters>0.027117671578716585 0.7307985416241649 0.005765138314873041 0.006900985916587402 0.041718055181968895 3.7004380917027246 0.7655042849701121</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.650117673771241" sigma-channel="5.661666629329437" sigma-noise="0.15308884479350324" total="8.000108433235445">
        <stand>8.312502525710627e-08 3.326177133099998e-05 4.2135801272661615 8.004737961038715e-05 2.445813959097411e-20 1.050538147714299 3.5900416789173866 0.42135801272661594</stand>
        <channel-parameters>0.026735007063671656 4.236799733460977 0.03290032849930577 0.01281525866828483 0.021910589946701527 3.7365004026871946 0.3743264402915848</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.650658483905564" sigma-channel="5.766332782823533" sigma-noise="0.14934059247053816" total="8.074827408468789">
        <stand>1.0955908437172149e-07 3.3265778122389047e-05 4.214085187998 8.005702230644652e-05 1.4554315460826143e-20 1.0520059621544051 3.589864292475214 0.4214085187997999</stand>
        <channel-parameters>0.026503603744815533 4.421142534550528 0.03494028692877675 0.02025891991035153 0.012692873433423272 3.5936904214250687 0.8871227699012015</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.138944994550905" sigma-channel="4.988315942310132" sigma-noise="0.15527535281058666" total="8.710450161198288">
        <stand>2.4275177260038272e-08 5.7062973605655695e-06 0.7227109097277696 1.3732706729458787e-05 2.1013331197879165e-20 6.1282785744637325 3.5890393114510615 0.07227109097277694</stand>
        <channel-parameters>0.02683034565389067 0.7411868219621572 0.00574603085246197 0.04247915011859928 0.006567152058984182 3.616070801040037 3.3549023096241255</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.139421763100969" sigma-channel="3.8486976665367756" sigma-noise="0.15443319089880647" total="8.11219245643843">
        <stand>1.780761835703341e-07 5.712181937920218e-06 0.7234538862880862 1.3746868482681941e-05 5.770054058434033e-21 6.128358159143118 3.589700545120845 0.07234538862880856</stand>
        <channel-parameters>0.027117671578716585 0.7307209436174986 0.005765138314873041 0.006900985916587402 0.041718055181968895 3.7000137324758593 0.7654164786493733</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874788702282" sigma-channel="5.661017578675264" sigma-noise="0.15308884479350324" total="7.999477567221763">
        <stand>8.312502525710627e-08 3.326177133099998e-05 4.213636728153861 8.004737961038717e-05 1.6190599447546244e-20 1.0504182192918337 3.5896273989738616 0.421363672815386</stand>
        <channel-parameters>0.026735007063671656 4.236316512809578 0.03290032849930577 0.01281525866828483 0.021910589946701527 3.736069221850243 0.37428291690371696</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415115314638" sigma-channel="5.765666353286" sigma-noise="0.14934059247053816" total="8.074181202162228">
        <stand>1.0955908437172149e-07 3.326577812238904e-05 4.214141867952629 8.005702230644652e-05 2.0066008889778054e-20 1.0518852734357809 3.589449364362969 0.42141418679526277</stand>
        <channel-parameters>0.026503603744815533 4.420631648506635 0.03494028692877675 0.02025891991035153 0.012692873433423272 3.5932750510764815 0.8870196927988927</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.279163486331782" sigma-channel="9.977104839620562" sigma-noise="0.15527535281058666" total="17.420138957119754">
        <stand>2.4275177260038272e-08 5.706297360565568e-06 1.4459171272358085 1.3732706729458784e-05 1.997988867995068e-20 12.257618183745995 7.178699271347633 0.1445917127235808</stand>
        <channel-parameters>0.02683034565389067 1.4825088793835433 0.005746030852461971 0.04247915011859927 0.006567152058984181 7.232766925050029 6.710385273680781</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280110017886425" sigma-channel="7.697557388604702" sigma-noise="0.15443319089880647" total="16.223371458616555">
        <stand>1.7807618357033416e-07 5.712181937920216e-06 1.4474030866160652 1.3746868482681957e-05 4.357682617265106e-20 12.25777095722688 7.180018651144763 0.1447403086616065</stand>
        <channel-parameters>0.027117671578716585 1.461558284244997 0.005765138314873041 0.006900985916587404 0.04171805518196889 7.400664003792016 1.530964666779855</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113902025846" sigma-channel="11.322685294752263" sigma-noise="0.15308884479350324" total="15.99747519695396">
        <stand>8.312502525710627e-08 3.326177133099997e-05 8.427188558079889 8.004737961038717e-05 1.7224041965474725e-20 2.1010163312173646 7.179876217863011 0.8427188558079888</stand>
        <channel-parameters>0.026735007063671663 8.473357856596255 0.03290032849930577 0.01281525866828483 0.021910589946701527 7.472785214955914 0.7486311188892357</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195280520696" sigma-channel="11.53200785026124" sigma-noise="0.14934059247053816" total="16.147028285090403">
        <stand>1.095590843717215e-07 3.3265778122389047e-05 8.428198719081369 8.005702230644652e-05 2.3596937492700374e-20 2.103951579949498 7.179521120894306 0.8428198719081366</stand>
        <channel-parameters>0.026503603744815533 8.842029626079109 0.034940286928776744 0.020258919910351527 0.012692873433423273 7.187173157675846 1.7741940012512485</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314489565775" sigma-channel="9.97652887306962" sigma-noise="0.15527535281058666" total="17.419113164949763">
        <stand>2.4275177260038272e-08 5.706297360565568e-06 1.4455869461923103 1.3732706729458784e-05 8.956501822046858e-21 12.25691082720031 7.178285505717293 0.14455869461923102</stand>
        <channel-parameters>0.02683034565389067 1.4824187224107246 0.005746030852461971 0.04247915011859927 0.006567152058984181 7.232350043070057 6.70999817072576</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.279265691483044" sigma-channel="7.6971171993024114" sigma-noise="0.15443319089880647" total="16.222419408898688">
        <stand>1.7807618357033416e-07 5.712181937920218e-06 1.4470729013997898 1.374686848268194e-05 3.2553439314747235e-20 12.257067864599783 7.179606943876048 0.1447072901399789</stand>
        <channel-parameters>0.027117671578716585 1.4614806862383303 0.005765138314873041 0.006900985916587404 0.04171805518196889 7.4002396445651515 1.530876860459116</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.299871012281148" sigma-channel="11.322036225556545" sigma-noise="0.15308884479350324" total="15.99684423195421">
        <stand>8.312502525710627e-08 3.326177133099998e-05 8.427245152760154 8.004737961038717e-05 1.5846118608236747e-20 2.1008964027949 7.179461937919484 0.8427245152760152</stand>
        <channel-parameters>0.026735007063671663 8.472874635944855 0.03290032849930577 0.01281525866828483 0.021910589946701527 7.47235403411896 0.7485875955013679</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300951907247386" sigma-channel="11.531341401969874" sigma-noise="0.14934059247053816" total="16.14638198331943">
        <stand>1.095590843717215e-07 3.3265778122389047e-05 8.42825539281989 8.005702230644652e-05 1.946316742098644e-20 2.1038308912308734 7.17910619278206 0.8428255392819886</stand>
        <channel-parameters>0.026503603744815533 8.841518740035216 0.034940286928776744 0.020258919910351527 0.012692873433423273 7.186757787327254 1.7740909241489404</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.798322806664434" sigma-channel="16.628177063929428" sigma-noise="0.15527535281058666" total="29.03240519341764">
        <stand>2.4275177260038272e-08 5.706297360565572e-06 2.4097517754538345 1.3732706729458773e-05 2.870673660912454e-21 20.429127854061434 11.96436086370261 0.24097517754538336</stand>
        <channel-parameters>0.026830345653890666 2.470818079981633 0.005746030852461971 0.042479150118599276 0.006567152058984183 12.05447258109006 11.183846421816291</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.79990191603694" sigma-channel="12.828938442903778" sigma-noise="0.15443319089880647" total="27.037766963920014">
        <stand>1.780761835703341e-07 5.712181937920219e-06 2.412228373029461 1.3746868482681933e-05 4.880145223551172e-21 20.42938389783577 11.966560516151702 0.241222837302946</stand>
        <channel-parameters>0.027117671578716585 2.435904607739439 0.005765138314873041 0.006900985916587403 0.041718055181968895 12.334298553244404 2.5515785091928453</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.833442210445188" sigma-channel="18.87081079782686" sigma-noise="0.15308884479350324" total="26.661385595200365">
        <stand>8.312502525710627e-08 3.326177133099998e-05 14.04533313571741 8.004737961038717e-05 1.1482694643649817e-21 3.501653909221453 11.966322269790515 1.4045333135717406</stand>
        <channel-parameters>0.02673500706367166 14.122102020776625 0.03290032849930578 0.012815258668284826 0.021910589946701527 12.454498297980873 1.2477040236861043</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.835244346762533" sigma-channel="19.219675553038137" sigma-noise="0.14934059247053816" total="26.910679303556446">
        <stand>1.0955908437172149e-07 3.326577812238905e-05 14.047016763749571 8.005702230644652e-05 2.2965389287299634e-21 3.5065457370096214 11.965730225453093 1.4047016763749567</stand>
        <channel-parameters>0.026503603744815533 14.736545748117218 0.03494028692877675 0.02025891991035153 0.012692873433423272 11.978483472676876 2.956955643051312</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.79747381867775" sigma-channel="16.627601092563186" sigma-noise="0.15527535281058666" total="29.03137937954812">
        <stand>2.4275177260038272e-08 5.706297360565572e-06 2.409421680259698 1.373270672945877e-05 5.7413473218249085e-22 20.42842049751575 11.96394709807227 0.24094216802596974</stand>
        <channel-parameters>0.026830345653890666 2.470727923008813 0.005746030852461971 0.042479150118599276 0.006567152058984183 12.054055699110089 11.183459318861276</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.79905759842144" sigma-channel="12.82849824752316" sigma-noise="0.15443319089880647" total="27.03681489136872">
        <stand>1.780761835703341e-07 5.712181937920219e-06 2.411898273663631 1.3746868482681928e-05 3.73187575918619e-21 20.428680805208675 11.966148808882986 0.24118982736636313</stand>
        <channel-parameters>0.027117671578716585 2.435827009732773 0.005765138314873041 0.006900985916587403 0.041718055181968895 12.333874194017541 2.5514907028721066</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.83319930961668" sigma-channel="18.87016172467541" sigma-noise="0.15308884479350324" total="26.660754601952874">
        <stand>8.312502525710627e-08 3.326177133099998e-05 14.045389715682665 8.004737961038717e-05 5.7413473218249085e-22 3.5015339807989885 11.965907989846986 1.4045389715682661</stand>
        <channel-parameters>0.02673500706367166 14.121618800125228 0.03290032849930578 0.012815258668284826 0.021910589946701527 12.454067117143923 1.2476605002982364</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.835000962389664" sigma-channel="19.219009100745755" sigma-noise="0.14934059247053816" total="26.91003297434485">
        <stand>1.0955908437172149e-07 3.3265778122389047e-05 14.047073422752527 8.005702230644652e-05 3.4448083930949455e-21 3.5064250482909967 11.965315297340847 1.4047073422752523</stand>
        <channel-parameters>0.026503603744815533 14.736034862073325 0.03494028692877675 0.02025891991035153 0.012692873433423272 11.97806810232829 2.9568525659490033</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="5.366218661800012e-08" sigma-stand="3.2005413695170563e-10" bound="8.177254365976048e-12" sigma-canonical="8.040686432535053e-08"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="1.2839242690452964e-07" sigma-stand="1.0253142239921186e-05" bound="9.158803358361935e-06" sigma-canonical="1.0619079081993949e-05"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="1.2120527568419557e-07" sigma-stand="7.961640539197777e-06" bound="8.635415459784039e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="1.3340670847314506e-07" sigma-stand="1.1963530197806434e-05" bound="1.5372124318182424e-09"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="8.480259783214431e-09" sigma-stand="6.044178488151925e-11" bound="2.4070051669588483e-13" sigma-canonical="1.4188792137142203e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="8.85717435305021e-09" sigma-stand="2.205342638920145e-11" bound="1.1495157336646557e-13" sigma-canonical="1.4188672016757093e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="8.318807746464685e-09" sigma-stand="3.645536932218288e-11" bound="1.3470720957978536e-13" sigma-canonical="1.4188672092160565e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.633954116398755e-07" sigma-stand="1.465304327505131e-05" bound="1.8827830694471177e-09" sigma-canonical="8.907785443812532e-06"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="1.2120669853679773e-07" sigma-stand="7.961554196311547e-06" bound="8.635415444584554e-06" sigma-canonical="2.4267595184525397e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="5.423151980802413e-08" sigma-stand="3.9855102832689835e-10" bound="9.09587125470476e-12" sigma-canonical="8.013086126393289e-08"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="1.2018890058237393e-07" sigma-stand="1.009794846489508e-05" bound="9.635898715471422e-06" sigma-canonical="1.115851778751195e-05"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="1.4179275443424024e-07" sigma-stand="1.8111605716488956e-06" bound="9.084260432089678e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="1.2525375673882156e-07" sigma-stand="1.2240473120151002e-05" bound="1.8343748222592856e-09"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="8.499620524976065e-09" sigma-stand="7.016200683321958e-11" bound="4.685498726927292e-13" sigma-canonical="1.4140102129349871e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="8.741315683190006e-09" sigma-stand="1.0760515270794397e-11" bound="2.124395790880345e-13" sigma-canonical="1.413998333817476e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="8.697856813636134e-09" sigma-stand="2.3067688439731728e-11" bound="3.1819791386639736e-13" sigma-canonical="1.4139983281329773e-08"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.5339499715950784e-07" sigma-stand="1.4990582205292911e-05" bound="2.2465046792618983e-09" sigma-canonical="8.906857588169626e-06"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.4179245128731297e-07" sigma-stand="1.8109609238140126e-06" bound="9.08426041150616e-06" sigma-canonical="5.4218631930358315e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="5.347066017535653e-08" sigma-stand="2.9519336927474485e-10" bound="9.672934547988125e-12" sigma-canonical="7.973238108292565e-08"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="1.198742327676195e-07" sigma-stand="1.0053753992921645e-05" bound="9.107350334024146e-06" sigma-canonical="1.0619004563431772e-05"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="1.2859784558826027e-07" sigma-stand="5.173639683314542e-06" bound="8.585824727197717e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="1.3282856332028288e-07" sigma-stand="1.2360246001039116e-05" bound="1.2306741633535269e-09"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="8.330081803505382e-09" sigma-stand="6.250960616276252e-11" bound="2.0410581405843612e-13" sigma-canonical="1.4069772601961933e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="8.408828472862038e-09" sigma-stand="2.755487637762328e-11" bound="1.334829693386584e-13" sigma-canonical="1.4069652613793696e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="8.82525911916704e-09" sigma-stand="9.288444270398345e-12" bound="1.1227412722771325e-13" sigma-canonical="1.4069652482532145e-08"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.626695185055545e-07" sigma-stand="1.5136887659538235e-05" bound="1.5071447376640685e-09" sigma-canonical="8.90727404585402e-06"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="1.2859695233919824e-07" sigma-stand="5.173803203701385e-06" bound="8.585824717394545e-06" sigma-canonical="2.4261690627583714e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="5.300356535602183e-08" sigma-stand="2.1096249368649652e-10" bound="5.409065315166953e-12" sigma-canonical="7.850399606384145e-08"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.4014372955957052e-07" sigma-stand="1.0489729969121879e-05" bound="9.292369240098022e-06" sigma-canonical="1.115873437671741e-05"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="1.1421946222954161e-07" sigma-stand="1.2277826975750473e-05" bound="8.761481087540928e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="1.218290642322665e-07" sigma-stand="1.188672038435487e-05" bound="1.209325250230038e-09"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="8.845473739855864e-09" sigma-stand="7.182299393546501e-11" bound="9.351972992714973e-14" sigma-canonical="1.3853029583820461e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="8.161055178197285e-09" sigma-stand="1.6166975118862855e-11" bound="3.3122048202977267e-13" sigma-canonical="1.3852907638616706e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="8.324773531372187e-09" sigma-stand="1.475570746993294e-11" bound="2.0005762552408036e-13" sigma-canonical="1.3852907666330674e-08"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.4921841944557302e-07" sigma-stand="1.4559147416419416e-05" bound="1.4812081350746352e-09" sigma-canonical="8.907847598352109e-06"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="1.1421989322769246e-07" sigma-stand="1.2277802343631509e-05" bound="8.761481078269922e-06" sigma-canonical="5.4212872227419065e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9566216100886035e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333318728314965" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941666801553157" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0034458915165470035" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088790590899513" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170227919117" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
