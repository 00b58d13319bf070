<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="0bdc0272ac2f6956f7eb105e675aec9a65f775bb908adfef3095ad719fd6a765">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.034188230334176" noise-sigma="3.539110142564428" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.2180032544837293e-108" adequacy-chi2="21.953304640774633" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
        <row>0.05807510817069623 0.0007315293337665481 -0.00012702840461035973 0.0023840674416265406 0.00012916173644727708 0.0003530114953473637 5.422033781630066e-05 -0.01686011784507016 -0.008553598418741405 0.018193684074417914 -0.018942157651436406 0.0013113593374965173 -0.02293556269948639 -2.0201160966091593e-05 6.469387307408788e-05 6.089289992623265e-05 3.815266304611568e-05 -7.477004703047027e-05 -2.7056777805244165e-05 -2.1607380338544765e-05 3.0109993793500207e-06 5.7698716487715283e-05 -5.171399042413431e-06</row>
        <row>0.0007315293337665481 0.0012018475120880144 0.00010335956506857568 -0.0001992360289561072 5.2025000741311734e-05 -1.8472640798748155e-05 3.591004209461709e-06 -0.0017957730799965969 -0.00032774397519913783 0.004209253358559294 0.0010955250576858283 -0.0035471379153101043 0.0002858544946753307 -2.1098758749177766e-06 6.663243765262383e-06 5.584777454551428e-06 2.9308015533516605e-06 -7.377782826661731e-06 -2.5411959215780947e-06 -2.3357071342517668e-06 1.098135488275811e-06 5.0882436061895e-06 -3.104005399672422e-07</row>
        <row>-0.00012702840461035973 0.00010335956506857568 0.0021458736745719868 1.3893501406604019e-05 -9.634912528924915e-06 6.897903893307167e-05 5.392695241297814e-06 2.1593373923864336e-05 0.008798889100563291 -0.0005955882028363003 0.0004546164269022707 0.0033771236151251102 0.0010423042586051685 -1.8286017303464956e-06 5.355872773425503e-06 5.935416833352227e-06 3.596102789998185e-06 -6.927000377280174e-06 -2.7196149305867676e-06 -2.7220307761400694e-06 -1.7352286128893944e-07 5.044825778083363e-06 -5.104744824181524e-07</row>
        <row>0.0023840674416265406 -0.0001992360289561072 1.3893501406604019e-05 0.0031382376390077303 5.98638661192689e-06 7.694022206773061e-06 8.829594973410364e-06 -0.0007029267848936093 -0.0013569802460731643 0.010902294111567196 -0.000505215747973882 0.005627296833878432 0.00026262788250955673 -5.372529093101637e-07 2.0701708363503457e-06 2.4836851535852086e-06 1.7437636453212558e-06 -3.425631050660936e-06 -1.6688852250568451e-06 -8.067755471745562e-07 -1.4390444796964603e-06 2.828746473740907e-06 -1.0523700319869695e-06</row>
        <row>0.00012916173644727708 5.2025000741311734e-05 -9.634912528924915e-06 5.98638661192689e-06 8.772494706519817 -1.6604895606838515 0.6121150582435559 1.0127342051708167e-05 -0.00026679475358144355 8.653100876574952e-05 0.00018566224403352704 -0.00015145605871740342 4.811480466920913e-05 -0.43577775540727537 1.0765419847686843 1.0710917613806823 0.5900398181657914 -1.2630252813588927 -0.5303842602749371 -0.40460326484091524 0.08562295081263314 0.9519238145938477 -0.05201314211558694</row>
        <row>0.0003530114953473637 -1.8472640798748155e-05 6.897903893307167e-05 7.694022206773061e-06 -1.6604895606838515 14.781384582077658 1.1033354354138325 -0.0002236484716421939 0.00038137953756544506 0.00011586243194045913 -0.0001713850175856438 -0.0001895613189855902 8.466850428223896e-05 -0.4054772011294276 1.1328532705653436 1.2360673249894136 0.8239656483235104 -1.4900871183805755 -0.5024819469099305 -0.6189900354193102 0.04662358278787434 0.9767724263880435 -0.10345732681249055</row>
        <row>5.422033781630066e-05 3.591004209461709e-06 5.392695241297814e-06 8.829594973410364e-06 0.6121150582435559 1.1033354354138325 20.031152703336645 -2.055537895981358e-05 -7.070785264450713e-06 0.00039012494352766495 8.752993180033261e-06 -0.0005110908793152187 1.751942754480282e-05 -0.05689362546388488 0.3070625887157427 0.09581508412910289 0.23859067629811914 -0.3775958013447708 -0.09144361873610268 -0.10371020990353771 -0.22460213780594326 0.28189759414911764 -0.25890470352416745</row>
        <row>-0.01686011784507016 -0.0017957730799965969 2.1593373923864336e-05 -0.0007029267848936093 1.0127342051708167e-05 -0.0002236484716421939 -2.055537895981358e-05 0.08469878175041383 0.023030418372140274 -0.050501492534807214 -0.013288708137325937 0.023176096472095623 -0.009611068363530357 1.010443509619934e-05 -3.566167334883665e-05 -2.1344842059259544e-05 -1.2057881182288214e-05 3.3580592459017196e-05 8.061165890945374e-06 1.1152006514298403e-05 -7.063709133514094e-06 -1.8935367776482765e-05 1.963352582344333e-06</row>
        <row>-0.008553598418741405 -0.00032774397519913783 0.008798889100563291 -0.0013569802460731643 -0.00026679475358144355 0.00038137953756544506 -7.070785264450713e-06 0.023030418372140274 0.7963809924650437 0.20833220079915624 0.03487796742525526 -0.19886363181906894 -0.05607291214981332 -5.897030104936802e-07 -7.484334609082181e-06 1.6324917574422532e-05 -3.4793667980942603e-05 -2.0983546878020773e-05 -1.8681562785305997e-05 -1.7479090813752186e-07 5.134963368263708e-06 1.3876216783774373e-05 6.159560632554448e-07</row>
        <row>0.018193684074417914 0.004209253358559294 -0.0005955882028363003 0.010902294111567196 8.653100876574952e-05 0.00011586243194045913 0.00039012494352766495 -0.050501492534807214 0.20833220079915624 1.1961479649134223 0.005853619101848519 -0.11174161952289631 -0.20916331504683505 -1.0047775871738417e-05 3.3907992180575504e-05 5.601308912252511e-05 8.258116264760051e-06 -0.00011843938307312336 -3.587369233098198e-05 -1.1490312101229157e-05 1.8360108199295992e-06 5.872983625292072e-05 -4.040597824761291e-06</row>
        <row>-0.018942157651436406 0.0010955250576858283 0.0004546164269022707 -0.000505215747973882 0.00018566224403352704 -0.0001713850175856438 8.752993180033261e-06 -0.013288708137325937 0.03487796742525526 0.005853619101848519 0.19269990555699512 -0.03242135011087762 -0.03677280245023601 -3.3409744682898987e-06 1.1830378974034583e-05 4.315114317709499e-06 5.003814633597999e-06 -8.400208789781851e-06 1.0815831714408925e-06 -1.549495421165059e-05 3.785564217776625e-06 3.1259657974606645e-06 -7.754366573500949e-07</row>
        <row>0.0013113593374965173 -0.0035471379153101043 0.0033771236151251102 0.005627296833878432 -0.00015145605871740342 -0.0001895613189855902 -0.0005110908793152187 0.023176096472095623 -0.19886363181906894 -0.11174161952289631 -0.03242135011087762 1.1602593832768198 -0.010288496181404098 1.6063970158518196e-05 -5.180619305679921e-05 -0.00011249997360438871 -2.2668510683792045e-05 0.00011478357249330477 7.81314958100188e-05 1.954458626667002e-05 -5.0352866009861195e-05 -0.00010037279747451006 1.5120174884957226e-06</row>
        <row>-0.02293556269948639 0.0002858544946753307 0.0010423042586051685 0.00026262788250955673 4.811480466920913e-05 8.466850428223896e-05 1.751942754480282e-05 -0.009611068363530357 -0.05607291214981332 -0.20916331504683505 -0.03677280245023601 -0.010288496181404098 0.3154206876598904 -5.655004738977242e-06 1.87584344084318e-05 9.843442116463003e-06 1.383850863403088e-05 -2.7669273652699386e-06 3.1284014754866786e-07 -5.146066702847629e-06 2.84347660651441e-07 -6.494398488581959e-06 -1.7824938279226643e-06</row>
        <row>-2.0201160966091593e-05 -2.1098758749177766e-06 -1.8286017303464956e-06 -5.372529093101637e-07 -0.43577775540727537 -0.4054772011294276 -0.05689362546388488 1.010443509619934e-05 -5.897030104936802e-07 -1.0047775871738417e-05 -3.3409744682898987e-06 1.6063970158518196e-05 -5.655004738977242e-06 0.0480130365497511 -0.1018422493427499 -0.11411405239696656 -0.06168607588737725 0.12578678191381823 0.056946836140687136 0.038193581568249 -0.0017950791626858591 -0.09640507384687817 0.004830962162492865</row>
        <row>6.469387307408788e-05 6.663243765262383e-06 5.355872773425503e-06 2.0701708363503457e-06 1.0765419847686843 1.1328532705653436 0.3070625887157427 -3.566167334883665e-05 -7.484334609082181e-06 3.3907992180575504e-05 1.1830378974034583e-05 -5.180619305679921e-05 1.87584344084318e-05 -0.1018422493427499 0.6216130462888798 0.7479447598838477 0.30597089364261004 -0.7383359264708855 -0.5508132540360812 -0.1314314912765632 -0.06782943680533671 0.4245631555932312 -0.029093965590975344</row>
        <row>6.089289992623265e-05 5.584777454551428e-06 5.935416833352227e-06 2.4836851535852086e-06 1.0710917613806823 1.2360673249894136 0.09581508412910289 -2.1344842059259544e-05 1.6324917574422532e-05 5.601308912252511e-05 4.315114317709499e-06 -0.00011249997360438871 9.843442116463003e-06 -0.11411405239696656 0.7479447598838477 6.723331478903911 0.777207860146573 -4.610413218979275 -5.684015939941559 -0.1429624571290442 -2.5206036207092724 3.4767998656885712 -0.0860045565820874</row>
        <row>3.815266304611568e-05 2.9308015533516605e-06 3.596102789998185e-06 1.7437636453212558e-06 0.5900398181657914 0.8239656483235104 0.23859067629811914 -1.2057881182288214e-05 -3.4793667980942603e-05 8.258116264760051e-06 5.003814633597999e-06 -2.2668510683792045e-05 1.383850863403088e-05 -0.06168607588737725 0.30597089364261004 0.777207860146573 0.40562698979851997 -0.582509470167368 -0.6314383099041965 -0.07807355559423376 -0.24072709066153816 0.4439126498728099 -0.0230944822570415</row>
        <row>-7.477004703047027e-05 -7.377782826661731e-06 -6.927000377280174e-06 -3.425631050660936e-06 -1.2630252813588927 -1.4900871183805755 -0.3775958013447708 3.3580592459017196e-05 -2.0983546878020773e-05 -0.00011843938307312336 -8.400208789781851e-06 0.00011478357249330477 -2.7669273652699386e-06 0.12578678191381823 -0.7383359264708855 -4.610413218979275 -0.582509470167368 3.959745141179881 3.9675589707066226 0.16692521315132466 1.6308600591644793 -2.5873570455300414 0.07556213669193355</row>
        <row>-2.7056777805244165e-05 -2.5411959215780947e-06 -2.7196149305867676e-06 -1.6688852250568451e-06 -0.5303842602749371 -0.5024819469099305 -0.09144361873610268 8.061165890945374e-06 -1.8681562785305997e-05 -3.587369233098198e-05 1.0815831714408925e-06 7.81314958100188e-05 3.1284014754866786e-07 0.056946836140687136 -0.5508132540360812 -5.684015939941559 -0.6314383099041965 3.9675589707066226 5.200950399104237 0.07346834958428311 2.1673301810305574 -2.88619487653101 0.04807915625227402</row>
        <row>-2.1607380338544765e-05 -2.3357071342517668e-06 -2.7220307761400694e-06 -8.067755471745562e-07 -0.40460326484091524 -0.6189900354193102 -0.10371020990353771 1.1152006514298403e-05 -1.7479090813752186e-07 -1.1490312101229157e-05 -1.549495421165059e-05 1.954458626667002e-05 -5.146066702847629e-06 0.038193581568249 -0.1314314912765632 -0.1429624571290442 -0.07807355559423376 0.16692521315132466 0.07346834958428311 0.08630574088712716 -0.004452247596902249 -0.11673852061792712 0.00973237197002024</row>
        <row>3.0109993793500207e-06 1.098135488275811e-06 -1.7352286128893944e-07 -1.4390444796964603e-06 0.08562295081263314 0.04662358278787434 -0.22460213780594326 -7.063709133514094e-06 5.134963368263708e-06 1.836010819929599e-06 3.7855642177766254e-06 -5.0352866009861195e-05 2.84347660651441e-07 -0.0017950791626858591 -0.06782943680533671 -2.5206036207092724 -0.24072709066153816 1.6308600591644793 2.1673301810305574 -0.004452247596902249 1.4117022616834431 -1.3773872245241017 0.024282091486862934</row>
        <row>5.7698716487715283e-05 5.0882436061895e-06 5.044825778083363e-06 2.828746473740907e-06 0.9519238145938477 0.9767724263880435 0.28189759414911764 -1.8935367776482765e-05 1.3876216783774373e-05 5.872983625292072e-05 3.1259657974606645e-06 -0.00010037279747451006 -6.494398488581959e-06 -0.09640507384687817 0.4245631555932312 3.4767998656885712 0.4439126498728099 -2.5873570455300414 -2.88619487653101 -0.11673852061792712 -1.3773872245241017 2.265975280310714 -0.06669779454410527</row>
        <row>-5.171399042413431e-06 -3.104005399672422e-07 -5.104744824181524e-07 -1.0523700319869695e-06 -0.05201314211558694 -0.10345732681249055 -0.25890470352416745 1.963352582344333e-06 6.159560632554448e-07 -4.040597824761291e-06 -7.754366573500949e-07 1.5120174884957226e-06 -1.7824938279226643e-06 0.004830962162492865 -0.029093965590975344 -0.0860045565820874 -0.0230944822570415 0.07556213669193355 0.04807915625227402 0.00973237197002024 0.024282091486862934 -0.06669779454410527 0.06743563382730693</row>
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
        <position-residual position="D023" samples="90" mean="-10.882739089196548" rms="11.477217684064358" flagged="false"/>
        <position-residual position="D024" samples="90" mean="10.992363436846063" rms="11.5253517911701" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.7599449794506654" rms="4.0557661909641345" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.6701266464660875" rms="3.8479817305369663" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-5.139604966447223" rms="6.1020798733417045" flagged="false"/>
        <position-residual position="D028" samples="300" mean="4.857422873436008" rms="6.045907791588432" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-8.054059820133261" rms="8.797227716871562" flagged="false"/>
        <position-residual position="D030" samples="150" mean="8.804316703346558" rms="9.520821300153335" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.15159100620076" rms="9.951976159651563" flagged="false"/>
        <position-residual position="D032" samples="90" mean="8.316271144663915" rms="8.973459431838306" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.8821632875331478" rms="3.5835590899826517" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.998118000494415" rms="3.6775366482062055" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.73183101228755" rms="4.506454515246107" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.4751227191824583" rms="4.551679100097915" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.992714169859241" rms="6.234291129838436" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.249101564613397" rms="6.404933585236047" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.74321411522746" rms="10.450832498391415" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.156075239228613" rms="10.715843097657705" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.059968403138427" rms="3.613823634967853" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.289753127422328" rms="3.7815098370904296" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.635169249930499" rms="5.064154615101018" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.4012188076977736" rms="4.981819161009507" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.687795569808458" rms="7.585967580835314" flagged="false"/>
        <position-residual position="D046" samples="150" mean="6.690405607248792" rms="7.5998885200880615" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.629560618615528" rms="10.326686732215256" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.971178212811566" rms="9.731879087210586" flagged="false"/>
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
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="4.4641499800900635e-07" sigma="4.819975545359107e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000913048805656e-06" sigma="1.515053276659155e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="0.00010278542998687357" sigma="1.096406619409864e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552489934778394" sigma="6.0699086430364176e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="1.3140761525666736e-08" sigma="8.327838132071288e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.1763793943984647e-09" sigma="1.0061956749607382e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.3318690746757937e-09" sigma="9.426886023941748e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.1022848579050315" noise-sigma="3.5677372612058558" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="2.1956307129929953e-110" adequacy-chi2="22.59307918037111" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
        <row>0.07342330380260917 0.004557691216590239 0.0010627641062486174 0.0019217492312739073 -0.00019267561756585214 0.00014173888367125038 -0.00013457380512818878 -0.0189805612506548 0.005453764689740485 0.026196874214931273 -0.01879074120915837 -0.0023066745601701493 -0.02197297231996807 -4.290395213192388e-05 -1.3740002195279422e-05 9.732123546147876e-05 0.00013771435266346686 -0.00015762727672576906 -6.566219369368663e-05 -1.3432657211755452e-05 -4.965806819231426e-05 0.0001440928841386857 7.131799353328598e-07</row>
        <row>0.004557691216590239 0.002721930789549311 -5.985544818443406e-06 -0.0002658964478636088 1.2447110568838403e-05 1.4545833541506323e-05 2.3185465160865615e-05 0.001384121028935663 0.0013463539786731167 0.0048610728951508685 0.0020786412684292857 -0.0037837764092037004 -0.0011633227835442404 -5.662185483177554e-06 -1.5489393383052746e-06 1.1365528785538587e-05 1.457804151268229e-05 -1.7180314487210272e-05 -8.51801348099275e-06 -1.3642208915895621e-06 -5.977655431744566e-06 1.6452848490227448e-05 -1.273061247699349e-08</row>
        <row>0.0010627641062486174 -5.985544818443406e-06 0.0026741422170761683 3.137484259909228e-08 -1.1915527970722506e-06 1.165547484969896e-05 4.268915696251681e-06 -0.0002638104158741281 0.00837312616017695 -0.0013463715291738025 0.00039987508011780036 0.0035420170466525483 0.00033819326581568666 -1.2877042728004472e-06 -1.3199608212983525e-06 3.715902292727181e-06 4.323785556931874e-06 -6.0390603320121244e-06 -2.3989190289642945e-06 -1.2225752519292981e-06 -1.6400026618374032e-06 4.005312923365983e-06 -1.2444351968046236e-07</row>
        <row>0.0019217492312739073 -0.0002658964478636088 3.137484259909225e-08 0.0023018052012455594 2.784732362349822e-05 8.796885282424296e-06 5.726098626899914e-05 -0.0011104349621180512 -0.0016931649728072465 0.008718826689381336 -5.734731563727079e-05 0.0041115636195752795 -0.00037801339535347713 -2.4521914338525456e-06 -6.771040143729039e-07 4.722067874240248e-06 8.186105740010888e-06 -1.0011787008653467e-05 -4.255437592523492e-06 -8.098636854061502e-07 -3.6573704895297826e-06 8.35754397025668e-06 -8.909805868436662e-07</row>
        <row>-0.00019267561756585214 1.2447110568838403e-05 -1.1915527970722506e-06 2.784732362349822e-05 6.301995915628803 -0.8465373356129541 5.442603818663937 -5.892889967587905e-05 -7.343372555616807e-06 -0.00015773194074337533 -7.1522170040832965e-06 3.7987620659293756e-05 -0.00017277904544230318 0.06618642871017004 0.08017975658082832 -0.4234668954925328 -0.9008069103049045 0.8355881094613069 0.15307636857852802 0.08181864343026132 0.31529779341744707 -0.754734378595701 0.05212955591082862</row>
        <row>0.00014173888367125038 1.4545833541506323e-05 1.165547484969896e-05 8.796885282424296e-06 -0.8465373356129541 20.433539962004453 0.05185988137259759 1.2959471278014456e-05 -0.0002574960523025032 -8.702970086577947e-06 -4.2998369336914304e-07 -0.00045177309664210446 2.6329510408106522e-05 -0.3345243878021811 -0.2686831647489453 0.7423056051336057 1.0848230699393067 -1.2209606941620426 -0.494563123284925 -0.2918515983885481 -0.39869472807426315 0.9446493367979776 -0.004272045494099564</row>
        <row>-0.00013457380512818878 2.3185465160865615e-05 4.268915696251681e-06 5.726098626899914e-05 5.442603818663937 0.05185988137259759 10.08759582013247 -8.89152069472932e-05 -2.6381657324043504e-06 -0.00022458972988993376 -1.916690555947678e-05 2.0264956324354763e-05 -0.00020242025799135406 0.019042866524818246 -0.004666927794623404 -0.1403625899941937 0.1320192839878148 -0.08783769124888234 0.036396549283542835 -0.004054722085359215 -0.20908881832099144 0.08341049370929189 -0.17798831945284432</row>
        <row>-0.0189805612506548 0.001384121028935663 -0.0002638104158741281 -0.0011104349621180512 -5.892889967587905e-05 1.2959471278014456e-05 -8.89152069472932e-05 0.2580101721218869 -0.05073298294004106 -0.17866373659877907 -0.07503776255085853 0.10295003446115845 -0.011237872422667943 -1.5014009566490731e-05 1.8798919139997623e-06 -1.9674562275602305e-06 1.1143431479218921e-05 -1.3800104146502882e-05 6.033757935518615e-06 -1.2327143360278468e-06 2.6229631512422328e-06 4.2078250188484395e-06 8.673033917847873e-07</row>
        <row>0.005453764689740485 0.0013463539786731167 0.00837312616017695 -0.0016931649728072465 -7.343372555616807e-06 -0.0002574960523025032 -2.6381657324043504e-06 -0.05073298294004106 0.6705625738004449 0.1541859154838909 0.002381563026001662 -0.24325442827928676 -0.024653544691622994 -9.849634942538825e-07 -4.5429947493240355e-05 1.5303000441204082e-05 1.0711294041102418e-05 -4.854433473171304e-05 -2.7857687053630024e-05 -3.545986374999468e-06 -5.576356524880524e-06 3.059044202689512e-05 1.962314020672154e-06</row>
        <row>0.026196874214931273 0.0048610728951508685 -0.0013463715291738025 0.008718826689381336 -0.00015773194074337533 -8.702970086577947e-06 -0.00022458972988993376 -0.17866373659877907 0.1541859154838909 1.1087612306172354 0.023067681413071632 -0.21364735790549702 -0.15489611353099406 6.423016640255336e-06 -1.027743761012719e-05 -2.3340984571443326e-05 -3.6589484502681524e-06 -1.9797369067359167e-05 -8.132088634306004e-05 9.373762205845973e-07 -1.607852899113117e-05 3.7209517903925755e-05 3.998708644909443e-06</row>
        <row>-0.01879074120915837 0.0020786412684292857 0.00039987508011780036 -5.734731563727079e-05 -7.1522170040832965e-06 -4.299836933691431e-07 -1.916690555947678e-05 -0.07503776255085853 0.002381563026001662 0.023067681413071632 0.27015536202925955 -0.06907152693718668 -0.02926501167627083 2.0152001080926368e-06 9.639093385615508e-08 -2.977366545362076e-06 -1.5377438867457114e-05 1.1001944316172199e-05 5.149523975991109e-06 1.118366710487033e-07 -1.1873956104324328e-05 -3.755372800333509e-06 1.1898991008672533e-06</row>
        <row>-0.0023066745601701493 -0.0037837764092037004 0.0035420170466525483 0.0041115636195752795 3.7987620659293756e-05 -0.00045177309664210446 2.0264956324354763e-05 0.10295003446115845 -0.24325442827928676 -0.21364735790549702 -0.06907152693718668 1.1510006046443682 -0.007973755438162727 1.2237671928083587e-05 1.694496748648854e-05 -7.343644931255413e-05 -4.5756605216509714e-05 3.833071475975655e-05 8.234636262082066e-05 2.862055634637759e-06 2.463504848851049e-05 -0.00015215359690378321 3.203948168499501e-07</row>
        <row>-0.02197297231996807 -0.0011633227835442404 0.00033819326581568666 -0.00037801339535347713 -0.00017277904544230318 2.6329510408106522e-05 -0.00020242025799135406 -0.011237872422667943 -0.024653544691622994 -0.15489611353099406 -0.02926501167627083 -0.007973755438162727 0.22412552875616426 -7.430202699313007e-06 -7.475173535221741e-07 2.0282986563818798e-05 2.8009441980630015e-05 -2.0577959820541205e-05 -1.2397130628910709e-05 -2.5820986475096734e-06 -1.0253298732061193e-05 2.1348952435583644e-05 -1.2446630998547703e-05</row>
        <row>-4.290395213192388e-05 -5.662185483177554e-06 -1.2877042728004472e-06 -2.4521914338525456e-06 0.06618642871017004 -0.3345243878021811 0.019042866524818246 -1.5014009566490731e-05 -9.849634942538825e-07 6.423016640255336e-06 2.0152001080926368e-06 1.2237671928083587e-05 -7.430202699313007e-06 0.15941642929920466 0.031559952446067234 -0.3033359354791538 -0.3532233509174196 0.41873565985020095 0.20854776523805618 0.031440965953414265 0.1555858913613252 -0.387215586630494 -0.0021431851839559795</row>
        <row>-1.3740002195279422e-05 -1.5489393383052746e-06 -1.3199608212983525e-06 -6.771040143729039e-07 0.08017975658082832 -0.2686831647489453 -0.004666927794623404 1.8798919139997623e-06 -4.5429947493240355e-05 -1.027743761012719e-05 9.639093385615508e-08 1.694496748648854e-05 -7.475173535221741e-07 0.031559952446067234 0.2513482431047321 0.155441090651584 -0.10244952855460408 -0.11013363751311821 -0.1788804239189989 -0.012005488761259215 0.03761393198002264 -0.048709055478025946 0.00039611062571672466</row>
        <row>9.732123546147876e-05 1.1365528785538587e-05 3.715902292727181e-06 4.722067874240248e-06 -0.4234668954925328 0.7423056051336057 -0.1403625899941937 -1.9674562275602305e-06 1.5303000441204082e-05 -2.3340984571443326e-05 -2.977366545362076e-06 -7.343644931255413e-05 2.0282986563818798e-05 -0.3033359354791538 0.155441090651584 5.467801689476236 1.145318964457887 -3.8829915585863253 -4.549351250115149 -0.1102203563555022 -2.2090349095462796 3.329629253658986 -0.03692620755988671</row>
        <row>0.00013771435266346686 1.457804151268229e-05 4.323785556931874e-06 8.186105740010888e-06 -0.9008069103049045 1.0848230699393067 0.1320192839878148 1.1143431479218921e-05 1.0711294041102418e-05 -3.6589484502681524e-06 -1.5377438867457114e-05 -4.5756605216509714e-05 2.8009441980630015e-05 -0.3532233509174196 -0.10244952855460408 1.145318964457887 1.288278347347814 -1.4191951828715574 -0.8707911444533268 -0.10270419259662299 -0.6173753570739694 1.3165984683722276 -0.012840265783062112</row>
        <row>-0.00015762727672576906 -1.7180314487210272e-05 -6.0390603320121244e-06 -1.0011787008653467e-05 0.8355881094613069 -1.2209606941620426 -0.08783769124888235 -1.3800104146502882e-05 -4.854433473171303e-05 -1.9797369067359167e-05 1.1001944316172199e-05 3.833071475975655e-05 -2.0577959820541205e-05 0.41873565985020095 -0.11013363751311821 -3.8829915585863253 -1.4191951828715574 3.8752996028640796 3.2452796074383348 0.1554990224725417 1.578892746933577 -2.979062153395157 0.03439965457569851</row>
        <row>-6.566219369368663e-05 -8.51801348099275e-06 -2.3989190289642945e-06 -4.255437592523492e-06 0.15307636857852802 -0.494563123284925 0.03639654928354283 6.033757935518615e-06 -2.7857687053630024e-05 -8.132088634306004e-05 5.149523975991109e-06 8.234636262082066e-05 -1.2397130628910709e-05 0.20854776523805618 -0.1788804239189989 -4.549351250115149 -0.8707911444533268 3.2452796074383348 4.079329509902609 0.08655332091031852 1.787969513744386 -2.7154528639201048 0.02236637543951354</row>
        <row>-1.3432657211755452e-05 -1.3642208915895621e-06 -1.2225752519292981e-06 -8.098636854061502e-07 0.08181864343026132 -0.2918515983885481 -0.004054722085359215 -1.2327143360278468e-06 -3.545986374999468e-06 9.373762205845973e-07 1.118366710487033e-07 2.862055634637759e-06 -2.5820986475096734e-06 0.031440965953414265 -0.012005488761259215 -0.1102203563555022 -0.10270419259662299 0.1554990224725417 0.08655332091031852 0.07013646803224327 0.03760310956536318 -0.12664994478762187 0.0003382019620792818</row>
        <row>-4.965806819231426e-05 -5.977655431744566e-06 -1.6400026618374032e-06 -3.6573704895297826e-06 0.31529779341744707 -0.39869472807426315 -0.20908881832099144 2.6229631512422328e-06 -5.576356524880524e-06 -1.607852899113117e-05 -1.1873956104324328e-05 2.463504848851049e-05 -1.0253298732061193e-05 0.1555858913613252 0.03761393198002264 -2.2090349095462796 -0.6173753570739694 1.578892746933577 1.787969513744386 0.03760310956536318 1.2960685823534344 -1.5412310630756496 0.021708674088062044</row>
        <row>0.0001440928841386857 1.6452848490227448e-05 4.005312923365983e-06 8.35754397025668e-06 -0.754734378595701 0.9446493367979776 0.08341049370929189 4.2078250188484395e-06 3.059044202689512e-05 3.7209517903925755e-05 -3.755372800333509e-06 -0.00015215359690378321 2.1348952435583644e-05 -0.387215586630494 -0.048709055478025946 3.329629253658986 1.3165984683722276 -2.979062153395157 -2.7154528639201048 -0.12664994478762187 -1.5412310630756496 2.891107718661975 -0.03402619973096685</row>
        <row>7.131799353328598e-07 -1.273061247699349e-08 -1.2444351968046236e-07 -8.909805868436662e-07 0.05212955591082862 -0.004272045494099564 -0.17798831945284432 8.673033917847873e-07 1.962314020672154e-06 3.998708644909443e-06 1.1898991008672533e-06 3.203948168499501e-07 -1.2446630998547703e-05 -0.0021431851839559795 0.00039611062571672466 -0.03692620755988671 -0.012840265783062112 0.03439965457569851 0.02236637543951354 0.0003382019620792818 0.021708674088062044 -0.03402619973096685 0.04489052031170503</row>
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
        <position-residual position="D023" samples="90" mean="-10.142559743697802" rms="10.753295143464458" flagged="false"/>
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
        <physical-parameter name="mu" value="-4.7197835527787396e-07" sigma="5.419111266361329e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9999130131717603e-06" sigma="1.4942405218349588e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57067975724773" sigma="1.1071393539851908e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554025292247761" sigma="3.119117231916675e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-2.4314527682473684e-08" sigma="9.361514304813693e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="3.27067929548817e-09" sigma="1.0503400094587584e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.4241678961555209e-08" sigma="1.0484702214952592e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.011496300686348" noise-sigma="3.5221351296824897" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.2977898095603672e-107" adequacy-chi2="19.170294399402145" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
        <row>0.05839423668983942 0.0008960929369538866 0.0016574340746768814 0.0018201726258610538 8.051604568262348e-05 -0.00020787441594565228 0.00012005371539081123 -0.018098005391185563 0.023029698163591517 0.01597731491563357 -0.019546783232258762 -0.0034327925440137985 -0.021931068702165414 -1.5301230410836205e-05 -6.972225652911282e-05 5.630762476881801e-05 3.911471881135058e-05 -7.351973978437212e-05 -2.8624489613721554e-05 8.46983162339267e-06 -4.342955373491656e-06 7.750791249359941e-05 -1.1402339967324612e-05</row>
        <row>0.0008960929369538866 0.0012441619579373032 -0.00016948428662751718 -0.0001785016838175838 4.59557027141695e-05 3.0099770925696366e-05 9.700062025985729e-06 -0.002619919566315318 0.005255619872960132 0.006429908607725232 0.0007724454221822 -0.006466423581784772 0.0004972984717134031 -1.6583876235267926e-06 -6.683724486978126e-06 5.4101417358447065e-06 3.238602394018056e-06 -6.708702110118447e-06 -3.1653326511413676e-06 1.016729536700655e-06 -3.977279644713944e-07 7.335195077101873e-06 -8.881348542169917e-07</row>
        <row>0.0016574340746768814 -0.00016948428662751718 0.002184583572754277 3.6457589768315104e-05 2.7224470693276922e-05 5.251724632514453e-05 -3.3414473417992404e-06 -0.0006500361814752302 0.008330434828528946 -0.0030443724024968857 -0.0005279034159081319 0.004283322969452778 0.0008871107664849582 4.0947411624443394e-07 1.1844826797305816e-06 -1.917614942338252e-06 -7.889607410772629e-07 2.4671147800477632e-06 1.1719373356770882e-06 -7.537322578988398e-07 3.5669460179952145e-07 -3.1754593679747304e-06 3.186025713291305e-07</row>
        <row>0.0018201726258610538 -0.0001785016838175838 3.6457589768315104e-05 0.0030269644595018216 8.542249115429818e-06 -2.445013979338543e-07 1.1785334009573566e-05 -8.325182213542217e-05 -0.0019216277096481614 0.007563015006522314 -0.0001790768290825407 0.004927990405733704 0.000493339879315913 -5.411347544135194e-07 -3.0710587201647923e-06 1.7479473986643896e-06 1.8780651692783757e-06 -2.7581272032733045e-06 -8.24070888626897e-07 4.3124592449007133e-07 -7.658966283578348e-07 3.2766060850062456e-06 -1.342154095593042e-06</row>
        <row>8.051604568262348e-05 4.59557027141695e-05 2.7224470693276922e-05 8.542249115429818e-06 7.600280983436429 4.179178425386407 1.6181718928665931 4.541699444370469e-06 0.0002168501896416456 1.2478608531389661e-05 0.00014296956593550008 -1.6272412795190164e-07 5.748258182265752e-05 -0.3252559233665475 -1.0481286940914538 0.9221144019971806 0.5107102036873772 -1.1917478930785044 -0.5530949741954345 0.168303907339176 -0.032514930409033985 1.2826328293500768 -0.14720350610531913</row>
        <row>-0.00020787441594565228 3.0099770925696366e-05 5.251724632514453e-05 -2.445013979338543e-07 4.179178425386407 10.846960832949517 -1.1938276726114392 0.0001228980377726067 0.0002658017169259168 2.499327380812e-06 0.0001032720474872036 -5.2607461890791375e-06 -6.070526051079334e-05 0.16753152782298014 0.5203057608625964 -0.5832427583014961 -0.3650053572507133 0.7627709486683037 0.3184314378893499 -0.24770498592077386 0.046721713061662506 -0.9636765807819766 0.11365213437914831</row>
        <row>0.00012005371539081123 9.700062025985729e-06 -3.3414473417992404e-06 1.1785334009573566e-05 1.6181718928665931 -1.1938276726114392 21.139038526674437 -3.838107601866466e-05 1.444216262712133e-05 0.00024211125914302744 3.663782530752942e-05 0.00034214303371613963 5.331846679114109e-05 -0.1520230337331956 -0.8500970042268495 0.5318991459652759 0.5336209231674334 -0.9352430135252685 -0.33694723001612054 0.11338322293027674 -0.28320989515604855 1.0042131120703703 -0.36319199988270673</row>
        <row>-0.018098005391185563 -0.002619919566315318 -0.0006500361814752302 -8.325182213542217e-05 4.541699444370469e-06 0.0001228980377726067 -3.838107601866466e-05 0.0931749166930773 -0.06960170044964978 -0.07288519340315594 -0.01100471735623775 0.0584206561043635 -0.01140835708347493 7.003606734301018e-06 3.0029028283469398e-05 -1.92104330550116e-05 -1.418798709937512e-05 2.1586217689578904e-05 1.0290759907566935e-05 -4.773777395269377e-06 2.782115822744884e-06 -2.6102177985829893e-05 3.661689849570036e-06</row>
        <row>0.023029698163591517 0.005255619872960132 0.008330434828528946 -0.0019216277096481614 0.0002168501896416456 0.0002658017169259168 1.444216262712133e-05 -0.06960170044964978 0.7908729495043041 0.22877982677270772 -0.05958803800897458 -0.1727023977996728 -0.05686838210599666 -2.695602959688994e-06 -2.5238643407084936e-05 1.1574793783305646e-05 2.659149455710049e-05 -9.430656417779828e-06 -6.709176179912211e-06 1.6696777834487296e-07 -4.561783860093794e-06 1.3794301962026728e-05 -1.2472188116269524e-06</row>
        <row>0.01597731491563357 0.006429908607725232 -0.0030443724024968857 0.007563015006522314 1.2478608531389661e-05 2.499327380812e-06 0.00024211125914302744 -0.07288519340315594 0.22877982677270772 1.157547890715648 0.009475294228465353 -0.3928733445914885 -0.16849036390594266 -1.4487904219406615e-06 -5.435880095969816e-06 5.509000095412248e-06 3.51006356685197e-06 2.5262411725433674e-05 -1.3395611652263236e-05 1.4145140223217559e-06 -1.5088490553330635e-05 1.276525344542314e-05 -1.2371004734279754e-06</row>
        <row>-0.019546783232258762 0.0007724454221822 -0.0005279034159081319 -0.0001790768290825407 0.00014296956593550008 0.0001032720474872036 3.663782530752942e-05 -0.01100471735623775 -0.05958803800897458 0.009475294228465353 0.19440510290146115 -0.028980238405633445 -0.03518200707324727 -4.540217128151978e-06 -2.050744266838764e-05 1.2215022587156176e-05 8.511167323729007e-06 -1.7192991987202648e-05 -3.697181486808734e-06 1.0456480625499899e-05 -2.3754256089185567e-06 1.9672887310387394e-05 -3.2323744381652227e-06</row>
        <row>-0.0034327925440137985 -0.006466423581784772 0.004283322969452778 0.004927990405733704 -1.6272412795190164e-07 -5.2607461890791375e-06 0.00034214303371613963 0.0584206561043635 -0.1727023977996728 -0.3928733445914885 -0.028980238405633445 1.1721483305254625 -0.0005210302735776137 2.3115071014517468e-07 -8.698604254949799e-07 -4.315867113430574e-06 -2.4565020311176645e-07 -1.8920409263182892e-05 1.4396456824153923e-05 -1.8378420031255762e-06 2.9439545017142424e-05 -1.0958578718357054e-05 -1.2484247302245411e-06</row>
        <row>-0.021931068702165414 0.0004972984717134031 0.0008871107664849582 0.000493339879315913 5.748258182265752e-05 -6.070526051079334e-05 5.331846679114109e-05 -0.01140835708347493 -0.05686838210599666 -0.16849036390594266 -0.03518200707324727 -0.0005210302735776137 0.3064670297310431 -6.795622928365807e-06 -3.039105820032151e-05 2.8517338019892765e-05 1.874322625905386e-05 -3.4958646256341084e-05 -1.732901582374763e-05 2.9632035873694722e-06 -3.907061176257082e-06 3.891136155931082e-05 -5.357657375423593e-06</row>
        <row>-1.5301230410836205e-05 -1.6583876235267926e-06 4.0947411624443394e-07 -5.411347544135194e-07 -0.3252559233665475 0.16753152782298014 -0.1520230337331956 7.003606734301018e-06 -2.695602959688994e-06 -1.4487904219406615e-06 -4.540217128151978e-06 2.3115071014517468e-07 -6.795622928365807e-06 0.03752126380381013 0.09896280970722857 -0.09996815123915198 -0.0542757350191581 0.11898499046492948 0.059061937674754206 -0.015964376709234042 0.009358993335110682 -0.12760171584853872 0.013822161259148057</row>
        <row>-6.972225652911282e-05 -6.683724486978126e-06 1.1844826797305816e-06 -3.0710587201647923e-06 -1.0481286940914538 0.5203057608625964 -0.8500970042268495 3.0029028283469398e-05 -2.5238643407084936e-05 -5.435880095969816e-06 -2.050744266838764e-05 -8.698604254949799e-07 -3.039105820032151e-05 0.09896280970722857 0.7717814862236434 -0.30947254719508505 -0.3749763032844004 0.3585363986660802 0.09514035328704258 -0.07360271077899952 0.11155376462049359 -0.6083229990189667 0.08027975846698392</row>
        <row>5.630762476881801e-05 5.4101417358447065e-06 -1.917614942338252e-06 1.7479473986643896e-06 0.9221144019971806 -0.5832427583014961 0.5318991459652759 -1.92104330550116e-05 1.1574793783305646e-05 5.509000095412248e-06 1.2215022587156176e-05 -4.315867113430574e-06 2.8517338019892765e-05 -0.09996815123915198 -0.30947254719508505 5.412866149281878 0.6501669912637649 -3.505453057067966 -4.384385620512008 0.029051799023529817 -2.2230265070261 3.3327610688602474 -0.12730838661782656</row>
        <row>3.911471881135058e-05 3.238602394018056e-06 -7.889607410772629e-07 1.8780651692783757e-06 0.5107102036873772 -0.3650053572507133 0.5336209231674334 -1.418798709937512e-05 2.659149455710049e-05 3.51006356685197e-06 8.511167323729007e-06 -2.4565020311176645e-07 1.874322625905386e-05 -0.0542757350191581 -0.3749763032844004 0.6501669912637649 0.43045968971831394 -0.4851446320659977 -0.507395114217656 0.034284535791173625 -0.2662306976094911 0.5785582897835321 -0.050984524199158984</row>
        <row>-7.351973978437212e-05 -6.708702110118447e-06 2.4671147800477632e-06 -2.7581272032733045e-06 -1.1917478930785044 0.7627709486683037 -0.9352430135252685 2.1586217689578904e-05 -9.430656417779828e-06 2.5262411725433674e-05 -1.7192991987202648e-05 -1.8920409263182892e-05 -3.4958646256341084e-05 0.11898499046492948 0.3585363986660802 -3.505453057067966 -0.4851446320659977 3.071825023136091 2.8551603791264455 -0.04606475533359725 1.1638856333729655 -2.3554683349528807 0.12823791360687514</row>
        <row>-2.8624489613721554e-05 -3.1653326511413676e-06 1.1719373356770882e-06 -8.24070888626897e-07 -0.5530949741954345 0.3184314378893499 -0.33694723001612054 1.0290759907566935e-05 -6.709176179912211e-06 -1.3395611652263236e-05 -3.697181486808734e-06 1.4396456824153923e-05 -1.732901582374763e-05 0.059061937674754206 0.09514035328704258 -4.384385620512008 -0.507395114217656 2.8551603791264455 3.8905450265613704 -0.004185130496386806 1.849476794636328 -2.673309338100432 0.07128763685092893</row>
        <row>8.46983162339267e-06 1.016729536700655e-06 -7.537322578988398e-07 4.3124592449007133e-07 0.168303907339176 -0.24770498592077386 0.11338322293027674 -4.773777395269377e-06 1.6696777834487296e-07 1.4145140223217559e-06 1.0456480625499899e-05 -1.8378420031255762e-06 2.9632035873694722e-06 -0.015964376709234042 -0.07360271077899952 0.029051799023529817 0.034284535791173625 -0.04606475533359725 -0.004185130496386806 0.05105328182125116 -0.004460824157782881 0.06671596396983469 -0.010786584168960119</row>
        <row>-4.342955373491656e-06 -3.977279644713944e-07 3.5669460179952145e-07 -7.658966283578348e-07 -0.032514930409033985 0.046721713061662506 -0.28320989515604855 2.782115822744884e-06 -4.561783860093794e-06 -1.5088490553330635e-05 -2.3754256089185567e-06 2.9439545017142424e-05 -3.907061176257082e-06 0.009358993335110682 0.11155376462049359 -2.2230265070261 -0.2662306976094911 1.1638856333729655 1.849476794636328 -0.004460824157782881 1.4113087955338466 -1.4240264619945264 0.029655539307929035</row>
        <row>7.750791249359941e-05 7.335195077101873e-06 -3.1754593679747304e-06 3.2766060850062456e-06 1.2826328293500768 -0.9636765807819766 1.0042131120703703 -2.6102177985829893e-05 1.3794301962026728e-05 1.276525344542314e-05 1.9672887310387394e-05 -1.0958578718357054e-05 3.891136155931082e-05 -0.12760171584853872 -0.6083229990189667 3.3327610688602474 0.5785582897835321 -2.3554683349528807 -2.673309338100432 0.06671596396983469 -1.4240264619945264 2.6652299118261653 -0.13496828319237303</row>
        <row>-1.1402339967324612e-05 -8.881348542169917e-07 3.186025713291305e-07 -1.342154095593042e-06 -0.14720350610531913 0.11365213437914831 -0.36319199988270673 3.661689849570036e-06 -1.2472188116269524e-06 -1.2371004734279754e-06 -3.2323744381652227e-06 -1.2484247302245411e-06 -5.357657375423593e-06 0.013822161259148057 0.08027975846698392 -0.12730838661782656 -0.050984524199158984 0.12823791360687514 0.07128763685092893 -0.010786584168960119 0.029655539307929035 -0.13496828319237303 0.07728629306871923</row>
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
        <position-residual position="D033" samples="900" mean="-0.43243133222692975" rms="3.5283043627796307" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.516266073943406" rms="3.619910019604295" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.975986636392527" rms="3.9940003896579594" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.6436585336304574" rms="3.916845659121631" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.605700232813746" rms="6.07803472169732" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.615905863270044" rms="5.89286575787541" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.489370774023826" rms="11.180261015437292" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.874718093096277" rms="10.517387474092468" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.0961857429858064" rms="3.5839908883834606" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.6273372993942434" rms="3.816671042908192" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.9731973488098085" rms="5.057082188412102" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.273818826818385" rms="5.423972685663107" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.284150399238115" rms="8.021838179465778" flagged="false"/>
        <position-residual position="D046" samples="150" mean="7.754232862647115" rms="8.442632801849266" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.000581335531237" rms="9.819005519821804" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.83531206063033" rms="9.523852698545063" flagged="false"/>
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
        <physical-parameter name="mu" value="5.310509749389464e-07" sigma="4.833111934363176e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000546427015878e-06" sigma="1.4808881050633185e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="3.1416753969064146" sigma="1.1261450376656609e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554265263162465" sigma="4.355576441193939e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="1.0645474603054468e-08" sigma="8.274132406260308e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-7.3267337813308425e-09" sigma="9.392512642508381e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-4.999578738132502e-09" sigma="1.0077794866874344e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="4.71238898038469" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="3.9562258180812733" noise-sigma="3.5186187663218207" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="2.1156519648518632e-107" adequacy-chi2="12.870013484460717" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
        <row>0.07445026420367917 0.004192960127600386 0.0015160556021339567 0.0007409143887236753 0.00020116046287690947 1.3775759207083103e-05 0.0002314328383125353 -0.01865038565663687 0.009215884673046083 0.004515771365773145 -0.01876204979639474 -0.0051522054788114315 -0.021256832452811923 1.3354929490873476e-06 -1.955227456278046e-06 2.4353374641528756e-05 -1.2675872073270109e-05 -1.6784876847957318e-05 7.141694122273864e-07 -1.3298896709659619e-06 1.9135949221888122e-05 1.6557818789309768e-05 -1.3490163644294375e-05</row>
        <row>0.004192960127600386 0.00278594087266909 -7.694529005775999e-05 -9.97413639374423e-05 6.55866430085679e-05 7.05799080587318e-07 -5.125852964835611e-05 0.0015522991066142322 0.0012460340415885514 0.004183241190369637 0.0023781786105415556 -0.005638504093481426 -0.0007540132130184995 -9.486910151040201e-07 -3.0559262070342497e-07 2.2102909135554302e-06 -1.2263060639490971e-06 -1.20413744531309e-06 -8.614446778044199e-07 -5.7412780449213285e-08 1.1085873719834469e-06 1.340849535200422e-06 -4.8319800334941e-07</row>
        <row>0.0015160556021339567 -7.694529005775999e-05 0.0027684833159176856 4.846044394245046e-05 5.6885155935482e-06 5.888976684578604e-06 1.8572096821227426e-06 -0.0002729730341632178 0.009627011457025362 -0.002999712942732938 0.00024959981702277987 0.005591990011877222 0.00015511881081348885 2.335277264813662e-08 -9.67594655345126e-07 -3.392479302893115e-07 -3.5515413408724007e-07 5.414656042215189e-07 8.464558356869564e-07 -7.415622621185711e-07 6.66296652840183e-07 -6.369914532870201e-07 -5.5289657804688533e-08</row>
        <row>0.0007409143887236753 -9.97413639374423e-05 4.846044394245046e-05 0.0023849482393156203 -4.2495540793228984e-05 -8.832674976281461e-07 4.800017953315121e-05 -0.000559179946450538 0.00030476300292351044 0.009805296943521833 0.00017166464297306292 0.0042107540972011375 0.00017353934295794558 3.042612091534806e-07 2.1306846299342242e-07 -3.0476853409776258e-06 6.435968687524762e-07 1.0653890372274867e-06 1.5999465650572143e-06 1.214758972496611e-07 -1.6034727314759847e-06 -8.291558708087944e-07 -3.274395731006764e-07</row>
        <row>0.00020116046287690947 6.55866430085679e-05 5.6885155935482e-06 -4.2495540793228984e-05 23.146117612298493 0.6159640075618694 0.6717522886259443 -0.000527229056862716 1.910207630474003e-05 0.0005268869430912458 0.00022079282713400212 -2.5261042965458683e-05 4.780328926100458e-05 -0.16248956532175465 -0.058138405661248976 1.918857541691062 -1.1153683352515624 -1.1777222659366136 -0.3755488269268252 -0.05630345665432657 1.5018538046387604 1.1223154571675353 -0.6225919931245679</row>
        <row>1.3775759207083103e-05 7.05799080587318e-07 5.888976684578604e-06 -8.832674976281461e-07 0.6159640075618694 19.424742831817145 0.3177580003758864 -2.194958079585006e-05 -0.00038227574704975973 8.34316291709884e-06 1.0685934750046218e-05 0.0005703675884771622 1.2083213672834617e-05 0.01836145441035154 -0.173710376991042 0.09472878763082526 -0.026493849113293343 -0.07613303229745294 0.0012576321304601293 -0.19686216821428132 0.06811109975155137 -0.1340403118161335 -0.029489665393982685</row>
        <row>0.0002314328383125353 -5.125852964835611e-05 1.8572096821227426e-06 4.800017953315121e-05 0.6717522886259443 0.3177580003758864 12.860758081661004 -6.797619335765404e-05 3.030400918503844e-06 -0.00021609025641493095 9.878115369932172e-05 5.121627302837532e-06 0.0003753354670579298 0.02911436875947719 -0.029949542622743085 0.5417531332597573 -0.35466332300212444 -0.44735309590850486 -0.05275015727803187 -0.029225038925559648 0.40189709853942257 0.41847957416271087 -0.4402378837919897</row>
        <row>-0.01865038565663687 0.0015522991066142322 -0.0002729730341632178 -0.000559179946450538 -0.000527229056862716 -2.194958079585006e-05 -6.797619335765404e-05 0.25755740725481696 -0.05167730284734082 -0.14453155692224204 -0.07836946220740645 0.11936764535984187 -0.013892226774363534 -1.5149343943907895e-05 5.8073799545536525e-06 -3.139640269107544e-05 2.409289927468274e-05 2.3118978765583682e-05 -1.5606196622773566e-06 2.069793457519929e-06 -3.8843520152571386e-05 -2.6144605328412296e-05 1.6615408194469063e-05</row>
        <row>0.009215884673046083 0.0012460340415885514 0.009627011457025362 0.00030476300292351044 1.910207630474003e-05 -0.00038227574704975973 3.030400918503844e-06 -0.05167730284734082 0.7080925799683504 0.2690509899286708 -0.011269622134556713 -0.10722983429511761 -0.041514803546492916 2.9201586856691183e-06 -5.521271599937924e-05 -1.8272654150757397e-05 6.443949424893177e-07 5.979235666926151e-05 1.9021477874149387e-05 -3.0241129755695044e-06 -1.439552263867718e-06 -1.2064808053289428e-05 -2.8997144753829813e-06</row>
        <row>0.004515771365773145 0.004183241190369637 -0.002999712942732938 0.009805296943521833 0.0005268869430912458 8.34316291709884e-06 -0.00021609025641493095 -0.14453155692224204 0.2690509899286708 1.4859840958360455 0.046557332848944026 -0.41582676271461033 -0.09239442429893867 9.704394920483155e-06 -1.919374398107224e-05 -4.4720857403578514e-05 -1.4440481736559393e-05 1.3123814150498809e-06 6.816543490372957e-05 -6.793334871119812e-07 7.642375780303912e-06 2.154386568248446e-05 -2.1943434479673166e-05</row>
        <row>-0.01876204979639474 0.0023781786105415556 0.00024959981702277987 0.00017166464297306292 0.00022079282713400212 1.0685934750046218e-05 9.878115369932172e-05 -0.07836946220740645 -0.011269622134556713 0.046557332848944026 0.2739661014132839 -0.0693102103693738 -0.03262841785255851 2.426777438005812e-06 -4.0814041090601996e-07 1.7793193789562634e-05 -2.8581972659717325e-05 -8.958090979610521e-06 2.693128673240181e-06 -1.0316607487080015e-06 3.2137799692756426e-05 8.399611488337239e-06 -9.953534159499475e-06</row>
        <row>-0.0051522054788114315 -0.005638504093481426 0.005591990011877222 0.0042107540972011375 -2.5261042965458683e-05 0.0005703675884771622 5.121627302837532e-06 0.11936764535984187 -0.10722983429511761 -0.41582676271461033 -0.0693102103693738 1.2459497169987381 0.0008100493957198151 -4.458105324343222e-06 1.1143151799143798e-05 6.215447638917075e-07 3.2765072423777573e-06 -7.171238118734286e-05 6.902126568743937e-06 3.604152709735057e-07 1.6435964229879333e-07 4.928855876075042e-05 -1.398461958310171e-06</row>
        <row>-0.021256832452811923 -0.0007540132130184995 0.00015511881081348885 0.00017353934295794558 4.780328926100458e-05 1.2083213672834617e-05 0.0003753354670579298 -0.013892226774363534 -0.041514803546492916 -0.09239442429893867 -0.03262841785255851 0.0008100493957198151 0.21980205045163345 8.821900546367483e-07 1.772548054561878e-06 3.610629679629586e-05 -1.1664116209529615e-05 -1.8594679652313126e-05 -2.6775925502712944e-05 -1.1726111482836868e-06 1.9924207369375463e-05 1.3910967101451402e-05 7.518906705972063e-06</row>
        <row>1.3354929490873476e-06 -9.486910151040201e-07 2.335277264813662e-08 3.042612091534806e-07 -0.16248956532175465 0.01836145441035154 0.02911436875947719 -1.5149343943907895e-05 2.9201586856691183e-06 9.704394920483155e-06 2.426777438005812e-06 -4.458105324343222e-06 8.821900546367483e-07 0.0521759233847085 -0.0017640298165110598 -0.06749731892142985 -0.016145818230768206 0.0328626510263161 0.05315092283306705 -0.0019121106586203781 0.03282761905275448 -0.034858962649486555 -0.0031214552267826105</row>
        <row>-1.955227456278046e-06 -3.0559262070342497e-07 -9.67594655345126e-07 2.1306846299342242e-07 -0.058138405661248976 -0.173710376991042 -0.029949542622743085 5.8073799545536525e-06 -5.521271599937924e-05 -1.919374398107224e-05 -4.0814041090601996e-07 1.1143151799143798e-05 1.772548054561878e-06 -0.0017640298165110598 0.24241501178322417 0.21653908400098495 0.0024819503155905803 -0.21843278479645503 -0.22567573329040017 -0.02097523104744426 -0.006462368056884652 0.05311839332986312 0.0027851011680022266</row>
        <row>2.4353374641528756e-05 2.2102909135554302e-06 -3.392479302893115e-07 -3.0476853409776258e-06 1.918857541691062 0.09472878763082526 0.5417531332597573 -3.139640269107544e-05 -1.8272654150757397e-05 -4.4720857403578514e-05 1.7793193789562634e-05 6.215447638917076e-07 3.610629679629586e-05 -0.06749731892142985 0.21653908400098495 7.1545941043018795 0.3303676795695322 -4.5316912641016165 -5.569310372981783 -0.049016325341539387 -2.9377334291261783 3.862520768450704 -0.1013956461834356</row>
        <row>-1.2675872073270109e-05 -1.2263060639490971e-06 -3.5515413408724007e-07 6.435968687524762e-07 -1.1153683352515624 -0.026493849113293343 -0.35466332300212444 2.409289927468274e-05 6.443949424893176e-07 -1.4440481736559393e-05 -2.8581972659717325e-05 3.2765072423777573e-06 -1.1664116209529615e-05 -0.016145818230768206 0.0024819503155905803 0.3303676795695322 0.28732305245861184 -0.15347147552725113 -0.37502063075953534 0.0023262814030887754 -0.3018274417221018 0.1557205779710532 0.03316300211489142</row>
        <row>-1.6784876847957318e-05 -1.20413744531309e-06 5.414656042215189e-07 1.0653890372274867e-06 -1.1777222659366136 -0.07613303229745294 -0.44735309590850486 2.3118978765583682e-05 5.979235666926151e-05 1.3123814150498809e-06 -8.958090979610521e-06 -7.171238118734286e-05 -1.8594679652313126e-05 0.0328626510263161 -0.21843278479645503 -4.5316912641016165 -0.15347147552725113 3.606620903431444 3.7266724262325073 0.04708221398133095 1.6962593754290287 -2.4648175344471417 0.06837700970094675</row>
        <row>7.141694122273864e-07 -8.614446778044199e-07 8.464558356869564e-07 1.5999465650572143e-06 -0.3755488269268252 0.0012576321304601293 -0.05275015727803187 -1.5606196622773566e-06 1.9021477874149387e-05 6.816543490372957e-05 2.693128673240181e-06 6.902126568743937e-06 -2.6775925502712944e-05 0.05315092283306705 -0.22567573329040017 -5.569310372981783 -0.37502063075953534 3.7266724262325073 4.880009643657765 0.039698742824315916 2.440882261910748 -3.066936752773643 0.030648158178057824</row>
        <row>-1.3298896709659619e-06 -5.7412780449213285e-08 -7.415622621185711e-07 1.214758972496611e-07 -0.05630345665432657 -0.19686216821428132 -0.029225038925559648 2.069793457519929e-06 -3.0241129755695044e-06 -6.793334871119812e-07 -1.0316607487080015e-06 3.604152709735057e-07 -1.1726111482836868e-06 -0.0019121106586203781 -0.02097523104744426 -0.049016325341539387 0.0023262814030887754 0.04708221398133095 0.039698742824315916 0.06116096679381725 -0.006505509548804707 -0.024692980430235118 0.002716514679017172</row>
        <row>1.9135949221888122e-05 1.1085873719834469e-06 6.66296652840183e-07 -1.6034727314759847e-06 1.5018538046387604 0.06811109975155137 0.40189709853942257 -3.8843520152571386e-05 -1.439552263867718e-06 7.642375780303912e-06 3.2137799692756426e-05 1.643596422987933e-07 1.9924207369375463e-05 0.03282761905275448 -0.006462368056884652 -2.9377334291261783 -0.3018274417221018 1.6962593754290287 2.440882261910748 -0.006505509548804707 1.9457479052631128 -1.7028141679876474 -0.03603813140553407</row>
        <row>1.6557818789309768e-05 1.340849535200422e-06 -6.369914532870201e-07 -8.291558708087944e-07 1.1223154571675353 -0.1340403118161335 0.41847957416271087 -2.6144605328412296e-05 -1.2064808053289428e-05 2.154386568248446e-05 8.399611488337239e-06 4.928855876075042e-05 1.3910967101451402e-05 -0.034858962649486555 0.05311839332986312 3.862520768450704 0.1557205779710532 -2.4648175344471417 -3.066936752773643 -0.024692980430235118 -1.7028141679876474 2.4813555742514346 -0.06569401957632302</row>
        <row>-1.3490163644294375e-05 -4.8319800334941e-07 -5.5289657804688533e-08 -3.274395731006764e-07 -0.6225919931245679 -0.029489665393982685 -0.4402378837919897 1.6615408194469063e-05 -2.8997144753829813e-06 -2.1943434479673166e-05 -9.953534159499475e-06 -1.398461958310171e-06 7.518906705972063e-06 -0.0031214552267826105 0.0027851011680022266 -0.1013956461834356 0.03316300211489142 0.06837700970094675 0.030648158178057824 0.002716514679017172 -0.03603813140553407 -0.06569401957632302 0.0696868027224063</row>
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
        <position-residual position="D021" samples="150" mean="-5.941891385750054" rms="7.0613299257353015" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.94999420223693" rms="6.7634479587103105" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.222823830060136" rms="10.858857399472072" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.748538416716613" rms="10.338289982642058" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.9976053414999946" rms="3.6141870100393256" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.1269623346122835" rms="3.5861117961929687" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.154753719209509" rms="4.729255514905484" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.2149327407892514" rms="4.626382848772278" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-5.975487191361694" rms="6.989710860092962" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.065940559019168" rms="7.109642626886187" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.730231860886278" rms="10.317357815771887" flagged="false"/>
        <position-residual position="D032" samples="90" mean="10.053928122950026" rms="10.820313068401905" flagged="false"/>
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
        <physical-parameter name="mu" value="-2.9104877213800294e-07" sigma="5.456783406833903e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9998784201795436e-06" sigma="1.582550163278948e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="4.712309280143391" sigma="1.0795798468043998e-05" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552275967190085" sigma="9.02167121833343e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-9.82974486184573e-10" sigma="1.0222251250138796e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.7821898614417367e-08" sigma="1.0253124392841332e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.707898164363048e-09" sigma="1.0388229259183172e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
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
          <canonical-parameter name="mu" value="3.6112350980007245e-07" sigma-noise="8.040670785762696e-08" sigma-stand="2.647697230433566e-10" sigma-total="8.040717752494743e-08" unit="rad/s" sigma-model="7.366152592288169e-11">
            <stand-contributions>1.0501659232047544e-29 1.5302696358584882e-28 2.7250888656911124e-12 5.188702681884395e-27 4.973495165891832e-11 2.4970712957712164e-10 7.258298624248126e-11 2.725088865691112e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9997610141213092e-06" sigma-noise="2.2084241786595055e-13" sigma-stand="1.592166552054618e-11" sigma-total="3.302760187658742e-10" unit="rad/s per reading unit" sigma-model="3.2989195256555504e-10">
            <stand-contributions>5.702697468113179e-36 2.3333926122473618e-34 1.5090478259480116e-11 1.5237663003726318e-33 0.0 4.847646076920956e-12 1.0100601555847708e-15 1.5090478259480115e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.518872505607375e-08" sigma-noise="1.4188601667582768e-08" sigma-stand="5.6670682345658734e-11" sigma-total="1.422498480647689e-08" unit="rad/s/(m/s^2)" sigma-model="1.0151669305726696e-09">
            <stand-contributions>9.207606944119874e-14 8.421833149199672e-12 4.668151406895167e-11 2.0267882561053646e-11 7.1659094288045455e-12 2.00129183822575e-11 8.776153426998151e-12 4.668151406895167e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.1704810933138742e-08" sigma-noise="1.4188601667589043e-08" sigma-stand="3.325244525177408e-11" sigma-total="1.4189838879000635e-08" unit="rad/s/(m/s^2)" sigma-model="1.84402834501511e-10">
            <stand-contributions>2.3849599273678296e-14 3.294972800796132e-28 1.0320191378168523e-11 3.2974799787152975e-27 9.479628985171317e-12 1.9054880585386166e-11 2.3349545884581475e-11 1.0320191378168522e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.3655536810858423e-09" sigma-noise="1.418860166761385e-08" sigma-stand="3.326665376404884e-11" sigma-total="1.4189684242211437e-08" unit="rad/s/(m/s^2)" sigma-model="1.7208992183273365e-10">
            <stand-contributions>4.820027224407566e-15 1.4032141441334974e-28 1.031391758874415e-11 2.2804900322981696e-27 9.479140234498717e-12 1.9059573276210802e-11 2.3368956574486187e-11 1.0313917588744148e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00010418618191154749" sigma-noise="1.3525643942960138e-07" sigma-stand="1.2059648058891225e-05" sigma-total="1.2169872541345469e-05" unit="rad" sigma-model="1.6286166104606536e-06">
            <stand-contributions>3.0612040711689006e-31 6.339628332348809e-33 5.20930905787696e-10 6.26888366486543e-32 0.0 3.6363016670573247e-06 1.1498366023761475e-05 5.2093090578769594e-11</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552908115872578" sigma-noise="1.1043440506464131e-07" sigma-stand="2.9240039896522703e-06" sigma-total="4.1111167910182476e-05" unit="rad" sigma-model="4.100690346575675e-05">
            <stand-contributions>1.162483985138168e-31 1.1268525408391378e-28 2.3570655989184207e-06 2.5653971576453286e-28 0.0 1.7142005086773117e-06 3.571724222657803e-10 2.3570655989184204e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.18933333333333321 0.003553832169508877 0.0016499423157736346 0.004190894668810077 288679.8982241376 -46.53213071177744 408358.8895696188</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.785962024669021e-07" sigma-noise="8.013066150881845e-08" sigma-stand="2.7124900483530217e-10" sigma-total="8.013114913478649e-08" unit="rad/s" sigma-model="6.761507177514074e-11">
            <stand-contributions>7.91442442535056e-30 4.657310695739591e-27 2.856968990706926e-12 4.246930412816813e-27 4.973495165891834e-11 2.567051214696695e-10 7.20880983542851e-11 2.856968990706926e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9996278299308222e-06" sigma-noise="2.1973404108893112e-13" sigma-stand="1.9259385700309757e-11" sigma-total="2.8704434432484437e-10" unit="rad/s per reading unit" sigma-model="2.8639742210480475e-10">
            <stand-contributions>1.1690819380280877e-36 3.627537083336166e-34 1.5089624950916873e-11 1.1743298710265704e-33 0.0 1.1872244411300098e-11 1.104863428068256e-15 1.508962495091687e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-1.0944854423212579e-08" sigma-noise="1.4139890411803695e-08" sigma-stand="5.914512303381556e-11" sigma-total="1.4167146414975886e-08" unit="rad/s/(m/s^2)" sigma-model="8.763780804922692e-10">
            <stand-contributions>2.2301119906459516e-14 8.421833149199672e-12 4.62607191597335e-11 2.026788256105365e-11 7.165170903054073e-12 2.6955527922894123e-11 8.777010084545955e-12 4.62607191597335e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.6508964063213563e-09" sigma-noise="1.413989041181158e-08" sigma-stand="3.767470882568266e-11" sigma-total="1.4140773053923301e-08" unit="rad/s/(m/s^2)" sigma-model="1.5343507042782278e-10">
            <stand-contributions>3.363849100855292e-15 7.779653501888777e-28 1.0216027285261938e-11 2.4814365870612125e-27 9.479396466756097e-12 2.6236209517796485e-11 2.3146817079691088e-11 1.0216027285261936e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-3.0163272131675718e-09" sigma-noise="1.4139890411799362e-08" sigma-stand="3.766456045929926e-11" sigma-total="1.41405492575777e-08" unit="rad/s/(m/s^2)" sigma-model="1.3120148311320642e-10">
            <stand-contributions>6.146036507831625e-15 4.464912870669003e-28 1.0217919548910533e-11 5.923699649630291e-29 9.479931000788025e-12 2.6228012460299576e-11 2.3138526502654067e-11 1.021791954891053e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5706823776886107" sigma-noise="1.3457270463676253e-07" sigma-stand="1.2059309221317259e-05" sigma-total="1.2410826306612059e-05" unit="rad" sigma-model="2.929771476534171e-06">
            <stand-contributions>5.384401183037329e-31 3.707605492226397e-32 5.697455264978716e-10 3.52313756685699e-33 0.0 3.635177776104752e-06 1.1498366018857007e-05 5.697455264978715e-11</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554365287412014" sigma-noise="1.0988746895792751e-07" sigma-stand="8.20531696142469e-06" sigma-total="3.419913116165735e-05" unit="rad" sigma-model="3.320001913431625e-05">
            <stand-contributions>9.25573521554622e-31 1.4788927115688468e-28 2.3568226698471295e-06 3.755879328177915e-29 0.0 7.856021070287283e-06 3.906015410198597e-10 2.3568226698471293e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.25758333333333416 0.003181214326702678 -0.01378837458410983 -0.004963245776785933 288590.192927788 408172.66077915754 -32.628354883269466</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.152808433671577e-07" sigma-noise="7.973222408197594e-08" sigma-stand="2.63146261789868e-10" sigma-total="7.973272502426721e-08" unit="rad/s" sigma-model="1.0313477536225435e-10">
            <stand-contributions>2.100579778926871e-29 4.143416000851567e-27 3.88840252753221e-12 6.474090025486482e-27 4.973495165891834e-11 2.4801163884147913e-10 7.243856573450528e-11 3.8884025275322097e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000443261211864e-06" sigma-noise="2.1819075499600223e-13" sigma-stand="1.5927093766441938e-11" sigma-total="3.8883092962177213e-10" unit="rad/s per reading unit" sigma-model="3.88504532673019e-10">
            <stand-contributions>3.3206226579597414e-36 5.211638659458075e-34 1.5095706997860366e-11 9.70392330342636e-34 0.0 4.849035139179897e-12 7.753252856601732e-16 1.5095706997860363e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.8847584998734435e-08" sigma-noise="1.4069581975064935e-08" sigma-stand="5.646751863698436e-11" sigma-total="1.412030719018023e-08" unit="rad/s/(m/s^2)" sigma-model="1.1944662453675003e-09">
            <stand-contributions>3.840364035473295e-14 8.421833149199675e-12 4.6480097663244745e-11 2.0267882561053652e-11 7.165518203683479e-12 1.9911952849958166e-11 8.77672251344818e-12 4.6480097663244736e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.911606707640702e-09" sigma-noise="1.4069581975122004e-08" sigma-stand="3.317289297820592e-11" sigma-total="1.4072210411955418e-08" unit="rad/s/(m/s^2)" sigma-model="2.69941628579094e-10">
            <stand-contributions>1.6120606361437175e-14 4.7897329704670036e-29 1.0272587109004584e-11 1.8627672366289128e-27 9.479719974494066e-12 1.898653472507799e-11 2.331320807261266e-11 1.0272587109004583e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.1956015146260964e-08" sigma-noise="1.4069581975085517e-08" sigma-stand="3.314922067969173e-11" sigma-total="1.4071778075003142e-08" unit="rad/s/(m/s^2)" sigma-model="2.4637850485821213e-10">
            <stand-contributions>4.4737344829944723e-14 7.548765287050237e-28 1.0286871081685269e-11 2.0216798953006297e-28 9.47934498272331e-12 1.8980045851914155e-11 2.327854794829156e-11 1.0286871081685268e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1416725912190095" sigma-noise="1.335795435977798e-07" sigma-stand="1.2059468533232597e-05" sigma-total="1.2490251246928616e-05" unit="rad" sigma-model="3.2492693660124417e-06">
            <stand-contributions>5.005959726561209e-31 5.128372690684657e-33 3.996881443811302e-10 9.2941016594551e-32 0.0 3.635706216158965e-06 1.1498366034026838e-05 3.996881443811301e-11</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9553680105417663" sigma-noise="1.090712039809731e-07" sigma-stand="2.923679771429077e-06" sigma-total="5.913229143299045e-05" unit="rad" sigma-model="5.905986869425561e-05">
            <stand-contributions>5.10338019016132e-31 2.1255569695039126e-29 2.3569369299454623e-06 2.3589810577304456e-29 0.0 1.713826164496837e-06 2.7402826721243554e-10 2.3569369299454618e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>0.15749999999999886 0.0011935257904892034 0.0005318503672622466 0.006783520191587221 288755.9161953813 32.68724221221346 -408322.06827775977</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.149326798482968e-07" sigma-noise="7.850379129466857e-08" sigma-stand="2.687364386508936e-10" sigma-total="7.850426384251408e-08" unit="rad/s" sigma-model="4.4435849518340406e-11">
            <stand-contributions>8.301792743479233e-30 4.635474679885068e-28 2.3765229314184956e-12 1.0510731851181402e-26 4.973495165891832e-11 2.5399483242480327e-10 7.229542726819351e-11 2.376522931418495e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.999572570465391e-06" sigma-noise="2.1321054647907538e-13" sigma-stand="1.925957874387572e-11" sigma-total="3.0569387343481464e-10" unit="rad/s per reading unit" sigma-model="3.050864917092394e-10">
            <stand-contributions>1.535078845015222e-36 9.04343420550912e-35 1.5089034485196906e-11 1.30291678429631e-33 0.0 1.1873315521663084e-11 7.759947293920682e-16 1.5089034485196906e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="9.69667793232932e-09" sigma-noise="1.385281220572473e-08" sigma-stand="5.930679993243467e-11" sigma-total="1.3884545439668997e-08" unit="rad/s/(m/s^2)" sigma-model="9.363112530771268e-10">
            <stand-contributions>1.9757848656677026e-14 8.421833149199675e-12 4.6413662549382517e-11 2.0267882561053655e-11 7.1660153077671725e-12 2.704518685440741e-11 8.775963275346504e-12 4.641366254938251e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.668450263957983e-09" sigma-noise="1.385281220574027e-08" sigma-stand="3.779319154717246e-11" sigma-total="1.3854083357830296e-08" unit="rad/s/(m/s^2)" sigma-model="1.8382424452838347e-10">
            <stand-contributions>1.5625153357046758e-14 7.161329539463262e-28 1.02592583605001e-11 7.44305812765552e-28 9.479156822051164e-12 2.6314767226246376e-11 2.323141814480371e-11 1.02592583605001e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.162936138516421e-09" sigma-noise="1.3852812205744064e-08" sigma-stand="3.779751996935028e-11" sigma-total="1.3854076076835704e-08" unit="rad/s/(m/s^2)" sigma-model="1.8327379142640892e-10">
            <stand-contributions>1.2557533657954785e-14 4.051699021563673e-28 1.0256521643508885e-11 9.022176203476624e-29 9.479532360587728e-12 2.631719526754747e-11 2.323677815511705e-11 1.0256521643508883e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="4.712308927787287" sigma-noise="1.3059648502639418e-07" sigma-stand="1.2059696691233002e-05" sigma-total="1.2066554924198025e-05" unit="rad" sigma-model="3.852376049273687e-07">
            <stand-contributions>5.121745458849078e-32 4.7293925073415574e-32 4.0026298530238345e-10 3.719609769888503e-32 0.0 3.636462934126873e-06 1.1498366033982613e-05 4.002629853023834e-11</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552699051007358" sigma-noise="1.0662806123083175e-07" sigma-stand="8.203878618153194e-06" sigma-total="4.282548002924103e-05" unit="rad" sigma-model="4.20322108127813e-05">
            <stand-contributions>1.1439106712521739e-30 2.4173777624714154e-29 2.357100441155476e-06 1.979081988174577e-28 0.0 7.854434581271956e-06 2.74441407533866e-10 2.3571004411554756e-07</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.006667034282854103"/>
      <normalised-error channel="G1" parameter="beta" value="0.6602223545111156"/>
      <normalised-error channel="G1" parameter="tau" value="0.0011764706943280605"/>
      <normalised-error channel="G1" parameter="rho" value="0.0011764645412602978"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.0011764645440239638"/>
      <normalised-error channel="G1" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.24261940879637162"/>
      <normalised-error channel="G2" parameter="mu" value="0.006644147560453448"/>
      <normalised-error channel="G2" parameter="beta" value="0.7986556627822199"/>
      <normalised-error channel="G2" parameter="tau" value="0.001172432627107073"/>
      <normalised-error channel="G2" parameter="rho" value="0.0011724265322427296"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.0011724265300000138"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.9999712725166232"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.6804126153371571"/>
      <normalised-error channel="G3" parameter="mu" value="0.00661110868357987"/>
      <normalised-error channel="G3" parameter="beta" value="0.6602206449185086"/>
      <normalised-error channel="G3" parameter="tau" value="0.001166602075743468"/>
      <normalised-error channel="G3" parameter="rho" value="0.0011665959227882463"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.0011665959181590205"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.999983565701002"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.24258830497256992"/>
      <normalised-error channel="G4" parameter="mu" value="0.006509254152207068"/>
      <normalised-error channel="G4" parameter="beta" value="0.7986826982763897"/>
      <normalised-error channel="G4" parameter="tau" value="0.0011486295363248588"/>
      <normalised-error channel="G4" parameter="rho" value="0.0011486232846026313"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.001148623285582135"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.9999997735278324"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.680289798462603"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.0003900901154546158" sigma-channel="0.5161071363170961" sigma-noise="0.15527535281058666" total="0.5389593338260169">
        <stand>8.831557611992036e-08 2.3866788954823823e-05 0.0 5.741958361519738e-05 0.00024362773300550872 0.00017203114136513448 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0001304710593200302 0.23598080017500997 0.2850785497789469 0.26708552456673984 0.00018365478639666545 0.00014964773715555213</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.0001994836238536087" sigma-channel="0.5662540614607544" sigma-noise="0.15443319089880647" total="0.5869355265833746">
        <stand>3.9250852679583266e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.00018376293511959566 2.840519002927512e-08 0.0</stand>
        <channel-parameters>0.2709673486131726 0.0002568012236362391 0.26523749264715163 0.2976445040572215 0.2971146450533979 2.1622398434841845e-08 3.9408812752956204e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00039029851460747" sigma-channel="0.5154850158630678" sigma-noise="0.15308884479350324" total="0.5377370624315262">
        <stand>9.71914064498584e-09 2.3856973124312122e-05 0.0 5.742835247215843e-05 0.00024366278413501165 0.0001724025951984615 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012680861945865788 0.2344044102075664 0.26614993245545415 0.28556835909695566 0.00018866329197466563 0.0001074903629936502</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0005592639255062236" sigma-channel="0.5739524435864708" sigma-noise="0.14934059247053816" total="0.5930635150086968">
        <stand>8.71633087917153e-08 8.947412312123196e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305990655448727 1.9418962270732205e-08 0.0</stand>
        <channel-parameters>0.27285575721868177 5.976161078889238e-06 0.28970121220273143 0.2905212986112065 0.2943494820716286 1.4414004891775415e-08 0.0003291222813038071</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.0001767320358753305" sigma-channel="0.516107113023006" sigma-noise="0.15527535281058666" total="0.5389591993255208">
        <stand>8.831557611992036e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381899463e-08 2.64395679159276e-07 2.5041381381899463e-08 0.0</stand>
        <channel-parameters>0.24098777558792148 3.5734844041988418e-06 0.23598080017500997 0.2850785497789469 0.26708552456673984 1.8877036255417576e-08 0.00022156028827647394</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004993858587107336" sigma-channel="0.566254052681899" sigma-noise="0.15443319089880647" total="0.5869356966619921">
        <stand>3.9250852679583266e-08 2.385869542322915e-05 0.0 5.7438404634050903e-05 0.00024367590499443435 0.00035603642133314215 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00013160924826064263 0.26523749264715163 0.2976445040572215 0.2971146450533979 0.00018548925394725778 7.635797861192235e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.761777221555127e-05" sigma-channel="0.5154850186064652" sigma-noise="0.15308884479350324" total="0.5377369290205348">
        <stand>9.71914064498584e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.016146694255683e-08 1.4715530658498546e-07 2.016146694255683e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00025086222688902333 0.2344044102075664 0.26614993245545415 0.28556835909695566 1.5610626538329103e-08 5.5901210122473944e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0005009622282688254" sigma-channel="0.573952437428727" sigma-noise="0.14934059247053816" total="0.5930634569360873">
        <stand>8.71633087917153e-08 2.3869521271319652e-05 0.0 5.743018809580081e-05 0.0002436499803895526 0.0003582799744843751 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013855028385671556 0.28970121220273143 0.2905212986112065 0.2943494820716286 0.00018085271294384023 0.00022222691494491465</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00039032692260165775" sigma-channel="0.5161071363147891" sigma-noise="0.15527535281058666" total="0.538959333995257">
        <stand>8.831557611992036e-08 2.3862066817118552e-05 0.0 5.744410774766515e-05 0.00024362773300550872 0.00017255993272345305 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00013044497555736502 0.23598080017500997 0.2850785497789469 0.26708552456673984 0.00018365478639666545 0.00014966251876124734</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005570917531238416" sigma-channel="0.5662540132299203" sigma-noise="0.15443319089880647" total="0.5869357105351483">
        <stand>3.9250852679583266e-08 8.859802188633969e-07 0.0 0.00017674579166508412 2.8405190029245275e-08 0.0005283099075466887 2.8405190029245275e-08 0.0</stand>
        <channel-parameters>0.2709673486131726 6.446456626999684e-06 0.26523749264715163 0.2976445040572215 0.2971146450533979 2.1622398434819127e-08 0.00011329853117983219</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00039016592785342977" sigma-channel="0.515485015866338" sigma-noise="0.15308884479350324" total="0.5377370623384438">
        <stand>9.71914064498584e-09 2.3860775040100673e-05 0.0 5.7408607455759254e-05 0.00024366278413501165 0.0001721082845852916 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012682914697402533 0.2344044102075664 0.26614993245545415 0.28556835909695566 0.00018866329197466563 0.00010748182638475754</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00020150251954454638" sigma-channel="0.5739524248088624" sigma-noise="0.14934059247053816" total="0.5930632673726216">
        <stand>8.71633087917153e-08 4.684063941224749e-05 0.0 6.186890468424795e-05 1.9418962270702367e-08 0.0001859608834238775 1.9418962270702367e-08 0.0</stand>
        <channel-parameters>0.27285575721868177 0.0002711032759394678 0.28970121220273143 0.2905212986112065 0.2943494820716286 1.4414004891753267e-08 0.00011534858640112546</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.759514961270976e-05" sigma-channel="0.5161071354684573" sigma-noise="0.15527535281058666" total="0.5389591974286327">
        <stand>8.831557611992036e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.50413813819293e-08 2.6439567915931817e-07 2.50413813819293e-08 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0002573425504731964 0.23598080017500997 0.2850785497789469 0.26708552456673984 1.8877036255440066e-08 7.774996764032551e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004993829157904886" sigma-channel="0.5662540526875213" sigma-noise="0.15443319089880647" total="0.5869356966649123">
        <stand>3.9250852679583266e-08 2.3864051885670918e-05 0.0 5.741058617498008e-05 0.00024367590499443435 0.0003560364213331422 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00013163843200259608 0.26523749264715163 0.2976445040572215 0.2971146450533979 0.00018548925394725778 7.634936532086606e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.0001767356295468616" sigma-channel="0.5154849790849252" sigma-noise="0.15308884479350324" total="0.5377369145761502">
        <stand>9.71914064498584e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942586672e-08 1.4715530658494327e-07 2.0161466942586672e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 2.775539543659822e-06 0.2344044102075664 0.26614993245545415 0.28556835909695566 1.561062653835221e-08 0.00015907097925593378</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005009642343609507" sigma-channel="0.5739524374302235" sigma-noise="0.14934059247053816" total="0.5930634569392301">
        <stand>8.71633087917153e-08 2.3865859372140164e-05 0.0 5.74492059445309e-05 0.0002436499803895526 0.00035827997448437506 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013852915316164152 0.28970121220273143 0.2905212986112065 0.2943494820716286 0.00018085271294384023 0.0002222439527600179</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0003900901154546158" sigma-channel="0.5161071371829866" sigma-noise="0.15527535281058666" total="0.5389593346551932">
        <stand>8.831557611992036e-08 2.3866788954823826e-05 0.0 5.741958361519737e-05 0.00024362773300550872 0.00017203114136513448 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00013385246310173115 0.23598080017500997 0.285078549778947 0.2670855245667398 0.00018365478639666545 0.00014964773715555216</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00019948362385360872" sigma-channel="0.5662540598724131" sigma-noise="0.15443319089880647" total="0.5869355250510007">
        <stand>3.925085267958323e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.00018376293511959568 2.840519002927518e-08 0.0</stand>
        <channel-parameters>0.2709673486131726 0.0002532746709598522 0.2652374926471516 0.29764450405722154 0.29711464505339796 2.162239843484189e-08 3.940881275295622e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00039029851460746994" sigma-channel="0.5154850168453105" sigma-noise="0.15308884479350324" total="0.5377370633731228">
        <stand>9.71914064498584e-09 2.3856973124312126e-05 0.0 5.742835247215841e-05 0.00024366278413501165 0.00017240259519846147 0.0002436627841350116 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00013074053996481086 0.2344044102075664 0.2661499324554541 0.2855683590969557 0.0001886632919746656 0.0001074903629936502</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.0005592639255062236" sigma-channel="0.5739524435671098" sigma-noise="0.14934059247053816" total="0.5930635149899597">
        <stand>8.71633087917153e-08 8.947412312123279e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305990655448727 1.9418962270732335e-08 0.0</stand>
        <channel-parameters>0.27285575721868177 3.672884646120005e-06 0.2897012122027315 0.2905212986112065 0.29434948207162853 1.4414004891775511e-08 0.0003291222813038071</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.759514961270976e-05" sigma-channel="0.5161071371655779" sigma-noise="0.15527535281058666" total="0.5389591990537947">
        <stand>8.831557611992036e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.504138138189073e-08 2.6439567915930705e-07 2.5041381381913545e-08 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00026072395425489735 0.23598080017500997 0.285078549778947 0.2670855245667398 1.887703625542819e-08 7.774996764032551e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004993829157904886" sigma-channel="0.5662540518786766" sigma-noise="0.15443319089880647" total="0.5869356958845686">
        <stand>3.925085267958323e-08 2.386405188567092e-05 0.0 5.7410586174980036e-05 0.00024367590499443435 0.0003560364213331422 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00012811187932620916 0.2652374926471516 0.29764450405722154 0.29711464505339796 0.00018548925394725778 7.634936532086604e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.0001767356295468616" sigma-channel="0.5154849791210915" sigma-noise="0.15308884479350324" total="0.5377369146108198">
        <stand>9.71914064498584e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942505893e-08 1.471553065849545e-07 2.016146694257095e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 6.707460049812776e-06 0.2344044102075664 0.2661499324554541 0.2855683590969557 1.5610626538340035e-08 0.00015907097925593378</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005009642343609507" sigma-channel="0.5739524368789263" sigma-noise="0.14934059247053816" total="0.593063456405698">
        <stand>8.71633087917153e-08 2.3865859372140164e-05 0.0 5.744920594453093e-05 0.0002436499803895526 0.0003582799744843751 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013622587672887224 0.2897012122027315 0.2905212986112065 0.29434948207162853 0.00018085271294384023 0.00022224395276001794</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.0003903269226016578" sigma-channel="0.5161071371805087" sigma-noise="0.15527535281058666" total="0.5389593348242696">
        <stand>8.831557611992036e-08 2.3862066817118556e-05 0.0 5.744410774766512e-05 0.00024362773300550872 0.00017255993272345308 0.00024362773300550878 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00013382637933906602 0.23598080017500997 0.285078549778947 0.2670855245667398 0.0001836547863966655 0.00014966251876124732</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005570917531238416" sigma-channel="0.5662540132007542" sigma-noise="0.15443319089880647" total="0.5869357105070099">
        <stand>3.925085267958323e-08 8.859802188633913e-07 0.0 0.00017674579166508412 2.8405190029304964e-08 0.0005283099075466887 2.8405190029304898e-08 0.0</stand>
        <channel-parameters>0.2709673486131726 2.9199039506127347e-06 0.2652374926471516 0.29764450405722154 0.29711464505339796 2.1622398434864516e-08 0.00011329853117983219</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00039016592785342977" sigma-channel="0.5154850168487373" sigma-noise="0.15308884479350324" total="0.5377370632801904">
        <stand>9.71914064498584e-09 2.3860775040100663e-05 0.0 5.740860745575929e-05 0.00024366278413501165 0.00017210828458529164 0.0002436627841350117 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001307610674801782 0.2344044102075664 0.2661499324554541 0.2855683590969557 0.00018866329197466568 0.00010748182638475752</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.0002015025195445463" sigma-channel="0.573952423725544" sigma-noise="0.14934059247053816" total="0.5930632663242119">
        <stand>8.71633087917153e-08 4.68406394122475e-05 0.0 6.186890468424792e-05 1.9418962270762044e-08 0.00018596088342387742 1.9418962270761915e-08 0.0</stand>
        <channel-parameters>0.27285575721868177 0.0002687999995066986 0.2897012122027315 0.2905212986112065 0.29434948207162853 1.4414004891797468e-08 0.00011534858640112542</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.0001767320358753305" sigma-channel="0.5161071130574957" sigma-noise="0.15527535281058666" total="0.5389591993585482">
        <stand>8.831557611992036e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381860897e-08 2.6439567915934925e-07 2.5041381381795877e-08 0.0</stand>
        <channel-parameters>0.24098777558792148 6.954888185899768e-06 0.23598080017500997 0.285078549778947 0.2670855245667398 1.8877036255339487e-08 0.00022156028827647394</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004993858587107336" sigma-channel="0.5662540518732362" sigma-noise="0.15443319089880647" total="0.5869356958818238">
        <stand>3.925085267958323e-08 2.3858695423229135e-05 0.0 5.7438404634050924e-05 0.00024367590499443435 0.0003560364213331422 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00012808269558425568 0.2652374926471516 0.29764450405722154 0.29711464505339796 0.00018548925394725778 7.635797861192236e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.761777221555127e-05" sigma-channel="0.5154850205349409" sigma-noise="0.15308884479350324" total="0.5377369308692089">
        <stand>9.71914064498584e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.0161466942476055e-08 1.471553065849123e-07 2.0161466942453195e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00025479414739517633 0.2344044102075664 0.2661499324554541 0.2855683590969557 1.5610626538248863e-08 5.5901210122473944e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0005009622282688253" sigma-channel="0.573952436877345" sigma-noise="0.14934059247053816" total="0.5930634564024732">
        <stand>8.71633087917153e-08 2.3869521271319666e-05 0.0 5.74301880958008e-05 0.0002436499803895526 0.00035827997448437506 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013624700742394637 0.2897012122027315 0.2905212986112065 0.29434948207162853 0.00018085271294384023 0.00022222691494491463</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.109987681923709e-05" sigma-channel="0.4957211585106259" sigma-noise="0.15527535281058666" total="0.5194707930160912">
        <stand>9.848037344001655e-08 4.9989731515502807e-05 0.0 3.159076038999217e-06 2.5041381381899463e-08 1.0107628900938063e-05 2.6439567915930843e-07 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0002781860507905165 0.33367937652780705 0.2015740044477019 0.18891870213910023 1.9931036332019775e-07 4.218278104875085e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0005073539988321769" sigma-channel="0.5819752052839539" sigma-noise="0.15443319089880647" total="0.6021171044112329">
        <stand>7.761153430724226e-08 1.6247030392396213e-05 0.0 8.434805430051871e-05 0.00024367590499443435 0.0002527639884477776 0.00035603642133314215 0.0</stand>
        <channel-parameters>0.2709673486131726 8.64712169008e-05 4.373349345345525e-05 0.36449190544136295 0.36389201811377314 0.00027101953380513546 5.2251124863566635e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005238039976916541" sigma-channel="0.49446428501135914" sigma-noise="0.15308884479350324" total="0.5176209017443479">
        <stand>1.3723571736673885e-07 1.7508016775510247e-05 0.0 0.00016556961396166283 2.016146694255683e-08 0.0004966394661966784 1.471553065849969e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 9.306298876989335e-05 0.33157519577060685 0.1881255773377767 0.20190918381658818 1.1393945394830404e-07 0.00014872731820355983</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.000508812005599372" sigma-channel="0.5753688773541141" sigma-noise="0.14934059247053816" total="0.594434366836947">
        <stand>1.5224395412212152e-07 1.6244706261920795e-05 0.0 8.438632710657077e-05 0.0002436499803895526 0.0002525368054747795 0.0003582799744843751 0.0</stand>
        <channel-parameters>0.27285575721868177 9.317839273264118e-05 3.264697413923741e-05 0.3558204939957718 0.36054230475341387 0.0002659384797624529 0.00015114477138215414</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.0004012790973719616" sigma-channel="0.49572116152104045" sigma-noise="0.15527535281058666" total="0.5194709483649068">
        <stand>9.848037344001655e-08 3.3746917457669215e-05 0.0 8.119698226893569e-05 0.0001722955370442938 0.0002537353619064468 0.00024336333732634944 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00018846530706338117 0.33367937652780705 0.2015740044477019 0.18891870213910023 0.0001834554760333453 0.00010590033608301026</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.0004848579417617255" sigma-channel="0.5819752107071882" sigma-noise="0.15443319089880647" total="0.6021170911177385">
        <stand>7.761153430724226e-08 2.2979327801041887e-05 0.0 0.00011931182786389222 0.00017227348621354644 0.00025279239363780687 0.00035600801614311283 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00012315095328711525 4.373349345345525e-05 0.36449190544136295 0.36389201811377314 0.0002709979114067006 3.6951178742087116e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00040087829222275995" sigma-channel="0.4944643286809885" sigma-noise="0.15308884479350324" total="0.5176208336625905">
        <stand>1.3723571736673885e-07 3.375131223248847e-05 0.0 8.121105553680429e-05 0.00017225543989187652 0.0002529766820616668 0.00024351562882842667 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001807646938194801 0.33157519577060685 0.1881255773377767 0.20190918381658818 0.00018854935252071733 7.576253144212522e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00048638505975230655" sigma-channel="0.5753688752849729" sigma-noise="0.14934059247053816" total="0.5944343460606667">
        <stand>1.5224395412212152e-07 2.2975638785402787e-05 0.0 0.00011930212871699024 0.00017231909106049762 0.0002525173865125088 0.0003582605555221044 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013313945799827258 3.264697413923741e-05 0.3558204939957718 0.36054230475341387 0.00026592406575756114 0.0001068993311074328</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005244924086109936" sigma-channel="0.49572113372287885" sigma-noise="0.15527535281058666" total="0.5194710316295175">
        <stand>9.848037344001655e-08 1.749938126213035e-05 0.0 0.0001655775647093384 2.5041381381920566e-08 0.0004973630949119556 2.6439567915927857e-07 0.0</stand>
        <channel-parameters>0.24098777558792148 9.87184795735806e-05 0.33367937652780705 0.2015740044477019 0.18891870213910023 1.9931036332017527e-07 0.00020756761245545026</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005073852007023501" sigma-channel="0.5819752059013842" sigma-noise="0.15443319089880647" total="0.6021171050343012">
        <stand>7.761153430724226e-08 1.6239161661485713e-05 0.0 8.436699109387155e-05 0.00024367590499443435 0.0002528207988278362 0.00035603642133314215 0.0</stand>
        <channel-parameters>0.2709673486131726 9.05240773358088e-05 4.373349345345525e-05 0.36449190544136295 0.36389201811377314 0.00027101953380513546 5.2263763920864904e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.0947552645878765e-05" sigma-channel="0.4944643267640499" sigma-noise="0.15308884479350324" total="0.5176206791059332">
        <stand>1.3723571736673885e-07 4.999080577367814e-05 0.0 3.127757871655077e-06 2.0161466942535734e-08 9.313897926655063e-06 1.4715530658496704e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0002684458713536994 0.33157519577060685 0.1881255773377767 0.20190918381658818 1.1393945394828093e-07 2.7892080717979496e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.000508790755205775" sigma-channel="0.5753688775352378" sigma-noise="0.14934059247053816" total="0.5944343669940723">
        <stand>1.5224395412212152e-07 1.6250085651691182e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.0002524979675502381 0.0003582799744843751 0.0</stand>
        <channel-parameters>0.27285575721868177 9.433019386860783e-05 3.264697413923741e-05 0.3558204939957718 0.36054230475341387 0.0002659384797624529 0.0001511198040699703</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00040160457535618746" sigma-channel="0.495721161655648" sigma-noise="0.15527535281058666" total="0.5194709487448862">
        <stand>9.848037344001655e-08 3.374219531996394e-05 0.0 8.122150640140348e-05 0.0001722955370442938 0.00025373536190644686 0.0002438921286846681 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00018843922330071601 0.33367937652780705 0.2015740044477019 0.18891870213910023 0.00018385409675998564 0.00010588555447731509</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0004849039434458342" sigma-channel="0.5819752115982566" sigma-noise="0.15443319089880647" total="0.602117092016044">
        <stand>7.761153430724226e-08 2.2971459070131394e-05 0.0 0.00011933076465724509 0.00017227348621354642 0.00025279239363780687 0.0003560648265231714 0.0</stand>
        <channel-parameters>0.2709673486131726 0.0001272038137221241 4.373349345345525e-05 0.36449190544136295 0.36389201811377314 0.0002710411562035703 3.693853968478887e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.0004010608196452512" sigma-channel="0.494464328759124" sigma-noise="0.15308884479350324" total="0.5176208338786235">
        <stand>1.3723571736673885e-07 3.374751031669992e-05 0.0 8.123080055320347e-05 0.00017225543989187652 0.0002529766820616667 0.00024380993944159664 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001807441663041127 0.33157519577060685 0.1881255773377767 0.20190918381658818 0.00018877723142861396 7.575399483323258e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.00048641658896762666" sigma-channel="0.5753688750282872" sigma-noise="0.14934059247053816" total="0.5944343458380128">
        <stand>1.5224395412212152e-07 2.2970259395632387e-05 0.0 0.00011931507469183737 0.00017231909106049764 0.0002525173865125088 0.0003582993934466458 0.0</stand>
        <channel-parameters>0.27285575721868177 0.000131987656862306 3.264697413923741e-05 0.3558204939957718 0.36054230475341387 0.00026595289376734466 0.00010687436379524892</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005244924086109936" sigma-channel="0.49572113306103477" sigma-noise="0.15527535281058666" total="0.5194710309979326">
        <stand>9.848037344001655e-08 1.749938126213035e-05 0.0 0.00016557756470933835 2.504138138186963e-08 0.0004973630949119556 2.6439567915926454e-07 0.0</stand>
        <channel-parameters>0.24098777558792148 9.533707579187973e-05 0.33367937652780705 0.2015740044477019 0.18891870213910023 1.9931036332016466e-07 0.00020756761245545023</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005073852007023501" sigma-channel="0.5819752053635268" sigma-noise="0.15443319089880647" total="0.602117104514436">
        <stand>7.761153430724229e-08 1.623916166148571e-05 0.0 8.436699109387158e-05 0.00024367590499443435 0.0002528207988278362 0.00035603642133314215 0.0</stand>
        <channel-parameters>0.2709673486131726 8.699752465942185e-05 4.373349345353368e-05 0.36449190544136295 0.36389201811377314 0.00027101953380513546 5.226376392086488e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.094755264587879e-05" sigma-channel="0.494464328914332" sigma-noise="0.15308884479350324" total="0.51762068116002">
        <stand>1.3723571736673885e-07 4.999080577367814e-05 0.0 3.12775787165511e-06 2.016146694252699e-08 9.313897926655212e-06 1.4715530658495298e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00027237779185985235 0.33157519577060685 0.1881255773377767 0.20190918381658818 1.1393945394827002e-07 2.7892080717979792e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.000508790755205775" sigma-channel="0.5753688771622318" sigma-noise="0.14934059247053816" total="0.5944343666330298">
        <stand>1.5224395412212152e-07 1.6250085651691186e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.0002524979675502381 0.0003582799744843751 0.0</stand>
        <channel-parameters>0.27285575721868177 9.202691743583855e-05 3.26469741392521e-05 0.3558204939957718 0.36054230475341387 0.0002659384797624529 0.00015111980406997023</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00040127909737196167" sigma-channel="0.4957211602470171" sigma-noise="0.15527535281058666" total="0.5194709471491307">
        <stand>9.848037344001655e-08 3.3746917457669215e-05 0.0 8.119698226893572e-05 0.00017229553704429376 0.0002537353619064468 0.0002433633373263495 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00018508390328168025 0.33367937652780705 0.2015740044477019 0.18891870213910023 0.00018345547603334535 0.00010590033608301026</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.0004848579417617255" sigma-channel="0.5819752114641218" sigma-noise="0.15443319089880647" total="0.6021170918493514">
        <stand>7.761153430724229e-08 2.2979327801041887e-05 0.0 0.00011931182786389218 0.0001722734862135465 0.00025279239363780687 0.00035600801614311283 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00012667750596350225 4.373349345353368e-05 0.36449190544136295 0.36389201811377314 0.0002709979114067006 3.6951178742087137e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.0004008782922227601" sigma-channel="0.4944643301340405" sigma-noise="0.15308884479350324" total="0.517620835050638">
        <stand>1.3723571736673885e-07 3.375131223248847e-05 0.0 8.12110555368043e-05 0.00017225543989187657 0.00025297668206166683 0.00024351562882842675 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00018469661432563304 0.33157519577060685 0.1881255773377767 0.20190918381658818 0.0001885493525207174 7.576253144212525e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00048638505975230655" sigma-channel="0.5753688747566086" sigma-noise="0.14934059247053816" total="0.5944343455492487">
        <stand>1.5224395412212152e-07 2.2975638785402787e-05 0.0 0.00011930212871699026 0.0001723190910604976 0.0002525173865125088 0.0003582605555221044 0.0</stand>
        <channel-parameters>0.27285575721868177 0.0001308361815655034 3.26469741392521e-05 0.3558204939957718 0.36054230475341387 0.00026592406575756114 0.00010689933110743282</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.1099876819237076e-05" sigma-channel="0.4957211566246011" sigma-noise="0.15527535281058666" total="0.5194707912162934">
        <stand>9.848037344001655e-08 4.9989731515502807e-05 0.0 3.1590760389992e-06 2.504138138184853e-08 1.0107628900938015e-05 2.643956791592347e-07 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0002748046470088157 0.33367937652780705 0.2015740044477019 0.18891870213910023 1.9931036332014213e-07 4.218278104875065e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0005073539988321769" sigma-channel="0.5819752058186219" sigma-noise="0.15443319089880647" total="0.6021171049280154">
        <stand>7.761153430724229e-08 1.624703039239622e-05 0.0 8.434805430051873e-05 0.00024367590499443435 0.0002527639884477776 0.00035603642133314215 0.0</stand>
        <channel-parameters>0.2709673486131726 8.999776957718697e-05 4.373349345353368e-05 0.36449190544136295 0.36389201811377314 0.00027101953380513546 5.225112486356665e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.0005238039976916542" sigma-channel="0.4944642857670179" sigma-noise="0.15308884479350324" total="0.5176209024662011">
        <stand>1.3723571736673885e-07 1.7508016775510247e-05 0.0 0.00016556961396166288 2.0161466942548086e-08 0.0004966394661966785 1.4715530658492312e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 9.699490927604625e-05 0.33157519577060685 0.1881255773377767 0.20190918381658818 1.1393945394824691e-07 0.00014872731820355986</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.000508812005599372" sigma-channel="0.5753688777317295" sigma-noise="0.14934059247053816" total="0.5944343672024509">
        <stand>1.5224395412212152e-07 1.624470626192079e-05 0.0 8.438632710657074e-05 0.0002436499803895526 0.0002525368054747795 0.0003582799744843751 0.0</stand>
        <channel-parameters>0.27285575721868177 9.548166916541042e-05 3.26469741392521e-05 0.3558204939957718 0.36054230475341387 0.0002659384797624529 0.00015114477138215425</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00040160457535618735" sigma-channel="0.49572116038180253" sigma-noise="0.15527535281058666" total="0.5194709475292799">
        <stand>9.848037344001655e-08 3.3742195319963955e-05 0.0 8.122150640140342e-05 0.00017229553704429376 0.00025373536190644676 0.00024389212868466804 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00018505781951901515 0.33367937652780705 0.2015740044477019 0.18891870213910023 0.0001838540967599856 0.00010588555447731503</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0004849039434458343" sigma-channel="0.5819752108381336" sigma-noise="0.15443319089880647" total="0.6021170912813485">
        <stand>7.761153430724229e-08 2.297145907013138e-05 0.0 0.00011933076465724505 0.00017227348621354652 0.00025279239363780687 0.0003560648265231714 0.0</stand>
        <channel-parameters>0.2709673486131726 0.0001236772610457371 4.373349345353368e-05 0.36449190544136295 0.36389201811377314 0.0002710411562035703 3.693853968478889e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00040106081964525126" sigma-channel="0.4944643302120128" sigma-noise="0.15308884479350324" total="0.5176208352665151">
        <stand>1.3723571736673885e-07 3.3747510316699916e-05 0.0 8.123080055320346e-05 0.00017225543989187657 0.0002529766820616669 0.00024380993944159653 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00018467608681026556 0.33157519577060685 0.1881255773377767 0.20190918381658818 0.00018877723142861387 7.575399483323262e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0004864165889676266" sigma-channel="0.575368875561261" sigma-noise="0.14934059247053816" total="0.5944343463538924">
        <stand>1.5224395412212152e-07 2.29702593956324e-05 0.0 0.00011931507469183741 0.00017231909106049756 0.0002525173865125088 0.0003582993934466458 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00013429093329507525 3.26469741392521e-05 0.3558204939957718 0.36054230475341387 0.00026595289376734466 0.0001068743637952488</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0005096304346268944" sigma-channel="0.5357289875551032" sigma-noise="0.15527535281058666" total="0.5577779513573909">
        <stand>3.188679790549418e-08 1.6241706677935874e-05 0.0 8.437666750129609e-05 0.00024362773300550872 0.00025376040328782865 0.00035859608093311354 0.0</stand>
        <channel-parameters>0.24098777558792148 9.128678674631875e-05 3.4297378314959147e-05 0.34918590962643326 0.327107853343433 0.0002703217972518884 0.0001016855514272391</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236461726364927" sigma-channel="0.55007180615079" sigma-noise="0.15443319089880647" total="0.5713395457855982">
        <stand>2.700272628283856e-07 1.750813260060889e-05 0.0 0.00016558282436200656 2.840519002927512e-08 0.0004964682986322411 5.122671356325291e-07 0.0</stand>
        <channel-parameters>0.2709673486131726 9.616310386289506e-05 0.37517082564366805 0.2104705831676268 0.21001107716289588 3.899443763729813e-07 0.0001064699619330745</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0005094728477365004" sigma-channel="0.5356630298880815" sigma-noise="0.15308884479350324" total="0.557109805650261">
        <stand>1.6466376940533275e-08 1.6244187037313205e-05 0.0 8.434196542767813e-05 0.00024366278413501165 0.00025295652059472427 0.0003589242091042013 0.0</stand>
        <channel-parameters>0.24164899454120994 8.973231506258038e-05 2.7435631470041503e-05 0.32595600295807226 0.3497045006869435 0.00027790794190991864 7.296278657591312e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.0884798456355296e-05" sigma-channel="0.5725335513403272" sigma-noise="0.14934059247053816" total="0.5916901913662936">
        <stand>4.961712112758244e-08 4.999503380148193e-05 0.0 3.1631939892963266e-06 1.9418962270732205e-08 8.867406122956196e-06 1.0581978144051774e-06 0.0</stand>
        <channel-parameters>0.27285575721868177 0.0002875333827524558 0.40962202294372585 0.20549673632271498 0.20814708774535512 7.85462593760277e-07 5.500312903765284e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.0004872760324231558" sigma-channel="0.5357289903568598" sigma-noise="0.15527535281058666" total="0.557777934071584">
        <stand>3.188679790549418e-08 2.2967383009663097e-05 0.0 0.00011930605490789863 0.00017229553704429376 0.0002537353619064468 0.00035862112231449544 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00012843753417234955 3.4297378314959147e-05 0.34918590962643326 0.327107853343433 0.0002703406742881438 7.189427606612271e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.000400561543417912" sigma-channel="0.5500718522458075" sigma-noise="0.15443319089880647" total="0.5713394906129549">
        <stand>2.700272628283856e-07 3.374855039632896e-05 0.0 8.123921089434688e-05 0.00017227348621354644 0.00025279239363780687 0.0002431636378588018 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00018464615911022273 0.37517082564366805 0.2104705831676268 0.21001107716289588 0.00018509930957088478 5.42082108953306e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0004871093568243042" sigma-channel="0.5356630337880861" sigma-noise="0.15308884479350324" total="0.5571097893977373">
        <stand>1.6466376940533275e-08 2.297136377501057e-05 0.0 0.0001193215918305391 0.00017225543989187657 0.0002529766820616668 0.0003589443705711438 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012200246990200443 2.7435631470041503e-05 0.32595600295807226 0.3497045006869435 0.000277923552536457 5.157861607676212e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.0004000576772067931" sigma-channel="0.5725335616412448" sigma-noise="0.14934059247053816" total="0.591690334390554">
        <stand>4.961712112758244e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.00017231909106049762 0.0002525173865125088 0.00024259178257514746 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00019376852410429428 0.40962202294372585 0.20549673632271498 0.20814708774535512 0.00018006725035007995 0.00015662408172227585</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.0005096029560471306" sigma-channel="0.5357289870307212" sigma-noise="0.15527535281058666" total="0.5577779508286319">
        <stand>3.188679790549418e-08 1.6248643575436583e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.0002537103205250649 0.00035859608093311354 0.0</stand>
        <channel-parameters>0.24098777558792148 8.818078447061722e-05 3.4297378314959147e-05 0.34918590962643326 0.327107853343433 0.0002703217972518884 0.00010166378292333606</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.091846237500515e-05" sigma-channel="0.5500718552681365" sigma-noise="0.15443319089880647" total="0.5713393553764756">
        <stand>2.700272628283856e-07 4.9994324654490814e-05 0.0 3.1322210323836914e-06 2.8405190029296216e-08 9.1164886433725e-06 5.122671356324993e-07 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00027315839809950385 0.37517082564366805 0.2104705831676268 0.21001107716289588 3.8994437637295856e-07 1.9550731486429744e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.0005094949167004383" sigma-channel="0.5356630292215813" sigma-noise="0.15308884479350324" total="0.5571098050296011">
        <stand>1.6466376940533275e-08 1.62386019608547e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.0002529968435286093 0.0003589242091042013 0.0</stand>
        <channel-parameters>0.24164899454120994 8.565056752122574e-05 2.7435631470041503e-05 0.32595600295807226 0.3497045006869435 0.00027790794190991864 7.297532355584877e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005233656872566702" sigma-channel="0.5725335705693194" sigma-noise="0.14934059247053816" total="0.5916904392500759">
        <stand>4.961712112758244e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270711102e-08 0.0004961673669020615 1.0581978144051473e-06 0.0</stand>
        <channel-parameters>0.27285575721868177 0.0001000247961512068 0.40962202294372585 0.20549673632271498 0.20814708774535512 7.854625937602547e-07 0.0003077648883558897</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.0004872354136652081" sigma-channel="0.5357289896050913" sigma-noise="0.15527535281058666" total="0.5577779333140497">
        <stand>3.188679790549418e-08 2.2974319907163813e-05 0.0 0.00011928936065364405 0.00017229553704429374 0.0002537353619064468 0.0003585710395517317 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00012533153189664805 3.4297378314959147e-05 0.34918590962643326 0.327107853343433 0.000270302920215633 7.191604457002572e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0004011791384727696" sigma-channel="0.5500718525194391" sigma-noise="0.15443319089880647" total="0.5713394913097255">
        <stand>2.700272628283856e-07 3.3753906858770756e-05 0.0 8.121139243527599e-05 0.00017227348621354644 0.0002527923936378068 0.0002441881721300668 0.0</stand>
        <channel-parameters>0.2709673486131726 0.0001846753428521762 0.37517082564366805 0.2104705831676268 0.21001107716289588 0.00018587919832363073 5.421682418638689e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00048707661508145427" sigma-channel="0.5356630347183046" sigma-noise="0.15308884479350324" total="0.5571097902635187">
        <stand>1.6466376940533275e-08 2.297694885146907e-05 0.0 0.0001193081508525774 0.0001722554398918766 0.0002529766820616668 0.0003589040476372587 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012608421744335913 2.7435631470041503e-05 0.32595600295807226 0.3497045006869435 0.00027789233128338036 5.159115305669773e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.0004013410303315477" sigma-channel="0.5725335621492839" sigma-noise="0.14934059247053816" total="0.5916903357512457">
        <stand>4.961712112758244e-08 3.374946879426568e-05 0.0 8.120715120548583e-05 0.00017231909106049762 0.00025251738651250886 0.00024470817820395783 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00019378965479936833 0.40962202294372585 0.20549673632271498 0.20814708774535512 0.00018163817553760054 0.0001566411195373791</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.0005096029560471306" sigma-channel="0.5357289875979703" sigma-noise="0.15527535281058666" total="0.5577779513734575">
        <stand>3.188679790549418e-08 1.6248643575436586e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.00025371032052506486 0.00035859608093311354 0.0</stand>
        <channel-parameters>0.24098777558792148 9.156218825231814e-05 3.429737831497111e-05 0.3491859096264333 0.32710785334343295 0.0002703217972518884 0.00010166378292333602</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.091846237500517e-05" sigma-channel="0.5500718535282016" sigma-noise="0.15443319089880647" total="0.571339353701308">
        <stand>2.700272628283856e-07 4.9994324654490814e-05 0.0 3.1322210323837245e-06 2.8405190029245275e-08 9.116488643372598e-06 5.122671356325727e-07 0.0</stand>
        <channel-parameters>0.2709673486131726 0.0002696318454231169 0.37517082564366805 0.21047058316762673 0.21001107716289594 3.899443763730145e-07 1.9550731486429956e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0005094949167004384" sigma-channel="0.5356630298647117" sigma-noise="0.15308884479350324" total="0.5571098056479732">
        <stand>1.6466376940533292e-08 1.6238601960854697e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.00025299684352860934 0.0003589242091042013 0.0</stand>
        <channel-parameters>0.24164899454120994 8.95824880273786e-05 2.7435631470110814e-05 0.3259560029580723 0.3497045006869434 0.00027790794190991864 7.297532355584875e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005233656872566701" sigma-channel="0.5725335709763475" sigma-noise="0.14934059247053816" total="0.5916904396439259">
        <stand>4.9617121127582414e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270702367e-08 0.0004961673669020614 1.058197814405221e-06 0.0</stand>
        <channel-parameters>0.27285575721868177 0.0001023280725839761 0.40962202294372585 0.20549673632271492 0.20814708774535517 7.854625937603095e-07 0.0003077648883558897</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.0004872760324231559" sigma-channel="0.5357289895568617" sigma-noise="0.15527535281058666" total="0.5577779333032098">
        <stand>3.188679790549418e-08 2.296738300966309e-05 0.0 0.00011930605490789863 0.0001722955370442938 0.0002537353619064468 0.0003586211223144955 0.0</stand>
        <channel-parameters>0.24098777558792148 0.00012505613039064865 3.429737831497111e-05 0.3491859096264333 0.32710785334343295 0.00027034067428814387 7.189427606612268e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.000400561543417912" sigma-channel="0.5500718510733313" sigma-noise="0.15443319089880647" total="0.5713394894841232">
        <stand>2.700272628283856e-07 3.3748550396328966e-05 0.0 8.123921089434684e-05 0.0001722734862135465 0.00025279239363780687 0.00024316363785880174 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00018111960643383578 0.37517082564366805 0.21047058316762673 0.21001107716289594 0.00018509930957088475 5.42082108953306e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00048710935682430426" sigma-channel="0.5356630346980499" sigma-noise="0.15308884479350324" total="0.5571097902726706">
        <stand>1.6466376940533292e-08 2.2971363775010566e-05 0.0 0.00011932159183053913 0.00017225543989187652 0.0002529766820616668 0.00035894437057114385 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012593439040815734 2.7435631470110814e-05 0.3259560029580723 0.3497045006869434 0.000277923552536457 5.1578616076762115e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.0004000576772067931" sigma-channel="0.5725335624253998" sigma-noise="0.14934059247053816" total="0.5916903351493209">
        <stand>4.9617121127582414e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.0001723190910604976 0.0002525173865125088 0.0002425917825751474 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00019607180053706356 0.40962202294372585 0.20549673632271492 0.20814708774535517 0.00018006725035007992 0.00015662408172227585</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0005096304346268944" sigma-channel="0.5357289869895924" sigma-noise="0.15527535281058666" total="0.5577779508142348">
        <stand>3.188679790549418e-08 1.6241706677935874e-05 0.0 8.43766675012961e-05 0.00024362773300550872 0.0002537604032878287 0.00035859608093311354 0.0</stand>
        <channel-parameters>0.24098777558792148 8.790538296461787e-05 3.429737831497111e-05 0.3491859096264333 0.32710785334343295 0.0002703217972518884 0.00010168555142723913</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236461726364929" sigma-channel="0.5500718055455854" sigma-noise="0.15443319089880647" total="0.571339545202922">
        <stand>2.700272628283856e-07 1.750813260060889e-05 0.0 0.00016558282436200664 2.8405190029224178e-08 0.0004964682986322412 5.122671356325429e-07 0.0</stand>
        <channel-parameters>0.2709673486131726 9.263655118650812e-05 0.37517082564366805 0.21047058316762673 0.21001107716289594 3.8994437637299175e-07 0.00010646996193307452</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0005094728477365003" sigma-channel="0.5356630292438511" sigma-noise="0.15308884479350324" total="0.5571098050308313">
        <stand>1.6466376940533292e-08 1.6244187037313205e-05 0.0 8.434196542767812e-05 0.00024366278413501165 0.0002529565205947242 0.0003589242091042013 0.0</stand>
        <channel-parameters>0.24164899454120994 8.58003945564275e-05 2.7435631470110814e-05 0.3259560029580723 0.3497045006869434 0.00027790794190991864 7.296278657591315e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.088479845635528e-05" sigma-channel="0.5725335525016939" sigma-noise="0.14934059247053816" total="0.5916901924900597">
        <stand>4.9617121127582414e-08 4.999503380148193e-05 0.0 3.163193989296294e-06 1.941896227072347e-08 8.867406122956098e-06 1.0581978144051911e-06 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00028983665918522504 0.40962202294372585 0.20549673632271492 0.20814708774535517 7.854625937602872e-07 5.500312903765223e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.000487235413665208" sigma-channel="0.5357289904068278" sigma-noise="0.15527535281058666" total="0.5577779340840936">
        <stand>3.188679790549418e-08 2.297431990716381e-05 0.0 0.000119289360653644 0.00017229553704429382 0.0002537353619064468 0.00035857103955173165 0.0</stand>
        <channel-parameters>0.24098777558792148 0.0001287129356783489 3.429737831497111e-05 0.3491859096264333 0.32710785334343295 0.00027030292021563296 7.191604457002579e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0004011791384727697" sigma-channel="0.5500718513467759" sigma-noise="0.15443319089880647" total="0.5713394901807137">
        <stand>2.700272628283856e-07 3.3753906858770735e-05 0.0 8.121139243527604e-05 0.0001722734862135465 0.0002527923936378069 0.0002441881721300669 0.0</stand>
        <channel-parameters>0.2709673486131726 0.00018114879017578923 0.37517082564366805 0.21047058316762673 0.21001107716289594 0.00018587919832363078 5.4216824186386894e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00048707661508145427" sigma-channel="0.535663033807241" sigma-noise="0.15308884479350324" total="0.5571097893875279">
        <stand>1.6466376940533292e-08 2.2976948851469084e-05 0.0 0.00011930815085257744 0.00017225543989187652 0.0002529766820616668 0.0003589040476372587 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012215229693720626 2.7435631470110814e-05 0.3259560029580723 0.3497045006869434 0.00027789233128338036 5.159115305669769e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00040134103033154765" sigma-channel="0.5725335629335239" sigma-noise="0.14934059247053816" total="0.591690336510095">
        <stand>4.9617121127582414e-08 3.3749468794265687e-05 0.0 8.120715120548582e-05 0.0001723190910604976 0.00025251738651250875 0.0002447081782039579 0.0</stand>
        <channel-parameters>0.27285575721868177 0.00019609293123213763 0.40962202294372585 0.20549673632271492 0.20814708774535517 0.00018163817553760057 0.00015664111953737903</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.0127433541032702" sigma-channel="1.2639565042588428" sigma-noise="0.15527535281058666" total="1.627066557067973">
        <stand>8.831557611992032e-08 2.386442788597119e-05 1.007717277223307 5.743184568143127e-05 1.7798176697657218e-20 0.00021328363092324107 1.0449252125721334e-20 0.10077172772233069</stand>
        <channel-parameters>0.2409877755879214 0.763467835231798 0.23598080017500989 0.28507854977894703 0.26708552456673995 1.3416864735938888e-20 0.8650643942583095</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.3073823956378368" sigma-channel="1.0417602441780835" sigma-noise="0.15443319089880647" total="2.5363610816483857">
        <stand>3.925085267958325e-08 2.3861373654450037e-05 1.0077552436985708 5.7424495404515504e-05 1.4175268795111327e-20 2.073231096216357 1.4175268795111327e-20 0.1007755243698571</stand>
        <channel-parameters>0.2709673486131727 0.7529535557675583 0.2652374926471515 0.2976445040572216 0.297114645053398 1.0790398145303286e-20 0.44461416372636436</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.0125064509986417" sigma-channel="1.099003618196788" sigma-noise="0.15308884479350324" total="1.5021366317761196">
        <stand>9.719140644985841e-09 2.3858874082206396e-05 1.0074815576930236 5.7418479963958854e-05 1.940575394776819e-20 0.00017165447768641365 1.940575394776819e-20 0.10074815576930238</stand>
        <channel-parameters>0.24164899454120997 0.746090608842741 0.2344044102075663 0.26614993245545426 0.28556835909695577 9.335365385798897e-21 0.6208325199724913</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.3071561182024967" sigma-channel="1.6183756501419424" sigma-noise="0.14934059247053816" total="2.822128932435763">
        <stand>8.716330879171535e-08 2.3867690321729908e-05 1.00768691653008 5.743969702016586e-05 7.516266063639025e-21 2.073012807226926 2.1879432224104508e-20 0.10076869165300799</stand>
        <channel-parameters>0.27285575721868177 0.7976771241592279 0.28970121220273154 0.2905212986112067 0.29434948207162875 1.6240324210466668e-20 1.2858575548729059</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.0127433193860713" sigma-channel="1.2635940625972135" sigma-noise="0.15527535281058666" total="1.6267849953766174">
        <stand>8.831557611992032e-08 2.3864427885971186e-05 1.0077172427890755 5.743184568143125e-05 1.0449252125721334e-20 0.0002127548395649225 1.0449252125721334e-20 0.10077172427890754</stand>
        <channel-parameters>0.2409877755879214 0.7632069191969206 0.23598080017500989 0.28507854977894703 0.26708552456673995 7.876998006260895e-21 0.8647650840023927</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.306594774159908" sigma-channel="1.0415048155044775" sigma-noise="0.15443319089880647" total="2.535539655251324">
        <stand>3.925085267958325e-08 2.3861373654450037e-05 1.00742016663731 5.7424495404515504e-05 5.225803487604401e-22 2.072519023373691 5.225803487604401e-22 0.10074201666373099</stand>
        <channel-parameters>0.2709673486131727 0.752690308087295 0.2652374926471515 0.2976445040572216 0.297114645053398 3.977949277393093e-22 0.4444614563824317</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125064788109575" sigma-channel="1.0987100010428197" sigma-noise="0.15308884479350324" total="1.5019218456450676">
        <stand>9.719140644985841e-09 2.3858874082206396e-05 1.0074815854169183 5.7418479963958854e-05 1.940575394776819e-20 0.00017136016707324373 1.940575394776819e-20 0.10074815854169183</stand>
        <channel-parameters>0.24164899454120997 0.7458369710763086 0.2344044102075663 0.26614993245545426 0.28556835909695577 1.5025492859047748e-20 0.6206175477831131</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.306660159347854" sigma-channel="1.6178859437538957" sigma-noise="0.14934059247053816" total="2.821442650538648">
        <stand>8.716330879171535e-08 2.3867690321729908e-05 1.008021957942595 5.743969702016586e-05 7.516266063639025e-21 2.072296247277958 7.516266063639025e-21 0.1008021957942595</stand>
        <channel-parameters>0.27285575721868177 0.7974000447222096 0.28970121220273154 0.2905212986112067 0.29434948207162875 5.579056918631802e-21 1.2854130840052007</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.038230022499603" sigma-channel="3.499227599574641" sigma-noise="0.15527535281058666" total="4.636760280458036">
        <stand>8.831557611992036e-08 2.386442788597119e-05 3.0231517972351294 5.743184568143125e-05 2.0324369519260175e-20 0.0006393221014114047 2.0324369519260175e-20 0.3023151797235129</stand>
        <channel-parameters>0.24098777558792142 2.290142589660517 0.23598080017500997 0.285078549778947 0.2670855245667399 2.3630994018782686e-20 2.5948938725190116</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359560785028" sigma-channel="2.683399772313505" sigma-noise="0.15443319089880647" total="7.4249378528155825">
        <stand>3.9250852679583266e-08 2.386137365445003e-05 3.022930648590635 5.74244954045155e-05 1.56774104628132e-21 6.218981215806404 1.56774104628132e-21 0.3022930648590636</stand>
        <channel-parameters>0.2709673486131727 2.258597419622412 0.2652374926471516 0.29764450405722154 0.29711464505339796 1.1933847832179278e-21 1.3336897838351605</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.0375193757174994" sigma-channel="2.9567797665931708" sigma-noise="0.15308884479350324" total="4.2417575060809645">
        <stand>9.719140644985843e-09 2.3858874082206396e-05 3.022444700803416 5.7418479963958834e-05 2.5147101269593102e-20 0.000514669122446071 2.5147101269593102e-20 0.30224447008034155</stand>
        <channel-parameters>0.24164899454120994 2.2380181887617914 0.23440441020756642 0.26614993245545415 0.28556835909695566 1.9470904947523415e-20 1.8622825877280953</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972340888796" sigma-channel="4.575164730262197" sigma-noise="0.14934059247053816" total="8.297848701015365">
        <stand>8.71633087917153e-08 2.3867690321729908e-05 3.0233957964459917 5.743969702016585e-05 5.020244751094239e-22 6.218321861731812 1.1525411333013249e-20 0.3023395796445991</stand>
        <channel-parameters>0.27285575721868177 2.3927542930406647 0.2897012122027315 0.29052129861120657 0.29434948207162864 8.55490283248348e-21 3.857128193751012</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.038229987783529" sigma-channel="3.498834881034398" sigma-noise="0.15527535281058666" total="4.636463891652834">
        <stand>8.831557611992036e-08 2.386442788597119e-05 3.023151762802017 5.743184568143125e-05 2.583606294821209e-20 0.0006387933100530859 3.1347756377164e-20 0.3023151762802017</stand>
        <channel-parameters>0.24098777558792142 2.2898816736256395 0.23598080017500997 0.285078549778947 0.2670855245667399 2.3630994018782686e-20 2.5945945622630946</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.920571944109619" sigma-channel="2.6831023016574065" sigma-noise="0.15443319089880647" total="7.424096147357444">
        <stand>3.9250852679583266e-08 2.3861373654450026e-05 3.0225955824170065 5.742449540451552e-05 1.56774104628132e-21 6.218269142963738 9.455645811622505e-21 0.30225955824170075</stand>
        <channel-parameters>0.2709673486131727 2.2583341719421477 0.2652374926471516 0.29764450405722154 0.29711464505339796 7.197760021564018e-21 1.3335370764912275</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.037519403528911" sigma-channel="2.9564523890772207" sigma-noise="0.15308884479350324" total="4.2415293291565535">
        <stand>9.719140644985843e-09 2.3858874082206396e-05 3.02244472852641 5.741847996395885e-05 1.9635407840641187e-20 0.0005143748118329011 1.9635407840641187e-20 0.30224447285264094</stand>
        <channel-parameters>0.24164899454120994 2.237764550995358 0.23440441020756642 0.26614993245545415 0.28556835909695566 1.9470904947523415e-20 1.8620676155387175</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920476377226344" sigma-channel="4.574645107011844" sigma-noise="0.14934059247053816" total="8.297148531598957">
        <stand>8.71633087917153e-08 2.3867690321729908e-05 3.023730826972032 5.743969702016585e-05 1.05213623827944e-20 6.217605301782841 5.020244751094239e-22 0.30237308269720325</stand>
        <channel-parameters>0.27285575721868177 2.392477213603647 0.2897012122027315 0.29052129861120657 0.29434948207162864 3.7263490907155337e-22 3.856683722883307</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.076460026684437" sigma-channel="6.940931297623988" sigma-noise="0.15527535281058666" total="9.226267076636168">
        <stand>8.831557611992036e-08 2.3864427885971186e-05 6.046303577251813 5.743184568143125e-05 2.4802620430283605e-20 0.00127837980714365 2.4113658751664618e-20 0.6046303577251813</stand>
        <channel-parameters>0.24098777558792142 4.580154721303595 0.23598080017501 0.285078549778947 0.2670855245667399 1.713896269494129e-20 5.189638089910065</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.842325304705708" sigma-channel="5.276268579402397" sigma-noise="0.15443319089880647" total="14.814615404178948">
        <stand>3.925085267958326e-08 2.3861373654450033e-05 6.045693745721053 5.74244954045155e-05 3.13548209256264e-21 12.437606395191475 3.13548209256264e-21 0.6045693745721054</stand>
        <channel-parameters>0.2709673486131727 4.517063215404691 0.2652374926471516 0.2976445040572215 0.2971146450533979 2.3867695664358556e-21 2.6673032139983546</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.075038764387636" sigma-channel="5.845603150687113" sigma-noise="0.15308884479350324" total="8.43211766868417">
        <stand>9.71914064498584e-09 2.385887408220639e-05 6.04488941546985 5.741847996395885e-05 2.6180543787521586e-20 0.001029191089585557 2.3424697073045627e-20 0.604488941546985</stand>
        <channel-parameters>0.24164899454121 4.475909558640365 0.2344044102075664 0.2661499324554541 0.2855683590969556 1.9737629672831955e-20 3.7244576893615022</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.841696697315294" sigma-channel="9.095906259358784" sigma-noise="0.14934059247053816" total="16.56352561359057">
        <stand>8.716330879171533e-08 2.3867690321729908e-05 6.046959126526451 5.743969702016585e-05 1.0019337907684977e-20 12.436285443489137 1.0040489502188477e-21 0.604695912652645</stand>
        <channel-parameters>0.27285575721868177 4.7853700463628215 0.2897012122027315 0.2905212986112065 0.2943494820716286 7.452698181431067e-22 7.714034152068172</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.076459991972158" sigma-channel="6.940535335301765" sigma-noise="0.15527535281058666" total="9.225969174552942">
        <stand>8.831557611992036e-08 2.3864427885971186e-05 6.046303542822478 5.743184568143126e-05 2.4113658751664618e-20 0.0012778510157853311 2.4113658751664618e-20 0.6046303542822477</stand>
        <channel-parameters>0.24098777558792142 4.579893805268718 0.23598080017501 0.285078549778947 0.2670855245667399 1.6100237683126666e-20 5.189338779654148</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.841537704240105" sigma-channel="5.275966012798338" sigma-noise="0.15443319089880647" total="14.81377173432056">
        <stand>3.925085267958326e-08 2.386137365445003e-05 6.04535871629423 5.742449540451552e-05 7.887904765341185e-21 12.436894322348811 3.13548209256264e-21 0.604535871629423</stand>
        <channel-parameters>0.2709673486131727 4.516799967724427 0.2652374926471516 0.2976445040572215 0.2971146450533979 2.3867695664358556e-21 2.6671505066544214</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.075038792195991" sigma-channel="5.845271976291128" sigma-noise="0.15308884479350324" total="8.431888103971774">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 6.0448894431898035 5.7418479963958834e-05 2.962535218061653e-20 0.001028896778972387 2.7558467144759564e-20 0.6044889443189801</stand>
        <channel-parameters>0.24164899454121 4.475655920873932 0.2344044102075664 0.2661499324554541 0.2855683590969556 1.8670730771597794e-20 3.7242427171721233</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.8412007174395" sigma-channel="9.09538354173076" sigma-noise="0.14934059247053816" total="16.562824085408682">
        <stand>8.716330879171533e-08 2.3867690321729908e-05 6.047294120309598 5.743969702016585e-05 1.2027435808122673e-20 12.435568883540167 1.0040489502188477e-21 0.6047294120309599</stand>
        <channel-parameters>0.27285575721868177 4.785092966925802 0.2897012122027315 0.2905212986112065 0.2943494820716286 7.452698181431067e-22 7.713589681200466</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.127433365892642" sigma-channel="11.547601167874902" sigma-noise="0.15527535281058666" total="15.360211904400662">
        <stand>8.831557611992035e-08 2.386442788597119e-05 10.077172617272105 5.743184568143125e-05 2.2965389287299634e-21 0.002130456748119977 1.7224041965474727e-21 1.00771726172721</stand>
        <channel-parameters>0.2409877755879214 7.6335042301610345 0.23598080017501 0.28507854977894703 0.26708552456673995 3.0296146177926522e-21 8.649297046431471</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.070279621657964" sigma-channel="8.761208639327153" sigma-noise="0.15443319089880647" total="24.678339252343516">
        <stand>3.925085267958326e-08 2.3861373654450033e-05 10.07604452283783 5.742449540451548e-05 5.369337170650023e-21 20.72910663437157 5.189920066842994e-21 1.0076044522837828</stand>
        <channel-parameters>0.2709673486131727 7.528350943114399 0.2652374926471515 0.29764450405722154 0.29711464505339796 3.95063435289836e-21 4.445454454215946</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125064616246386" sigma-channel="9.718287172100622" sigma-noise="0.15308884479350324" total="14.035151414822009">
        <stand>9.719140644985841e-09 2.3858874082206396e-05 10.074815701693337 5.741847996395885e-05 5.7413473218249085e-22 0.001715220379104872 1.7224041965474727e-21 1.0074815701693336</stand>
        <channel-parameters>0.24164899454120997 7.459764718478467 0.23440441020756642 0.26614993245545415 0.28556835909695566 4.445412088475666e-22 6.2073578248727115</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.06932918429919" sigma-channel="15.14034155109089" sigma-noise="0.14934059247053816" total="27.594314521469943">
        <stand>8.716330879171533e-08 2.3867690321729908e-05 10.078376919022155 5.743969702016586e-05 3.0728683267262343e-21 20.72690355249891 7.307742739827676e-22 1.0078376919022154</stand>
        <channel-parameters>0.27285575721868177 7.975524384125697 0.28970121220273154 0.29052129861120657 0.29434948207162864 5.42427747328543e-22 12.856575429824384</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433331189357" sigma-channel="11.547204503083536" sigma-noise="0.15527535281058666" total="15.359913676479707">
        <stand>8.831557611992035e-08 2.3864427885971186e-05 10.077172582851718 5.743184568143125e-05 4.0189431252774365e-21 0.0021299279567616584 1.1482694643649817e-21 1.0077172582851717</stand>
        <channel-parameters>0.2409877755879214 7.633243314126156 0.23598080017501 0.28507854977894703 0.26708552456673995 8.656041765121863e-22 8.648997736175552</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.069492059618483" sigma-channel="8.760904951288484" sigma-noise="0.15443319089880647" total="24.677495194301276">
        <stand>3.925085267958326e-08 2.3861373654450033e-05 10.075709580520979 5.742449540451548e-05 3.2163319249656824e-21 20.728394561528905 3.3957490287727116e-21 1.007570958052098</stand>
        <channel-parameters>0.2709673486131727 7.5280876954341345 0.2652374926471515 0.29764450405722154 0.29711464505339796 2.5848881281617156e-21 4.445301746872013</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125064644047498" sigma-channel="9.71795517046844" sigma-noise="0.15308884479350324" total="14.034921550752436">
        <stand>9.719140644985841e-09 2.3858874082206396e-05 10.074815729406085 5.741847996395885e-05 1.7224041965474727e-21 0.001714926068491702 5.167212589642418e-21 1.0074815729406081</stand>
        <channel-parameters>0.24164899454120997 7.459511080712032 0.23440441020756642 0.26614993245545415 0.28556835909695566 1.3336236265426996e-21 6.207142852683332</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.068833165989755" sigma-channel="15.139818166144865" sigma-noise="0.14934059247053816" total="27.593612673166927">
        <stand>8.716330879171533e-08 2.386769032172991e-05 10.078711825704593 5.743969702016586e-05 1.914927159109155e-21 20.72618699254994 7.404459772348652e-22 1.0078711825704594</stand>
        <channel-parameters>0.27285575721868177 7.975247304688676 0.28970121220273154 0.29052129861120657 0.29434948207162864 5.496067085955747e-22 12.85613095895668</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127421788576594" sigma-channel="1.2639585467315448" sigma-noise="0.15527535281058666" total="1.6270674122123923">
        <stand>8.831557611992032e-08 2.386442788597119e-05 1.0077161078101884 5.743184568143127e-05 3.1003275537854506e-21 0.0002132836309234206 2.538597576626495e-16 0.10077161078101883</stand>
        <channel-parameters>0.2409877755879214 0.7634712166355797 0.23598080017500989 0.28507854977894703 0.2670855245667399 1.9137357089129678e-16 0.8650643942583096</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.307382395577692" sigma-channel="1.0417576952927499" sigma-noise="0.15443319089880647" total="2.5363600346904023">
        <stand>3.925085267958323e-08 2.3861373654450033e-05 1.0077552435622257 5.742449540451548e-05 1.5220429492632207e-20 2.073231096216357 2.890592814099374e-20 0.10077552435622256</stand>
        <channel-parameters>0.2709673486131727 0.7529500292148816 0.2652374926471515 0.29764450405722165 0.2971146450533981 2.2003566768936132e-20 0.44461416372636436</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.0125076264133461" sigma-channel="1.0990062874993118" sigma-noise="0.15308884479350324" total="1.502139376991502">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 1.0074827272743876 5.7418479963958854e-05 1.2056829375832309e-20 0.0001716544776862342 2.539128651253763e-16 0.10074827272743875</stand>
        <channel-parameters>0.24164899454120997 0.7460945407632473 0.2344044102075663 0.26614993245545404 0.28556835909695577 1.965940375631105e-16 0.6208325199724913</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.3071561182436153" sigma-channel="1.618374514887026" sigma-noise="0.14934059247053816" total="2.8221282814472155">
        <stand>8.716330879171535e-08 2.3867690321729915e-05 1.0076869166232914 5.7439697020165866e-05 7.181583080232742e-21 2.073012807226926 2.190176825183236e-20 0.1007686916623291</stand>
        <channel-parameters>0.27285575721868177 0.7976748208827951 0.28970121220273154 0.2905212986112065 0.2943494820716286 1.6256903449276834e-20 1.2858575548729057</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.0127421441404605" sigma-channel="1.2635920202426254" sigma-noise="0.15527535281058666" total="1.626782677351068">
        <stand>8.831557611992032e-08 2.386442788597119e-05 1.0077160733759571 5.743184568143126e-05 1.0449252125721334e-20 0.00021275483956510199 2.537506720635348e-16 0.1007716073375957</stand>
        <channel-parameters>0.2409877755879214 0.7632035377931391 0.23598080017500989 0.28507854977894703 0.2670855245667399 1.9126913574740058e-16 0.8647650840023927</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.3065947740997634" sigma-channel="1.041507364129267" sigma-noise="0.15443319089880647" total="2.5355407020773733">
        <stand>3.925085267958323e-08 2.386137365445003e-05 1.0074201665009648 5.742449540451548e-05 1.4175268795111327e-20 2.072519023373691 1.5253383368495513e-20 0.10074201665009645</stand>
        <channel-parameters>0.2709673486131727 0.7526938346399714 0.2652374926471515 0.29764450405722165 0.2971146450533981 1.1611067582822868e-20 0.4444614563824317</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.012507654225662" sigma-channel="1.0987073319422287" sigma-noise="0.15308884479350324" total="1.5019206854988625">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 1.007482754998282 5.7418479963958854e-05 1.940575394776819e-20 0.00017136016707306433 2.5380785588286016e-16 0.1007482754998282</stand>
        <channel-parameters>0.24164899454120997 0.7458330391558025 0.2344044102075663 0.26614993245545404 0.28556835909695577 1.9649561613947163e-16 0.6206175477831131</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.306660159388995" sigma-channel="1.6178870789604567" sigma-noise="0.14934059247053816" total="2.8214433015283356">
        <stand>8.716330879171535e-08 2.386769032172991e-05 1.0080219580358063 5.7439697020165866e-05 7.516266063639025e-21 2.0722962472779574 2.2236738582943958e-20 0.10080219580358063</stand>
        <channel-parameters>0.27285575721868177 0.7974023479986425 0.28970121220273154 0.2905212986112065 0.2943494820716286 1.6505537408897953e-20 1.2854130840052007</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.038226496762765" sigma-channel="3.4992298126059054" sigma-noise="0.15527535281058666" total="4.636759640336315">
        <stand>8.831557611992036e-08 2.386442788597119e-05 3.0231482889957744 5.743184568143127e-05 3.1347756377164e-20 0.0006393221014119432 7.614745508127983e-16 0.30231482889957745</stand>
        <channel-parameters>0.24098777558792142 2.2901459710642986 0.23598080017500997 0.28507854977894703 0.26708552456673984 5.740209950727562e-16 2.5948938725190116</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.921359560604595" sigma-channel="2.6833968040412985" sigma-noise="0.15443319089880647" total="7.42493677990344">
        <stand>3.925085267958324e-08 2.3861373654450026e-05 3.0229306481816005 5.74244954045155e-05 1.56774104628132e-21 6.218981215806404 8.691506614388217e-20 0.30229306481816004</stand>
        <channel-parameters>0.2709673486131727 2.258593893069735 0.2652374926471515 0.29764450405722165 0.2971146450533981 6.616087370712133e-20 1.3336897838351605</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.037522901961619" sigma-channel="2.956782742706918" sigma-noise="0.15308884479350324" total="4.241762105765832">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 3.022448209547507 5.741847996395885e-05 1.9635407840641187e-20 0.0005146691224455327 7.615956358278156e-16 0.3022448209547507</stand>
        <channel-parameters>0.24164899454120994 2.2380221206822974 0.23440441020756642 0.26614993245545404 0.28556835909695577 5.896927599063531e-16 1.8622825877280955</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972341012174" sigma-channel="4.57516352567767" sigma-noise="0.14934059247053816" total="8.297848036949478">
        <stand>8.71633087917153e-08 2.3867690321729915e-05 3.0233957967256253 5.743969702016586e-05 5.020244751094239e-22 6.218321861731811 5.481679610707631e-20 0.3023395796725625</stand>
        <channel-parameters>0.27285575721868177 2.392751989764233 0.28970121220273154 0.2905212986112065 0.29434948207162853 4.0688557721218594e-20 3.857128193751012</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.0382264620466906" sigma-channel="3.498832668008764" sigma-noise="0.15527535281058666" total="4.636459911246567">
        <stand>8.831557611992036e-08 2.386442788597119e-05 3.023148254562662 5.743184568143125e-05 2.583606294821209e-20 0.0006387933100536243 7.613512266723255e-16 0.30231482545626615</stand>
        <channel-parameters>0.24098777558792142 2.289878292221858 0.23598080017500997 0.28507854977894703 0.26708552456673984 5.739154346434305e-16 2.594594562263095</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.9205719439291835" sigma-channel="2.683105269914049" sigma-noise="0.15443319089880647" total="7.424097219931288">
        <stand>3.925085267958324e-08 2.3861373654450026e-05 3.022595582007971 5.742449540451548e-05 1.2591127904185145e-20 6.218269142963738 9.005096874528185e-20 0.3022595582007972</stand>
        <channel-parameters>0.2709673486131727 2.258337698494824 0.2652374926471515 0.29764450405722165 0.2971146450533981 6.854794736549004e-20 1.3335370764912273</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.0375229297730297" sigma-channel="2.9564494129734764" sigma-noise="0.15308884479350324" total="4.2415297800166805">
        <stand>9.71914064498584e-09 2.3858874082206396e-05 3.0224482372705013 5.7418479963958834e-05 3.0658794698545013e-20 0.0005143748118323628 7.614680056768514e-16 0.3022448237270501</stand>
        <channel-parameters>0.24164899454120994 2.2377606190748516 0.23440441020756642 0.26614993245545404 0.28556835909695577 5.89568199459634e-16 1.8620676155387172</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.920476377349745" sigma-channel="4.574646311594534" sigma-noise="0.14934059247053816" total="8.29714919585039">
        <stand>8.71633087917153e-08 2.3867690321729915e-05 3.0237308272516668 5.743969702016586e-05 5.020244751094239e-22 6.21760530178284 6.684507293287308e-20 0.30237308272516655</stand>
        <channel-parameters>0.27285575721868177 2.39247951688008 0.28970121220273154 0.2905212986112065 0.29434948207162853 4.961671191705634e-20 3.8566837228833064</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.076452975210761" sigma-channel="6.940933528932014" sigma-noise="0.15527535281058666" total="9.2262641111227">
        <stand>8.831557611992036e-08 2.3864427885971186e-05 6.046296560773104 5.743184568143126e-05 2.824742882337855e-20 0.001278379807144727 1.5228833057852886e-15 0.6046296560773103</stand>
        <channel-parameters>0.24098777558792142 4.580158102707376 0.23598080017501 0.28507854977894703 0.26708552456673984 1.1480048557263398e-15 5.189638089910065</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325304344842" sigma-channel="5.276265560287758" sigma-noise="0.15443319089880647" total="14.81461432857553">
        <stand>3.925085267958323e-08 2.3861373654450026e-05 6.045693744902984 5.742449540451548e-05 3.13548209256264e-21 12.437606395191477 1.8544534328292913e-19 0.6045693744902984</stand>
        <channel-parameters>0.2709673486131727 4.517059688852015 0.26523749264715146 0.2976445040572216 0.297114645053398 1.4116339641512484e-19 2.6673032139983546</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.075045816875875" sigma-channel="5.845606161312933" sigma-noise="0.15308884479350324" total="8.43212483687955">
        <stand>9.719140644985836e-09 2.3858874082206396e-05 6.044896432958033 5.741847996395885e-05 2.6869505466140573e-20 0.0010291910895844803 1.5231058404074825e-15 0.6044896432958031</stand>
        <channel-parameters>0.24164899454121 4.475913490560871 0.2344044102075664 0.26614993245545404 0.2855683590969557 1.1793076361929161e-15 3.7244576893615022</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.84169669756206" sigma-channel="9.095905047601779" sigma-noise="0.14934059247053816" total="16.56352494835708">
        <stand>8.716330879171533e-08 2.3867690321729915e-05 6.046959127085718 5.7439697020165866e-05 2.3050822666026497e-20 12.436285443489135 9.901477690837241e-20 0.6046959127085718</stand>
        <channel-parameters>0.27285575721868177 4.785367743086387 0.2897012122027316 0.29052129861120646 0.2943494820716285 7.34951465901127e-20 7.714034152068172</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.0764529404984815" sigma-channel="6.940533103994487" sigma-noise="0.15527535281058666" total="9.22596285169881">
        <stand>8.831557611992036e-08 2.3864427885971186e-05 6.0462965263437685 5.743184568143125e-05 2.5491582108902595e-20 0.0012778510157864082 1.522751369623833e-15 0.6046296526343767</stand>
        <channel-parameters>0.24098777558792142 4.579890423864935 0.23598080017501 0.28507854977894703 0.26708552456673984 1.147903839718941e-15 5.189338779654148</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537703879235" sigma-channel="5.2759690319107895" sigma-noise="0.15443319089880647" total="14.813772809248942">
        <stand>3.925085267958323e-08 2.3861373654450026e-05 6.045358715476159 5.742449540451548e-05 3.13548209256264e-21 12.436894322348811 1.917171484857285e-19 0.6045358715476159</stand>
        <channel-parameters>0.2709673486131727 4.516803494277104 0.26523749264715146 0.2976445040572216 0.297114645053398 1.459375757415394e-19 2.6671505066544223</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.0750458446842295" sigma-channel="5.8452689656664445" sigma-noise="0.15308884479350324" total="8.431891098110707">
        <stand>9.719140644985836e-09 2.385887408220639e-05 6.044896460677986 5.741847996395885e-05 3.238119889509249e-20 0.0010288967789713105 1.5229656367058835e-15 0.6044896460677984</stand>
        <channel-parameters>0.24164899454121 4.475651988953427 0.2344044102075664 0.26614993245545404 0.2855683590969557 1.1792033468253205e-15 3.7242427171721233</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.841200717686293" sigma-channel="9.09538475348766" sigma-noise="0.14934059247053816" total="16.562824751044577">
        <stand>8.716330879171533e-08 2.3867690321729908e-05 6.047294120868866 5.7439697020165866e-05 1.0019337907684977e-20 12.435568883540167 1.2307137261084965e-19 0.6047294120868866</stand>
        <channel-parameters>0.27285575721868177 4.785095270202238 0.2897012122027316 0.29052129861120646 0.2943494820716285 9.135150180110081e-20 7.713589681200465</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421613436512" sigma-channel="11.547603403141162" sigma-noise="0.15527535281058666" total="15.360205836111989">
        <stand>8.831557611992035e-08 2.3864427885971186e-05 10.07716092314092 5.743184568143125e-05 1.7224041965474727e-21 0.002130456748121772 2.538075114020209e-15 1.007716092314092</stand>
        <channel-parameters>0.2409877755879214 7.633507611564814 0.23598080017501 0.28507854977894703 0.26708552456673984 1.9132855947411814e-15 8.649297046431471</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.070279621056514" sigma-channel="8.761205609023273" sigma-noise="0.15443319089880647" total="24.67833817597464">
        <stand>3.925085267958323e-08 2.386137365445003e-05 10.076044521474376 5.742449540451548e-05 2.4268966682147575e-21 20.729106634371572 2.985850680955795e-19 1.0076044521474379</stand>
        <channel-parameters>0.2709673486131727 7.528347416561723 0.26523749264715146 0.2976445040572216 0.297114645053398 2.2728681985239864e-19 4.445454454215946</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125076370393451" sigma-channel="9.718290190246156" sigma-noise="0.15308884479350324" total="14.03516198419294">
        <stand>9.719140644985838e-09 2.3858874082206396e-05 10.074827397506976 5.741847996395885e-05 4.0189431252774365e-21 0.0017152203791030774 2.538440837844609e-15 1.0074827397506976</stand>
        <channel-parameters>0.24164899454120997 7.4597686503989715 0.23440441020756642 0.26614993245545404 0.28556835909695577 1.9654656056200557e-15 6.2073578248727115</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.06932918471047" sigma-channel="15.140340337786991" sigma-noise="0.14934059247053816" total="27.594313856102918">
        <stand>8.716330879171533e-08 2.386769032172991e-05 10.07837691995427 5.743969702016587e-05 1.1710470263717334e-21 20.726903552498904 2.0302716818392526e-19 1.0078376919954268</stand>
        <channel-parameters>0.27285575721868177 7.975522080849266 0.2897012122027316 0.2905212986112065 0.29434948207162853 1.5069984454200525e-19 12.856575429824384</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.12742157873323" sigma-channel="11.547202267817452" sigma-noise="0.15527535281058666" total="15.359904247177795">
        <stand>8.831557611992035e-08 2.386442788597119e-05 10.077160888720536 5.743184568143125e-05 0.0 0.0021299279567634534 2.537993586888239e-15 1.0077160888720533</stand>
        <channel-parameters>0.2409877755879214 7.6332399327223746 0.23598080017501 0.28507854977894703 0.26708552456673984 1.91321894321959e-15 8.648997736175552</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.069492059017033" sigma-channel="8.760907981591812" sigma-noise="0.15443319089880647" total="24.677496269545262">
        <stand>3.925085267958323e-08 2.386137365445003e-05 10.075709579157525 5.742449540451547e-05 2.713964034306003e-21 20.728394561528905 2.9084521748328217e-19 1.007570957915753</stand>
        <channel-parameters>0.2709673486131727 7.528091221986808 0.26523749264715146 0.2976445040572216 0.297114645053398 2.2139514535232425e-19 4.445301746872014</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.125076398194565" sigma-channel="9.717952152323068" sigma-noise="0.15308884479350324" total="14.034927940624327">
        <stand>9.719140644985838e-09 2.3858874082206396e-05 10.074827425219723 5.741847996395885e-05 1.7224041965474727e-21 0.0017149260684899072 2.538355865904246e-15 1.007482742521972</stand>
        <channel-parameters>0.24164899454120997 7.459507148791526 0.23440441020756642 0.26614993245545404 0.28556835909695577 1.96539447902664e-15 6.207142852683332</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.068833166401067" sigma-channel="15.13981937944881" sigma-noise="0.14934059247053816" total="27.593613339215633">
        <stand>8.716330879171533e-08 2.3867690321729918e-05 10.078711826636708 5.743969702016587e-05 4.292904632614027e-21 20.72618699254994 2.0730984043483784e-19 1.0078711826636704</stand>
        <channel-parameters>0.27285575721868177 7.975249607965111 0.2897012122027316 0.2905212986112065 0.29434948207162853 1.5387871980392197e-19 12.85613095895668</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.049381489410126" sigma-channel="1.3362093754834847" sigma-noise="0.15527535281058666" total="2.451434359606082">
        <stand>9.848037344001655e-08 3.374455638881658e-05 1.4250406229523986 8.12092443351696e-05 1.0809950589179636e-21 1.4659182279643388 0.00021328363092336795 0.14250406229523985</stand>
        <channel-parameters>0.2409877755879214 1.0795556716337025 0.333679376527807 0.20157400444770193 0.18891870213910025 0.00016078038077155476 0.6117807054274714</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.5390255668661768" sigma-channel="1.6820572936330227" sigma-noise="0.15443319089880647" total="3.0495601615176158">
        <stand>7.761153430724227e-08 3.934365455246369e-09 0.0002839965959329183 9.468396676427128e-09 3.117551595750926e-20 1.465729705444022 2.073231096216357 2.8399659593291834e-05</stand>
        <channel-parameters>0.2709673486131727 0.0001221020732718729 4.373349345345525e-05 0.3644919054413629 0.3638920181137733 1.5781703542096663 3.664161224209413e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491145746600634" sigma-channel="1.2453697908703683" sigma-noise="0.15308884479350324" total="2.4027593825635156">
        <stand>1.372357173667388e-07 3.3749411274594206e-05 1.425008734059729 8.122092804500388e-05 3.211881539773594e-22 1.4655763752923885 0.00017165447768654064 0.14250087340597287</stand>
        <channel-parameters>0.24164899454120997 1.0553788604494396 0.33157519577060696 0.18812557733777674 0.2019091838165882 0.00013290867933525016 0.43889231127120787</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.5390711414089857" sigma-channel="1.642778063300222" sigma-noise="0.14934059247053816" total="3.0278547915902125">
        <stand>1.5224395412212152e-07 2.689694885196106e-09 5.485147566105468e-06 6.472987423571255e-09 2.899380397521579e-20 1.4661173766716828 2.0730128072269265 5.485147566105487e-07</stand>
        <channel-parameters>0.27285575721868177 9.045202273988308e-05 3.2646974139237414e-05 0.35582049399577176 0.3605423047534137 1.538723662340961 7.248017799314259e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.048852113103806" sigma-channel="1.3358079091030792" sigma-noise="0.15527535281058666" total="2.450772977365044">
        <stand>9.848037344001655e-08 3.374455638881657e-05 1.4248037005442413 8.12092443351696e-05 8.429919630853846e-21 1.4654107572405266 0.00021275483956504935 0.1424803700544241</stand>
        <channel-parameters>0.2409877755879214 1.0791787671033386 0.333679376527807 0.20157400444770193 0.18891870213910025 0.00016038176004491437 0.6115689195369111</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.538152246860145" sigma-channel="1.6815487426479712" sigma-noise="0.15443319089880647" total="3.048552543846565">
        <stand>7.761153430724227e-08 3.934365455248025e-09 4.710450972136209e-05 9.468396676436926e-09 2.3826591385573373e-20 1.4652241206567467 2.0725190233736908 4.710450972136213e-06</stand>
        <channel-parameters>0.2709673486131727 0.00012615493370688173 4.373349345345525e-05 0.3644919054413629 0.3638920181137733 1.577628315142056 3.6628973184795874e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.0489191425389395" sigma-channel="1.2450100453825226" sigma-noise="0.15308884479350324" total="2.4024062645951667">
        <stand>1.372357173667388e-07 3.3749411274594206e-05 1.4252456013305674 8.122092804500388e-05 7.027736417958523e-21 1.465070421928265 0.0001713601670733706 0.14252456013305673</stand>
        <channel-parameters>0.24164899454120997 1.055017351589316 0.33157519577060696 0.18812557733777674 0.2019091838165882 0.00013268080042735356 0.4387407947449325</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.538194501475799" sigma-channel="1.642279886199889" sigma-noise="0.14934059247053816" total="3.0268493792222553">
        <stand>1.5224395412212152e-07 2.689694885196106e-09 0.00023146964955688044 6.4729874235663546e-09 2.1644879403279904e-20 1.4656123418986584 2.072296247277958 2.3146964955688035e-05</stand>
        <channel-parameters>0.27285575721868177 8.930022160391645e-05 3.2646974139237414e-05 0.35582049399577176 0.3605423047534137 1.5381917853814362 7.245521068095872e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.147615078661209" sigma-channel="3.7549921158782054" sigma-noise="0.15527535281058666" total="7.205362404548476">
        <stand>9.848037344001653e-08 3.374455638881658e-05 4.274884942599889 8.12092443351696e-05 1.880378853905376e-20 4.397247213169204 0.0006393221014117853 0.42748849425998875</stand>
        <channel-parameters>0.24098777558792142 3.238290110370744 0.33367937652780705 0.2015740044477019 0.1889187021391002 0.0004819425215880238 1.835130330391854</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203373153447" sigma-channel="4.769607732423242" sigma-noise="0.15443319089880647" total="8.987745064969117">
        <stand>7.761153430724226e-08 3.934365455245425e-09 0.0006150938529293137 9.46839667642885e-09 1.6362839867200988e-20 4.396683531544791 6.218981215806405 6.150938529293136e-05</stand>
        <channel-parameters>0.2709673486131727 0.00037035908025062755 4.373349345345525e-05 0.36449190544136295 0.36389201811377325 4.733969023561389 0.00010991219766898413</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.147148244879716" sigma-channel="3.464082279785411" sigma-noise="0.15308884479350324" total="7.057671980196535">
        <stand>1.372357173667388e-07 3.37494112745942e-05 4.275263073298281 8.122092804500387e-05 9.63564461932078e-22 4.396223172513042 0.0005146691224464518 0.4275263073298279</stand>
        <channel-parameters>0.24164899454120994 3.165775072488195 0.3315751957706069 0.18812557733777677 0.20190918381658823 0.0003984981590978538 1.3165254172873484</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.616336776845439" sigma-channel="4.651362569979235" sigma-noise="0.14934059247053816" total="8.925584701759972">
        <stand>1.5224395412212157e-07 2.689694885199715e-09 0.0002205032041013849 6.472987423571178e-09 3.186447763612825e-20 4.397847095242024 6.21832186173181 2.2050320410138485e-05</stand>
        <channel-parameters>0.27285575721868177 0.00027020426708368266 3.2646974139237414e-05 0.3558204939957718 0.3605423047534137 4.615639110063357 0.0002174155666672439</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.147085707760783" sigma-channel="3.7545635718395554" sigma-noise="0.15527535281058666" total="7.204687415060555">
        <stand>9.848037344001653e-08 3.374455638881658e-05 4.274648027890032 8.12092443351696e-05 3.2429851767538905e-21 4.396739742445392 0.0006387933100534664 0.4274648027890032</stand>
        <channel-parameters>0.24098777558792142 3.2379132058403792 0.33367937652780705 0.2015740044477019 0.1889187021391002 0.0004815439008613834 1.8349185445012934</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.6153300531470665" sigma-channel="4.769069744269036" sigma-noise="0.15443319089880647" total="8.986719515736452">
        <stand>7.761153430724226e-08 3.934365455246666e-09 0.00037820946403352765 9.468396676436198e-09 2.7386226725104817e-20 4.396177946757514 6.218269142963736 3.7820946403352754e-05</stand>
        <channel-parameters>0.2709673486131727 0.00037441194068563627 4.373349345345525e-05 0.36449190544136295 0.36389201811377325 4.733426984493777 0.00010989955861168585</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.1469528073504245" sigma-channel="3.4636943185558318" sigma-noise="0.15308884479350324" total="7.057311339496751">
        <stand>1.372357173667388e-07 3.37494112745942e-05 4.275499932872609 8.122092804500387e-05 1.0059822395971746e-20 4.39571721914892 0.0005143748118332819 0.42754999328726084</stand>
        <channel-parameters>0.24164899454120994 3.165413563628071 0.3315751957706069 0.18812557733777677 0.20190918381658823 0.0003982702801899572 1.3163739007610729</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.61546013691105" sigma-channel="4.650834778346005" sigma-noise="0.14934059247053816" total="8.924561605194592">
        <stand>1.5224395412212157e-07 2.689694885198473e-09 0.00045745030187093985 6.472987423563828e-09 4.2887864494032064e-20 4.397342060468999 6.217605301782843 4.574503018709398e-05</stand>
        <channel-parameters>0.27285575721868177 0.000269052465947716 3.2646974139237414e-05 0.3558204939957718 0.3605423047534137 4.615107233103834 0.00021739059935506003</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.294965460768022" sigma-channel="7.460524557760988" sigma-noise="0.15527535281058666" total="14.382270780152343">
        <stand>9.848037344001653e-08 3.374455638881658e-05 8.549651414853596 8.120924433516957e-05 4.537416504396044e-21 8.794240690976503 0.0012783798071444113 0.8549651414853595</stand>
        <channel-parameters>0.24098777558792142 6.476391768476305 0.33367937652780705 0.2015740044477019 0.1889187021391002 0.0009636857328127275 3.6701547678384276</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.231970084908033" sigma-channel="9.485537127711387" sigma-noise="0.15443319089880647" total="17.944697737191774">
        <stand>7.761153430724227e-08 3.934365455245871e-09 0.0011117325218210597 9.468396676435108e-09 3.2725679734401976e-20 8.793114270695941 12.437606395191477 0.00011117325218210595</stand>
        <channel-parameters>0.2709673486131727 0.0007427445907187595 4.373349345345525e-05 0.3644919054413629 0.3638920181137732 9.467667027588973 0.00021981807580931915</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.29419877080309" sigma-channel="6.874830299390496" sigma-noise="0.15308884479350324" total="14.086662175825543">
        <stand>1.3723571736673885e-07 3.37494112745942e-05 8.550644589371954 8.122092804500387e-05 1.927128923864156e-21 8.792193368344023 0.0010291910895863184 0.8550644589371952</stand>
        <channel-parameters>0.24164899454121 6.331369390546328 0.3315751957706069 0.18812557733777674 0.20190918381658823 0.000796882378741759 2.6329750763115585</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235232327634" sigma-channel="9.248926287260643" sigma-noise="0.14934059247053816" total="17.82094077911443">
        <stand>1.5224395412212157e-07 2.689694885196436e-09 0.0005594929501158723 6.472987423563714e-09 3.0658794698545013e-20 8.795441673097537 12.436285443489137 5.5949295011587224e-05</stand>
        <channel-parameters>0.27285575721868177 0.000539832633599382 3.2646974139237414e-05 0.35582049399577187 0.3605423047534137 9.231012281646953 0.0004348186496783957</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.294436108115995" sigma-channel="7.460093184827453" sigma-noise="0.15527535281058666" total="14.381594486636239">
        <stand>9.848037344001653e-08 3.374455638881657e-05 8.549414526126244 8.120924433516957e-05 1.7509357211411606e-20 8.793733220252689 0.0012778510157860925 0.8549414526126242</stand>
        <channel-parameters>0.24098777558792142 6.47601486394594 0.33367937652780705 0.2015740044477019 0.1889187021391002 0.0009632871120860872 3.6699429819478673</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231096764903285" sigma-channel="9.484996110184374" sigma-noise="0.15443319089880647" total="17.943670457364938">
        <stand>7.761153430724227e-08 3.934365455247112e-09 0.0008748741121046232 9.468396676442457e-09 3.2725679734401976e-20 8.792608685908666 12.436894322348808 8.748741121046231e-05</stand>
        <channel-parameters>0.2709673486131727 0.0007467974511537683 4.373349345345525e-05 0.3644919054413629 0.3638920181137732 9.46712498852136 0.0002198054367520208</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.294003315025899" sigma-channel="6.874439339172536" sigma-noise="0.15308884479350324" total="14.086300789498672">
        <stand>1.3723571736673885e-07 3.3749411274594206e-05 8.550881422969825 8.122092804500387e-05 9.096257934039667e-21 8.7916874149799 0.0010288967789731486 0.8550881422969824</stand>
        <channel-parameters>0.24164899454121 6.3310078816862045 0.3315751957706069 0.18812557733777674 0.20190918381658823 0.0007966544998338627 2.632823559785283</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231358592391995" sigma-channel="9.24839544047067" sigma-noise="0.14934059247053816" total="17.819915976398754">
        <stand>1.5224395412212157e-07 2.6896948851976778e-09 0.0007964140618287774 6.472987423563714e-09 3.0658794698545013e-20 8.794936638324511 12.435568883540167 7.964140618287773e-05</stand>
        <channel-parameters>0.27285575721868177 0.0005386808324634151 3.2646974139237414e-05 0.35582049399577187 0.3605423047534137 9.230480404687428 0.000434793682366212</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.49143262806261" sigma-channel="12.416483910017728" sigma-noise="0.15527535281058666" total="23.960216907894395">
        <stand>9.848037344001653e-08 3.374455638881658e-05 14.24934003105052 8.120924433516957e-05 1.8831787419120518e-22 14.656898661386233 0.0021304567481212457 1.424934003105052</stand>
        <channel-parameters>0.2409877755879214 10.793860645950387 0.33367937652780705 0.20157400444770193 0.18891870213910023 0.001606010014445666 6.116854017767192</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325701013842" sigma-channel="15.789993054692358" sigma-noise="0.15443319089880647" total="29.896709900516477">
        <stand>7.761153430724227e-08 3.9343654552473324e-09 0.0017739039407148102 9.468396676426151e-09 8.037886250554873e-21 14.65502192289748 20.729106634371572 0.00017739039407148102</stand>
        <channel-parameters>0.2709673486131727 0.0012392586046762687 4.373349345345525e-05 0.36449190544136295 0.3638920181137733 15.779264366292418 0.0003663592466630992</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490266151062446" sigma-channel="11.438936892423582" sigma-noise="0.15308884479350324" total="23.46750349663604">
        <stand>1.3723571736673883e-07 3.374941127459419e-05 14.251153290941735 8.122092804500388e-05 2.8738274771903124e-22 14.653486962785339 0.0017152203791061412 1.4251153290941736</stand>
        <channel-parameters>0.24164899454120997 10.55216181462384 0.33157519577060696 0.18812557733777674 0.20190918381658823 0.0013280613382669667 4.38824128834384</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.38676650673898" sigma-channel="15.395598402155928" sigma-noise="0.14934059247053816" total="29.69064947825678">
        <stand>1.5224395412212155e-07 2.6896948851963195e-09 0.0010114927546637103 6.472987423572748e-09 5.7413473218249085e-22 14.658901110238222 20.726903552498907 0.00010114927546637098</stand>
        <channel-parameters>0.27285575721868177 0.000899337122286981 3.2646974139237414e-05 0.3558204939957718 0.36054230475341364 15.384843177091751 0.0007246894270265985</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.490903318669435" sigma-channel="12.416051926303016" sigma-noise="0.15527535281058666" total="23.959540368857272">
        <stand>9.848037344001653e-08 3.374455638881658e-05 14.249103203915881 8.120924433516957e-05 1.8211536884475128e-21 14.656391190662422 0.002129927956762927 1.4249103203915878</stand>
        <channel-parameters>0.2409877755879214 10.793483741420022 0.33367937652780705 0.20157400444770193 0.18891870213910023 0.0016056113937190253 6.116642231876631</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.38545238101313" sigma-channel="15.78945138425025" sigma-noise="0.15443319089880647" total="29.895682250364157">
        <stand>7.761153430724227e-08 3.934365455246848e-09 0.001537107115827995 9.468396676423473e-09 5.7413473218249085e-22 14.654516338110202 20.728394561528905 0.0001537107115827995</stand>
        <channel-parameters>0.2709673486131727 0.0012433114651112776 4.373349345345525e-05 0.36449190544136295 0.3638920181137733 15.778722327224807 0.0003663466076058009</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.490070652028088" sigma-channel="11.438545283372278" sigma-noise="0.15308884479350324" total="23.46714191628928">
        <stand>1.3723571736673883e-07 3.37494112745942e-05 14.251390062961232 8.122092804500388e-05 7.718089279980079e-22 14.652981009421211 0.0017149260684929714 1.425139006296123</stand>
        <channel-parameters>0.24164899454120997 10.551800305763718 0.33157519577060696 0.18812557733777674 0.20190918381658823 0.0013278334593590704 4.3880897718175635</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.385889866800554" sigma-channel="15.395066896705224" sigma-noise="0.14934059247053816" total="29.689624310454242">
        <stand>1.5224395412212155e-07 2.6896948851961255e-09 0.00124835226524404 6.472987423574852e-09 4.0189431252774365e-21 14.658396075465193 20.72618699254994 0.000124835226524404</stand>
        <channel-parameters>0.27285575721868177 0.0008981853211510143 3.2646974139237414e-05 0.3558204939957718 0.36054230475341364 15.384311300132225 0.0007246644597144146</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.049215104677171" sigma-channel="1.3362066435675797" sigma-noise="0.15527535281058666" total="2.451293775691045">
        <stand>9.848037344001655e-08 3.374455638881658e-05 1.4248037005442413 8.120924433516957e-05 1.047844945597368e-21 1.4659182279643388 0.0002132836309231141 0.1424803700544241</stand>
        <channel-parameters>0.2409877755879214 1.0795522902299208 0.333679376527807 0.20157400444770193 0.18891870213910025 0.0001607803807713634 0.6117807054274713</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.5390255512657856" sigma-channel="1.6820572938927152" sigma-noise="0.15443319089880647" total="3.049560148672165">
        <stand>7.761153430724229e-08 3.9343654552539424e-09 4.710450972166002e-05 9.46839667642822e-09 2.3826591385573373e-20 1.4657297054440221 2.073231096216357 4.710450972165999e-06</stand>
        <channel-parameters>0.2709673486131727 0.0001256286259484825 4.373349345353369e-05 0.3644919054413629 0.3638920181137733 1.5781703542096663 3.664161224207816e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.049280952766011" sigma-channel="1.2453731229473077" sigma-noise="0.15308884479350324" total="2.402903001190291">
        <stand>1.372357173667388e-07 3.3749411274594186e-05 1.4252456013305674 8.12209280450039e-05 7.636955604112029e-21 1.465576375292389 0.0001716544776862867 0.14252456013305673</stand>
        <channel-parameters>0.24164899454120997 1.0553827923699455 0.33157519577060696 0.18812557733777674 0.2019091838165882 0.00013290867933505354 0.438892311271208</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.539071152059257" sigma-channel="1.6427780631750175" sigma-noise="0.14934059247053816" total="3.027854800453291">
        <stand>1.5224395412212152e-07 2.6896948851958766e-09 0.00023146964955693148 6.472987423576326e-09 2.1644879403279904e-20 1.466117376671683 2.0730128072269265 2.314696495569314e-05</stand>
        <channel-parameters>0.27285575721868177 8.814874630715423e-05 3.26469741392521e-05 0.35582049399577176 0.3605423047534137 1.538723662340961 7.248017799341144e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.049018527312461" sigma-channel="1.3358106408889332" sigma-noise="0.15527535281058666" total="2.4509135906376383">
        <stand>9.848037344001655e-08 3.374455638881658e-05 1.4250406229523986 8.120924433516957e-05 1.047844945597368e-21 1.4654107572405264 0.0002127548395647956 0.14250406229523985</stand>
        <channel-parameters>0.2409877755879214 1.0791821485071202 0.333679376527807 0.20157400444770193 0.18891870213910025 0.0001603817600447231 0.6115689195369111</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.538152262465904" sigma-channel="1.6815487423870965" sigma-noise="0.15443319089880647" total="3.0485525566956526">
        <stand>7.761153430724229e-08 3.9343654552539424e-09 0.00028399659593321625 9.46839667642822e-09 3.117551595750926e-20 1.4652241206567462 2.0725190233736908 2.8399659593321622e-05</stand>
        <channel-parameters>0.2709673486131727 0.00012262838103071735 4.373349345353369e-05 0.3644919054413629 0.3638920181137733 1.577628315142056 3.662897318477993e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527350505794" sigma-channel="1.2450067134879768" sigma-noise="0.15308884479350324" total="2.4022626168692653">
        <stand>1.372357173667388e-07 3.37494112745942e-05 1.425008734059729 8.122092804500388e-05 7.060893539759737e-21 1.4650704219282655 0.00017136016707311686 0.14250087340597287</stand>
        <channel-parameters>0.24164899454120997 1.05501341966881 0.33157519577060696 0.18812557733777674 0.2019091838165882 0.00013268080042715702 0.43874079474493266</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.5381944908218492" sigma-channel="1.642279886326747" sigma-noise="0.14934059247053816" total="3.0268493703571098">
        <stand>1.5224395412212152e-07 2.6896948851958766e-09 5.48514756605439e-06 6.472987423571426e-09 2.899380397521579e-20 1.4656123418986584 2.072296247277958 5.485147566054407e-07</stand>
        <channel-parameters>0.27285575721868177 9.160349803672614e-05 3.26469741392521e-05 0.35582049399577176 0.3605423047534137 1.5381917853814362 7.245521068122745e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.147448689510007" sigma-channel="3.754989199769562" sigma-noise="0.15527535281058666" total="7.205218922124074">
        <stand>9.848037344001653e-08 3.3744556388816585e-05 4.274648027890032 8.120924433516956e-05 1.4166921694695928e-20 4.397247213169204 0.0006393221014110239 0.4274648027890032</stand>
        <channel-parameters>0.24098777558792142 3.2382867289669615 0.33367937652780705 0.2015740044477019 0.1889187021391002 0.0004819425215874499 1.835130330391854</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203357551773" sigma-channel="4.769607732698381" sigma-noise="0.15443319089880647" total="8.987745051894288">
        <stand>7.761153430724229e-08 3.9343654552532435e-09 0.0003782094640344215 9.468396676424773e-09 2.7386226725104817e-20 4.39668353154479 6.218981215806405 3.782094640344214e-05</stand>
        <channel-parameters>0.2709673486131727 0.0003738856329276823 4.3733493453533686e-05 0.36449190544136295 0.36389201811377325 4.733969023561389 0.00010991219766893627</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147314627373032" sigma-channel="3.464085873111491" sigma-noise="0.15308884479350324" total="7.057818661499122">
        <stand>1.372357173667388e-07 3.3749411274594186e-05 4.275499932872609 8.12209280450039e-05 1.0159293761375385e-20 4.396223172513042 0.0005146691224456901 0.42754999328726084</stand>
        <channel-parameters>0.24164899454120994 3.1657790044087006 0.3315751957706069 0.18812557733777677 0.20190918381658823 0.0003984981590972642 1.3165254172873484</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.61633678749659" sigma-channel="4.651362569846005" sigma-noise="0.14934059247053816" total="8.925584710779331">
        <stand>1.5224395412212157e-07 2.689694885194059e-09 0.0004574503018710932 6.472987423586392e-09 4.2887864494032064e-20 4.397847095242024 6.21832186173181 4.5745030187109306e-05</stand>
        <channel-parameters>0.27285575721868177 0.0002679009906510347 3.26469741392521e-05 0.3558204939957718 0.3605423047534137 4.615639110063357 0.0002174155666680503</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252106736898" sigma-channel="3.7545664879423764" sigma-noise="0.15527535281058666" total="7.2048309078944826">
        <stand>9.848037344001653e-08 3.3744556388816585e-05 4.274884942599889 8.120924433516956e-05 3.1435348367921044e-21 4.396739742445392 0.0006387933100527051 0.42748849425998875</stand>
        <channel-parameters>0.24098777558792142 3.237916587244161 0.33367937652780705 0.2015740044477019 0.1889187021391002 0.0004815439008608095 1.8349185445012928</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615330068750529" sigma-channel="4.769069743993476" sigma-noise="0.15443319089880647" total="8.986719528812564">
        <stand>7.761153430724229e-08 3.9343654552532435e-09 0.0006150938529302075 9.468396676424773e-09 1.6362839867200988e-20 4.396177946757514 6.218269142963736 6.150938529302075e-05</stand>
        <channel-parameters>0.2709673486131727 0.00037088538800991716 4.3733493453533686e-05 0.36449190544136295 0.36389201811377325 4.733426984493777 0.00010989955861163801</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786415063288" sigma-channel="3.463690725238385" sigma-noise="0.15308884479350324" total="7.057164647853217">
        <stand>1.372357173667388e-07 3.3749411274594186e-05 4.275263073298281 8.122092804500388e-05 1.0159293761375385e-20 4.395717219148921 0.0005143748118325204 0.4275263073298279</stand>
        <channel-parameters>0.24164899454120994 3.165409631707565 0.3315751957706069 0.18812557733777677 0.20190918381658823 0.00039827028018936763 1.3163739007610735</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.615460126258673" sigma-channel="4.650834778479821" sigma-noise="0.14934059247053816" total="8.924561596174495">
        <stand>1.5224395412212157e-07 2.689694885195301e-09 0.00022050320410153817 6.472987423571694e-09 3.186447763612825e-20 4.397342060469 6.217605301782843 2.205032041015381e-05</stand>
        <channel-parameters>0.27285575721868177 0.0002713557423806065 3.26469741392521e-05 0.3558204939957718 0.3605423047534137 4.615107233103834 0.0002173905993558663</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.294799087408842" sigma-channel="7.460521622405165" sigma-noise="0.15527535281058666" total="14.382127030217568">
        <stand>9.848037344001653e-08 3.374455638881658e-05 8.549414526126244 8.120924433516957e-05 6.287069673584209e-21 8.794240690976503 0.0012783798071428882 0.8549414526126242</stand>
        <channel-parameters>0.24098777558792142 6.476388387072524 0.33367937652780705 0.2015740044477019 0.1889187021391002 0.0009636857328115794 3.6701547678384276</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.231970069307625" sigma-channel="9.485537127988183" sigma-noise="0.15443319089880647" total="17.944697724096017">
        <stand>7.76115343072423e-08 3.9343654552528175e-09 0.000874874112106411 9.468396676426955e-09 3.2725679734401976e-20 8.793114270695943 12.437606395191477 8.748741121064107e-05</stand>
        <channel-parameters>0.2709673486131727 0.0007462711433964821 4.373349345353367e-05 0.3644919054413629 0.3638920181137732 9.467667027588973 0.00021981807580922342</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294365137497346" sigma-channel="6.874833920489669" sigma-noise="0.15308884479350324" total="14.086809140569262">
        <stand>1.3723571736673885e-07 3.374941127459419e-05 8.550881422969825 8.12209280450039e-05 1.728186193056879e-21 8.792193368344023 0.0010291910895847956 0.8550881422969824</stand>
        <channel-parameters>0.24164899454121 6.331373322466834 0.3315751957706069 0.18812557733777674 0.20190918381658823 0.00079688237874058 2.6329750763115594</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235242977923" sigma-channel="9.248926287126492" sigma-noise="0.14934059247053816" total="17.820940788148015">
        <stand>1.5224395412212157e-07 2.689694885193817e-09 0.0007964140618290841 6.4729874235794455e-09 3.0658794698545013e-20 8.795441673097535 12.436285443489137 7.96414061829084e-05</stand>
        <channel-parameters>0.27285575721868177 0.0005375293571668551 3.26469741392521e-05 0.35582049399577187 0.3605423047534137 9.231012281646953 0.0004348186496800087</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.294602486387095" sigma-channel="7.46009612018255" sigma-noise="0.15527535281058666" total="14.381738241806133">
        <stand>9.848037344001653e-08 3.3744556388816585e-05 8.549651414853596 8.120924433516957e-05 6.287069673584209e-21 8.793733220252687 0.0012778510157845696 0.8549651414853595</stand>
        <channel-parameters>0.24098777558792142 6.476018245349721 0.33367937652780705 0.2015740044477019 0.1889187021391002 0.0009632871120849392 3.6699429819478664</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.231096780504588" sigma-channel="9.484996109907367" sigma-noise="0.15443319089880647" total="17.943670470461342">
        <stand>7.76115343072423e-08 3.934365455254058e-09 0.0011117325218228476 9.468396676426955e-09 3.2725679734401976e-20 8.792608685908665 12.436894322348808 0.0001111732521822847</stand>
        <channel-parameters>0.2709673486131727 0.000743270898478717 4.373349345353367e-05 0.3644919054413629 0.3638920181137732 9.46712498852136 0.00021980543675192515</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.293836943435268" sigma-channel="6.874435718074535" sigma-noise="0.15308884479350324" total="14.086153819553191">
        <stand>1.3723571736673885e-07 3.37494112745942e-05 8.550644589371954 8.122092804500388e-05 1.728186193056879e-21 8.791687414979899 0.0010288967789716258 0.8550644589371952</stand>
        <channel-parameters>0.24164899454121 6.331003949765697 0.3315751957706069 0.18812557733777674 0.20190918381658823 0.0007966544998326836 2.6328235597852836</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.231358581741091" sigma-channel="9.248395440605114" sigma-noise="0.14934059247053816" total="17.819915967364796">
        <stand>1.5224395412212157e-07 2.689694885193817e-09 0.000559492950116179 6.4729874235794455e-09 3.0658794698545013e-20 8.794936638324511 12.435568883540167 5.5949295011617886e-05</stand>
        <channel-parameters>0.27285575721868177 0.000540984108896427 3.26469741392521e-05 0.35582049399577187 0.3605423047534137 9.230480404687428 0.0004347936823678247</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.491266296979536" sigma-channel="12.41648097050602" sigma-noise="0.15527535281058666" total="23.96007313385871">
        <stand>9.848037344001653e-08 3.374455638881658e-05 14.249103203915881 8.12092443351696e-05 1.6860301821428446e-21 14.656898661386233 0.0021304567481187087 1.4249103203915878</stand>
        <channel-parameters>0.2409877755879214 10.793857264546604 0.33367937652780705 0.20157400444770193 0.18891870213910023 0.0016060100144437532 6.116854017767192</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.386325685417308" sigma-channel="15.78999305496953" sigma-noise="0.15443319089880647" total="29.896709887419313">
        <stand>7.761153430724229e-08 3.934365455252798e-09 0.0015371071158309746 9.468396676429596e-09 5.7413473218249085e-22 14.655021922897483 20.729106634371572 0.00015371071158309745</stand>
        <channel-parameters>0.2709673486131727 0.0012427851573548819 4.3733493453533686e-05 0.36449190544136295 0.3638920181137733 15.779264366292418 0.00036635924666293966</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.490432475479217" sigma-channel="11.43894051953185" sigma-noise="0.15308884479350324" total="23.46765048819249">
        <stand>1.3723571736673883e-07 3.374941127459419e-05 14.251390062961232 8.122092804500388e-05 1.407758459226514e-21 14.653486962785335 0.0017152203791036024 1.425139006296123</stand>
        <channel-parameters>0.24164899454120997 10.552165746544345 0.33157519577060696 0.18812557733777674 0.20190918381658823 0.0013280613382650013 4.388241288343841</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.386766517386622" sigma-channel="15.395598402021552" sigma-noise="0.14934059247053816" total="29.69064948729129">
        <stand>1.5224395412212155e-07 2.6896948851966752e-09 0.0012483522652445508 6.472987423574087e-09 4.0189431252774365e-21 14.658901110238222 20.726903552498907 0.0001248352265244551</stand>
        <channel-parameters>0.27285575721868177 0.000897033845854616 3.26469741392521e-05 0.3558204939957718 0.36054230475341364 15.384843177091751 0.0007246894270292865</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.491069652698894" sigma-channel="12.416054865814575" sigma-noise="0.15527535281058666" total="23.95968414603719">
        <stand>9.848037344001653e-08 3.3744556388816585e-05 14.24934003105052 8.12092443351696e-05 1.920253604378426e-21 14.656391190662417 0.00212992795676039 1.424934003105052</stand>
        <channel-parameters>0.2409877755879214 10.793487122823803 0.33367937652780705 0.20157400444770193 0.18891870213910023 0.0016056113937171126 6.116642231876633</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.385452396610198" sigma-channel="15.789451383972953" sigma-noise="0.15443319089880647" total="29.89568226346171">
        <stand>7.761153430724229e-08 3.934365455252668e-09 0.00177390394071779 9.468396676430746e-09 8.037886250554873e-21 14.654516338110202 20.728394561528905 0.000177390394071779</stand>
        <channel-parameters>0.2709673486131727 0.0012397849124371168 4.3733493453533686e-05 0.36449190544136295 0.3638920181137733 15.778722327224807 0.00036634660760564134</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.48990432467425" sigma-channel="11.4385416562643" sigma-noise="0.15308884479350324" total="23.46699492160848">
        <stand>1.3723571736673883e-07 3.374941127459419e-05 14.251153290941735 8.12209280450039e-05 3.491975467650465e-22 14.652981009421211 0.0017149260684904328 1.4251153290941736</stand>
        <channel-parameters>0.24164899454120997 10.551796373843212 0.33157519577060696 0.18812557733777674 0.20190918381658823 0.0013278334593571047 4.388089771817565</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.385889856152545" sigma-channel="15.395066896839776" sigma-noise="0.14934059247053816" total="29.68962430141951">
        <stand>1.5224395412212155e-07 2.6896948851962227e-09 0.001011492754664221 6.472987423574661e-09 5.7413473218249085e-22 14.658396075465198 20.72618699254994 0.0001011492754664221</stand>
        <channel-parameters>0.27285575721868177 0.0009004885975841879 3.26469741392521e-05 0.3558204939957718 0.36054230475341364 15.384311300132225 0.0007246644597171025</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.538801893660968" sigma-channel="1.651851389923121" sigma-noise="0.15527535281058666" total="3.0328597898415808">
        <stand>3.188679790549418e-08 3.468448750356992e-09 2.8584740095719402e-05 8.347127127290283e-09 3.1003275537854506e-21 1.4659182279643392 2.0728238717636263 2.85847400957194e-06</stand>
        <channel-parameters>0.2409877755879214 0.00010939022300942475 3.429737831495916e-05 0.3491859096264331 0.32710785334343306 1.5625644121478157 6.28821430864292e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.0492781404362934" sigma-channel="1.239222436717583" sigma-noise="0.15443319089880647" total="2.399804732678366">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481143e-05 1.4175268795111327e-20 1.465729705444022 0.0002411218410121038 0.14250854626352624</stand>
        <channel-parameters>0.2709673486131727 1.0650296905582972 0.37517082564366805 0.21047058316762682 0.21001107716289596 0.0001835450673744127 0.3143326277466674</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.5388482674447475" sigma-channel="1.6921969616028945" sigma-noise="0.15308884479350324" total="3.0549496356512122">
        <stand>1.6466376940533282e-08 2.7925382292496605e-09 0.00023693817483667187 6.720488980845542e-09 1.940575394776819e-20 1.4655763752923887 2.0731223689379563 2.3693817483667177e-05</stand>
        <channel-parameters>0.24164899454120997 8.935146495453019e-05 2.7435631470041513e-05 0.32595600295807226 0.3497045006869435 1.60517779593881 3.631540555711837e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.0496153312813647" sigma-channel="1.5578552624180073" sigma-noise="0.14934059247053816" total="2.5787862721494674">
        <stand>4.9617121127582414e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985088e-05 1.673414917031413e-22 1.466117376671683 0.00016413286848745477 0.14251707590481402</stand>
        <channel-parameters>0.27285575721868177 1.1278706909336007 0.40962202294372585 0.20549673632271503 0.2081470877453551 0.00012182998948635884 0.9094097666232995</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.5379233342016994" sigma-channel="1.651339979075185" sigma-noise="0.15527535281058666" total="3.031845809398617">
        <stand>3.188679790549418e-08 3.468448750356992e-09 0.00026550714825299837 8.347127127295181e-09 1.7798176697657218e-20 1.4654107572405262 2.07210667960176 2.6550714825299835e-05</stand>
        <channel-parameters>0.2409877755879214 0.00011249622528512625 3.429737831495916e-05 0.3491859096264331 0.32710785334343306 1.5620237685533125 6.286037458252618e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.0490829761489473" sigma-channel="1.2388775388726834" sigma-noise="0.15443319089880647" total="2.399459982979056">
        <stand>2.7002726282838563e-07 3.3751228627549864e-05 1.4253223547214746 8.122530166481143e-05 5.225803487604401e-22 1.4652241206567462 0.00024214637528336886 0.1425322354721474</stand>
        <channel-parameters>0.2709673486131727 1.064660369056335 0.37517082564366805 0.21047058316762682 0.21001107716289596 0.00018432495612715865 0.31422420271158563</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.53797002304593" sigma-channel="1.6916697368118343" sigma-noise="0.15308884479350324" total="3.0539277219222116">
        <stand>1.6466376940533282e-08 2.792538229250488e-09 7.090399794402121e-08 6.720488980850442e-09 1.940575394776819e-20 1.4650704219282653 2.0724045205197483 7.0903997943948e-09</stand>
        <channel-parameters>0.24164899454120997 8.526971741317552e-05 2.7435631470041513e-05 0.32595600295807226 0.3497045006869435 1.6046219800549908 3.630286857718275e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.0490876706626757" sigma-channel="1.5573918143729841" sigma-noise="0.14934059247053816" total="2.5780869182588115">
        <stand>4.9617121127582414e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 1.673414917031413e-22 1.4656123418986586 0.00016624926411626514 0.14249338042510176</stand>
        <channel-parameters>0.27285575721868177 1.1274831327546972 0.40962202294372585 0.20549673632271503 0.2081470877453551 0.0001234009146738794 0.9090965014220398</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.6155271140761265" sigma-channel="4.717669449032413" sigma-noise="0.15527535281058666" total="8.959730391633048">
        <stand>3.188679790549418e-08 3.468448750354825e-09 0.00032268047759494644 8.347127127287794e-09 2.0324369519260175e-20 4.397247213169205 6.217754423129012 3.226804775949464e-05</stand>
        <channel-parameters>0.24098777558792142 0.00033127667130397576 3.429737831495915e-05 0.34918590962643314 0.32710785334343306 4.687152592848944 0.00018862466075538457</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147639210087326" sigma-channel="3.376070806120067" sigma-noise="0.15443319089880647" total="7.015352561047129">
        <stand>2.7002726282838563e-07 3.375122862754986e-05 4.275493283840658 8.122530166481143e-05 1.56774104628132e-21 4.39668353154479 0.0007243900573075764 0.42754932838406573</stand>
        <channel-parameters>0.2709673486131727 3.194719750172929 0.37517082564366805 0.21047058316762682 0.2100110771628959 0.0005514150908759839 0.9428894582049205</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615666550496687" sigma-channel="4.844682021633905" sigma-noise="0.15308884479350324" total="9.027333886231144">
        <stand>1.646637694053328e-08 2.7925382292489036e-09 0.0004739434054165646 6.720488980855763e-09 2.5147101269593102e-20 4.396223172513042 6.218649258395661 4.7394340541656445e-05</stand>
        <channel-parameters>0.24164899454120994 0.00026397264732223587 2.743563147004151e-05 0.32595600295807226 0.3497045006869435 4.814977571932612 0.00010893367969141952</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318320065523" sigma-channel="4.383552067442408" sigma-noise="0.14934059247053816" total="7.552459831431836">
        <stand>4.961712112758244e-08 3.3747637844675936e-05 4.275275318497622 8.12166601298509e-05 5.020244751094239e-22 4.3978470952420246 0.0004945150010911748 0.4275275318497621</stand>
        <channel-parameters>0.27285575721868177 3.3832245146218995 0.4096220229437258 0.20549673632271503 0.20814708774535512 0.00036706089364659726 2.727916034668639</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.614648554615546" sigma-channel="4.717132303278872" sigma-noise="0.15527535281058666" total="8.958700810504618">
        <stand>3.188679790549418e-08 3.468448750357309e-09 0.0005595951874512065 8.347127127280446e-09 9.300982661356351e-21 4.396739742445392 6.2170372309671444 5.595951874512066e-05</stand>
        <channel-parameters>0.24098777558792142 0.00033438267357967726 3.429737831495915e-05 0.34918590962643314 0.32710785334343306 4.68661194925444 0.00018860289225148156</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.147444040391389" sigma-channel="3.3756910424257005" sigma-noise="0.15443319089880647" total="7.0149987779120755">
        <stand>2.7002726282838563e-07 3.375122862754986e-05 4.275730168229553 8.122530166481143e-05 1.56774104628132e-21 4.396177946757513 0.0007254145915788415 0.42757301682295534</stand>
        <channel-parameters>0.2709673486131727 3.194350428670966 0.37517082564366805 0.21047058316762682 0.2100110771628959 0.00055219497962873 0.9427810331698385</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614788306097376" sigma-channel="4.844129613821623" sigma-noise="0.15308884479350324" total="9.02629651942485">
        <stand>1.646637694053328e-08 2.7925382292489036e-09 0.0002370838310872828 6.720488980855763e-09 2.5147101269593102e-20 4.395717219148921 6.217931409977452 2.3708383108728285e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002598908997808812 2.743563147004151e-05 0.32595600295807226 0.3497045006869435 4.814421756048793 0.0001089211427114839</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147790664853355" sigma-channel="4.383058003549131" sigma-noise="0.14934059247053816" total="7.55174351616192">
        <stand>4.961712112758244e-08 3.374763784467593e-05 4.2750383713998525 8.12166601298509e-05 1.05213623827944e-20 4.397342060469001 0.0004966313967199852 0.4275038371399852</stand>
        <channel-parameters>0.27285575721868177 3.3828369564429956 0.4096220229437258 0.20549673632271503 0.20814708774535512 0.00036863181883411777 2.727602769467379</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.230614947026233" sigma-channel="9.389330948972372" sigma-noise="0.15527535281058666" total="17.892883439208443">
        <stand>3.188679790549418e-08 3.468448750357784e-09 0.0007638313013703519 8.34712712729876e-09 2.962535218061653e-20 8.794240690976501 12.435150250177092 7.638313013703518e-05</stand>
        <channel-parameters>0.24098777558792142 0.0006641063437458021 3.429737831495915e-05 0.34918590962643314 0.32710785334343306 9.374034863900636 0.00037723843725881765</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.295180835144132" sigma-channel="6.684393409471765" sigma-noise="0.15443319089880647" total="13.995586326836625">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 8.551105022865352 8.122530166481143e-05 1.4158868950466463e-20 8.793114270695943 0.0014492923817507855 0.8551105022865353</stand>
        <channel-parameters>0.2709673486131727 6.389254839594878 0.37517082564366805 0.21047058316762685 0.21001107716289588 0.0011032201261283413 1.8857247038923</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.230893977398338" sigma-channel="9.644564209080638" sigma-noise="0.15308884479350324" total="18.028343970765267">
        <stand>1.6466376940533275e-08 2.7925382292483895e-09 0.0008294440354395237 6.720488980852719e-09 2.824742882337855e-20 8.792193368344023 12.436939592582219 8.294440354395233e-05</stand>
        <channel-parameters>0.24164899454121 0.0005259044208737944 2.743563147004151e-05 0.32595600295807237 0.34970450068694353 9.629677235923316 0.00021786109089287124</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296372801439112" sigma-channel="8.710591237456018" sigma-noise="0.14934059247053816" total="15.069754025549871">
        <stand>4.961712112758244e-08 3.374763784467593e-05 8.550432150453332 8.121666012985088e-05 1.2027435808122673e-20 8.795441673097537 0.0009900881999967547 0.8550432150453329</stand>
        <channel-parameters>0.27285575721868177 6.766255250154346 0.40962202294372585 0.20549673632271503 0.20814708774535517 0.0007349072498869547 5.455675436736647</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.22973638756405" sigma-channel="9.3887911864061" sigma-noise="0.15527535281058666" total="17.891852358317173">
        <stand>3.188679790549418e-08 3.4684487503590257e-09 0.0010007200287219542 8.347127127291413e-09 4.064873903852035e-20 8.793733220252687 12.434433058015221 0.00010007200287219539</stand>
        <channel-parameters>0.24098777558792142 0.0006672123460215037 3.429737831495915e-05 0.34918590962643314 0.32710785334343306 9.37349422030613 0.00037721666875491444</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294985647198859" sigma-channel="6.684009807334469" sigma-noise="0.15443319089880647" total="13.995231644378755">
        <stand>2.7002726282838563e-07 3.3751228627549864e-05 8.551341881275068 8.122530166481143e-05 1.891129162324501e-20 8.792608685908665 0.0014503169160220504 0.855134188127507</stand>
        <channel-parameters>0.2709673486131727 6.388885518092914 0.37517082564366805 0.21047058316762685 0.21001107716289588 0.0011040000148810868 1.8856162788572188</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230015733000167" sigma-channel="9.64400925095994" sigma-noise="0.15308884479350324" total="18.027305119025243">
        <stand>1.6466376940533275e-08 2.7925382292483895e-09 0.000592610437568171 6.720488980860068e-09 1.7224041965474725e-20 8.791687414979899 12.436221744164008 5.9261043756817086e-05</stand>
        <channel-parameters>0.24164899454121 0.0005218226733324396 2.743563147004151e-05 0.32595600295807237 0.34970450068694353 9.629121420039494 0.00021784855391293554</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.295845164477415" sigma-channel="8.71009398198668" sigma-noise="0.14934059247053816" total="15.069036070578724">
        <stand>4.961712112758244e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 1.0040489502188477e-21 8.794936638324511 0.0009922045956255647 0.8550195229341615</stand>
        <channel-parameters>0.27285575721868177 6.765867691975443 0.40962202294372585 0.20549673632271503 0.20814708774535517 0.0007364781750744749 5.455362171535387</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.384065391394927" sigma-channel="15.632393804836148" sigma-noise="0.15527535281058666" total="29.811853721284823">
        <stand>3.188679790549418e-08 3.4684487503551326e-09 0.0013520458744239955 8.347127127294741e-09 3.4448083930949455e-21 14.656898661386235 20.725011352907863 0.00013520458744239954</stand>
        <channel-parameters>0.2409877755879214 0.0011078792403349045 3.429737831495915e-05 0.34918590962643314 0.32710785334343306 15.62321122530289 0.0006287234725967284</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.491903014246184" sigma-channel="11.11635919834902" sigma-noise="0.15443319089880647" total="23.31341632156132">
        <stand>2.7002726282838563e-07 3.375122862754986e-05 14.251920688371241 8.122530166481144e-05 6.1312991833804975e-21 14.65502192289748 0.0024158288143417313 1.4251920688371242</stand>
        <channel-parameters>0.2709673486131727 10.648634958824141 0.375170825643668 0.21047058316762685 0.2100110771628959 0.0018389601731314841 3.1428383648088074</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.3845305470338" sigma-channel="16.058213509094923" sigma-noise="0.15308884479350324" total="30.0377104385699">
        <stand>1.646637694053328e-08 2.79253822925119e-09 0.0013034314039195704 6.720488980845868e-09 2.2965389287299634e-21 14.653486962785333 20.72799337149763 0.00013034314039195703</stand>
        <channel-parameters>0.24164899454120997 0.0008751467856092059 2.743563147004151e-05 0.32595600295807226 0.3497045006869436 16.04927678791092 0.0003630976391614734</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.493778767748967" sigma-channel="14.497401934475073" sigma-noise="0.14934059247053816" total="25.10362391456101">
        <stand>4.9617121127582434e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985086e-05 1.4581143924629788e-21 14.65890111023822 0.0016508524652041944 1.4250641246251081</stand>
        <channel-parameters>0.27285575721868177 11.276962897530943 0.40962202294372585 0.20549673632271503 0.20814708774535512 0.001225369058207431 9.092687972827328</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.383186831929127" sigma-channel="15.631853479050093" sigma-noise="0.15527535281058666" total="29.810822319592276">
        <stand>3.188679790549418e-08 3.468448750356523e-09 0.001588873009063181 8.347127127297039e-09 1.1482694643649817e-21 14.656391190662422 20.724294160745995 0.0001588873009063181</stand>
        <channel-parameters>0.2409877755879214 0.0011109852426106057 3.429737831495915e-05 0.34918590962643314 0.32710785334343306 15.62267058170839 0.0006287017040928254</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.49170778304034" sigma-channel="11.115974762174869" sigma-noise="0.15443319089880647" total="23.313061411776786">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 5.441104012172835e-21 14.6545163381102 0.0024168533486129966 1.425215748519613</stand>
        <channel-parameters>0.2709673486131727 10.64826563732218 0.375170825643668 0.21047058316762685 0.2100110771628959 0.0018397400618842302 3.1427299397737243</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.383652302638517" sigma-channel="16.057658002322384" sigma-noise="0.15308884479350324" total="30.03667126922013">
        <stand>1.646637694053328e-08 2.792538229250511e-09 0.001066659384426587 6.72048898084625e-09 1.1482694643649817e-21 14.65298100942121 20.727275523079417 0.00010666593844265867</stand>
        <channel-parameters>0.24164899454120997 0.0008710650380678512 2.743563147004151e-05 0.32595600295807226 0.3497045006869436 16.0487209720271 0.00036308510218153783</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.49325117405103" sigma-channel="14.496903990095488" sigma-noise="0.14934059247053816" total="25.102905640450263">
        <stand>4.9617121127582434e-08 3.3747637844675936e-05 14.250404386740504 8.121666012985086e-05 4.526146867563165e-21 14.658396075465195 0.0016529688608330048 1.42504043867405</stand>
        <channel-parameters>0.27285575721868177 11.27657533935204 0.40962202294372585 0.20549673632271503 0.20814708774535512 0.0012269399833949516 9.092374707626066</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.538801907520601" sigma-channel="1.651851390150508" sigma-noise="0.15527535281058666" total="3.0328598015673034">
        <stand>3.188679790549418e-08 3.4684487503567944e-09 0.00026550714825304944 8.347127127317995e-09 1.7798176697657218e-20 1.4659182279643388 2.0728238717636263 2.6550714825304937e-05</stand>
        <channel-parameters>0.2409877755879214 0.00011277162679116435 3.4297378314971113e-05 0.3491859096264333 0.32710785334343306 1.5625644121478157 6.288214308661006e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.0494445316511953" sigma-channel="1.2392194058802053" sigma-noise="0.15443319089880647" total="2.39994525659988">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 1.4253223547214746 8.122530166481144e-05 4.894197227189184e-22 1.4657297054440221 0.00024112184101184996 0.1425322354721474</stand>
        <channel-parameters>0.2709673486131727 1.0650261640056207 0.37517082564366805 0.21047058316762682 0.21001107716289596 0.00018354506737421945 0.3143326277466674</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.5388482562780523" sigma-channel="1.692196961399849" sigma-noise="0.15308884479350324" total="3.054949626258541">
        <stand>1.6466376940533285e-08 2.792538229258838e-09 7.090399824195896e-08 6.7204889808526816e-09 1.940575394776819e-20 1.465576375292389 2.0731223689379563 7.090399824194655e-09</stand>
        <channel-parameters>0.24164899454120997 8.541954444859788e-05 2.7435631470110818e-05 0.32595600295807226 0.34970450068694336 1.60517779593881 3.6315405557096085e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.0494489275938443" sigma-channel="1.5578569299665317" sigma-noise="0.14934059247053816" total="2.578655024158865">
        <stand>4.961712112758241e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 7.214736697793646e-21 1.4661173766716828 0.00016413286848720093 0.14249338042510176</stand>
        <channel-parameters>0.27285575721868177 1.1278729942100338 0.40962202294372585 0.20549673632271498 0.2081470877453551 0.00012182998948617044 0.9094097666232993</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.5379233203372684" sigma-channel="1.6513399788482916" sigma-noise="0.15527535281058666" total="3.03184579766928">
        <stand>3.188679790549418e-08 3.4684487503576224e-09 2.858474009577051e-05 8.347127127308196e-09 3.1003275537854506e-21 1.4654107572405266 2.07210667960176 2.8584740095770487e-06</stand>
        <channel-parameters>0.2409877755879214 0.00010911482150346408 3.4297378314971113e-05 0.3491859096264333 0.32710785334343306 1.5620237685533125 6.286037458270698e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.048916555572353" sigma-channel="1.2388805695051572" sigma-noise="0.15443319089880647" total="2.3993194300982696">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481144e-05 4.894197227189184e-22 1.4652241206567467 0.00024214637528311504 0.14250854626352624</stand>
        <channel-parameters>0.2709673486131727 1.0646638956090115 0.37517082564366805 0.21047058316762682 0.21001107716289596 0.00018432495612696545 0.31422420271158574</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.5379700342164897" sigma-channel="1.691669737014595" sigma-noise="0.15308884479350324" total="3.0539277313178337">
        <stand>1.6466376940533285e-08 2.79253822925801e-09 0.00023693817483696984 6.7204889808526816e-09 1.940575394776819e-20 1.4650704219282655 2.0724045205197483 2.3693817483696982e-05</stand>
        <channel-parameters>0.24164899454120997 8.920163791954899e-05 2.7435631470110818e-05 0.32595600295807226 0.34970450068694336 1.6046219800549908 3.6302868577160485e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.0492541036850094" sigma-channel="1.5573901469030247" sigma-noise="0.14934059247053816" total="2.5782181955179677">
        <stand>4.961712112758241e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985086e-05 7.483112446078121e-21 1.4656123418986584 0.00016624926411601136 0.14251707590481402</stand>
        <channel-parameters>0.27285575721868177 1.1274808294782648 0.40962202294372585 0.20549673632271498 0.2081470877453551 0.00012340091467369105 0.9090965014220398</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.6155271279369074" sigma-channel="4.717669449271068" sigma-noise="0.15527535281058666" total="8.959730403539997">
        <stand>3.188679790549418e-08 3.468448750356717e-09 0.0005595951874513599 8.347127127319485e-09 9.300982661356351e-21 4.397247213169204 6.217754423129012 5.5959518745135996e-05</stand>
        <channel-parameters>0.24098777558792142 0.0003346580750857928 3.429737831497111e-05 0.3491859096264333 0.32710785334343306 4.687152592848944 0.00018862466075592708</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805605682266" sigma-channel="3.3760674690020136" sigma-noise="0.15443319089880647" total="7.015496770077165">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 4.275730168229553 8.122530166481144e-05 1.4682591681567552e-21 4.396683531544791 0.0007243900573068149 0.42757301682295534</stand>
        <channel-parameters>0.2709673486131727 3.1947162236202526 0.37517082564366805 0.21047058316762682 0.2100110771628959 0.0005514150908754043 0.9428894582049208</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.615666539329068" sigma-channel="4.844682021421261" sigma-noise="0.15308884479350324" total="9.027333876695765">
        <stand>1.6466376940533285e-08 2.792538229256568e-09 0.00023708383108817662 6.720488980855131e-09 2.5147101269593102e-20 4.396223172513042 6.218649258395661 2.3708383108817657e-05</stand>
        <channel-parameters>0.24164899454120994 0.00026004072681674477 2.7435631470110818e-05 0.3259560029580723 0.3497045006869435 4.814977571932612 0.00010893367969135268</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.148151912007327" sigma-channel="4.383553845110893" sigma-noise="0.14934059247053816" total="7.552325394119701">
        <stand>4.9617121127582414e-08 3.3747637844675936e-05 4.2750383713998525 8.121666012985088e-05 1.1425950480330535e-20 4.397847095242024 0.0004945150010904133 0.4275038371399852</stand>
        <channel-parameters>0.27285575721868177 3.3832268178983322 0.4096220229437258 0.20549673632271495 0.20814708774535512 0.00036706089364603196 2.727916034668639</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.614648540753165" sigma-channel="4.717132303040387" sigma-noise="0.15527535281058666" total="8.958700798596404">
        <stand>3.188679790549418e-08 3.468448750356717e-09 0.0003226804775950997 8.347127127304788e-09 2.0324369519260175e-20 4.396739742445392 6.2170372309671444 3.226804775950997e-05</stand>
        <channel-parameters>0.24098777558792142 0.00033100126979809243 3.429737831497111e-05 0.3491859096264333 0.32710785334343306 4.68661194925444 0.00018860289225202395</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.147277635009537" sigma-channel="3.375694379533736" sigma-noise="0.15443319089880647" total="7.014854558460588">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 4.275493283840658 8.122530166481144e-05 1.4682591681567552e-21 4.396177946757515 0.00072541459157808 0.42754932838406573</stand>
        <channel-parameters>0.2709673486131727 3.194353955223642 0.37517082564366805 0.21047058316762682 0.2100110771628959 0.0005521949796281504 0.9427810331698389</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.614788317266283" sigma-channel="4.84412961403417" sigma-noise="0.15308884479350324" total="9.026296528961261">
        <stand>1.6466376940533285e-08 2.7925382292590514e-09 0.00047394340541745823 6.720488980847781e-09 2.5147101269593102e-20 4.39571721914892 6.217931409977452 4.739434054174582e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002638228202876958 2.7435631470110818e-05 0.3259560029580723 0.3497045006869435 4.814421756048793 0.00010892114271141707</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.147957082689502" sigma-channel="4.383056225884414" sigma-noise="0.14934059247053816" total="7.551877963951456">
        <stand>4.9617121127582414e-08 3.374763784467594e-05 4.275275318497622 8.121666012985088e-05 4.0256362242671125e-22 4.397342060468999 0.0004966313967192236 0.4275275318497621</stand>
        <channel-parameters>0.27285575721868177 3.382834653166563 0.4096220229437258 0.20549673632271495 0.20814708774535512 0.0003686318188335525 2.7276027694673783</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.230614960885895" sigma-channel="9.389330949212146" sigma-noise="0.15527535281058666" total="17.89288345113176">
        <stand>3.1886797905494186e-08 3.4684487503566004e-09 0.0010007200287222605 8.347127127318051e-09 4.064873903852035e-20 8.794240690976501 12.435150250177092 0.00010007200287222604</stand>
        <channel-parameters>0.24098777558792142 0.0006674877475277353 3.429737831497111e-05 0.34918590962643337 0.32710785334343306 9.374034863900636 0.0003772384372599026</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295347214936848" sigma-channel="6.684390038628393" sigma-noise="0.15443319089880647" total="13.995730882480593">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 8.551341881275068 8.122530166481144e-05 2.9365183363135104e-21 8.793114270695945 0.0014492923817492624 0.855134188127507</stand>
        <channel-parameters>0.2709673486131727 6.389251313042202 0.37517082564366805 0.21047058316762685 0.21001107716289588 0.0011032201261271816 1.8857247038923</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230893966231621" sigma-channel="9.644564208867036" sigma-noise="0.15308884479350324" total="18.02834396121702">
        <stand>1.6466376940533285e-08 2.7925382292587504e-09 0.0005926104375699585 6.720488980858805e-09 1.7224041965474725e-20 8.792193368344023 12.436939592582219 5.926104375699583e-05</stand>
        <channel-parameters>0.24164899454121 0.0005219725003689649 2.7435631470110814e-05 0.32595600295807237 0.3497045006869434 9.629677235923316 0.00021786109089273753</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.296206409186746" sigma-channel="8.710593026606363" sigma-noise="0.14934059247053816" total="15.069619289983674">
        <stand>4.9617121127582414e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 2.285190096066107e-20 8.795441673097535 0.0009900881999952318 0.8550195229341615</stand>
        <channel-parameters>0.27285575721868177 6.76625755343078 0.40962202294372585 0.20549673632271495 0.20814708774535517 0.0007349072498858243 5.455675436736645</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736373703586" sigma-channel="9.38879118616641" sigma-noise="0.15527535281058666" total="17.891852346393218">
        <stand>3.1886797905494186e-08 3.4684487503566004e-09 0.0007638313013706587 8.347127127303354e-09 2.962535218061653e-20 8.793733220252685 12.434433058015221 7.638313013706584e-05</stand>
        <channel-parameters>0.24098777558792142 0.0006638309422400353 3.429737831497111e-05 0.34918590962643337 0.32710785334343306 9.37349422030613 0.0003772166687559995</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.294819262513224" sigma-channel="6.684013178176601" sigma-noise="0.15443319089880647" total="13.99508708348597">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 8.551105022865352 8.122530166481144e-05 2.9365183363135104e-21 8.792608685908666 0.0014503169160205278 0.8551105022865353</stand>
        <channel-parameters>0.2709673486131727 6.388889044645591 0.37517082564366805 0.21047058316762685 0.21001107716289588 0.001104000014879928 1.8856162788572188</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.23001574416753" sigma-channel="9.644009251173491" sigma-noise="0.15308884479350324" total="18.027305128574014">
        <stand>1.6466376940533285e-08 2.792538229259992e-09 0.0008294440354413112 6.720488980844107e-09 2.824742882337855e-20 8.7916874149799 12.436221744164008 8.29444035441311e-05</stand>
        <channel-parameters>0.24164899454121 0.0005257545938399161 2.7435631470110814e-05 0.32595600295807237 0.3497045006869434 9.629121420039494 0.00021784855391280192</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.296011561618219" sigma-channel="8.710092192836921" sigma-noise="0.14934059247053816" total="15.069170811419154">
        <stand>4.9617121127582414e-08 3.374763784467594e-05 8.550432150453332 8.121666012985088e-05 1.1828514102757247e-20 8.794936638324511 0.0009922045956240418 0.8550432150453329</stand>
        <channel-parameters>0.27285575721868177 6.765865388699011 0.40962202294372585 0.20549673632271495 0.20814708774535517 0.0007364781750733446 5.455362171535387</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.384065405251146" sigma-channel="15.632393805076156" sigma-noise="0.15527535281058666" total="29.811853733208906">
        <stand>3.1886797905494186e-08 3.468448750357655e-09 0.0015888730090636916 8.34712712730718e-09 1.1482694643649817e-21 14.656898661386233 20.725011352907863 0.00015888730090636916</stand>
        <channel-parameters>0.2409877755879214 0.0011112606441169924 3.429737831497111e-05 0.3491859096264333 0.32710785334343306 15.62321122530289 0.0006287234725985369</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.492069351757323" sigma-channel="11.11635582017718" sigma-noise="0.15443319089880647" total="23.313560917381754">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 2.759133691885546e-21 14.65502192289748 0.002415828814339192 1.425215748519613</stand>
        <channel-parameters>0.2709673486131727 10.648631432271463 0.375170825643668 0.21047058316762685 0.2100110771628959 0.0018389601731295514 3.1428383648088074</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.38453053586986" sigma-channel="16.05821350888112" sigma-noise="0.15308884479350324" total="30.03771042902108">
        <stand>1.6466376940533285e-08 2.792538229257787e-09 0.0010666593844295665 6.720488980859647e-09 1.1482694643649817e-21 14.653486962785335 20.72799337149763 0.0001066659384429566</stand>
        <channel-parameters>0.24164899454120997 0.0008712148651052586 2.7435631470110818e-05 0.32595600295807226 0.3497045006869434 16.04927678791092 0.00036309763916125067</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.493612417782316" sigma-channel="14.497403726103947" sigma-noise="0.14934059247053816" total="25.103489146740014">
        <stand>4.9617121127582414e-08 3.374763784467594e-05 14.250404386740504 8.121666012985086e-05 1.2237858430181354e-21 14.65890111023822 0.001650852465201656 1.42504043867405</stand>
        <channel-parameters>0.27285575721868177 11.276965200807377 0.40962202294372585 0.20549673632271495 0.20814708774535512 0.001225369058205547 9.092687972827324</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.383186818072428" sigma-channel="15.631853478810136" sigma-noise="0.15527535281058666" total="29.810822307667813">
        <stand>3.1886797905494186e-08 3.4684487503577514e-09 0.001352045874424506 8.347127127306416e-09 3.4448083930949455e-21 14.65639119066242 20.724294160745995 0.0001352045874424506</stand>
        <channel-parameters>0.2409877755879214 0.001107603838829292 3.429737831497111e-05 0.3491859096264333 0.32710785334343306 15.62267058170839 0.0006287017040946338</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491541442594215" sigma-channel="11.115978140346463" sigma-noise="0.15443319089880647" total="23.312916812802893">
        <stand>2.7002726282838563e-07 3.375122862754985e-05 14.251920688371241 8.122530166481144e-05 3.610173493263962e-21 14.654516338110206 0.0024168533486104574 1.4251920688371242</stand>
        <channel-parameters>0.2709673486131727 10.648269163874856 0.375170825643668 0.21047058316762685 0.2100110771628959 0.0018397400618822978 3.142729939773725</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.383652313802845" sigma-channel="16.057658002536158" sigma-noise="0.15308884479350324" total="30.036671278769262">
        <stand>1.6466376940533285e-08 2.792538229257043e-09 0.00130343140392255 6.720488980859073e-09 2.2965389287299634e-21 14.65298100942121 20.727275523079417 0.00013034314039225495</stand>
        <channel-parameters>0.24164899454120997 0.0008749969585762099 2.7435631470110818e-05 0.32595600295807226 0.3497045006869434 16.0487209720271 0.0003630851021813151</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.49341752694998" sigma-channel="14.496902198466794" sigma-noise="0.14934059247053816" total="25.103040411439636">
        <stand>4.9617121127582414e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985088e-05 3.213388363106348e-23 14.658396075465193 0.0016529688608304667 1.4250641246251081</stand>
        <channel-parameters>0.27285575721868177 11.276573036075607 0.40962202294372585 0.20549673632271495 0.20814708774535512 0.0012269399833930677 9.092374707626066</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.5197954082656557" sigma-channel="1.1940368837757362" sigma-noise="0.15527535281058666" total="2.7927053934355492">
        <stand>7.187597114426842e-09 6.986305863356461e-06 0.2952110375306075 1.681315982703426e-05 1.0809950589179636e-21 2.5022685355879655 0.0001508143017420023 0.029521103753060742</stand>
        <channel-parameters>0.2409877755879214 0.22350715225871742 0.06908332585133453 0.34411532117541743 0.3224436809534275 0.00011368889752532156 1.0442871847499384</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.9328949105648447" sigma-channel="1.398867822528089" sigma-noise="0.15443319089880647" total="2.3909754349727526">
        <stand>2.7125098109855873e-08 1.686975710299458e-05 0.7122714404781494 4.059855493925177e-05 2.3826591385573373e-20 1.0365979129949006 1.4659957671014052 0.07122714404781492</stand>
        <channel-parameters>0.2709673486131727 0.5323314956247828 0.18752030542593207 0.047268250823425416 0.4674022939349986 1.1159349593292305 0.31441559971498817</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.781308149108881" sigma-channel="1.3653949429326109" sigma-noise="0.15308884479350324" total="2.249621805252577">
        <stand>9.016783611364623e-08 4.073520922832339e-05 1.7201492650181422 9.803286554282609e-05 1.5160429890066113e-21 0.4295998919895002 0.00012137804519318774 0.17201492650181416</stand>
        <channel-parameters>0.24164899454120997 1.273832092164432 0.4002080174004565 0.05517155060141704 0.05915597014922185 9.398062843650373e-05 0.12865115534317328</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329145939879884" sigma-channel="1.6297747140152112" sigma-noise="0.14934059247053816" total="2.5327114045336008">
        <stand>1.692864990716847e-07 1.6878907579248395e-05 0.7126566666353508 4.062057636556175e-05 1.4295954831344022e-20 1.0365854795956557 1.4658414134767206 0.07126566666353505</stand>
        <channel-parameters>0.27285575721868177 0.5641063859048568 0.20487277656331343 0.4570326645166635 0.046805393784169085 1.0880419360134927 0.9091873454652242</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.518887628175287" sigma-channel="1.1937057303552343" sigma-noise="0.15527535281058666" total="2.7917447392711066">
        <stand>7.187597114426842e-09 6.986305863356461e-06 0.2948066196663864 1.6813159827034253e-05 2.8314703228825574e-20 2.501402568156835 0.00015044038978670235 0.02948066196663862</stand>
        <channel-parameters>0.2409877755879214 0.22342653663032547 0.06908332585133453 0.34411532117541743 0.3224436809534275 0.00011340703010639266 1.043925785198926</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.932384079465201" sigma-channel="1.3984664332106602" sigma-noise="0.15443319089880647" total="2.3903276356681116">
        <stand>2.7125098109855873e-08 1.6869757102994576e-05 0.7124389760981552 4.059855493925177e-05 2.3826591385573373e-20 1.0362411350184841 1.4654922555656573 0.07124389760981552</stand>
        <channel-parameters>0.2709673486131727 0.5321439463457872 0.18752030542593207 0.047268250823425416 0.4674022939349986 1.1155516798288554 0.31430761037939314</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.781204299822571" sigma-channel="1.3649833990982414" sigma-noise="0.15308884479350324" total="2.249289806121126">
        <stand>9.016783611364623e-08 4.073520922832339e-05 1.7200798329672617 9.803286554282609e-05 3.211881539773594e-22 0.42945005955985677 0.0001211699361628401 0.1720079832967261</stand>
        <channel-parameters>0.24164899454120997 1.27339548915857 0.4002080174004565 0.05517155060141704 0.05915597014922185 9.381949371544066e-05 0.1286062854134884</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.9324004551417489" sigma-channel="1.6292805578279768" sigma-noise="0.14934059247053816" total="2.5320010402264317">
        <stand>1.692864990716847e-07 1.6878907579248395e-05 0.7128242000974424 4.062057636556176e-05 1.4295954831344022e-20 1.036226869565214 1.4653347290776784 0.07128242000974423</stand>
        <channel-parameters>0.27285575721868177 0.5639106007579562 0.20487277656331343 0.4570326645166635 0.046805393784169085 1.087665842208656 0.9088730747551859</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.558478431711288" sigma-channel="3.2476577948344847" sigma-noise="0.15527535281058666" total="8.228121765639129">
        <stand>7.187597114426845e-09 6.9863058633564595e-06 0.8852286881572424 1.681315982703426e-05 1.880378853905376e-20 7.505939639332767 0.0004520689932707071 0.08852286881572423</stand>
        <channel-parameters>0.24098777558792142 0.6704408411477603 0.06908332585133452 0.3441153211754175 0.3224436809534274 0.0003407848251570358 3.1325001546988025</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.798173874712355" sigma-channel="3.869602166814278" sigma-noise="0.15443319089880647" total="6.972552676119545">
        <stand>2.7125098109855866e-08 1.6869757102994576e-05 2.136981859776315 4.0598554939251764e-05 2.7386226725104817e-20 3.109436961008285 4.397483789768468 0.21369818597763143</stand>
        <channel-parameters>0.2709673486131727 1.5968069375953529 0.187520305425932 0.04726825082342539 0.4674022939349986 3.3474215984873164 0.9431388098093697</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.3438205854103" sigma-channel="3.8696933437742156" sigma-noise="0.15308884479350324" total="6.599574320992647">
        <stand>9.016783611364622e-08 4.073520922832338e-05 5.1603783618755195 9.803286554282609e-05 4.5481289670198335e-21 1.2886498435388574 0.0003639260265492156 0.516037836187552</stand>
        <channel-parameters>0.24164899454120994 3.8210596734874334 0.4002080174004565 0.05517155060141706 0.05915597014922184 0.0002817807505884481 0.3859085960998351</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.798229617040524" sigma-channel="4.6131027303483" sigma-noise="0.14934059247053816" total="7.410970658775562">
        <stand>1.6928649907168464e-07 1.6878907579248395e-05 2.1381375360899697 4.062057636556175e-05 2.6352784207176333e-20 3.1093978287565256 4.39701755603112 0.2138137536089969</stand>
        <channel-parameters>0.27285575721868177 1.6921233725676699 0.20487277656331349 0.4570326645166635 0.04680539378416908 3.2637497142356415 2.727247765685634</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.557570653173584" sigma-channel="3.2472925684248635" sigma-noise="0.15527535281058666" total="8.227143710781306">
        <stand>7.187597114426845e-09 6.986305863356458e-06 0.8848242834337388 1.681315982703426e-05 3.2429851767538905e-21 7.505073671901635 0.00045169508131540705 0.08848242834337387</stand>
        <channel-parameters>0.24098777558792142 0.6703602255193681 0.06908332585133452 0.3441153211754175 0.3224436809534274 0.0003405029577381068 3.132138755147791</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.797663041583765" sigma-channel="3.8691668960063175" sigma-noise="0.15443319089880647" total="6.971886317442982">
        <stand>2.7125098109855866e-08 1.686975710299458e-05 2.137149389952599 4.0598554939251764e-05 3.289792015405673e-20 3.1090801830318684 4.3969802782327205 0.2137149389952599</stand>
        <channel-parameters>0.2709673486131727 1.596619388316357 0.187520305425932 0.04726825082342539 0.4674022939349986 3.3470383189869417 0.9430308204737744</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.343716738324165" sigma-channel="3.869257753592283" sigma-noise="0.15308884479350324" total="6.599234829704128">
        <stand>9.016783611364622e-08 4.073520922832338e-05 5.1603089320806905 9.803286554282609e-05 1.7922822525438777e-21 1.2885000111092137 0.00036371791751886796 0.5160308932080689</stand>
        <channel-parameters>0.24164899454120994 3.8206230704815725 0.4002080174004565 0.05517155060141706 0.05915597014922184 0.000281619615867385 0.38586372617015025</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.797715476164253" sigma-channel="4.612579034961414" sigma-noise="0.14934059247053816" total="7.410242419035933">
        <stand>1.6928649907168464e-07 1.6878907579248395e-05 2.1383050641084096 4.062057636556176e-05 3.737617106508016e-20 3.109039218726084 4.396510871632077 0.21383050641084095</stand>
        <channel-parameters>0.27285575721868177 1.6919275874207695 0.20487277656331349 0.4570326645166635 0.04680539378416908 3.2633736204308046 2.726933494975596</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.116502969240056" sigma-channel="6.42892321407867" sigma-noise="0.15527535281058666" total="16.427532564166583">
        <stand>7.187597114426843e-09 6.9863058633564595e-06 1.7702551517771419 1.681315982703426e-05 2.6584190220203693e-20 15.011446294949964 0.0009039510305637641 0.17702551517771417</stand>
        <channel-parameters>0.24098777558792142 1.3408413744813241 0.06908332585133452 0.34411532117541743 0.32244368095342746 0.000681428716604607 6.2648196096221</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596092331237283" sigma-channel="7.674897786255427" sigma-noise="0.15443319089880647" total="13.906734447543743">
        <stand>2.7125098109855866e-08 1.686975710299458e-05 4.2740474938273145 4.0598554939251764e-05 2.7213986305450064e-20 6.21869553302836 8.794715823769062 0.4274047493827313</stand>
        <channel-parameters>0.2709673486131727 3.1935201005512073 0.18752030542593198 0.04726825082342539 0.4674022939349985 6.694651557224446 1.8862236249509414</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.687589241402405" sigma-channel="7.695415718214673" sigma-noise="0.15308884479350324" total="13.170703210667458">
        <stand>9.016783611364622e-08 4.073520922832338e-05 10.320722005046434 9.803286554282609e-05 1.927128923864156e-21 2.577224770862893 0.0007277479985832575 1.032072200504643</stand>
        <channel-parameters>0.24164899454121 7.641901045471937 0.4002080174004565 0.05517155060141705 0.05915597014922184 0.0005634809338163647 0.7717947572348276</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.596202161984952" sigma-channel="9.172543670468848" sigma-noise="0.14934059247053816" total="14.786134200014622">
        <stand>1.6928649907168467e-07 1.6878907579248395e-05 4.276358845375582 4.0620576365561744e-05 1.9635407840641187e-20 6.218616352497831 8.793781769862719 0.42763588453755813</stand>
        <channel-parameters>0.27285575721868177 3.3841488525618892 0.20487277656331349 0.4570326645166635 0.04680539378416908 6.527311381568864 5.454338396016248</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.115595195947568" sigma-channel="6.42855422608505" sigma-noise="0.15527535281058666" total="16.426552833770682">
        <stand>7.187597114426843e-09 6.9863058633564595e-06 1.7698507914048214 1.681315982703426e-05 2.6584190220203693e-20 15.010580327518836 0.0009035771186084639 0.1769850791404821</stand>
        <channel-parameters>0.24098777558792142 1.3407607588529324 0.06908332585133452 0.34411532117541743 0.32244368095342746 0.000681146849185678 6.26445821007109</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.595581491268579" sigma-channel="7.674458880529835" sigma-noise="0.15443319089880647" total="13.906066260450684">
        <stand>2.7125098109855866e-08 1.6869757102994576e-05 4.2742150056305155 4.059855493925177e-05 2.7213986305450064e-20 6.218338755051944 8.794212312233313 0.4274215005630514</stand>
        <channel-parameters>0.2709673486131727 3.1933325512722126 0.18752030542593198 0.04726825082342539 0.4674022939349985 6.69426827772407 1.8861156356153468</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687485401742796" sigma-channel="7.694977651293895" sigma-noise="0.15308884479350324" total="13.170362996545618">
        <stand>9.016783611364622e-08 4.073520922832338e-05 10.320652582865986 9.803286554282609e-05 6.340411219563713e-21 2.57707493843325 0.0007275398895529096 1.032065258286599</stand>
        <channel-parameters>0.24164899454121 7.6414644424660745 0.4002080174004565 0.05517155060141705 0.05915597014922184 0.0005633197990953015 0.7717498873051428</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595688014265018" sigma-channel="9.172016926101664" sigma-noise="0.14934059247053816" total="14.785404209199838">
        <stand>1.6928649907168467e-07 1.6878907579248395e-05 4.276526355021176 4.0620576365561744e-05 2.5147101269593102e-20 6.21825774246739 8.793275085463675 0.4276526355021175</stand>
        <channel-parameters>0.27285575721868177 3.3839530674149896 0.20487277656331349 0.4570326645166635 0.04680539378416908 6.526935287764028 5.454024125306211</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.193869017270842" sigma-channel="10.691060097949805" sigma-noise="0.15527535281058666" total="27.368849309252383">
        <stand>7.187597114426845e-09 6.986305863356461e-06 2.9502904136028785 1.6813159827034243e-05 3.3281171908142023e-21 25.018788502439566 0.0015064604136211736 0.2950290413602878</stand>
        <channel-parameters>0.2409877755879214 2.2347087522594116 0.06908332585133452 0.34411532117541743 0.32244368095342746 0.0011356205718680355 10.441245549519829</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.326650278386595" sigma-channel="12.76844693238052" sigma-noise="0.15443319089880647" total="23.16412091270742">
        <stand>2.7125098109855866e-08 1.6869757102994576e-05 7.123468348757038 4.059855493925177e-05 5.7413473218249085e-22 10.364373629055128 14.657691869103187 0.7123468348757037</stand>
        <channel-parameters>0.2709673486131727 5.322470984492347 0.187520305425932 0.047268250823425395 0.4674022939349985 11.157624835540618 3.143670045139704</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.812614112879654" sigma-channel="12.809936254768356" sigma-noise="0.15308884479350324" total="21.940991877761324">
        <stand>9.016783611364623e-08 4.073520922832338e-05 17.201180191992115 9.803286554282609e-05 2.1561590619621986e-22 4.2953246739616056 0.0012128439612953132 1.7201180191992116</stand>
        <channel-parameters>0.24164899454120997 12.736356208117943 0.4002080174004565 0.05517155060141704 0.05915597014922185 0.0009390811781202535 1.28630963874815</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.326832227040157" sigma-channel="15.268343196009317" sigma-noise="0.14934059247053816" total="24.630693260560925">
        <stand>1.6928649907168467e-07 1.6878907579248395e-05 7.127320600618002 4.062057636556175e-05 5.7413473218249085e-22 10.36424105081957 14.656134054971517 0.7127320600618001</stand>
        <channel-parameters>0.27285575721868177 5.640182825887515 0.20487277656331343 0.4570326645166635 0.04680539378416908 10.878726938013163 9.090459236457068</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.192961256412673" sigma-channel="10.690690292335432" sigma-noise="0.15527535281058666" total="27.36786923070438">
        <stand>7.187597114426845e-09 6.986305863356461e-06 2.9498861583670597 1.6813159827034247e-05 4.574435299017478e-22 25.01792253500844 0.0015060865016658734 0.29498861583670594</stand>
        <channel-parameters>0.2409877755879214 2.234628136631019 0.06908332585133452 0.34411532117541743 0.32244368095342746 0.0011353387044491065 10.440884149968818</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.326139422203575" sigma-channel="12.768007239351887" sigma-noise="0.15443319089880647" total="23.163452321297974">
        <stand>2.7125098109855866e-08 1.6869757102994576e-05 7.123635817006011 4.059855493925177e-05 5.7413473218249085e-22 10.364016851078713 14.657188357567442 0.7123635817006009</stand>
        <channel-parameters>0.2709673486131727 5.322283435213353 0.187520305425932 0.047268250823425395 0.4674022939349985 11.157241556040244 3.143562055804109</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.81251029082502" sigma-channel="12.809497653987338" sigma-noise="0.15308884479350324" total="21.940651521836234">
        <stand>9.016783611364623e-08 4.0735209228323396e-05 17.201110787861918 9.803286554282609e-05 1.5298461915827028e-21 4.295174841531961 0.0012126358522649653 1.720111078786192</stand>
        <channel-parameters>0.24164899454120997 12.735919605112079 0.4002080174004565 0.05517155060141704 0.05915597014922185 0.0009389200433991904 1.2862647688184665</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.3263180630975" sigma-channel="15.267815794273025" sigma-noise="0.14934059247053816" total="24.629962882968805">
        <stand>1.6928649907168467e-07 1.6878907579248395e-05 7.127488066709927 4.062057636556175e-05 5.7413473218249085e-22 10.363882440789132 14.655627370572477 0.7127488066709925</stand>
        <channel-parameters>0.27285575721868177 5.639987040740616 0.20487277656331343 0.4570326645166635 0.04680539378416908 10.878350844208327 9.09014496574703</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.7812193238424285" sigma-channel="1.399039935180623" sigma-noise="0.15527535281058666" total="2.2702787174816956">
        <stand>1.3208468263201167e-07 4.0735703437971604e-05 1.7201700973274487 9.803405490183299e-05 1.047844945597368e-21 0.42914709627086334 0.00015081430174182284 0.17201700973274486</stand>
        <channel-parameters>0.2409877755879214 1.3032127288889161 0.4028105739184887 0.059046630263622814 0.055272290202388726 0.00011368889752518624 0.17909861393622914</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.9327990979636123" sigma-channel="1.3991965769032053" sigma-noise="0.15443319089880647" total="2.391090342157274">
        <stand>8.263418630403087e-08 1.6875321135980726e-05 0.7125052493537558 4.061194527424551e-05 1.647766681363749e-20 1.0362569152171568 1.4659957671014052 0.07125052493537555</stand>
        <channel-parameters>0.2709673486131727 0.5325066676821096 0.1875821539255039 0.46820114522696166 0.04721873332081518 1.1159349593292305 0.3143637806500082</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.5198017575760177" sigma-channel="0.9457560220175434" sigma-noise="0.15308884479350324" total="2.695791450588462">
        <stand>1.0391277662839677e-07 6.993665918315166e-06 0.2955218261186799 1.6830872446947663e-05 7.060893539759737e-21 2.5022378786215973 0.00012137804519300823 0.029552182611867976</stand>
        <channel-parameters>0.24164899454120997 0.21870178601268048 0.0687101214048498 0.32122129350176953 0.34469867627032297 9.398062843636472e-05 0.7493386143641895</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.9329797100843185" sigma-channel="1.6314700893994867" sigma-noise="0.14934059247053816" total="2.533852368383422">
        <stand>4.601896563712684e-08 1.6875103776263106e-05 0.7124971951242111 4.0611422178958264e-05 2.1644879403279904e-20 1.0368175985243018 1.4658414134767206 0.07124971951242111</stand>
        <channel-parameters>0.27285575721868177 0.5639800960899386 0.20482660676971537 0.046173503862451386 0.4630784234073624 1.0880419360134927 0.9092898479159455</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.7811159480973071" sigma-channel="1.3986150551450025" sigma-noise="0.15527535281058666" total="2.269935798262867">
        <stand>1.3208468263201167e-07 4.073570343797161e-05 1.7201007383460734 9.803405490183299e-05 7.893861973866027e-22 0.42899880081985553 0.00015044038978652294 0.17201007383460729</stand>
        <channel-parameters>0.2409877755879214 1.3027651030458351 0.4028105739184887 0.059046630263622814 0.055272290202388726 0.00011340703010625738 0.17903672486396646</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.9322875276331661" sigma-channel="1.3987955497042717" sigma-noise="0.15443319089880647" total="2.3904421536130838">
        <stand>8.263418630403087e-08 1.6875321135980726e-05 0.7126727297348889 4.0611945274245504e-05 1.647766681363749e-20 1.0358986883304786 1.4654922555656573 0.07126727297348888</stand>
        <channel-parameters>0.2709673486131727 0.5323198627146841 0.1875821539255039 0.46820114522696166 0.04721873332081518 1.1155516798288554 0.3142558091887394</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.518894545165484" sigma-channel="0.9455321602950613" sigma-noise="0.15308884479350324" total="2.69486492986511">
        <stand>1.0391277662839677e-07 6.993665918315167e-06 0.29511741316089685 1.683087244694767e-05 7.636955604112029e-21 2.5013725200824823 0.00012116993616266068 0.02951174131608968</stand>
        <channel-parameters>0.24164899454120997 0.2186215777103315 0.0687101214048498 0.32122129350176953 0.34469867627032297 9.38194937153017e-05 0.7490794677081223</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324671508771551" sigma-channel="1.6309758597066852" sigma-noise="0.14934059247053816" total="2.53314313782792">
        <stand>4.601896563712684e-08 1.6875103776263106e-05 0.71266476634988 4.0611422178958264e-05 1.4295954831344022e-20 1.0364619815292617 1.4653347290776784 0.07126647663498799</stand>
        <channel-parameters>0.27285575721868177 0.5637826825110567 0.20482660676971537 0.046173503862451386 0.4630784234073624 1.087665842208656 0.9089755418967957</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.343554583221722" sigma-channel="3.9745772446881724" sigma-noise="0.15527535281058666" total="6.661452566299136">
        <stand>1.3208468263201167e-07 4.073570343797161e-05 5.160440931874132 9.803405490183302e-05 3.1435348367921044e-21 1.287292993361582 0.0004520689932701685 0.5160440931874132</stand>
        <channel-parameters>0.24098777558792142 3.9091905608236677 0.40281057391848873 0.05904663026362283 0.055272290202388746 0.00034078482515662983 0.5372339527364246</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.797885697630581" sigma-channel="3.8698804413543235" sigma-noise="0.15443319089880647" total="6.972467483152371">
        <stand>8.263418630403088e-08 1.687532113598073e-05 2.1376832311633636 4.061194527424549e-05 3.289792015405673e-20 3.1084125187647915 4.397483789768468 0.21376832311633634</stand>
        <channel-parameters>0.2709673486131727 1.597333198078903 0.1875821539255039 0.46820114522696166 0.04721873332081518 3.3474215984873164 0.9429833704887556</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558498047324755" sigma-channel="2.401644198674935" sigma-noise="0.15308884479350324" total="7.932352978961622">
        <stand>1.0391277662839676e-07 6.993665918315165e-06 0.8861610588279774 1.6830872446947673e-05 8.640930965284395e-22 7.5058482773256765 0.00036392602654867703 0.08861610588279777</stand>
        <channel-parameters>0.24164899454120994 0.6560251497356924 0.06871012140484979 0.3212212935017695 0.34469867627032297 0.0002817807505880311 2.247756696436501</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.798426545056864" sigma-channel="4.613739432160699" sigma-noise="0.14934059247053816" total="7.411521069176964">
        <stand>4.601896563712683e-08 1.6875103776263106e-05 2.137659159320741 4.061142217895825e-05 1.5329397349272507e-20 3.110097178577866 4.39701755603112 0.21376591593207409</stand>
        <channel-parameters>0.27285575721868177 1.6917428746909333 0.2048266067697154 0.046173503862451386 0.4630784234073624 3.2637497142356415 2.7275552377286867</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.343451209674597" sigma-channel="3.974128617789967" sigma-noise="0.15527535281058666" total="6.6611019761072985">
        <stand>1.3208468263201167e-07 4.073570343797161e-05 5.160371575146433 9.8034054901833e-05 3.87688122316148e-22 1.287144697910575 0.00045169508131486874 0.5160371575146433</stand>
        <channel-parameters>0.24098777558792142 3.908742934980587 0.40281057391848873 0.05904663026362283 0.055272290202388746 0.000340502957737701 0.5371720636641624</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.797374125271084" sigma-channel="3.8694454922561223" sigma-noise="0.15443319089880647" total="6.97180068392342">
        <stand>8.263418630403088e-08 1.6875321135980726e-05 2.13785070610257 4.0611945274245504e-05 1.6362839867200988e-20 3.108054291878114 4.3969802782327205 0.21378507061025698</stand>
        <channel-parameters>0.2709673486131727 1.5971463931114784 0.1875821539255039 0.46820114522696166 0.04721873332081518 3.3470383189869417 0.9428753990274871</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.557590836468505" sigma-channel="2.4013797483818267" sigma-noise="0.15308884479350324" total="7.931408458893747">
        <stand>1.0391277662839676e-07 6.993665918315167e-06 0.8857566590107525 1.6830872446947673e-05 2.291086681233609e-20 7.504982918786563 0.00036371791751832954 0.08857566590107528</stand>
        <channel-parameters>0.24164899454120994 0.6559449414333434 0.06871012140484979 0.3212212935017695 0.34469867627032297 0.00028161961586696814 2.247497549780434</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797913983819751" sigma-channel="4.613215186277018" sigma-noise="0.14934059247053816" total="7.4107937180324335">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 2.1378267251015313 4.0611422178958244e-05 3.737617106508016e-20 3.1097415615828257 4.396510871632077 0.21378267251015312</stand>
        <channel-parameters>0.27285575721868177 1.6915454611120517 0.2048266067697154 0.046173503862451386 0.4630784234073624 3.2633736204308046 2.7272409317095367</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.687057473811274" sigma-channel="7.906002273488646" sigma-noise="0.15527535281058666" total="13.294441689373176">
        <stand>1.3208468263201167e-07 4.0735703437971604e-05 10.320847181581229 9.8034054901833e-05 3.531222959108252e-21 2.574511838997661 0.0009039510305626871 1.0320847181581227</stand>
        <channel-parameters>0.24098777558792142 7.818157308725794 0.40281057391848885 0.05904663026362283 0.055272290202388746 0.0006814287166037953 1.0744369609367184</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515607449572" sigma-channel="7.675309459208565" sigma-noise="0.15443319089880647" total="13.906480759260205">
        <stand>8.263418630403089e-08 1.687532113598073e-05 4.275450208979844 4.061194527424549e-05 2.7213986305450064e-20 6.216645924086245 8.794715823769062 0.42754502089798424</stand>
        <channel-parameters>0.2709673486131727 3.194572993674094 0.1875821539255039 0.46820114522696177 0.04721873332081519 6.694651557224446 1.885912755246877</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116542484305624" sigma-channel="4.713275121327987" sigma-noise="0.15308884479350324" total="15.835032530549041">
        <stand>1.0391277662839676e-07 6.993665918315166e-06 1.7721198955720199 1.6830872446947673e-05 9.295200664846946e-21 15.011263875381797 0.0007277479985821805 0.17721198955720202</stand>
        <channel-parameters>0.24164899454121 1.3120101953202103 0.06871012140484979 0.3212212935017695 0.344698676270323 0.0005634809338155309 4.495383819544967</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.59659680785366" sigma-channel="9.17292730396342" sigma-noise="0.14934059247053816" total="14.786681691991573">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 4.275402110720371 4.061142217895825e-05 3.0658794698545013e-20 6.2200165486582115 8.793781769862719 0.427540211072037</stand>
        <channel-parameters>0.27285575721868177 3.3833870425924255 0.20482660676971537 0.0461735038624514 0.4630784234073624 6.527311381568864 5.454953322447799</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.686954107683324" sigma-channel="7.905551210503667" sigma-noise="0.15527535281058666" total="13.294090359133863">
        <stand>1.3208468263201167e-07 4.073570343797161e-05 10.320777832459903 9.803405490183302e-05 1.98047046984366e-21 2.574363543546653 0.0009035771186073871 1.0320777832459902</stand>
        <channel-parameters>0.24098777558792142 7.817709682882714 0.40281057391848885 0.05904663026362283 0.055272290202388746 0.0006811468491848664 1.0743750718644558</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.595004028249631" sigma-channel="7.674870869854778" sigma-noise="0.15443319089880647" total="13.905812126392396">
        <stand>8.263418630403089e-08 1.687532113598073e-05 4.2756176655520255 4.061194527424549e-05 2.7213986305450064e-20 6.216287697199568 8.794212312233313 0.4275617665552024</stand>
        <channel-parameters>0.2709673486131727 3.1943861887066687 0.1875821539255039 0.46820114522696177 0.04721873332081519 6.69426827772407 1.8858047837856087</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115635278700038" sigma-channel="4.713005627744163" sigma-noise="0.15308884479350324" total="15.834086273613313">
        <stand>1.0391277662839676e-07 6.993665918315165e-06 1.77171554010544 1.683087244694767e-05 1.728186193056879e-21 15.010398516842685 0.0007275398895518326 0.17717155401054405</stand>
        <channel-parameters>0.24164899454121 1.3119299870178613 0.06871012140484979 0.3212212935017695 0.344698676270323 0.0005633197990944676 4.4951246728889025</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.596084239773107" sigma-channel="9.172399955183069" sigma-noise="0.14934059247053816" total="14.78595256472562">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 4.275569658124174 4.0611422178958244e-05 2.5147101269593102e-20 6.219660931663172 8.793275085463675 0.4275569658124173</stand>
        <channel-parameters>0.27285575721868177 3.383189629013545 0.20482660676971537 0.0461735038624514 0.4630784234073624 6.526935287764028 5.454639016428649</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.811727991418273" sigma-channel="13.161206335742877" sigma-noise="0.15527535281058666" total="22.14721464851646">
        <stand>1.3208468263201167e-07 4.073570343797162e-05 17.201388843912646 9.8034054901833e-05 1.681544754547669e-21 4.290803633179096 0.001506460413619379 1.720138884391265</stand>
        <channel-parameters>0.2409877755879214 13.030112972595294 0.40281057391848873 0.059046630263622814 0.05527229020238874 0.0011356205718666829 1.7907076385371088</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.325688825660567" sigma-channel="12.769081072082603" sigma-noise="0.15443319089880647" total="23.163668311002276">
        <stand>8.263418630403088e-08 1.6875321135980726e-05 7.1258061889270685 4.0611945274245504e-05 4.593077857459927e-21 10.360957131181516 14.657691869103187 0.7125806188927066</stand>
        <channel-parameters>0.2709673486131727 5.324226054467681 0.18758215392550392 0.46820114522696166 0.04721873332081518 11.157624835540618 3.1431519349243726</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.19393506493618" sigma-channel="7.823039388749129" sigma-noise="0.15308884479350324" total="26.381011078587214">
        <stand>1.0391277662839677e-07 6.993665918315169e-06 2.9533983215635606 1.6830872446947663e-05 1.2296729667368034e-21 25.01848467278995 0.0012128439612935184 0.29533983215635606</stand>
        <channel-parameters>0.24164899454120997 2.186656922766235 0.0687101214048498 0.3212212935017695 0.34469867627032297 0.0009390811781188638 7.492219983689593</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.32749049670676" sigma-channel="15.268663860993115" sigma-noise="0.14934059247053816" total="24.631408559253096">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 7.125726055450296 4.0611422178958264e-05 1.7224041965474727e-21 10.36657570876534 14.656134054971517 0.7125726055450295</stand>
        <channel-parameters>0.27285575721868177 5.638912599794416 0.2048266067697154 0.04617350386245139 0.4630784234073624 10.878726938013163 9.091484102073277</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.811624642877863" sigma-channel="13.16075474790406" sigma-noise="0.15527535281058666" total="22.14686317265819">
        <stand>1.3208468263201167e-07 4.0735703437971604e-05 17.201319512822575 9.8034054901833e-05 2.126583273756509e-21 4.29065533772809 0.001506086501664079 1.720131951282257</stand>
        <channel-parameters>0.2409877755879214 13.029665346752221 0.40281057391848873 0.059046630263622814 0.05527229020238874 0.0011353387044477539 1.7906457494648462</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.32517723024553" sigma-channel="12.768641694243223" sigma-noise="0.15443319089880647" total="23.16299927269389">
        <stand>8.263418630403088e-08 1.6875321135980726e-05 7.12597360195938 4.0611945274245504e-05 4.0189431252774365e-21 10.360598904294838 14.657188357567442 0.7125973601959378</stand>
        <channel-parameters>0.2709673486131727 5.324039249500256 0.18758215392550392 0.46820114522696166 0.04721873332081518 11.157241556040244 3.143043963463103</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.19302787177783" sigma-channel="7.822768781423772" sigma-noise="0.15308884479350324" total="26.380064460690633">
        <stand>1.0391277662839677e-07 6.993665918315167e-06 2.9529940712322067 1.6830872446947663e-05 4.136230048410664e-21 25.017619314250844 0.001212635852263171 0.2952994071232207</stand>
        <channel-parameters>0.24164899454120997 2.1865767144638864 0.0687101214048498 0.3212212935017695 0.34469867627032297 0.0009389200433978009 7.491960837033528</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.326977912404004" sigma-channel="15.268135843101646" sigma-noise="0.14934059247053816" total="24.63067903981774">
        <stand>4.601896563712683e-08 1.6875103776263103e-05 7.1258935592906125 4.0611422178958264e-05 1.7224041965474727e-21 10.3662200917703 14.655627370572477 0.7125893559290611</stand>
        <channel-parameters>0.27285575721868177 5.638715186215534 0.2048266067697154 0.04617350386245139 0.4630784234073624 10.878350844208327 9.091169796054134</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.9326919482107556" sigma-channel="1.4666144203510385" sigma-noise="0.15527535281058666" total="2.431124525780354">
        <stand>8.499591378809235e-08 1.687715135093915e-05 0.7125836905136176 4.06163498475945e-05 3.1003275537854506e-21 1.0364099053568094 1.4657078159294146 0.07125836905136176</stand>
        <channel-parameters>0.2409877755879214 0.5399313343903568 0.16688787594236051 0.04533074887212372 0.42015816685642393 1.104899891870492 0.6116484349532918</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.7814262630959135" sigma-channel="1.395383170819768" sigma-noise="0.15443319089880647" total="2.2681321246140156">
        <stand>2.1869265274828115e-07 4.0738261755405676e-05 1.7202781609670859 9.804021171785977e-05 3.1518819372075017e-21 0.4295683529953768 0.00017049888887184317 0.17202781609670859</stand>
        <channel-parameters>0.2709673486131727 1.2855075511875722 0.4528370645917114 0.061641270603652064 0.06159152352091682 0.00012978596179378894 0.09212295755464293</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.9327365941850685" sigma-channel="1.4221493213293968" sigma-noise="0.15308884479350324" total="2.404457450041479">
        <stand>1.8515957053600154e-08 1.6868797032285483e-05 0.7122297430032055 4.059624444460795e-05 1.2056829375832309e-20 1.0364403713612416 1.4659188853055485 0.07122297430032053</stand>
        <channel-parameters>0.24164899454120997 0.5275033621929239 0.16572954807674467 0.41868212211170847 0.04535110063742092 1.135032104518409 0.4390205637232124</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.5200672781210667" sigma-channel="1.6718320920054777" sigma-noise="0.14934059247053816" total="3.0278811473826686">
        <stand>9.671836952954677e-08 6.986177891242365e-06 0.29520565606103255 1.6812851850880647e-05 7.181583080232742e-21 2.5025429525367002 0.00011605946432307904 0.02952056560610325</stand>
        <channel-parameters>0.27285575721868177 0.23348258719450046 0.08479681848034572 0.35073771609260174 0.35531873204056863 8.614681171769013e-05 1.5522884095471952</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.9321775411142252" sigma-channel="1.4661705346315117" sigma-noise="0.15527535281058666" total="2.430447802812955">
        <stand>8.499591378809235e-08 1.687715135093915e-05 0.7127511956063622 4.061634984759452e-05 1.7798176697657218e-20 1.036051443278703 1.4652006844883452 0.07127511956063623</stand>
        <channel-parameters>0.2409877755879214 0.53974763454474 0.16688787594236051 0.04533074887212372 0.42015816685642393 1.1045175991186134 0.611436806034311</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.7813233447113197" sigma-channel="1.3949703868573071" sigma-noise="0.15443319089880647" total="2.2677973562630185">
        <stand>2.1869265274828115e-07 4.0738261755405676e-05 1.7202087337054177 9.804021171785976e-05 5.225803487604401e-22 0.429422343891176 0.00017122334400261274 0.17202087337054175</stand>
        <channel-parameters>0.2709673486131727 1.285061717975198 0.4528370645917114 0.061641270603652064 0.06159152352091682 0.00013033742641942677 0.09209164523376774</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.932222020083773" sigma-channel="1.4217226709819397" sigma-noise="0.15308884479350324" total="2.403791480657348">
        <stand>1.8515957053600154e-08 1.6868797032285483e-05 0.7123972530604107 4.059624444460795e-05 4.7079048038964255e-21 1.0360824001974753 1.4654112898211695 0.07123972530604104</stand>
        <channel-parameters>0.24164899454120997 0.5273252707848799 0.16572954807674467 0.41868212211170847 0.04535110063742092 1.134639083337869 0.4388685465653527</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.5191616518314874" sigma-channel="1.6713235710671124" sigma-noise="0.14934059247053816" total="3.0268466297158705">
        <stand>9.671836952954677e-08 6.986177891242365e-06 0.2948011936623845 1.681285185088064e-05 7.516266063639025e-21 2.5016791546249166 0.00011755598202388445 0.02948011936623844</stand>
        <channel-parameters>0.27285575721868177 0.23340351287860014 0.08479681848034572 0.35073771609260174 0.35531873204056863 8.725762357052266e-05 1.551752609234481</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.797561411444916" sigma-channel="4.151939226877444" sigma-noise="0.15527535281058666" total="7.132631218445918">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 2.137918579354962 4.061634984759451e-05 3.685944980611592e-20 3.1088712539923224 4.396616316347174 0.21379185793549618</stand>
        <channel-parameters>0.24098777558792142 1.6196103033254534 0.16688787594236054 0.045330748872123725 0.42015816685642404 3.3143173828595973 1.834733675940895</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175858448324" sigma-channel="3.902789888890076" sigma-noise="0.15443319089880647" total="6.619352999598653">
        <stand>2.186926527482811e-07 4.073826175540568e-05 5.160765054511643 9.804021171785976e-05 1.1881056681946362e-21 1.2885590498819295 0.000512221121746299 0.5160765054511641</stand>
        <channel-parameters>0.2709673486131727 3.8560768203503426 0.4528370645917114 0.061641270603652064 0.06159152352091682 0.00038990935000700463 0.2763375603430536</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.797695182373339" sigma-channel="4.011638331520839" sigma-noise="0.15308884479350324" total="7.0519463784860505">
        <stand>1.8515957053600157e-08 1.6868797032285483e-05 2.136856741788267 4.059624444460796e-05 3.0658794698545013e-20 3.1089631429199587 4.397249060432266 0.2136856741788267</stand>
        <channel-parameters>0.24164899454120994 1.5823319951707275 0.1657295480767447 0.41868212211170847 0.04535110063742092 3.4047032923746867 1.3169096740117772</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.5592961950543165" sigma-channel="4.743714707072276" sigma-noise="0.14934059247053816" total="8.925698336781046">
        <stand>9.671836952954677e-08 6.986177891242362e-06 0.8852124992133672 1.681285185088066e-05 1.05213623827944e-20 7.5067650596983135 0.00034967491067004254 0.0885212499213367</stand>
        <channel-parameters>0.27285575721868177 0.7003686872676009 0.08479681848034573 0.35073771609260174 0.3553187320405687 0.00025955124700590294 4.656329428328871</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.79704700231867" sigma-channel="4.151468882167346" sigma-noise="0.15527535281058666" total="7.131939305819008">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 2.1380860790049767 4.061634984759451e-05 1.4812676090308266e-20 3.1085127919142157 4.396109184906104 0.21380860790049766</stand>
        <channel-parameters>0.24098777558792142 1.6194266034798372 0.16688787594236054 0.045330748872123725 0.42015816685642404 3.3139350901077185 1.8345220470219141</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.344072942263775" sigma-channel="3.9023471753840657" sigma-noise="0.15443319089880647" total="6.619008891058765">
        <stand>2.186926527482811e-07 4.073826175540569e-05 5.160695629505868 9.804021171785976e-05 1.1881056681946362e-21 1.288413040777729 0.0005129455768770686 0.5160695629505868</stand>
        <channel-parameters>0.2709673486131727 3.8556309871379684 0.4528370645917114 0.061641270603652064 0.06159152352091682 0.0003904608146326424 0.27630624802217846</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.797180606243322" sigma-channel="4.011184623774675" sigma-noise="0.15308884479350324" total="7.051265224185677">
        <stand>1.8515957053600157e-08 1.6868797032285483e-05 2.1370242464025813 4.059624444460794e-05 2.5147101269593102e-20 3.1086051717561927 4.396741464947887 0.2137024246402581</stand>
        <channel-parameters>0.24164899454120994 1.5821539037626844 0.1657295480767447 0.41868212211170847 0.04535110063742092 3.404310271194147 1.3167576568539179</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.558390570317383" sigma-channel="4.743177102758145" sigma-noise="0.14934059247053816" total="8.924645631852917">
        <stand>9.671836952954677e-08 6.986177891242362e-06 0.8848080499568838 1.6812851850880658e-05 5.020244751094239e-22 7.505901261786534 0.0003511714283708479 0.08848080499568836</stand>
        <channel-parameters>0.27285575721868177 0.7002896129517006 0.08479681848034573 0.35073771609260174 0.3553187320405687 0.0002606620588587355 4.655793628016158</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865616665691" sigma-channel="8.255722163619497" sigma-noise="0.15527535281058666" total="14.234534328407266">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 4.275920917719799 4.061634984759451e-05 2.4113658751664618e-20 6.21756327694559 8.792979066973814 0.4275920917719799</stand>
        <channel-parameters>0.24098777558792142 3.2391287567280984 0.1668878759423606 0.04533074887212374 0.4201581668564241 6.628443619343255 3.6693615374222985</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.688300252962303" sigma-channel="7.750186220898409" sigma-noise="0.15443319089880647" total="13.20337071987789">
        <stand>2.1869265274828105e-07 4.073826175540568e-05 10.321495392713464 9.804021171785976e-05 3.7963537808668415e-22 2.577045095211759 0.001024804471057983 1.0321495392713465</stand>
        <channel-parameters>0.2709673486131727 7.711930724094498 0.4528370645917114 0.061641270603652064 0.06159152352091682 0.0007800944323268284 0.5526594645256696</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.595133075020993" sigma-channel="7.973687500378934" sigma-noise="0.15308884479350324" total="14.073032351826141">
        <stand>1.8515957053600154e-08 1.6868797032285483e-05 4.273797245068831 4.059624444460795e-05 3.9270815681282374e-20 6.217747300258035 8.794244323122344 0.42737972450688305</stand>
        <channel-parameters>0.24164899454121 3.164574944637433 0.16572954807674473 0.41868212211170847 0.04535110063742092 6.809210074159103 2.6337433394446252</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139572822043" sigma-channel="9.43469602795485" sigma-noise="0.14934059247053816" total="17.821165391067844">
        <stand>9.67183695295468e-08 6.986177891242363e-06 1.7702227516204596 1.681285185088066e-05 1.0019337907684977e-20 15.013098220440737 0.0007000980801904878 0.17702227516204583</stand>
        <channel-parameters>0.27285575721868177 1.4006978373772523 0.08479681848034572 0.3507377160926018 0.3553187320405686 0.0005196578999382222 9.312390956501387</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.594351200696854" sigma-channel="8.255249088593175" sigma-noise="0.15527535281058666" total="14.233840933318367">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 4.27608839900008 4.061634984759451e-05 2.4113658751664618e-20 6.217204814867484 8.792471935532744 0.4276088399000078</stand>
        <channel-parameters>0.24098777558792142 3.238945056882482 0.1668878759423606 0.04533074887212374 0.4201581668564241 6.628061326591376 3.6691499085033183</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.688197344203838" sigma-channel="7.749740355612849" sigma-noise="0.15443319089880647" total="13.203025700895667">
        <stand>2.1869265274828105e-07 4.0738261755405676e-05 10.321425975321553 9.804021171785976e-05 3.7963537808668415e-22 2.576899086107558 0.0010255289261887526 1.0321425975321552</stand>
        <channel-parameters>0.2709673486131727 7.711484890882126 0.4528370645917114 0.061641270603652064 0.06159152352091682 0.000780645896952466 0.5526281522047948</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.594618492051735" sigma-channel="7.973230983726574" sigma-noise="0.15308884479350324" total="14.072349714617161">
        <stand>1.8515957053600154e-08 1.6868797032285486e-05 4.273964731312866 4.059624444460796e-05 1.7224041965474725e-20 6.217389329094269 8.793736727637963 0.42739647313128654</stand>
        <channel-parameters>0.24164899454121 3.16439685322939 0.16572954807674473 0.41868212211170847 0.04535110063742092 6.808817052978566 2.633591322286766</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117233953330237" sigma-channel="9.434155433952615" sigma-noise="0.14934059247053816" total="17.82011093580109">
        <stand>9.67183695295468e-08 6.986177891242365e-06 1.7698183467200428 1.6812851850880658e-05 1.0040489502188477e-21 15.012234422528957 0.0007015945978912932 0.1769818346720042</stand>
        <channel-parameters>0.27285575721868177 1.400618763061351 0.08479681848034572 0.3507377160926018 0.3553187320405686 0.0005207687117910546 9.31185515618867</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.324604562089593" sigma-channel="13.742280356634227" sigma-noise="0.15527535281058666" total="23.713176111956393">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 7.1265907117329075 4.061634984759451e-05 5.7413473218249085e-22 10.362485974216614 14.654796067809336 0.7126590711732905</stand>
        <channel-parameters>0.2409877755879214 5.398486694598291 0.16688787594236054 0.045330748872123725 0.42015816685642404 11.047278601321468 6.115532019397504</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.813799442458745" sigma-channel="12.897126554653132" sigma-noise="0.15443319089880647" total="21.992980097143125">
        <stand>2.1869265274828105e-07 4.073826175540568e-05 17.20246917303397 9.804021171785976e-05 1.1241602910409124e-22 4.295026488984863 0.0017082489368068952 1.7202469173033967</stand>
        <channel-parameters>0.2709673486131727 12.853069262420039 0.4528370645917114 0.061641270603652064 0.06159152352091682 0.0013003412087532601 0.9210886701024905</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.325050270345027" sigma-channel="13.271709746902038" sigma-noise="0.15308884479350324" total="23.443960496293652">
        <stand>1.8515957053600154e-08 1.6868797032285483e-05 7.123051258969857 4.059624444460796e-05 1.1482694643649817e-21 10.36279284337547 14.656904673375779 0.7123051258969856</stand>
        <channel-parameters>0.24164899454120997 5.274232210593041 0.1657295480767447 0.41868212211170847 0.04535110063742092 11.348552449871663 4.3895215600217545</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.19659740783956" sigma-channel="15.70559588738526" sigma-noise="0.14934059247053816" total="29.691018266862443">
        <stand>9.671836952954677e-08 6.986177891242366e-06 2.9502363984932543 1.681285185088064e-05 9.916299225647049e-22 25.021542434763976 0.001167328972884415 0.29502363984932545</stand>
        <channel-parameters>0.27285575721868177 2.3344700375234546 0.08479681848034575 0.3507377160926018 0.3553187320405687 0.0008664667705146479 15.520472994064736</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.32409012990056" sigma-channel="13.741806692962003" sigma-noise="0.15527535281058666" total="23.712482387351308">
        <stand>8.499591378809234e-08 1.6877151350939148e-05 7.126758149466892 4.061634984759452e-05 2.2965389287299634e-21 10.36212751213851 14.654288936368262 0.7126758149466892</stand>
        <channel-parameters>0.2409877755879214 5.398302994752676 0.16688787594236054 0.045330748872123725 0.42015816685642404 11.046896308569586 6.115320390478525</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.81369655130419" sigma-channel="12.89668000823301" sigma-noise="0.15443319089880647" total="21.99263489596358">
        <stand>2.1869265274828105e-07 4.0738261755405676e-05 17.202399773691063 9.804021171785976e-05 7.089778992624607e-22 4.294880479880663 0.0017089733919376645 1.7202399773691062</stand>
        <channel-parameters>0.2709673486131727 12.852623429207668 0.4528370645917114 0.061641270603652064 0.06159152352091682 0.0013008926733788977 0.9210573577816159</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.324535671163535" sigma-channel="13.271252624235519" sigma-noise="0.15308884479350324" total="23.443277529320646">
        <stand>1.8515957053600154e-08 1.686879703228548e-05 7.123218701666308 4.059624444460796e-05 8.037886250554873e-21 10.362434872211706 14.656397077891404 0.7123218701666306</stand>
        <channel-parameters>0.24164899454120997 5.274054119184998 0.1657295480767447 0.41868212211170847 0.04535110063742092 11.348159428691122 4.389369542863896</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.19569180078185" sigma-channel="15.705054649102754" sigma-noise="0.14934059247053816" total="29.689963446657345">
        <stand>9.671836952954677e-08 6.986177891242366e-06 2.9498320987409166 1.681285185088064e-05 1.1613753231196358e-21 25.02067863685219 0.00116882549058522 0.29498320987409177</stand>
        <channel-parameters>0.27285575721868177 2.3343909632075537 0.08479681848034575 0.3507377160926018 0.3553187320405687 0.0008675775823674803 15.519937193752027</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.3071716142494068" sigma-channel="1.4995087185997775" sigma-noise="0.15527535281058666" total="2.7560257056031627">
        <stand>4.708876884391934e-08 2.3858552087032457e-05 1.0075866072550383 5.741770505423848e-05 1.09946801212947e-20 1.4659182279643392 1.4658586302311567 0.10075866072550387</stand>
        <channel-parameters>0.2409877755879214 0.7632830852004503 0.23592269797612814 0.10437737913574657 0.3648858766540354 1.1050135807680173 0.4325498210170627</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.307224923426835" sigma-channel="1.4774703247397893" sigma-noise="0.15443319089880647" total="2.7440945716610883">
        <stand>1.360584664442502e-07 2.3862940619424966e-05 1.0075358404384083 5.742826644361427e-05 7.836939094291e-21 1.4657297054440221 1.466166265990277 0.10075358404384084</stand>
        <channel-parameters>0.2709673486131727 0.7530026467818014 0.2652549106662076 0.4065598746233099 0.10881025684173204 1.1160647452910244 0.22224082309536525</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.3070381910577313" sigma-channel="1.4888322093829252" sigma-noise="0.15308884479350324" total="2.749996864924609">
        <stand>8.539681957479661e-08 2.386246295060065e-05 1.0075148553315747 5.7427116891555616e-05 1.8027830590530213e-20 1.4655763752923887 1.466040263350742 0.10075148553315745</stand>
        <channel-parameters>0.24164899454120997 0.7462031822453512 0.23443966948159467 0.09746082860993906 0.3900497769077441 1.1351260851468457 0.31031805064097706</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.307412161114649" sigma-channel="1.6002804221944658" sigma-noise="0.14934059247053816" total="2.8120012310591407">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 1.0077027117114403 5.742427402983892e-05 1.3061565157151667e-20 1.466117376671683 1.4659574729410438 0.10077027117114402</stand>
        <channel-parameters>0.27285575721868177 0.7974615316462228 0.28962342525006113 0.3969112199550533 0.10775969136679382 1.0881280828252105 0.6429985616312501</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.3064222362613065" sigma-channel="1.4990475425321772" sigma-noise="0.15527535281058666" total="2.75514745556074">
        <stand>4.708876884391934e-08 2.3858552087032457e-05 1.0073496848468815 5.741770505423849e-05 1.8343604693230583e-20 1.4654107572405264 1.4653511248781317 0.10073496848468814</stand>
        <channel-parameters>0.2409877755879214 0.7630157777992045 0.23592269797612814 0.10437737913574657 0.3648858766540354 1.1046310061487197 0.4324000811703446</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.3066887740342668" sigma-channel="1.4770358833649344" sigma-noise="0.15443319089880647" total="2.743409869387826">
        <stand>1.360584664442502e-07 2.3862940619424966e-05 1.0077727325246197 5.742826644361427e-05 4.880145223551172e-22 1.4652241206567462 1.46566347890966 0.10077727325246198</stand>
        <channel-parameters>0.2709673486131727 0.7527400919841759 0.2652549106662076 0.4065598746233099 0.10881025684173204 1.1156820172552748 0.2221641639549717</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.306498624632357" sigma-channel="1.48838262786183" sigma-noise="0.15308884479350324" total="2.7493008105247503">
        <stand>8.539681957479661e-08 2.3862462950600655e-05 1.0077517226024135 5.742711689155561e-05 3.329981446658447e-21 1.465070421928265 1.4655324597573325 0.10077517226024131</stand>
        <channel-parameters>0.24164899454120997 0.7459488144554646 0.23443966948159467 0.09746082860993906 0.3900497769077441 1.1347329028315845 0.31021092114276955</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.3066657894562423" sigma-channel="1.5997998284353656" sigma-noise="0.14934059247053816" total="2.8111152889678976">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 1.0074657569143175 5.7424274029838905e-05 1.3061565157151667e-20 1.4656123418986586 1.465452285059702 0.10074657569143172</stand>
        <channel-parameters>0.27285575721868177 0.7971873470278731 0.28962342525006113 0.3969112199550533 0.10775969136679382 1.0877530998322265 0.6427770673376854</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.920765459351904" sigma-channel="4.262677652074889" sigma-noise="0.15527535281058666" total="8.129669473234905">
        <stand>4.708876884391933e-08 2.3858552087032453e-05 3.0225228955078074 5.7417705054238485e-05 1.0937266648076451e-20 4.397247213169205 4.397068385340444 0.30225228955078076</stand>
        <channel-parameters>0.24098777558792142 2.2895819482001047 0.23592269797612822 0.10437737913574653 0.36488587665403543 3.3146581676847537 1.2974997232044698</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.92113858023663" sigma-channel="4.132203204129837" sigma-noise="0.15443319089880647" total="8.062326722324766">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 3.0228444172500946 5.742826644361426e-05 1.2487430424969176e-20 4.39668353154479 4.397996010890213 0.3022844417250094</stand>
        <channel-parameters>0.2709673486131727 2.258745385547779 0.26525491066620766 0.4065598746233097 0.10881025684173201 3.3478115078373234 0.6666458101457021</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574965839517" sigma-channel="4.212555883456808" sigma-noise="0.15308884479350324" total="8.103296929241296">
        <stand>8.539681957479661e-08 2.3862462950600648e-05 3.0227814371138177 5.742711689155563e-05 3.203671805578299e-20 4.396223172513042 4.397612986458816 0.3022781437113817</stand>
        <channel-parameters>0.24164899454120994 2.2383551789461675 0.2344396694815946 0.09746082860993906 0.39004977690774406 3.404985073125275 0.9308470224247236</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.92149010632044" sigma-channel="4.519247862084514" sigma-noise="0.14934059247053816" total="8.267583029120823">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 3.022871176487521 5.742427402983892e-05 6.114534897743528e-21 4.397847095242024 4.39736723094179 0.30228711764875205</stand>
        <channel-parameters>0.27285575721868177 2.392110410320319 0.28962342525006113 0.3969112199550533 0.10775969136679384 3.264009265482647 1.9287741906001856</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016084759172" sigma-channel="4.26219100678791" sigma-noise="0.15527535281058666" total="8.128776367132991">
        <stand>4.708876884391933e-08 2.3858552087032453e-05 3.0222859807979514 5.7417705054238506e-05 1.0937266648076451e-20 4.396739742445391 4.39656087998742 0.30222859807979513</stand>
        <channel-parameters>0.24098777558792142 2.2893146407988594 0.23592269797612822 0.10437737913574653 0.36488587665403543 3.314275593065457 1.2973499833577522</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.920602427445054" sigma-channel="4.131737242493004" sigma-noise="0.15443319089880647" total="8.061627640260573">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 3.02308130163899 5.742826644361424e-05 1.2487430424969176e-20 4.396177946757514 4.3974932238095965 0.302308130163899</stand>
        <channel-parameters>0.2709673486131727 2.258482830750153 0.26525491066620766 0.4065598746233097 0.10881025684173201 3.347428779801574 0.6665691510053087</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.920035396015244" sigma-channel="4.212079245327788" sigma-noise="0.15308884479350324" total="8.102588329998333">
        <stand>8.539681957479661e-08 2.3862462950600648e-05 3.023018296688147 5.742711689155563e-05 2.1013331197879165e-20 4.395717219148921 4.397105182865407 0.30230182966881464</stand>
        <channel-parameters>0.24164899454120994 2.2381008111562806 0.2344396694815946 0.09746082860993906 0.39004977690774406 3.4045918908100155 0.9307398929265162</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920743738057906" sigma-channel="4.518737370456955" sigma-noise="0.14934059247053816" total="8.266679135154057">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 3.022634229389752 5.742427402983892e-05 3.9184695471455e-20 4.397342060468999 4.396862043060448 0.3022634229389751</stand>
        <channel-parameters>0.27285575721868177 2.3918362257019696 0.28962342525006113 0.3969112199550533 0.10775969136679384 3.2636342824896634 1.928552696306621</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.841156224981214" sigma-channel="8.479635687438519" sigma-noise="0.15527535281058666" total="16.232865966033465">
        <stand>4.7088768843919325e-08 2.3858552087032457e-05 6.0449273206694345 5.741770505423849e-05 2.1874533296152902e-20 8.794240690976503 8.793883018004378 0.6044927320669434</stand>
        <channel-parameters>0.24098777558792142 4.579030242699586 0.2359226979761282 0.10437737913574653 0.3648858766540354 6.629125048059859 2.5949245764855813</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.842009081867303" sigma-channel="8.20571875034802" sigma-noise="0.15443319089880647" total="16.09219951537891">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 6.045807289684226 5.742826644361427e-05 1.395147399203453e-20 8.793114270695943 8.79574062824012 0.6045807289684225</stand>
        <channel-parameters>0.2709673486131727 4.517359493696744 0.2652549106662076 0.4065598746233097 0.10881025684173201 6.695431651656773 1.3332532907212076</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.840880144508299" sigma-channel="8.375769319846158" sigma-noise="0.15308884479350324" total="16.178594224107375">
        <stand>8.539681957479661e-08 2.3862462950600648e-05 6.0456813170030275 5.7427116891555616e-05 8.956501822046858e-21 8.792193368344023 8.794972071120926 0.6045681317003028</stand>
        <channel-parameters>0.24164899454121 4.476583173997391 0.2344396694815946 0.09746082860993906 0.39004977690774406 6.80977355509292 1.8616404801003437</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607022090677" sigma-channel="8.983726563095173" sigma-noise="0.14934059247053816" total="16.5029516978344">
        <stand>1.4273733516667362e-07 2.386128166750547e-05 6.0456238664331305 5.742427402983892e-05 1.2056829375832308e-21 8.795441673097537 8.79448186794291 0.604562386643313</stand>
        <channel-parameters>0.27285575721868177 4.784083728331463 0.2896234252500612 0.39691121995505324 0.10775969136679382 6.527831039468803 3.8574376340535887</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840406861849493" sigma-channel="8.479146432122223" sigma-noise="0.15527535281058666" total="16.23197143769333">
        <stand>4.7088768843919325e-08 2.3858552087032457e-05 6.044690431942084 5.741770505423849e-05 1.0851146438249078e-20 8.79373322025269 8.793375512651354 0.6044690431942082</stand>
        <channel-parameters>0.24098777558792142 4.578762935298341 0.2359226979761282 0.10437737913574653 0.3648858766540354 6.628742473440562 2.594774836638863</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.841472917614515" sigma-channel="8.205249469173905" sigma-noise="0.15443319089880647" total="16.091499028707236">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 6.0460441480939435 5.742826644361425e-05 2.9280871341307034e-21 8.792608685908666 8.795237841159501 0.6046044148093941</stand>
        <channel-parameters>0.2709673486131727 4.517096938899119 0.2652549106662076 0.4065598746233097 0.10881025684173201 6.695048923621023 1.3331766315808142</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840340563223313" sigma-channel="8.375289887199443" sigma-noise="0.15308884479350324" total="16.177884404180606">
        <stand>8.539681957479661e-08 2.3862462950600648e-05 6.0459181506009 5.7427116891555616e-05 1.997988867995068e-20 8.791687414979899 8.794464267527518 0.6045918150600899</stand>
        <channel-parameters>0.24164899454121 4.476328806207506 0.2344396694815946 0.09746082860993906 0.39004977690774406 6.809380372777659 1.861533350602136</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841860665290838" sigma-channel="8.983212973590204" sigma-noise="0.14934059247053816" total="16.50204607370748">
        <stand>1.4273733516667362e-07 2.3861281667505472e-05 6.045386945321416 5.742427402983892e-05 1.2229069795487056e-20 8.794936638324511 8.793976680061569 0.6045386945321415</stand>
        <channel-parameters>0.27285575721868177 4.783809543713111 0.2896234252500612 0.39691121995505324 0.10775969136679382 6.5274560564758195 3.8572161397600238</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.068343906759615" sigma-channel="14.116340856047172" sigma-noise="0.15527535281058666" total="27.045215477045666">
        <stand>4.708876884391933e-08 2.385855208703246e-05 10.07479987407692 5.741770505423848e-05 2.0094715626387183e-21 14.656898661386233 14.656302528222955 1.0074799874076916</stand>
        <channel-parameters>0.2409877755879214 7.631627968698896 0.23592269797612814 0.10437737913574656 0.3648858766540354 11.048414221893335 4.324824380860396</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.06983642578885" sigma-channel="13.655167407587948" sigma-noise="0.15443319089880647" total="26.80867022536473">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 10.076424466402697 5.7428266443614276e-05 1.435336830456227e-21 14.655021922897479 14.659400118039992 1.0076424466402698</stand>
        <channel-parameters>0.2709673486131727 7.528844971228698 0.2652549106662076 0.4065598746233098 0.10881025684173204 11.158925176749369 2.222063264821881</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.067953724495396" sigma-channel="13.941934101229629" sigma-noise="0.15308884479350324" total="26.954247377971637">
        <stand>8.539681957479661e-08 2.386246295060065e-05 10.076214503660195 5.742711689155563e-05 5.7413473218249085e-22 14.653486962785333 14.658117517337077 1.0076214503660192</stand>
        <channel-parameters>0.24164899454120997 7.460887167399025 0.2344396694815946 0.09746082860993907 0.3900497769077442 11.349491531049782 3.1026984236678374</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.070762904053577" sigma-channel="14.953252014302835" sigma-noise="0.14934059247053816" total="27.493310993601078">
        <stand>1.4273733516667362e-07 2.386128166750547e-05 10.075960772884079 5.742427402983892e-05 1.7224041965474727e-21 14.658901110238222 14.657301383944404 1.0075960772884078</stand>
        <channel-parameters>0.27285575721868177 7.973381485679651 0.2896234252500612 0.3969112199550533 0.10775969136679382 10.87959340478368 6.42898889199146</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.067594570796825" sigma-channel="14.11585103846937" sigma-noise="0.15527535281058666" total="27.044320665494677">
        <stand>4.708876884391933e-08 2.385855208703246e-05 10.07456304694228 5.741770505423848e-05 2.0094715626387183e-21 14.656391190662422 14.655795022869928 1.0074563046942278</stand>
        <channel-parameters>0.2409877755879214 7.631360661297652 0.23592269797612814 0.10437737913574656 0.3648858766540354 11.048031647274037 4.324674641013678</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.0693002343674" sigma-channel="13.654697409018686" sigma-noise="0.15443319089880647" total="26.807969416680866">
        <stand>1.3605846644425023e-07 2.3862940619424963e-05 10.076661263227582 5.742826644361426e-05 2.8706736609124542e-22 14.6545163381102 14.658897330959377 1.0076661263227584</stand>
        <channel-parameters>0.2709673486131727 7.528582416431075 0.2652549106662076 0.4065598746233098 0.10881025684173204 11.158542448713623 2.2219866056814883</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067414116042933" sigma-channel="13.941454066031921" sigma-noise="0.15308884479350324" total="26.9535372756656">
        <stand>8.539681957479661e-08 2.386246295060065e-05 10.076451275679686 5.742711689155563e-05 8.612020982737364e-22 14.65298100942121 14.657609713743668 1.0076451275679685</stand>
        <channel-parameters>0.24164899454120997 7.4606327996091375 0.2344396694815946 0.09746082860993907 0.3900497769077442 11.34909834873452 3.1025912941696294</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.07001657442666" sigma-channel="14.952737756587627" sigma-noise="0.14934059247053816" total="27.49240501982614">
        <stand>1.4273733516667362e-07 2.386128166750547e-05 10.0757239133735 5.742427402983892e-05 9.186155714919854e-21 14.658396075465193 14.656796196063064 1.00757239133735</stand>
        <channel-parameters>0.27285575721868177 7.973107301061306 0.2896234252500612 0.3969112199550533 0.10775969136679382 10.879218421790696 6.428767397697896</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801712935057755" sigma-channel="1.3587692976562313" sigma-noise="0.15527535281058666" total="2.745101059318694">
        <stand>1.2541202885316738e-08 5.702292340926189e-06 0.24095382695238457 1.3723068297270968e-05 3.645755549358817e-21 2.0430569504549907 1.1968685597071391 0.02409538269523846</stand>
        <channel-parameters>0.2409877755879214 0.18242900327982017 0.056386497756128036 0.07936640426452898 0.4521299702220958 0.9022398105757901 0.8526206108327268</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836469775609377" sigma-channel="1.4970452973187167" sigma-noise="0.15443319089880647" total="2.411041303824911">
        <stand>1.337527630184798e-07 3.32603799292728e-05 1.404449066890615 8.004403107969296e-05 1.518586366622688e-20 0.35046867987178515 1.197119743252632 0.14044490668906146</stand>
        <channel-parameters>0.2709673486131727 1.0495413301757228 0.3697146654122624 0.1601096130320879 0.26038242298290115 0.9112630486240947 0.07523923491300745</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835023756562703" sigma-channel="1.4815062196993478" sigma-noise="0.15308884479350324" total="2.4012242861738">
        <stand>6.411486273724895e-08 3.3258546785603224e-05 1.4043708408720628 8.00396194581428e-05 3.329981446658447e-21 0.35035951412043675 1.1970168625282638 0.1404370840872063</stand>
        <channel-parameters>0.24164899454120997 1.0400287351231796 0.32675263789812203 0.23323816848235568 0.15360134024012825 0.9268265674442743 0.10506419517927684</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.380436459018643" sigma-channel="1.661264450985511" sigma-noise="0.14934059247053816" total="2.906644100004825">
        <stand>1.6686830592867914e-07 5.7026374658862625e-06 0.2409692485084266 1.3723898870856994e-05 1.3061565157151667e-20 2.0433167529882743 1.1969492644418118 0.024096924850842655</stand>
        <channel-parameters>0.27285575721868177 0.19058596521987597 0.0692174636234439 0.49180920398365313 0.08195733314706756 0.8884528592382261 1.2673963325587474</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.3793223757805957" sigma-channel="1.3583678362338085" sigma-noise="0.15527535281058666" total="2.7441662816956245">
        <stand>1.2541202885316738e-08 5.702292340926189e-06 0.2406236270792247 1.3723068297270976e-05 3.645755549358817e-21 2.042350025748229 1.196454183321592 0.024062362707922464</stand>
        <channel-parameters>0.2409877755879214 0.1823627193988471 0.056386497756128036 0.07936640426452898 0.4521299702220958 0.9019274397071835 0.8523255419030283</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.8834061245239362" sigma-channel="1.4965979306677162" sigma-noise="0.15443319089880647" total="2.4105753683351927">
        <stand>1.337527630184798e-07 3.32603799292728e-05 1.4045057097777112 8.004403107969296e-05 1.1511401380258942e-20 0.3503469924066747 1.1967092193203737 0.14045057097777108</stand>
        <channel-parameters>0.2709673486131727 1.0491763578837554 0.3697146654122624 0.1601096130320879 0.26038242298290115 0.91095055249148 0.07521366121290875</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.8832591979010254" sigma-channel="1.4810531050020956" sigma-noise="0.15308884479350324" total="2.400753985879305">
        <stand>6.411486273724895e-08 3.3258546785603224e-05 1.4044274662354157 8.00396194581428e-05 1.8027830590530213e-20 0.35023934516626215 1.1966022426304623 0.1404427466235416</stand>
        <channel-parameters>0.24164899454120997 1.0396730582852063 0.32675263789812203 0.23323816848235568 0.15360134024012825 0.9265055354281825 0.10502755179687388</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.3795894915294973" sigma-channel="1.6607595375233557" sigma-noise="0.14934059247053816" total="2.905661887114854">
        <stand>1.6686830592867914e-07 5.702637465886261e-06 0.24063900654425313 1.3723898870856994e-05 1.6334133130591866e-20 2.0426109954337703 1.1965367802639701 0.024063900654425308</stand>
        <channel-parameters>0.27285575721868177 0.1905211591658319 0.0692174636234439 0.49180920398365313 0.08195733314706756 0.8881466869065483 1.2669588678502404</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.139664953588706" sigma-channel="3.7996332103646258" sigma-noise="0.15527535281058666" total="8.089260696627292">
        <stand>1.2541202885316735e-08 5.702292340926188e-06 0.7225312756194147 1.3723068297270976e-05 2.1960653505980276e-20 6.128463926658211 3.590191302735871 0.07225312756194145</stand>
        <channel-parameters>0.24098777558792142 0.5472207259584873 0.05638649775612802 0.07936640426452903 0.4521299702220956 2.7064070608587634 2.557566763568482</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650700052267756" sigma-channel="4.211640144979537" sigma-noise="0.15443319089880647" total="7.049267579114391">
        <stand>1.337527630184798e-07 3.326037992927281e-05 4.2134038444791875 8.004403107969295e-05 2.3510817282873e-20 1.051284352150245 3.5909487058256384 0.4213403844479187</stand>
        <channel-parameters>0.2709673486131727 3.148259018235201 0.36971466541226233 0.1601096130320879 0.2603824229829012 2.7334766497396696 0.22569213103892355</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.650263921500082" sigma-channel="4.219535401979908" sigma-noise="0.15308884479350324" total="7.0536088341761225">
        <stand>6.411486273724892e-08 3.325854678560322e-05 4.213169148899503 8.00396194581428e-05 2.3769177912355124e-20 1.0509583734071357 3.5906359676869903 0.4213169148899502</stand>
        <channel-parameters>0.24164899454120994 3.1197305285315657 0.3267526378981219 0.23323816848235562 0.15360134024012825 2.780158670316731 0.31515594215542747</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.140462400347141" sigma-channel="4.712800298088226" sigma-noise="0.14934059247053816" total="8.556809718171323">
        <stand>1.668683059286792e-07 5.702637465886259e-06 0.7225774981958433 1.3723898870857003e-05 6.114534897743528e-21 6.1292445014103185 3.590435309147594 0.07225774981958431</stand>
        <channel-parameters>0.27285575721868177 0.571693089605584 0.06921746362344389 0.49180920398365324 0.08195733314706756 2.6650524053829994 3.801751532967735</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.138816036958955" sigma-channel="3.799202555285744" sigma-noise="0.15527535281058666" total="8.088309149681566">
        <stand>1.2541202885316735e-08 5.702292340926187e-06 0.7222010864754129 1.3723068297270976e-05 1.0937266648076451e-20 6.12775700195145 3.5897769263503236 0.07222010864754129</stand>
        <channel-parameters>0.24098777558792142 0.5471544420775145 0.05638649775612802 0.07936640426452903 0.4521299702220956 2.7060946899901572 2.5572716946387835</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650459197843445" sigma-channel="4.211163134143306" sigma-noise="0.15443319089880647" total="7.0487895201454585">
        <stand>1.337527630184798e-07 3.326037992927281e-05 4.2134604855257916 8.004403107969296e-05 2.0754970568397045e-20 1.0511626646851346 3.5905381818933786 0.42134604855257907</stand>
        <channel-parameters>0.2709673486131727 3.147894045943234 0.36971466541226233 0.1601096130320879 0.2603824229829012 2.7331641536070546 0.22566655733882493</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.6500207423579" sigma-channel="4.219058173460899" sigma-noise="0.15308884479350324" total="7.0531285579182486">
        <stand>6.411486273724892e-08 3.325854678560322e-05 4.213225772422933 8.00396194581428e-05 2.6525024626831077e-20 1.0508382044529612 3.590221347789188 0.4213225772422932</stand>
        <channel-parameters>0.24164899454120994 3.1193748516935917 0.3267526378981219 0.23323816848235562 0.15360134024012825 2.779837638300639 0.31511929877302464</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.139615433953511" sigma-channel="4.712266402248527" sigma-noise="0.14934059247053816" total="8.555808892388079">
        <stand>1.668683059286792e-07 5.702637465886262e-06 0.7222472669621958 1.3723898870856998e-05 2.816130861355118e-20 6.128538743855814 3.590022824969751 0.07222472669621957</stand>
        <channel-parameters>0.27285575721868177 0.57162828355154 0.06921746362344389 0.49180920398365324 0.08195733314706756 2.6647462330513223 3.8013140682592286</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905445389311" sigma-channel="7.545174104724041" sigma-noise="0.15527535281058666" total="16.15056975540359">
        <stand>1.2541202885316733e-08 5.702292340926187e-06 1.4448974385608593 1.3723068297270983e-05 2.1874533296152902e-20 12.256574390963044 7.18017541727897 0.1444897438560859</stand>
        <channel-parameters>0.24098777558792142 1.094408309976488 0.056386497756128036 0.07936640426452901 0.4521299702220956 5.412657936283224 5.114985992672115</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279674399098" sigma-channel="8.368810781974087" sigma-noise="0.15443319089880647" total="14.063419420394283">
        <stand>1.337527630184798e-07 3.3260379929272806e-05 8.426836012587597 8.004403107969296e-05 1.8085244063748462e-20 2.1025078605679353 7.181692149685146 0.8426836012587596</stand>
        <channel-parameters>0.2709673486131727 6.29633555032442 0.36971466541226244 0.16010961303208793 0.26038242298290115 5.466797051413032 0.45137147522779764</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300406250441286" sigma-channel="8.395500217965546" sigma-noise="0.15308884479350324" total="14.078602257655843">
        <stand>6.411486273724893e-08 3.325854678560321e-05 8.42636661266568 8.00396194581428e-05 1.7224041965474725e-20 2.101856662337184 7.181064625425079 0.842636661266568</stand>
        <channel-parameters>0.24164899454121 6.239283218644145 0.32675263789812203 0.23323816848235568 0.15360134024012825 5.560156824625416 0.6302935626196536</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.280501314021063" sigma-channel="9.37301501761636" sigma-noise="0.14934059247053816" total="17.082401204537334">
        <stand>1.668683059286792e-07 5.70263746588626e-06 1.4449898626665856 1.3723898870857003e-05 2.325245665339088e-20 12.258136124043386 7.180664376206265 0.14449898626665852</stand>
        <channel-parameters>0.27285575721868177 1.143353776184146 0.06921746362344387 0.49180920398365324 0.08195733314706756 5.3299517246001615 7.603284333581216</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056532460113" sigma-channel="7.544740374338012" sigma-noise="0.15527535281058666" total="16.14961659283227">
        <stand>1.2541202885316733e-08 5.702292340926188e-06 1.4445672856287965 1.3723068297270971e-05 3.289792015405673e-20 12.255867466256277 7.179761040893419 0.1444567285628796</stand>
        <channel-parameters>0.24098777558792142 1.0943420260955157 0.056386497756128036 0.07936640426452901 0.4521299702220956 5.412345565414617 5.114690923742416</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.301038815296412" sigma-channel="8.368330679867674" sigma-noise="0.15443319089880647" total="14.062940172058683">
        <stand>1.337527630184798e-07 3.3260379929272806e-05 8.42689264742236 8.004403107969296e-05 1.6707320706510482e-20 2.102386173102824 7.181281625752888 0.8426892647422358</stand>
        <channel-parameters>0.2709673486131727 6.295970578032452 0.36971466541226244 0.16010961303208793 0.26038242298290115 5.4664845552804175 0.4513459015276992</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.300163066622071" sigma-channel="8.395020526170885" sigma-noise="0.15308884479350324" total="14.078121009619155">
        <stand>6.411486273724893e-08 3.325854678560322e-05 8.426423229979191 8.00396194581428e-05 1.8601965322712703e-20 2.10173649338301 7.180650005527277 0.842642322997919</stand>
        <channel-parameters>0.24164899454121 6.238927541806169 0.32675263789812203 0.23323816848235568 0.15360134024012825 5.559835792609324 0.6302569192372506</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279654351328286" sigma-channel="9.372478141487521" sigma-noise="0.14934059247053816" total="17.081398582043267">
        <stand>1.668683059286792e-07 5.702637465886262e-06 1.444659667649493 1.3723898870857006e-05 1.2229069795487056e-20 12.25743036648888 7.180251892028426 0.14446596676494922</stand>
        <channel-parameters>0.27285575721868177 1.1432889701301017 0.06921746362344387 0.49180920398365324 0.08195733314706756 5.329645552268484 7.602846868872709</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.797892766375796" sigma-channel="12.555906002697965" sigma-noise="0.15527535281058666" total="26.907519136919678">
        <stand>1.2541202885316733e-08 5.702292340926189e-06 2.4080523037030517 1.3723068297270963e-05 3.1577410270036996e-21 20.427388343369486 11.966820903336432 0.2408052303703051</stand>
        <channel-parameters>0.2409877755879214 1.823991755333823 0.056386497756128036 0.079366404264529 0.4521299702220956 9.02099243684917 8.524878298143626</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.835385841304518" sigma-channel="13.92849967068413" sigma-noise="0.15443319089880647" total="23.426453262871735">
        <stand>1.3375276301847983e-07 3.3260379929272806e-05 14.044745573286978 8.004403107969296e-05 3.4448083930949455e-21 3.5041392051248543 11.969350074831157 1.4044745573286972</stand>
        <channel-parameters>0.2709673486131727 10.493770926443377 0.3697146654122624 0.1601096130320879 0.2603824229829012 9.111224253644181 0.7522772674796304</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.833929359778715" sigma-channel="13.97688507040326" sigma-noise="0.15308884479350324" total="23.454075287565622">
        <stand>6.411486273724893e-08 3.325854678560322e-05 14.043963234241089 8.00396194581428e-05 2.583606294821209e-21 3.503054380910582 11.968302835742533 1.4043963234241086</stand>
        <channel-parameters>0.24164899454120997 10.398686805460915 0.326752637898122 0.23323816848235568 0.15360134024012823 9.266821030370329 1.050477056571955</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.800553197506098" sigma-channel="15.602847275451992" sigma-noise="0.14934059247053816" total="28.45940052462379">
        <stand>1.668683059286792e-07 5.702637465886264e-06 2.4082063298454472 1.3723898870856988e-05 2.8706736609124542e-22 20.429991620887474 11.967636465617833 0.2408206329845447</stand>
        <channel-parameters>0.27285575721868177 1.9055680249555607 0.06921746362344389 0.49180920398365313 0.08195733314706756 8.883150816889708 12.671994734399194</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.79704386221915" sigma-channel="12.555471607677664" sigma-noise="0.15527535281058666" total="26.906565635672877">
        <stand>1.2541202885316733e-08 5.702292340926191e-06 2.4077222366130413 1.3723068297270971e-05 2.870673660912454e-21 20.42668141866272 11.966406526950884 0.2407722236613041</stand>
        <channel-parameters>0.2409877755879214 1.8239254714528494 0.056386497756128036 0.079366404264529 0.4521299702220956 9.020680065980565 8.524583229213928</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.835144971111777" sigma-channel="13.928018901293754" sigma-noise="0.15443319089880647" total="23.425973751544344">
        <stand>1.3375276301847983e-07 3.32603799292728e-05 14.044802193396292 8.004403107969296e-05 2.583606294821209e-21 3.504017517659745 11.968939550898902 1.4044802193396284</stand>
        <channel-parameters>0.2709673486131727 10.49340595415141 0.3697146654122624 0.1601096130320879 0.2603824229829012 9.11091175751157 0.7522516937795318</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.833686164872628" sigma-channel="13.976404848155573" sigma-noise="0.15308884479350324" total="23.45359382335384">
        <stand>6.411486273724893e-08 3.325854678560322e-05 14.044019836833703 8.00396194581428e-05 2.2965389287299634e-21 3.502934211956407 11.96788821584473 1.4044019836833703</stand>
        <channel-parameters>0.24164899454120997 10.398331128622946 0.326752637898122 0.23323816848235568 0.15360134024012823 9.266499998354238 1.0504404131895524</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.799706243586567" sigma-channel="15.60230975704385" sigma-noise="0.14934059247053816" total="28.458397524251406">
        <stand>1.668683059286792e-07 5.702637465886264e-06 2.4078762206813495 1.3723898870856986e-05 1.1769762009741063e-20 20.429285863332968 11.967223981439988 0.2407876220681349</stand>
        <channel-parameters>0.27285575721868177 1.9055032189015175 0.06921746362344389 0.49180920398365313 0.08195733314706756 8.882844644558032 12.671557269690688</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.8834254173237879" sigma-channel="1.4872761979892077" sigma-noise="0.15527535281058666" total="2.4048684427462907">
        <stand>1.2625654311629355e-07 3.326256508860933e-05 1.4045413279460015 8.004928985792151e-05 3.3012747100493223e-21 0.3506033462946196 1.1966222809836846 0.14045413279460012</stand>
        <channel-parameters>0.2409877755879214 1.064132559711607 0.32891325796658377 0.15339120719449406 0.23398544315216713 0.9020541573835525 0.14619710090558755</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772923683416" sigma-channel="1.497061617680302" sigma-noise="0.15443319089880647" total="2.4109969958314763">
        <stand>2.233708434674921e-07 3.326492294318217e-05 1.4046400923802123 8.00549642424328e-05 9.128742241701605e-21 0.35027180471301184 1.1968413197330006 0.14046400923802121</stand>
        <channel-parameters>0.2709673486131727 1.0496843575616046 0.36976516450069824 0.2607693864159331 0.15980388624498493 0.911051109035981 0.07519692482362443</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.3801877763691786" sigma-channel="1.2392673908937326" sigma-noise="0.15308884479350324" total="2.687845551982112">
        <stand>9.435129399098719e-08 5.7119165831534815e-06 0.24136105418351841 1.374622988308563e-05 4.4495441744143044e-21 2.0430568402030653 1.1968186530104645 0.02413610541835184</stand>
        <channel-parameters>0.24164899454120997 0.1786200733272318 0.05611741917140342 0.4504668739171939 0.07954330301660131 0.9266730977206912 0.6118533832946546</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.3804695356394614" sigma-channel="1.6631426571174972" sigma-noise="0.14934059247053816" total="2.9077450577020767">
        <stand>8.927869861120596e-09 5.705743258018274e-06 0.24109957987006575 1.3731373232919922e-05 1.131045422399507e-20 2.0434507669142112 1.1967597401302035 0.02410995798700657</stand>
        <channel-parameters>0.27285575721868177 0.1906890804219627 0.06925516110205894 0.08094308800036439 0.49827572655433067 0.8883121820837753 1.2674800254592984</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.8831826603785966" sigma-channel="1.4868208914777459" sigma-noise="0.15527535281058666" total="2.4043967498887824">
        <stand>1.2625654311629355e-07 3.326256508860932e-05 1.4045979926298204 8.004928985792152e-05 1.799912385392109e-20 0.35048200653588946 1.1962085151938036 0.14045979926298202</stand>
        <channel-parameters>0.2409877755879214 1.063767536237218 0.32891325796658377 0.15339120719449406 0.23398544315216713 0.9017422468025136 0.14614658125774</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.8833355785348864" sigma-channel="1.496614144826959" sigma-noise="0.15443319089880647" total="2.4105303172378174">
        <stand>2.233708434674921e-07 3.3264922943182165e-05 1.4046967033751305 8.00549642424328e-05 9.128742241701605e-21 0.3501492807191717 1.1964296127704674 0.14046967033751304</stand>
        <channel-parameters>0.2709673486131727 1.049319992997489 0.36976516450069824 0.2607693864159331 0.15980388624498493 0.9107377123654035 0.07517136571785199</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793394096446603" sigma-channel="1.2389135168765977" sigma-noise="0.15308884479350324" total="2.6869311347684275">
        <stand>9.435129399098719e-08 5.711916583153484e-06 0.24103085427685933 1.374622988308563e-05 1.914739331828607e-20 2.0423505504698 1.196404372953286 0.02410308542768593</stand>
        <channel-parameters>0.24164899454120997 0.1785537754990662 0.05611741917140342 0.4504668739171939 0.07954330301660131 0.9263523288364962 0.6116417836977882</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379622807317445" sigma-channel="1.6626374755516569" sigma-noise="0.14934059247053816" total="2.9067629233863563">
        <stand>8.927869861120596e-09 5.705743258018274e-06 0.2407693161030808 1.3731373232919923e-05 1.131045422399507e-20 2.042746737389503 1.1963448121491898 0.024076931610308078</stand>
        <channel-parameters>0.27285575721868177 0.19062560397706388 0.06925516110205894 0.08094308800036439 0.49827572655433067 0.8880041958039377 1.2670425319210221</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.65003346734902" sigma-channel="4.236455457580618" sigma-noise="0.15527535281058666" total="7.063606972462372">
        <stand>1.262565431162936e-07 3.326256508860932e-05 4.213680649442423 8.004928985792152e-05 1.541551755909988e-20 1.0516886991251293 3.589453077161173 0.4213680649442422</stand>
        <channel-parameters>0.24098777558792142 3.192032655660431 0.3289132579665838 0.15339120719449403 0.23398544315216713 2.705850561569618 0.43854078306891503</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.6504901357565815" sigma-channel="4.211558128325645" sigma-noise="0.15443319089880647" total="7.049050308587635">
        <stand>2.2337084346749218e-07 3.3264922943182165e-05 4.2139768890552824 8.005496424243282e-05 1.9118686581676947e-20 1.050692890145195 3.590112252236468 0.42139768890552826</stand>
        <channel-parameters>0.2709673486131727 3.148688708120697 0.3697651645006984 0.2607693864159331 0.15980388624498496 2.7328399304373647 0.2255652153651008</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.139714953184166" sigma-channel="3.4136628797786965" sigma-noise="0.15308884479350324" total="7.915305430866251">
        <stand>9.43512939909872e-08 5.7119165831534815e-06 0.7237529572793165 1.3746229883085634e-05 1.3348632523242915e-20 6.128464230875931 3.5900416789742144 0.07237529572793161</stand>
        <channel-parameters>0.24164899454120994 0.5357939221535294 0.05611741917140343 0.4504668739171937 0.07954330301660131 2.7796985242778782 1.8353485502870972</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.140561869375632" sigma-channel="4.713463093550131" sigma-noise="0.14934059247053816" total="8.557257782560944">
        <stand>8.927869861120594e-09 5.705743258018274e-06 0.722968470477595 1.3731373232919925e-05 3.393136267198521e-20 6.129648271217926 3.5898642924095965 0.07229684704775947</stand>
        <channel-parameters>0.27285575721868177 0.5720037648209895 0.06925516110205893 0.08094308800036439 0.4982757265543308 2.6646285599714883 3.8020025828396173</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.64979070901571" sigma-channel="4.235975975705357" sigma-noise="0.15527535281058666" total="7.063125225962205">
        <stand>1.262565431162936e-07 3.3262565088609316e-05 4.2137373122850414 8.004928985792151e-05 1.541551755909988e-20 1.0515673593663983 3.589039311371292 0.4213737312285041</stand>
        <channel-parameters>0.24098777558792142 3.1916676321860433 0.3289132579665838 0.15339120719449403 0.23398544315216713 2.7055386509885797 0.43849026342106756</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.650248420536348" sigma-channel="4.211080989764923" sigma-noise="0.15443319089880647" total="7.0485714812708125">
        <stand>2.2337084346749218e-07 3.3264922943182165e-05 4.214033498210744 8.00549642424328e-05 1.6362839867200988e-20 1.0505703661513555 3.589700545273936 0.4214033498210744</stand>
        <channel-parameters>0.2709673486131727 3.148324343556583 0.3697651645006984 0.2607693864159331 0.15980388624498496 2.732526533766788 0.22553965625932842</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866587556925" sigma-channel="3.4132775107336246" sigma-noise="0.15308884479350324" total="7.914373993855534">
        <stand>9.43512939909872e-08 5.711916583153481e-06 0.7234227681018167 1.3746229883085634e-05 2.4372019381146738e-20 6.127757941142665 3.5896273989170364 0.07234227681018164</stand>
        <channel-parameters>0.24164899454120994 0.5357276243253644 0.05611741917140343 0.4504668739171937 0.07954330301660131 2.7793777553936843 1.8351369506902309</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.139715142149784" sigma-channel="4.712928385389915" sigma-noise="0.14934059247053816" total="8.55625671011666">
        <stand>8.927869861120594e-09 5.705743258018273e-06 0.7226382174418443 1.3731373232919934e-05 8.612020982737364e-22 6.128944241693217 3.5894493644285834 0.07226382174418443</stand>
        <channel-parameters>0.27285575721868177 0.5719402883760907 0.06925516110205893 0.08094308800036439 0.4982757265543308 2.664320573691651 3.801565089301343</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945552552304" sigma-channel="8.429267201615614" sigma-noise="0.15527535281058666" total="14.098419254727453">
        <stand>1.262565431162936e-07 3.326256508860932e-05 8.427389633413272 8.004928985792152e-05 1.5673878188582e-20 2.1033167283708925 7.178699271427404 0.842738963341327</stand>
        <channel-parameters>0.24098777558792142 6.38388279958367 0.3289132579665839 0.15339120719449403 0.23398544315216713 5.411545167848716 0.8770563063139064</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859410952254" sigma-channel="8.368620311969142" sigma-noise="0.15443319089880647" total="14.062968355310405">
        <stand>2.233708434674922e-07 3.326492294318217e-05 8.42798208579247 8.005496424243282e-05 2.1702292876498155e-20 2.1013245182934708 7.180018650991671 0.8427982085792467</stand>
        <channel-parameters>0.2709673486131727 6.2971952339593384 0.3697651645006983 0.2607693864159331 0.15980388624498496 5.465523162539442 0.4511176511773153</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.279005720079397" sigma-channel="6.767375650355443" sigma-noise="0.15308884479350324" total="15.802240782290468">
        <stand>9.43512939909872e-08 5.711916583153482e-06 1.4473408018639113 1.3746229883085634e-05 2.669726504648583e-20 12.256575316885227 7.179876217919838 0.14473408018639114</stand>
        <channel-parameters>0.24164899454121 1.0715546953929767 0.05611741917140343 0.4504668739171938 0.07954330301660131 5.5592366641136595 3.670591300775761</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700371660696" sigma-channel="9.373348690655474" sigma-noise="0.14934059247053816" total="17.082750697540547">
        <stand>8.927869861120594e-09 5.705743258018274e-06 1.445771796327842 1.3731373232919923e-05 2.3769177912355124e-20 12.2589445276735 7.179521120828685 0.14457717963278416</stand>
        <channel-parameters>0.27285575721868177 1.1439757914195297 0.06925516110205894 0.08094308800036439 0.49827572655433067 5.329103126803058 7.603786418910101</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299702789537955" sigma-channel="8.42878525065204" sigma-noise="0.15527535281058666" total="14.097936528750996">
        <stand>1.262565431162936e-07 3.326256508860932e-05 8.42744629004166 8.004928985792152e-05 1.4295954831344022e-20 2.1031953886121624 7.1782855056375245 0.8427446290041658</stand>
        <channel-parameters>0.24098777558792142 6.3835177761092785 0.3289132579665839 0.15339120719449403 0.23398544315216713 5.4112332572676785 0.8770057866660588</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.300617691055466" sigma-channel="8.368140079736351" sigma-noise="0.15443319089880647" total="14.06248833613514">
        <stand>2.233708434674922e-07 3.326492294318217e-05 8.428038688739587 8.005496424243282e-05 1.8946446162022197e-20 2.1012019942996303 7.179606944029136 0.8428038688739585</stand>
        <channel-parameters>0.2709673486131727 6.296830869395222 0.3697651645006983 0.2607693864159331 0.15980388624498496 5.465209765868863 0.4510920920715428</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278157358158948" sigma-channel="6.766986878221771" sigma-noise="0.15308884479350324" total="15.801307703755862">
        <stand>9.43512939909872e-08 5.711916583153481e-06 1.4470106488983545 1.3746229883085634e-05 1.5673878188582e-20 12.255869027151961 7.17946193786266 0.14470106488983542</stand>
        <channel-parameters>0.24164899454121 1.0714883975648113 0.05611741917140343 0.4504668739171938 0.07954330301660131 5.558915895229464 3.6703797011788946</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.279853648137895" sigma-channel="9.37281094121301" sigma-noise="0.14934059247053816" total="17.08174779595223">
        <stand>8.927869861120594e-09 5.705743258018274e-06 1.4454415795110374 1.3731373232919925e-05 4.5815951628162773e-20 12.258240498148787 7.179106192847675 0.14454415795110367</stand>
        <channel-parameters>0.27285575721868177 1.1439123149746306 0.06925516110205894 0.08094308800036439 0.49827572655433067 5.328795140523221 7.603348925371822</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.83316167023916" sigma-channel="14.033137056313688" sigma-noise="0.15527535281058666" total="23.487039502113507">
        <stand>1.262565431162936e-07 3.3262565088609316e-05 14.045668281930475 8.004928985792152e-05 8.612020982737364e-22 3.50548743403191 11.96436086378238 1.404566828193047</stand>
        <channel-parameters>0.2409877755879214 10.639682991481319 0.3289132579665839 0.153391207194494 0.23398544315216713 9.019137976220847 1.4617436706405618</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.834685115283804" sigma-channel="13.92817272448773" sigma-noise="0.15443319089880647" total="23.425695474105105">
        <stand>2.2337084346749218e-07 3.326492294318217e-05 14.046655684661735 8.00549642424328e-05 1.7224041965474727e-21 3.5021666891578374 11.966560515998605 1.4046655684661729</stand>
        <channel-parameters>0.2709673486131727 10.495203935077527 0.36976516450069824 0.2607693864159331 0.15980388624498496 9.109100805342209 0.7518542322602685</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798060074521842" sigma-channel="11.257468460324331" sigma-noise="0.15308884479350324" total="26.32682464028178">
        <stand>9.435129399098719e-08 5.711916583153485e-06 2.4121245758636363 1.3746229883085627e-05 2.0094715626387183e-21 20.427390098230962 11.96632226984734 0.24121245758636364</stand>
        <channel-parameters>0.24164899454120997 1.7859023930455726 0.05611741917140343 0.4504668739171938 0.07954330301660133 9.265287517228035 6.117581634760646</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.80088503995949" sigma-channel="15.603048151896632" sigma-noise="0.14934059247053816" total="28.459788174340506">
        <stand>8.927869861120596e-09 5.705743258018275e-06 2.4095095453448034 1.3731373232919913e-05 6.602549420098645e-21 20.431339536280927 11.965730225387475 0.24095095453448026</stand>
        <channel-parameters>0.27285575721868177 1.9066051602175824 0.06925516110205893 0.0809430880003644 0.4982757265543308 8.881735882578482 12.67283153367074</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.832918896128444" sigma-channel="14.032654573657082" sigma-noise="0.15527535281058666" total="23.486556558314827">
        <stand>1.262565431162936e-07 3.3262565088609316e-05 14.045724923827745 8.004928985792152e-05 1.7224041965474727e-21 3.505366094273181 11.9639470979925 1.404572492382774</stand>
        <channel-parameters>0.2409877755879214 10.639317968006933 0.3289132579665839 0.153391207194494 0.23398544315216713 9.018826065639812 1.4616931509927142</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.83444338430128" sigma-channel="13.927691824448504" sigma-noise="0.15443319089880647" total="23.4252151914067">
        <stand>2.2337084346749218e-07 3.3264922943182165e-05 14.046712272891694 8.005496424243282e-05 8.612020982737364e-22 3.5020441651639986 11.966148809036076 1.404671227289169</stand>
        <channel-parameters>0.2709673486131727 10.49483957051341 0.36976516450069824 0.2607693864159331 0.15980388624498496 9.108787408671635 0.7518286731544961</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.797211721388713" sigma-channel="11.257078950458991" sigma-noise="0.15308884479350324" total="26.325891217656192">
        <stand>9.435129399098719e-08 5.711916583153482e-06 2.41179450874014 1.3746229883085622e-05 1.7224041965474727e-21 20.426683808497692 11.96590798979016 0.2411794508740141</stand>
        <channel-parameters>0.24164899454120997 1.7858360952174073 0.05611741917140343 0.4504668739171938 0.07954330301660133 9.264966748343841 6.117370035163781</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.800038325215148" sigma-channel="15.602509746904643" sigma-noise="0.14934059247053816" total="28.45878488791332">
        <stand>8.927869861120596e-09 5.705743258018275e-06 2.409179414386662 1.3731373232919918e-05 1.7224041965474727e-21 20.43063550675622 11.965315297406464 0.24091794143866613</stand>
        <channel-parameters>0.27285575721868177 1.9065416837726834 0.06925516110205893 0.0809430880003644 0.4982757265543308 8.88142789629865 12.672394040132463</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.3802143352670937" sigma-channel="1.3688633990109824" sigma-noise="0.15527535281058666" total="2.7501486727363167">
        <stand>2.427849982334779e-08 5.7062973605655695e-06 0.2411237867799726 1.3732706729458777e-05 1.435336830456227e-20 2.043231095810408 1.1966222809836844 0.02411237867799726</stand>
        <channel-parameters>0.2409877755879214 0.1825572684836063 0.0564261009573333 0.48257156210462016 0.07441835585835227 0.902054157383552 0.8526932208772036</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.380370144420736" sigma-channel="1.179721654199861" sigma-noise="0.15443319089880647" total="2.6611566688733">
        <stand>1.7804786274653263e-07 5.71218193792022e-06 0.2413714484156361 1.374686848268194e-05 5.425573219124539e-21 2.043254781405482 1.1968413197330008 0.024137144841563613</stand>
        <channel-parameters>0.2709673486131727 0.18024699084569357 0.06349528894266948 0.08292088266456568 0.5028823268485038 0.9110511090359811 0.43819928940224917</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834535284352634" sigma-channel="1.4832046357024513" sigma-noise="0.15308884479350324" total="2.4022342474339786">
        <stand>8.31285970556384e-08 3.326177133099998e-05 1.40450784120656 8.004737961038717e-05 8.15271319699137e-21 0.35021935882630467 1.1968186530104639 0.14045078412065595</stand>
        <channel-parameters>0.24164899454120997 1.0401296392125055 0.3267843178365513 0.1431434036212795 0.25020263497673273 0.9266730977206906 0.10502226176092853</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.8836339595908664" sigma-channel="1.549096096263068" sigma-noise="0.14934059247053816" total="2.4433743515353705">
        <stand>1.0957538944983118e-07 3.3265778122389047e-05 1.404676168426912 8.005702230644652e-05 7.607285201418004e-21 0.35070888366810116 1.196759740130204 0.14046761684269116</stand>
        <channel-parameters>0.27285575721868177 1.1117682586206001 0.4037733068016747 0.25452201191663526 0.1583902211345674 0.8883121820837756 0.21730038543147415</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.3793653336920757" sigma-channel="1.3684651646087425" sigma-noise="0.15527535281058666" total="2.7492156578038194">
        <stand>2.427849982334779e-08 5.7062973605655695e-06 0.24079355879138054 1.3732706729458775e-05 3.4448083930949457e-22 2.0425237393473097 1.1962085151938033 0.02407935587913805</stand>
        <channel-parameters>0.2409877755879214 0.18249066659636604 0.0564261009573333 0.48257156210462016 0.07441835585835227 0.9017422468025135 0.8523981268114015</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.3795258134704302" sigma-channel="1.1794148684539894" sigma-noise="0.15443319089880647" total="2.6602654264854175">
        <stand>1.7804786274653263e-07 5.7121819379202184e-06 0.24104121625367309 1.3746868482681933e-05 5.425573219124539e-21 2.0425516888989623 1.1964296127704679 0.024104121625367316</stand>
        <channel-parameters>0.2709673486131727 0.18018957951278397 0.06349528894266948 0.08292088266456568 0.5028823268485038 0.9107377123654035 0.4380485172557679</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832106446382342" sigma-channel="1.4827520941823533" sigma-noise="0.15308884479350324" total="2.4017644137760716">
        <stand>8.31285970556384e-08 3.326177133099998e-05 1.4045644439334477 8.004737961038717e-05 2.2850562340863138e-20 0.35009943017573963 1.1964043729532856 0.14045644439334473</stand>
        <channel-parameters>0.24164899454120997 1.0397737893691736 0.3267843178365513 0.1431434036212795 0.25020263497673273 0.9263523288364961 0.1049856328549831</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833905924555414" sigma-channel="1.5486322982503526" sigma-noise="0.14934059247053816" total="2.442892697498942">
        <stand>1.0957538944983118e-07 3.3265778122389047e-05 1.4047328502232979 8.005702230644652e-05 1.1281747487385945e-20 0.3505881948619606 1.1963448121491904 0.14047328502232972</stand>
        <channel-parameters>0.27285575721868177 1.1113828914422736 0.4037733068016747 0.25452201191663526 0.1583902211345674 0.8880041958039383 0.21722464821951704</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.1397939950249905" sigma-channel="3.803082044447991" sigma-noise="0.15527535281058666" total="8.090995103408979">
        <stand>2.42784998233478e-08 5.706297360565568e-06 0.72304112698629 1.3732706729458787e-05 9.98994433997534e-21 6.128985930968126 3.589453077161172 0.07230411269862894</stand>
        <channel-parameters>0.24098777558792142 0.5476052035635787 0.05642610095733332 0.4825715621046203 0.07441835585835228 2.7058505615696165 2.557784568565808</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.140266093082651" sigma-channel="3.1346045093857366" sigma-noise="0.15443319089880647" total="7.799550943531196">
        <stand>1.7804786274653266e-07 5.712181937920217e-06 0.7237841077198416 1.3746868482681943e-05 1.6276719657373617e-20 6.129061251709926 3.5901122522364695 0.07237841077198413</stand>
        <channel-parameters>0.2709673486131727 0.5406835612041712 0.06349528894266948 0.08292088266456568 0.5028823268485039 2.732839930437365 1.314447096060266</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.650117673828554" sigma-channel="4.220053062335221" sigma-noise="0.15308884479350324" total="7.053801370285024">
        <stand>8.312859705563841e-08 3.326177133099998e-05 4.2135801272661615 8.004737961038715e-05 2.445813959097411e-20 1.050538147828349 3.590041678974213 0.42135801272661594</stand>
        <channel-parameters>0.24164899454120994 3.120033067794184 0.3267843178365512 0.14314340362127956 0.2502026349767327 2.7796985242778773 0.31503015637684</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.650658483872024" sigma-channel="4.35593402914066" sigma-noise="0.14934059247053816" total="7.136273900302588">
        <stand>1.0957538944983121e-07 3.3265778122389047e-05 4.214085187998 8.005702230644652e-05 1.4554315460826143e-20 1.0520059621981632 3.5898642924095983 0.4214085187997999</stand>
        <channel-parameters>0.27285575721868177 3.334919408683474 0.4037733068016747 0.2545220119166352 0.15839022113456738 2.664628559971489 0.6518254190824649</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.13894499454625" sigma-channel="3.8026520668593795" sigma-noise="0.15527535281058666" total="8.090043807788517">
        <stand>2.42784998233478e-08 5.7062973605655695e-06 0.7227109097277696 1.3732706729458787e-05 2.1013331197879165e-20 6.128278574505027 3.5890393113712906 0.07227109097277694</stand>
        <channel-parameters>0.24098777558792142 0.5475386016763382 0.05642610095733332 0.4825715621046203 0.07441835585835228 2.7055386509885784 2.5574894745000067</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.139421763229694" sigma-channel="3.1342581549528203" sigma-noise="0.15443319089880647" total="7.798638785430265">
        <stand>1.7804786274653266e-07 5.712181937920218e-06 0.7234538862880862 1.3746868482681941e-05 5.770054058434033e-21 6.128358159203406 3.5897005452739372 0.07234538862880856</stand>
        <channel-parameters>0.2709673486131727 0.5406261498712617 0.06349528894266948 0.08292088266456568 0.5028823268485039 2.732526533766789 1.3142963239137846</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874788644974" sigma-channel="4.21957594945554" sigma-noise="0.15308884479350324" total="7.05332138180233">
        <stand>8.312859705563841e-08 3.326177133099998e-05 4.213636728153861 8.004737961038717e-05 1.6190599447546244e-20 1.0504182191777836 3.5896273989170355 0.421363672815386</stand>
        <channel-parameters>0.24164899454120994 3.1196772179508527 0.3267843178365512 0.14314340362127956 0.2502026349767327 2.7793777553936834 0.3149935274708946</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415115348174" sigma-channel="4.355439255161949" sigma-noise="0.14934059247053816" total="7.135779193172967">
        <stand>1.0957538944983121e-07 3.326577812238904e-05 4.214141867952629 8.005702230644652e-05 2.0066008889778054e-20 1.0518852733920228 3.5894493644285848 0.42141418679526277</stand>
        <channel-parameters>0.27285575721868177 3.334534041505148 0.4037733068016747 0.2545220119166352 0.15839022113456738 2.664320573691652 0.6517496818705084</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.27916348633644" sigma-channel="7.546618080909901" sigma-noise="0.15527535281058666" total="16.151472526176384">
        <stand>2.4278499823347793e-08 5.706297360565568e-06 1.4459171272358085 1.3732706729458784e-05 1.997988867995068e-20 12.257618183704702 7.178699271427404 0.1445917127235808</stand>
        <channel-parameters>0.24098777558792142 1.095177106183537 0.056426100957333324 0.48257156210462016 0.07441835585835227 5.411545167848716 5.115421590098716</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280110017757703" sigma-channel="6.187822394831297" sigma-noise="0.15443319089880647" total="15.563885688339234">
        <stand>1.7804786274653266e-07 5.712181937920216e-06 1.4474030866160652 1.3746868482681957e-05 4.357682617265106e-20 12.257770957166594 7.180018650991671 0.1447403086616065</stand>
        <channel-parameters>0.2709673486131727 1.0813384167418876 0.06349528894266948 0.0829208826645657 0.5028823268485038 5.465523162539444 2.6288188060472915</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113902083156" sigma-channel="8.395626463127206" sigma-noise="0.15308884479350324" total="14.078442886300142">
        <stand>8.312859705563841e-08 3.326177133099997e-05 8.427188558079889 8.004737961038717e-05 1.7224041965474725e-20 2.101016331331415 7.179876217919836 0.8427188558079888</stand>
        <channel-parameters>0.24164899454121 6.239888210666702 0.3267843178365512 0.14314340362127956 0.2502026349767327 5.559236664113658 0.6300419983007075</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195280487155" sigma-channel="8.655072415904762" sigma-noise="0.14934059247053816" total="14.23550476466571">
        <stand>1.0957538944983121e-07 3.3265778122389047e-05 8.428198719081369 8.005702230644652e-05 2.3596937492700374e-20 2.1039515799932555 7.179521120828688 0.8428198719081366</stand>
        <channel-parameters>0.27285575721868177 6.6696461337777855 0.4037733068016746 0.25452201191663515 0.1583902211345674 5.3291031268030595 1.3036129695589516</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314489561119" sigma-channel="7.5461847226721535" sigma-noise="0.15527535281058666" total="16.15051946429873">
        <stand>2.4278499823347793e-08 5.706297360565568e-06 1.4455869461923103 1.3732706729458784e-05 8.956501822046858e-21 12.256910827241605 7.178285505637522 0.14455869461923102</stand>
        <channel-parameters>0.24098777558792142 1.095110504296297 0.056426100957333324 0.48257156210462016 0.07441835585835227 5.411233257267677 5.115126496032913</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.27926569161177" sigma-channel="6.187471494336715" sigma-noise="0.15443319089880647" total="15.562971496321696">
        <stand>1.7804786274653266e-07 5.712181937920218e-06 1.4470729013997898 1.374686848268194e-05 3.2553439314747235e-20 12.25706786466007 7.179606944029139 0.1447072901399789</stand>
        <channel-parameters>0.2709673486131727 1.081281005408978 0.06349528894266948 0.0829208826645657 0.5028823268485038 5.465209765868865 2.6286680339008104</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.29987101222384" sigma-channel="8.39514683593797" sigma-noise="0.15308884479350324" total="14.077961908041097">
        <stand>8.312859705563841e-08 3.326177133099998e-05 8.427245152760154 8.004737961038717e-05 1.5846118608236747e-20 2.10089640268085 7.179461937862658 0.8427245152760152</stand>
        <channel-parameters>0.24164899454121 6.23953236082337 0.3267843178365512 0.14314340362127956 0.2502026349767327 5.558915895229462 0.6300053693947618</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300951907280924" sigma-channel="8.654574409115428" sigma-noise="0.14934059247053816" total="14.235008775064085">
        <stand>1.0957538944983121e-07 3.3265778122389047e-05 8.42825539281989 8.005702230644652e-05 1.946316742098644e-20 2.103830891187116 7.179106192847677 0.8428255392819886</stand>
        <channel-parameters>0.27285575721868177 6.669260766599457 0.4037733068016746 0.25452201191663515 0.1583902211345674 5.328795140523224 1.3035372323469947</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.798322806669088" sigma-channel="12.556355845622454" sigma-noise="0.15527535281058666" total="26.908109390433093">
        <stand>2.4278499823347793e-08 5.706297360565572e-06 2.4097517754538345 1.3732706729458773e-05 2.870673660912454e-21 20.42912785402014 11.96436086378238 0.24097517754538336</stand>
        <channel-parameters>0.2409877755879214 1.825272976343482 0.056426100957333324 0.4825715621046202 0.0744183558583523 9.019137976220845 8.525604285475927</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.79990191590822" sigma-channel="10.28381356716545" sigma-noise="0.15443319089880647" total="25.92712869373543">
        <stand>1.7804786274653266e-07 5.712181937920219e-06 2.412228373029461 1.3746868482681933e-05 4.880145223551172e-21 20.429383897775484 11.96656051599861 0.241222837302946</stand>
        <channel-parameters>0.2709673486131727 1.8022115574588427 0.06349528894266948 0.0829208826645657 0.5028823268485039 9.109100805342212 4.381314419363326</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.833442210502497" sigma-channel="13.976770201209021" sigma-noise="0.15308884479350324" total="23.45361564765957">
        <stand>8.31285970556384e-08 3.326177133099998e-05 14.04533313571741 8.004737961038717e-05 1.1482694643649817e-21 3.5016539093355035 11.966322269847337 1.4045333135717406</stand>
        <channel-parameters>0.24164899454120997 10.39969506783006 0.32678431783655126 0.1431434036212795 0.2502026349767327 9.265287517228032 1.0500577875325308</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.83524434672899" sigma-channel="14.404768606578187" sigma-noise="0.14934059247053816" total="23.71257242103029">
        <stand>1.0957538944983121e-07 3.326577812238905e-05 14.047016763749571 8.005702230644652e-05 2.2965389287299634e-21 3.506545737053379 11.965730225387476 1.4047016763749567</stand>
        <channel-parameters>0.27285575721868177 11.115948433903531 0.40377330680167467 0.2545220119166352 0.15839022113456738 8.881735882578486 2.1726630368609348</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.797473818673097" sigma-channel="12.555921755803295" sigma-noise="0.15527535281058666" total="26.907155957541786">
        <stand>2.4278499823347793e-08 5.706297360565572e-06 2.409421680259698 1.373270672945877e-05 5.7413473218249085e-22 20.428420497557042 11.9639470979925 0.24094216802596974</stand>
        <channel-parameters>0.2409877755879214 1.825206374456241 0.056426100957333324 0.4825715621046202 0.0744183558583523 9.018826065639809 8.525309191410125</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.799057598550164" sigma-channel="10.283461673465752" sigma-noise="0.15443319089880647" total="25.92621407338909">
        <stand>1.7804786274653266e-07 5.712181937920219e-06 2.411898273663631 1.3746868482681928e-05 3.73187575918619e-21 20.42868080526896 11.966148809036076 0.24118982736636313</stand>
        <channel-parameters>0.2709673486131727 1.8021541461259336 0.06349528894266948 0.0829208826645657 0.5028823268485039 9.108787408671635 4.3811636472168445</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.833199309559372" sigma-channel="13.976290032470478" sigma-noise="0.15308884479350324" total="23.453134449359247">
        <stand>8.31285970556384e-08 3.326177133099998e-05 14.045389715682665 8.004737961038717e-05 5.7413473218249085e-22 3.501533980684939 11.965907989790159 1.4045389715682661</stand>
        <channel-parameters>0.24164899454120997 10.39933921798673 0.32678431783655126 0.1431434036212795 0.2502026349767327 9.264966748343838 1.0500211586265853</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.8350009624232" sigma-channel="14.404269901884216" sigma-noise="0.14934059247053816" total="23.712076148523348">
        <stand>1.0957538944983121e-07 3.3265778122389047e-05 14.047073422752527 8.005702230644652e-05 3.4448083930949455e-21 3.506425048247238 11.965315297406464 1.4047073422752523</stand>
        <channel-parameters>0.27285575721868177 11.11556306672521 0.40377330680167467 0.2545220119166352 0.15839022113456738 8.88142789629865 2.1725872996489772</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="3.742315746007011e-08" sigma-stand="4.794384647190975e-07" bound="8.177254365976048e-12" sigma-canonical="8.040714378404452e-08" sigma-bias-instability="3.2556234612001923e-08" sigma-total="4.819975545359108e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="9.851167057953693e-08" sigma-stand="7.574024162936645e-06" bound="9.158803358361936e-06" sigma-canonical="7.962549993951696e-06" sigma-bias-instability="6.225003675477955e-08" sigma-total="7.574920569686819e-06"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.2536841428103887e-07" sigma-stand="1.0963063180969616e-05" bound="1.8827830694471177e-09" sigma-canonical="1.2060406527506694e-05" sigma-bias-instability="7.922095269349281e-08" sigma-total="1.096406619409864e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="9.29982760331696e-08" sigma-stand="6.068911665335771e-06" bound="8.635415444584556e-06" sigma-canonical="2.9260887015475753e-06" sigma-bias-instability="5.876609408891094e-08" sigma-total="6.069908643036418e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.936939971949232e-09" sigma-stand="8.290913728785156e-08" bound="2.4071220009702504e-13" sigma-canonical="1.4188714841294473e-08" sigma-bias-instability="5.110429859778479e-09" sigma-total="8.32783813207129e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.221090844614976e-09" sigma-stand="1.0028675227353929e-07" bound="1.8800334786659535e-13" sigma-canonical="1.4188640632795863e-08" sigma-bias-instability="5.306855022116834e-09" sigma-total="1.0061956749607382e-07"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.84012157473842e-09" sigma-stand="9.395544438575844e-08" bound="1.7427144839012523e-13" sigma-canonical="1.41886406661268e-08" sigma-bias-instability="4.988532961277455e-09" sigma-total="9.426886023941747e-08"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="3.7722502570174524e-08" sigma-stand="5.396155691931008e-07" bound="9.09587125470477e-12" sigma-canonical="8.013112060781044e-08" sigma-bias-instability="3.255333249134391e-08" sigma-total="5.419111266361329e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="9.177595388144726e-08" sigma-stand="7.470742393609544e-06" bound="9.635898715471432e-06" sigma-canonical="9.63211196864887e-06" sigma-bias-instability="5.752836749940928e-08" sigma-total="7.471527571417565e-06"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.1713204894253383e-07" sigma-stand="1.1070530436295565e-05" bound="2.2465046792619008e-09" sigma-canonical="1.2060060062378658e-05" sigma-bias-instability="7.342245186987043e-08" sigma-total="1.1071393539851907e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.0827237299144368e-07" sigma-stand="3.1164985500341174e-06" bound="9.084260411506171e-06" sigma-canonical="8.206052747410151e-06" sigma-bias-instability="6.786889804311895e-08" sigma-total="3.119117231916675e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.9473397974174844e-09" sigma-stand="9.32895700437281e-08" bound="4.685988798801095e-13" sigma-canonical="1.4140014109023964e-08" sigma-bias-instability="5.047799353534682e-09" sigma-total="9.361514304813695e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.114452573221343e-09" sigma-stand="1.0472713310977208e-07" bound="3.476864851912034e-13" sigma-canonical="1.4139940602482252e-08" sigma-bias-instability="5.194460033165866e-09" sigma-total="1.0503400094587583e-07"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.085593515483609e-09" sigma-stand="1.0454269820024031e-07" bound="3.828563098323299e-13" sigma-canonical="1.4139940575434189e-08" sigma-bias-instability="5.1660292489449336e-09" sigma-total="1.0484702214952592e-07"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="3.7242978077549014e-08" sigma-stand="4.807731281270496e-07" bound="9.672934547988125e-12" sigma-canonical="7.973265832150285e-08" sigma-bias-instability="3.255563784791267e-08" sigma-total="4.833111934363176e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="9.19300410761535e-08" sigma-stand="7.403437409621587e-06" bound="9.107350334024146e-06" sigma-canonical="7.96252937556986e-06" sigma-bias-instability="5.837104215390828e-08" sigma-total="7.404238231526507e-06"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.2474920735578704e-07" sigma-stand="1.1260480809511194e-05" bound="1.5071447376640687e-09" sigma-canonical="1.2060208323179784e-05" sigma-bias-instability="7.920959407499054e-08" sigma-total="1.1261450376656609e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="9.86193849930742e-08" sigma-stand="4.3540095638684555e-06" bound="8.585824717394547e-06" sigma-canonical="2.9257135767879667e-06" sigma-bias-instability="6.26184455991965e-08" sigma-total="4.355576441193939e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.834696914476446e-09" sigma-stand="8.238236191807318e-08" bound="2.0412575186309314e-13" sigma-canonical="1.406969528929938e-08" sigma-bias-instability="5.022894021229559e-09" sigma-total="8.274132406260308e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.883782457260747e-09" sigma-stand="9.360293393454834e-08" bound="1.536130231411509e-13" sigma-canonical="1.406962108215806e-08" sigma-bias-instability="5.0794917864081875e-09" sigma-total="9.392512642508381e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.193194845061664e-09" sigma-stand="1.004475396122495e-07" bound="1.465731423108532e-13" sigma-canonical="1.4069621026327716e-08" sigma-bias-instability="5.3038722964035855e-09" sigma-total="1.0077794866874344e-07"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="3.720251797015118e-08" sigma-stand="5.434345787226992e-07" bound="5.40906531516696e-12" sigma-canonical="7.850425126647818e-08" sigma-bias-instability="3.255276940816746e-08" sigma-total="5.456783406833904e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.085058045312498e-07" sigma-stand="7.912187361860538e-06" bound="9.292369240098033e-06" sigma-canonical="9.63243802769923e-06" sigma-bias-instability="6.896468604613566e-08" sigma-total="7.91323186104919e-06"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.1553185219123756e-07" sigma-stand="1.0794930520349983e-05" bound="1.4812081350746369e-09" sigma-canonical="1.2060403796160286e-05" sigma-bias-instability="7.343033819137114e-08" sigma-total="1.0795798468043998e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="8.843436266126173e-08" sigma-stand="9.021062667103268e-06" bound="8.761481078269933e-06" sigma-canonical="8.20457152597459e-06" sigma-bias-instability="5.620757424203019e-08" sigma-total="9.021671218333428e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.25910911175228e-09" sigma-stand="1.0188989223730225e-07" bound="1.7491782982980464e-13" sigma-canonical="1.3852939157579315e-08" sigma-bias-instability="5.358682216229469e-09" sigma-total="1.0222251250138799e-07"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.764372241397585e-09" sigma-stand="1.0224887421772268e-07" bound="3.312153249695153e-13" sigma-canonical="1.3852863759267754e-08" sigma-bias-instability="4.959406756732084e-09" sigma-total="1.0253124392841331e-07"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.863566588569365e-09" sigma-stand="1.0359204929948462e-07" bound="2.0008123357387785e-13" sigma-canonical="1.3852863771080966e-08" sigma-bias-instability="5.082973827347404e-09" sigma-total="1.0388229259183172e-07"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.956634808783098e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333318795446144" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941693388477241" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0034458915176110317" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.002908879060963357" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170295050596" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
