<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="a713a876e11983eb2706687ea467019cadb85cac0cde0c3ea2d16e9ca1911536">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="fd28512b8801bdb793e809b3a70018c70bf5d2ed95bc844f77c539a4a682a040">
    <service-file path="service.xml" sha256="09f2045854fe39b9a91c562d0e530183f9c8ee7548ab78a79a652cc58c77b357"/>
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.034188230334937" noise-sigma="3.5624526819267235" condition-number="13.98211748111905" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="4.619302871968123e-110" adequacy-chi2="21.94596271927381" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
        <row>0.05807974286181498 0.0007317732600812601 -0.00012695565863809417 0.002384181768359043 0.00012916090137705618 0.00035301261657714415 5.422033799600518e-05 -0.016860629745948312 -0.008553392665400375 0.01819410478910615 -0.018942655435991013 0.0013113392315073989 -0.022936109904053963 -2.020115129556709e-05 6.46938660520308e-05 6.08929079192875e-05 3.81526837616762e-05 -7.47700667801653e-05 -2.7056777445340327e-05 -2.1607379103769466e-05 3.010996356293469e-06 5.769873655186932e-05 -5.171396550014425e-06</row>
        <row>0.0007317732600812601 0.0012019696505840187 0.00010335804408463938 -0.00019924451545663392 5.202516647038672e-05 -1.8472690393773433e-05 3.590974023903953e-06 -0.0017957574365472454 -0.00032769466256892714 0.004209363789815497 0.0010955389856651529 -0.003547238747018762 0.00028584000907106783 -2.1098861454642883e-06 6.663242619240647e-06 5.584778142862093e-06 2.9307885321533954e-06 -7.3777810737195335e-06 -2.541210273649125e-06 -2.3357062839974325e-06 1.0981379007791072e-06 5.088247231568299e-06 -3.103978757816067e-07</row>
        <row>-0.00012695565863809417 0.00010335804408463938 0.0021459853639874834 1.3892355332122768e-05 -9.634852271164215e-06 6.897908054081868e-05 5.392692310575055e-06 2.158750641571085e-05 0.00879908802099976 -0.0005956362933693649 0.00045461713533512374 0.00337722367827347 0.001042311946197422 -1.8286007938325228e-06 5.355853854955504e-06 5.935415914789499e-06 3.5961034704049193e-06 -6.927002016085704e-06 -2.7196114312366757e-06 -2.72204166333025e-06 -1.735223601834532e-07 5.044809798109185e-06 -5.10474228598438e-07</row>
        <row>0.002384181768359043 -0.00019924451545663392 1.3892355332122768e-05 0.003138361313349679 5.986359921797133e-06 7.694014479936106e-06 8.829757469928357e-06 -0.0007029441505935236 -0.0013570121238482477 0.010902503041098922 -0.0005052208709379967 0.005627408995173877 0.00026262729660999793 -5.372504482197101e-07 2.0701726476318786e-06 2.4836614479382656e-06 1.7437662842151945e-06 -3.425633539074527e-06 -1.6688800921941878e-06 -8.067750206264462e-07 -1.4390593554308088e-06 2.8287442414244618e-06 -1.0523826446682874e-06</row>
        <row>0.00012916090137705618 5.202516647038672e-05 -9.634852271164215e-06 5.986359921797133e-06 8.772525598705348 -1.660491577943275 0.6121082297087975 1.0127559570859983e-05 -0.0002667945599154947 8.653117519481718e-05 0.0001856624451167687 -0.0001514562637320765 4.811494493145887e-05 -0.43578067703870255 1.076542178049781 1.0710924064020257 0.5900368965321059 -1.2630252813163756 -0.5303871818749708 -0.4046030715606639 0.08562359605572463 0.9519240078411941 -0.05201249690133886</row>
        <row>0.00035301261657714415 -1.8472690393773433e-05 6.897908054081868e-05 7.694014479936106e-06 -1.660491577943275 14.781414339240127 1.1033352873546463 -0.0002236486328845628 0.0003813798169395534 0.00011586230720015213 -0.00017138515178700137 -0.00018956115118016331 8.466839069383821e-05 -0.40547700951771026 1.132850456718168 1.2360673395021489 0.8239658399364116 -1.4900871184286077 -0.5024817553365668 -0.6189928492660693 0.046623597016146205 0.9767696125799108 -0.10345731255614939</row>
        <row>5.422033799600518e-05 3.590974023903953e-06 5.392692310575055e-06 8.829757469928357e-06 0.6121082297087975 1.1033352873546463 20.0311873648029 -2.0555405597173942e-05 -7.0708531594828625e-06 0.0003901253994479481 8.752987969733534e-06 -0.0005110906030233185 1.751945779731734e-05 -0.05689302428451636 0.3070626652721343 0.09581180808759172 0.2385912774225211 -0.377595801346016 -0.09144301755174958 -0.10371013336700273 -0.22460541384556473 0.2818976706670891 -0.25890797956498574</row>
        <row>-0.016860629745948312 -0.0017957574365472454 2.158750641571085e-05 -0.0007029441505935236 1.0127559570859983e-05 -0.0002236486328845628 -2.0555405597173942e-05 0.08470083114421072 0.023029955255354267 -0.050502784469167235 -0.013289115083890725 0.023176926892884125 -0.00961117099334152 1.0104425824857212e-05 -3.5661655064783765e-05 -2.1344949617102622e-05 -1.2057953348351997e-05 3.358064513071812e-05 8.061243185336448e-06 1.1152006148406829e-05 -7.063627213190756e-06 -1.893545758763872e-05 1.9633547151136674e-06</row>
        <row>-0.008553392665400375 -0.00032769466256892714 0.00879908802099976 -0.0013570121238482477 -0.0002667945599154947 0.0003813798169395534 -7.0708531594828625e-06 0.023029955255354267 0.7963879673525965 0.20833418969381998 0.03487792615611529 -0.19886516564620416 -0.056073240940587306 -5.897097101666585e-07 -7.4846525002051045e-06 1.632502151258225e-05 -3.479365567343925e-05 -2.0983638623728487e-05 -1.868171724134611e-05 -1.7482777836971535e-07 5.1349401777232926e-06 1.3876284197419644e-05 6.159617869143502e-07</row>
        <row>0.01819410478910615 0.004209363789815497 -0.0005956362933693649 0.010902503041098922 8.653117519481718e-05 0.00011586230720015213 0.0003901253994479481 -0.050502784469167235 0.20833418969381998 1.1961593292077453 0.005853828205290426 -0.11174405516217684 -0.20916445657207625 -1.0047789581610176e-05 3.390792338180322e-05 5.601290967492824e-05 8.258143493372393e-06 -0.00011843954826737067 -3.5873927521542136e-05 -1.1490300774635273e-05 1.8358380043095773e-06 5.873011493660412e-05 -4.040636279404048e-06</row>
        <row>-0.018942655435991013 0.0010955389856651529 0.00045461713533512374 -0.0005052208709379967 0.0001856624451167687 -0.00017138515178700137 8.752987969733534e-06 -0.013289115083890725 0.03487792615611529 0.005853828205290426 0.19270179099816198 -0.032421851503243365 -0.03677301057624165 -3.340983030182373e-06 1.1830378991645852e-05 4.315120408207486e-06 5.003749689998811e-06 -8.400169779766557e-06 1.0815884137268914e-06 -1.5494955846899194e-05 3.785534286383871e-06 3.125950270410658e-06 -7.754362812539325e-07</row>
        <row>0.0013113392315073989 -0.003547238747018762 0.00337722367827347 0.005627408995173877 -0.0001514562637320765 -0.00018956115118016331 -0.0005110906030233185 0.023176926892884125 -0.19886516564620416 -0.11174405516217684 -0.032421851503243365 1.1602693020433292 -0.010288647631617928 1.606399124809651e-05 -5.180615049625955e-05 -0.00011250037186806936 -2.266850271761251e-05 0.00011478352403125613 7.813196243201611e-05 1.9544567042236036e-05 -5.035283576026641e-05 -0.00010037324374426977 1.511993862609005e-06</row>
        <row>-0.022936109904053963 0.00028584000907106783 0.001042311946197422 0.00026262729660999793 4.811494493145887e-05 8.466839069383821e-05 1.751945779731734e-05 -0.00961117099334152 -0.056073240940587306 -0.20916445657207625 -0.03677301057624165 -0.010288647631617928 0.31542277476680003 -5.655008395571741e-06 1.8758444519456514e-05 9.843447387761258e-06 1.3838520993699497e-05 -2.766861255691707e-06 3.127978770054409e-07 -5.146069829592802e-06 2.843343412538718e-07 -6.494457268744235e-06 -1.7824966953877281e-06</row>
        <row>-2.020115129556709e-05 -2.1098861454642883e-06 -1.8286007938325228e-06 -5.372504482197101e-07 -0.43578067703870255 -0.40547700951771026 -0.05689302428451636 1.0104425824857212e-05 -5.897097101666585e-07 -1.0047789581610176e-05 -3.340983030182373e-06 1.606399124809651e-05 -5.655008395571741e-06 0.048013548504387375 -0.10184226770054836 -0.11411458049883644 -0.06168603521487329 0.125787017553663 0.05694734809503838 0.038193563210532876 -0.0017949003420904724 -0.0964053278453491 0.004830905341948702</row>
        <row>6.46938660520308e-05 6.663242619240647e-06 5.355853854955504e-06 2.0701726476318786e-06 1.076542178049781 1.132850456718168 0.3070626652721343 -3.5661655064783765e-05 -7.4846525002051045e-06 3.390792338180322e-05 1.1830378991645852e-05 -5.180615049625955e-05 1.8758444519456514e-05 -0.10184226770054836 0.6216154331377238 0.7479468734187283 0.3059708752846925 -0.7383380472406694 -0.5508153931645502 -0.13143146083950416 -0.06782944404220101 0.42456365731275647 -0.029093972826708038</row>
        <row>6.08929079192875e-05 5.584778142862093e-06 5.935415914789499e-06 2.4836614479382656e-06 1.0710924064020257 1.2360673395021489 0.09581180808759172 -2.1344949617102622e-05 1.632502151258225e-05 5.601290967492824e-05 4.315120408207486e-06 -0.00011250037186806936 9.843447387761258e-06 -0.11411458049883644 0.7479468734187283 6.723381273183428 0.7772120448730526 -4.610444087970991 -5.684056998323127 -0.14296270000392355 -2.520624636597828 3.476825661163363 -0.08600471822818968</row>
        <row>3.81526837616762e-05 2.9307885321533954e-06 3.5961034704049193e-06 1.7437662842151945e-06 0.5900368965321059 0.8239658399364116 0.2385912774225211 -1.2057953348351997e-05 -3.479365567343925e-05 8.258143493372393e-06 5.003749689998811e-06 -2.266850271761251e-05 1.3838520993699497e-05 -0.06168603521487329 0.3059708752846925 0.7772120448730526 0.40562938688296096 -0.5825115909390832 -0.631442039490513 -0.078073573952061 -0.24072926824737748 0.4439147522858136 -0.023094539072409194</row>
        <row>-7.47700667801653e-05 -7.3777810737195335e-06 -6.927002016085704e-06 -3.425633539074527e-06 -1.2630252813163756 -1.4900871184286077 -0.377595801346016 3.358064513071812e-05 -2.0983638623728487e-05 -0.00011843954826737067 -8.400169779766557e-06 0.00011478352403125613 -2.766861255691707e-06 0.125787017553663 -0.7383380472406694 -4.610444087970991 -0.5825115909390832 3.959769883501977 3.9675855981563677 0.16692544879320267 1.6308723125047322 -2.587373540410493 0.07556237233320912</row>
        <row>-2.7056777445340327e-05 -2.541210273649125e-06 -2.7196114312366757e-06 -1.6688800921941878e-06 -0.5303871818749708 -0.5024817553365668 -0.09144301755174958 8.061243185336448e-06 -1.868171724134611e-05 -3.5873927521542136e-05 1.0815884137268914e-06 7.813196243201611e-05 3.127978770054409e-07 0.05694734809503838 -0.5508153931645502 -5.684056998323127 -0.631442039490513 3.9675855981563677 5.200987435438064 0.07346856686752808 2.1673474438345095 -2.8862164560544885 0.048079335072416934</row>
        <row>-2.1607379103769466e-05 -2.3357062839974325e-06 -2.72204166333025e-06 -8.067750206264462e-07 -0.4046030715606639 -0.6189928492660693 -0.10371013336700273 1.1152006148406829e-05 -1.7482777836971535e-07 -1.1490300774635273e-05 -1.5494955846899194e-05 1.9544567042236036e-05 -5.146069829592802e-06 0.038193563210532876 -0.13143146083950416 -0.14296270000392355 -0.078073573952061 0.16692544879320267 0.07346856686752808 0.08630624260649099 -0.004452254831943934 -0.11673849018072917 0.009732364736155597</row>
        <row>3.010996356293469e-06 1.0981379007791072e-06 -1.735223601834532e-07 -1.4390593554308088e-06 0.08562359605572463 0.046623597016146205 -0.22460541384556473 -7.063627213190756e-06 5.1349401777232926e-06 1.8358380043095773e-06 3.785534286383871e-06 -5.035283576026641e-05 2.843343412538718e-07 -0.0017949003420904724 -0.06782944404220101 -2.520624636597828 -0.24072926824737748 1.6308723125047322 2.1673474438345095 -0.004452254831943934 1.4117148246596525 -1.3773994850975466 0.02428240112289725</row>
        <row>5.769873655186932e-05 5.088247231568299e-06 5.044809798109185e-06 2.8287442414244618e-06 0.9519240078411941 0.9767696125799108 0.2818976706670891 -1.893545758763872e-05 1.3876284197419644e-05 5.873011493660412e-05 3.125950270410658e-06 -0.00010037324374426977 -6.494457268744235e-06 -0.0964053278453491 0.42456365731275647 3.476825661163363 0.4439147522858136 -2.587373540410493 -2.8862164560544885 -0.11673849018072917 -1.3773994850975466 2.2659920412704793 -0.06669803741738746</row>
        <row>-5.171396550014425e-06 -3.103978757816067e-07 -5.10474228598438e-07 -1.0523826446682874e-06 -0.05201249690133886 -0.10345731255614939 -0.25890797956498574 1.9633547151136674e-06 6.159617869143502e-07 -4.040636279404048e-06 -7.754362812539325e-07 1.511993862609005e-06 -1.7824966953877281e-06 0.004830905341948702 -0.029093972826708038 -0.08600471822818968 -0.023094539072409194 0.07556237233320912 0.048079335072416934 0.009732364736155597 0.02428240112289725 -0.06669803741738746 0.06743617910463919</row>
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
        <physical-parameter name="mu" value="4.464149980088962e-07" sigma="4.820167870891911e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000913048805656e-06" sigma="1.5150549686259795e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-6.744706704551671e-05" sigma="6.069962553418262e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="8.391993904051049e-05" sigma="8.951672089218195e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="1.314039112317784e-08" sigma="8.328324452022627e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.1763347216328894e-09" sigma="1.0062043023449147e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.3333453527313955e-09" sigma="9.427122840359041e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="0.00010278542998687357" sigma="1.096407567996836e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552489934778394" sigma="6.0699180715318724e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.1022848579050315" noise-sigma="3.5527352456245485" condition-number="13.98211748111905" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.8084225604873712e-109" adequacy-chi2="22.595331886868532" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
        <row>0.07342031815512688 0.004557534304644716 0.0010627174186374447 0.0019216756219970846 -0.00019267645422790824 0.00014173890145929187 -0.00013457503371073178 -0.018980231361714516 0.005453632456590488 0.02619660336192417 -0.018790420433852848 -0.0023066616056357215 -0.02197261974733106 -4.290395802707395e-05 -1.3739999579852092e-05 9.732123111044183e-05 0.00013771433964526188 -0.00015762726402796036 -6.566219364853607e-05 -1.343265992623907e-05 -4.965806539430894e-05 0.00014409286928153948 7.131791284965849e-07</row>
        <row>0.004557534304644716 0.0027218521031269483 -5.9845905130340796e-06 -0.00026589098218668996 1.2446947990662763e-05 1.4545838027180497e-05 2.3185382239977577e-05 0.0013841109314182115 0.0013463221777585922 0.0048610017611871205 0.0020786322579461236 -0.003783711468296645 -0.0011633134885304986 -5.662178574221344e-06 -1.5489384599337797e-06 1.1365528516130868e-05 1.4578050198735422e-05 -1.7180315611628058e-05 -8.51800394819554e-06 -1.3642212937582608e-06 -5.9776568050742275e-06 1.6452846296798663e-05 -1.2732152412405643e-08</row>
        <row>0.0010627174186374447 -5.9845905130340796e-06 0.0026740702442133103 3.210176074812735e-08 -1.1915245703953837e-06 1.165538401565752e-05 4.268950758058856e-06 -0.00026380666659408923 0.00837299796622587 -0.0013463405820723193 0.00039987459193795415 0.003541952580517459 0.0003381882810857932 -1.2877048409581782e-06 -1.3199486563037504e-06 3.7159026903483606e-06 4.323785153046835e-06 -6.039059269096076e-06 -2.398921249554689e-06 -1.2225682531728094e-06 -1.6400031811041372e-06 4.005323200574608e-06 -1.2444387760997355e-07</row>
        <row>0.0019216756219970846 -0.00026589098218668996 3.210176074812733e-08 0.002301725489198121 2.784732237479756e-05 8.79688549129168e-06 5.726085319312547e-05 -0.0011104237815208278 -0.0016931444470098327 0.008718692034155977 -5.734402641322167e-05 0.004111491329337725 -0.0003780130292696786 -2.452193071245219e-06 -6.771048475878041e-07 4.722083189512484e-06 8.186104002554142e-06 -1.0011785416334548e-05 -4.255440950573886e-06 -8.098636903748069e-07 -3.6573608670287203e-06 8.357545754834326e-06 -8.909724233613422e-07</row>
        <row>-0.00019267645422790824 1.2446947990662763e-05 -1.1915245703953837e-06 2.784732237479756e-05 6.3019759735614835 -0.8465365009698311 5.44260792131949 -5.892888089940297e-05 -7.343417543187372e-06 -0.00015773214376488135 -7.152207787713256e-06 3.798783606394868e-05 -0.00017277897907709742 0.06618831309075089 0.08017967734458364 -0.4234672839188758 -0.9008050259234271 0.8355881094807186 0.153078252989127 0.08181856435834994 0.3152974050227442 -0.7547344576654371 0.052129167515106656</row>
        <row>0.00014173890145929187 1.4545838027180497e-05 1.165538401565752e-05 8.79688549129168e-06 -0.8465365009698311 20.433520767915883 0.051859714217851564 1.2959475827820002e-05 -0.0002574963331028584 -8.702864723052471e-06 -4.299936379595351e-07 -0.0004517732438662359 2.632950446054624e-05 -0.334524512632983 -0.26868135060876625 0.7423055559224527 1.084822945114792 -1.2209606941677655 -0.494563248166186 -0.2918497842490793 -0.39869477725946445 0.9446511509444852 -0.004272094694355654</row>
        <row>-0.00013457503371073178 2.3185382239977577e-05 4.268950758058856e-06 5.726085319312547e-05 5.44260792131949 0.051859714217851564 10.087573514696079 -8.891507410408296e-05 -2.638089251593264e-06 -0.0002245901523854859 -1.9166811238107153e-05 2.0264853900148873e-05 -0.0002024201506422395 0.019042479841234083 -0.00466691247383938 -0.14036048030221188 0.1320188973041391 -0.08783769121886871 0.036396162638610056 -0.004054706549329301 -0.20908670859212575 0.0834105092332835 -0.17798620972365067</row>
        <row>-0.018980231361714516 0.0013841109314182115 -0.00026380666659408923 -0.0011104237815208278 -5.892888089940297e-05 1.2959475827820002e-05 -8.891507410408296e-05 0.2580088514808539 -0.05073268455410861 -0.17866290408856786 -0.0750375003279834 0.10294949931805349 -0.01123780629984486 -1.5014003506115005e-05 1.8798795523602869e-06 -1.967386451699752e-06 1.1143478073169463e-05 -1.380013808370262e-05 6.033708218231561e-06 -1.2327146791907172e-06 2.6229108249255675e-06 4.207882315663846e-06 8.673024854731052e-07</row>
        <row>0.005453632456590488 0.0013463221777585922 0.00837299796622587 -0.0016931444470098327 -7.343417543187372e-06 -0.0002574963331028584 -2.638089251593264e-06 -0.05073268455410861 0.6705580791535052 0.15418463379315053 0.0023815895660001052 -0.2432534398748253 -0.024653332873422373 -9.84959053198946e-07 -4.542974270350943e-05 1.530293164343182e-05 1.0711286230222097e-05 -4.854427559683266e-05 -2.7857587402506133e-05 -3.5459626613548e-06 -5.576343406668964e-06 3.05903985324931e-05 1.9623085079566355e-06</row>
        <row>0.02619660336192417 0.0048610017611871205 -0.0013463405820723193 0.008718692034155977 -0.00015773214376488135 -8.702864723052471e-06 -0.0002245901523854859 -0.17866290408856786 0.15418463379315053 1.1087539074671626 0.02306754663190202 -0.21364578843745133 -0.1548953779691352 6.423025656013565e-06 -1.0277395235411753e-05 -2.334086891552359e-05 -3.6589657942165713e-06 -1.9797262629550957e-05 -8.132073461019639e-05 9.373669551224768e-07 -1.6078417607762594e-05 3.72093363665215e-05 3.99873344035373e-06</row>
        <row>-0.018790420433852848 0.0020786322579461236 0.00039987459193795415 -5.734402641322167e-05 -7.152207787713256e-06 -4.299936379595351e-07 -1.9166811238107153e-05 -0.0750375003279834 0.0023815895660001052 0.02306754663190202 0.2701541470297032 -0.06907120384589835 -0.029264877572257295 2.015205729656953e-06 9.639079684373245e-08 -2.977369605196418e-06 -1.537739690894285e-05 1.1001919182890306e-05 5.149520707188342e-06 1.1183760253266498e-07 -1.1873935951186144e-05 -3.755362917000868e-06 1.1898997279774146e-06</row>
        <row>-0.0023066616056357215 -0.003783711468296645 0.003541952580517459 0.004111491329337725 3.798783606394868e-05 -0.0004517732438662359 2.0264853900148873e-05 0.10294949931805349 -0.2432534398748253 -0.21364578843745133 -0.06907120384589835 1.1509942130129323 -0.007973657846545882 1.2237658124403044e-05 1.6944940158558202e-05 -7.343619256441115e-05 -4.5756610552745725e-05 3.8330745977244285e-05 8.234606171674952e-05 2.8620681246047193e-06 2.4635029088008363e-05 -0.00015215330921334035 3.2041014045931333e-07</row>
        <row>-0.02197261974733106 -0.0011633134885304986 0.0003381882810857932 -0.0003780130292696786 -0.00017277897907709742 2.632950446054624e-05 -0.0002024201506422395 -0.01123780629984486 -0.024653332873422373 -0.1548953779691352 -0.029264877572257295 -0.007973657846545882 0.22412418381538887 -7.430200384999175e-06 -7.475254208393413e-07 2.0282983039600737e-05 2.8009433976093938e-05 -2.0578002418207814e-05 -1.239710342676113e-05 -2.5820981873889432e-06 -1.0253290282432758e-05 2.1348988759633407e-05 -1.244662927975019e-05</row>
        <row>-4.290395802707395e-05 -5.662178574221344e-06 -1.2877048409581782e-06 -2.452193071245219e-06 0.06618831309075089 -0.334524512632983 0.019042479841234083 -1.5014003506115005e-05 -9.84959053198946e-07 6.423025656013565e-06 2.015205729656953e-06 1.2237658124403044e-05 -7.430200384999175e-06 0.1594160993914538 0.03155996424545862 -0.30333559517678566 -0.3532233771303048 0.41873550800360376 0.20854743533018452 0.031440977751806536 0.1555857761210055 -0.3872154229848382 -0.002143148576710155</row>
        <row>-1.3739999579852092e-05 -1.5489384599337797e-06 -1.3199486563037504e-06 -6.771048475878041e-07 0.08017967734458364 -0.26868135060876625 -0.00466691247383938 1.8798795523602869e-06 -4.542974270350943e-05 -1.0277395235411753e-05 9.639079684373245e-08 1.6944940158558202e-05 -7.475254208393413e-07 0.03155996424545862 0.25134670501298895 0.15543972867530945 -0.10244951675582692 -0.1101322708853351 -0.17887904548760486 -0.012005508378199395 0.03761393662858392 -0.04870937879056939 0.0003961152756765006</row>
        <row>9.732123111044183e-05 1.1365528516130868e-05 3.7159026903483606e-06 4.722083189512484e-06 -0.4234672839188758 0.7423055559224527 -0.14036048030221188 -1.967386451699752e-06 1.530293164343182e-05 -2.334086891552359e-05 -2.977369605196418e-06 -7.343619256441115e-05 2.0282983039600737e-05 -0.30333559517678566 0.15543972867530945 5.4677696019618685 1.1453162678109385 -3.8829716665669762 -4.549324792048303 -0.11022019985682883 -2.209021366896693 3.3296126310138177 -0.03692610341101578</row>
        <row>0.00013771433964526188 1.4578050198735422e-05 4.323785153046835e-06 8.186104002554142e-06 -0.9008050259234271 1.084822945114792 0.1320188973041391 1.1143478073169463e-05 1.0711286230222097e-05 -3.6589657942165713e-06 -1.537739690894285e-05 -4.5756610552745725e-05 2.8009433976093938e-05 -0.3532233771303048 -0.10244951675582692 1.1453162678109385 1.2882768026601235 -1.4191938162434936 -0.8707887411068699 -0.10270418079881864 -0.6173739538396229 1.3165971135426533 -0.012840229175807105</row>
        <row>-0.00015762726402796036 -1.7180315611628058e-05 -6.039059269096076e-06 -1.0011785416334548e-05 0.8355881094807186 -1.2209606941677655 -0.08783769121886871 -1.380013808370262e-05 -4.854427559683266e-05 -1.9797262629550957e-05 1.1001919182890306e-05 3.8330745977244285e-05 -2.0578002418207814e-05 0.41873550800360376 -0.1101322708853351 -3.8829716665669762 -1.4191938162434936 3.8752836588796082 3.245262448675178 0.1554988706256077 1.5788848508662603 -2.979051524071833 0.034399502729222584</row>
        <row>-6.566219364853607e-05 -8.51800394819554e-06 -2.398921249554689e-06 -4.255440950573886e-06 0.153078252989127 -0.494563248166186 0.036396162638610056 6.033708218231561e-06 -2.7857587402506133e-05 -8.132073461019639e-05 5.149520707188342e-06 8.234606171674952e-05 -1.239710342676113e-05 0.20854743533018452 -0.17887904548760486 -4.549324792048303 -0.8707887411068699 3.245262448675178 4.079305643637098 0.08655318086598904 1.7879583895630007 -2.7154389580740124 0.022366260199470436</row>
        <row>-1.343265992623907e-05 -1.3642212937582608e-06 -1.2225682531728094e-06 -8.098636903748069e-07 0.08181856435834994 -0.2918497842490793 -0.004054706549329301 -1.2327146791907172e-06 -3.5459626613548e-06 9.373669551224768e-07 1.1183760253266498e-07 2.8620681246047193e-06 -2.5820981873889432e-06 0.031440977751806536 -0.012005508378199395 -0.11022019985682883 -0.10270418079881864 0.1554988706256077 0.08655318086598904 0.07013614472042062 0.037603114214127396 -0.12664996440516196 0.00033820661225488803</row>
        <row>-4.965806539430894e-05 -5.9776568050742275e-06 -1.6400031811041372e-06 -3.6573608670287203e-06 0.3152974050227442 -0.39869477725946445 -0.20908670859212575 2.6229108249255675e-06 -5.576343406668964e-06 -1.6078417607762594e-05 -1.1873935951186144e-05 2.4635029088008363e-05 -1.0253290282432758e-05 0.1555857761210055 0.03761393662858392 -2.209021366896693 -0.6173739538396229 1.5788848508662603 1.7879583895630007 0.037603114214127396 1.296060486739505 -1.5412231623575936 0.021708474542346246</row>
        <row>0.00014409286928153948 1.6452846296798663e-05 4.005323200574608e-06 8.357545754834326e-06 -0.7547344576654371 0.9446511509444852 0.0834105092332835 4.207882315663846e-06 3.05903985324931e-05 3.72093363665215e-05 -3.755362917000868e-06 -0.00015215330921334035 2.1348988759633407e-05 -0.3872154229848382 -0.04870937879056939 3.3296126310138177 1.3165971135426533 -2.979051524071833 -2.7154389580740124 -0.12664996440516196 -1.5412231623575936 2.89109691787363 -0.03402604323218674</row>
        <row>7.131791284965849e-07 -1.2732152412405643e-08 -1.2444387760997355e-07 -8.909724233613422e-07 0.052129167515106656 -0.004272094694355654 -0.17798620972365067 8.673024854731052e-07 1.9623085079566355e-06 3.99873344035373e-06 1.1898997279774146e-06 3.2041014045931333e-07 -1.244662927975019e-05 -0.002143148576710155 0.0003961152756765006 -0.03692610341101578 -0.012840229175807105 0.034399502729222584 0.022366260199470436 0.00033820661225488803 0.021708474542346246 -0.03402604323218674 0.044890168918479835</row>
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
        <physical-parameter name="mu" value="-4.7197835527781446e-07" sigma="5.419001085264191e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9999130131717603e-06" sigma="1.494239577031066e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="8.608796753196767e-05" sigma="3.1191636528980506e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-9.518441857388764e-05" sigma="9.040278420040723e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-2.4312723002186637e-08" sigma="9.361394589919917e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="3.269564471156775e-09" sigma="1.0503232403219148e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.4245015532076747e-08" sigma="1.0484537689342626e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="1.57067975724773" sigma="1.1071388339928985e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554025292247761" sigma="3.1191014612563855e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.011496300686349" noise-sigma="3.525014612384052" condition-number="13.98211748111905" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="8.6945540772802e-108" adequacy-chi2="19.1699332233102" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
        <row>0.058394802417815014 0.0008961223390343625 0.0016574429491102406 0.0018201864040198901 8.051527398542675e-05 -0.00020787551859213503 0.00012005370282456237 -0.018098068070834257 0.023029723154229444 0.015977365687994065 -0.019546844147995433 -0.0034327948023192404 -0.021931135576764883 -1.5301229382750368e-05 -6.972225571806941e-05 5.630762700840965e-05 3.9114721348402355e-05 -7.351974225080708e-05 -2.8624489782517013e-05 8.469833417716117e-06 -4.3429545718826755e-06 7.750791657952424e-05 -1.140233848545098e-05</row>
        <row>0.0008961223390343625 0.0012441768698929752 -0.0001694844868123538 -0.00017850270588587862 4.595573679533214e-05 3.0099793278675527e-05 9.700061655367823e-06 -0.002619917629333122 0.005255625868199165 0.006429922116548295 0.00077244717970666 -0.006466435906917666 0.0004972967563641892 -1.6583888961836315e-06 -6.683724551821765e-06 5.410141507193636e-06 3.2386007778102526e-06 -6.708701892434028e-06 -3.1653344226844303e-06 1.0167297074925658e-06 -3.9772798566790385e-07 7.335195586461265e-06 -8.88134840974363e-07</row>
        <row>0.0016574429491102406 -0.0001694844868123538 0.002184597254137912 3.645748538890449e-05 2.7224423174262046e-05 5.2517197431780816e-05 -3.3414439481487734e-06 -0.0006500368996855692 0.008330459183553802 -0.003044378253052659 -0.0005279033265273629 0.0042833352496475805 0.0008871117160629222 4.094741923397816e-07 1.1844803700200948e-06 -1.9176153923723692e-06 -7.889606780898703e-07 2.4671145599867714e-06 1.1719377214387083e-06 -7.537335712017835e-07 3.5669431203122256e-07 -3.1754612907133448e-06 3.1860225000318687e-07</row>
        <row>0.0018201864040198901 -0.00017850270588587862 3.645748538890449e-05 0.003026979608440387 8.542275169731716e-06 -2.44460210368578e-07 1.1785355288633366e-05 -8.325391230541151e-05 -0.0019216315536214447 0.007563040598905798 -0.0001790774192610435 0.004928004163132478 0.0004933398403813397 -5.411344539449973e-07 -3.0710585184017988e-06 1.7479443741707928e-06 1.8780654830237016e-06 -2.7581275071538566e-06 -8.240702657462377e-07 4.3124596801996185e-07 -7.658985749245521e-07 3.276605792315942e-06 -1.3421557636702366e-06</row>
        <row>8.051527398542675e-05 4.595573679533214e-05 2.7224423174262046e-05 8.542275169731716e-06 7.600284809046228 4.179178190559929 1.6181715854620338 4.5418185292888705e-06 0.0002168501419400477 1.2478718842646476e-05 0.00014296966933923828 -1.627777208126783e-07 5.74826726087378e-05 -0.3252562830943381 -1.0481286692808942 0.9221144314312085 0.5107098439567024 -1.1917478930964012 -0.5530953339549309 0.1683039321503887 -0.03251490119993825 1.2826328541904928 -0.14720347686559535</row>
        <row>-0.00020787551859213503 3.0099793278675527e-05 5.251719743178082e-05 -2.44460210368578e-07 4.179178190559929 10.846964451531397 -1.1938271063219759 0.00012289819060706147 0.0002658016865766561 2.4994378288149157e-06 0.00010327218015672698 -5.260751583335571e-06 -6.070513123596796e-05 0.1675315490672164 0.5203054175081484 -0.5832428113070531 -0.36500533600497115 0.7627709486381017 0.31843145909492815 -0.24770532927557326 0.0467216597734301 -0.9636769240997588 0.11365208111874338</row>
        <row>0.00012005370282456237 9.700061655367823e-06 -3.3414439481487734e-06 1.1785355288633366e-05 1.6181715854620338 -1.1938271063219759 21.139042770998156 -3.838107056113052e-05 1.4442172814838738e-05 0.0002421113168265338 3.663783814646102e-05 0.00034214306835471587 5.331846935780901e-05 -0.15202296048724984 -0.8500969952746277 0.5318987448021519 0.5336209963435767 -0.9352430135233645 -0.3369471567443362 0.1133832318978074 -0.2832102963154797 1.004213121085638 -0.36319240104033795</row>
        <row>-0.018098068070834257 -0.002619917629333122 -0.0006500368996855692 -8.325391230541151e-05 4.5418185292888705e-06 0.00012289819060706147 -3.838107056113052e-05 0.09317516757309792 -0.06960175713831157 -0.07288535148211556 -0.011004767155690749 0.05842075775761656 -0.011408369635257496 7.0036055813666365e-06 3.0029030329668447e-05 -1.9210447045157193e-05 -1.4187995972645184e-05 2.1586224141090318e-05 1.02907693569544e-05 -4.773777629918504e-06 2.7821250296165316e-06 -2.6102189165926625e-05 3.66168929137157e-06</row>
        <row>0.023029723154229444 0.005255625868199165 0.008330459183553802 -0.0019216315536214447 0.0002168501419400477 0.0002658016865766561 1.4442172814838738e-05 -0.06960175713831157 0.7908738033047017 0.22878007028707956 -0.059588043042396024 -0.17270258550978776 -0.05686842232364616 -2.6956038766321646e-06 -2.523868227470932e-05 1.157480478867895e-05 2.6591495989366616e-05 -9.430667674396575e-06 -6.709195188572046e-06 1.6696332573971369e-07 -4.561788438678032e-06 1.3794310293721954e-05 -1.2472198518467126e-06</row>
        <row>0.015977365687994065 0.006429922116548295 -0.003044378253052659 0.007563040598905798 1.2478718842646476e-05 2.4994378288149157e-06 0.0002421113168265338 -0.07288535148211556 0.22878007028707956 1.1575492818551425 0.009475319925956825 -0.3928736427026849 -0.16849050354494957 -1.448792089881877e-06 -5.435888496348479e-06 5.508977952849629e-06 3.510066881196776e-06 2.526239151663079e-05 -1.3395640434962415e-05 1.4145154143191042e-06 -1.5088511879779583e-05 1.2765287560681204e-05 -1.2371053481898661e-06</row>
        <row>-0.019546844147995433 0.00077244717970666 -0.0005279033265273629 -0.0001790774192610435 0.00014296966933923828 0.00010327218015672698 3.663783814646102e-05 -0.011004767155690749 -0.059588043042396024 0.009475319925956825 0.19440533372626587 -0.028980299802672926 -0.03518203253898357 -4.540218212374906e-06 -2.0507442770861098e-05 1.221502206109831e-05 8.511159317991024e-06 -1.719298720729845e-05 -3.6971808761430406e-06 1.045648032108616e-05 -2.375430540803956e-06 1.967288530926435e-05 -3.232375658836907e-06</row>
        <row>-0.0034327948023192404 -0.006466435906917666 0.0042833352496475805 0.004928004163132478 -1.627777208126783e-07 -5.260751583335571e-06 0.00034214306835471587 0.05842075775761656 -0.17270258550978776 -0.3928736427026849 -0.028980299802672926 1.1721495447427372 -0.0005210488331478233 2.311532531210619e-07 -8.698552798519222e-07 -4.315915919384917e-06 -2.456492509293548e-07 -1.8920415216688833e-05 1.4396513897306075e-05 -1.8378444023262137e-06 2.943954864730068e-05 -1.0958633375181385e-05 -1.2484276946636603e-06</row>
        <row>-0.021931135576764883 0.0004972967563641892 0.0008871117160629222 0.0004933398403813397 5.74826726087378e-05 -6.070513123596796e-05 5.331846935780901e-05 -0.011408369635257496 -0.05686842232364616 -0.16849050354494957 -0.03518203253898357 -0.0005210488331478233 0.3064672852189241 -6.795623343565657e-06 -3.039105717949339e-05 2.85173387629967e-05 1.8743227786604168e-05 -3.495863815831585e-05 -1.7329020958411408e-05 2.963202991991259e-06 -3.907062696535214e-06 3.891135415299233e-05 -5.3576576174053e-06</row>
        <row>-1.5301229382750368e-05 -1.6583888961836315e-06 4.094741923397816e-07 -5.411344539449973e-07 -0.3252562830943381 0.1675315490672164 -0.15202296048724984 7.0036055813666365e-06 -2.6956038766321646e-06 -1.448792089881877e-06 -4.540218212374906e-06 2.311532531210619e-07 -6.795623343565657e-06 0.03752132647409109 0.09896280745208771 -0.09996821585400072 -0.05427573003947761 0.11898501930935208 0.05906200034532485 -0.01596437896443936 0.009359015257896288 -0.12760174694923587 0.013822154336308264</row>
        <row>-6.972225571806941e-05 -6.683724551821765e-06 1.1844803700200948e-06 -3.0710585184017988e-06 -1.0481286692808942 0.5203054175081484 -0.8500969952746277 3.0029030329668447e-05 -2.523868227470932e-05 -5.435888496348479e-06 -2.0507442770861098e-05 -8.698552798519222e-07 -3.039105717949339e-05 0.09896280745208771 0.7717817784117734 -0.30947228843205776 -0.37497630553968786 0.35853613905619264 0.09514009142281647 -0.07360270704520515 0.11155376377315636 -0.608322937593986 0.08027975762083192</row>
        <row>5.630762700840965e-05 5.410141507193636e-06 -1.9176153923723692e-06 1.7479443741707928e-06 0.9221144314312085 -0.5832428113070531 0.5318987448021519 -1.9210447045157193e-05 1.157480478867895e-05 5.508977952849629e-06 1.221502206109831e-05 -4.315915919384917e-06 2.85173387629967e-05 -0.09996821585400072 -0.30947228843205776 5.412872244740833 0.650167503564163 -3.50545683582073 -4.3843906465445945 0.029051769330774503 -2.223029079621684 3.332764226583977 -0.1273084063922628</row>
        <row>3.9114721348402355e-05 3.2386007778102526e-06 -7.889606780898703e-07 1.8780654830237016e-06 0.5107098439567024 -0.36500533600497115 0.5336209963435767 -1.4187995972645184e-05 2.6591495989366616e-05 3.510066881196776e-06 8.511159317991024e-06 -2.456492509293548e-07 1.8743227786604168e-05 -0.05427573003947761 -0.37497630553968786 0.650167503564163 0.43045998315263695 -0.4851448916759198 -0.5073955707646394 0.03428453353582707 -0.26623096413448255 0.5785585471370425 -0.05098453111542776</row>
        <row>-7.351974225080708e-05 -6.708701892434028e-06 2.4671145599867714e-06 -2.7581275071538566e-06 -1.1917478930964012 0.7627709486381017 -0.9352430135233645 2.1586224141090318e-05 -9.430667674396575e-06 2.526239151663079e-05 -1.719298720729845e-05 -1.8920415216688833e-05 -3.495863815831585e-05 0.11898501930935208 0.35853613905619264 -3.50545683582073 -0.4851448916759198 3.071828051907325 2.8551636386601085 -0.04606472648913132 1.1638871333356555 -2.3554703541346425 0.12823794245213008</row>
        <row>-2.8624489782517013e-05 -3.1653344226844303e-06 1.1719377214387083e-06 -8.240702657462377e-07 -0.5530953339549309 0.31843145909492815 -0.3369471567443362 1.02907693569544e-05 -6.709195188572046e-06 -1.3395640434962415e-05 -3.6971808761430406e-06 1.4396513897306075e-05 -1.7329020958411408e-05 0.05906200034532485 0.09514009142281647 -4.3843906465445945 -0.5073955707646394 2.8551636386601085 3.8905495602750757 -0.004185103906326978 1.849478907850944 -2.673311979713483 0.07128765877108524</row>
        <row>8.469833417716117e-06 1.0167297074925658e-06 -7.537335712017835e-07 4.3124596801996185e-07 0.1683039321503887 -0.24770532927557326 0.1133832318978074 -4.773777629918504e-06 1.6696332573971369e-07 1.4145154143191042e-06 1.045648032108616e-05 -1.8378444023262137e-06 2.963202991991259e-06 -0.01596437896443936 -0.07360270704520515 0.029051769330774503 0.03428453353582707 -0.04606472648913132 -0.004185103906326978 0.051053343245949685 -0.004460825006570619 0.06671596770398551 -0.010786585016552944</row>
        <row>-4.3429545718826755e-06 -3.9772798566790385e-07 3.5669431203122256e-07 -7.658985749245521e-07 -0.03251490119993825 0.0467216597734301 -0.2832102963154797 2.7821250296165316e-06 -4.561788438678032e-06 -1.5088511879779583e-05 -2.375430540803956e-06 2.943954864730068e-05 -3.907062696535214e-06 0.009359015257896288 0.11155376377315636 -2.223029079621684 -0.26623096413448255 1.1638871333356555 1.849478907850944 -0.004460825006570619 1.4113103334128922 -1.4240279628105883 0.029655577224014355</row>
        <row>7.750791657952424e-05 7.335195586461265e-06 -3.1754612907133448e-06 3.276605792315942e-06 1.2826328541904928 -0.9636769240997588 1.004213121085638 -2.6102189165926625e-05 1.3794310293721954e-05 1.2765287560681204e-05 1.967288530926435e-05 -1.0958633375181385e-05 3.891135415299233e-05 -0.12760174694923587 -0.608322937593986 3.332764226583977 0.5785585471370425 -2.3554703541346425 -2.673311979713483 0.06671596770398551 -1.4240279628105883 2.665231963586783 -0.13496831288989772</row>
        <row>-1.140233848545098e-05 -8.88134840974363e-07 3.1860225000318687e-07 -1.3421557636702366e-06 -0.14720347686559535 0.11365208111874338 -0.36319240104033795 3.66168929137157e-06 -1.2472198518467126e-06 -1.2371053481898661e-06 -3.232375658836907e-06 -1.2484276946636603e-06 -5.3576576174053e-06 0.013822154336308264 0.08027975762083192 -0.1273084063922628 -0.05098453111542776 0.12823794245213008 0.07128765877108524 -0.010786585016552944 0.029655577224014355 -0.13496831288989772 0.0772863598300735</row>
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
        <physical-parameter name="mu" value="5.310509749389286e-07" sigma="4.833135346091475e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000546427015878e-06" sigma="1.4808882923309727e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="0.00011008664803848305" sigma="4.3554900653225695e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="6.756488561239573e-05" sigma="9.195693041833128e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="1.0644403796224783e-08" sigma="8.273876046644916e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-7.3283097960907815e-09" sigma="9.392626362584123e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-4.999548813688589e-09" sigma="1.0077986164015679e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="3.1416753969064146" sigma="1.1261451507236427e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554265263162465" sigma="4.35557826789249e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="4.71238898038469" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="3.9562258180812724" noise-sigma="3.5538395734504102" condition-number="13.98211748111905" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.54889515204873e-109" adequacy-chi2="12.867487093973196" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
        <row>0.07445722668661747 0.004193325815563293 0.0015161649971515004 0.0007410863400886995 0.000201159699567902 1.3775736242714175e-05 0.00023143382564534936 -0.018651155012768438 0.009216193716292157 0.0045164030744439376 -0.018762797836321888 -0.005152235132617361 -0.021257654557068326 1.3355074112967028e-06 -1.9552353418248387e-06 2.4353386488989886e-05 -1.2675840908600812e-05 -1.678490652878842e-05 7.141697920671847e-07 -1.3298851064172028e-06 1.913594447567535e-05 1.6557851695312164e-05 -1.349016008041019e-05</row>
        <row>0.004193325815563293 0.0027861243677577544 -7.694755804720067e-05 -9.975410962504222e-05 6.558696999993152e-05 7.057887382596538e-07 -5.125873617381312e-05 0.0015523226805164003 0.001246108152437051 0.004183407107462893 0.0023781996440148364 -0.0056386555595714545 -0.0007540348725674855 -9.487068406589372e-07 -3.0559467454543224e-07 2.2102915867632123e-06 -1.2263260232686321e-06 -1.2041348113616329e-06 -8.614666250135013e-07 -5.741184984456648e-08 1.1085906465262732e-06 1.3408546348684147e-06 -4.831943508193602e-07</row>
        <row>0.0015161649971515004 -7.694755804720067e-05 0.0027686511526434704 4.84586359142449e-05 5.6885022602731994e-06 5.889190320793811e-06 1.857198447180821e-06 -0.0002729818598096916 0.009627310390480575 -0.0029997853198397277 0.0002496008701091864 0.005592140305368336 0.00015513034849906735 2.335416151114517e-08 -9.676231657144402e-07 -3.3924889996135037e-07 -3.5515313187092603e-07 5.414631204883579e-07 8.464610773663596e-07 -7.41578731489869e-07 6.662978082009422e-07 -6.370155651167273e-07 -5.528888592608457e-08</row>
        <row>0.0007410863400886995 -9.975410962504222e-05 4.84586359142449e-05 0.0023851341134247354 -4.249553401941095e-05 -8.83279989854263e-07 4.800035274161412e-05 -0.0005592060581512568 0.00030471495387242623 0.009805610949144903 0.0001716569250095191 0.004210922614260874 0.00017353843905663755 3.0426506373291526e-07 2.1307153747301086e-07 -3.0477210334434196e-06 6.436009917127479e-07 1.0653852989509919e-06 1.5999544296898324e-06 1.2147703699990582e-07 -1.603495158446386e-06 -8.29158872271638e-07 -3.274585925800882e-07</row>
        <row>0.000201159699567902 6.558696999993152e-05 5.6885022602731994e-06 -4.249553401941095e-05 23.14616410598735 0.6159614084662546 0.6717427136686146 -0.0005272287651020543 1.9102243963699517e-05 0.0005268873777463231 0.0002207930983586351 -2.526145402349524e-05 4.780344536697993e-05 -0.16249395923304713 -0.05813815965731932 1.918858446066489 -1.1153727291636257 -1.1777222659809103 -0.37555322086692283 -0.056303210814754166 1.5018547089861245 1.1223157030091562 -0.622591088778377</row>
        <row>1.3775736242714175e-05 7.057887382596538e-07 5.889190320793811e-06 -8.83279989854263e-07 0.6159614084662546 19.424787590228515 0.317756087725469 -2.1949584394183133e-05 -0.0003822750884402781 8.342993358857416e-06 1.0685960987091942e-05 0.0005703679309729261 1.2083245127244308e-05 0.018361746015571296 -0.1737146073350678 0.09472890340385173 -0.026493557507902585 -0.07613303229896938 0.0012579237867593495 -0.1968663985574999 0.06811121555324591 -0.13404454215656014 -0.02948954960726993</row>
        <row>0.00023143382564534936 -5.125873617381312e-05 1.857198447180821e-06 4.800035274161412e-05 0.6717427136686146 0.317756087725469 12.860810201544455 -6.79764136591988e-05 3.030193992355152e-06 -0.00021608982206328535 9.878098828272759e-05 5.122096118190689e-06 0.0003753353640514908 0.029115272656681724 -0.029949362330367515 0.5417482086321216 -0.354662419104944 -0.4473530958573759 -0.052749253343903305 -0.029224858413626403 0.4018921739493238 0.41847975466265835 -0.44024280838177376</row>
        <row>-0.018651155012768438 0.0015523226805164003 -0.0002729818598096916 -0.0005592060581512568 -0.0005272287651020543 -2.1949584394183133e-05 -6.79764136591988e-05 0.2575604868849022 -0.05167799876261832 -0.14453349826296333 -0.07837007367961031 0.11936889318537092 -0.013892380972245908 -1.5149358049363884e-05 5.80740813209875e-06 -3.139656559486859e-05 2.409279064304655e-05 2.31190579128199e-05 -1.5605036714744935e-06 2.069793602403346e-06 -3.884339832959082e-05 -2.6144739597161288e-05 1.661541011939422e-05</row>
        <row>0.009216193716292157 0.001246108152437051 0.009627310390480575 0.00030471495387242623 1.9102243963699517e-05 -0.0003822750884402781 3.030193992355152e-06 -0.05167799876261832 0.7081030610653269 0.2690539783963079 -0.011269684135617929 -0.10723213924518077 -0.04151529760497427 2.920148546679637e-06 -5.52131938631021e-05 -1.8272493801434788e-05 6.44413360940058e-07 5.9792218774603074e-05 1.9021245710704654e-05 -3.024168594678334e-06 -1.4395829444974045e-06 -1.2064706953011493e-05 -2.8997017272571964e-06</row>
        <row>0.0045164030744439376 0.004183407107462893 -0.0029997853198397277 0.009805610949144903 0.0005268873777463231 8.342993358857416e-06 -0.00021608982206328535 -0.14453349826296333 0.2690539783963079 1.486001172827774 0.04655764712526378 -0.41583042270139603 -0.09239613959449158 9.704374125168515e-06 -1.91938499321721e-05 -4.472112689680886e-05 -1.4440441013176184e-05 1.312133185193282e-06 6.816508128924763e-05 -6.793190514210779e-07 7.642116255667742e-06 2.1544281876567557e-05 -2.194349208946645e-05</row>
        <row>-0.018762797836321888 0.0023781996440148364 0.0002496008701091864 0.0001716569250095191 0.0002207930983586351 1.0685960987091942e-05 9.878098828272759e-05 -0.07837007367961031 -0.011269684135617929 0.04655764712526378 0.2739689346763268 -0.06931096387143508 -0.0326287305860511 2.4267643652545144e-06 -4.0814036626138707e-07 1.7793200726405245e-05 -2.858207046845555e-05 -8.95803236163372e-06 2.693136358266227e-06 -1.0316632014313765e-06 3.213775250105054e-05 8.399588157759157e-06 -9.95353581151293e-06</row>
        <row>-0.005152235132617361 -0.0056386555595714545 0.005592140305368336 0.004210922614260874 -2.526145402349524e-05 0.0005703679309729261 5.122096118190689e-06 0.11936889318537092 -0.10723213924518077 -0.41583042270139603 -0.06931096387143508 1.2459646216817613 0.0008098217384884414 -4.458073250143133e-06 1.1143215618680432e-05 6.209460822197534e-07 3.276519594250243e-06 -7.171245402432715e-05 6.902828128578105e-06 3.603862298741536e-07 1.6440486352390036e-07 4.928788801561815e-05 -1.3984976972723658e-06</row>
        <row>-0.021257654557068326 -0.0007540348725674855 0.00015513034849906735 0.00017353843905663755 4.780344536697993e-05 1.2083245127244308e-05 0.0003753353640514908 -0.013892380972245908 -0.04151529760497427 -0.09239613959449158 -0.0326287305860511 0.0008098217384884414 0.21980518670261617 8.821845689837781e-07 1.7725652282410008e-06 3.610630494348995e-05 -1.1664097638273047e-05 -1.859458031145175e-05 -2.677598899909219e-05 -1.172613870869565e-06 1.9924187588135253e-05 1.3910880745538598e-05 7.518902628271393e-06</row>
        <row>1.3355074112967028e-06 -9.487068406589372e-07 2.335416151114517e-08 3.0426506373291526e-07 -0.16249395923304713 0.018361746015571296 0.029115272656681724 -1.5149358049363884e-05 2.920148546679637e-06 9.704374125168515e-06 2.4267643652545144e-06 -4.458073250143133e-06 8.821845689837781e-07 0.05217669272789738 -0.0017640573786245999 -0.06749811248210623 -0.016145757075950253 0.032863005121993465 0.05315169217623119 -0.0019121382197355566 0.03282788777462938 -0.03485934430499463 -0.0031215405989956867</row>
        <row>-1.9552353418248387e-06 -3.0559467454543224e-07 -9.676231657144402e-07 2.1307153747301086e-07 -0.05813815965731932 -0.1737146073350678 -0.029949362330367515 5.80740813209875e-06 -5.52131938631021e-05 -1.91938499321721e-05 -4.0814036626138707e-07 1.1143215618680432e-05 1.7725652282410008e-06 -0.0017640573786245999 0.24241859846251113 0.2165422599068121 0.0024819227534764662 -0.21843597164427964 -0.2256789477052726 -0.020975185310512706 -0.006462379001650987 0.05311914725492826 0.0027850902246000617</row>
        <row>2.4353386488989886e-05 2.2102915867632123e-06 -3.3924889996135037e-07 -3.0477210334434196e-06 1.918858446066489 0.09472890340385173 0.5417482086321216 -3.139656559486859e-05 -1.8272493801434788e-05 -4.472112689680886e-05 1.7793200726405245e-05 6.209460822197534e-07 3.610630494348995e-05 -0.06749811248210623 0.2165422599068121 7.154668929388516 0.33037396789299756 -4.531737650443435 -5.569372070745483 -0.0490166903780548 -2.937765009348097 3.862559530824895 -0.10139588906826529</row>
        <row>-1.2675840908600812e-05 -1.2263260232686321e-06 -3.5515313187092603e-07 6.436009917127479e-07 -1.1153727291636257 -0.026493557507902585 -0.354662419104944 2.409279064304655e-05 6.44413360940058e-07 -1.4440441013176184e-05 -2.858207046845555e-05 3.276519594250243e-06 -1.1664097638273047e-05 -0.016145757075950253 0.0024819227534764662 0.33037396789299756 0.2873266545557405 -0.1534746623736036 -0.3750262351120375 0.002326253841955944 -0.3018307139422876 0.15572373725755836 0.03316291674268379</row>
        <row>-1.678490652878842e-05 -1.2041348113616329e-06 5.414631204883579e-07 1.0653852989509919e-06 -1.1777222659809103 -0.07613303229896938 -0.4473530958573759 2.31190579128199e-05 5.9792218774603074e-05 1.312133185193282e-06 -8.95803236163372e-06 -7.171245402432715e-05 -1.859458031145175e-05 0.032863005121993465 -0.21843597164427964 -4.531737650443435 -0.1534746623736036 3.6066580833233735 3.7267124388791304 0.047082568075685366 1.6962777883265407 -2.464842321041258 0.06837736379414612</row>
        <row>7.141697920671847e-07 -8.614666250135013e-07 8.464610773663596e-07 1.5999544296898324e-06 -0.37555322086692283 0.0012579237867593495 -0.052749253343903305 -1.5605036714744935e-06 1.9021245710704654e-05 6.816508128924763e-05 2.693136358266227e-06 6.902828128578105e-06 -2.677598899909219e-05 0.05315169217623119 -0.2256789477052726 -5.569372070745483 -0.3750262351120375 3.7267124388791304 4.880065297603007 0.03969906935260104 2.4409082024627313 -3.066969179959404 0.030648426900379753</row>
        <row>-1.3298851064172028e-06 -5.741184984456648e-08 -7.41578731489869e-07 1.2147703699990582e-07 -0.056303210814754166 -0.1968663985574999 -0.029224858413626403 2.069793602403346e-06 -3.024168594678334e-06 -6.793190514210779e-07 -1.0316632014313765e-06 3.603862298741536e-07 -1.172613870869565e-06 -0.0019121382197355566 -0.020975185310512706 -0.0490166903780548 0.002326253841955944 0.047082568075685366 0.03969906935260104 0.06116172071912403 -0.006505520493819401 -0.024692934693634764 0.002716503735417507</row>
        <row>1.913594447567535e-05 1.1085906465262732e-06 6.662978082009422e-07 -1.603495158446386e-06 1.5018547089861245 0.06811121555324591 0.4018921739493238 -3.884339832959082e-05 -1.4395829444974048e-06 7.642116255667742e-06 3.213775250105054e-05 1.6440486352390033e-07 1.9924187588135253e-05 0.03282788777462938 -0.006462379001650987 -2.937765009348097 -0.3018307139422876 1.6962777883265407 2.4409082024627313 -0.006505520493819401 1.9457667834659018 -1.7028325918302236 -0.036037666101677086</row>
        <row>1.6557851695312164e-05 1.3408546348684147e-06 -6.370155651167273e-07 -8.29158872271638e-07 1.1223157030091562 -0.13404454215656014 0.41847975466265835 -2.6144739597161288e-05 -1.2064706953011493e-05 2.1544281876567557e-05 8.399588157759157e-06 4.928788801561815e-05 1.3910880745538598e-05 -0.03485934430499463 0.05311914725492826 3.862559530824895 0.15572373725755836 -2.464842321041258 -3.066969179959404 -0.024692934693634764 -1.7028325918302236 2.4813807606764984 -0.06569438461299898</row>
        <row>-1.349016008041019e-05 -4.831943508193602e-07 -5.528888592608457e-08 -3.274585925800882e-07 -0.622591088778377 -0.02948954960726993 -0.44024280838177376 1.661541011939422e-05 -2.8997017272571964e-06 -2.194349208946645e-05 -9.95353581151293e-06 -1.3984976972723658e-06 7.518902628271393e-06 -0.0031215405989956867 0.0027850902246000617 -0.10139588906826529 0.03316291674268379 0.06837736379414612 0.030648426900379753 0.002716503735417507 -0.036037666101677086 -0.06569438461299898 0.06968762212047476</row>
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
        <physical-parameter name="mu" value="-2.9104877213794524e-07" sigma="5.45703855618455e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9998784201795436e-06" sigma="1.5825531588226927e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="delta_1" value="-8.884283290503886e-05" sigma="9.021693955817354e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="delta_2" value="-6.507087817940566e-05" sigma="8.814173499950359e-06" unit="rad" nominal="0.0"/>
        <physical-parameter name="tau" value="-9.810971567549126e-10" sigma="1.0222580942421587e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.7822176103343392e-08" sigma="1.0253510795327196e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="3.7070615274267638e-09" sigma="1.038855757209308e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="alpha_x" value="4.712309280143391" sigma="1.079581090573661e-05" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552275967190085" sigma="9.021679938919405e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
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
        <coefficients>-0.180583333333333 -0.008984720700270633 0.021322292805299355 -0.0033045421772977404 288720.16999516287 -408289.6261341599 42.53813741488632</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="3.6112350980007245e-07" sigma-noise="8.040670785762696e-08" sigma-stand="1.586257657438389e-10" sigma-total="8.040686432535053e-08" unit="rad/s" sigma-model="0.0">
            <stand-contributions>1.050165904693607e-29 1.5302694084004598e-28 3.611235098000725e-12 5.188702612687973e-27 7.033584316001256e-11 9.831201102568579e-11 1.0264784354165677e-10 3.611235098000724e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9997610141213092e-06" sigma-noise="2.2084241786595047e-13" sigma-stand="2.1234471984193516e-11" sigma-total="2.1235620354042596e-11" unit="rad/s per reading unit" sigma-model="0.0">
            <stand-contributions>5.018476769164562e-38 6.138467852388321e-34 1.9997610141213097e-11 1.708290107424828e-33 0.0 6.85560667873441e-12 1.4284407708406611e-15 1.9997610141213097e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.518872505607375e-08" sigma-noise="1.4188601667582768e-08" sigma-stand="7.351890706401021e-11" sigma-total="1.4188792137142203e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>9.207606944119874e-14 8.421833149199672e-12 6.186486308533692e-11 2.0267882561053646e-11 1.0134126300952625e-11 2.8302486278366893e-11 1.2411355201927902e-11 6.186486308533691e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.1704810933138742e-08" sigma-noise="1.4188601667589043e-08" sigma-stand="4.468017004466068e-11" sigma-total="1.4188672016757093e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>2.3849599273678296e-14 3.294991660521366e-28 1.1704810933138782e-13 3.297483525191367e-27 1.3406219877094375e-11 2.694761347000063e-11 3.3021244465228006e-11 1.170481093313878e-14</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.3655536810858423e-09" sigma-noise="1.418860166761385e-08" sigma-stand="4.470410094732247e-11" sigma-total="1.4188672092160565e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>4.820027224407566e-15 1.403206535357064e-28 2.365553681085105e-14 2.2804904015662176e-27 1.3405528679264565e-11 2.695424996479112e-11 3.3048695326146266e-11 2.3655536810851047e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00010418618191154749" sigma-noise="1.3525643942960135e-07" sigma-stand="8.90675851298278e-06" sigma-total="8.90778544381253e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>1.1247481862038528e-30 6.161352820395311e-32 6.122454276702001e-22 9.40578561608202e-33 0.0 5.142507134432362e-06 7.272205138807861e-06 6.122454276702001e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552908115872578" sigma-noise="1.1043440506464126e-07" sigma-stand="2.42424545015104e-06" sigma-total="2.426759518452539e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>1.0035943181221828e-30 8.681027415521491e-29 9.346461638061702e-22 3.5328333514238427e-28 0.0 2.4242453975275976e-06 5.051180836739164e-10 9.346461638061701e-23</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.18933333333333321 0.003553832169508877 0.0016499423157736346 0.004190894668810077 288679.8982241376 -46.53213071177744 408358.8895696188</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.785962024669021e-07" sigma-noise="8.013066150881845e-08" sigma-stand="1.789219349930055e-10" sigma-total="8.013086126393289e-08" unit="rad/s" sigma-model="0.0">
            <stand-contributions>7.914424317568937e-30 4.657310718376992e-27 3.7859620246690204e-12 4.246930343359512e-27 7.033584316001257e-11 1.2906611986265212e-10 1.0194796637831556e-10 3.78596202466902e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9996278299308222e-06" sigma-noise="2.1973404108893104e-13" sigma-stand="2.2311800727928927e-11" sigma-total="2.2312882708686994e-11" unit="rad/s per reading unit" sigma-model="0.0">
            <stand-contributions>5.942466072022247e-37 3.98839473469602e-34 1.999627829930822e-11 1.544768809403007e-33 0.0 9.693646991702591e-12 1.5625128445441576e-15 1.9996278299308216e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-1.0944854423212579e-08" sigma-noise="1.4139890411803695e-08" sigma-stand="7.737810172593242e-11" sigma-total="1.4140102129349871e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>2.2301119906459516e-14 8.421833149199672e-12 6.130352729054406e-11 2.026788256105365e-11 1.0133081867820149e-11 3.8120872881319e-11 1.2412566698650315e-11 6.1303527290544056e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.6508964063213563e-09" sigma-noise="1.413989041181158e-08" sigma-stand="5.126349401669918e-11" sigma-total="1.413998333817476e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>3.363849100855292e-15 7.779636459033067e-28 1.650896406320775e-14 2.4814403181354705e-27 1.3405891046398071e-11 3.710360273105652e-11 3.273454263986833e-11 1.6508964063209864e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-3.0163272131675718e-09" sigma-noise="1.4139890411799362e-08" sigma-stand="5.1247815465331445e-11" sigma-total="1.4139983281329773e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>6.146036507831625e-15 4.4649222975928945e-28 3.016327213167752e-14 5.924072757056141e-29 1.3406646991675576e-11 3.709200226849762e-11 3.272281799338267e-11 3.01632721316754e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5706823776886107" sigma-noise="1.3457270463676245e-07" sigma-stand="8.905840908252377e-06" sigma-total="8.906857588169623e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>1.3925522556983646e-32 1.1147238322399203e-33 3.387148539537202e-27 2.7231229622948925e-32 0.0 5.1409177126046046e-06 7.272205123298556e-06 3.387148539537202e-28</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554365287412014" sigma-noise="1.0988746895792747e-07" sigma-stand="5.420749507970525e-06" sigma-total="5.421863193035828e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>4.2287388827352335e-32 5.175781189373824e-29 1.121582730051702e-21 1.3466713834353171e-28 0.0 5.420749479825051e-06 5.523939967941162e-10 1.399138486207991e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.25758333333333416 0.003181214326702678 -0.01378837458410983 -0.004963245776785933 288590.192927788 408172.66077915754 -32.628354883269466</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.152808433671577e-07" sigma-noise="7.973222408197594e-08" sigma-stand="1.5822798252900823e-10" sigma-total="7.973238108292565e-08" unit="rad/s" sigma-model="0.0">
            <stand-contributions>2.1005797325628688e-29 4.143416095856409e-27 5.152808433671576e-12 6.474090071323733e-27 7.033584316001257e-11 9.78133685225292e-11 1.0244360210059232e-10 5.152808433671575e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000443261211864e-06" sigma-noise="2.1819075499600213e-13" sigma-stand="2.124159553650311e-11" sigma-total="2.1242716119695112e-11" unit="rad/s per reading unit" sigma-model="0.0">
            <stand-contributions>3.881916183834198e-37 4.2286380725829073e-35 2.0004432612118644e-11 2.5792033893249793e-33 0.0 6.857571170611822e-12 1.0964755342314107e-15 2.0004432612118643e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.8847584998734435e-08" sigma-noise="1.4069581975064935e-08" sigma-stand="7.32401382204511e-11" sigma-total="1.4069772601961933e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>3.840364035473295e-14 8.421833149199675e-12 6.160145168476355e-11 2.0267882561053652e-11 1.0133573025080476e-11 2.8159630289331444e-11 1.2412160011703696e-11 6.160145168476354e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.911606707640702e-09" sigma-noise="1.4069581975122004e-08" sigma-stand="4.4583832874569025e-11" sigma-total="1.4069652613793696e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.6120606361437175e-14 4.789638642336409e-29 7.91160670764126e-14 1.8627631373603066e-27 1.3406348555428637e-11 2.6850885443583704e-11 3.296985503871474e-11 7.911606707641259e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.1956015146260964e-08" sigma-noise="1.4069581975085517e-08" sigma-stand="4.454240195204862e-11" sigma-total="1.4069652482532145e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>4.4737344829944723e-14 7.548755849805574e-28 2.195601514626106e-13 2.0216425645786727e-28 1.3405818236980654e-11 2.6841708770798284e-11 3.29208382208263e-11 2.195601514626106e-14</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1416725912190095" sigma-noise="1.3357954359777976e-07" sigma-stand="8.906272364658338e-06" sigma-total="8.907274045854018e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>6.185418374017992e-31 2.1488989434297097e-32 6.12176462768368e-22 1.8593305846158147e-31 0.0 5.141665039696175e-06 7.272205171269781e-06 6.121764627683679e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9553680105417663" sigma-noise="1.0907120398097306e-07" sigma-stand="2.423716112408376e-06" sigma-total="2.4261690627583706e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>1.968772181779648e-30 6.93408749758393e-29 1.5377544712218453e-21 1.6778133619138297e-28 0.0 2.4237160814264095e-06 3.8753449196542477e-10 1.537754471221845e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>0.15749999999999886 0.0011935257904892034 0.0005318503672622466 0.006783520191587221 288755.9161953813 32.68724221221346 -408322.06827775977</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.149326798482968e-07" sigma-noise="7.850379129466857e-08" sigma-stand="1.7930520001788912e-10" sigma-total="7.850399606384145e-08" unit="rad/s" sigma-model="0.0">
            <stand-contributions>8.30179248372821e-30 4.635473977131136e-28 3.1493267984829686e-12 1.0510731897393812e-26 7.033584316001256e-11 1.2938295432848772e-10 1.0224117374023694e-10 3.149326798482968e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.999572570465391e-06" sigma-noise="2.132105464790753e-13" sigma-stand="2.2311680483447365e-11" sigma-total="2.2312699180793344e-11" unit="rad/s per reading unit" sigma-model="0.0">
            <stand-contributions>5.429293293685171e-37 6.526374876139442e-34 1.9995725704653912e-11 2.2436776632736875e-33 0.0 9.694521539034083e-12 1.0974222706363023e-15 1.999572570465391e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="9.69667793232932e-09" sigma-noise="1.385281220572473e-08" sigma-stand="7.760569005441716e-11" sigma-total="1.3853029583820461e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.9757848656677026e-14 8.421833149199675e-12 6.150994261409949e-11 2.0267882561053655e-11 1.0134276036417547e-11 3.82476406717013e-11 1.2411086286883233e-11 6.150994261409949e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.668450263957983e-09" sigma-noise="1.385281220574027e-08" sigma-stand="5.142019582323192e-11" sigma-total="1.3852907638616706e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.5625153357046758e-14 7.161337152321608e-28 7.668450263957297e-14 7.4430544306627185e-28 1.3405552137606201e-11 3.72145663535734e-11 3.285418661354181e-11 7.668450263957296e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.162936138516421e-09" sigma-noise="1.3852812205744064e-08" sigma-stand="5.1427660567173574e-11" sigma-total="1.3852907666330674e-08" unit="rad/s/(m/s^2)" sigma-model="0.0">
            <stand-contributions>1.2557533657954785e-14 4.0517066344220185e-28 6.162936138514972e-14 9.022213173404635e-29 1.3406083229297806e-11 3.721802643813468e-11 3.28617668128214e-11 6.162936138515183e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="4.712308927787287" sigma-noise="1.3059648502639413e-07" sigma-stand="8.906890220136662e-06" sigma-total="8.907847598352105e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>4.8690688814480294e-33 4.32192969574819e-32 1.0790379204505395e-26 1.058708670320318e-31 0.0 5.142735200509281e-06 7.27220517112993e-06 1.0790379204505394e-27</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552699051007358" sigma-noise="1.0662806123083171e-07" sigma-stand="5.420238519477051e-06" sigma-total="5.421287222741904e-06" unit="rad" sigma-model="0.0">
            <stand-contributions>1.069347978319192e-31 2.342114686167509e-29 1.14156765004841e-21 3.432798709445865e-28 0.0 5.420238505581337e-06 3.8811876061115486e-10 8.640118938921208e-23</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.007205733339537026"/>
      <normalised-error channel="G1" parameter="beta" value="0.9516383062357462"/>
      <normalised-error channel="G1" parameter="tau" value="0.0012715413467271866"/>
      <normalised-error channel="G1" parameter="rho" value="0.0012715305820310253"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.0012715305887883751"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.7982791903711357"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.21747623310363492"/>
      <normalised-error channel="G2" parameter="mu" value="0.0071809990773797055"/>
      <normalised-error channel="G2" parameter="beta" value="0.999980590163889"/>
      <normalised-error channel="G2" parameter="tau" value="0.0012671779479627244"/>
      <normalised-error channel="G2" parameter="rho" value="0.0012671673023849105"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.001267167297290696"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.7981960397546246"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.48588513804473155"/>
      <normalised-error channel="G3" parameter="mu" value="0.00714528891818471"/>
      <normalised-error channel="G3" parameter="beta" value="0.9516316281878902"/>
      <normalised-error channel="G3" parameter="tau" value="0.001260875304220735"/>
      <normalised-error channel="G3" parameter="rho" value="0.0012608645513733077"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.001260864539610186"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.7982333609839267"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.21742331888646346"/>
      <normalised-error channel="G4" parameter="mu" value="0.0070352060917983055"/>
      <normalised-error channel="G4" parameter="beta" value="1.0"/>
      <normalised-error channel="G4" parameter="tau" value="0.0012414516840480293"/>
      <normalised-error channel="G4" parameter="rho" value="0.0012414407558191069"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.001241440758302719"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.798284760406005"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.0003900900835943981" sigma-channel="0.5161227496314442" sigma-noise="0.15527535281058666" total="0.5389742851452636">
        <stand>8.832221788616837e-08 2.3866788954823823e-05 0.0 5.741958361519738e-05 0.00024362773300550872 0.0001720310691169089 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.2409973914255752 0.0001304712297176486 0.2359945807227869 0.2850809941167936 0.267092234124581 0.00018365494529076065 0.00014964794209936506</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.0001994836611376594" sigma-channel="0.5662448921843748" sigma-noise="0.15443319089880647" total="0.5869266804037899">
        <stand>3.9227605571146986e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.00018376297559821348 2.840519002927512e-08 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00025680114650510175 0.26523410079437826 0.29763975203275866 0.29710998273994305 2.1622388279407947e-08 3.940862217206928e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.0003902985504109734" sigma-channel="0.5154869288924161" sigma-noise="0.15308884479350324" total="0.5377388962982896">
        <stand>9.73424862762894e-09 2.3856973124312122e-05 0.0 5.742835247215843e-05 0.00024366278413501165 0.00017240267625237245 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00012680858059467575 0.2343971475942196 0.2661531548722482 0.28557377976799264 0.0001886633109152908 0.00010749040287396035</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.000559264060117918" sigma-channel="0.5739735378096922" sigma-noise="0.14934059247053816" total="0.5930839295087286">
        <stand>8.71589003964418e-08 8.947412312123196e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305992074294947 1.9418962270732205e-08 0.0</stand>
        <channel-parameters>0.2728685154617865 5.97618951150045e-06 0.2897105557662617 0.29053224728867094 0.29435878478651656 1.4414021497954445e-08 0.00032912268745240923</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.516122726338036" sigma-noise="0.15527535281058666" total="0.5389741506485">
        <stand>8.832221788616837e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381899463e-08 2.6446792738487084e-07 2.5041381381899463e-08 0.0</stand>
        <channel-parameters>0.2409973914255752 3.5735130863474584e-06 0.2359945807227869 0.2850809941167936 0.267092234124581 1.887705258741553e-08 0.00022156060492331263</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004993858875680793" sigma-channel="0.5662448834053465" sigma-noise="0.15443319089880647" total="0.586926850484953">
        <stand>3.9227605571146986e-08 2.385869542322915e-05 0.0 5.7438404634050903e-05 0.00024367590499443435 0.00035603646181175995 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00013160925028802368 0.26523410079437826 0.29763975203275866 0.29710998273994305 0.00018548916682815936 7.635760121127221e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.761777237115672e-05" sigma-channel="0.5154869316357884" sigma-noise="0.15308884479350324" total="0.5377387628877129">
        <stand>9.73424862762894e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.016146694255683e-08 1.4723636049590972e-07 2.016146694255683e-08 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00025086220371240336 0.2343971475942196 0.2661531548722482 0.28557377976799264 1.5610628105539254e-08 5.5901228366651184e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0005009623297416242" sigma-channel="0.5739735316521919" sigma-noise="0.14934059247053816" total="0.5930838714380935">
        <stand>8.71589003964418e-08 2.3869521271319652e-05 0.0 5.743018809580081e-05 0.0002436499803895526 0.0003582801163689971 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00013855056323340008 0.2897105557662617 0.29053224728867094 0.29435878478651656 0.0001808529213017915 0.00022222721776562885</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.0003903269545434402" sigma-channel="0.5161227496291372" sigma-noise="0.15527535281058666" total="0.538974285314545">
        <stand>8.832221788616837e-08 2.3862066817118552e-05 0.0 5.744410774766515e-05 0.00024362773300550872 0.00017256000497167866 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00013044514592585387 0.2359945807227869 0.2850809941167936 0.267092234124581 0.00018365494529076065 0.0001496627237280208</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005570917915095163" sigma-channel="0.566244843952696" sigma-noise="0.15443319089880647" total="0.5869268643582984">
        <stand>3.9227605571146986e-08 8.859802188633969e-07 0.0 0.00017674579166508412 2.8405190029245275e-08 0.0005283099480253065 2.8405190029245275e-08 0.0</stand>
        <channel-parameters>0.27096183931869766 6.4465377944462285e-06 0.26523410079437826 0.29763975203275866 0.29710998273994305 2.162238827938523e-08 0.00011329796700296876</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00039016589209966713" sigma-channel="0.5154869288956863" sigma-noise="0.15308884479350324" total="0.5377388962051555">
        <stand>9.73424862762894e-09 2.3860775040100673e-05 0.0 5.7408607455759254e-05 0.00024366278413501165 0.00017210820353138069 0.00024366278413501165 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00012682910811263903 0.2343971475942196 0.2661531548722482 0.28557377976799264 0.0001886633109152908 0.00010748186626148749</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00020150265048388634" sigma-channel="0.5739735190328313" sigma-noise="0.14934059247053816" total="0.5930836818811503">
        <stand>8.71589003964418e-08 4.684063941224749e-05 0.0 6.186890468424795e-05 1.9418962270702367e-08 0.00018596102530849952 1.9418962270702367e-08 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00027110380622022824 0.2897105557662617 0.29053224728867094 0.29435878478651656 1.4414021497932296e-08 0.00011534878591042087</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.759514986647977e-05" sigma-channel="0.5161227487828417" sigma-noise="0.15527535281058666" total="0.5389741487516964">
        <stand>8.832221788616837e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.50413813819293e-08 2.6446792738491304e-07 2.50413813819293e-08 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00025734286255715507 0.2359945807227869 0.2850809941167936 0.267092234124581 1.887705258743802e-08 7.775006090407324e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004993829446480044" sigma-channel="0.5662448834109689" sigma-noise="0.15443319089880647" total="0.5869268504878733">
        <stand>3.9227605571146986e-08 2.3864051885670918e-05 0.0 5.741058617498008e-05 0.00024367590499443435 0.00035603646181175995 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00013163843401152434 0.26523410079437826 0.29763975203275866 0.29710998273994305 0.00018548916682815936 7.634898796376583e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.00017673562961519954" sigma-channel="0.5154868921144229" sigma-noise="0.15308884479350324" total="0.5377387484434042">
        <stand>9.73424862762894e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942586672e-08 1.4723636049586753e-07 2.0161466942586672e-08 0.0</stand>
        <channel-parameters>0.24165016509564377 2.775484994911396e-06 0.2343971475942196 0.2661531548722482 0.28557377976799264 1.561062810556236e-08 0.00015907104076879665</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005009643358333432" sigma-channel="0.5739735316536884" sigma-noise="0.14934059247053816" total="0.5930838714412362">
        <stand>8.71589003964418e-08 2.3865859372140164e-05 0.0 5.74492059445309e-05 0.0002436499803895526 0.0003582801163689971 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.2728685154617865 0.0001385294324983286 0.2897105557662617 0.29053224728867094 0.29435878478651656 0.0001808529213017915 0.00022224425559720128</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.00039009008359439806" sigma-channel="0.5161227504973107" sigma-noise="0.15527535281058666" total="0.538974285974419">
        <stand>8.832221788616837e-08 2.3866788954823826e-05 0.0 5.741958361519737e-05 0.00024362773300550872 0.00017203106911690887 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.2409973914255752 0.0001338526372756007 0.2359945807227869 0.28508099411679366 0.26709223412458094 0.00018365494529076065 0.00014964794209936509</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00019948366113765943" sigma-channel="0.5662448905960092" sigma-noise="0.15443319089880647" total="0.5869266788713943">
        <stand>3.9227605571146947e-08 4.683676709003667e-05 0.0 6.189680085605315e-05 2.840519002927512e-08 0.0001837629755982135 2.840519002927518e-08 0.0</stand>
        <channel-parameters>0.27096183931869766 0.0002532745960585442 0.2652341007943782 0.2976397520327587 0.2971099827399431 2.1622388279407993e-08 3.9408622172069296e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.00039029855041097333" sigma-channel="0.515486929874655" sigma-noise="0.15308884479350324" total="0.5377388972398829">
        <stand>9.734248627628939e-09 2.3856973124312126e-05 0.0 5.742835247215841e-05 0.00024366278413501165 0.0001724026762523724 0.0002436627841350116 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00013074050159804474 0.2343971475942196 0.26615315487224817 0.2855737797679927 0.00018866331091529077 0.00010749040287396035</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.000559264060117918" sigma-channel="0.5739735377903319" sigma-noise="0.14934059247053816" total="0.593083929489992">
        <stand>8.71589003964418e-08 8.947412312123279e-07 0.0 0.0001767482987245797 1.9418962270732205e-08 0.0005305992074294948 1.9418962270732335e-08 0.0</stand>
        <channel-parameters>0.2728685154617865 3.672908718954958e-06 0.2897105557662617 0.2905322472886709 0.2943587847865165 1.441402149795454e-08 0.00032912268745240923</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.759514986647977e-05" sigma-channel="0.5161227504799148" sigma-noise="0.15527535281058666" total="0.5389741503768172">
        <stand>8.832221788616837e-08 4.6835279344384634e-05 0.0 6.186586209934008e-05 2.504138138189073e-08 2.644679273849019e-07 2.5041381381913545e-08 0.0</stand>
        <channel-parameters>0.2409973914255752 0.0002607242701151071 0.2359945807227869 0.28508099411679366 0.26709223412458094 1.8877052587426144e-08 7.775006090407324e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004993829446480044" sigma-channel="0.5662448826021117" sigma-noise="0.15443319089880647" total="0.5869268497075184">
        <stand>3.9227605571146947e-08 2.386405188567092e-05 0.0 5.7410586174980036e-05 0.00024367590499443435 0.00035603646181175995 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00012811188356496672 0.2652341007943782 0.2976397520327587 0.2971099827399431 0.00018548916682815936 7.634898796376582e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.00017673562961519954" sigma-channel="0.5154868921505887" sigma-noise="0.15308884479350324" total="0.5377387484780735">
        <stand>9.734248627628939e-09 8.847177689665736e-07 0.0 0.00017673335130551708 2.0161466942505893e-08 1.4723636049587873e-07 2.016146694257095e-08 0.0</stand>
        <channel-parameters>0.24165016509564377 6.70740599828038e-06 0.2343971475942196 0.26615315487224817 0.2855737797679927 1.5610628105550182e-08 0.00015907104076879665</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005009643358333432" sigma-channel="0.5739735311024092" sigma-noise="0.14934059247053816" total="0.5930838709077203">
        <stand>8.71589003964418e-08 2.3865859372140164e-05 0.0 5.744920594453093e-05 0.0002436499803895526 0.0003582801163689971 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.2728685154617865 0.0001362261517057831 0.2897105557662617 0.2905322472886709 0.2943587847865165 0.0001808529213017915 0.0002222442555972013</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.00039032695454344025" sigma-channel="0.5161227504948327" sigma-noise="0.15527535281058666" total="0.5389742861435366">
        <stand>8.832221788616837e-08 2.3862066817118556e-05 0.0 5.744410774766512e-05 0.00024362773300550872 0.00017256000497167868 0.00024362773300550878 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00013382655348380602 0.2359945807227869 0.28508099411679366 0.26709223412458094 0.00018365494529076068 0.00014966272372802077</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005570917915095161" sigma-channel="0.5662448439235289" sigma-noise="0.15443319089880647" total="0.5869268643301592">
        <stand>3.9227605571146947e-08 8.859802188633913e-07 0.0 0.00017674579166508412 2.8405190029304964e-08 0.0005283099480253064 2.8405190029304898e-08 0.0</stand>
        <channel-parameters>0.27096183931869766 2.9199873478885824e-06 0.2652341007943782 0.2976397520327587 0.2971099827399431 2.162238827943062e-08 0.00011329796700296876</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.0003901658920996672" sigma-channel="0.5154869298780818" sigma-noise="0.15308884479350324" total="0.5377388971468988">
        <stand>9.734248627628939e-09 2.3860775040100663e-05 0.0 5.740860745575929e-05 0.00024366278413501165 0.00017210820353138069 0.0002436627841350117 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00013076102911600796 0.2343971475942196 0.26615315487224817 0.2855737797679927 0.00018866331091529085 0.00010748186626148748</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00020150265048388626" sigma-channel="0.5739735179495484" sigma-noise="0.14934059247053816" total="0.5930836808327726">
        <stand>8.71589003964418e-08 4.68406394122475e-05 0.0 6.186890468424792e-05 1.9418962270762044e-08 0.00018596102530849944 1.9418962270761915e-08 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00026880052542768273 0.2897105557662617 0.2905322472886709 0.2943587847865165 1.4414021497976496e-08 0.00011534878591042083</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.5161227263725248" sigma-noise="0.15527535281058666" total="0.5389741506815264">
        <stand>8.832221788616837e-08 8.935764275577355e-07 0.0 0.0001767295534622026 2.5041381381860897e-08 2.644679273849441e-07 2.5041381381795877e-08 0.0</stand>
        <channel-parameters>0.2409973914255752 6.954920644299548e-06 0.2359945807227869 0.28508099411679366 0.26709223412458094 1.887705258733744e-08 0.00022156060492331263</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004993858875680793" sigma-channel="0.566244882596671" sigma-noise="0.15443319089880647" total="0.5869268497047735">
        <stand>3.9227605571146947e-08 2.3858695423229135e-05 0.0 5.7438404634050924e-05 0.00024367590499443435 0.00035603646181176 0.00024367590499443435 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00012808269984146604 0.2652341007943782 0.2976397520327587 0.2971099827399431 0.00018548916682815936 7.635760121127221e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.761777237115672e-05" sigma-channel="0.515486933564257" sigma-noise="0.15308884479350324" total="0.5377387647363807">
        <stand>9.734248627628939e-09 4.683303039544622e-05 0.0 6.189639137759942e-05 2.0161466942476055e-08 1.4723636049583654e-07 2.0161466942453195e-08 0.0</stand>
        <channel-parameters>0.24165016509564377 0.0002547941247157724 0.2343971475942196 0.26615315487224817 0.2855737797679927 1.561062810545901e-08 5.5901228366651184e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0005009623297416242" sigma-channel="0.5739735311008279" sigma-noise="0.14934059247053816" total="0.5930838709044955">
        <stand>8.71589003964418e-08 2.3869521271319666e-05 0.0 5.74301880958008e-05 0.0002436499803895526 0.00035828011636899706 0.0002436499803895526 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00013624728244085462 0.2897105557662617 0.2905322472886709 0.2943587847865165 0.0001808529213017915 0.0002222272177656288</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.109988655294853e-05" sigma-channel="0.4957414609422207" sigma-noise="0.15527535281058666" total="0.5194901672782439">
        <stand>9.84711387925824e-08 4.9989731515502807e-05 0.0 3.159076038999217e-06 2.5041381381899463e-08 1.0107676310181537e-05 2.6446792738490335e-07 0.0</stand>
        <channel-parameters>0.2409973914255752 0.0002781863271298307 0.3336988623698205 0.2015757327957953 0.18892344803823247 1.9936499895082564e-07 4.218304442823416e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0005073541099138065" sigma-channel="0.5819654251324218" sigma-noise="0.15443319089880647" total="0.6021076514286632">
        <stand>7.764301113033635e-08 1.6247030392396213e-05 0.0 8.434805430051871e-05 0.00024367590499443435 0.00025276415438674356 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.27096183931869766 8.647104680470083e-05 4.37329341902471e-05 0.36448608616895056 0.3638863079319278 0.00027101943732769777 5.225086067097058e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005238038954649677" sigma-channel="0.4944603997987564" sigma-noise="0.15308884479350324" total="0.5176171903442507">
        <stand>1.3723328361921215e-07 1.7508016775510247e-05 0.0 0.00016556961396166283 2.016146694255683e-08 0.0004966393583551796 1.4723636049592113e-07 0.0</stand>
        <channel-parameters>0.24165016509564377 9.306299169448864e-05 0.33156492248931435 0.1881278550727895 0.20191301646551424 1.1400222383934586e-07 0.00014872734828374134</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.0005088121211243204" sigma-channel="0.5753903606719599" sigma-noise="0.14934059247053816" total="0.5944551611378558">
        <stand>1.5223999852402727e-07 1.6244706261920795e-05 0.0 8.438632710657077e-05 0.0002436499803895526 0.00025253683694211466 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.2728685154617865 9.317855374408097e-05 3.264802708297423e-05 0.3558339035593481 0.36055369944737614 0.000265938891462588 0.00015114491748424282</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.0004012790835310376" sigma-channel="0.49574146395250157" sigma-noise="0.15527535281058666" total="0.5194903226212443">
        <stand>9.84711387925824e-08 3.3746917457669215e-05 0.0 8.119698226893569e-05 0.0001722955370442938 0.0002537354093156903 0.00024336326507812386 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00018846548320521428 0.3336988623698205 0.2015757327957953 0.18892344803823247 0.00018345558029180984 0.00010590052036548097</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.000484858058004582" sigma-channel="0.5819654305557436" sigma-noise="0.15443319089880647" total="0.6021076381349564">
        <stand>7.764301113033635e-08 2.2979327801041887e-05 0.0 0.00011931182786389222 0.00017227348621354644 0.0002527925595767729 0.0003560080566217307 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00012315075999852653 4.37329341902471e-05 0.36448608616895056 0.3638863079319278 0.00027099781493941834 3.695099191629477e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00040087817493127435" sigma-channel="0.49446044346870754" sigma-noise="0.15308884479350324" total="0.5176171222619972">
        <stand>1.3723328361921215e-07 3.375131223248847e-05 0.0 8.121105553680429e-05 0.00017225543989187652 0.0002529765742201679 0.0002435155477745157 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00018076470783450987 0.33156492248931435 0.1881278550727895 0.20191301646551424 0.00018854930869145143 7.576253092138124e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.0004863851805971241" sigma-channel="0.5753903586029127" sigma-noise="0.14934059247053816" total="0.5944551403623184">
        <stand>1.5223999852402727e-07 2.2975638785402787e-05 0.0 0.00011930212871699024 0.00017231909106049762 0.000252517417979844 0.0003582606974067264 0.0</stand>
        <channel-parameters>0.2728685154617865 0.0001331397253745312 3.264802708297423e-05 0.3558339035593481 0.36055369944737614 0.0002659244774410901 0.00010689943444070882</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005244924536026906" sigma-channel="0.4957414361554919" sigma-noise="0.15527535281058666" total="0.5194904058828187">
        <stand>9.84711387925824e-08 1.749938126213035e-05 0.0 0.0001655775647093384 2.5041381381920566e-08 0.0004973631423211991 2.6446792738487344e-07 0.0</stand>
        <channel-parameters>0.2409973914255752 9.871855548880316e-05 0.3336988623698205 0.2015757327957953 0.18892344803823247 1.9936499895080312e-07 0.00020756795465948279</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005073853117957283" sigma-channel="0.5819654257498967" sigma-noise="0.15443319089880647" total="0.6021076520517742">
        <stand>7.764301113033635e-08 1.6239161661485713e-05 0.0 8.436699109387155e-05 0.00024367590499443435 0.00025282096476680215 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.27096183931869766 9.052413551830333e-05 4.37329341902471e-05 0.36448608616895056 0.3638863079319278 0.00027101943732769777 5.2263499672660674e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.094753315873499e-05" sigma-channel="0.494460441551779" sigma-noise="0.15308884479350324" total="0.5176169677043448">
        <stand>1.3723328361921215e-07 4.999080577367814e-05 0.0 3.127757871655077e-06 2.0161466942535734e-08 9.31379008515624e-06 1.4723636049589133e-07 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00026844589645656796 0.33156492248931435 0.1881278550727895 0.20191301646551424 1.1400222383932277e-07 2.7891769465482488e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0005087908707331466" sigma-channel="0.5753903608530826" sigma-noise="0.14934059247053816" total="0.5944551612949812">
        <stand>1.5223999852402727e-07 1.6250085651691182e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.0002524979990175732 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.2728685154617865 9.433038778441565e-05 3.264802708297423e-05 0.3558339035593481 0.36055369944737614 0.000265938891462588 0.00015111995014481362</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.0004016046491832017" sigma-channel="0.49574146408714415" sigma-noise="0.15527535281058666" total="0.5194903230013159">
        <stand>9.84711387925824e-08 3.374219531996394e-05 0.0 8.122150640140348e-05 0.0001722955370442938 0.00025373540931569033 0.00024389220093289364 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00018843939941341956 0.3336988623698205 0.2015757327957953 0.18892344803823247 0.00018385431028971146 0.00010588573873682527</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0004849040596824055" sigma-channel="0.5819654314468753" sigma-noise="0.15443319089880647" total="0.6021076390333227">
        <stand>7.764301113033635e-08 2.2971459070131394e-05 0.0 0.00011933076465724509 0.00017227348621354642 0.0002527925595767729 0.0003560648670017893 0.0</stand>
        <channel-parameters>0.27096183931869766 0.0001272038487121291 4.37329341902471e-05 0.36448608616895056 0.3638863079319278 0.0002710410597159772 3.693835291460469e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.0004010608008950763" sigma-channel="0.49446044354689156" sigma-noise="0.15308884479350324" total="0.5176171224781538">
        <stand>1.3723328361921215e-07 3.374751031669992e-05 0.0 8.123080055320347e-05 0.00017225543989187652 0.00025297657422016786 0.0002438100204955076 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00018074418031654665 0.33156492248931435 0.1881278550727895 0.20191301646551424 0.00018877731313913016 7.575399430890839e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.0004864167098159399" sigma-channel="0.5753903583462283" sigma-noise="0.14934059247053816" total="0.5944551401396644">
        <stand>1.5223999852402727e-07 2.2970259395632387e-05 0.0 0.00011931507469183737 0.00017231909106049764 0.000252517417979844 0.00035829953533126783 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00013198789133419655 3.264802708297423e-05 0.3558339035593481 0.36055369944737614 0.000265953305484086 0.0001068744671012796</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005244924536026906" sigma-channel="0.4957414354936737" sigma-noise="0.15527535281058666" total="0.5194904052512561">
        <stand>9.84711387925824e-08 1.749938126213035e-05 0.0 0.00016557756470933835 2.504138138186963e-08 0.0004973631423211991 2.644679273848594e-07 0.0</stand>
        <channel-parameters>0.2409973914255752 9.53371479308511e-05 0.3336988623698205 0.2015757327957953 0.18892344803823247 1.993649989507925e-07 0.00020756795465948276</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005073853117957283" sigma-channel="0.5819654252120303" sigma-noise="0.15443319089880647" total="0.6021076515319009">
        <stand>7.764301113033638e-08 1.623916166148571e-05 0.0 8.436699109387158e-05 0.00024367590499443435 0.00025282096476680215 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.27096183931869766 8.699758507174571e-05 4.373293419032553e-05 0.36448608616895056 0.3638863079319278 0.00027101943732769777 5.2263499672660653e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.094753315873501e-05" sigma-channel="0.49446044370207853" sigma-noise="0.15308884479350324" total="0.5176169697584468">
        <stand>1.3723328361921215e-07 4.999080577367814e-05 0.0 3.12775787165511e-06 2.016146694252699e-08 9.313790085156339e-06 1.4723636049587722e-07 0.0</stand>
        <channel-parameters>0.24165016509564377 0.0002723778174599369 0.33156492248931435 0.1881278550727895 0.20191301646551424 1.1400222383931185e-07 2.7891769465482784e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0005087908707331466" sigma-channel="0.5753903604800891" sigma-noise="0.14934059247053816" total="0.59445516093395">
        <stand>1.5223999852402727e-07 1.6250085651691186e-05 0.0 8.437338113172362e-05 0.0002436499803895526 0.0002524979990175732 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.2728685154617865 9.202710699187015e-05 3.2648027082988924e-05 0.3558339035593481 0.36055369944737614 0.000265938891462588 0.00015111995014481354</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00040127908353103766" sigma-channel="0.49574146267852776" sigma-noise="0.15527535281058666" total="0.519490321405511">
        <stand>9.84711387925824e-08 3.3746917457669215e-05 0.0 8.119698226893572e-05 0.00017229553704429376 0.0002537354093156903 0.00024336326507812391 0.0</stand>
        <channel-parameters>0.2409973914255752 0.0001850840756472622 0.3336988623698205 0.2015757327957953 0.18892344803823247 0.0001834555802918099 0.00010590052036548097</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.000484858058004582" sigma-channel="0.5819654313126882" sigma-noise="0.15443319089880647" total="0.6021076388665791">
        <stand>7.764301113033638e-08 2.2979327801041887e-05 0.0 0.00011931182786389218 0.0001722734862135465 0.0002527925595767729 0.0003560080566217307 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00012667731044508417 4.373293419032553e-05 0.36448608616895056 0.3638863079319278 0.00027099781493941834 3.695099191629478e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00040087817493127446" sigma-channel="0.4944604449217713" sigma-noise="0.15308884479350324" total="0.5176171236500552">
        <stand>1.3723328361921215e-07 3.375131223248847e-05 0.0 8.12110555368043e-05 0.00017225543989187657 0.0002529765742201679 0.0002435155477745158 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00018469662883787886 0.33156492248931435 0.1881278550727895 0.20191301646551424 0.0001885493086914515 7.576253092138126e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.0004863851805971241" sigma-channel="0.5753903580745658" sigma-noise="0.14934059247053816" total="0.5944551398509162">
        <stand>1.5223999852402727e-07 2.2975638785402787e-05 0.0 0.00011930212871699026 0.0001723190910604976 0.000252517417979844 0.0003582606974067264 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00013083644458198573 3.2648027082988924e-05 0.3558339035593481 0.36055369944737614 0.0002659244774410901 0.00010689943444070887</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.109988655294852e-05" sigma-channel="0.49574145905626915" sigma-noise="0.15527535281058666" total="0.5194901654785095">
        <stand>9.84711387925824e-08 4.9989731515502807e-05 0.0 3.1590760389992e-06 2.504138138184853e-08 1.0107676310181486e-05 2.644679273848296e-07 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00027480491957187857 0.3336988623698205 0.2015757327957953 0.18892344803823247 1.9936499895077003e-07 4.218304442823395e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0005073541099138065" sigma-channel="0.5819654256670975" sigma-noise="0.15443319089880647" total="0.6021076519454525">
        <stand>7.764301113033638e-08 1.624703039239622e-05 0.0 8.434805430051873e-05 0.00024367590499443435 0.00025276415438674356 0.00035603646181175995 0.0</stand>
        <channel-parameters>0.27096183931869766 8.999759725125846e-05 4.373293419032553e-05 0.36448608616895056 0.3638863079319278 0.00027101943732769777 5.225086067097059e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.0005238038954649678" sigma-channel="0.4944604005544212" sigma-noise="0.15308884479350324" total="0.517617191066109">
        <stand>1.3723328361921215e-07 1.7508016775510247e-05 0.0 0.00016556961396166288 2.0161466942548086e-08 0.0004966393583551796 1.4723636049584736e-07 0.0</stand>
        <channel-parameters>0.24165016509564377 9.699491269785759e-05 0.33156492248931435 0.1881278550727895 0.20191301646551424 1.1400222383928874e-07 0.0001487273482837414</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.0005088121211243204" sigma-channel="0.5753903610495625" sigma-noise="0.14934059247053816" total="0.5944551615033483">
        <stand>1.5223999852402727e-07 1.624470626192079e-05 0.0 8.438632710657074e-05 0.0002436499803895526 0.00025253683694211466 0.0003582801163689971 0.0</stand>
        <channel-parameters>0.2728685154617865 9.548183453662644e-05 3.2648027082988924e-05 0.3558339035593481 0.36055369944737614 0.000265938891462588 0.00015114491748424293</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00040160464918320157" sigma-channel="0.4957414628133482" sigma-noise="0.15527535281058666" total="0.5194903217857525">
        <stand>9.84711387925824e-08 3.3742195319963955e-05 0.0 8.122150640140342e-05 0.00017229553704429376 0.0002537354093156902 0.0002438922009328936 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00018505799185546752 0.3336988623698205 0.2015757327957953 0.18892344803823247 0.00018385431028971144 0.00010588573873682522</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0004849040596824055" sigma-channel="0.58196543068674" sigma-noise="0.15443319089880647" total="0.6021076382986161">
        <stand>7.764301113033638e-08 2.297145907013138e-05 0.0 0.00011933076465724505 0.00017227348621354652 0.0002527925595767729 0.0003560648670017893 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00012367729826557138 4.373293419032553e-05 0.36448608616895056 0.3638863079319278 0.0002710410597159772 3.69383529146047e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.00040106080089507634" sigma-channel="0.4944604449997921" sigma-noise="0.15308884479350324" total="0.5176171238660557">
        <stand>1.3723328361921215e-07 3.3747510316699916e-05 0.0 8.123080055320346e-05 0.00017225543989187657 0.00025297657422016797 0.00024381002049550748 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00018467610131991558 0.33156492248931435 0.1881278550727895 0.20191301646551424 0.00018877731313913008 7.575399430890843e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0004864167098159399" sigma-channel="0.5753903588791843" sigma-noise="0.14934059247053816" total="0.594455140655528">
        <stand>1.5223999852402727e-07 2.29702593956324e-05 0.0 0.00011931507469183741 0.00017231909106049756 0.000252517417979844 0.00035829953533126783 0.0</stand>
        <channel-parameters>0.2728685154617865 0.0001342911721267421 3.2648027082988924e-05 0.3558339035593481 0.36055369944737614 0.000265953305484086 0.0001068744671012795</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0005096304118519795" sigma-channel="0.5357402820032943" sigma-noise="0.15527535281058666" total="0.5577887993448579">
        <stand>3.189691947232848e-08 1.6241706677935874e-05 0.0 8.437666750129609e-05 0.00024362773300550872 0.0002537604506970722 0.00035859601501576086 0.0</stand>
        <channel-parameters>0.2409973914255752 9.128685106484022e-05 3.429938117561621e-05 0.3491889036375052 0.32711607074520294 0.00027032198143761907 0.00010168570937922158</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236463301799514" sigma-channel="0.5500632761550746" sigma-noise="0.15443319089880647" total="0.571331333318172">
        <stand>2.700215920035047e-07 1.750813260060889e-05 0.0 0.00016558282436200656 2.840519002927512e-08 0.0004964684645712072 5.124918186932785e-07 0.0</stand>
        <channel-parameters>0.27096183931869766 9.616306385327749e-05 0.37516602796520737 0.2104672229128723 0.21000778167582707 3.901152248017119e-07 0.00010646945919338309</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0005094727819541435" sigma-channel="0.5356702931015868" sigma-noise="0.15308884479350324" total="0.5571167892590069">
        <stand>1.647773213396324e-08 1.6244187037313205e-05 0.0 8.434196542767813e-05 0.00024366278413501165 0.0002529564127532254 0.0003589241917319956 0.0</stand>
        <channel-parameters>0.24165016509564377 8.973236767255999e-05 2.7434781424672838e-05 0.3259599494783226 0.349711138793015 0.0002779079563591957 7.296281717867199e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.088480337221428e-05" sigma-channel="0.5725542549673072" sigma-noise="0.14934059247053816" total="0.5917102247129779">
        <stand>4.96369983587912e-08 4.999503380148193e-05 0.0 3.1631939892963266e-06 1.9418962270732205e-08 8.867437590291366e-06 1.0581695791577935e-06 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00028753400420834677 0.4096352342429319 0.20550448073765715 0.2081536660922862 7.854425406372002e-07 5.5003377392298164e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00048727600859758903" sigma-channel="0.5357402848049911" sigma-noise="0.15527535281058666" total="0.5577887820593864">
        <stand>3.189691947232848e-08 2.2967383009663097e-05 0.0 0.00011930605490789863 0.00017229553704429376 0.0002537354093156903 0.00035862105639714275 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00012843763997973025 3.429938117561621e-05 0.3491889036375052 0.32711607074520294 0.00027034085849020643 7.189438773872779e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00040056151174204356" sigma-channel="0.5500633222507686" sigma-noise="0.15443319089880647" total="0.5713312781445322">
        <stand>2.700215920035047e-07 3.374855039632896e-05 0.0 8.123921089434688e-05 0.00017227348621354644 0.0002527925595767729 0.00024316341317574106 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00018464606315302925 0.37516602796520737 0.2104672229128723 0.21000778167582707 0.00018509905160335767 5.420797239781426e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0004871092880166559" sigma-channel="0.5356702970015217" sigma-noise="0.15308884479350324" total="0.5571167730066707">
        <stand>1.647773213396324e-08 2.297136377501057e-05 0.0 0.0001193215918305391 0.00017225543989187657 0.0002529765742201679 0.0003589443531989382 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00012200244406722562 2.7434781424672838e-05 0.3259599494783226 0.349711138793015 0.0002779235669873012 5.157863771114818e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.0004000577141931472" sigma-channel="0.5725542652678088" sigma-noise="0.14934059247053816" total="0.5917103677323784">
        <stand>4.96369983587912e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.00017231909106049762 0.000252517417979844 0.00024259181081039485 0.0</stand>
        <channel-parameters>0.2728685154617865 0.0001937689680765627 0.4096352342429319 0.20550448073765715 0.2081536660922862 0.00018006747876115432 0.0001566242526379718</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.0005096029332663284" sigma-channel="0.5357402814789347" sigma-noise="0.15527535281058666" total="0.55778879881612">
        <stand>3.189691947232848e-08 1.6248643575436583e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.0002537103679343084 0.00035859601501576086 0.0</stand>
        <channel-parameters>0.2409973914255752 8.818092057618726e-05 3.429938117561621e-05 0.3491889036375052 0.32711607074520294 0.00027032198143761907 0.0001016639408374378</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.091849431598704e-05" sigma-channel="0.5500633252732117" sigma-noise="0.15443319089880647" total="0.5713311429061988">
        <stand>2.700215920035047e-07 4.9994324654490814e-05 0.0 3.1322210323836914e-06 2.8405190029296216e-08 9.11665458233849e-06 5.124918186932488e-07 0.0</stand>
        <channel-parameters>0.27096183931869766 0.0002731582461762816 0.37516602796520737 0.2104672229128723 0.21000778167582707 3.9011522480168925e-07 1.955098849751815e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.000509494850912396" sigma-channel="0.5356702924350819" sigma-noise="0.15308884479350324" total="0.5571167886383416">
        <stand>1.647773213396324e-08 1.62386019608547e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.0002529967356871105 0.0003589241917319956 0.0</stand>
        <channel-parameters>0.24165016509564377 8.565053708951928e-05 2.7434781424672838e-05 0.3259599494783226 0.349711138793015 0.0002779079563591957 7.297535415852115e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005233657170335043" sigma-channel="0.5725542741955086" sigma-noise="0.14934059247053816" total="0.5917104725883012">
        <stand>4.96369983587912e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270711102e-08 0.0004961673983693967 1.0581695791577637e-06 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00010002506267985017 0.4096352342429319 0.20550448073765715 0.2081536660922862 7.854425406371781e-07 0.0003077652053682862</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00048723538984443064" sigma-channel="0.5357402840532548" sigma-noise="0.15527535281058666" total="0.5577887813018826">
        <stand>3.189691947232848e-08 2.2974319907163813e-05 0.0 0.00011928936065364405 0.00017229553704429374 0.0002537354093156903 0.00035857097363437896 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00012533170949107736 3.429938117561621e-05 0.3491889036375052 0.32711607074520294 0.00027030310438503166 7.191615628051157e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0004011793797902352" sigma-channel="0.5500633225245194" sigma-noise="0.15443319089880647" total="0.5713312788416152">
        <stand>2.700215920035047e-07 3.3753906858770756e-05 0.0 8.121139243527599e-05 0.00017227348621354644 0.00025279255957677283 0.0002441883968131276 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00018467524687652994 0.37516602796520737 0.2104672229128723 0.21000778167582707 0.00018587928205296105 5.4216585645320634e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00048707654627061877" sigma-channel="0.5356702979317469" sigma-noise="0.15308884479350324" total="0.55711677387246">
        <stand>1.647773213396324e-08 2.297694885146907e-05 0.0 0.0001193081508525774 0.0001722554398918766 0.0002529765742201679 0.0003589040302650531 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00012608427465026636 2.7434781424672838e-05 0.3259599494783226 0.349711138793015 0.0002778923457310902 5.159117469099731e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00040134103291698136" sigma-channel="0.5725542657758176" sigma-noise="0.14934059247053816" total="0.5917103690929892">
        <stand>4.96369983587912e-08 3.374946879426568e-05 0.0 8.120715120548583e-05 0.00017231909106049762 0.000252517417979844 0.0002447081499687104 0.0</stand>
        <channel-parameters>0.2728685154617865 0.0001937900988116342 0.4096352342429319 0.20550448073765715 0.2081536660922862 0.00018163836384242873 0.00015664129046954428</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.0005096029332663284" sigma-channel="0.5357402820461734" sigma-noise="0.15527535281058666" total="0.5577887993609366">
        <stand>3.189691947232849e-08 1.6248643575436586e-05 0.0 8.435997324704148e-05 0.00024362773300550872 0.0002537103679343084 0.00035859601501576086 0.0</stand>
        <channel-parameters>0.2409973914255752 9.15623281341394e-05 3.429938117562817e-05 0.34918890363750527 0.3271160707452029 0.00027032198143761907 0.00010166394083743776</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.091849431598706e-05" sigma-channel="0.5500633235332519" sigma-noise="0.15443319089880647" total="0.5713311412310091">
        <stand>2.700215920035047e-07 4.9994324654490814e-05 0.0 3.1322210323837245e-06 2.8405190029245275e-08 9.116654582338588e-06 5.124918186933221e-07 0.0</stand>
        <channel-parameters>0.27096183931869766 0.000269631695729724 0.37516602796520737 0.21046722291287223 0.21000778167582712 3.901152248017451e-07 1.9550988497518363e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0005094948509123961" sigma-channel="0.5356702930782036" sigma-noise="0.15308884479350324" total="0.5571167892567059">
        <stand>1.6477732133963258e-08 1.6238601960854697e-05 0.0 8.435540640563983e-05 0.00024366278413501165 0.00025299673568711053 0.0003589241917319956 0.0</stand>
        <channel-parameters>0.24165016509564377 8.95824580928882e-05 2.7434781424742142e-05 0.32595994947832263 0.34971113879301496 0.0002779079563591957 7.297535415852113e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005233657170335042" sigma-channel="0.572554274602524" sigma-noise="0.14934059247053816" total="0.5917104729821397">
        <stand>4.963699835879117e-08 1.7500241887869952e-05 0.0 0.00016559651424899804 1.9418962270702367e-08 0.0004961673983693965 1.0581695791578376e-06 0.0</stand>
        <channel-parameters>0.2728685154617865 0.0001023283434723957 0.4096352342429319 0.2055044807376571 0.20815366609228625 7.854425406372329e-07 0.0003077652053682862</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00048727600859758903" sigma-channel="0.5357402840050084" sigma-noise="0.15527535281058666" total="0.5577887812910257">
        <stand>3.189691947232849e-08 2.296738300966309e-05 0.0 0.00011930605490789863 0.0001722955370442938 0.0002537354093156903 0.00035862105639714275 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00012505623242177818 3.429938117562817e-05 0.34918890363750527 0.3271160707452029 0.0002703408584902065 7.189438773872776e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.0004005615117420435" sigma-channel="0.5500633210782756" sigma-noise="0.15443319089880647" total="0.5713312770156855">
        <stand>2.700215920035047e-07 3.3748550396328966e-05 0.0 8.123921089434684e-05 0.0001722734862135465 0.0002527925595767729 0.000243163413175741 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00018111951270647164 0.37516602796520737 0.21046722291287223 0.21000778167582712 0.0001850990516033576 5.420797239781426e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00048710928801665594" sigma-channel="0.5356702979114731" sigma-noise="0.15308884479350324" total="0.5571167738815931">
        <stand>1.6477732133963258e-08 2.2971363775010566e-05 0.0 0.00011932159183053913 0.00017225543989187652 0.0002529765742201679 0.00035894435319893823 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00012593436507059457 2.7434781424742142e-05 0.32595994947832263 0.34971113879301496 0.00027792356698730125 5.157863771114817e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.0004000577141931471" sigma-channel="0.5725542660519387" sigma-noise="0.14934059247053816" total="0.5917103684911228">
        <stand>4.963699835879117e-08 3.374580689508619e-05 0.0 8.122616905421592e-05 0.0001723190910604976 0.000252517417979844 0.0002425918108103948 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00019607224886910825 0.4096352342429319 0.2055044807376571 0.20815366609228625 0.0001800674787611543 0.0001566242526379718</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0005096304118519796" sigma-channel="0.5357402814377944" sigma-noise="0.15527535281058666" total="0.5577887988017113">
        <stand>3.189691947232849e-08 1.6241706677935874e-05 0.0 8.43766675012961e-05 0.00024362773300550872 0.00025376045069707223 0.00035859601501576086 0.0</stand>
        <channel-parameters>0.2409973914255752 8.790544350688812e-05 3.429938117562817e-05 0.34918890363750527 0.3271160707452029 0.00027032198143761907 0.0001016857093792216</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236463301799516" sigma-channel="0.5500632755498612" sigma-noise="0.15443319089880647" total="0.571331332735488">
        <stand>2.700215920035047e-07 1.750813260060889e-05 0.0 0.00016558282436200664 2.8405190029224178e-08 0.0004964684645712073 5.124918186932924e-07 0.0</stand>
        <channel-parameters>0.27096183931869766 9.26365134067199e-05 0.37516602796520737 0.21046722291287223 0.21000778167582712 3.9011522480172244e-07 0.00010646945919338312</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0005094727819541435" sigma-channel="0.5356702924573647" sigma-noise="0.15308884479350324" total="0.5571167886395846">
        <stand>1.6477732133963258e-08 1.6244187037313205e-05 0.0 8.434196542767812e-05 0.00024366278413501165 0.00025295641275322535 0.0003589241917319956 0.0</stand>
        <channel-parameters>0.24165016509564377 8.580044666919104e-05 2.7434781424742142e-05 0.32595994947832263 0.34971113879301496 0.0002779079563591957 7.296281717867202e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.088480337221426e-05" sigma-channel="0.5725542561286365" sigma-noise="0.14934059247053816" total="0.5917102258367105">
        <stand>4.963699835879117e-08 4.999503380148193e-05 0.0 3.163193989296294e-06 1.941896227072347e-08 8.867437590291268e-06 1.0581695791578077e-06 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00028983728500089234 0.4096352342429319 0.2055044807376571 0.20815366609228625 7.854425406372108e-07 5.5003377392297554e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00048723538984443064" sigma-channel="0.5357402848549764" sigma-noise="0.15527535281058666" total="0.5577887820719134">
        <stand>3.189691947232849e-08 2.297431990716381e-05 0.0 0.000119289360653644 0.00017229553704429382 0.0002537354093156903 0.0003585709736343789 0.0</stand>
        <channel-parameters>0.2409973914255752 0.00012871311704902943 3.429938117562817e-05 0.34918890363750527 0.3271160707452029 0.0002703031043850316 7.191615628051164e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0004011793797902354" sigma-channel="0.5500633213518393" sigma-noise="0.15443319089880647" total="0.5713312777125884">
        <stand>2.700215920035047e-07 3.3753906858770735e-05 0.0 8.121139243527604e-05 0.0001722734862135465 0.00025279255957677294 0.00024418839681312766 0.0</stand>
        <channel-parameters>0.27096183931869766 0.00018114869642997227 0.37516602796520737 0.21046722291287223 0.21000778167582712 0.00018587928205296108 5.421658564532065e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00048707654627061877" sigma-channel="0.5356702970206951" sigma-noise="0.15308884479350324" total="0.5571167729964795">
        <stand>1.6477732133963258e-08 2.2976948851469084e-05 0.0 0.00011930815085257744 0.00017225543989187652 0.0002529765742201679 0.0003589040302650531 0.0</stand>
        <channel-parameters>0.24165016509564377 0.00012215235364689743 2.7434781424742142e-05 0.32595994947832263 0.34971113879301496 0.0002778923457310902 5.159117469099727e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00040134103291698136" sigma-channel="0.5725542665600324" sigma-noise="0.14934059247053816" total="0.5917103698518158">
        <stand>4.963699835879117e-08 3.3749468794265687e-05 0.0 8.120715120548582e-05 0.0001723190910604976 0.00025251741797984394 0.00024470814996871047 0.0</stand>
        <channel-parameters>0.2728685154617865 0.00019609337960417974 0.4096352342429319 0.2055044807376571 0.20815366609228625 0.00018163836384242876 0.00015664129046954418</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.0127433541032855" sigma-channel="1.2639643143229577" sigma-noise="0.15527535281058666" total="1.6270726241789975">
        <stand>8.832221788616839e-08 2.386442788597119e-05 1.007717277223307 5.743184568143127e-05 1.7798176697657218e-20 0.00021328370317146665 1.0449252125721334e-20 0.10077172772233069</stand>
        <channel-parameters>0.2409973914255751 0.7634686878748553 0.2359945807227868 0.2850809941167937 0.2670922341245811 1.3416876343916138e-20 0.8650657379504845</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.307382395674207" sigma-channel="1.0417539567184928" sigma-noise="0.15443319089880647" total="2.5363584992380446">
        <stand>3.922760557114699e-08 2.3861373654450037e-05 1.0077552436985708 5.7424495404515504e-05 1.4175268795111327e-20 2.073231096256835 1.4175268795111327e-20 0.1007755243698571</stand>
        <channel-parameters>0.2709618393186977 0.7529530797624803 0.26523410079437815 0.2976397520327588 0.29710998273994316 1.0790393077356016e-20 0.44461191570830166</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.0125064509986552" sigma-channel="1.0990047265962508" sigma-noise="0.15308884479350324" total="1.5021374427112193">
        <stand>9.734248627628942e-09 2.3858874082206396e-05 1.0074815576930236 5.7418479963958854e-05 1.940575394776819e-20 0.00017165455874032458 1.940575394776819e-20 0.10074815576930238</stand>
        <channel-parameters>0.2416501650956438 0.7460907031357109 0.2343971475942195 0.2661531548722483 0.2855737797679927 9.33536632301172e-21 0.620832780340144</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.3071561183299822" sigma-channel="1.6183848631100044" sigma-noise="0.14934059247053816" total="2.8221342158108835">
        <stand>8.71589003964418e-08 2.3867690321729908e-05 1.00768691653008 5.743969702016586e-05 7.516266063639025e-21 2.0730128073688108 2.1879432224104508e-20 0.10076869165300799</stand>
        <channel-parameters>0.2728685154617865 0.7976786340663821 0.28971055576626176 0.29053224728867105 0.2943587847865167 1.624034292072335e-20 1.285858797904833</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.0127433193860562" sigma-channel="1.2636018739208161" sigma-noise="0.15527535281058666" total="1.62679106277596">
        <stand>8.832221788616839e-08 2.3864427885971186e-05 1.0077172427890755 5.743184568143125e-05 1.0449252125721334e-20 0.0002127547673166969 1.0449252125721334e-20 0.10077172427890754</stand>
        <channel-parameters>0.2409973914255751 0.7632077714992119 0.2359945807227868 0.2850809941167937 0.2670922341245811 7.877004821266893e-21 0.8647664272846569</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.3065947741235373" sigma-channel="1.041498527271981" sigma-noise="0.15443319089880647" total="2.5355370722541024">
        <stand>3.922760557114699e-08 2.3861373654450037e-05 1.00742016663731 5.7424495404515504e-05 5.225803487604401e-22 2.0725190233332125 5.225803487604401e-22 0.10074201666373099</stand>
        <channel-parameters>0.2709618393186977 0.7526898320781809 0.26523410079437815 0.2976397520327588 0.29710998273994316 3.9779474090619244e-22 0.44445920911912673</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125064788109437" sigma-channel="1.0987111096734887" sigma-noise="0.15308884479350324" total="1.5019226566485686">
        <stand>9.734248627628942e-09 2.3858874082206396e-05 1.0074815854169183 5.7418479963958854e-05 1.940575394776819e-20 0.0001713600860193328 1.940575394776819e-20 0.10074815854169183</stand>
        <channel-parameters>0.2416501650956438 0.7458370654470039 0.2343971475942195 0.2661531548722483 0.2855737797679927 1.5025494367514102e-20 0.6206178080710086</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.3066601592203857" sigma-channel="1.6178951581539125" sigma-noise="0.14934059247053816" total="2.8214479342124923">
        <stand>8.71589003964418e-08 2.3867690321729908e-05 1.008021957942595 5.743969702016586e-05 7.516266063639025e-21 2.0722962471360735 7.516266063639025e-21 0.1008021957942595</stand>
        <channel-parameters>0.2728685154617865 0.7974015540706504 0.28971055576626176 0.29053224728867105 0.2943587847865167 5.579063346187412e-21 1.28541432643147</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.038230022499618" sigma-channel="3.499234565296485" sigma-noise="0.15527535281058666" total="4.63676553728719">
        <stand>8.83222178861684e-08 2.386442788597119e-05 3.0231517972351294 5.743184568143125e-05 2.0324369519260175e-20 0.0006393221736596303 2.0324369519260175e-20 0.3023151797235129</stand>
        <channel-parameters>0.24099739142557514 2.2901451472489227 0.2359945807227869 0.28508099411679366 0.26709223412458105 2.3631014463800683e-20 2.594897903185626</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359560821399" sigma-channel="2.6833932839454286" sigma-noise="0.15443319089880647" total="7.424935507931931">
        <stand>3.9227605571146986e-08 2.386137365445003e-05 3.022930648590635 5.74244954045155e-05 1.56774104628132e-21 6.218981215846882 1.56774104628132e-21 0.3022930648590636</stand>
        <channel-parameters>0.2709618393186977 2.258595991603141 0.2652341007943782 0.2976397520327587 0.2971099827399431 1.1933842227185772e-21 1.3336830405357298</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.037519375717513" sigma-channel="2.956780806199716" sigma-noise="0.15308884479350324" total="4.241758230754148">
        <stand>9.734248627628942e-09 2.3858874082206396e-05 3.022444700803416 5.7418479963958834e-05 2.5147101269593102e-20 0.0005146692034999819 2.5147101269593102e-20 0.30224447008034155</stand>
        <channel-parameters>0.24165016509564377 2.238018471718426 0.23439714759421962 0.2661531548722482 0.28557377976799264 1.9470906902281588e-20 1.8622833687512965</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972341016275" sigma-channel="4.57517288859691" sigma-noise="0.14934059247053816" total="8.297853199365722">
        <stand>8.715890039644182e-08 2.3867690321729908e-05 3.0233957964459917 5.743969702016585e-05 5.020244751094239e-22 6.218321861873695 1.1525411333013249e-20 0.3023395796445991</stand>
        <channel-parameters>0.2728685154617865 2.392758822203415 0.2897105557662617 0.290532247288671 0.2943587847865166 8.554912688470701e-21 3.8571319222411367</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.038229987783514" sigma-channel="3.498841846475567" sigma-noise="0.15527535281058666" total="4.636469148016195">
        <stand>8.83222178861684e-08 2.386442788597119e-05 3.023151762802017 5.743184568143125e-05 2.583606294821209e-20 0.0006387932378048604 3.1347756377164e-20 0.3023151762802017</stand>
        <channel-parameters>0.24099739142557514 2.289884230873278 0.2359945807227869 0.28508099411679366 0.26709223412458105 2.3631014463800683e-20 2.594598592519798</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.920571944073247" sigma-channel="2.683095813465602" sigma-noise="0.15443319089880647" total="7.424093802463812">
        <stand>3.9227605571146986e-08 2.3861373654450026e-05 3.0225955824170065 5.742449540451552e-05 1.56774104628132e-21 6.218269142923258 9.455645811622505e-21 0.30225955824170075</stand>
        <channel-parameters>0.2709618393186977 2.258332743918842 0.2652341007943782 0.2976397520327587 0.2971099827399431 7.197756640978079e-21 1.3335303339465547</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.037519403528897" sigma-channel="2.956453428726417" sigma-noise="0.15308884479350324" total="4.241530053818191">
        <stand>9.734248627628942e-09 2.3858874082206396e-05 3.02244472852641 5.741847996395885e-05 1.9635407840641187e-20 0.0005143747307789902 1.9635407840641187e-20 0.30224447285264094</stand>
        <channel-parameters>0.24165016509564377 2.2377648340297185 0.23439714759421962 0.2661531548722482 0.28557377976799264 1.9470906902281588e-20 1.8620683964821612</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920476377098869" sigma-channel="4.574653264833855" sigma-noise="0.14934059247053816" total="8.297153029322649">
        <stand>8.715890039644182e-08 2.3867690321729908e-05 3.023730826972032 5.743969702016585e-05 1.05213623827944e-20 6.217605301640956 5.020244751094239e-22 0.30237308269720325</stand>
        <channel-parameters>0.2728685154617865 2.3924817422076825 0.2897105557662617 0.290532247288671 0.2943587847865166 3.726353383791649e-22 3.8566874507677733</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.076460026684452" sigma-channel="6.940941861064333" sigma-noise="0.15527535281058666" total="9.226275023527082">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 6.046303577251813 5.743184568143125e-05 2.4802620430283605e-20 0.0012783798793918754 2.4113658751664618e-20 0.6046303577251813</stand>
        <channel-parameters>0.24099739142557514 4.580159836310021 0.23599458072278692 0.28508099411679366 0.26709223412458105 1.71389775231961e-20 5.189646151038337</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.842325304742076" sigma-channel="5.2762583326129775" sigma-noise="0.15443319089880647" total="14.814611754792018">
        <stand>3.922760557114699e-08 2.3861373654450033e-05 6.045693745721053 5.74244954045155e-05 3.13548209256264e-21 12.43760639523195 3.13548209256264e-21 0.6045693745721054</stand>
        <channel-parameters>0.2709618393186977 4.517060359364133 0.2652341007943782 0.29763975203275866 0.29710998273994305 2.3867684454371543e-21 2.667289727776872</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.075038764387649" sigma-channel="5.845604747941908" sigma-noise="0.15308884479350324" total="8.432118775988263">
        <stand>9.734248627628937e-09 2.385887408220639e-05 6.04488941546985 5.741847996395885e-05 2.6180543787521586e-20 0.001029191170639468 2.3424697073045627e-20 0.604488941546985</stand>
        <channel-parameters>0.24165016509564383 4.475910124592497 0.2343971475942196 0.26615315487224817 0.2855737797679926 1.9737631654367637e-20 3.724459251368025</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.841696697442774" sigma-channel="9.095918679722269" sigma-noise="0.14934059247053816" total="16.56353243437758">
        <stand>8.715890039644178e-08 2.3867690321729908e-05 6.046959126526451 5.743969702016585e-05 1.0019337907684977e-20 12.436285443631023 1.0040489502188477e-21 0.604695912652645</stand>
        <channel-parameters>0.2728685154617865 4.785379104408963 0.2897105557662617 0.29053224728867094 0.29435878478651656 7.452706767583298e-22 7.71404160874559</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.0764599919721425" sigma-channel="6.940545898273492" sigma-noise="0.15527535281058666" total="9.225977120894543">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 6.046303542822478 5.743184568143126e-05 2.4113658751664618e-20 0.0012778509435371055 2.4113658751664618e-20 0.6046303542822477</stand>
        <channel-parameters>0.24099739142557514 4.57989891993438 0.23599458072278692 0.28508099411679366 0.26709223412458105 1.6100251612699365e-20 5.189346840372511</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.841537704203732" sigma-channel="5.2759557663322285" sigma-noise="0.15443319089880647" total="14.81376808498226">
        <stand>3.922760557114699e-08 2.386137365445003e-05 6.04535871629423 5.742449540451552e-05 7.887904765341185e-21 12.436894322308332 3.13548209256264e-21 0.604535871629423</stand>
        <channel-parameters>0.2709618393186977 4.516797111679833 0.2652341007943782 0.29763975203275866 0.29710998273994305 2.3867684454371543e-21 2.6671370211876977</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.0750387921959765" sigma-channel="5.845273573563112" sigma-noise="0.15308884479350324" total="8.431889211255177">
        <stand>9.734248627628937e-09 2.3858874082206396e-05 6.0448894431898035 5.7418479963958834e-05 2.962535218061653e-20 0.0010288966979184763 2.7558467144759564e-20 0.6044889443189801</stand>
        <channel-parameters>0.24165016509564383 4.47565648690379 0.2343971475942196 0.26615315487224817 0.2855737797679926 1.867073264602344e-20 3.7242442790988903</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.841200717312026" sigma-channel="9.095395961360131" sigma-noise="0.14934059247053816" total="16.56283090547641">
        <stand>8.715890039644178e-08 2.3867690321729908e-05 6.047294120309598 5.743969702016585e-05 1.2027435808122673e-20 12.435568883398282 1.0040489502188477e-21 0.6047294120309599</stand>
        <channel-parameters>0.2728685154617865 4.785102024413232 0.2897105557662617 0.29053224728867094 0.29435878478651656 7.452706767583298e-22 7.713597137272226</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.127433365892658" sigma-channel="11.547617564100019" sigma-noise="0.15527535281058666" total="15.360224230866477">
        <stand>8.83222178861684e-08 2.386442788597119e-05 10.077172617272105 5.743184568143125e-05 2.2965389287299634e-21 0.002130456820368203 1.7224041965474727e-21 1.00771726172721</stand>
        <channel-parameters>0.2409973914255751 7.63351275505816 0.23599458072278692 0.2850809941167937 0.2670922341245811 3.0296172389488053e-21 8.649310481508621</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.070279621694336" sigma-channel="8.761192551711934" sigma-noise="0.15443319089880647" total="24.67833354101911">
        <stand>3.922760557114699e-08 2.3861373654450033e-05 10.07604452283783 5.742449540451548e-05 5.369337170650023e-21 20.72910663441205 5.189920066842994e-21 1.0076044522837828</stand>
        <channel-parameters>0.2709618393186977 7.528346183045455 0.26523410079437815 0.2976397520327587 0.2971099827399431 3.9506324973962445e-21 4.4454319774317295</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125064616246398" sigma-channel="9.718289660451392" sigma-noise="0.15308884479350324" total="14.035153137817964">
        <stand>9.734248627628939e-09 2.3858874082206396e-05 10.074815701693337 5.741847996395885e-05 5.7413473218249085e-22 0.001715220460158783 1.7224041965474727e-21 1.0074815701693336</stand>
        <channel-parameters>0.2416501650956438 7.4597656617579275 0.23439714759421962 0.2661531548722482 0.28557377976799264 4.4454125347674865e-22 6.207360428190331</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.069329184426664" sigma-channel="15.140360856241015" sigma-noise="0.14934059247053816" total="27.59432511385619">
        <stand>8.71589003964418e-08 2.3867690321729908e-05 10.078376919022155 5.743969702016586e-05 3.0728683267262343e-21 20.726903552640792 7.307742739827676e-22 1.0078376919022154</stand>
        <channel-parameters>0.2728685154617865 7.975539480683032 0.28971055576626176 0.290532247288671 0.2943587847865166 5.424283722521746e-22 12.856587857418198</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433331189343" sigma-channel="11.547220898798729" sigma-noise="0.15527535281058666" total="15.359926002378053">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 10.077172582851718 5.743184568143125e-05 4.0189431252774365e-21 0.0021299278845134328 1.1482694643649817e-21 1.0077172582851717</stand>
        <channel-parameters>0.2409973914255751 7.633251838682512 0.23599458072278692 0.2850809941167937 0.2670922341245811 8.656049254139445e-22 8.649011170842794</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.069492059582114" sigma-channel="8.760888864029914" sigma-noise="0.15443319089880647" total="24.677489483038116">
        <stand>3.922760557114699e-08 2.3861373654450033e-05 10.075709580520979 5.742449540451548e-05 3.2163319249656824e-21 20.728394561488425 3.3957490287727116e-21 1.007570958052098</stand>
        <channel-parameters>0.2709618393186977 7.528082935361155 0.26523410079437815 0.2976397520327587 0.2971099827399431 2.5848869141122846e-21 4.445279270842555</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125064644047484" sigma-channel="9.717957658830732" sigma-noise="0.15308884479350324" total="14.034923273725708">
        <stand>9.734248627628939e-09 2.3858874082206396e-05 10.074815729406085 5.741847996395885e-05 1.7224041965474727e-21 0.001714925987437791 5.167212589642418e-21 1.0074815729406081</stand>
        <channel-parameters>0.2416501650956438 7.459512024069218 0.23439714759421962 0.2661531548722482 0.28557377976799264 1.3336237604302459e-21 6.2071454559211965</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.068833165862277" sigma-channel="15.139837470512619" sigma-noise="0.14934059247053816" total="27.593623264814003">
        <stand>8.71589003964418e-08 2.386769032172991e-05 10.078711825704593 5.743969702016586e-05 1.914927159109155e-21 20.726186992408053 7.404459772348652e-22 1.0078711825704594</stand>
        <channel-parameters>0.2728685154617865 7.9752624006872965 0.28971055576626176 0.290532247288671 0.2943587847865166 5.496073417899899e-22 12.856143385944835</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127421788576745" sigma-channel="1.263966356787601" sigma-noise="0.15527535281058666" total="1.6270734793237713">
        <stand>8.832221788616839e-08 2.386442788597119e-05 1.0077161078101884 5.743184568143127e-05 3.1003275537854506e-21 0.00021328370317164617 2.538597576626495e-16 0.10077161078101883</stand>
        <channel-parameters>0.2409973914255751 0.763472069282413 0.2359945807227868 0.2850809941167937 0.26709223412458105 1.913737364635151e-16 0.8650657379504845</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.307382395614063" sigma-channel="1.0417514078209986" sigma-noise="0.15443319089880647" total="2.536357452280319">
        <stand>3.922760557114694e-08 2.3861373654450033e-05 1.0077552435622257 5.742449540451548e-05 1.5220429492632207e-20 2.0732310962568357 2.890592814099374e-20 0.10077552435622256</stand>
        <channel-parameters>0.2709618393186977 0.7529495532120335 0.26523410079437815 0.29763975203275883 0.29710998273994316 2.200355643447816e-20 0.44461191570830166</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.01250762641336" sigma-channel="1.0990073958967574" sigma-noise="0.15308884479350324" total="1.5021401879256135">
        <stand>9.734248627628934e-09 2.3858874082206396e-05 1.0074827272743876 5.7418479963958854e-05 1.2056829375832309e-20 0.0001716545587401451 2.539128651253763e-16 0.10074827272743875</stand>
        <channel-parameters>0.2416501650956438 0.7460946350567143 0.2343971475942195 0.26615315487224805 0.2855737797679927 1.9659405729993335e-16 0.620832780340144</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.307156118371101" sigma-channel="1.618383727857253" sigma-noise="0.14934059247053816" total="2.8221335648210903">
        <stand>8.71589003964418e-08 2.3867690321729915e-05 1.0076869166232914 5.7439697020165866e-05 7.181583080232742e-21 2.0730128073688108 2.190176825183236e-20 0.1007686916623291</stand>
        <channel-parameters>0.2728685154617865 0.7976763307855897 0.28971055576626176 0.29053224728867094 0.29435878478651656 1.6256922178634232e-20 1.2858587979048328</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.0127421441404454" sigma-channel="1.2635998315742918" sigma-noise="0.15527535281058666" total="1.6267887447555127">
        <stand>8.832221788616839e-08 2.386442788597119e-05 1.0077160733759571 5.743184568143126e-05 1.0449252125721334e-20 0.00021275476731687635 2.537506720635348e-16 0.1007716073375957</stand>
        <channel-parameters>0.2409973914255751 0.763204390091654 0.2359945807227868 0.2850809941167937 0.26709223412458105 1.912693012292639e-16 0.8647664272846569</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.3065947740633925" sigma-channel="1.0415010759089347" sigma-noise="0.15443319089880647" total="2.5355381190798942">
        <stand>3.922760557114694e-08 2.386137365445003e-05 1.0074201665009648 5.742449540451548e-05 1.4175268795111327e-20 2.0725190233332125 1.5253383368495513e-20 0.10074201665009645</stand>
        <channel-parameters>0.2709618393186977 0.7526933586286272 0.26523410079437815 0.29763975203275883 0.29710998273994316 1.1611062129430188e-20 0.44445920911912673</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.0125076542256481" sigma-channel="1.0987084405749157" sigma-noise="0.15308884479350324" total="1.501921496502496">
        <stand>9.734248627628934e-09 2.3858874082206396e-05 1.007482754998282 5.7418479963958854e-05 1.940575394776819e-20 0.0001713600860191534 2.5380785588286016e-16 0.1007482754998282</stand>
        <channel-parameters>0.2416501650956438 0.7458331335260003 0.2343971475942195 0.26615315487224805 0.2855737797679927 1.964956358664136e-16 0.6206178080710086</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.3066601592615266" sigma-channel="1.6178962933583059" sigma-noise="0.14934059247053816" total="2.821448585203425">
        <stand>8.71589003964418e-08 2.386769032172991e-05 1.0080219580358063 5.7439697020165866e-05 7.516266063639025e-21 2.0722962471360735 2.2236738582943958e-20 0.10080219580358063</stand>
        <channel-parameters>0.2728685154617865 0.7974038573514433 0.28971055576626176 0.29053224728867094 0.29435878478651656 1.6505556424703155e-20 1.2854143264314697</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.03822649676278" sigma-channel="3.499236778328288" sigma-noise="0.15527535281058666" total="4.6367648971699245">
        <stand>8.83222178861684e-08 2.386442788597119e-05 3.0231482889957744 5.743184568143127e-05 3.1347756377164e-20 0.0006393221736601686 7.614745508127983e-16 0.30231482889957745</stand>
        <channel-parameters>0.24099739142557514 2.29014852865648 0.2359945807227869 0.2850809941167937 0.267092234124581 5.740214917031376e-16 2.594897903185626</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.921359560640965" sigma-channel="2.6833903156697985" sigma-noise="0.15443319089880647" total="7.4249344350208055">
        <stand>3.9227605571146947e-08 2.3861373654450026e-05 3.0229306481816005 5.74244954045155e-05 1.56774104628132e-21 6.218981215846882 8.691506614388217e-20 0.30229306481816004</stand>
        <channel-parameters>0.2709618393186977 2.2585924650526943 0.26523410079437815 0.29763975203275883 0.29710998273994316 6.616084263321519e-20 1.33368304053573</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.0375229019616325" sigma-channel="2.9567837823131695" sigma-noise="0.15308884479350324" total="4.241762830438755">
        <stand>9.734248627628937e-09 2.3858874082206396e-05 3.022448209547507 5.741847996395885e-05 1.9635407840641187e-20 0.0005146692034994435 7.615956358278156e-16 0.3022448209547507</stand>
        <channel-parameters>0.24165016509564377 2.2380224036394294 0.23439714759421962 0.26615315487224805 0.2855737797679927 5.896928191078512e-16 1.8622833687512965</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972341139652" sigma-channel="4.57517168400997" sigma-noise="0.14934059247053816" total="8.297852535297682">
        <stand>8.715890039644182e-08 2.3867690321729915e-05 3.0233957967256253 5.743969702016586e-05 5.020244751094239e-22 6.218321861873695 5.481679610707631e-20 0.3023395796725625</stand>
        <channel-parameters>0.2728685154617865 2.392756518922623 0.28971055576626176 0.2905322472886709 0.2943587847865165 4.068860459795264e-20 3.8571319222411358</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.0382264620466755" sigma-channel="3.4988396334493963" sigma-noise="0.15527535281058666" total="4.6364651676107105">
        <stand>8.83222178861684e-08 2.386442788597119e-05 3.023148254562662 5.743184568143125e-05 2.583606294821209e-20 0.0006387932378053988 7.613512266723255e-16 0.30231482545626615</stand>
        <channel-parameters>0.24099739142557514 2.289880849465721 0.2359945807227869 0.2850809941167937 0.267092234124581 5.739159311824834e-16 2.594598592519798</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.9205719438928135" sigma-channel="2.6830987817256684" sigma-noise="0.15443319089880647" total="7.42409487503664">
        <stand>3.9227605571146947e-08 2.3861373654450026e-05 3.022595582007971 5.742449540451548e-05 1.2591127904185145e-20 6.218269142923259 9.005096874528185e-20 0.3022595582007972</stand>
        <channel-parameters>0.2709618393186977 2.2583362704692873 0.26523410079437815 0.29763975203275883 0.29710998273994316 6.854791517044237e-20 1.333530333946555</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.037522929773016" sigma-channel="2.9564504526229665" sigma-noise="0.15308884479350324" total="4.241530504677716">
        <stand>9.734248627628937e-09 2.3858874082206396e-05 3.0224482372705013 5.7418479963958834e-05 3.0658794698545013e-20 0.0005143747307784518 7.614680056768514e-16 0.3022448237270501</stand>
        <channel-parameters>0.24165016509564377 2.237760902108715 0.23439714759421962 0.26615315487224805 0.2855737797679927 5.89568258648627e-16 1.8620683964821612</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.92047637722227" sigma-channel="4.574654469418957" sigma-noise="0.14934059247053816" total="8.297153693576234">
        <stand>8.715890039644182e-08 2.3867690321729915e-05 3.0237308272516668 5.743969702016586e-05 5.020244751094239e-22 6.217605301640956 6.684507293287308e-20 0.30237308272516655</stand>
        <channel-parameters>0.2728685154617865 2.3924840454884753 0.28971055576626176 0.2905322472886709 0.2943587847865165 4.961676907979543e-20 3.8566874507677724</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.076452975210776" sigma-channel="6.94094409237395" sigma-noise="0.15527535281058666" total="9.226272058019923">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 6.046296560773104 5.743184568143126e-05 2.824742882337855e-20 0.0012783798793929524 1.5228833057852886e-15 0.6046296560773103</stand>
        <channel-parameters>0.24099739142557514 4.580163217717581 0.23599458072278692 0.2850809941167937 0.267092234124581 1.148005848954975e-15 5.189646151038338</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325304381212" sigma-channel="5.276255313496291" sigma-noise="0.15443319089880647" total="14.814610679189698">
        <stand>3.922760557114696e-08 2.3861373654450026e-05 6.045693744902984 5.742449540451548e-05 3.13548209256264e-21 12.437606395231954 1.8544534328292913e-19 0.6045693744902984</stand>
        <channel-parameters>0.2709618393186977 4.517056832813685 0.2652341007943781 0.2976397520327588 0.29710998273994316 1.4116333011463808e-19 2.667289727776873</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.075045816875888" sigma-channel="5.845607758567668" sigma-noise="0.15308884479350324" total="8.43212594418323">
        <stand>9.734248627628935e-09 2.3858874082206396e-05 6.044896432958033 5.741847996395885e-05 2.6869505466140573e-20 0.0010291911706383915 1.5231058404074825e-15 0.6044896432958031</stand>
        <channel-parameters>0.24165016509564383 4.475914056513502 0.2343971475942196 0.26615315487224805 0.2855737797679927 1.1793077545880934e-15 3.724459251368025</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.841696697689542" sigma-channel="9.095917467962328" sigma-noise="0.14934059247053816" total="16.563531769141846">
        <stand>8.715890039644178e-08 2.3867690321729915e-05 6.046959127085718 5.7439697020165866e-05 2.3050822666026497e-20 12.436285443631023 9.901477690837241e-20 0.6046959127085718</stand>
        <channel-parameters>0.2728685154617865 4.78537680112817 0.2897105557662618 0.29053224728867083 0.29435878478651645 7.349523126287167e-20 7.714041608745589</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.076452940498466" sigma-channel="6.940543666964626" sigma-noise="0.15527535281058666" total="9.225970798042106">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 6.0462965263437685 5.743184568143125e-05 2.5491582108902595e-20 0.0012778509435381828 1.522751369623833e-15 0.6046296526343767</stand>
        <channel-parameters>0.24099739142557514 4.57989553852682 0.23599458072278692 0.2850809941167937 0.267092234124581 1.1479048328601792e-15 5.189346840372511</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537703842866" sigma-channel="5.275958785446723" sigma-noise="0.15443319089880647" total="14.81376915990955">
        <stand>3.922760557114696e-08 2.3861373654450026e-05 6.045358715476159 5.742449540451548e-05 3.13548209256264e-21 12.436894322308333 1.917171484857285e-19 0.6045358715476159</stand>
        <channel-parameters>0.2709618393186977 4.516800638230278 0.2652341007943781 0.2976397520327588 0.29710998273994316 1.4593750719875457e-19 2.6671370211876977</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.075045844684215" sigma-channel="5.845270562938491" sigma-noise="0.15308884479350324" total="8.431892205393188">
        <stand>9.734248627628935e-09 2.385887408220639e-05 6.044896460677986 5.741847996395885e-05 3.238119889509249e-20 0.0010288966979173995 1.5229656367058835e-15 0.6044896460677984</stand>
        <channel-parameters>0.24165016509564383 4.475652554982788 0.2343971475942196 0.26615315487224805 0.2855737797679927 1.1792034652100276e-15 3.7242442790988903</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.841200717558817" sigma-channel="9.095397173119967" sigma-noise="0.14934059247053816" total="16.562831571114547">
        <stand>8.715890039644178e-08 2.3867690321729908e-05 6.047294120868866 5.7439697020165866e-05 1.0019337907684977e-20 12.435568883398282 1.2307137261084965e-19 0.6047294120868866</stand>
        <channel-parameters>0.2728685154617865 4.785104327694026 0.2897105557662618 0.29053224728867083 0.29435878478651645 9.13516070459238e-20 7.713597137272226</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421613436528" sigma-channel="11.547619799368096" sigma-noise="0.15527535281058666" total="15.360218162586424">
        <stand>8.83222178861684e-08 2.3864427885971186e-05 10.07716092314092 5.743184568143125e-05 1.7224041965474727e-21 0.002130456820369998 2.538075114020209e-15 1.007716092314092</stand>
        <channel-parameters>0.2409973914255751 7.6335161364657145 0.23599458072278692 0.2850809941167937 0.267092234124581 1.9132872500739357e-15 8.649310481508621</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.070279621092887" sigma-channel="8.761189521406322" sigma-noise="0.15443319089880647" total="24.67833246465135">
        <stand>3.9227605571146947e-08 2.386137365445003e-05 10.076044521474376 5.742449540451548e-05 2.4268966682147575e-21 20.72910663441205 2.985850680955795e-19 1.0076044521474379</stand>
        <channel-parameters>0.2709618393186977 7.528342656495009 0.2652341007943781 0.2976397520327588 0.29710998273994316 2.272867131021562e-19 4.44543197743173</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125076370393465" sigma-channel="9.718292678596915" sigma-noise="0.15308884479350324" total="14.035163707188124">
        <stand>9.734248627628935e-09 2.3858874082206396e-05 10.074827397506976 5.741847996395885e-05 4.0189431252774365e-21 0.0017152204601569882 2.538440837844609e-15 1.0074827397506976</stand>
        <channel-parameters>0.2416501650956438 7.459769593678929 0.23439714759421962 0.26615315487224805 0.2855737797679927 1.96546580294062e-15 6.207360428190331</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.069329184837947" sigma-channel="15.140359642934069" sigma-noise="0.14934059247053816" total="27.5943244484869">
        <stand>8.71589003964418e-08 2.386769032172991e-05 10.07837691995427 5.743969702016587e-05 1.1710470263717334e-21 20.72690355264079 2.0302716818392526e-19 1.0078376919954268</stand>
        <channel-parameters>0.2728685154617865 7.975537177402239 0.2897105557662618 0.2905322472886709 0.2943587847865165 1.5070001816124688e-19 12.856587857418198</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.127421578733216" sigma-channel="11.547218663530828" sigma-noise="0.15527535281058666" total="15.359916573079957">
        <stand>8.83222178861684e-08 2.386442788597119e-05 10.077160888720536 5.743184568143125e-05 0.0 0.0021299278845152273 2.537993586888239e-15 1.0077160888720533</stand>
        <channel-parameters>0.2409973914255751 7.633248457274957 0.23599458072278692 0.2850809941167937 0.267092234124581 1.913220598494679e-15 8.649011170842794</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.069492058980664" sigma-channel="8.760891894334973" sigma-noise="0.15443319089880647" total="24.67749055828099">
        <stand>3.9227605571146947e-08 2.386137365445003e-05 10.075709579157525 5.742449540451547e-05 2.713964034306003e-21 20.728394561488425 2.9084521748328217e-19 1.007570957915753</stand>
        <channel-parameters>0.2709618393186977 7.5280864619116 0.2652341007943781 0.2976397520327588 0.29710998273994316 2.2139504136923604e-19 4.445279270842555</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.125076398194551" sigma-channel="9.717954640685374" sigma-noise="0.15308884479350324" total="14.034929663596285">
        <stand>9.734248627628935e-09 2.3858874082206396e-05 10.074827425219723 5.741847996395885e-05 1.7224041965474727e-21 0.0017149259874359966 2.538355865904246e-15 1.007482742521972</stand>
        <channel-parameters>0.2416501650956438 7.4595080921482175 0.23439714759421962 0.26615315487224805 0.2855737797679927 1.9653946763400638e-15 6.2071454559211965</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.06883316627358" sigma-channel="15.139838683819608" sigma-noise="0.14934059247053816" total="27.593623930864972">
        <stand>8.71589003964418e-08 2.3867690321729918e-05 10.078711826636708 5.743969702016587e-05 4.292904632614027e-21 20.72618699240805 2.0730984043483784e-19 1.0078711826636704</stand>
        <channel-parameters>0.2728685154617865 7.97526470396809 0.2897105557662618 0.2905322472886709 0.2943587847865165 1.5387889708550254e-19 12.856143385944833</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.0493814894440456" sigma-channel="1.336218316736143" sigma-noise="0.15527535281058666" total="2.45143923327655">
        <stand>9.847113879258241e-08 3.374455638881658e-05 1.4250406229523986 8.12092443351696e-05 1.0809950589179636e-21 1.4659182280117482 0.00021328370317159358 0.14250406229523985</stand>
        <channel-parameters>0.2409973914255751 1.0795568772153126 0.33369886236982044 0.20157573279579533 0.1889234480382325 0.00016078057433840733 0.6117816557369467</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.5390255669950226" sigma-channel="1.682053214406704" sigma-noise="0.15443319089880647" total="3.049557911632686">
        <stand>7.764301113033636e-08 3.934365455246369e-09 0.0002839965959329183 9.468396676427128e-09 3.117551595750926e-20 1.4657297056099605 2.0732310962568357 2.8399659593291834e-05</stand>
        <channel-parameters>0.2709618393186977 0.00012210188064648795 4.3732934190247106e-05 0.3644860861689505 0.36388630793192794 1.5781696130181417 3.6641426981510055e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491145745829393" sigma-channel="1.2453684262320133" sigma-noise="0.15308884479350324" total="2.4027586751948333">
        <stand>1.3723328361921215e-07 3.3749411274594206e-05 1.425008734059729 8.122092804500388e-05 3.211881539773594e-22 1.465576375184547 0.0001716545587404515 0.14250087340597287</stand>
        <channel-parameters>0.2416501650956438 1.055378993899918 0.3315649224893144 0.18812785507278953 0.20191301646551427 0.00013290875543691 0.4388924953073042</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.5390711415429967" sigma-channel="1.642787248317899" sigma-noise="0.14934059247053816" total="3.0278597750906173">
        <stand>1.5223999852402724e-07 2.689694885196106e-09 5.485147566105468e-06 6.472987423571255e-09 2.899380397521579e-20 1.4661173767031503 2.0730128073688108 5.485147566105487e-07</stand>
        <channel-parameters>0.2728685154617865 9.045220931486119e-05 3.264802708297424e-05 0.355833903559348 0.36055369944737603 1.5387254351888842 7.2480248055955e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.04885211306989" sigma-channel="1.335816852098797" sigma-noise="0.15527535281058666" total="2.450777851779419">
        <stand>9.847113879258241e-08 3.374455638881657e-05 1.4248037005442413 8.12092443351696e-05 8.429919630853846e-21 1.4654107571931172 0.0002127547673168238 0.1424803700544241</stand>
        <channel-parameters>0.2409973914255751 1.0791799723326942 0.33369886236982044 0.20157573279579533 0.1889234480382325 0.00016038184434050568 0.6115698694778443</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.538152246731299" sigma-channel="1.6815446626079358" sigma-noise="0.15443319089880647" total="3.048550293235059">
        <stand>7.764301113033636e-08 3.934365455248025e-09 4.710450972136209e-05 9.468396676436926e-09 2.3826591385573373e-20 1.4652241204908074 2.072519023333212 4.710450972136213e-06</stand>
        <channel-parameters>0.2709618393186977 0.00012615496936009045 4.3732934190247106e-05 0.3644860861689505 0.36388630793192794 1.5776275741434862 3.662878797981996e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.048919142616045" sigma-channel="1.245008680265313" sigma-noise="0.15308884479350324" total="2.4024055572102423">
        <stand>1.3723328361921215e-07 3.3749411274594206e-05 1.4252456013305674 8.122092804500388e-05 7.027736417958523e-21 1.465070422036107 0.0001713600860194597 0.14252456013305673</stand>
        <channel-parameters>0.2416501650956438 1.055017485011767 0.3315649224893144 0.18812785507278953 0.20191301646551427 0.00013268075098923132 0.43874097878207396</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.5381945013417884" sigma-channel="1.642289072658407" sigma-noise="0.14934059247053816" total="3.026854363423247">
        <stand>1.5223999852402724e-07 2.689694885196106e-09 0.00023146964955688044 6.4729874235663546e-09 2.1644879403279904e-20 1.465612341867191 2.0722962471360735 2.3146964955688035e-05</stand>
        <channel-parameters>0.2728685154617865 8.93003752745265e-05 3.264802708297424e-05 0.355833903559348 0.36055369944737603 1.5381935574059593 7.245528071652579e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.147615078695128" sigma-channel="3.754999308067236" sigma-noise="0.15527535281058666" total="7.205366152706993">
        <stand>9.84711387925824e-08 3.374455638881658e-05 4.274884942599889 8.12092443351696e-05 1.880378853905376e-20 4.397247213216614 0.0006393221736600109 0.42748849425998875</stand>
        <channel-parameters>0.24099739142557514 3.23829372676332 0.3336988623698205 0.2015757327957953 0.18892344803823244 0.0004819429930173203 1.8351331809517373</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203373282292" sigma-channel="4.76960433231532" sigma-noise="0.15443319089880647" total="8.987743260712826">
        <stand>7.764301113033635e-08 3.934365455245425e-09 0.0006150938529293137 9.46839667642885e-09 1.6362839867200988e-20 4.39668353171073 6.218981215846882 6.150938529293136e-05</stand>
        <channel-parameters>0.2709618393186977 0.0003703587306530663 4.37329341902471e-05 0.36448608616895056 0.3638863079319279 4.733966800179769 0.0001099116419428401</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.147148244802597" sigma-channel="3.4640823008902166" sigma-noise="0.15308884479350324" total="7.057671990488132">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 4.275263073298281 8.122092804500387e-05 9.63564461932078e-22 4.3962231724052 0.0005146692035003628 0.4275263073298279</stand>
        <channel-parameters>0.24165016509564377 3.165775472811603 0.33156492248931435 0.18812785507278953 0.20191301646551427 0.00039849826186305127 1.3165259693966826</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.61633677697945" sigma-channel="4.651370504369106" sigma-noise="0.14934059247053816" total="8.925588836701145">
        <stand>1.5223999852402724e-07 2.689694885199715e-09 0.0002205032041013849 6.472987423571178e-09 3.186447763612825e-20 4.397847095273492 6.218321861873695 2.2050320410138485e-05</stand>
        <channel-parameters>0.2728685154617865 0.0002702047939042489 3.264802708297424e-05 0.3558339035593481 0.36055369944737603 4.615644427783727 0.00021741577682843582</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.147085707726865" sigma-channel="3.7545707638417634" sigma-noise="0.15527535281058666" total="7.204691162987187">
        <stand>9.84711387925824e-08 3.374455638881658e-05 4.274648027890032 8.12092443351696e-05 3.2429851767538905e-21 4.396739742397982 0.000638793237805241 0.4274648027890032</stand>
        <channel-parameters>0.24099739142557514 3.2379168218807006 0.3336988623698205 0.2015757327957953 0.18892344803823244 0.00048154426301941856 1.8349213946926355</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.615330053018221" sigma-channel="4.769066344221793" sigma-noise="0.15443319089880647" total="8.986717711291632">
        <stand>7.764301113033635e-08 3.934365455246666e-09 0.00037820946403352765 9.468396676436198e-09 2.7386226725104817e-20 4.396177946591574 6.218269142923259 3.7820946403352754e-05</stand>
        <channel-parameters>0.2709618393186977 0.0003744118193666688 4.37329341902471e-05 0.36448608616895056 0.3638863079319279 4.733424761305114 0.00010989900294114997</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.146952807427536" sigma-channel="3.4636943395718363" sigma-noise="0.15308884479350324" total="7.05731134987847">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 4.275499932872609 8.122092804500387e-05 1.0059822395971746e-20 4.3957172192567615 0.0005143747307793709 0.42754999328726084</stand>
        <channel-parameters>0.24165016509564377 3.1654139639234513 0.33156492248931435 0.18812785507278953 0.20191301646551427 0.0003982702574153726 1.316374452871452</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.615460136777037" sigma-channel="4.650842712211073" sigma-noise="0.14934059247053816" total="8.924565739638341">
        <stand>1.5223999852402724e-07 2.689694885198473e-09 0.00045745030187093985 6.472987423563828e-09 4.2887864494032064e-20 4.3973420604375315 6.2176053016409565 4.574503018709398e-05</stand>
        <channel-parameters>0.2728685154617865 0.0002690529598639142 3.264802708297424e-05 0.3558339035593481 0.36055369944737603 4.615112550000802 0.00021739080948900656</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.29496546080194" sigma-channel="7.460534989877968" sigma-noise="0.15527535281058666" total="14.382276191642843">
        <stand>9.847113879258238e-08 3.374455638881658e-05 8.549651414853596 8.120924433516957e-05 4.537416504396044e-21 8.794240691023912 0.0012783798793926367 0.8549651414853595</stand>
        <channel-parameters>0.24099739142557514 6.47639900108533 0.3336988623698205 0.2015757327957953 0.18892344803823244 0.0009636866210356897 3.6701604687739238</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.231970085036878" sigma-channel="9.485532089375557" sigma-noise="0.15443319089880647" total="17.944695074045782">
        <stand>7.764301113033635e-08 3.934365455245871e-09 0.0011117325218210597 9.468396676435108e-09 3.2725679734401976e-20 8.793114270861883 12.437606395231953 0.00011117325218210595</stand>
        <channel-parameters>0.2709618393186977 0.000742744005662934 4.37329341902471e-05 0.3644860861689505 0.36388630793192783 9.46766258092221 0.00021981696438483513</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.294198770725975" sigma-channel="6.874831180196667" sigma-noise="0.15308884479350324" total="14.086662605625385">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 8.550644589371954 8.122092804500387e-05 1.927128923864156e-21 8.792193368236182 0.0010291911706402294 0.8550644589371952</stand>
        <channel-parameters>0.24165016509564383 6.33137019117913 0.33156492248931435 0.18812785507278953 0.20191301646551427 0.0007968825215022631 2.6329761805307497</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235232461646" sigma-channel="9.248938238175722" sigma-noise="0.14934059247053816" total="17.82094698166162">
        <stand>1.5223999852402721e-07 2.689694885196436e-09 0.0005594929501158723 6.472987423563714e-09 3.0658794698545013e-20 8.795441673129003 12.436285443631022 5.5949295011587224e-05</stand>
        <channel-parameters>0.2728685154617865 0.0005398336707883305 3.264802708297424e-05 0.35583390355934813 0.36055369944737603 9.231022916675991 0.0004348190699871571</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.294436108082078" sigma-channel="7.460103616533302" sigma-noise="0.15527535281058666" total="14.381599897797049">
        <stand>9.847113879258238e-08 3.374455638881657e-05 8.549414526126244 8.120924433516957e-05 1.7509357211411606e-20 8.793733220205278 0.001277850943537867 0.8549414526126242</stand>
        <channel-parameters>0.24099739142557514 6.47602209620271 0.3336988623698205 0.2015757327957953 0.18892344803823244 0.0009632878910377882 3.669948682514822</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231096764774438" sigma-channel="9.484991072007883" sigma-noise="0.15443319089880647" total="17.943667794083872">
        <stand>7.764301113033635e-08 3.934365455247112e-09 0.0008748741121046232 9.468396676442457e-09 3.2725679734401976e-20 8.792608685742726 12.43689432230833 8.748741121046231e-05</stand>
        <channel-parameters>0.2709618393186977 0.0007467970943765363 4.37329341902471e-05 0.3644860861689505 0.36388630793192783 9.467120542047555 0.00021980432538314503</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.29400331510301" sigma-channel="6.8744402199369326" sigma-noise="0.15308884479350324" total="14.086301219399312">
        <stand>1.3723328361921212e-07 3.3749411274594206e-05 8.550881422969825 8.122092804500387e-05 9.096257934039667e-21 8.79168741508774 0.0010288966979192377 0.8550881422969824</stand>
        <channel-parameters>0.24165016509564383 6.331008682290979 0.33156492248931435 0.18812785507278953 0.20191301646551427 0.0007966545170545844 2.6328246640055197</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231358592257983" sigma-channel="9.24840739063829" sigma-noise="0.14934059247053816" total="17.81992217832961">
        <stand>1.5223999852402721e-07 2.6896948851976778e-09 0.0007964140618287774 6.472987423563714e-09 3.0658794698545013e-20 8.794936638293045 12.435568883398282 7.964140618287773e-05</stand>
        <channel-parameters>0.2728685154617865 0.0005386818367479956 3.264802708297424e-05 0.35583390355934813 0.36055369944737603 9.230491038893067 0.00043479410264772784</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.491432628096533" sigma-channel="12.4164998803305" sigma-noise="0.15527535281058666" total="23.960225183943013">
        <stand>9.84711387925824e-08 3.374455638881658e-05 14.24934003105052 8.120924433516957e-05 1.8831787419120518e-22 14.656898661433644 0.0021304568203694718 1.424934003105052</stand>
        <channel-parameters>0.2409973914255751 10.793872700181346 0.3336988623698205 0.20157573279579533 0.18892344803823247 0.0016060114583935161 6.1168635192035055</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325701142688" sigma-channel="15.789985288214506" sigma-noise="0.15443319089880647" total="29.89670579874946">
        <stand>7.764301113033635e-08 3.9343654552473324e-09 0.0017739039407148102 9.468396676426151e-09 8.037886250554873e-21 14.655021923063423 20.72910663441205 0.00017739039407148102</stand>
        <channel-parameters>0.2709618393186977 0.0012392577056760906 4.37329341902471e-05 0.36448608616895056 0.36388630793192794 15.779256955245469 0.0003663573943074951</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490266150985324" sigma-channel="11.438938661421725" sigma-noise="0.15308884479350324" total="23.46750435884446">
        <stand>1.3723328361921212e-07 3.374941127459419e-05 14.251153290941735 8.122092804500388e-05 2.8738274771903124e-22 14.653486962677489 0.001715220460160052 1.4251153290941736</stand>
        <channel-parameters>0.2416501650956438 10.552163149002503 0.3315649224893144 0.18812785507278953 0.20191301646551427 0.001328061534354546 4.388243128709506</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.386766506872988" sigma-channel="15.395616917442611" sigma-noise="0.14934059247053816" total="29.690659079173244">
        <stand>1.5223999852402721e-07 2.6896948851963195e-09 0.0010114927546637103 6.472987423572748e-09 5.7413473218249085e-22 14.658901110269689 20.726903552640792 0.00010114927546637098</stand>
        <channel-parameters>0.2728685154617865 0.000899338839967106 3.264802708297424e-05 0.3558339035593481 0.360553699447376 15.38486090186568 0.0007246901275321186</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.490903318635514" sigma-channel="12.416067896155646" sigma-noise="0.15527535281058666" total="23.959548644555166">
        <stand>9.84711387925824e-08 3.374455638881658e-05 14.249103203915881 8.120924433516957e-05 1.8211536884475128e-21 14.65639119061501 0.0021299278845147017 1.4249103203915878</stand>
        <channel-parameters>0.2409973914255751 10.793495795298723 0.3336988623698205 0.20157573279579533 0.18892344803823247 0.0016056127283956142 6.116651732944404</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.385452380884285" sigma-channel="15.789443617953216" sigma-noise="0.15443319089880647" total="29.89567814847354">
        <stand>7.764301113033635e-08 3.934365455246848e-09 0.001537107115827995 9.468396676423473e-09 5.7413473218249085e-22 14.654516337944264 20.728394561488425 0.0001537107115827995</stand>
        <channel-parameters>0.2709618393186977 0.0012433107943896932 4.37329341902471e-05 0.36448608616895056 0.36388630793192794 15.778714916370811 0.0003663447553058052</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.4900706521052" sigma-channel="11.438547052338963" sigma-noise="0.15308884479350324" total="23.467142778600795">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 14.251390062961232 8.122092804500388e-05 7.718089279980079e-22 14.65298100952905 0.00171492598743906 1.425139006296123</stand>
        <channel-parameters>0.2416501650956438 10.551801640114352 0.3315649224893144 0.18812785507278953 0.20191301646551427 0.001327833529906867 4.388091612184275</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.38588986666654" sigma-channel="15.395085411195943" sigma-noise="0.14934059247053816" total="29.689633910728848">
        <stand>1.5223999852402721e-07 2.6896948851961255e-09 0.00124835226524404 6.472987423574852e-09 4.0189431252774365e-21 14.658396075433728 20.72618699240805 0.000124835226524404</stand>
        <channel-parameters>0.2728685154617865 0.0008981870059267712 3.264802708297424e-05 0.3558339035593481 0.360553699447376 15.384329024082753 0.0007246651601926894</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.0492151047110934" sigma-channel="1.3362155848324169" sigma-noise="0.15527535281058666" total="2.451298649637695">
        <stand>9.847113879258241e-08 3.374455638881658e-05 1.4248037005442413 8.120924433516957e-05 1.047844945597368e-21 1.465918228011748 0.00021328370317133972 0.1424803700544241</stand>
        <channel-parameters>0.2409973914255751 1.0795534958077548 0.33369886236982044 0.20157573279579533 0.1889234480382325 0.00016078057433821595 0.6117816557369465</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.5390255513946314" sigma-channel="1.6820532146663967" sigma-noise="0.15443319089880647" total="3.0495578987872256">
        <stand>7.764301113033638e-08 3.9343654552539424e-09 4.710450972166002e-05 9.46839667642822e-09 2.3826591385573373e-20 1.4657297056099607 2.0732310962568357 4.710450972165999e-06</stand>
        <channel-parameters>0.2709618393186977 0.00012562843109326815 4.373293419032555e-05 0.3644860861689505 0.36388630793192794 1.5781696130181417 3.664142698149409e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.0492809526888927" sigma-channel="1.245371758313447" sigma-noise="0.15308884479350324" total="2.402902293864324">
        <stand>1.3723328361921215e-07 3.3749411274594186e-05 1.4252456013305674 8.12209280450039e-05 7.636955604112029e-21 1.4655763751845472 0.0001716545587401976 0.14252456013305673</stand>
        <channel-parameters>0.2416501650956438 1.0553829258209213 0.3315649224893144 0.18812785507278953 0.20191301646551427 0.00013290875543671337 0.43889249530730434</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.539071152193268" sigma-channel="1.6427872481926946" sigma-noise="0.14934059247053816" total="3.02785978395368">
        <stand>1.5223999852402724e-07 2.6896948851958766e-09 0.00023146964955693148 6.472987423576326e-09 2.1644879403279904e-20 1.4661173767031506 2.0730128073688108 2.314696495569314e-05</stand>
        <channel-parameters>0.2728685154617865 8.814892852235611e-05 3.2648027082988924e-05 0.355833903559348 0.36055369944737603 1.5387254351888842 7.248024805622389e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.0490185272785473" sigma-channel="1.335819583872464" sigma-noise="0.15527535281058666" total="2.450918464775685">
        <stand>9.847113879258241e-08 3.374455638881658e-05 1.4250406229523986 8.120924433516957e-05 1.047844945597368e-21 1.465410757193117 0.00021275476731657004 0.14250406229523985</stand>
        <channel-parameters>0.2409973914255751 1.0791833537402522 0.33369886236982044 0.20157573279579533 0.1889234480382325 0.00016038184434031438 0.6115698694778443</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.538152262337058" sigma-channel="1.6815446623470602" sigma-noise="0.15443319089880647" total="3.048550306084156">
        <stand>7.764301113033638e-08 3.9343654552539424e-09 0.00028399659593321625 9.46839667642822e-09 3.117551595750926e-20 1.4652241204908074 2.072519023333212 2.8399659593321622e-05</stand>
        <channel-parameters>0.2709618393186977 0.00012262841891375542 4.373293419032555e-05 0.3644860861689505 0.36388630793192794 1.5776275741434862 3.662878797980403e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527351276906" sigma-channel="1.245005348366271" sigma-noise="0.15308884479350324" total="2.4022619094416044">
        <stand>1.3723328361921215e-07 3.37494112745942e-05 1.425008734059729 8.122092804500388e-05 7.060893539759737e-21 1.465070422036107 0.0001713600860192059 0.14250087340597287</stand>
        <channel-parameters>0.2416501650956438 1.0550135530907634 0.3315649224893144 0.18812785507278953 0.20191301646551427 0.00013268075098903483 0.43874097878207413</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.5381944906878386" sigma-channel="1.6422890727852641" sigma-noise="0.14934059247053816" total="3.026854354558117">
        <stand>1.5223999852402724e-07 2.6896948851958766e-09 5.48514756605439e-06 6.472987423571426e-09 2.899380397521579e-20 1.465612341867191 2.0722962471360735 5.485147566054407e-07</stand>
        <channel-parameters>0.2728685154617865 9.160365606711244e-05 3.2648027082988924e-05 0.355833903559348 0.36055369944737603 1.5381935574059593 7.24552807167945e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.147448689543926" sigma-channel="3.754996391957665" sigma-noise="0.15527535281058666" total="7.2052226703538365">
        <stand>9.84711387925824e-08 3.3744556388816585e-05 4.274648027890032 8.120924433516956e-05 1.4166921694695928e-20 4.3972472132166125 0.0006393221736592493 0.4274648027890032</stand>
        <channel-parameters>0.24099739142557514 3.238290345355761 0.3336988623698205 0.2015757327957953 0.18892344803823244 0.0004819429930167463 1.8351331809517368</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203357680618" sigma-channel="4.76960433259046" sigma-noise="0.15443319089880647" total="8.987743247637997">
        <stand>7.764301113033639e-08 3.9343654552532435e-09 0.0003782094640344215 9.468396676424773e-09 2.7386226725104817e-20 4.39668353171073 6.218981215846882 3.782094640344214e-05</stand>
        <channel-parameters>0.2709618393186977 0.0003738852811002917 4.3732934190325534e-05 0.36448608616895056 0.3638863079319279 4.733966800179769 0.00010991164194279223</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147314627295918" sigma-channel="3.4640858942171837" sigma-noise="0.15308884479350324" total="7.057818671790955">
        <stand>1.3723328361921212e-07 3.3749411274594186e-05 4.275499932872609 8.12209280450039e-05 1.0159293761375385e-20 4.396223172405202 0.0005146692034996011 0.42754999328726084</stand>
        <channel-parameters>0.24165016509564377 3.1657794047326067 0.33156492248931435 0.18812785507278953 0.20191301646551427 0.0003984982618624616 1.3165259693966826</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.616336787630601" sigma-channel="4.651370504235874" sigma-noise="0.14934059247053816" total="8.925588845720497">
        <stand>1.5223999852402724e-07 2.689694885194059e-09 0.0004574503018710932 6.472987423586392e-09 4.2887864494032064e-20 4.397847095273492 6.218321861873695 4.5745030187109306e-05</stand>
        <channel-parameters>0.2728685154617865 0.0002679015131118247 3.2648027082988924e-05 0.3558339035593481 0.36055369944737603 4.615644427783727 0.00021741577682924228</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252106702982" sigma-channel="3.7545736799455116" sigma-noise="0.15527535281058666" total="7.204834655749866">
        <stand>9.84711387925824e-08 3.3744556388816585e-05 4.274884942599889 8.120924433516956e-05 3.1435348367921044e-21 4.396739742397982 0.0006387932378044796 0.42748849425998875</stand>
        <channel-parameters>0.24099739142557514 3.2379202032882586 0.3336988623698205 0.2015757327957953 0.18892344803823244 0.00048154426301884464 1.8349213946926346</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615330068621684" sigma-channel="4.769066343946232" sigma-noise="0.15443319089880647" total="8.986717724367747">
        <stand>7.764301113033639e-08 3.9343654552532435e-09 0.0006150938529302075 9.468396676424773e-09 1.6362839867200988e-20 4.396177946591575 6.218269142923259 6.150938529302075e-05</stand>
        <channel-parameters>0.2709618393186977 0.000370885268920779 4.3732934190325534e-05 0.36448608616895056 0.3638863079319279 4.733424761305114 0.00010989900294110213</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786415140402" sigma-channel="3.4636907462535023" sigma-noise="0.15308884479350324" total="7.057164658234704">
        <stand>1.3723328361921212e-07 3.3749411274594186e-05 4.275263073298281 8.122092804500388e-05 1.0159293761375385e-20 4.395717219256762 0.0005143747307786095 0.4275263073298279</stand>
        <channel-parameters>0.24165016509564377 3.1654100320024483 0.33156492248931435 0.18812785507278953 0.20191301646551427 0.000398270257414783 1.316374452871452</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.615460126124661" sigma-channel="4.65084271234489" sigma-noise="0.14934059247053816" total="8.92456573061825">
        <stand>1.5223999852402724e-07 2.689694885195301e-09 0.00022050320410153817 6.472987423571694e-09 3.186447763612825e-20 4.3973420604375315 6.2176053016409565 2.205032041015381e-05</stand>
        <channel-parameters>0.2728685154617865 0.00027135624065658103 3.2648027082988924e-05 0.3558339035593481 0.36055369944737603 4.615112550000802 0.00021739080948981286</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.294799087442758" sigma-channel="7.4605320545196925" sigma-noise="0.15527535281058666" total="14.382132441758753">
        <stand>9.847113879258238e-08 3.374455638881658e-05 8.549414526126244 8.120924433516957e-05 6.287069673584209e-21 8.79424069102391 0.0012783798793911138 0.8549414526126242</stand>
        <channel-parameters>0.24099739142557514 6.476395619677772 0.3336988623698205 0.2015757327957953 0.18892344803823244 0.0009636866210345418 3.6701604687739233</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.231970069436471" sigma-channel="9.48553208965235" sigma-noise="0.15443319089880647" total="17.94469506095002">
        <stand>7.764301113033639e-08 3.9343654552528175e-09 0.000874874112106411 9.468396676426955e-09 3.2725679734401976e-20 8.793114270861885 12.437606395231953 8.748741121064107e-05</stand>
        <channel-parameters>0.2709618393186977 0.0007462705561108271 4.373293419032553e-05 0.3644860861689505 0.36388630793192783 9.46766258092221 0.0002198169643847394</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294365137420233" sigma-channel="6.874834801296292" sigma-noise="0.15308884479350324" total="14.086809570365066">
        <stand>1.3723328361921212e-07 3.374941127459419e-05 8.550881422969825 8.12209280450039e-05 1.728186193056879e-21 8.792193368236184 0.0010291911706387063 0.8550881422969824</stand>
        <channel-parameters>0.24165016509564383 6.331374123100134 0.33156492248931435 0.18812785507278953 0.20191301646551427 0.0007968825215010838 2.6329761805307497</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235243111935" sigma-channel="9.248938238041573" sigma-noise="0.14934059247053816" total="17.820946990695198">
        <stand>1.5223999852402721e-07 2.689694885193817e-09 0.0007964140618290841 6.4729874235794455e-09 3.0658794698545013e-20 8.795441673129003 12.436285443631022 7.96414061829084e-05</stand>
        <channel-parameters>0.2728685154617865 0.0005375303899960276 3.2648027082988924e-05 0.35583390355934813 0.36055369944737603 9.231022916675991 0.00043481906998876985</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.294602486353178" sigma-channel="7.460106551890852" sigma-noise="0.15527535281058666" total="14.381743652916256">
        <stand>9.847113879258238e-08 3.3744556388816585e-05 8.549651414853596 8.120924433516957e-05 6.287069673584209e-21 8.793733220205278 0.0012778509435363442 0.8549651414853595</stand>
        <channel-parameters>0.24099739142557514 6.4760254776102695 0.3336988623698205 0.2015757327957953 0.18892344803823244 0.0009632878910366403 3.6699486825148213</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.231096780375742" sigma-channel="9.484991071730878" sigma-noise="0.15443319089880647" total="17.94366780718028">
        <stand>7.764301113033639e-08 3.934365455254058e-09 0.0011117325218228476 9.468396676426955e-09 3.2725679734401976e-20 8.792608685742726 12.43689432230833 0.0001111732521822847</stand>
        <channel-parameters>0.2709618393186977 0.0007432705439313144 4.373293419032553e-05 0.3644860861689505 0.36388630793192783 9.467120542047555 0.00021980432538304932</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.293836943512384" sigma-channel="6.8744365988384795" sigma-noise="0.15308884479350324" total="14.086154249457872">
        <stand>1.3723328361921212e-07 3.37494112745942e-05 8.550644589371954 8.122092804500388e-05 1.728186193056879e-21 8.791687415087743 0.0010288966979177146 0.8550644589371952</stand>
        <channel-parameters>0.24165016509564383 6.331004750369974 0.33156492248931435 0.18812785507278953 0.20191301646551427 0.0007966545170534051 2.6328246640055197</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.231358581607083" sigma-channel="9.248407390772732" sigma-noise="0.14934059247053816" total="17.81992216929566">
        <stand>1.5223999852402721e-07 2.689694885193817e-09 0.000559492950116179 6.4729874235794455e-09 3.0658794698545013e-20 8.794936638293047 12.435568883398282 5.5949295011617886e-05</stand>
        <channel-parameters>0.2728685154617865 0.0005409851175407837 3.2648027082988924e-05 0.35583390355934813 0.36055369944737603 9.230491038893067 0.0004347941026493405</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.491266297013457" sigma-channel="12.416496940816005" sigma-noise="0.15527535281058666" total="23.96008140995358">
        <stand>9.84711387925824e-08 3.374455638881658e-05 14.249103203915881 8.12092443351696e-05 1.6860301821428446e-21 14.656898661433644 0.002130456820366934 1.4249103203915878</stand>
        <channel-parameters>0.2409973914255751 10.793869318773785 0.3336988623698205 0.20157573279579533 0.18892344803823247 0.0016060114583916027 6.1168635192035055</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.386325685546154" sigma-channel="15.789985288491676" sigma-noise="0.15443319089880647" total="29.89670578565229">
        <stand>7.764301113033638e-08 3.934365455252798e-09 0.0015371071158309746 9.468396676429596e-09 5.7413473218249085e-22 14.655021923063419 20.72910663441205 0.00015371071158309745</stand>
        <channel-parameters>0.2709618393186977 0.0012427842561248744 4.3732934190325534e-05 0.36448608616895056 0.36388630793192794 15.779256955245469 0.0003663573943073357</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.490432475402105" sigma-channel="11.438942288530347" sigma-noise="0.15308884479350324" total="23.46765135039596">
        <stand>1.3723328361921212e-07 3.374941127459419e-05 14.251390062961232 8.122092804500388e-05 1.407758459226514e-21 14.653486962677494 0.0017152204601575136 1.425139006296123</stand>
        <channel-parameters>0.2416501650956438 10.552167080923503 0.3315649224893144 0.18812785507278953 0.20191301646551427 0.0013280615343525804 4.388243128709507</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.386766517520634" sigma-channel="15.395616917308235" sigma-noise="0.14934059247053816" total="29.690659088207756">
        <stand>1.5223999852402721e-07 2.6896948851966752e-09 0.0012483522652445508 6.472987423574087e-09 4.0189431252774365e-21 14.658901110269689 20.726903552640792 0.0001248352265244551</stand>
        <channel-parameters>0.2728685154617865 0.0008970355591749647 3.2648027082988924e-05 0.3558339035593481 0.360553699447376 15.38486090186568 0.0007246901275348067</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.491069652664972" sigma-channel="12.416070835669988" sigma-noise="0.15527535281058666" total="23.95969242168882">
        <stand>9.84711387925824e-08 3.3744556388816585e-05 14.24934003105052 8.12092443351696e-05 1.920253604378426e-21 14.656391190615006 0.002129927884512164 1.424934003105052</stand>
        <channel-parameters>0.2409973914255751 10.793499176706282 0.3336988623698205 0.20157573279579533 0.18892344803823247 0.001605612728393701 6.116651732944401</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.38545239648135" sigma-channel="15.789443617675918" sigma-noise="0.15443319089880647" total="29.895678161571094">
        <stand>7.764301113033638e-08 3.934365455252668e-09 0.00177390394071779 9.468396676430746e-09 8.037886250554873e-21 14.654516337944264 20.728394561488425 0.000177390394071779</stand>
        <channel-parameters>0.2709618393186977 0.0012397842439453616 4.3732934190325534e-05 0.36448608616895056 0.36388630793192794 15.778714916370811 0.0003663447553056456</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.489904324751368" sigma-channel="11.438543425230627" sigma-noise="0.15308884479350324" total="23.46699578392496">
        <stand>1.3723328361921212e-07 3.374941127459419e-05 14.251153290941735 8.12209280450039e-05 3.491975467650465e-22 14.652981009529055 0.001714925987436522 1.4251153290941736</stand>
        <channel-parameters>0.2416501650956438 10.551797708193346 0.3315649224893144 0.18812785507278953 0.20191301646551427 0.0013278335299049015 4.388091612184277</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.385889856018526" sigma-channel="15.395085411330495" sigma-noise="0.14934059247053816" total="29.68963390169412">
        <stand>1.5223999852402721e-07 2.6896948851962227e-09 0.001011492754664221 6.472987423574661e-09 5.7413473218249085e-22 14.658396075433727 20.72618699240805 0.0001011492754664221</stand>
        <channel-parameters>0.2728685154617865 0.0009004902867197209 3.2648027082988924e-05 0.3558339035593481 0.360553699447376 15.384329024082753 0.0007246651601953775</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.538801893634523" sigma-channel="1.6518563317498844" sigma-noise="0.15527535281058666" total="3.0328624813952376">
        <stand>3.189691947232849e-08 3.468448750356992e-09 2.8584740095719402e-05 8.347127127290283e-09 3.1003275537854506e-21 1.4659182280117482 2.0728238716977083 2.85847400957194e-06</stand>
        <channel-parameters>0.2409973914255751 0.00010939038280107034 3.429938117561622e-05 0.3491889036375051 0.32711607074520305 1.5625657639946005 6.288224076439755e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.0492781405549536" sigma-channel="1.2392176685435077" sigma-noise="0.15443319089880647" total="2.3998022705710493">
        <stand>2.700215920035047e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481143e-05 1.4175268795111327e-20 1.4657297056099605 0.00024112161632904307 0.14250854626352624</stand>
        <channel-parameters>0.2709618393186977 1.0650290171639467 0.37516602796520737 0.21046722291287231 0.21000778167582715 0.0001835448101368695 0.3143310384758181</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.538848267368309" sigma-channel="1.6921994136289167" sigma-noise="0.15308884479350324" total="3.054950993814029">
        <stand>1.6477732133963238e-08 2.7925382292496605e-09 0.00023693817483667187 6.720488980845542e-09 1.940575394776819e-20 1.4655763751845472 2.0731223689205835 2.3693817483667177e-05</stand>
        <channel-parameters>0.2416501650956438 8.93515175163489e-05 2.7434781424672845e-05 0.3259599494783225 0.349711138793015 1.6051779570752611 3.63154207848754e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.0496153313038765" sigma-channel="1.557864930268779" sigma-noise="0.14934059247053816" total="2.578792112566792">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985088e-05 1.673414917031413e-22 1.4661173767031508 0.00016413289672270216 0.14251707590481402</stand>
        <channel-parameters>0.2728685154617865 1.1278728259105752 0.40963523424293186 0.2055044807376572 0.20815366609228617 0.00012183015080307693 0.9094106457023479</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.537923334228144" sigma-channel="1.65134492164136" sigma-noise="0.15527535281058666" total="3.0318485014658734">
        <stand>3.189691947232849e-08 3.468448750356992e-09 0.00026550714825299837 8.347127127295181e-09 1.7798176697657218e-20 1.465410757193117 2.0721066796676775 2.6550714825299835e-05</stand>
        <channel-parameters>0.2409973914255751 0.0001124963132897233 3.429938117561622e-05 0.3491889036375051 0.32711607074520305 1.5620251200317257 6.286047222261381e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.049082976030317" sigma-channel="1.2388727699969901" sigma-noise="0.15443319089880647" total="2.3994575206384594">
        <stand>2.700215920035047e-07 3.3751228627549864e-05 1.4253223547214746 8.122530166481143e-05 5.225803487604401e-22 1.4652241204908074 0.0002421465999664296 0.1425322354721474</stand>
        <channel-parameters>0.2709618393186977 1.0646596958539167 0.37516602796520737 0.21046722291287231 0.21000778167582715 0.00018432504058647292 0.3142226139177749</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.537970023122368" sigma-channel="1.6916721895216933" sigma-noise="0.15308884479350324" total="3.053929080622057">
        <stand>1.6477732133963238e-08 2.792538229250488e-09 7.090399794402121e-08 6.720488980850442e-09 1.940575394776819e-20 1.465070422036107 2.07240452053712 7.0903997943948e-09</stand>
        <channel-parameters>0.2416501650956438 8.526968693330818e-05 2.7434781424672845e-05 0.3259599494783225 0.349711138793015 1.604622141162543 3.6302883805026274e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.049087670640166" sigma-channel="1.5574014835501744" sigma-noise="0.14934059247053816" total="2.5780927592880123">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 1.673414917031413e-22 1.465612341867191 0.00016624923588101775 0.14249338042510176</stand>
        <channel-parameters>0.2728685154617865 1.127485266843687 0.40963523424293186 0.2055044807376572 0.20815366609228617 0.0001234010358843513 0.9090973801592405</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.615527114049681" sigma-channel="4.717674760559948" sigma-noise="0.15527535281058666" total="8.959733188351128">
        <stand>3.189691947232849e-08 3.468448750354825e-09 0.00032268047759494644 8.347127127287794e-09 2.0324369519260175e-20 4.397247213216613 6.217754423063094 3.226804775949464e-05</stand>
        <channel-parameters>0.24099739142557514 0.00033127707889186395 3.4299381175616215e-05 0.34918890363750515 0.327116070745203 4.687156648020927 0.0001886249537514089</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147639210205976" sigma-channel="3.376066173383346" sigma-noise="0.15443319089880647" total="7.015350331692382">
        <stand>2.7002159200350464e-07 3.375122862754986e-05 4.275493283840658 8.122530166481143e-05 1.56774104628132e-21 4.396683531710729 0.0007243898326245156 0.42754932838406573</stand>
        <channel-parameters>0.2709618393186977 3.19471773018181 0.37516602796520737 0.21046722291287231 0.2100077816758271 0.000551414660860212 0.9428846908694112</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615666550420251" sigma-channel="4.84468330512922" sigma-noise="0.15308884479350324" total="9.027334574977703">
        <stand>1.6477732133963238e-08 2.7925382292489036e-09 0.0004739434054165646 6.720488980855763e-09 2.5147101269593102e-20 4.396223172405202 6.2186492583782895 4.7394340541656445e-05</stand>
        <channel-parameters>0.24165016509564377 0.00026397272196600587 2.743478142467284e-05 0.3259599494783226 0.349711138793015 4.814978055313066 0.00010893372537477706</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318320088035" sigma-channel="4.383561355175195" sigma-noise="0.14934059247053816" total="7.552465222182423">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 4.275275318497622 8.12166601298509e-05 5.020244751094239e-22 4.397847095273493 0.000494515029326422 0.4275275318497621</stand>
        <channel-parameters>0.2728685154617865 3.3832309186648373 0.4096352342429318 0.2055044807376572 0.2081536660922862 0.00036706133749050507 2.7279186715639367</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.614648554641992" sigma-channel="4.717137614580471" sigma-noise="0.15527535281058666" total="8.958703607151637">
        <stand>3.189691947232849e-08 3.468448750357309e-09 0.0005595951874512065 8.347127127280446e-09 9.300982661356351e-21 4.396739742397982 6.217037231033063 5.595951874512066e-05</stand>
        <channel-parameters>0.24099739142557514 0.00033438300938051687 3.4299381175616215e-05 0.34918890363750515 0.327116070745203 4.686616004058052 0.00018860318520962514</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.147444040272749" sigma-channel="3.3756864098568298" sigma-noise="0.15443319089880647" total="7.014996548568518">
        <stand>2.7002159200350464e-07 3.375122862754986e-05 4.275730168229553 8.122530166481143e-05 1.56774104628132e-21 4.396177946591575 0.0007254148162619023 0.42757301682295534</stand>
        <channel-parameters>0.2709618393186977 3.1943484088717797 0.37516602796520737 0.21046722291287231 0.2100077816758271 0.0005521948913098154 0.9427762663113676</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614788306173813" sigma-channel="4.844130897379115" sigma-noise="0.15308884479350324" total="9.02629720833436">
        <stand>1.6477732133963238e-08 2.7925382292489036e-09 0.0002370838310872828 6.720488980855763e-09 2.5147101269593102e-20 4.395717219256761 6.217931409994825 2.3708383108728285e-05</stand>
        <channel-parameters>0.24165016509564377 0.0002598908913829652 2.743478142467284e-05 0.3259599494783226 0.349711138793015 4.814422239400347 0.00010892118839492788</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147790664830844" sigma-channel="4.383067290676039" sigma-noise="0.14934059247053816" total="7.551748906427896">
        <stand>4.9636998358791195e-08 3.374763784467593e-05 4.2750383713998525 8.12166601298509e-05 1.05213623827944e-20 4.3973420604375315 0.0004966313684847377 0.4275038371399852</stand>
        <channel-parameters>0.2728685154617865 3.3828433595979486 0.4096352342429318 0.2055044807376572 0.2081536660922862 0.0003686322225717796 2.7276054060208286</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.230614946999788" sigma-channel="9.389339690355904" sigma-noise="0.15527535281058666" total="17.892888026248208">
        <stand>3.189691947232849e-08 3.468448750357784e-09 0.0007638313013703519 8.34712712729876e-09 2.962535218061653e-20 8.794240691023912 12.435150250111175 7.638313013703518e-05</stand>
        <channel-parameters>0.24099739142557514 0.0006641071230280544 3.4299381175616215e-05 0.34918890363750515 0.32711607074520305 9.374042974060416 0.00037723902323192596</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.29518083526278" sigma-channel="6.684386156274352" sigma-noise="0.15443319089880647" total="13.995582862762683">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 8.551105022865352 8.122530166481143e-05 1.4158868950466463e-20 8.793114270861881 0.0014492921570677247 0.8551105022865353</stand>
        <channel-parameters>0.2709618393186977 6.389250799708606 0.37516602796520737 0.21046722291287231 0.21000778167582707 0.001103219436945226 1.8857151694598</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.2308939773219" sigma-channel="9.644565577739394" sigma-noise="0.15308884479350324" total="18.028344702887626">
        <stand>1.6477732133963235e-08 2.7925382292483895e-09 0.0008294440354395237 6.720488980852719e-09 2.824742882337855e-20 8.792193368236182 12.436939592564846 8.294440354395233e-05</stand>
        <channel-parameters>0.24165016509564383 0.0005259045286404914 2.743478142467284e-05 0.3259599494783227 0.3497111387930151 9.629678202669771 0.00021786118225962953</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296372801461622" sigma-channel="8.710605850087122" sigma-noise="0.14934059247053816" total="15.069762471938851">
        <stand>4.9636998358791195e-08 3.374763784467593e-05 8.550432150453332 8.121666012985088e-05 1.2027435808122673e-20 8.795441673129003 0.0009900882282320017 0.8550432150453329</stand>
        <channel-parameters>0.2728685154617865 6.766268057796228 0.40963523424293186 0.2055044807376572 0.20815366609228625 0.0007349081175216473 5.455680710356317</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.229736387590496" sigma-channel="9.388799927457388" sigma-noise="0.15527535281058666" total="17.89185694522825">
        <stand>3.189691947232849e-08 3.4684487503590257e-09 0.0010007200287219542 8.347127127291413e-09 4.064873903852035e-20 8.793733220205278 12.43443305808114 0.00010007200287219539</stand>
        <channel-parameters>0.24099739142557514 0.0006672130535167073 3.4299381175616215e-05 0.34918890363750515 0.32711607074520305 9.373502330097539 0.0003772172546901422</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294985647080214" sigma-channel="6.684002554416765" sigma-noise="0.15443319089880647" total="13.99522818034095">
        <stand>2.7002159200350464e-07 3.3751228627549864e-05 8.551341881275068 8.122530166481143e-05 1.891129162324501e-20 8.792608685742726 0.0014503171407051114 0.855134188127507</stand>
        <channel-parameters>0.2709618393186977 6.388881478398575 0.37516602796520737 0.21046722291287231 0.21000778167582707 0.001103999667394829 1.8856067449017568</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230015733076607" sigma-channel="9.644010619612882" sigma-noise="0.15308884479350324" total="18.02730585127371">
        <stand>1.6477732133963235e-08 2.7925382292483895e-09 0.000592610437568171 6.720488980860068e-09 1.7224041965474725e-20 8.791687415087742 12.436221744181381 5.9261043756817086e-05</stand>
        <channel-parameters>0.24165016509564383 0.0005218226980574506 2.743478142467284e-05 0.3259599494783227 0.3497111387930151 9.629122386757052 0.00021784864527978038</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.295845164454906" sigma-channel="8.710108593788577" sigma-noise="0.14934059247053816" total="15.069044516371905">
        <stand>4.9636998358791195e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 1.0040489502188477e-21 8.794936638293047 0.0009922045673903172 0.8550195229341615</stand>
        <channel-parameters>0.2728685154617865 6.765880498729343 0.40963523424293186 0.2055044807376572 0.20815366609228625 0.0007364790026029217 5.455367444813208</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.38406539136848" sigma-channel="15.632407700776016" sigma-noise="0.15527535281058666" total="29.811861007856297">
        <stand>3.189691947232848e-08 3.4684487503551326e-09 0.0013520458744239955 8.347127127294741e-09 3.4448083930949455e-21 14.656898661433644 20.725011352841943 0.00013520458744239954</stand>
        <channel-parameters>0.2409973914255751 0.0011078805152096418 3.4299381175616215e-05 0.34918890363750515 0.32711607074520305 15.623224742113067 0.0006287244492059488</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.49190301436483" sigma-channel="11.11634783387569" sigma-noise="0.15443319089880647" total="23.313410902832263">
        <stand>2.700215920035047e-07 3.375122862754986e-05 14.251920688371241 8.122530166481144e-05 6.1312991833804975e-21 14.65502192306342 0.0024158285896586705 1.4251920688371242</stand>
        <channel-parameters>0.2709618393186977 10.648628225744332 0.3751660279652073 0.21046722291287231 0.2100077816758271 0.0018389591383919108 3.1428224742469864</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.384530546957365" sigma-channel="16.0582153617175" sigma-noise="0.15308884479350324" total="30.037711428920673">
        <stand>1.6477732133963235e-08 2.79253822925119e-09 0.0013034314039195704 6.720488980845868e-09 2.2965389287299634e-21 14.65348696267749 20.72799337148026 0.00013034314039195703</stand>
        <channel-parameters>0.2416501650956438 0.0008751469375398057 2.743478142467284e-05 0.3259599494783226 0.34971113879301513 16.049278399145383 0.00036309779143943287</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.49377876777148" sigma-channel="14.497424868733825" sigma-noise="0.14934059247053816" total="25.103637159174813">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985086e-05 1.4581143924629788e-21 14.658901110269689 0.0016508524934394418 1.4250641246251081</stand>
        <channel-parameters>0.2728685154617865 11.276984243304756 0.4096352342429319 0.2055044807376572 0.2081536660922862 0.001225370490896504 9.092696762079493</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.38318683195557" sigma-channel="15.631867374634629" sigma-noise="0.15527535281058666" total="29.8108296060227">
        <stand>3.189691947232848e-08 3.468448750356523e-09 0.001588873009063181 8.347127127297039e-09 1.1482694643649817e-21 14.65639119061501 20.724294160811912 0.0001588873009063181</stand>
        <channel-parameters>0.2409973914255751 0.0011109864456982947 3.4299381175616215e-05 0.34918890363750515 0.32711607074520305 15.622684098150192 0.0006287026806641651</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.491707782921697" sigma-channel="11.115963398005988" sigma-noise="0.15443319089880647" total="23.313055993089232">
        <stand>2.700215920035047e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 5.441104012172835e-21 14.654516337944264 0.0024168535732960565 1.425215748519613</stand>
        <channel-parameters>0.2709618393186977 10.648258904434302 0.3751660279652073 0.21046722291287231 0.2100077816758271 0.001839739368841514 3.1427140496889425</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.383652302714953" sigma-channel="16.057659854924395" sigma-noise="0.15308884479350324" total="30.036672259689105">
        <stand>1.6477732133963235e-08 2.792538229250511e-09 0.001066659384426587 6.72048898084625e-09 1.1482694643649817e-21 14.65298100952905 20.72727552309679 0.00010666593844265867</stand>
        <channel-parameters>0.2416501650956438 0.0008710651069567648 2.743478142467284e-05 0.3259599494783226 0.34971113879301513 16.04872258323266 0.0003630852544595837</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.49325117402852" sigma-channel="14.496926923476277" sigma-noise="0.14934059247053816" total="25.102918884444335">
        <stand>4.9636998358791195e-08 3.3747637844675936e-05 14.250404386740504 8.121666012985086e-05 4.526146867563165e-21 14.658396075433728 0.0016529688325977576 1.42504043867405</stand>
        <channel-parameters>0.2728685154617865 11.276596684237868 0.4096352342429319 0.2055044807376572 0.2081536660922862 0.0012269413759777785 9.092383496536387</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.5388019074941566" sigma-channel="1.6518563319772714" sigma-noise="0.15527535281058666" total="3.0328624931209505">
        <stand>3.189691947232849e-08 3.4684487503567944e-09 0.00026550714825304944 8.347127127317995e-09 1.7798176697657218e-20 1.4659182280117482 2.0728238716977083 2.6550714825304937e-05</stand>
        <channel-parameters>0.2409973914255751 0.00011277179035906117 3.4299381175628176e-05 0.34918890363750527 0.32711607074520305 1.5625657639946005 6.288224076457844e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.0494445317698458" sigma-channel="1.2392146376983006" sigma-noise="0.15443319089880647" total="2.3999427946387057">
        <stand>2.700215920035047e-07 3.375122862754985e-05 1.4253223547214746 8.122530166481144e-05 4.894197227189184e-22 1.4657297056099612 0.00024112161632878915 0.1425322354721474</stand>
        <channel-parameters>0.2709618393186977 1.0650254906134997 0.37516602796520737 0.21046722291287231 0.21000778167582715 0.00018354481013667623 0.3143310384758181</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.5388482562016135" sigma-channel="1.6921994134258715" sigma-noise="0.15308884479350324" total="3.054950984421362">
        <stand>1.6477732133963268e-08 2.792538229258838e-09 7.090399824195896e-08 6.7204889808526816e-09 1.940575394776819e-20 1.465576375184547 2.0731223689205835 7.090399824194655e-09</stand>
        <channel-parameters>0.2416501650956438 8.541959651320052e-05 2.7434781424742146e-05 0.3259599494783225 0.3497111387930149 1.6051779570752611 3.63154207848531e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.0494489276163574" sigma-channel="1.5578665978132675" sigma-noise="0.14934059247053816" total="2.578660864877267">
        <stand>4.9636998358791175e-08 3.3747637844675936e-05 1.4249338042510178 8.121666012985088e-05 7.214736697793646e-21 1.4661173767031503 0.0001641328967224483 0.14249338042510176</stand>
        <channel-parameters>0.2728685154617865 1.1278751291913678 0.40963523424293186 0.20550448073765715 0.20815366609228617 0.00012183015080288846 0.9094106457023478</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.5379233203637126" sigma-channel="1.6513449214144669" sigma-noise="0.15527535281058666" total="3.031848489736546">
        <stand>3.189691947232849e-08 3.4684487503576224e-09 2.858474009577051e-05 8.347127127308196e-09 3.1003275537854506e-21 1.4654107571931172 2.0721066796676775 2.8584740095770487e-06</stand>
        <channel-parameters>0.2409973914255751 0.00010911490573180989 3.4299381175628176e-05 0.34918890363750527 0.32711607074520305 1.5620251200317257 6.286047222279459e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.0489165554537134" sigma-channel="1.2388758006372969" sigma-noise="0.15443319089880647" total="2.3993169676114494">
        <stand>2.700215920035047e-07 3.375122862754985e-05 1.4250854626352627 8.122530166481144e-05 4.894197227189184e-22 1.4652241204908079 0.00024214659996617578 0.14250854626352624</stand>
        <channel-parameters>0.2709618393186977 1.0646632224043633 0.37516602796520737 0.21046722291287231 0.21000778167582715 0.00018432504058627972 0.31422261391777495</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.5379700342929277" sigma-channel="1.6916721897244535" sigma-noise="0.15308884479350324" total="3.0539290900176748">
        <stand>1.6477732133963268e-08 2.79253822925801e-09 0.00023693817483696984 6.7204889808526816e-09 1.940575394776819e-20 1.465070422036107 2.07240452053712 2.3693817483696982e-05</stand>
        <channel-parameters>0.2416501650956438 8.920160793689768e-05 2.7434781424742146e-05 0.3259599494783225 0.3497111387930149 1.604622141162543 3.630288380500399e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.0492541036625016" sigma-channel="1.5573998160842548" sigma-noise="0.14934059247053816" total="2.5782240362459437">
        <stand>4.9636998358791175e-08 3.3747637844675936e-05 1.4251707590481408 8.121666012985086e-05 7.483112446078121e-21 1.465612341867191 0.00016624923588076394 0.14251707590481402</stand>
        <channel-parameters>0.2728685154617865 1.1274829635628945 0.40963523424293186 0.20550448073765715 0.20815366609228617 0.00012340103588416294 0.9090973801592402</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.615527127910464" sigma-channel="4.717674760798604" sigma-noise="0.15527535281058666" total="8.959733200258075">
        <stand>3.189691947232849e-08 3.468448750356717e-09 0.0005595951874513599 8.347127127319485e-09 9.300982661356351e-21 4.397247213216613 6.217754423063094 5.5959518745135996e-05</stand>
        <channel-parameters>0.24099739142557514 0.00033465848644993225 3.429938117562817e-05 0.3491889036375053 0.327116070745203 4.687156648020927 0.0001886249537519515</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805605800913" sigma-channel="3.3760628362649334" sigma-noise="0.15443319089880647" total="7.015494540770276">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 4.275730168229553 8.122530166481144e-05 1.4682591681567552e-21 4.39668353171073 0.0007243898326237542 0.42757301682295534</stand>
        <channel-parameters>0.2709618393186977 3.1947142036313627 0.37516602796520737 0.21046722291287231 0.2100077816758271 0.0005514146608596323 0.9428846908694112</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.61566653925263" sigma-channel="4.844683304916577" sigma-noise="0.15308884479350324" total="9.027334565442324">
        <stand>1.6477732133963264e-08 2.792538229256568e-09 0.00023708383108817662 6.720488980855131e-09 2.5147101269593102e-20 4.396223172405201 6.2186492583782895 2.3708383108817657e-05</stand>
        <channel-parameters>0.24165016509564377 0.00026004080096329873 2.7434781424742146e-05 0.32595994947832263 0.349711138793015 4.814978055313066 0.00010893372537471019</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.148151912029839" sigma-channel="4.383563132846644" sigma-noise="0.14934059247053816" total="7.552330784970153">
        <stand>4.963699835879118e-08 3.3747637844675936e-05 4.2750383713998525 8.121666012985088e-05 1.1425950480330535e-20 4.397847095273491 0.0004945150293256607 0.4275038371399852</stand>
        <channel-parameters>0.2728685154617865 3.3832332219456305 0.4096352342429318 0.20550448073765712 0.2081536660922862 0.00036706133748994 2.7279186715639354</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.614648540779611" sigma-channel="4.717137614341986" sigma-noise="0.15527535281058666" total="8.958703595243428">
        <stand>3.189691947232849e-08 3.468448750356717e-09 0.0003226804775950997 8.347127127304788e-09 2.0324369519260175e-20 4.396739742397982 6.217037231033063 3.226804775950997e-05</stand>
        <channel-parameters>0.24099739142557514 0.00033100160182268087 3.429938117562817e-05 0.3491889036375053 0.327116070745203 4.686616004058052 0.0001886031852101676</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.1472776348908935" sigma-channel="3.3756897469652247" sigma-noise="0.15443319089880647" total="7.014852329069167">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 4.275493283840658 8.122530166481144e-05 1.4682591681567552e-21 4.396177946591575 0.0007254148162611408 0.42754932838406573</stand>
        <channel-parameters>0.2709618393186977 3.194351935422226 0.37516602796520737 0.21046722291287231 0.2100077816758271 0.0005521948913092357 0.942776266311368</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.614788317342723" sigma-channel="4.844130897591661" sigma-noise="0.15308884479350324" total="9.02629721787077">
        <stand>1.6477732133963264e-08 2.7925382292590514e-09 0.00047394340541745823 6.720488980847781e-09 2.5147101269593102e-20 4.395717219256762 6.217931409994825 4.739434054174582e-05</stand>
        <channel-parameters>0.24165016509564377 0.00026382281238699587 2.7434781424742146e-05 0.32595994947832263 0.349711138793015 4.814422239400347 0.0001089211883948611</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.147957082666993" sigma-channel="4.38306551300836" sigma-noise="0.14934059247053816" total="7.551883354117563">
        <stand>4.963699835879118e-08 3.374763784467594e-05 4.275275318497622 8.121666012985088e-05 4.0256362242671125e-22 4.3973420604375315 0.0004966313684839762 0.4275275318497621</stand>
        <channel-parameters>0.2728685154617865 3.3828410563171567 0.4096352342429318 0.20550448073765712 0.2081536660922862 0.0003686322225712143 2.7276054060208277</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.230614960859452" sigma-channel="9.38933969059568" sigma-noise="0.15527535281058666" total="17.892888038171524">
        <stand>3.189691947232849e-08 3.4684487503566004e-09 0.0010007200287222605 8.347127127318051e-09 4.064873903852035e-20 8.794240691023912 12.435150250111175 0.00010007200287222604</stand>
        <channel-parameters>0.24099739142557514 0.0006674885305862387 3.429938117562817e-05 0.3491889036375054 0.32711607074520305 9.374042974060416 0.0003772390232330109</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295347215055497" sigma-channel="6.684382785431586" sigma-noise="0.15443319089880647" total="13.995727418444469">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 8.551341881275068 8.122530166481144e-05 2.9365183363135104e-21 8.793114270861885 0.0014492921570662017 0.855134188127507</stand>
        <channel-parameters>0.2709618393186977 6.389247273158158 0.37516602796520737 0.21046722291287231 0.21000778167582707 0.0011032194369440661 1.8857151694598004</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230893966155183" sigma-channel="9.644565577525794" sigma-noise="0.15308884479350324" total="18.028344693339378">
        <stand>1.647773213396326e-08 2.7925382292587504e-09 0.0005926104375699585 6.720488980858805e-09 1.7224041965474725e-20 8.792193368236182 12.436939592564846 5.926104375699583e-05</stand>
        <channel-parameters>0.24165016509564383 0.0005219726076384461 2.7434781424742142e-05 0.3259599494783227 0.34971113879301496 9.629678202669771 0.00021786118225949587</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.296206409209256" sigma-channel="8.710607639241239" sigma-noise="0.14934059247053816" total="15.069627736452087">
        <stand>4.963699835879118e-08 3.374763784467593e-05 8.55019522934162 8.121666012985088e-05 2.285190096066107e-20 8.795441673129002 0.0009900882282304784 0.8550195229341615</stand>
        <channel-parameters>0.2728685154617865 6.766270361077024 0.40963523424293186 0.20550448073765712 0.20815366609228625 0.0007349081175205167 5.455680710356317</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736373730033" sigma-channel="9.388799927217697" sigma-noise="0.15527535281058666" total="17.8918569333043">
        <stand>3.189691947232849e-08 3.4684487503566004e-09 0.0007638313013706587 8.347127127303354e-09 2.962535218061653e-20 8.793733220205278 12.43443305808114 7.638313013706584e-05</stand>
        <channel-parameters>0.24099739142557514 0.0006638316459589875 3.429938117562817e-05 0.3491889036375054 0.32711607074520305 9.373502330097539 0.0003772172546912271</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.294819262394581" sigma-channel="6.6840059252582895" sigma-noise="0.15443319089880647" total="13.995083619410352">
        <stand>2.7002159200350464e-07 3.375122862754985e-05 8.551105022865352 8.122530166481144e-05 2.9365183363135104e-21 8.792608685742728 0.0014503171407035881 0.8551105022865353</stand>
        <channel-parameters>0.2709618393186977 6.38888500494902 0.37516602796520737 0.21046722291287231 0.21000778167582707 0.0011039996673936694 1.885606744901758</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.23001574424397" sigma-channel="9.644010619826432" sigma-noise="0.15308884479350324" total="18.027305860822477">
        <stand>1.647773213396326e-08 2.792538229259992e-09 0.0008294440354413112 6.720488980844107e-09 2.824742882337855e-20 8.791687415087742 12.436221744181381 8.29444035441311e-05</stand>
        <channel-parameters>0.24165016509564383 0.0005257546190621431 2.7434781424742142e-05 0.3259599494783227 0.34971113879301496 9.629122386757052 0.00021784864527964675</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.296011561595709" sigma-channel="8.710106804635048" sigma-noise="0.14934059247053816" total="15.069179257132905">
        <stand>4.963699835879118e-08 3.374763784467594e-05 8.550432150453332 8.121666012985088e-05 1.1828514102757247e-20 8.794936638293043 0.0009922045673887944 0.8550432150453329</stand>
        <channel-parameters>0.2728685154617865 6.765878195448551 0.40963523424293186 0.20550448073765712 0.20815366609228625 0.0007364790026017915 5.455367444813208</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.3840654052247" sigma-channel="15.632407701016025" sigma-noise="0.15527535281058666" total="29.81186101978038">
        <stand>3.189691947232848e-08 3.468448750357655e-09 0.0015888730090636916 8.34712712730718e-09 1.1482694643649817e-21 14.656898661433644 20.725011352841943 0.00015888730090636916</stand>
        <channel-parameters>0.2409973914255751 0.001111261922767981 3.429938117562817e-05 0.3491889036375053 0.32711607074520305 15.623224742113067 0.0006287244492077571</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.49206935187597" sigma-channel="11.116344455704668" sigma-noise="0.15443319089880647" total="23.31355549868834">
        <stand>2.700215920035047e-07 3.375122862754985e-05 14.25215748519613 8.122530166481144e-05 2.759133691885546e-21 14.65502192306342 0.0024158285896561317 1.425215748519613</stand>
        <channel-parameters>0.2709618393186977 10.648624699193885 0.3751660279652073 0.21046722291287231 0.2100077816758271 0.0018389591383899781 3.1428224742469877</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.384530535793424" sigma-channel="16.058215361503702" sigma-noise="0.15308884479350324" total="30.037711419371856">
        <stand>1.6477732133963264e-08 2.792538229257787e-09 0.0010666593844295665 6.720488980859647e-09 1.1482694643649817e-21 14.65348696267749 20.72799337148026 0.0001066659384429566</stand>
        <channel-parameters>0.2416501650956438 0.0008712150165386425 2.7434781424742146e-05 0.3259599494783226 0.34971113879301496 16.049278399145383 0.00036309779143921006</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.493612417804826" sigma-channel="14.497426660366651" sigma-noise="0.14934059247053816" total="25.103502391428837">
        <stand>4.963699835879118e-08 3.374763784467594e-05 14.250404386740504 8.121666012985086e-05 1.2237858430181354e-21 14.658901110269687 0.0016508524934369035 1.42504043867405</stand>
        <channel-parameters>0.2728685154617865 11.276986546585551 0.4096352342429319 0.20550448073765712 0.2081536660922862 0.0012253704908946198 9.092696762079493</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.383186818098874" sigma-channel="15.631867374394671" sigma-noise="0.15527535281058666" total="29.81082959409824">
        <stand>3.189691947232848e-08 3.4684487503577514e-09 0.001352045874424506 8.347127127306416e-09 3.4448083930949455e-21 14.656391190615011 20.724294160811912 0.0001352045874424506</stand>
        <channel-parameters>0.2409973914255751 0.0011076050381407295 3.429938117562817e-05 0.3491889036375053 0.32711607074520305 15.622684098150192 0.0006287026806659732</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491541442475572" sigma-channel="11.115966776176764" sigma-noise="0.15443319089880647" total="23.31291139407969">
        <stand>2.700215920035047e-07 3.375122862754985e-05 14.251920688371241 8.122530166481144e-05 3.610173493263962e-21 14.654516337944266 0.002416853573293519 1.4251920688371242</stand>
        <channel-parameters>0.2709618393186977 10.648262430984747 0.3751660279652073 0.21046722291287231 0.2100077816758271 0.0018397393688395819 3.142714049688944</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.383652313879285" sigma-channel="16.05765985513817" sigma-noise="0.15308884479350324" total="30.036672269238238">
        <stand>1.6477732133963264e-08 2.792538229257043e-09 0.00130343140392255 6.720488980859073e-09 2.2965389287299634e-21 14.652981009529055 20.72727552309679 0.00013034314039225495</stand>
        <channel-parameters>0.2416501650956438 0.0008749970279623396 2.7434781424742146e-05 0.3259599494783226 0.34971113879301496 16.04872258323266 0.000363085254459361</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.493417526927473" sigma-channel="14.496925131843634" sigma-noise="0.14934059247053816" total="25.10305365535869">
        <stand>4.963699835879118e-08 3.3747637844675936e-05 14.250641246251085 8.121666012985088e-05 3.213388363106348e-23 14.658396075433727 0.001652968832595219 1.4250641246251081</stand>
        <channel-parameters>0.2728685154617865 11.276594380957075 0.4096352342429319 0.20550448073765712 0.2081536660922862 0.0012269413759758944 9.092383496536387</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.5197954082526635" sigma-channel="1.1940435611105158" sigma-noise="0.15527535281058666" total="2.792708248362356">
        <stand>7.176370794651259e-09 6.986305863356461e-06 0.2952110375306075 1.681315982703426e-05 1.0809950589179636e-21 2.502268535574879 0.00015081435282921255 0.029521103753060742</stand>
        <channel-parameters>0.2409973914255751 0.22350740182317955 0.06908736010357784 0.3441182717099414 0.32245178118473494 0.00011368903439775563 1.0442888068540612</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.932894910564277" sigma-channel="1.3988630543199667" sigma-noise="0.15443319089880647" total="2.390972645280129">
        <stand>2.716379377293418e-08 1.686975710299458e-05 0.7122714404781494 4.059855493925177e-05 2.3826591385573373e-20 1.0365979129533625 1.465995767130028 0.07122714404781492</stand>
        <channel-parameters>0.2709618393186977 0.5323311591750327 0.18751790741929406 0.04726749616516308 0.467394959473234 1.1159344352276772 0.31441400999517277</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.781308149124313" sigma-channel="1.3653917466546597" sigma-noise="0.15308884479350324" total="2.2496198653038157">
        <stand>9.015543223728938e-08 4.073520922832339e-05 1.7201492650181422 9.803286554282609e-05 1.5160429890066113e-21 0.42959989205347154 0.00012137810250695783 0.17201492650181416</stand>
        <channel-parameters>0.2416501650956438 1.2738322532034714 0.4001956176504428 0.05517221859231063 0.05915709305042514 9.398068224850348e-05 0.12865120931773438</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329145940652985" sigma-channel="1.6297842500631519" sigma-noise="0.14934059247053816" total="2.5327175409555602">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 0.7126566666353508 4.062057636556175e-05 1.4295954831344022e-20 1.036585479597941 1.4658414135770483 0.07126566666353505</stand>
        <channel-parameters>0.2728685154617865 0.5641074537014701 0.20487938420498977 0.4570498883940811 0.04680687303675865 1.0880431896062814 0.9091882243719873</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.51888762818828" sigma-channel="1.19371240855184" sigma-noise="0.15527535281058666" total="2.791747594780206">
        <stand>7.176370794651259e-09 6.986305863356461e-06 0.2948066196663864 1.6813159827034253e-05 2.8314703228825574e-20 2.501402568169922 0.00015044033869949212 0.02948066196663862</stand>
        <channel-parameters>0.2409973914255751 0.22342678618822814 0.06908736010357784 0.3441182717099414 0.32245178118473494 0.00011340708971237687 1.0439274067525999</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.9323840794657687" sigma-channel="1.3984616641114134" sigma-noise="0.15443319089880647" total="2.3903248454997112">
        <stand>2.716379377293418e-08 1.6869757102994576e-05 0.7124389760981552 4.059855493925177e-05 2.3826591385573373e-20 1.0362411350600225 1.4654922555370344 0.07124389760981552</stand>
        <channel-parameters>0.2709618393186977 0.5321436097308421 0.18751790741929406 0.04726749616516308 0.467394959473234 1.1155511558637417 0.3143060211933114</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.7812042998071438" sigma-channel="1.3649802018305253" sigma-noise="0.15308884479350324" total="2.249287865845759">
        <stand>9.015543223728938e-08 4.073520922832339e-05 1.7200798329672617 9.803286554282609e-05 3.211881539773594e-22 0.42945005949588533 0.00012116987884907003 0.1720079832967261</stand>
        <channel-parameters>0.2416501650956438 1.2733956502325454 0.4001956176504428 0.05517221859231063 0.05915709305042514 9.381945875740915e-05 0.12860633933091375</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.9324004550644454" sigma-channel="1.6292900954092067" sigma-noise="0.14934059247053816" total="2.532007177377518">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 0.7128242000974424 4.062057636556176e-05 1.4295954831344022e-20 1.0362268695629289 1.4653347289773508 0.07128242000974423</stand>
        <channel-parameters>0.2728685154617865 0.5639116681380386 0.20487938420498977 0.4570498883940811 0.04680687303675865 1.0876670952192127 0.9088739532337036</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.558478431698295" sigma-channel="3.247664558854553" sigma-noise="0.15527535281058666" total="8.228124435403169">
        <stand>7.176370794651257e-09 6.9863058633564595e-06 0.8852286881572424 1.681315982703426e-05 1.880378853905376e-20 7.50593963931968 0.0004520690443579172 0.08852286881572423</stand>
        <channel-parameters>0.24099739142557514 0.6704415898345872 0.06908736010357783 0.3441182717099414 0.3224517811847349 0.0003407851585078881 3.1325050204607217</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.798173874711787" sigma-channel="3.869597830847603" sigma-noise="0.15443319089880647" total="6.9725502697608395">
        <stand>2.7163793772934185e-08 1.6869757102994576e-05 2.136981859776315 4.0598554939251764e-05 2.7386226725104817e-20 3.109436960966746 4.39748378979709 0.21369818597763143</stand>
        <channel-parameters>0.2709618393186977 1.5968059280809075 0.18751790741929397 0.04726749616516305 0.467394959473234 3.347420026319096 0.943134041183657</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.343820585425731" sigma-channel="3.869692654407236" sigma-noise="0.15308884479350324" total="6.599573916791397">
        <stand>9.015543223728938e-08 4.073520922832338e-05 5.1603783618755195 9.803286554282609e-05 4.5481289670198335e-21 1.2886498436028284 0.0003639260838629856 0.516037836187552</stand>
        <channel-parameters>0.24165016509564377 3.8210601566394877 0.4001956176504428 0.055172218592310654 0.05915709305042512 0.00028178082325441606 0.38590875796638263</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.798229617117832" sigma-channel="4.613110893665139" sigma-noise="0.14934059247053816" total="7.410975740254034">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 2.1381375360899697 4.062057636556175e-05 2.6352784207176333e-20 3.1093978287588113 4.3970175561314475 0.2138137536089969</stand>
        <channel-parameters>0.2728685154617865 1.6921265755409785 0.20487938420498983 0.4570498883940811 0.046806873036758644 3.2637534744317747 2.7272504019776775</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.557570653186578" sigma-channel="3.247299332113288" sigma-noise="0.15527535281058666" total="8.227146380455428">
        <stand>7.176370794651257e-09 6.986305863356458e-06 0.8848242834337388 1.681315982703426e-05 3.2429851767538905e-21 7.505073671914722 0.00045169503022819685 0.08848242834337387</stand>
        <channel-parameters>0.24099739142557514 0.6703609741996358 0.06908736010357783 0.3441182717099414 0.3224517811847349 0.00034050321382250937 3.132143620359262</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.797663041584332" sigma-channel="3.8691625600695705" sigma-noise="0.15443319089880647" total="6.971883911142539">
        <stand>2.7163793772934185e-08 1.686975710299458e-05 2.137149389952599 4.0598554939251764e-05 3.289792015405673e-20 3.1090801830734067 4.396980278204097 0.2137149389952599</stand>
        <channel-parameters>0.2709618393186977 1.596618378636717 0.18751790741929397 0.04726749616516305 0.467394959473234 3.3470367469551614 0.9430260523817957</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.343716738308736" sigma-channel="3.8692570641200934" sigma-noise="0.15308884479350324" total="6.599234425440909">
        <stand>9.015543223728938e-08 4.073520922832338e-05 5.1603089320806905 9.803286554282609e-05 1.7922822525438777e-21 1.2885000110452425 0.00036371786020509785 0.5160308932080689</stand>
        <channel-parameters>0.24165016509564377 3.820623553668563 0.4001956176504428 0.055172218592310654 0.05915709305042512 0.00028161959976332184 0.3858638879795619</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.797715476086947" sigma-channel="4.612587197765032" sigma-noise="0.14934059247053816" total="7.4102474999964345">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 2.1383050641084096 4.062057636556176e-05 3.737617106508016e-20 3.1090392187237987 4.396510871531749 0.21383050641084095</stand>
        <channel-parameters>0.2728685154617865 1.6919307899775473 0.20487938420498983 0.4570498883940811 0.046806873036758644 3.2633773800447057 2.7269361308393942</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.116502969227062" sigma-channel="6.4289339772383665" sigma-noise="0.15527535281058666" total="16.427536776325624">
        <stand>7.176370794651259e-09 6.9863058633564595e-06 1.7702551517771419 1.681315982703426e-05 2.6584190220203693e-20 15.011446294936878 0.0009039510816509741 0.17702551517771417</stand>
        <channel-parameters>0.24099739142557514 1.3408428718516985 0.06908736010357783 0.3441182717099414 0.32245178118473494 0.0006814293446730868 6.264829340870715</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596092331236715" sigma-channel="7.6748911551583054" sigma-noise="0.15443319089880647" total="13.906730787951037">
        <stand>2.7163793772934182e-08 1.686975710299458e-05 4.2740474938273145 4.0598554939251764e-05 2.7213986305450064e-20 6.218695532986824 8.794715823797684 0.4274047493827313</stand>
        <channel-parameters>0.2709618393186977 3.1935180814397195 0.18751790741929394 0.04726749616516305 0.4673949594732339 6.694648412956226 1.8862140879663833</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.687589241417836" sigma-channel="7.6954161156084835" sigma-noise="0.15308884479350324" total="13.170703442870364">
        <stand>9.015543223728937e-08 4.073520922832338e-05 10.320722005046434 9.803286554282609e-05 1.927128923864156e-21 2.5772247709268643 0.0007277480558970274 1.032072200504643</stand>
        <channel-parameters>0.24165016509564383 7.641902011793514 0.4001956176504428 0.05517221859231065 0.05915709305042512 0.000563481034763285 0.7717950809393546</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.59620216206226" sigma-channel="9.172555913260583" sigma-noise="0.14934059247053816" total="14.786141794865507">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 4.276358845375582 4.0620576365561744e-05 1.9635407840641187e-20 6.218616352500116 8.793781769963047 0.42763588453755813</stand>
        <channel-parameters>0.2728685154617865 3.3841552583002414 0.20487938420498983 0.4570498883940811 0.046806873036758644 6.527318901670017 5.454343668386213</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.115595195960559" sigma-channel="6.428564988758908" sigma-noise="0.15527535281058666" total="16.426557045772956">
        <stand>7.176370794651259e-09 6.9863058633564595e-06 1.7698507914048214 1.681315982703426e-05 2.6584190220203693e-20 15.01058032753192 0.0009035770675212537 0.1769850791404821</stand>
        <channel-parameters>0.24099739142557514 1.3407622562167476 0.06908736010357783 0.3441182717099414 0.32245178118473494 0.0006811473999877081 6.2644679407692525</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.595581491269147" sigma-channel="7.6744522495755" sigma-noise="0.15443319089880647" total="13.906062600971177">
        <stand>2.7163793772934182e-08 1.6869757102994576e-05 4.2742150056305155 4.059855493925177e-05 2.7213986305450064e-20 6.218338755093483 8.79421231220469 0.4274215005630514</stand>
        <channel-parameters>0.2709618393186977 3.19333053199553 0.18751790741929394 0.04726749616516305 0.4673949594732339 6.69426513359229 1.886106099164522</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687485401727367" sigma-channel="7.694978048682568" sigma-noise="0.15308884479350324" total="13.17036322871326">
        <stand>9.015543223728937e-08 4.073520922832338e-05 10.320652582865986 9.803286554282609e-05 6.340411219563713e-21 2.577074938369278 0.0007275398322391397 1.032065258286599</stand>
        <channel-parameters>0.24165016509564383 7.641465408822587 0.4001956176504428 0.05517221859231065 0.05915709305042512 0.0005633198112721908 0.7717502109525344</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595688014187713" sigma-channel="9.172029168148098" sigma-noise="0.14934059247053816" total="14.785411803405935">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 4.276526355021176 4.0620576365561744e-05 2.5147101269593102e-20 6.218257742465105 8.793275085363348 0.4276526355021175</stand>
        <channel-parameters>0.2728685154617865 3.3839594727368105 0.20487938420498983 0.4570498883940811 0.046806873036758644 6.526942807282948 5.454029397247931</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.19386901725785" sigma-channel="10.691077041289176" sigma-noise="0.15527535281058666" total="27.36885592780078">
        <stand>7.176370794651257e-09 6.986305863356461e-06 2.9502904136028785 1.6813159827034243e-05 3.3281171908142023e-21 25.01878850242648 0.001506460464708384 0.2950290413602878</stand>
        <channel-parameters>0.2409973914255751 2.234711247874516 0.06908736010357783 0.3441182717099414 0.32245178118473494 0.0011356215928933523 10.441261768084038</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.326650278386033" sigma-channel="12.768436613504695" sigma-noise="0.15443319089880647" total="23.16411522477337">
        <stand>2.716379377293418e-08 1.6869757102994576e-05 7.123468348757038 4.059855493925177e-05 5.7413473218249085e-22 10.364373629013592 14.657691869131815 0.7123468348757037</stand>
        <channel-parameters>0.2709618393186977 5.322467619251469 0.18751790741929397 0.047267496165163056 0.4673949594732339 11.157619595139067 3.1436541503433517</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.812614112895087" sigma-channel="12.809937552995013" sigma-noise="0.15308884479350324" total="21.94099263572506">
        <stand>9.015543223728938e-08 4.073520922832338e-05 17.201180191992115 9.803286554282609e-05 2.1561590619621986e-22 4.2953246740255775 0.0012128440186090835 1.7201180191992116</stand>
        <channel-parameters>0.2416501650956438 12.736357818665546 0.4001956176504428 0.05517221859231063 0.05915709305042514 0.0009390813167751105 1.2863101782366504</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.326832227117468" sigma-channel="15.268362138269582" sigma-noise="0.14934059247053816" total="24.630705002761285">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 7.127320600618002 4.062057636556175e-05 5.7413473218249085e-22 10.364241050821859 14.656134055071846 0.7127320600618001</stand>
        <channel-parameters>0.2728685154617865 5.64019350197926 0.20487938420498977 0.4570498883940811 0.046806873036758644 10.878739471321003 9.090468023597595</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.19296125642566" sigma-channel="10.69070723515484" sigma-noise="0.15527535281058666" total="27.367875849081656">
        <stand>7.176370794651257e-09 6.986305863356461e-06 2.9498861583670597 1.6813159827034247e-05 4.574435299017478e-22 25.017922535021523 0.0015060864505786632 0.29498861583670594</stand>
        <channel-parameters>0.2409973914255751 2.234630632239564 0.06908736010357783 0.3441182717099414 0.32245178118473494 0.001135339648207973 10.440900367982575</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.326139422204143" sigma-channel="12.767996920643661" sigma-noise="0.15443319089880647" total="23.16344663348894">
        <stand>2.716379377293418e-08 1.6869757102994576e-05 7.123635817006011 4.059855493925177e-05 5.7413473218249085e-22 10.364016851120253 14.657188357538818 0.7123635817006009</stand>
        <channel-parameters>0.2709618393186977 5.32228006980728 0.18751790741929397 0.047267496165163056 0.4673949594732339 11.15723631577513 3.1435461615414897</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.81251029080959" sigma-channel="12.80949895223066" sigma-noise="0.15308884479350324" total="21.94065227977045">
        <stand>9.015543223728938e-08 4.0735209228323396e-05 17.201110787861918 9.803286554282609e-05 1.5298461915827028e-21 4.29517484146799 0.0012126357949511955 1.720111078786192</stand>
        <channel-parameters>0.2416501650956438 12.735921215694624 0.4001956176504428 0.05517221859231063 0.05915709305042514 0.0009389200932840162 1.28626530824983</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.326318063020196" sigma-channel="15.26783473573743" sigma-noise="0.14934059247053816" total="24.629974624497088">
        <stand>1.692805848352566e-07 1.6878907579248395e-05 7.127488066709927 4.062057636556175e-05 5.7413473218249085e-22 10.363882440786847 14.65562737047215 0.7127488066709925</stand>
        <channel-parameters>0.2728685154617865 5.639997716415827 0.20487938420498977 0.4570498883940811 0.046806873036758644 10.878363376933939 9.09015375245931</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.7812193238231262" sigma-channel="1.3990498319509304" sigma-noise="0.15527535281058666" total="2.270284816280392">
        <stand>1.320828491881421e-07 4.0735703437971604e-05 1.7201700973274487 9.803405490183299e-05 1.047844945597368e-21 0.42914709619072927 0.00015081435282903312 0.17201700973274486</stand>
        <channel-parameters>0.2409973914255751 1.3032141842716474 0.4028340968082951 0.059047136544832624 0.055273678718777725 0.0001136890343976203 0.17909889209980362</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.932799098133411" sigma-channel="1.3991917588378937" sigma-noise="0.15443319089880647" total="2.391087522905925">
        <stand>8.264000559107266e-08 1.6875321135980726e-05 0.7125052493537558 4.061194527424551e-05 1.647766681363749e-20 1.0362569154933685 1.465995767130028 0.07125052493537555</stand>
        <channel-parameters>0.2709618393186977 0.5325063309583694 0.18757975512794825 0.4681936701912553 0.047217992365970476 1.1159344352276772 0.3143621911921908</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.5198017574880973" sigma-channel="0.9457601275433642" sigma-noise="0.15308884479350324" total="2.695792890837713">
        <stand>1.0392173866599393e-07 6.993665918315166e-06 0.2955218261186799 1.6830872446947663e-05 7.060893539759737e-21 2.5022378785330575 0.0001213781025067783 0.029552182611867976</stand>
        <channel-parameters>0.2416501650956438 0.21870181370146904 0.06870799254112948 0.3212251826964097 0.34470521935561727 9.398068224836446e-05 0.749338928605094</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.9329797101830444" sigma-channel="1.631478950965719" sigma-noise="0.14934059247053816" total="2.533858074159439">
        <stand>4.601928581308278e-08 1.6875103776263106e-05 0.7124971951242111 4.0611422178958264e-05 2.1644879403279904e-20 1.036817598566518 1.4658414135770483 0.07124971951242111</stand>
        <channel-parameters>0.2728685154617865 0.5639811636257778 0.2048332129223044 0.04617524397170881 0.46309305868551337 1.0880431896062814 0.9092907269217924</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.781115948116604" sigma-channel="1.398624953987005" sigma-noise="0.15527535281058666" total="2.269941897437226">
        <stand>1.320828491881421e-07 4.073570343797161e-05 1.7201007383460734 9.803405490183299e-05 7.893861973866027e-22 0.42899880089998965 0.00015044033869931266 0.17201007383460729</stand>
        <channel-parameters>0.2409973914255751 1.3027665579423033 0.4028340968082951 0.059047136544832624 0.055273678718777725 0.00011340708971224159 0.17903700299828904</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.9322875274633808" sigma-channel="1.398790730858802" sigma-noise="0.15443319089880647" total="2.39043933367451">
        <stand>8.264000559107266e-08 1.6875321135980726e-05 0.7126727297348889 4.0611945274245504e-05 1.647766681363749e-20 1.035898688054267 1.4654922555370344 0.07126727297348888</stand>
        <channel-parameters>0.2709618393186977 0.532319526151737 0.18757975512794825 0.4681936701912553 0.047217992365970476 1.1155511558637417 0.31425422026457706</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.5188945452534046" sigma-channel="0.9455362666429102" sigma-noise="0.15308884479350324" total="2.6948663707212974">
        <stand>1.0392173866599393e-07 6.993665918315167e-06 0.29511741316089685 1.683087244694767e-05 7.636955604112029e-21 2.5013725201710217 0.00012116987884889061 0.02951174131608968</stand>
        <channel-parameters>0.2416501650956438 0.21862160532384428 0.06870799254112948 0.3212251826964097 0.34470521935561727 9.381945875727023e-05 0.749079781893369</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324671507784374" sigma-channel="1.630984722613524" sigma-noise="0.14934059247053816" total="2.5331488441850185">
        <stand>4.601928581308278e-08 1.6875103776263106e-05 0.71266476634988 4.0611422178958264e-05 1.4295954831344022e-20 1.0364619814870455 1.4653347289773508 0.07126647663498799</stand>
        <channel-parameters>0.2728685154617865 0.5637837496707329 0.2048332129223044 0.04617524397170881 0.46309305868551337 1.0876670952192127 0.9089764204743584</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.343554583202422" sigma-channel="3.9745846452289038" sigma-noise="0.15527535281058666" total="6.661456981842893">
        <stand>1.3208284918814212e-07 4.073570343797161e-05 5.160440931874132 9.803405490183302e-05 3.1435348367921044e-21 1.2872929932814483 0.0004520690443573788 0.5160440931874132</stand>
        <channel-parameters>0.24099739142557514 3.909194926485598 0.40283409680829513 0.05904713654483264 0.055273678718777745 0.0003407851585074821 0.5372347871978963</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.797885697800375" sigma-channel="3.869876087319413" sigma-noise="0.15443319089880647" total="6.972465066704597">
        <stand>8.264000559107269e-08 1.687532113598073e-05 2.1376832311633636 4.061194527424549e-05 3.289792015405673e-20 3.108412519041003 4.39748378979709 0.21376832311633634</stand>
        <channel-parameters>0.2709618393186977 1.5973321880684759 0.18757975512794825 0.4681936701912553 0.047217992365970476 3.347420026319096 0.9429786026489587</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558498047236834" sigma-channel="2.4016466197803092" sigma-noise="0.15308884479350324" total="7.932353711905781">
        <stand>1.0392173866599393e-07 6.993665918315165e-06 0.8861610588279774 1.6830872446947673e-05 8.640930965284395e-22 7.505848277237136 0.00036392608386244714 0.08861610588279777</stand>
        <channel-parameters>0.24165016509564377 0.6560252327267823 0.06870799254112947 0.32122518269640965 0.34470521935561727 0.00028178082325399907 2.2477576391035567</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.7984265451555865" sigma-channel="4.613747359187128" sigma-noise="0.14934059247053816" total="7.411526003903015">
        <stand>4.6019285813082786e-08 1.6875103776263106e-05 2.137659159320741 4.061142217895825e-05 1.5329397349272507e-20 3.1100971786200815 4.3970175561314475 0.21376591593207409</stand>
        <channel-parameters>0.2728685154617865 1.6917460769222883 0.20483321292230441 0.04617524397170881 0.46309305868551337 3.2637534744317747 2.727557874317943</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.343451209693896" sigma-channel="3.9741360181791787" sigma-noise="0.15527535281058666" total="6.6611063913255935">
        <stand>1.3208284918814212e-07 4.073570343797161e-05 5.160371575146433 9.8034054901833e-05 3.87688122316148e-22 1.2871446979907086 0.0004516950302276585 0.5160371575146433</stand>
        <channel-parameters>0.24099739142557514 3.9087473001562554 0.40283409680829513 0.05904713654483264 0.055273678718777745 0.00034050321382210355 0.5371728980963819</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.797374125101293" sigma-channel="3.8694411383837437" sigma-noise="0.15443319089880647" total="6.9717982673239804">
        <stand>8.264000559107269e-08 1.6875321135980726e-05 2.13785070610257 4.0611945274245504e-05 1.6362839867200988e-20 3.1080542916019027 4.396980278204097 0.21378507061025698</stand>
        <channel-parameters>0.2709618393186977 1.5971453832618434 0.18757975512794825 0.4681936701912553 0.047217992365970476 3.3470367469551614 0.9428706317213451</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.557590836556424" sigma-channel="2.4013821695766597" sigma-noise="0.15308884479350324" total="7.931409192039114">
        <stand>1.0392173866599393e-07 6.993665918315167e-06 0.8857566590107525 1.6830872446947673e-05 2.291086681233609e-20 7.504982918875102 0.00036371786020455944 0.08857566590107528</stand>
        <channel-parameters>0.24165016509564377 0.6559450243491576 0.06870799254112947 0.32122518269640965 0.34470521935561727 0.0002816195997629049 2.2474984923918324</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797913983721031" sigma-channel="4.613223112778064" sigma-noise="0.14934059247053816" total="7.410798652200521">
        <stand>4.6019285813082786e-08 1.6875103776263103e-05 2.1378267251015313 4.0611422178958244e-05 3.737617106508016e-20 3.1097415615406097 4.396510871531749 0.21378267251015312</stand>
        <channel-parameters>0.2728685154617865 1.6915486629672438 0.20483321292230441 0.04617524397170881 0.46309305868551337 3.2633773800447057 2.727243567870509</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.687057473791974" sigma-channel="7.906012639488495" sigma-noise="0.15527535281058666" total="13.294447853862724">
        <stand>1.320828491881421e-07 4.0735703437971604e-05 10.320847181581229 9.8034054901833e-05 3.531222959108252e-21 2.574511838917527 0.0009039510816498975 1.0320847181581227</stand>
        <channel-parameters>0.24099739142557514 7.818166039806527 0.4028340968082952 0.05904713654483264 0.055273678718777745 0.0006814293446722751 1.074438629845036</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515607619365" sigma-channel="7.675302819329704" sigma-noise="0.15443319089880647" total="13.906477094699648">
        <stand>8.264000559107266e-08 1.687532113598073e-05 4.275450208979844 4.061194527424549e-05 2.7213986305450064e-20 6.2166459243624566 8.794715823797684 0.42754502089798424</stand>
        <channel-parameters>0.2709618393186977 3.194570973733635 0.18757975512794825 0.4681936701912554 0.04721799236597049 6.694648412956226 1.8859032198341104</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116542484217703" sigma-channel="4.713277738234513" sigma-noise="0.15308884479350324" total="15.835033309383848">
        <stand>1.0392173866599393e-07 6.993665918315166e-06 1.7721198955720199 1.6830872446947673e-05 9.295200664846946e-21 15.011263875293256 0.0007277480558959504 0.17721198955720202</stand>
        <channel-parameters>0.24165016509564383 1.312010361264752 0.06870799254112947 0.32122518269640965 0.3447052193556173 0.0005634810347624511 4.495385704851251</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.596596807952382" sigma-channel="9.172939427689887" sigma-noise="0.14934059247053816" total="14.786689213033405">
        <stand>4.601928581308278e-08 1.6875103776263103e-05 4.275402110720371 4.061142217895825e-05 3.0658794698545013e-20 6.2200165487004275 8.793781769963047 0.427540211072037</stand>
        <channel-parameters>0.2728685154617865 3.383393446867055 0.2048332129223044 0.04617524397170882 0.46309305868551337 6.527318901670017 5.454958595412169</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.686954107702624" sigma-channel="7.9055615761026825" sigma-noise="0.15527535281058666" total="13.294096523227276">
        <stand>1.320828491881421e-07 4.073570343797161e-05 10.320777832459903 9.803405490183302e-05 1.98047046984366e-21 2.5743635436267875 0.0009035770675201769 1.0320777832459902</stand>
        <channel-parameters>0.24099739142557514 7.817718413477179 0.4028340968082952 0.05904713654483264 0.055273678718777745 0.0006811473999868964 1.0743767407435205</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.59500402807984" sigma-channel="7.674864230253863" sigma-noise="0.15443319089880647" total="13.905808461735301">
        <stand>8.264000559107266e-08 1.687532113598073e-05 4.2756176655520255 4.061194527424549e-05 2.7213986305450064e-20 6.216287696923356 8.79421231220469 0.4275617665552024</stand>
        <channel-parameters>0.2709618393186977 3.194384168927003 0.18757975512794825 0.4681936701912554 0.04721799236597049 6.69426513359229 1.8857952489064966</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115635278787954" sigma-channel="4.713008244619787" sigma-noise="0.15308884479350324" total="15.834087052608789">
        <stand>1.0392173866599393e-07 6.993665918315165e-06 1.77171554010544 1.683087244694767e-05 1.728186193056879e-21 15.01039851693122 0.0007275398322380629 0.17717155401054405</stand>
        <channel-parameters>0.24165016509564383 1.3119301528871272 0.06870799254112947 0.32122518269640965 0.3447052193556173 0.000563319811271357 4.4951265581395266</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.596084239674386" sigma-channel="9.172412078171954" sigma-noise="0.14934059247053816" total="14.785960085093523">
        <stand>4.601928581308278e-08 1.6875103776263103e-05 4.275569658124174 4.0611422178958244e-05 2.5147101269593102e-20 6.219660931620955 8.793275085363348 0.4275569658124173</stand>
        <channel-parameters>0.2728685154617865 3.3831960329120103 0.2048332129223044 0.04617524397170882 0.46309305868551337 6.526942807282948 5.454644288964737</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.811727991398975" sigma-channel="13.161222025025292" sigma-noise="0.15527535281058666" total="22.147223972019315">
        <stand>1.320828491881421e-07 4.073570343797162e-05 17.201388843912646 9.8034054901833e-05 1.681544754547669e-21 4.290803633098963 0.0015064604647065892 1.720138884391265</stand>
        <channel-parameters>0.2409973914255751 13.030127524234432 0.40283409680829513 0.059047136544832624 0.05527367871877774 0.0011356215928919992 1.79071042004122</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.325688825830365" sigma-channel="12.769070748432878" sigma-noise="0.15443319089880647" total="23.16366262018509">
        <stand>8.264000559107266e-08 1.6875321135980726e-05 7.1258061889270685 4.0611945274245504e-05 4.593077857459927e-21 10.360957131457727 14.657691869131815 0.7125806188927066</stand>
        <channel-parameters>0.2709618393186977 5.324222687953848 0.18757975512794828 0.4681936701912553 0.047217992365970476 11.157619595139067 3.1431360427476465</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.193935064848265" sigma-channel="7.823042940791319" sigma-noise="0.15308884479350324" total="26.381012131827998">
        <stand>1.0392173866599393e-07 6.993665918315169e-06 2.9533983215635606 1.6830872446947663e-05 1.2296729667368034e-21 25.018484672701415 0.0012128440186072885 0.29533983215635606</stand>
        <channel-parameters>0.2416501650956438 2.1866571993153796 0.06870799254112948 0.32122518269640965 0.34470521935561727 0.0009390813167737207 7.492223125848178</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.32749049680548" sigma-channel="15.268682731247338" sigma-noise="0.14934059247053816" total="24.6314202567403">
        <stand>4.601928581308278e-08 1.6875103776263103e-05 7.125726055450296 4.0611422178958264e-05 1.7224041965474727e-21 10.366575708807558 14.656134055071846 0.7125726055450295</stand>
        <channel-parameters>0.2728685154617865 5.638923273460075 0.20483321292230441 0.046175243971708815 0.46309305868551337 10.878739471321003 9.091492890204472</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.81162464289716" sigma-channel="13.160770436731388" sigma-noise="0.15527535281058666" total="22.146872495749705">
        <stand>1.320828491881421e-07 4.0735703437971604e-05 17.201319512822575 9.8034054901833e-05 2.126583273756509e-21 4.290655337808223 0.0015060864505768686 1.720131951282257</stand>
        <channel-parameters>0.2409973914255751 13.02967989790508 0.40283409680829513 0.059047136544832624 0.05527367871877774 0.0011353396482066203 1.790648530939706</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.325177230075735" sigma-channel="12.768631370896816" sigma-noise="0.15443319089880647" total="23.162993581792037">
        <stand>8.264000559107266e-08 1.6875321135980726e-05 7.12597360195938 4.0611945274245504e-05 4.0189431252774365e-21 10.360598904018628 14.657188357538818 0.7125973601959378</stand>
        <channel-parameters>0.2709618393186977 5.324035883147215 0.18757975512794828 0.4681936701912553 0.047217992365970476 11.15723631577513 3.143028071820033</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.19302787186576" sigma-channel="7.822772333407547" sigma-noise="0.15308884479350324" total="26.38006551408339">
        <stand>1.0392173866599393e-07 6.993665918315167e-06 2.9529940712322067 1.6830872446947663e-05 4.136230048410664e-21 25.01761931433939 0.001212635794949401 0.2952994071232207</stand>
        <channel-parameters>0.2416501650956438 2.186576990937754 0.06870799254112948 0.32122518269640965 0.34470521935561727 0.0009389200932826265 7.491963979136451</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.326977912305285" sigma-channel="15.268154712572043" sigma-noise="0.14934059247053816" total="24.630690736606063">
        <stand>4.601928581308278e-08 1.6875103776263103e-05 7.1258935592906125 4.0611422178958264e-05 1.7224041965474727e-21 10.366220091728085 14.65562737047215 0.7125893559290611</stand>
        <channel-parameters>0.2728685154617865 5.638725859505031 0.20483321292230441 0.046175243971708815 0.46309305868551337 10.878363376933939 9.091178583757038</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.9326919481659883" sigma-channel="1.46662148363223" sigma-noise="0.15527535281058666" total="2.431128786787672">
        <stand>8.500776725459014e-08 1.687715135093915e-05 0.7125836905136176 4.06163498475945e-05 3.1003275537854506e-21 1.0364099053392455 1.4657078158828039 0.07125836905136176</stand>
        <channel-parameters>0.2409973914255751 0.5399319374138163 0.1668976216773784 0.04533113754978877 0.42016872181078746 1.1049008477705204 0.6116493850180716</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.7814262630745061" sigma-channel="1.3953793560753596" sigma-noise="0.15443319089880647" total="2.268129777720859">
        <stand>2.186722046815346e-07 4.0738261755405676e-05 1.7202781609670859 9.804021171785977e-05 3.1518819372075017e-21 0.42956835290666306 0.00017049872999692735 0.17202781609670859</stand>
        <channel-parameters>0.2709618393186977 1.285506738439904 0.45283127371864107 0.06164028647385349 0.06159055702871053 0.00012978577989937782 0.0921224917500213</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.932736594165594" sigma-channel="1.4221506141826505" sigma-noise="0.15308884479350324" total="2.4044582147018314">
        <stand>1.8534669344853163e-08 1.6868797032285483e-05 0.7122297430032055 4.059624444460795e-05 1.2056829375832309e-20 1.0364403713422998 1.4659188852932648 0.07122297430032053</stand>
        <channel-parameters>0.2416501650956438 0.5275034288310583 0.16572441323467085 0.4186871913157064 0.04535196149398955 1.1350322184590862 0.4390207478417128</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.5200672782427938" sigma-channel="1.671840927768226" sigma-noise="0.14934059247053816" total="3.027886026122915">
        <stand>9.672930764833362e-08 6.986177891242365e-06 0.29520565606103255 1.6812851850880647e-05 7.181583080232742e-21 2.502542952659279 0.00011605948428841399 0.02952056560610325</stand>
        <channel-parameters>0.2728685154617865 0.23348302918651184 0.0847995533824699 0.35075093410500374 0.3553299616470733 8.614692578583539e-05 1.552289910106257</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.9321775411589888" sigma-channel="1.4661775991641262" sigma-noise="0.15527535281058666" total="2.4304520645427936">
        <stand>8.500776725459014e-08 1.687715135093915e-05 0.7127511956063622 4.061634984759452e-05 1.7798176697657218e-20 1.0360514432962669 1.4652006845349557 0.07127511956063623</stand>
        <channel-parameters>0.2409973914255751 0.539748237274916 0.1668976216773784 0.04533113754978877 0.42016872181078746 1.104518554758164 0.6114377558092672</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.781323344732721" sigma-channel="1.3949665713888209" sigma-noise="0.15443319089880647" total="2.2677950093060084">
        <stand>2.186722046815346e-07 4.0738261755405676e-05 1.7202087337054177 9.804021171785976e-05 5.225803487604401e-22 0.42942234397988976 0.0001712235028775286 0.17202087337054175</stand>
        <channel-parameters>0.2709618393186977 1.2850609053594688 0.45283127371864107 0.06164028647385349 0.06159055702871053 0.0001303374861411806 0.09209117962552323</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.932222020103246" sigma-channel="1.4217239641720094" sigma-noise="0.15308884479350324" total="2.4037922455306013">
        <stand>1.8534669344853163e-08 1.6868797032285483e-05 0.7123972530604107 4.059624444460795e-05 4.7079048038964255e-21 1.0360824002164173 1.4654112898334535 0.07123972530604104</stand>
        <channel-parameters>0.2416501650956438 0.527325337536488 0.16572441323467085 0.4186871913157064 0.04535196149398955 1.1346391972581116 0.4388687306274565</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.519161651709759" sigma-channel="1.6713324083614503" sigma-noise="0.14934059247053816" total="3.0268515092821744">
        <stand>9.672930764833362e-08 6.986177891242365e-06 0.2948011936623845 1.681285185088064e-05 7.516266063639025e-21 2.5016791545023382 0.00011755596205854953 0.02948011936623844</stand>
        <channel-parameters>0.2728685154617865 0.23340395463597563 0.0847995533824699 0.35075093410500374 0.3553299616470733 8.725770927926929e-05 1.5517541091235545</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.79756141140015" sigma-channel="4.1519455030261545" sigma-noise="0.15527535281058666" total="7.13263487178796">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 2.137918579354962 4.061634984759451e-05 3.685944980611592e-20 3.108871253974758 4.396616316300563 0.21379185793549618</stand>
        <channel-parameters>0.24099739142557514 1.6196121121025484 0.16689762167737843 0.045331137549788784 0.4201687218107875 3.3143202502992044 1.8347365258454102</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175858426919" sigma-channel="3.902786295827424" sigma-noise="0.15443319089880647" total="6.6193508811017585">
        <stand>2.1867220468153458e-07 4.073826175540568e-05 5.160765054511643 9.804021171785976e-05 1.1881056681946362e-21 1.288559049793216 0.0005122209628713833 0.5160765054511641</stand>
        <channel-parameters>0.2709618393186977 3.8560743822392767 0.45283127371864107 0.06164028647385349 0.06159055702871053 0.00038990904593993623 0.2763361631255658</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.797695182353865" sigma-channel="4.011639278987247" sigma-noise="0.15308884479350324" total="7.051946917454977">
        <stand>1.8534669344853153e-08 1.6868797032285483e-05 2.136856741788267 4.059624444460796e-05 3.0658794698545013e-20 3.108963142901017 4.397249060419982 0.2136856741788267</stand>
        <channel-parameters>0.24165016509564377 1.5823321951986045 0.16572441323467088 0.4186871913157064 0.04535196149398955 3.4047036341762835 1.3169102263108823</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.559296195176046" sigma-channel="4.743721922117625" sigma-noise="0.14934059247053816" total="8.925702171445215">
        <stand>9.672930764833362e-08 6.986177891242362e-06 0.8852124992133672 1.681285185088066e-05 1.05213623827944e-20 7.506765059820894 0.0003496749306353774 0.0885212499213367</stand>
        <channel-parameters>0.2728685154617865 0.7003700130089991 0.08479955338246992 0.35075093410500374 0.35532996164707337 0.0002595515608509401 4.656333929336068</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.797047002363436" sigma-channel="4.1514751580873455" sigma-noise="0.15527535281058666" total="7.131942959041224">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 2.1380860790049767 4.061634984759451e-05 1.4812676090308266e-20 3.1085127919317794 4.396109184952715 0.21380860790049766</stand>
        <channel-parameters>0.24099739142557514 1.6194284119636488 0.16689762167737843 0.045331137549788784 0.4201687218107875 3.313937957286848 1.8345248966366063</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.3440729422851785" sigma-channel="3.9023435823478354" sigma-noise="0.15443319089880647" total="6.619006772742198">
        <stand>2.1867220468153458e-07 4.073826175540569e-05 5.160695629505868 9.804021171785976e-05 1.1881056681946362e-21 1.288413040866443 0.0005129457357519844 0.5160695629505868</stand>
        <channel-parameters>0.2709618393186977 3.8556285491588413 0.45283127371864107 0.06164028647385349 0.06159055702871053 0.00039046075218173896 0.27630485100106783</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.797180606262796" sigma-channel="4.011185571293851" sigma-noise="0.15308884479350324" total="7.051265763207742">
        <stand>1.8534669344853153e-08 1.6868797032285483e-05 2.1370242464025813 4.059624444460794e-05 2.5147101269593102e-20 3.1086051717751344 4.396741464960171 0.2137024246402581</stand>
        <channel-parameters>0.24165016509564377 1.5821541039040348 0.16572441323467088 0.4186871913157064 0.04535196149398955 3.40431061297531 1.316758209096626</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.558390570195654" sigma-channel="4.7431843173984305" sigma-noise="0.14934059247053816" total="8.924649466113303">
        <stand>9.672930764833362e-08 6.986177891242362e-06 0.8848080499568838 1.6812851850880658e-05 5.020244751094239e-22 7.505901261663955 0.00035117140840551297 0.08848080499568836</stand>
        <channel-parameters>0.2728685154617865 0.7002909384584632 0.08479955338246992 0.35075093410500374 0.35532996164707337 0.00026066234434437397 4.655798128353365</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865616620927" sigma-channel="8.255731737596477" sigma-noise="0.15527535281058666" total="14.234539881072603">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 4.275920917719799 4.061634984759451e-05 2.4113658751664618e-20 6.2175632769280265 8.792979066927204 0.4275920917719799</stand>
        <channel-parameters>0.24099739142557514 3.2391323741356475 0.16689762167737848 0.0453311375497888 0.4201687218107876 6.628449354092232 3.6693672370864183</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.688300252940898" sigma-channel="7.750180623069795" sigma-noise="0.15443319089880647" total="13.203367434017512">
        <stand>2.1867220468153455e-07 4.073826175540568e-05 10.321495392713464 9.804021171785976e-05 3.7963537808668415e-22 2.5770450951230455 0.001024804312183067 1.0321495392713465</stand>
        <channel-parameters>0.2709618393186977 7.711925847938334 0.45283127371864107 0.06164028647385349 0.06159055702871053 0.0007800939450007739 0.5526566701888826</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.595133075001518" sigma-channel="7.97368880760214" sigma-noise="0.15308884479350324" total="14.073033092474203">
        <stand>1.853466934485316e-08 1.6868797032285483e-05 4.273797245068831 4.059624444460795e-05 3.9270815681282374e-20 6.217747300239093 8.794244323110059 0.42737972450688305</stand>
        <channel-parameters>0.24165016509564383 3.1645753447499247 0.1657244132346709 0.4186871913157064 0.04535196149398954 6.809210757752079 2.6337444440146363</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139572943772" sigma-channel="9.434706614449565" sigma-noise="0.14934059247053816" total="17.821170995765296">
        <stand>9.672930764833361e-08 6.986177891242363e-06 1.7702227516204596 1.681285185088066e-05 1.0019337907684977e-20 15.013098220563315 0.0007000981001558227 0.17702227516204583</stand>
        <channel-parameters>0.2728685154617865 1.4007004887427303 0.0847995533824699 0.3507509341050038 0.35532996164707326 0.000519658513448597 9.312399958180784</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.594351200741619" sigma-channel="8.255258662173597" sigma-noise="0.15527535281058666" total="14.233846485778933">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 4.27608839900008 4.061634984759451e-05 2.4113658751664618e-20 6.217204814885048 8.792471935579353 0.4276088399000078</stand>
        <channel-parameters>0.24099739142557514 3.2389486739967466 0.16689762167737848 0.0453311375497888 0.4201687218107876 6.628067061079875 3.6691556078776144</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.688197344225241" sigma-channel="7.749734757899299" sigma-noise="0.15443319089880647" total="13.203022415240655">
        <stand>2.1867220468153455e-07 4.0738261755405676e-05 10.321425975321553 9.804021171785976e-05 3.7963537808668415e-22 2.576899086196273 0.0010255290850636682 1.0321425975321552</stand>
        <channel-parameters>0.2709618393186977 7.711480014857899 0.45283127371864107 0.06164028647385349 0.06159055702871053 0.0007806456512425765 0.5526253580643846</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.59461849207121" sigma-channel="7.9732322909698885" sigma-noise="0.15308884479350324" total="14.072350455302228">
        <stand>1.853466934485316e-08 1.6868797032285486e-05 4.273964731312866 4.059624444460796e-05 1.7224041965474725e-20 6.217389329113209 8.793736727650248 0.42739647313128654</stand>
        <channel-parameters>0.24165016509564383 3.164397253455354 0.1657244132346709 0.4186871913157064 0.04535196149398954 6.808817736551105 2.6335924268003805</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117233953208514" sigma-channel="9.434166019824358" sigma-noise="0.14934059247053816" total="17.82011653997269">
        <stand>9.672930764833361e-08 6.986177891242365e-06 1.7698183467200428 1.6812851850880658e-05 1.0040489502188477e-21 15.012234422406383 0.0007015945779259583 0.1769818346720042</stand>
        <channel-parameters>0.2728685154617865 1.4006214141921942 0.0847995533824699 0.3507509341050038 0.35532996164707326 0.0005207692969420311 9.311864157198082</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.32460456204483" sigma-channel="13.742295246798198" sigma-noise="0.15527535281058666" total="23.713184741083737">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 7.1265907117329075 4.061634984759451e-05 5.7413473218249085e-22 10.362485974199053 14.654796067762724 0.7126590711732905</stand>
        <channel-parameters>0.2409973914255751 5.398492723513111 0.16689762167737843 0.045331137549788784 0.4201687218107875 11.047288159149602 6.115541518741097</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.81379944243734" sigma-channel="12.897117794534136" sigma-noise="0.15443319089880647" total="21.992974960016692">
        <stand>2.1867220468153455e-07 4.073826175540568e-05 17.20246917303397 9.804021171785976e-05 1.1241602910409124e-22 4.295026488896149 0.0017082487779319791 1.7202469173033967</stand>
        <channel-parameters>0.2709618393186977 12.853061135537082 0.45283127371864107 0.06164028647385349 0.06159055702871053 0.0013003404770818908 0.9210840129399713</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.32505027032555" sigma-channel="13.27171171507695" sigma-noise="0.15308884479350324" total="23.4439616104685">
        <stand>1.853466934485316e-08 1.6868797032285483e-05 7.123051258969857 4.059624444460796e-05 1.1482694643649817e-21 10.362792843356528 14.656904673363494 0.7123051258969856</stand>
        <channel-parameters>0.2416501650956438 5.274232877485017 0.16572441323467088 0.4186871913157064 0.04535196149398954 11.348553589186475 4.3895234009529736</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.196597407961285" sigma-channel="15.705612155613542" sigma-noise="0.14934059247053816" total="29.691026872339673">
        <stand>9.672930764833361e-08 6.986177891242366e-06 2.9502363984932543 1.681285185088064e-05 9.916299225647049e-22 25.021542434886552 0.0011673289928497497 0.29502363984932545</stand>
        <channel-parameters>0.2728685154617865 2.334474456387706 0.08479955338246993 0.3507509341050038 0.35532996164707337 0.0008664677835788065 15.520487996640407</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.324090129945326" sigma-channel="13.741821582692852" sigma-noise="0.15527535281058666" total="23.71249101625563">
        <stand>8.500776725459014e-08 1.6877151350939148e-05 7.126758149466892 4.061634984759452e-05 2.2965389287299634e-21 10.362127512156073 14.654288936414872 0.7126758149466892</stand>
        <channel-parameters>0.2409973914255751 5.398309023374213 0.16689762167737843 0.045331137549788784 0.4201687218107875 11.046905866137243 6.115329889532293</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.81369655132559" sigma-channel="12.89667124824848" sigma-noise="0.15443319089880647" total="21.992629759047905">
        <stand>2.1867220468153455e-07 4.0738261755405676e-05 17.202399773691063 9.804021171785976e-05 7.089778992624607e-22 4.294880479969375 0.0017089735508125804 1.7202399773691062</stand>
        <channel-parameters>0.2709618393186977 12.852615302456647 0.45283127371864107 0.06164028647385349 0.06159055702871053 0.0013008921833236936 0.9210527008154732</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.324535671183003" sigma-channel="13.27125459242342" sigma-noise="0.15308884479350324" total="23.44327864352903">
        <stand>1.853466934485316e-08 1.686879703228548e-05 7.123218701666308 4.059624444460796e-05 8.037886250554873e-21 10.362434872230645 14.656397077903684 0.7123218701666306</stand>
        <channel-parameters>0.2416501650956438 5.274054786190447 0.16572441323467088 0.4186871913157064 0.04535196149398954 11.348160567985504 4.389371383738719</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.19569180066013" sigma-channel="15.705070916660633" sigma-noise="0.14934059247053816" total="29.68997205158252">
        <stand>9.672930764833361e-08 6.986177891242366e-06 2.9498320987409166 1.681285185088064e-05 1.1613753231196358e-21 25.020678636729613 0.0011688254706198854 0.29498320987409177</stand>
        <channel-parameters>0.2728685154617865 2.334395381837171 0.08479955338246993 0.3507509341050038 0.35532996164707337 0.0008675785670722403 15.519952195657709</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.3071716142823737" sigma-channel="1.4995160567199024" sigma-noise="0.15527535281058666" total="2.756029698189334">
        <stand>4.7075081933552e-08 2.3858552087032457e-05 1.0075866072550383 5.741770505423848e-05 1.09946801212947e-20 1.4659182280117486 1.4658586302356331 0.10075866072550387</stand>
        <channel-parameters>0.2409973914255751 0.7632839375616102 0.23593647513091665 0.10437827409462144 0.3648950430920099 1.1050145368049182 0.432550492918268</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.3072249234494815" sigma-channel="1.477465985835501" sigma-noise="0.15443319089880647" total="2.744092235537742">
        <stand>1.36032199090462e-07 2.3862940619424966e-05 1.0075358404384083 5.742826644361427e-05 7.836939094291e-21 1.4657297056099607 1.4661662658600252 0.10075358404384084</stand>
        <channel-parameters>0.2709618393186977 0.7530021707567579 0.26525151859069285 0.40655338371740213 0.10880854939468106 1.1160642210075769 0.22223969944216956</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.3070381910178384" sigma-channel="1.4888334338942038" sigma-noise="0.15308884479350324" total="2.749997527834575">
        <stand>8.538706932114076e-08 2.386246295060065e-05 1.0075148553315747 5.7427116891555616e-05 1.8027830590530213e-20 1.465576375184547 1.4660402633957714 0.10075148553315745</stand>
        <channel-parameters>0.2416501650956438 0.7462032765720257 0.23443240577580052 0.09746200861929685 0.39005718084960705 1.1351261991413344 0.3103181807633813</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.3074121612110683" sigma-channel="1.6002900820183534" sigma-noise="0.14934059247053816" total="2.8120067284539862">
        <stand>1.4274859346141644e-07 2.3861281667505472e-05 1.0077027117114403 5.742427402983892e-05 1.3061565157151667e-20 1.4661173767031506 1.4659574730613367 0.10077027117114402</stand>
        <channel-parameters>0.2728685154617865 0.7974630411718934 0.2896327663047743 0.3969261780767127 0.10776309703844013 1.0881293365320672 0.6429991831844645</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.306422236228341" sigma-channel="1.4990548820225482" sigma-noise="0.15527535281058666" total="2.7551514488816453">
        <stand>4.7075081933552e-08 2.3858552087032457e-05 1.0073496848468815 5.741770505423849e-05 1.8343604693230583e-20 1.4654107571931172 1.4653511248736553 0.10073496848468814</stand>
        <channel-parameters>0.2409973914255751 0.763016629963608 0.23593647513091665 0.10437827409462144 0.3648950430920099 1.1046319618478764 0.43240075281097823</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.3066887740116226" sigma-channel="1.4770315437859542" sigma-noise="0.15443319089880647" total="2.7434075329671948">
        <stand>1.36032199090462e-07 2.3862940619424966e-05 1.0077727325246197 5.742826644361427e-05 4.880145223551172e-22 1.4652241204908074 1.465663479039912 0.10077727325246198</stand>
        <channel-parameters>0.2709618393186977 0.7527396159325085 0.26525151859069285 0.40655338371740213 0.10880854939468106 1.1156814933498829 0.2221630406390539</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.3064986246722454" sigma-channel="1.4883838526236755" sigma-noise="0.15308884479350324" total="2.749301473604898">
        <stand>8.538706932114076e-08 2.3862462950600655e-05 1.0077517226024135 5.742711689155561e-05 3.329981446658447e-21 1.465070422036107 1.4655324597123025 0.10077517226024131</stand>
        <channel-parameters>0.2416501650956438 0.7459489088208341 0.23443240577580052 0.09746200861929685 0.39005718084960705 1.1347330167168692 0.3102110512659124</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.306665789359825" sigma-channel="1.5998094897080455" sigma-noise="0.14934059247053816" total="2.811120787110072">
        <stand>1.4274859346141644e-07 2.3861281667505472e-05 1.0074657569143175 5.7424274029838905e-05 1.3061565157151667e-20 1.465612341867191 1.4654522849394092 0.10074657569143172</stand>
        <channel-parameters>0.2728685154617865 0.797188855947105 0.2896327663047743 0.3969261780767127 0.10776309703844013 1.0877543529284919 0.642777688649196</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.920765459384872" sigma-channel="4.262683981631272" sigma-noise="0.15527535281058666" total="8.129672792078473">
        <stand>4.7075081933552e-08 2.3858552087032453e-05 3.0225228955078074 5.7417705054238485e-05 1.0937266648076451e-20 4.397247213216614 4.397068385344922 0.30225228955078076</stand>
        <channel-parameters>0.24099739142557514 2.289584505086828 0.2359364751309167 0.1043782740946214 0.36489504309200993 3.314661035457713 1.2975017386475143</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.921138580259276" sigma-channel="4.13219934314846" sigma-noise="0.15443319089880647" total="8.062324743467057">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 3.0228444172500946 5.742826644361426e-05 1.2487430424969176e-20 4.396683531710729 4.397996010759962 0.3022844417250094</stand>
        <channel-parameters>0.2709618393186977 2.2587439574460246 0.2652515185906929 0.40655338371740196 0.10880854939468103 3.3478099353650363 0.6666424395233931</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574965799625" sigma-channel="4.212556772198501" sigma-noise="0.15308884479350324" total="8.10329739122588">
        <stand>8.538706932114076e-08 2.3862462950600648e-05 3.0227814371138177 5.742711689155563e-05 3.203671805578299e-20 4.396223172405201 4.3976129865038445 0.3022781437113817</stand>
        <channel-parameters>0.24165016509564377 2.2383554619648853 0.23443240577580043 0.09746200861929685 0.390057180849607 3.4049854149995373 0.9308474127926748</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.92149010641686" sigma-channel="4.519256534456617" sigma-noise="0.14934059247053816" total="8.267587769719459">
        <stand>1.4274859346141642e-07 2.3861281667505472e-05 3.022871176487521 5.742427402983892e-05 6.114534897743528e-21 4.397847095273493 4.397367231062082 0.30228711764875205</stand>
        <channel-parameters>0.2728685154617865 2.392114938290892 0.2896327663047743 0.3969261780767127 0.10776309703844016 3.264013025992626 1.9287760550181252</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016084726206" sigma-channel="4.262197336130782" sigma-noise="0.15527535281058666" total="8.128779685794184">
        <stand>4.7075081933552e-08 2.3858552087032453e-05 3.0222859807979514 5.7417705054238506e-05 1.0937266648076451e-20 4.3967397423979815 4.396560879982944 0.30222859807979513</stand>
        <channel-parameters>0.24099739142557514 2.2893171974888267 0.2359364751309167 0.1043782740946214 0.36489504309200993 3.314278460500671 1.2973519985402244</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.920602427422409" sigma-channel="4.131733381721299" sigma-noise="0.15443319089880647" total="8.061625661523006">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 3.02308130163899 5.742826644361424e-05 1.2487430424969176e-20 4.396177946591574 4.397493223939849 0.302308130163899</stand>
        <channel-parameters>0.2709618393186977 2.258481402621775 0.2652515185906929 0.40655338371740196 0.10880854939468103 3.3474272077073435 0.6665657807202774</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.920035396055134" sigma-channel="4.212080134043573" sigma-noise="0.15308884479350324" total="8.102588792025712">
        <stand>8.538706932114076e-08 2.3862462950600648e-05 3.023018296688147 5.742711689155563e-05 2.1013331197879165e-20 4.395717219256761 4.397105182820377 0.30230182966881464</stand>
        <channel-parameters>0.24165016509564377 2.2381010942136936 0.23443240577580043 0.09746200861929685 0.390057180849607 3.404592232575073 0.9307402832952062</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920743737961489" sigma-channel="4.518746042265449" sigma-noise="0.14934059247053816" total="8.266683875265963">
        <stand>1.4274859346141642e-07 2.3861281667505472e-05 3.022634229389752 5.742427402983892e-05 3.9184695471455e-20 4.3973420604375315 4.396862042940155 0.3022634229389751</stand>
        <channel-parameters>0.2728685154617865 2.3918407530661034 0.2896327663047743 0.3969261780767127 0.10776309703844016 3.2636380423890503 1.9285545604828567</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.841156225014178" sigma-channel="8.479645228137016" sigma-noise="0.15527535281058666" total="16.23287094988148">
        <stand>4.7075081933551995e-08 2.3858552087032457e-05 6.0449273206694345 5.741770505423849e-05 2.1874533296152902e-20 8.79424069102391 8.793883018008854 0.6044927320669434</stand>
        <channel-parameters>0.24099739142557514 4.579035356374655 0.23593647513091667 0.1043782740946214 0.3648950430920099 6.629130783436905 2.5949286072413833</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.84200908188995" sigma-channel="8.205712880918117" sigma-noise="0.15443319089880647" total="16.092196522465184">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 6.045807289684226 5.742826644361427e-05 1.395147399203453e-20 8.793114270861883 8.795740628109867 0.6045807289684225</stand>
        <channel-parameters>0.2709618393186977 4.517356637479924 0.26525151859069285 0.40655338371740196 0.10880854939468103 6.6954285069012265 1.3332465496452282</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.84088014446841" sigma-channel="8.37577054077037" sigma-noise="0.15308884479350324" total="16.17859485615413">
        <stand>8.538706932114077e-08 2.3862462950600648e-05 6.0456813170030275 5.7427116891555616e-05 8.956501822046858e-21 8.792193368236182 8.794972071165958 0.6045681317003028</stand>
        <channel-parameters>0.24165016509564383 4.476583740054175 0.23443240577580043 0.09746200861929685 0.390057180849607 6.809774238786845 1.861641260836615</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607022187094" sigma-channel="8.983739841659368" sigma-noise="0.14934059247053816" total="16.50295892638289">
        <stand>1.4274859346141644e-07 2.386128166750547e-05 6.0456238664331305 5.742427402983892e-05 1.2056829375832308e-21 8.795441673129003 8.794481868063203 0.604562386643313</stand>
        <channel-parameters>0.2728685154617865 4.784092783969388 0.28963276630477436 0.39692617807671265 0.10776309703844013 6.527838560183466 3.8574413627686157</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840406861816524" sigma-channel="8.479155972430032" sigma-noise="0.15527535281058666" total="16.231976421268122">
        <stand>4.7075081933551995e-08 2.3858552087032457e-05 6.044690431942084 5.741770505423849e-05 1.0851146438249078e-20 8.79373322020528 8.793375512646874 0.6044690431942082</stand>
        <channel-parameters>0.24099739142557514 4.578768048776655 0.23593647513091667 0.1043782740946214 0.3648950430920099 6.6287482084798635 2.594778867134094</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.84147291759187" sigma-channel="8.205243600057988" sigma-noise="0.15443319089880647" total="16.091496035955544">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 6.0460441480939435 5.742826644361425e-05 2.9280871341307034e-21 8.792608685742724 8.795237841289756 0.6046044148093941</stand>
        <channel-parameters>0.2709618393186977 4.5170940826556745 0.26525151859069285 0.40655338371740196 0.10880854939468103 6.6950457792435305 1.3331698908421123</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840340563263204" sigma-channel="8.375291108066326" sigma-noise="0.15308884479350324" total="16.17788503625749">
        <stand>8.538706932114077e-08 2.3862462950600648e-05 6.0459181506009 5.7427116891555616e-05 1.997988867995068e-20 8.79168741508774 8.794464267482489 0.6045918150600899</stand>
        <channel-parameters>0.24165016509564383 4.476329372302983 0.23443240577580043 0.09746200861929685 0.390057180849607 6.809381056362379 1.861534131339147</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841860665194417" sigma-channel="8.983226251360895" sigma-noise="0.14934059247053816" total="16.502053301645688">
        <stand>1.4274859346141644e-07 2.3861281667505472e-05 6.045386945321416 5.742427402983892e-05 1.2229069795487056e-20 8.794936638293045 8.793976679941272 0.6045386945321415</stand>
        <channel-parameters>0.2728685154617865 4.783818598744601 0.28963276630477436 0.39692617807671265 0.10776309703844013 6.527463576579888 3.8572198682333476</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.068343906792585" sigma-channel="14.116355641168727" sigma-noise="0.15527535281058666" total="27.045223194220476">
        <stand>4.7075081933551995e-08 2.385855208703246e-05 10.07479987407692 5.741770505423848e-05 2.0094715626387183e-21 14.656898661433644 14.656302528227432 1.0074799874076916</stand>
        <channel-parameters>0.2409973914255751 7.631636491425092 0.23593647513091665 0.10437827409462141 0.3648950430920099 11.048423780742494 4.324831098699876</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.069836425811502" sigma-channel="13.655158289599509" sigma-noise="0.15443319089880647" total="26.808665581079723">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 10.076424466402697 5.7428266443614276e-05 1.435336830456227e-21 14.65502192306342 14.659400117909744 1.0076424466402698</stand>
        <channel-parameters>0.2709618393186977 7.5288402108584584 0.26525151859069285 0.40655338371740196 0.10880854939468104 11.158919935616147 2.222052029807675</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.0679537244555" sigma-channel="13.941935936797618" sigma-noise="0.15308884479350324" total="26.95424832737484">
        <stand>8.538706932114076e-08 2.386246295060065e-05 10.076214503660195 5.742711689155563e-05 5.7413473218249085e-22 14.65348696267749 14.658117517382104 1.0076214503660192</stand>
        <channel-parameters>0.2416501650956438 7.460888110839896 0.23443240577580043 0.09746200861929687 0.3900571808496071 11.349492670503249 3.1026997248952024</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.070762904149994" sigma-channel="14.953272688750102" sigma-noise="0.14934059247053816" total="27.49332223824874">
        <stand>1.4274859346141644e-07 2.386128166750547e-05 10.075960772884079 5.742427402983892e-05 1.7224041965474727e-21 14.658901110269692 14.657301384064693 1.0075960772884078</stand>
        <channel-parameters>0.2728685154617865 7.973396578207383 0.28963276630477436 0.39692617807671277 0.10776309703844013 10.879605939104582 6.428995106435937</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.06759457076386" sigma-channel="14.1158658231617" sigma-noise="0.15527535281058666" total="27.04432838237676">
        <stand>4.7075081933551995e-08 2.385855208703246e-05 10.07456304694228 5.741770505423848e-05 2.0094715626387183e-21 14.65639119061501 14.655795022865457 1.0074563046942278</stand>
        <channel-parameters>0.2409973914255751 7.6313691838270925 0.23593647513091665 0.10437827409462141 0.3648950430920099 11.048041205785452 4.324681358592588</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.069300234344755" sigma-channel="13.65468829136706" sigma-noise="0.15443319089880647" total="26.80796477256688">
        <stand>1.3603219909046197e-07 2.3862940619424963e-05 10.076661263227582 5.742826644361426e-05 2.8706736609124542e-22 14.654516337944264 14.65889733108963 1.0076661263227584</stand>
        <channel-parameters>0.2709618393186977 7.528577656034207 0.26525151859069285 0.40655338371740196 0.10880854939468104 11.158537207958453 2.221975371004559</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067414116082823" sigma-channel="13.941455901535743" sigma-noise="0.15308884479350324" total="26.95353822509622">
        <stand>8.538706932114076e-08 2.386246295060065e-05 10.076451275679686 5.742711689155563e-05 8.612020982737364e-22 14.652981009529048 14.657609713698635 1.0076451275679685</stand>
        <channel-parameters>0.2416501650956438 7.460633743088703 0.23443240577580043 0.09746200861929687 0.3900571808496071 11.349099488078787 3.1025925953977342</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.070016574330243" sigma-channel="14.952758430191265" sigma-noise="0.14934059247053816" total="27.49241626383697">
        <stand>1.4274859346141644e-07 2.386128166750547e-05 10.0757239133735 5.742427402983892e-05 9.186155714919854e-21 14.658396075433727 14.65679619594277 1.00757239133735</stand>
        <channel-parameters>0.2728685154617865 7.9731223929826 0.28963276630477436 0.39692617807671277 0.10776309703844013 10.87923095550101 6.428773611900669</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801712934924235" sigma-channel="1.3587763356916156" sigma-noise="0.15527535281058666" total="2.745104542998569">
        <stand>1.2556212826366314e-08 5.702292340926189e-06 0.24095382695238457 1.3723068297270968e-05 3.645755549358817e-21 2.0430569504372946 1.1968685597107942 0.02409538269523846</stand>
        <channel-parameters>0.2409973914255751 0.1824292069553508 0.056389790552939155 0.07936708477278136 0.45214132835238696 0.9022405911766508 0.8526219352188027</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836469774984161" sigma-channel="1.4970414036243878" sigma-noise="0.15443319089880647" total="2.4110388861351413">
        <stand>1.3371789408960808e-07 3.32603799292728e-05 1.404449066890615 8.004403107969296e-05 1.518586366622688e-20 0.3504686798990219 1.1971197431462817 0.14044490668906146</stand>
        <channel-parameters>0.2709618393186977 1.0495406666816818 0.36970993750709064 0.16010705681220988 0.2603783370702937 0.9112626205484525 0.07523885447816624</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835023756707323" sigma-channel="1.481505078320692" sigma-noise="0.15308884479350324" total="2.401223581978051">
        <stand>6.409817909062986e-08 3.3258546785603224e-05 1.4043708408720628 8.00396194581428e-05 3.329981446658447e-21 0.3503595140725669 1.1970168625650308 0.1404370840872063</stand>
        <channel-parameters>0.2416501650956438 1.0400288665807564 0.32674251403540544 0.23324099241916527 0.15360425590746238 0.9268266605203851 0.1050642392581131</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.38043645912991" sigma-channel="1.6612737779767284" sigma-noise="0.14934059247053816" total="2.9066494308580575">
        <stand>1.6687495309964597e-07 5.7026374658862625e-06 0.2409692485084266 1.3723898870856994e-05 1.3061565157151667e-20 2.0433167530603638 1.1969492645400306 0.024096924850842655</stand>
        <channel-parameters>0.2728685154617865 0.19058632599798137 0.06921969605376012 0.4918277384607265 0.08195992335275734 0.888453882885588 1.26739755771964</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.3793223757939477" sigma-channel="1.3583748754120708" sigma-noise="0.15527535281058666" total="2.744169766121434">
        <stand>1.2556212826366314e-08 5.702292340926189e-06 0.2406236270792247 1.3723068297270976e-05 3.645755549358817e-21 2.0423500257659253 1.196454183317937 0.024062362707922464</stand>
        <channel-parameters>0.2409973914255751 0.18236292311195562 0.056389790552939155 0.07936708477278136 0.45214132835238696 0.9019282200322774 0.8523268658396863</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.8834061245864442" sigma-channel="1.4965940362456216" sigma-noise="0.15443319089880647" total="2.4105729505465865">
        <stand>1.3371789408960808e-07 3.32603799292728e-05 1.4045057097777112 8.004403107969296e-05 1.1511401380258942e-20 0.3503469923794379 1.196709219426724 0.14045057097777108</stand>
        <channel-parameters>0.2709618393186977 1.0491756943647674 0.36970993750709064 0.16010705681220988 0.2603783370702937 0.9109501247245189 0.0752132809384409</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.883259197886567" sigma-channel="1.4810519632158643" sigma-noise="0.15308884479350324" total="2.4007532814869026">
        <stand>6.409817909062986e-08 3.3258546785603224e-05 1.4044274662354157 8.00396194581428e-05 1.8027830590530213e-20 0.3502393452141321 1.1966022425936957 0.1404427466235416</stand>
        <channel-parameters>0.2416501650956438 1.039673189819056 0.32674251403540544 0.23324099241916527 0.15360425590746238 0.926505628415128 0.10502759582905921</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.3795894914182285" sigma-channel="1.6607688661207651" sigma-noise="0.14934059247053816" total="2.9056672188851165">
        <stand>1.6687495309964597e-07 5.702637465886261e-06 0.24063900654425313 1.3723898870856994e-05 1.6334133130591866e-20 2.0426109953616804 1.1965367801657514 0.024063900654425308</stand>
        <channel-parameters>0.2728685154617865 0.19052151976963838 0.06921969605376012 0.4918277384607265 0.08195992335275734 0.8881477100553645 1.2669600924641056</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.1396649535753545" sigma-channel="3.7996396647811252" sigma-noise="0.15527535281058666" total="8.089263728342688">
        <stand>1.2556212826366314e-08 5.702292340926188e-06 0.7225312756194147 1.3723068297270976e-05 2.1960653505980276e-20 6.128463926640515 3.590191302739526 0.07225312756194145</stand>
        <channel-parameters>0.24099739142557514 0.5472213370226572 0.05638979055293914 0.0793670847727814 0.4521413283523868 2.706409402385579 2.5575707362772913</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650700052205239" sigma-channel="4.211636643328439" sigma-noise="0.15443319089880647" total="7.049265486975953">
        <stand>1.3371789408960808e-07 3.326037992927281e-05 4.2134038444791875 8.004403107969295e-05 2.3510817282873e-20 1.0512843521774822 3.5909487057192875 0.4213403844479187</stand>
        <channel-parameters>0.2709618393186977 3.1482570277281305 0.3697099375070906 0.16010705681220985 0.26037833707029373 2.7334753658214233 0.2256909898947733</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.650263921514543" sigma-channel="4.219535432720542" sigma-noise="0.15308884479350324" total="7.053608852577043">
        <stand>6.409817909062985e-08 3.325854678560322e-05 4.213169148899503 8.00396194581428e-05 2.3769177912355124e-20 1.0509583733592658 3.5906359677237565 0.4213169148899502</stand>
        <channel-parameters>0.24165016509564377 3.1197309229805676 0.32674251403540533 0.2332409924191652 0.15360425590746238 2.7801589494558976 0.3151560743452853</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.140462400458408" sigma-channel="4.712807880923194" sigma-noise="0.14934059247053816" total="8.556813894634583">
        <stand>1.6687495309964594e-07 5.702637465886259e-06 0.7225774981958433 1.3723898870857003e-05 6.114534897743528e-21 6.129244501482408 3.590435309245812 0.07225774981958431</stand>
        <channel-parameters>0.2728685154617865 0.5716941717656011 0.0692196960537601 0.49182773846072664 0.08195992335275734 2.6650554758265397 3.8017552079033847</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.1388160369723055" sigma-channel="3.7992090094286337" sigma-noise="0.15527535281058666" total="8.088312181305017">
        <stand>1.2556212826366314e-08 5.702292340926187e-06 0.7222010864754129 1.3723068297270976e-05 1.0937266648076451e-20 6.127757001969144 3.589776926346669 0.07222010864754129</stand>
        <channel-parameters>0.24099739142557514 0.5471550531792619 0.05638979055293914 0.0793670847727814 0.4521413283523868 2.706097031241206 2.557275666898175</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650459197905958" sigma-channel="4.211159632560572" sigma-noise="0.15443319089880647" total="7.048787428243167">
        <stand>1.3371789408960808e-07 3.326037992927281e-05 4.2134604855257916 8.004403107969296e-05 2.0754970568397045e-20 1.0511626646578978 3.5905381819997295 0.42134604855257907</stand>
        <channel-parameters>0.2709618393186977 3.147892055411216 0.3697099375070906 0.16010705681220985 0.26037833707029373 2.7331628699974897 0.225665416355048</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.650020742343442" sigma-channel="4.219058204143531" sigma-noise="0.15308884479350324" total="7.05312857626048">
        <stand>6.409817909062985e-08 3.325854678560322e-05 4.213225772422933 8.00396194581428e-05 2.6525024626831077e-20 1.0508382045008315 3.590221347752422 0.4213225772422932</stand>
        <channel-parameters>0.24165016509564377 3.119375246218868 0.32674251403540533 0.2332409924191652 0.15360425590746238 2.779837917350641 0.3151194309162316</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.139615433842243" sigma-channel="4.712273984642734" sigma-noise="0.14934059247053816" total="8.555813068438237">
        <stand>1.6687495309964594e-07 5.702637465886262e-06 0.7222472669621958 1.3723898870856998e-05 2.816130861355118e-20 6.128538743783723 3.5900228248715336 0.07222472669621957</stand>
        <channel-parameters>0.2728685154617865 0.5716293655372584 0.0692196960537601 0.49182773846072664 0.08195992335275734 2.664749302996317 3.801317742647851</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905445375955" sigma-channel="7.5451840470445095" sigma-noise="0.15527535281058666" total="16.15057440021724">
        <stand>1.2556212826366314e-08 5.702292340926187e-06 1.4448974385608593 1.3723068297270983e-05 2.1874533296152902e-20 12.256574390945344 7.180175417282622 0.1444897438560859</stand>
        <channel-parameters>0.24099739142557514 1.0944095321236167 0.056389790552939155 0.07936708477278138 0.4521413283523868 5.41266261919897 5.114993937865024</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279674336582" sigma-channel="8.368805423153821" sigma-noise="0.15443319089880647" total="14.063416231436555">
        <stand>1.3371789408960808e-07 3.3260379929272806e-05 8.426836012587597 8.004403107969296e-05 1.8085244063748462e-20 2.1025078605951717 7.181692149578797 0.8426836012587596</stand>
        <channel-parameters>0.2709618393186977 6.296331569297805 0.3697099375070907 0.1601070568122099 0.2603783370702937 5.466794483730881 0.4513691930196838</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300406250455746" sigma-channel="8.39550096530761" sigma-noise="0.15308884479350324" total="14.078602703330345">
        <stand>6.409817909062985e-08 3.325854678560321e-05 8.42636661266568 8.00396194581428e-05 1.7224041965474725e-20 2.1018566622893147 7.181064625461846 0.842636661266568</stand>
        <channel-parameters>0.24165016509564383 6.239284007580285 0.3267425140354055 0.23324099241916527 0.15360425590746238 5.560157382859168 0.6302938269760437</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.28050131413233" sigma-channel="9.373026118474517" sigma-noise="0.14934059247053816" total="17.082407295609716">
        <stand>1.6687495309964594e-07 5.70263746588626e-06 1.4449898626665856 1.3723898870857003e-05 2.325245665339088e-20 12.258136124115476 7.180664376304484 0.14449898626665852</stand>
        <channel-parameters>0.2728685154617865 1.1433559404170315 0.06921969605376009 0.49182773846072664 0.08195992335275734 5.329957865237969 7.603291683179003</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056532473466" sigma-channel="7.544750316217649" sigma-noise="0.15527535281058666" total="16.149621237470708">
        <stand>1.2556212826366314e-08 5.702292340926188e-06 1.4445672856287965 1.3723068297270971e-05 3.289792015405673e-20 12.255867466273974 7.179761040889765 0.1444567285628796</stand>
        <channel-parameters>0.24099739142557514 1.0943432482802216 0.056389790552939155 0.07936708477278138 0.4521413283523868 5.412350248054598 5.114698868485906</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.301038815358925" sigma-channel="8.368325321207971" sigma-noise="0.15443319089880647" total="14.062936983371245">
        <stand>1.3371789408960808e-07 3.3260379929272806e-05 8.42689264742236 8.004403107969296e-05 1.6707320706510482e-20 2.1023861730755877 7.181281625859237 0.8426892647422358</stand>
        <channel-parameters>0.2709618393186977 6.29596659698089 0.3697099375070907 0.1601070568122099 0.2603783370702937 5.4664819879069455 0.45134361947995877</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.300163066607611" sigma-channel="8.395021273493855" sigma-noise="0.15308884479350324" total="14.078121455248827">
        <stand>6.409817909062985e-08 3.325854678560322e-05 8.426423229979191 8.00396194581428e-05 1.8601965322712703e-20 2.1017364934308795 7.18065000549051 0.842642322997919</stand>
        <channel-parameters>0.24165016509564383 6.238928330818585 0.3267425140354055 0.23324099241916527 0.15360425590746238 5.55983635075391 0.6302571835469899</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279654351217015" sigma-channel="9.372489241674451" sigma-noise="0.14934059247053816" total="17.081404672569928">
        <stand>1.6687495309964594e-07 5.702637465886262e-06 1.444659667649493 1.3723898870857006e-05 1.2229069795487056e-20 12.257430366416788 7.180251891930206 0.14446596676494922</stand>
        <channel-parameters>0.2728685154617865 1.1432911341886876 0.06921969605376009 0.49182773846072664 0.08195992335275734 5.329651692407745 7.602854217923468</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.797892766362438" sigma-channel="12.555921509312101" sigma-noise="0.15527535281058666" total="26.90752637279173">
        <stand>1.2556212826366314e-08 5.702292340926189e-06 2.4080523037030517 1.3723068297270963e-05 3.1577410270036996e-21 20.427388343351783 11.966820903340087 0.2408052303703051</stand>
        <channel-parameters>0.2409973914255751 1.8239937922582294 0.056389790552939155 0.07936708477278137 0.4521413283523868 9.021000241616829 8.524891539982002</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.835385841242005" sigma-channel="13.9284913286278" sigma-noise="0.15443319089880647" total="23.426448302945346">
        <stand>1.3371789408960808e-07 3.3260379929272806e-05 14.044745573286978 8.004403107969296e-05 3.4448083930949455e-21 3.504139205152091 11.969350074724806 1.4044745573286972</stand>
        <channel-parameters>0.2709618393186977 10.493764291390702 0.36970993750709064 0.16010705681220988 0.26037833707029373 9.111219974276823 0.7522734638528986</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.83392935979317" sigma-channel="13.976886561375803" sigma-noise="0.15308884479350324" total="23.454076176086044">
        <stand>6.409817909062986e-08 3.325854678560322e-05 14.043963234241089 8.00396194581428e-05 2.583606294821209e-21 3.5030543808627126 11.968302835779296 1.4043963234241086</stand>
        <channel-parameters>0.2416501650956438 10.398688120379912 0.3267425140354054 0.23324099241916527 0.15360425590746235 9.26682196073019 1.0504774971503883</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.800553197617365" sigma-channel="15.602864321722887" sigma-noise="0.14934059247053816" total="28.45940987032701">
        <stand>1.6687495309964594e-07 5.702637465886264e-06 2.4082063298454472 1.3723898870856988e-05 2.8706736609124542e-22 20.429991620959566 11.96763646571605 0.2408206329845447</stand>
        <channel-parameters>0.2728685154617865 1.905571631952269 0.0692196960537601 0.4918277384607265 0.08195992335275734 8.883161051119874 12.672006983546495</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.7970438622325" sigma-channel="12.555487113814364" sigma-noise="0.15527535281058666" total="26.90657287135183">
        <stand>1.2556212826366314e-08 5.702292340926191e-06 2.4077222366130413 1.3723068297270971e-05 2.870673660912454e-21 20.426681418680417 11.966406526947228 0.2407722236613041</stand>
        <channel-parameters>0.2409973914255751 1.8239275084148345 0.056389790552939155 0.07936708477278137 0.4521413283523868 9.020687870472454 8.524596470602887</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.83514497117429" sigma-channel="13.928010559418125" sigma-noise="0.15443319089880647" total="23.42596879189559">
        <stand>1.3371789408960808e-07 3.32603799292728e-05 14.044802193396292 8.004403107969296e-05 2.583606294821209e-21 3.5040175176325072 11.96893955100525 1.4044802193396284</stand>
        <channel-parameters>0.2709618393186977 10.49339931907379 0.36970993750709064 0.16010705681220988 0.26037833707029373 9.110907478452893 0.7522478903131733</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.833686164858165" sigma-channel="13.976406339117478" sigma-noise="0.15308884479350324" total="23.453594711832412">
        <stand>6.409817909062986e-08 3.325854678560322e-05 14.044019836833703 8.00396194581428e-05 2.2965389287299634e-21 3.502934212004276 11.967888215807962 1.4044019836833703</stand>
        <channel-parameters>0.2416501650956438 10.398332443618214 0.3267425140354054 0.23324099241916527 0.15360425590746235 9.266500928624936 1.0504408537213348</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.799706243475303" sigma-channel="15.60232680259335" sigma-noise="0.14934059247053816" total="28.458406869380436">
        <stand>1.6687495309964594e-07 5.702637465886264e-06 2.4078762206813495 1.3723898870856986e-05 1.1769762009741063e-20 20.42928586326088 11.967223981341771 0.2407876220681349</stand>
        <channel-parameters>0.2728685154617865 1.9055068257239278 0.0692196960537601 0.4918277384607265 0.08195992335275734 8.88285487828965 12.67156951829096</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.8834254172798317" sigma-channel="1.4872844103186997" sigma-noise="0.15527535281058666" total="2.404873521585533">
        <stand>1.2626088980497913e-07 3.326256508860933e-05 1.4045413279460015 8.004928985792151e-05 3.3012747100493223e-21 0.3506033463307445 1.196622280903915 0.14045413279460012</stand>
        <channel-parameters>0.2409973914255751 1.0641337481196302 0.32893246548203636 0.15339252241071563 0.2339913211901752 0.9020549377609016 0.14619732796880078</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772925047973" sigma-channel="1.4970577149245703" sigma-noise="0.15443319089880647" total="2.410994572599878">
        <stand>2.2337232084319374e-07 3.326492294318217e-05 1.4046400923802123 8.00549642424328e-05 9.128742241701605e-21 0.3502718049237016 1.196841319886092 0.14046400923802121</stand>
        <channel-parameters>0.2709618393186977 1.0496836938438514 0.3697604359497449 0.26076522311882366 0.15980137860754132 0.9110506812573709 0.07519654460270374</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.3801877762873405" sigma-channel="1.239269819327597" sigma-noise="0.15308884479350324" total="2.6878466715726437">
        <stand>9.436516738802689e-08 5.7119165831534815e-06 0.24136105418351841 1.374622988308563e-05 4.4495441744143044e-21 2.043056840141012 1.1968186529536375 0.02413610541835184</stand>
        <channel-parameters>0.2416501650956438 0.17862009596528158 0.056115680470680586 0.450472327955849 0.07954481291104554 0.9266731907089268 0.6118536398800705</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.3804695357541235" sigma-channel="1.6631512315954156" sigma-noise="0.14934059247053816" total="2.907749962147752">
        <stand>8.916655158904811e-09 5.705743258018274e-06 0.24109957987006575 1.3731373232919922e-05 1.131045422399507e-20 2.0434507670093556 1.1967597401958192 0.02410995798700657</stand>
        <channel-parameters>0.2728685154617865 0.19068944141298932 0.06925739474820986 0.08094613844715684 0.4982914742192734 0.8883132055448648 1.2674812507010922</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.883182660422544" sigma-channel="1.4868291054510372" sigma-noise="0.15527535281058666" total="2.40440182925461">
        <stand>1.2626088980497913e-07 3.326256508860932e-05 1.4045979926298204 8.004928985792152e-05 1.799912385392109e-20 0.3504820064997645 1.1962085152735737 0.14045979926298202</stand>
        <channel-parameters>0.2409973914255751 1.0637687242052758 0.32893246548203636 0.15339252241071563 0.2339913211901752 0.9017430270302712 0.14614680829709079</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.8833355783984602" sigma-channel="1.4966102412869202" sigma-noise="0.15443319089880647" total="2.4105278935613965">
        <stand>2.2337232084319374e-07 3.3264922943182165e-05 1.4046967033751305 8.00549642424328e-05 9.128742241701605e-21 0.35014928050848193 1.196429612617376 0.14046967033751304</stand>
        <channel-parameters>0.2709618393186977 1.049319329520957 0.3697604359497449 0.26076522311882366 0.15980137860754132 0.9107372845009168 0.07517098565724044</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793394097264997" sigma-channel="1.2389159459385344" sigma-noise="0.15308884479350324" total="2.6869322548547125">
        <stand>9.436516738802689e-08 5.711916583153484e-06 0.24103085427685933 1.374622988308563e-05 1.914739331828607e-20 2.042350550531854 1.1964043730101122 0.02410308542768593</stand>
        <channel-parameters>0.2416501650956438 0.1785537980279053 0.056115680470680586 0.450472327955849 0.07954481291104554 0.9263524218805279 0.6116420402377596</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379622807202782" sigma-channel="1.662646051426904" sigma-noise="0.14934059247053816" total="2.9067678286104264">
        <stand>8.916655158904811e-09 5.705743258018274e-06 0.2407693161030808 1.3731373232919923e-05 1.131045422399507e-20 2.0427467372943586 1.1963448120835745 0.024076931610308078</stand>
        <channel-parameters>0.2728685154617865 0.19062596476083096 0.06925739474820986 0.08094613844715684 0.4982914742192734 0.8880052188127923 1.2670437566157575</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.650033467305066" sigma-channel="4.236462119809204" sigma-noise="0.15527535281058666" total="7.063610968154748">
        <stand>1.2626088980497918e-07 3.326256508860932e-05 4.213680649442423 8.004928985792152e-05 1.541551755909988e-20 1.051688699161254 3.5894530770814024 0.4213680649442422</stand>
        <channel-parameters>0.24099739142557514 3.192036220444536 0.3289324654820364 0.1533925224107156 0.2339913211901752 2.7058529025520737 0.43854146423469226</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.650490135893027" sigma-channel="4.211554623434327" sigma-noise="0.15443319089880647" total="7.049048214649027">
        <stand>2.233723208431937e-07 3.3264922943182165e-05 4.2139768890552824 8.005496424243282e-05 1.9118686581676947e-20 1.0506928903558852 3.5901122523895594 0.42139768890552826</stand>
        <channel-parameters>0.2709618393186977 3.1486867172086592 0.3697604359497451 0.2607652231188236 0.15980137860754134 2.7328386470156576 0.2255640748626478</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.1397149531023265" sigma-channel="3.413664340639144" sigma-noise="0.15308884479350324" total="7.915306060823197">
        <stand>9.43651673880269e-08 5.7119165831534815e-06 0.7237529572793165 1.3746229883085634e-05 1.3348632523242915e-20 6.128464230813876 3.5900416789173883 0.07237529572793161</stand>
        <channel-parameters>0.24165016509564377 0.5357939899584683 0.0561156804706806 0.45047232795584885 0.07954481291104552 2.779698803298382 1.8353493199979003</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.140561869490294" sigma-channel="4.713470413486661" sigma-noise="0.14934059247053816" total="8.557261814587203">
        <stand>8.916655158904811e-09 5.705743258018274e-06 0.722968470477595 1.3731373232919925e-05 3.393136267198521e-20 6.129648271313069 3.589864292475213 0.07229684704775947</stand>
        <channel-parameters>0.2728685154617865 0.5720048475868096 0.06925739474820984 0.08094613844715684 0.4982914742192735 2.664631629902521 3.8020062580179412</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.649790709059661" sigma-channel="4.23598263777086" sigma-noise="0.15527535281058666" total="7.063129221447353">
        <stand>1.2626088980497918e-07 3.3262565088609316e-05 4.2137373122850414 8.004928985792151e-05 1.541551755909988e-20 1.0515673593302737 3.589039311451063 0.4213737312285041</stand>
        <channel-parameters>0.24099739142557514 3.191671196530182 0.3289324654820364 0.1533925224107156 0.2339913211901752 2.7055409918214446 0.4384909445629825</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.650248420399912" sigma-channel="4.211077484884387" sigma-noise="0.15443319089880647" total="7.048569387214905">
        <stand>2.233723208431937e-07 3.3264922943182165e-05 4.214033498210744 8.00549642424328e-05 1.6362839867200988e-20 1.0505703659406658 3.5897005451208437 0.4214033498210744</stand>
        <channel-parameters>0.2709618393186977 3.1483223528857653 0.3697604359497451 0.2607652231188236 0.15980137860754134 2.732525250259205 0.22553851591718452</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866587638764" sigma-channel="3.4132789716876113" sigma-noise="0.15308884479350324" total="7.914374624003477">
        <stand>9.43651673880269e-08 5.711916583153481e-06 0.7234227681018167 1.3746229883085634e-05 2.4372019381146738e-20 6.1277579412047185 3.5896273989738625 0.07234227681018164</stand>
        <channel-parameters>0.24165016509564377 0.5357276920210923 0.0561156804706806 0.45047232795584885 0.07954481291104552 2.7793780344699828 1.8351377203555896</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.139715142035122" sigma-channel="4.71293570487849" sigma-noise="0.14934059247053816" total="8.556260741719106">
        <stand>8.916655158904811e-09 5.705743258018273e-06 0.7226382174418443 1.3731373232919934e-05 8.612020982737364e-22 6.128944241598073 3.589449364362969 0.07226382174418443</stand>
        <channel-parameters>0.2728685154617865 0.5719413709346514 0.06925739474820984 0.08094613844715684 0.4982914742192735 2.6643236431704502 3.8015687639326066</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945552508351" sigma-channel="8.429276960029327" sigma-noise="0.15527535281058666" total="14.098425089126977">
        <stand>1.2626088980497915e-07 3.326256508860932e-05 8.427389633413272 8.004928985792152e-05 1.5673878188582e-20 2.1033167284070173 7.178699271347637 0.842738963341327</stand>
        <channel-parameters>0.24099739142557514 6.383889928931897 0.3289324654820364 0.1533925224107156 0.2339913211901752 5.411549849738834 0.8770576686335296</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859411088695" sigma-channel="8.368614951521423" sigma-noise="0.15443319089880647" total="14.062965165514383">
        <stand>2.233723208431938e-07 3.326492294318217e-05 8.42798208579247 8.005496424243282e-05 2.1702292876498155e-20 2.1013245185041605 7.180018651144759 0.8427982085792467</stand>
        <channel-parameters>0.2709618393186977 6.297191252255873 0.369760435949745 0.2607652231188236 0.15980137860754134 5.465520595653089 0.4511153702525639</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.27900571999756" sigma-channel="6.767377373397354" sigma-noise="0.15308884479350324" total="15.802241520116496">
        <stand>9.436516738802689e-08 5.711916583153482e-06 1.4473408018639113 1.3746229883085634e-05 2.669726504648583e-20 12.256575316823174 7.179876217863014 0.14473408018639114</stand>
        <channel-parameters>0.24165016509564383 1.0715548309482488 0.0561156804706806 0.45047232795584896 0.07954481291104554 5.559237222182564 3.670592840174645</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700371775358" sigma-channel="9.373359659420199" sigma-noise="0.14934059247053816" total="17.082756716227923">
        <stand>8.916655158904811e-09 5.705743258018274e-06 1.445771796327842 1.3731373232919923e-05 2.3769177912355124e-20 12.258944527768643 7.179521120894304 0.14457717963278416</stand>
        <channel-parameters>0.2728685154617865 1.1439779568475408 0.06925739474820986 0.08094613844715684 0.4982914742192734 5.329109266439008 7.6037937689932145</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299702789581906" sigma-channel="8.428795008701831" sigma-noise="0.15527535281058666" total="14.097942362869572">
        <stand>1.2626088980497915e-07 3.326256508860932e-05 8.42744629004166 8.004928985792152e-05 1.4295954831344022e-20 2.1031953885760375 7.1782855057172945 0.8427446290041658</stand>
        <channel-parameters>0.24099739142557514 6.383524905017539 0.3289324654820364 0.1533925224107156 0.2339913211901752 5.411237939008203 0.8770071489618199</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.300617690919028" sigma-channel="8.368134719391543" sigma-noise="0.15443319089880647" total="14.062485146255247">
        <stand>2.233723208431938e-07 3.326492294318217e-05 8.428038688739587 8.005496424243282e-05 1.8946446162022197e-20 2.101201994088941 7.179606943876045 0.8428038688739585</stand>
        <channel-parameters>0.2709618393186977 6.296826887932978 0.369760435949745 0.2607652231188236 0.15980137860754134 5.4652071988966355 0.45108981130710085</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278157358240788" sigma-channel="6.766988601290649" sigma-noise="0.15308884479350324" total="15.801308441742517">
        <stand>9.436516738802689e-08 5.711916583153481e-06 1.4470106488983545 1.3746229883085634e-05 1.5673878188582e-20 12.255869027214016 7.179461937919488 0.14470106488983542</stand>
        <channel-parameters>0.24165016509564383 1.0714885330108728 0.0561156804706806 0.45047232795584896 0.07954481291104554 5.558916453354165 3.670381240532335</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.27985364802323" sigma-channel="9.372821909321372" sigma-noise="0.14934059247053816" total="17.081753814095805">
        <stand>8.916655158904811e-09 5.705743258018274e-06 1.4454415795110374 1.3731373232919925e-05 4.5815951628162773e-20 12.258240498053642 7.179106192782057 0.14454415795110367</stand>
        <channel-parameters>0.2728685154617865 1.1439144801953813 0.06925739474820986 0.08094613844715684 0.4982914742192734 5.3288012797069335 7.603356274907881</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.83316167019521" sigma-channel="14.033152044424195" sigma-noise="0.15527535281058666" total="23.487048457241865">
        <stand>1.2626088980497915e-07 3.3262565088609316e-05 14.045668281930475 8.004928985792152e-05 8.612020982737364e-22 3.5054874340680353 11.964360863702613 1.404566828193047</stand>
        <channel-parameters>0.2409973914255751 10.639694873581707 0.3289324654820364 0.15339252241071558 0.2339913211901752 9.019145779321176 1.4617459411653126</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.834685115420246" sigma-channel="13.928164381451461" sigma-noise="0.15443319089880647" total="23.42569051371202">
        <stand>2.2337232084319374e-07 3.326492294318217e-05 14.046655684661735 8.00549642424328e-05 1.7224041965474727e-21 3.502166689368529 11.966560516151695 1.4046655684661729</stand>
        <channel-parameters>0.2709618393186977 10.495197298985486 0.36976043594974495 0.2607652231188236 0.15980137860754134 9.109096527169662 0.7518504307724526</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798060074440002" sigma-channel="11.257470901300955" sigma-noise="0.15308884479350324" total="26.32682568398046">
        <stand>9.43651673880269e-08 5.711916583153485e-06 2.4121245758636363 1.3746229883085627e-05 2.0094715626387183e-21 20.427390098168907 11.966322269790515 0.24121245758636364</stand>
        <channel-parameters>0.2416501650956438 1.785902618934623 0.0561156804706806 0.45047232795584896 0.07954481291104555 9.265288447361472 6.117584200410306</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.800885040074153" sigma-channel="15.603065118787043" sigma-noise="0.14934059247053816" total="28.45979747651929">
        <stand>8.916655158904811e-09 5.705743258018275e-06 2.4095095453448034 1.3731373232919913e-05 6.602549420098645e-21 20.431339536376072 11.965730225453093 0.24095095453448026</stand>
        <channel-parameters>0.2728685154617865 1.9066087691951796 0.06925739474820984 0.08094613844715685 0.4982914742192735 8.88174611515432 12.672843783626917</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.832918896172394" sigma-channel="14.032669561360022" sigma-noise="0.15527535281058666" total="23.4865655131464">
        <stand>1.2626088980497915e-07 3.3262565088609316e-05 14.045724923827745 8.004928985792152e-05 1.7224041965474727e-21 3.505366094237055 11.96394709807227 1.404572492382774</stand>
        <channel-parameters>0.2409973914255751 10.639329849667357 0.3289324654820364 0.15339252241071558 0.2339913211901752 9.01883386859055 1.4616954214936035</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.83444338416484" sigma-channel="13.927683481535274" sigma-noise="0.15443319089880647" total="23.425210230936933">
        <stand>2.2337232084319374e-07 3.3264922943182165e-05 14.046712272891694 8.005496424243282e-05 8.612020982737364e-22 3.5020441649533085 11.96614880888298 1.404671227289169</stand>
        <channel-parameters>0.2709618393186977 10.494832934662597 0.36976043594974495 0.2607652231188236 0.15980137860754134 9.108783130413213 0.7518248718269892</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.797211721470557" sigma-channel="11.257081391447919" sigma-noise="0.15308884479350324" total="26.32589226150899">
        <stand>9.43651673880269e-08 5.711916583153482e-06 2.41179450874014 1.3746229883085622e-05 1.7224041965474727e-21 20.426683808559748 11.96590798984699 0.2411794508740141</stand>
        <channel-parameters>0.2416501650956438 1.7858363209972463 0.0561156804706806 0.45047232795584896 0.07954481291104555 9.264967678533075 6.117372600767997</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.800038325100484" sigma-channel="15.602526713093308" sigma-noise="0.14934059247053816" total="28.458794189522532">
        <stand>8.916655158904811e-09 5.705743258018275e-06 2.409179414386662 1.3731373232919918e-05 1.7224041965474727e-21 20.43063550666108 11.965315297340846 0.24091794143866613</stand>
        <channel-parameters>0.2728685154617865 1.9065452925430222 0.06925739474820984 0.08094613844715685 0.4982914742192735 8.881438128422252 12.67240628954158</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.380214335262438" sigma-channel="1.3688681545548451" sigma-noise="0.15527535281058666" total="2.7501510397673887">
        <stand>2.4275177260971024e-08 5.7062973605655695e-06 0.2411237867799726 1.3732706729458777e-05 1.435336830456227e-20 2.0432310958517017 1.1966222809039146 0.02411237867799726</stand>
        <channel-parameters>0.2409973914255751 0.18255747234582867 0.0564293960668487 0.4825756997990692 0.07442022535039564 0.9020549377609013 0.8526945453760681</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.380370144549459" sigma-channel="1.1797157175108868" sigma-noise="0.15443319089880647" total="2.6611540371905997">
        <stand>1.7807618357086136e-07 5.71218193792022e-06 0.2413714484156361 1.374686848268194e-05 5.425573219124539e-21 2.043254781465769 1.1968413198860923 0.024137144841563613</stand>
        <channel-parameters>0.2709618393186977 0.1802468767722027 0.0634944769659397 0.08291955879646959 0.5028744356352037 0.911050681257371 0.43819707383550266</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834535283779463" sigma-channel="1.483203717599504" sigma-noise="0.15308884479350324" total="2.4022336805274658">
        <stand>8.312502525698627e-08 3.326177133099998e-05 1.40450784120656 8.004737961038717e-05 8.15271319699137e-21 0.3502193587122544 1.1968186529536373 0.14045078412065595</stand>
        <channel-parameters>0.2416501650956438 1.040129770730488 0.3267741929922869 0.1431451367335277 0.2502073843340532 0.9266731907089266 0.10502230582218128</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.8836339596244078" sigma-channel="1.5491059525222715" sigma-noise="0.14934059247053816" total="2.443380600428372">
        <stand>1.0955908437121976e-07 3.3265778122389047e-05 1.404676168426912 8.005702230644652e-05 7.607285201418004e-21 0.35070888362434294 1.1967597401958194 0.14046761684269116</stand>
        <channel-parameters>0.2728685154617865 1.1117703631040734 0.40378632946566434 0.25453160391360546 0.1583952269496206 0.888313205544865 0.2173005955193159</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.379365333696731" sigma-channel="1.3684699206779394" sigma-noise="0.15527535281058666" total="2.749218025218897">
        <stand>2.4275177260971024e-08 5.7062973605655695e-06 0.24079355879138054 1.3732706729458775e-05 3.4448083930949457e-22 2.0425237393060156 1.1962085152735733 0.02407935587913805</stand>
        <channel-parameters>0.2409973914255751 0.18249087040891324 0.0564293960668487 0.4825756997990692 0.07442022535039564 0.9017430270302709 0.8523994508608045</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.3795258133417057" sigma-channel="1.179408930858345" sigma-noise="0.15443319089880647" total="2.660262793973392">
        <stand>1.7807618357086136e-07 5.7121819379202184e-06 0.24104121625367309 1.3746868482681933e-05 5.425573219124539e-21 2.042551688838675 1.1964296126173763 0.024104121625367316</stand>
        <channel-parameters>0.2709618393186977 0.18018946568329025 0.0634944769659397 0.08291955879646959 0.5028744356352037 0.9107372845009172 0.43804630240023124</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832106446955386" sigma-channel="1.482751175764632" sigma-noise="0.15308884479350324" total="2.4017638468272007">
        <stand>8.312502525698627e-08 3.326177133099998e-05 1.4045644439334477 8.004737961038717e-05 2.2850562340863138e-20 0.3500994302897898 1.1964043730101122 0.14045644439334473</stand>
        <channel-parameters>0.2416501650956438 1.0397739208681152 0.3267741929922869 0.1431451367335277 0.2502073843340532 0.9263524218805275 0.1049856768695848</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833905924220073" sigma-channel="1.5486421558288246" sigma-noise="0.14934059247053816" total="2.4428989465373556">
        <stand>1.0955908437121976e-07 3.3265778122389047e-05 1.4047328502232979 8.005702230644652e-05 1.1281747487385945e-20 0.3505881949057188 1.1963448120835747 0.14047328502232972</stand>
        <channel-parameters>0.2728685154617865 1.1113849950696557 0.40378632946566434 0.25453160391360546 0.1583952269496206 0.8880052188127926 0.21722485815506373</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.1397939950203355" sigma-channel="3.803087690019789" sigma-noise="0.15527535281058666" total="8.090997757044489">
        <stand>2.4275177260971024e-08 5.706297360565568e-06 0.72304112698629 1.3732706729458787e-05 9.98994433997534e-21 6.12898593100942 3.589453077081402 0.07230411269862894</stand>
        <channel-parameters>0.24099739142557514 0.5476058151005708 0.056429396066848714 0.48257569979906945 0.07442022535039565 2.705852902552073 2.5577885416129402</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.140266093211374" sigma-channel="3.134598750905584" sigma-noise="0.15443319089880647" total="7.799548629343499">
        <stand>1.7807618357086136e-07 5.712181937920217e-06 0.7237841077198416 1.3746868482681943e-05 1.6276719657373617e-20 6.129061251770214 3.59011225238956 0.07237841077198413</stand>
        <channel-parameters>0.2709618393186977 0.5406832192276954 0.0634944769659397 0.08291955879646959 0.5028744356352038 2.7328386470156585 1.3144404500712363</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.650117673771241" sigma-channel="4.220053171067296" sigma-noise="0.15308884479350324" total="7.053801435289874">
        <stand>8.312502525698629e-08 3.326177133099998e-05 4.2135801272661615 8.004737961038715e-05 2.445813959097411e-20 1.050538147714299 3.5900416789173866 0.42135801272661594</stand>
        <channel-parameters>0.24165016509564377 3.120033462329091 0.3267741929922868 0.14314513673352772 0.25020738433405315 2.7796988032983805 0.3150302885139474</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.650658483905564" sigma-channel="4.3559435831780045" sigma-noise="0.14934059247053816" total="7.136279732053881">
        <stand>1.0955908437121976e-07 3.3265778122389047e-05 4.214085187998 8.005702230644652e-05 1.4554315460826143e-20 1.0520059621544051 3.589864292475214 0.4214085187997999</stand>
        <channel-parameters>0.2728685154617865 3.334925721277802 0.40378632946566434 0.2545316039136054 0.15839522694962058 2.664631629902522 0.6518260491936954</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.138944994550905" sigma-channel="3.8026577121426217" sigma-noise="0.15527535281058666" total="8.090046461308589">
        <stand>2.4275177260971024e-08 5.7062973605655695e-06 0.7227109097277696 1.3732706729458787e-05 2.1013331197879165e-20 6.1282785744637325 3.5890393114510615 0.07227109097277694</stand>
        <channel-parameters>0.24099739142557514 0.5475392131636553 0.056429396066848714 0.48257569979906945 0.07442022535039565 2.7055409918214433 2.557493447097677</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.139421763100969" sigma-channel="3.1342523965560667" sigma-noise="0.15443319089880647" total="7.798636471025456">
        <stand>1.7807618357086136e-07 5.712181937920218e-06 0.7234538862880862 1.3746868482681941e-05 5.770054058434033e-21 6.128358159143118 3.589700545120845 0.07234538862880856</stand>
        <channel-parameters>0.2709618393186977 0.5406258081387834 0.0634944769659397 0.08291955879646959 0.5028744356352038 2.7325252502592052 1.3142896786359652</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874788702282" sigma-channel="4.219576058163472" sigma-noise="0.15308884479350324" total="7.053321446881622">
        <stand>8.312502525698629e-08 3.326177133099998e-05 4.213636728153861 8.004737961038717e-05 1.6190599447546244e-20 1.0504182192918337 3.5896273989738616 0.421363672815386</stand>
        <channel-parameters>0.24165016509564377 3.119677612466719 0.3267741929922868 0.14314513673352772 0.25020738433405315 2.7793780344699823 0.3149936595613507</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415115314638" sigma-channel="4.355448808543189" sigma-noise="0.14934059247053816" total="7.135785024212534">
        <stand>1.0955908437121976e-07 3.326577812238904e-05 4.214141867952629 8.005702230644652e-05 2.0066008889778054e-20 1.0518852734357809 3.589449364362969 0.42141418679526277</stand>
        <channel-parameters>0.2728685154617865 3.3345403532433844 0.40378632946566434 0.2545316039136054 0.15839522694962058 2.664323643170451 0.6517503118294433</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.279163486331782" sigma-channel="7.546627616483919" sigma-noise="0.15527535281058666" total="16.151476981578465">
        <stand>2.427517726097103e-08 5.706297360565568e-06 1.4459171272358085 1.3732706729458784e-05 1.997988867995068e-20 12.257618183745995 7.178699271347633 0.1445917127235808</stand>
        <channel-parameters>0.24099739142557514 1.095178329232683 0.05642939606684872 0.4825756997990692 0.07442022535039564 5.411549849738831 5.115429535968249</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280110017886425" sigma-channel="6.187813452667596" sigma-noise="0.15443319089880647" total="15.563882133272712">
        <stand>1.7807618357086142e-07 5.712181937920216e-06 1.4474030866160652 1.3746868482681957e-05 4.357682617265106e-20 12.25777095722688 7.180018651144763 0.1447403086616065</stand>
        <channel-parameters>0.2709618393186977 1.081337732910935 0.0634944769659397 0.0829195587964696 0.5028744356352037 5.46552059565309 2.6288055144248377</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113902025846" sigma-channel="8.395627249637604" sigma-noise="0.15308884479350324" total="14.078443355286673">
        <stand>8.312502525698629e-08 3.326177133099997e-05 8.427188558079889 8.004737961038717e-05 1.7224041965474725e-20 2.1010163312173646 7.179876217863011 0.8427188558079888</stand>
        <channel-parameters>0.24165016509564383 6.239888999726996 0.3267741929922868 0.14314513673352772 0.25020738433405315 5.5592372221825626 0.6300422625515965</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195280520696" sigma-channel="8.655087498159046" sigma-noise="0.14934059247053816" total="14.235513934586686">
        <stand>1.0955908437121977e-07 3.3265778122389047e-05 8.428198719081369 8.005702230644652e-05 2.3596937492700374e-20 2.103951579949498 7.179521120894306 0.8428198719081366</stand>
        <channel-parameters>0.2728685154617865 6.669658758538395 0.4037863294656643 0.2545316039136054 0.1583952269496206 5.32910926643901 1.3036142297052646</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314489565775" sigma-channel="7.546194257859597" sigma-noise="0.15527535281058666" total="16.150523919535473">
        <stand>2.427517726097103e-08 5.706297360565568e-06 1.4455869461923103 1.3732706729458784e-05 8.956501822046858e-21 12.25691082720031 7.178285505717293 0.14455869461923102</stand>
        <channel-parameters>0.24099739142557514 1.0951117272957684 0.05642939606684872 0.4825756997990692 0.07442022535039564 5.4112379390082 5.115134441452986</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.279265691483044" sigma-channel="6.187462552395068" sigma-noise="0.15443319089880647" total="15.562967941100027">
        <stand>1.7807618357086142e-07 5.712181937920218e-06 1.4470729013997898 1.374686848268194e-05 3.2553439314747235e-20 12.257067864599783 7.179606943876048 0.1447072901399789</stand>
        <channel-parameters>0.2709618393186977 1.0812803218220226 0.0634944769659397 0.0829195587964696 0.5028744356352037 5.465207198896638 2.6286547429895664</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.299871012281148" sigma-channel="8.395147622456673" sigma-noise="0.15308884479350324" total="14.07796237711381">
        <stand>8.312502525698629e-08 3.326177133099998e-05 8.427245152760154 8.004737961038717e-05 1.5846118608236747e-20 2.1008964027949 7.179461937919484 0.8427245152760152</stand>
        <channel-parameters>0.24165016509564383 6.239533149864623 0.3267741929922868 0.14314513673352772 0.25020738433405315 5.558916453354162 0.6300056335989997</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300951907247386" sigma-channel="8.654589490484822" sigma-noise="0.14934059247053816" total="14.235017944185673">
        <stand>1.0955908437121977e-07 3.3265778122389047e-05 8.42825539281989 8.005702230644652e-05 1.946316742098644e-20 2.1038308912308734 7.17910619278206 0.8428255392819886</stand>
        <channel-parameters>0.2728685154617865 6.669273390503978 0.4037863294656643 0.2545316039136054 0.1583952269496206 5.328801279706936 1.3035384923410132</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.798322806664434" sigma-channel="12.556371108117126" sigma-noise="0.15527535281058666" total="26.908116512497738">
        <stand>2.427517726097103e-08 5.706297360565572e-06 2.4097517754538345 1.3732706729458773e-05 2.870673660912454e-21 20.429127854061434 11.96436086370261 0.24097517754538336</stand>
        <channel-parameters>0.2409973914255751 1.8252750147421672 0.05642939606684872 0.48257569979906934 0.07442022535039565 9.019145779321176 8.525617528441993</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.79990191603694" sigma-channel="10.283799593418001" sigma-noise="0.15443319089880647" total="25.927123151267946">
        <stand>1.7807618357086136e-07 5.712181937920219e-06 2.412228373029461 1.3746868482681933e-05 4.880145223551172e-21 20.42938389783577 11.966560516151702 0.241222837302946</stand>
        <channel-parameters>0.2709618393186977 1.8022104178219205 0.0634944769659397 0.0829195587964696 0.5028744356352038 9.109096527169665 4.381292266896305</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.833442210445188" sigma-channel="13.976771715697197" sigma-noise="0.15308884479350324" total="23.453616550146204">
        <stand>8.312502525698627e-08 3.326177133099998e-05 14.04533313571741 8.004737961038717e-05 1.1482694643649817e-21 3.501653909221453 11.966322269790515 1.4045333135717406</stand>
        <channel-parameters>0.2416501650956438 10.399696382924201 0.3267741929922868 0.1431451367335277 0.25020738433405315 9.26528844736147 1.0500582279351292</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.835244346762533" sigma-channel="14.404792300839603" sigma-noise="0.14934059247053816" total="23.712586814709553">
        <stand>1.0955908437121977e-07 3.326577812238905e-05 14.047016763749571 8.005702230644652e-05 2.2965389287299634e-21 3.5065457370096214 11.965730225453093 1.4047016763749567</stand>
        <channel-parameters>0.2728685154617865 11.115969474885853 0.40378632946566434 0.2545316039136054 0.15839522694962058 8.881746115154323 2.1726651370540244</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.79747381867775" sigma-channel="12.555937017889885" sigma-noise="0.15527535281058666" total="26.907163079430372">
        <stand>2.427517726097103e-08 5.706297360565572e-06 2.409421680259698 1.373270672945877e-05 5.7413473218249085e-22 20.42842049751575 11.96394709807227 0.24094216802596974</stand>
        <channel-parameters>0.2409973914255751 1.8252084128052517 0.05642939606684872 0.48257569979906934 0.07442022535039565 9.018833868590546 8.525322433926732</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.79905759842144" sigma-channel="10.283447699971362" sigma-noise="0.15443319089880647" total="25.926208530779792">
        <stand>1.7807618357086136e-07 5.712181937920219e-06 2.411898273663631 1.3746868482681928e-05 3.73187575918619e-21 20.428680805208675 11.966148808882986 0.24118982736636313</stand>
        <channel-parameters>0.2709618393186977 1.8021530067330085 0.0634944769659397 0.0829195587964696 0.5028744356352038 9.108783130413213 4.381141495461034</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.83319930961668" sigma-channel="13.976291546974018" sigma-noise="0.15308884479350324" total="23.453135351934588">
        <stand>8.312502525698627e-08 3.326177133099998e-05 14.045389715682665 8.004737961038717e-05 5.7413473218249085e-22 3.5015339807989885 11.965907989846986 1.4045389715682661</stand>
        <channel-parameters>0.2416501650956438 10.39934053306183 0.3267741929922868 0.1431451367335277 0.25020738433405315 9.264967678533075 1.0500215989825323</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.835000962389664" sigma-channel="14.404293595210774" sigma-noise="0.14934059247053816" total="23.71209054138435">
        <stand>1.0955908437121977e-07 3.3265778122389047e-05 14.047073422752527 8.005702230644652e-05 3.4448083930949455e-21 3.5064250482909967 11.965315297340847 1.4047073422752523</stand>
        <channel-parameters>0.2728685154617865 11.115584106851436 0.40378632946566434 0.2545316039136054 0.15839522694962058 8.881438128422253 2.1725893996897723</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="3.7669985473577515e-08" sigma-stand="4.794384703151128e-07" bound="8.177254365975573e-12" sigma-canonical="8.040686432535053e-08" sigma-bias-instability="3.2556234612001923e-08" sigma-total="4.820167870891911e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="9.916141372273342e-08" sigma-stand="7.574024144626212e-06" bound="9.158803358363663e-06" sigma-canonical="1.0619079081993947e-05" sigma-bias-instability="6.225003675477955e-08" sigma-total="7.574929029134747e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="9.361055614267698e-08" sigma-stand="6.068956178037889e-06" bound="8.635415459785667e-06" sigma-bias-instability="5.876540423026028e-08" sigma-total="6.069962553418262e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="1.0303409735361618e-07" sigma-stand="8.9508454077704e-06" bound="1.5372124318185324e-09" sigma-bias-instability="6.468117087790982e-08" sigma-total="8.951672089218195e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.976095808754558e-09" sigma-stand="8.291120898361978e-08" bound="2.407005166983466e-13" sigma-canonical="1.4188792137142203e-08" sigma-bias-instability="5.110432621110318e-09" sigma-total="8.328324452022627e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.262109452182916e-09" sigma-stand="1.0028506564841787e-07" bound="1.149515733677122e-13" sigma-canonical="1.4188672016757093e-08" sigma-bias-instability="5.306842156647086e-09" sigma-total="1.0062043023449148e-07"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.8786565559559e-09" sigma-stand="9.395541672722659e-08" bound="1.3470720957984334e-13" sigma-canonical="1.4188672092160565e-08" sigma-bias-instability="4.988543818813328e-09" sigma-total="9.427122840359042e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.2619529364541582e-07" sigma-stand="1.0963063180725983e-05" bound="1.882783069447473e-09" sigma-canonical="8.90778544381253e-06" sigma-bias-instability="7.922095269349281e-08" sigma-total="1.096407567996836e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="9.361165505543335e-08" sigma-stand="6.068911665144956e-06" bound="8.635415444586184e-06" sigma-canonical="2.426759518452539e-06" sigma-bias-instability="5.876609408891094e-08" sigma-total="6.0699180715318724e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="3.75638828260927e-08" sigma-stand="5.396155695230451e-07" bound="9.095871254703613e-12" sigma-canonical="8.013086126393289e-08" sigma-bias-instability="3.255333249134391e-08" sigma-total="5.41900108526419e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="9.139004421677273e-08" sigma-stand="7.470742399713189e-06" bound="9.635898715471422e-06" sigma-canonical="1.1158517787511947e-05" sigma-bias-instability="5.752836749940928e-08" sigma-total="7.47152284719263e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="1.0781732787107893e-07" sigma-stand="3.116560782393588e-06" bound="9.084260432089678e-06" sigma-bias-instability="6.786904314426944e-08" sigma-total="3.1191636528980506e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="9.524129359319897e-08" sigma-stand="9.039577904224953e-06" bound="1.8343748222592856e-09" sigma-bias-instability="5.995265879573508e-08" sigma-total="9.040278420040723e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.922306928773755e-09" sigma-stand="9.328996290866114e-08" bound="4.685498726927653e-13" sigma-canonical="1.4140102129349871e-08" sigma-bias-instability="5.04776861199304e-09" sigma-total="9.361394589919918e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.088709596573743e-09" sigma-stand="1.0472695210252137e-07" bound="2.1243957908803772e-13" sigma-canonical="1.413998333817476e-08" sigma-bias-instability="5.194440332514492e-09" sigma-total="1.050323240321915e-07"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.060060817492769e-09" sigma-stand="1.0454252888460877e-07" bound="3.1819791386767585e-13" sigma-canonical="1.4139983281329773e-08" sigma-bias-instability="5.166079095758443e-09" sigma-total="1.0484537689342626e-07"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.1663951916955598e-07" sigma-stand="1.1070530436236775e-05" bound="2.2465046792618983e-09" sigma-canonical="8.906857588169623e-06" sigma-bias-instability="7.342245186987043e-08" sigma-total="1.1071388339928985e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.0781709736218005e-07" sigma-stand="3.116498549944557e-06" bound="9.08426041150616e-06" sigma-canonical="5.421863193035828e-06" sigma-bias-instability="6.786889804311895e-08" sigma-total="3.119101461256386e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="3.727342566322657e-08" sigma-stand="4.807731220856998e-07" bound="9.672934547987805e-12" sigma-canonical="7.973238108292565e-08" sigma-bias-instability="3.255563784791267e-08" sigma-total="4.833135346091475e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="9.200519746660594e-08" sigma-stand="7.403437412421413e-06" bound="9.10735033402415e-06" sigma-canonical="1.0619004563431767e-05" sigma-bias-instability="5.837104215390828e-08" sigma-total="7.404239167839194e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="9.870069576431725e-08" sigma-stand="4.353921308151698e-06" bound="8.58582472719772e-06" sigma-bias-instability="6.261888055404176e-08" sigma-total="4.3554900653225695e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="1.0194783246610372e-07" sigma-stand="9.194900423069952e-06" bound="1.2306741633535273e-09" sigma-bias-instability="6.467896800103253e-08" sigma-total="9.195693041833128e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.839471553673138e-09" sigma-stand="8.237944953445992e-08" bound="2.0410581405814335e-13" sigma-canonical="1.4069772601961933e-08" sigma-bias-instability="5.022882628298393e-09" sigma-total="8.273876046644916e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.888594886325754e-09" sigma-stand="9.36037717169844e-08" bound="1.3348296933851967e-13" sigma-canonical="1.4069652613793696e-08" sigma-bias-instability="5.079504831224595e-09" sigma-total="9.392626362584123e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.198251641662094e-09" sigma-stand="1.0044914706223866e-07" bound="1.1227412722757666e-13" sigma-canonical="1.4069652482532145e-08" sigma-bias-instability="5.303870592739726e-09" sigma-total="1.007798616401568e-07"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.2485119469340716e-07" sigma-stand="1.1260480809860107e-05" bound="1.507144737664069e-09" sigma-canonical="8.907274045854018e-06" sigma-bias-instability="7.920959407499054e-08" sigma-total="1.1261451507236427e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="9.870001018281582e-08" sigma-stand="4.354009564297947e-06" bound="8.585824717394549e-06" sigma-canonical="2.4261690627583706e-06" sigma-bias-instability="6.26184455991965e-08" sigma-total="4.35557826789249e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="3.757490918305154e-08" sigma-stand="5.43434578804654e-07" bound="5.40906531516588e-12" sigma-canonical="7.850399606384145e-08" sigma-bias-instability="3.255276940816746e-08" sigma-total="5.457038556184549e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.0959193015824478e-07" sigma-stand="7.912187373072246e-06" bound="9.29236924009802e-06" sigma-canonical="1.1158734376717405e-05" sigma-bias-instability="6.896468604613566e-08" sigma-total="7.913246839678462e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="8.93192393488019e-08" sigma-stand="9.021076689528468e-06" bound="8.761481087540925e-06" sigma-bias-instability="5.6207362147973736e-08" sigma-total="9.021693955817354e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="9.526992279567505e-08" sigma-stand="8.813454707510866e-06" bound="1.2093252502300378e-09" sigma-bias-instability="5.995204493756569e-08" sigma-total="8.814173499950359e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.321752638610513e-09" sigma-stand="1.0188933256859712e-07" bound="9.351972992716129e-14" sigma-canonical="1.3853029583820461e-08" sigma-bias-instability="5.358681249909986e-09" sigma-total="1.0222580942421587e-07"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.822077814908983e-09" sigma-stand="1.0224947938105399e-07" bound="3.3122048202863626e-13" sigma-canonical="1.3852907638616706e-08" sigma-bias-instability="4.959409159334826e-09" sigma-total="1.0253510795327194e-07"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.922264661019147e-09" sigma-stand="1.035920026580204e-07" bound="2.0005762552292936e-13" sigma-canonical="1.3852907666330674e-08" sigma-bias-instability="5.0829725018719935e-09" sigma-total="1.038855757209308e-07"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.1668830742366672e-07" sigma-stand="1.0794930520237971e-05" bound="1.4812081350746348e-09" sigma-canonical="8.907847598352105e-06" sigma-bias-instability="7.343033819137114e-08" sigma-total="1.0795810905736608e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="8.931957638792188e-08" sigma-stand="9.021062667012825e-06" bound="8.761481078269919e-06" sigma-canonical="5.421287222741904e-06" sigma-bias-instability="5.620757424203019e-08" sigma-total="9.021679938919405e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.956634652041194e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.003333331873975976" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941693074917042" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0034458915175789875" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.002908879060958979" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170239363955" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
