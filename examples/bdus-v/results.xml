<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="c7e74ec9a9d51eec3efdc1158c2fe9043ff30af8f41301e48a09aa93af042e31">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="fd5d2b84147ae0bf820779956f605662e998ed8f3ebdcc996057ce1a9ee153a8">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.034188230332885" noise-sigma="3.539110142564428" condition-number="13.982117481119058" rank="23" n-samples="49440" dof="49417" bias-instability="0.1669062030247703" bias-instability-data="0.1669062030247703" quantisation-floor="1.2180032544837293e-108" adequacy-chi2="22.393189040176694" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>-0.22319730949267225 -0.0044157787959060585 0.004924018659065122 -0.001594339895880772 288689.56219812087 -408210.130031399 41.95805388779288 2.8747518355158572 -8.13094188739424 -0.03528046781087387 5.721581215288427 0.01499211247036203 0.016744123433461957 2.534443467113223 -10.583154293579689 -0.503614677165253 13.845351066823595 0.562155414316621 0.19821583916818952 -6.498352703791551 0.0056562179391709926 -0.4889698178462996 0.05524022213407753</coefficients>
      <covariance>
        <row>0.05831259490371693 0.0007419302036443086 -0.00012381911744559538 0.002389181306625617 0.00012915894930753141 0.00035301088153596544 5.421972548565617e-05 -0.01688417609601343 -0.008545899597624999 0.0182095214886113 -0.018965665439950173 0.0013109159350205596 -0.022960875261100158 -2.0200707520938195e-05 6.469368738101672e-05 6.089344995969501e-05 3.815368292392714e-05 -7.47709567281802e-05 -2.705670725069068e-05 -2.1607263001931775e-05 3.010922856381802e-06 5.769969645858422e-05 -5.17124585830535e-06</row>
        <row>0.0007419302036443086 0.0012077428012544334 0.00010325425452106104 -0.00019962068180364356 5.2027044950501724e-05 -1.847282883856605e-05 3.5906365518804023e-06 -0.0017949315275489137 -0.0003257168560173442 0.004213987965538532 0.0010962955417444626 -0.0035514163845425622 0.0002854198097533199 -2.10994566728237e-06 6.66317866302601e-06 5.584711449608178e-06 2.930612008596125e-06 -7.37770355807138e-06 -2.5414335410238727e-06 -2.3356922785971604e-06 1.0981506611119157e-06 5.088368047632502e-06 -3.103752726233549e-07</row>
        <row>-0.00012381911744559538 0.00010325425452106104 0.0021515547351079827 1.3801597533292274e-05 -9.635114119674146e-06 6.89815824143295e-05 5.392519174331278e-06 2.1383219649528805e-05 0.00880782734045946 -0.0005978369657411321 0.0004546988827319056 0.003381614347060868 0.0010427061680145188 -1.8285856135713292e-06 5.3553997592909745e-06 5.935381296946603e-06 3.596106545542214e-06 -6.9270710061942875e-06 -2.7194850055088534e-06 -2.7221505924101553e-06 -1.734964449283526e-07 5.044479881228274e-06 -5.104601479702942e-07</row>
        <row>0.002389181306625617 -0.00019962068180364356 1.3801597533292274e-05 0.0031443991970067655 5.985954178806521e-06 7.693844337930902e-06 8.832407904249667e-06 -0.0007035988971845021 -0.001358426164482196 0.010911520526929036 -0.000505352616181361 0.0056321632658049075 0.00026267942301099124 -5.372216045223841e-07 2.0702424812743005e-06 2.483068975966857e-06 1.7437990774948848e-06 -3.4257341494013337e-06 -1.6687402589651717e-06 -8.067610468816405e-07 -1.4392764283743921e-06 2.828641562007656e-06 -1.0525047823103938e-06</row>
        <row>0.00012915894930753141 5.2027044950501724e-05 -9.635114119674146e-06 5.985954178806521e-06 8.773331246512479 -1.6605451576225225 0.611943095620026 1.0130387888307092e-05 -0.00026679250228760107 8.653582018017155e-05 0.00018566507132648224 -0.00015146306012886544 4.81159568086439e-05 -0.43585430651271295 1.076547072400023 1.0711074975435668 0.5899632670602225 -1.2630252813592988 -0.5304608113813584 -0.4045981772095481 0.08563868697438598 0.9519289022257952 -0.05199740595350099</row>
        <row>0.00035301088153596544 -1.847282883856605e-05 6.89815824143295e-05 7.693844337930902e-06 -1.6605451576225225 14.782190091222061 1.1033134552284982 -0.00022364832008667183 0.00038139234311089124 0.00011585849492813174 -0.0001713844579056214 -0.0001895546953352485 8.466960804175202e-05 -0.40547211349805395 1.1327795590674912 1.2360693363777628 0.823970735954801 -1.4900871183801714 -0.5024768592777157 -0.619063746916623 0.04662559417741382 0.976698714889925 -0.10345531542331378</row>
        <row>5.421972548565617e-05 3.5906365518804023e-06 5.392519174331278e-06 8.832407904249667e-06 0.611943095620026 1.1033134552284982 20.032090093590504 -2.055578927387528e-05 -7.073654913269751e-06 0.000390138238250151 8.753397958452285e-06 -0.0005110829129583962 1.7520313481215793e-05 -0.05687788930178792 0.3070646001049849 0.09572930429560671 0.2386064124601627 -0.37759580134449416 -0.09142788257324341 -0.10370819851436414 -0.22468791763798923 0.28189960553777993 -0.25899048335629316</row>
        <row>-0.01688417609601343 -0.0017949315275489137 2.1383219649528805e-05 -0.0007035988971845021 1.0130387888307092e-05 -0.00022364832008667183 -2.055578927387528e-05 0.08471841899337305 0.0230266519245107 -0.050512395286936324 -0.013289733500053172 0.02318211914741023 -0.00960969937730551 1.0104171826630732e-05 -3.5661555423476115e-05 -2.1345715134232468e-05 -1.2058705987686918e-05 3.358109347372403e-05 8.061547896971683e-06 1.115198875039354e-05 -7.063065507311797e-06 -1.8936117983063304e-05 1.9633777643745744e-06</row>
        <row>-0.008545899597624999 -0.0003257168560173442 0.00880782734045946 -0.001358426164482196 -0.00026679250228760107 0.00038139234311089124 -7.073654913269751e-06 0.0230266519245107 0.7964511419133753 0.20834607183877638 0.034877998800727804 -0.1988729021678557 -0.05607525606071574 -5.89871666643465e-07 -7.487925648185792e-06 1.6325876346990723e-05 -3.4793743868399085e-05 -2.0984286520802958e-05 -1.868276548477463e-05 -1.7579754839990935e-07 5.135008814780031e-06 1.3875761269600165e-05 6.16192198704931e-07</row>
        <row>0.0182095214886113 0.004213987965538532 -0.0005978369657411321 0.010911520526929036 8.653582018017155e-05 0.00011585849492813174 0.000390138238250151 -0.050512395286936324 0.20834607183877638 1.196258111365235 0.00585581592161019 -0.11176044389110511 -0.20917313680126515 -1.0048128487030265e-05 3.39078211123457e-05 5.601034482929442e-05 8.257993983058236e-06 -0.00011844067302783122 -3.587572316369609e-05 -1.1489993264759129e-05 1.8338249083407527e-06 5.8732160385810636e-05 -4.041644409860727e-06</row>
        <row>-0.018965665439950173 0.0010962955417444626 0.0004546988827319056 -0.000505352616181361 0.00018566507132648224 -0.0001713844579056214 8.753397958452285e-06 -0.013289733500053172 0.034877998800727804 0.00585581592161019 0.19271810833699157 -0.0324259777060403 -0.03677229379122591 -3.341219026333184e-06 1.1830326583443908e-05 4.315010944914654e-06 5.0030577493738706e-06 -8.39982079705331e-06 1.0814491507803195e-06 -1.549500390793719e-05 3.7853080368630236e-06 3.1257345521276296e-06 -7.754762043315073e-07</row>
        <row>0.0013109159350205596 -0.0035514163845425622 0.003381614347060868 0.0056321632658049075 -0.00015146306012886544 -0.0001895546953352485 -0.0005110829129583962 0.02318211914741023 -0.1988729021678557 -0.11176044389110511 -0.0324259777060403 1.160350299328909 -0.01028928174116567 1.606453217827244e-05 -5.180639580612979e-05 -0.00011250370289096287 -2.2667991491777394e-05 0.00011478306199673126 7.813563618778202e-05 1.9544063194799035e-05 -5.035314455429115e-05 -0.00010037680299783617 1.5113780715307636e-06</row>
        <row>-0.022960875261100158 0.0002854198097533199 0.0010427061680145188 0.00026267942301099124 4.81159568086439e-05 8.466960804175202e-05 1.7520313481215793e-05 -0.00960969937730551 -0.05607525606071574 -0.20917313680126515 -0.03677229379122591 -0.01028928174116567 0.3154405250416966 -5.655118218719351e-06 1.87584238634631e-05 9.84332214204285e-06 1.3838446588537652e-05 -2.766352535695121e-06 3.1247491866282953e-07 -5.146160282981194e-06 2.8420104317167096e-07 -6.495015905685285e-06 -1.7825739604063506e-06</row>
        <row>-2.0200707520938195e-05 -2.10994566728237e-06 -1.8285856135713292e-06 -5.372216045223841e-07 -0.43585430651271295 -0.40547211349805395 -0.05687788930178792 1.0104171826630732e-05 -5.89871666643465e-07 -1.0048128487030265e-05 -3.341219026333184e-06 1.606453217827244e-05 -5.655118218719351e-06 0.04802180853070925 -0.10184271440545152 -0.11411903966514875 -0.061680852725087255 0.12578855632296995 0.05695560812140178 0.03819311650553485 -0.0017947432032569479 -0.09640731331878837 0.004829523712708088</row>
        <row>6.469368738101672e-05 6.66317866302601e-06 5.3553997592909745e-06 2.0702424812743005e-06 1.076547072400023 1.1327795590674912 0.3070646001049849 -3.5661555423476115e-05 -7.487925648185792e-06 3.39078211123457e-05 1.1830326583443908e-05 -5.180639580612979e-05 1.87584238634631e-05 -0.10184271440545152 0.6216357539748991 0.7479605457043679 0.3059704285797539 -0.7383518961539728 -0.5508296887815404 -0.13142652768414542 -0.06782962066664308 0.4245716680034925 -0.029094149452971608</row>
        <row>6.089344995969501e-05 5.584711449608178e-06 5.935381296946603e-06 2.483068975966857e-06 1.0711074975435668 1.2360693363777628 0.09572930429560671 -2.1345715134232468e-05 1.6325876346990723e-05 5.601034482929442e-05 4.315010944914654e-06 -0.00011250370289096287 9.84332214204285e-06 -0.11411903966514875 0.7479605457043679 6.72371194599696 0.7772383610610561 -4.6106456665756905 -5.684326125580521 -0.1429644154001281 -2.5207563635617523 3.4769939796264193 -0.08600026422660038</row>
        <row>3.815368292392714e-05 2.930612008596125e-06 3.596106545542214e-06 1.7437990774948848e-06 0.5899632670602225 0.823970735954801 0.2386064124601627 -1.2058705987686918e-05 -3.4793743868399085e-05 8.257993983058236e-06 5.0030577493738706e-06 -2.2667991491777394e-05 1.3838446588537652e-05 -0.061680852725087255 0.3059704285797539 0.7772383610610561 0.4056499570540152 -0.5825254398489533 -0.6314614772880716 -0.07807402065692148 -0.2407444987936712 0.4439281544920592 -0.023095920706788845</row>
        <row>-7.47709567281802e-05 -7.37770355807138e-06 -6.9270710061942875e-06 -3.4257341494013337e-06 -1.2630252813592988 -1.4900871183801714 -0.37759580134449416 3.358109347372403e-05 -2.0984286520802958e-05 -0.00011844067302783122 -8.39982079705331e-06 0.00011478306199673126 -2.766352535695121e-06 0.12578855632296995 -0.7383518961539728 -4.6106456665756905 -0.5825254398489533 3.9599314541436716 3.967759478939011 0.16692698756051033 1.6309523284380192 -2.5874812541691963 0.07556391110103589</row>
        <row>-2.705670725069068e-05 -2.5414335410238727e-06 -2.7194850055088534e-06 -1.6687402589651717e-06 -0.5304608113813584 -0.5024768592777157 -0.09142788257324341 8.061547896971683e-06 -1.868276548477463e-05 -3.587572316369609e-05 1.0814491507803195e-06 7.813563618778202e-05 3.1247491866282953e-07 0.05695560812140178 -0.5508296887815404 -5.684326125580521 -0.6314614772880716 3.967759478939011 5.201234204502537 0.07346965893067707 2.167459161651125 -2.886357700028954 0.04807949221148356</row>
        <row>-2.1607263001931775e-05 -2.3356922785971604e-06 -2.7221505924101553e-06 -8.067610468816405e-07 -0.4045981772095481 -0.619063746916623 -0.10370819851436414 1.115198875039354e-05 -1.7579754839990935e-07 -1.1489993264759129e-05 -1.549500390793719e-05 1.9544063194799035e-05 -5.146160282981194e-06 0.03819311650553485 -0.13142652768414542 -0.1429644154001281 -0.07807402065692148 0.16692698756051033 0.07346965893067707 0.08631425329820619 -0.004452431459029624 -0.11673355702538378 0.009732188108012567</row>
        <row>3.010922856381802e-06 1.0981506611119157e-06 -1.734964449283526e-07 -1.4392764283743921e-06 0.08563868697438598 0.04662559417741382 -0.22468791763798923 -7.063065507311797e-06 5.135008814780031e-06 1.8338249083407527e-06 3.7853080368630236e-06 -5.035314455429115e-05 2.8420104317167096e-07 -0.0017947432032569479 -0.06782962066664308 -2.5207563635617523 -0.2407444987936712 1.6309523284380192 2.167459161651125 -0.004452431459029624 1.4118023721345743 -1.3774796776615372 0.024289932660432778</row>
        <row>5.769969645858422e-05 5.088368047632502e-06 5.044479881228274e-06 2.828641562007656e-06 0.9519289022257952 0.976698714889925 0.28189960553777993 -1.8936117983063304e-05 1.3875761269600165e-05 5.8732160385810636e-05 3.1257345521276296e-06 -0.00010037680299783617 -6.495015905685285e-06 -0.09640731331878837 0.4245716680034925 3.4769939796264193 0.4439281544920592 -2.5874812541691963 -2.886357700028954 -0.11673355702538378 -1.3774796776615372 2.2661062269541468 -0.0666997528152315</row>
        <row>-5.17124585830535e-06 -3.103752726233549e-07 -5.104601479702942e-07 -1.0525047823103938e-06 -0.05199740595350099 -0.10345531542331378 -0.25899048335629316 1.9633777643745744e-06 6.16192198704931e-07 -4.041644409860727e-06 -7.754762043315073e-07 1.5113780715307636e-06 -1.7825739604063506e-06 0.004829523712708088 -0.029094149452971608 -0.08600026422660038 -0.023095920706788845 0.07556391110103589 0.04807949221148356 0.009732188108012567 0.024289932660432778 -0.0666997528152315 0.06744524941039386</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="29.98264194387123" rms-held-out="31.887904092098726" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="27.954754649342746" rms-held-out="35.112975652537635" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.03324974810069" rms-held-out="4.399337687719159" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.3059171600879864" rms="3.4027467300456395" flagged="false"/>
        <position-residual position="S02" samples="500" mean="0.20424793733416735" rms="3.6814047889230084" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.041360597032554125" rms="3.5881843178670296" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.3150298005718426" rms="3.705172030452614" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.23352256187635945" rms="3.582920147994549" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.3553647380289462" rms="3.546574135279619" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.01303400083000028" rms="3.5466116061922572" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.35814668171571573" rms="3.542127756818488" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.027383829600296394" rms="3.500749330375366" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.46983060797580123" rms="3.3912004954279693" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.023720833167374167" rms="3.5672716013679358" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.5072740451692184" rms="3.297555300052197" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.2018845588846343" rms="3.7198523324341832" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.25422518539810923" rms="3.8240405914282216" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.09177835709918725" rms="3.491349777211074" flagged="false"/>
        <position-residual position="S16" samples="500" mean="0.15366862244318824" rms="3.4360672353031134" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.16118731854711577" rms="3.4842332516151098" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.05037215982267185" rms="3.7181314331913007" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.03714972506590719" rms="3.524282069028028" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.19040974371672803" rms="3.6097866793624065" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.2815443344230193" rms="3.4472643084402015" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.1312332406559733" rms="3.4934707904107434" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.07920729046091779" rms="3.609212905172285" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.10001514404704182" rms="3.4597021590071515" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.4340779894264415" rms="3.486982511195427" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.0950270787870977" rms="3.6542262145224664" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.6678261506021954" rms="3.8765067050420114" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.7585899350233376" rms="3.949385691554128" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.308937368565239" rms="4.077259207430024" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.084492415189743" rms="4.0705222300839425" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.2733886278001592" rms="3.9088118685073368" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.283760465332307" rms="3.83749895498141" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.6840405045659281" rms="3.7383770161777856" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.6088818143325625" rms="3.6289564254061832" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.9905270754825324" rms="4.072476662542123" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.5606740954099223" rms="3.9271815945559934" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.8974730810150504" rms="4.14048345483346" flagged="false"/>
        <position-residual position="D014" samples="150" mean="2.4988602065714076" rms="4.545704715947233" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.47251580795273185" rms="3.91864373554763" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.790905223111622" rms="3.534160778824407" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.381789994193241" rms="3.62402159524776" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.1302126262744423" rms="3.562674629619072" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-1.0809436389245093" rms="3.5731033920802653" flagged="false"/>
        <position-residual position="D020" samples="300" mean="0.741584591451101" rms="3.5139309348049865" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-3.2377622495405376" rms="4.868231298264918" flagged="false"/>
        <position-residual position="D022" samples="150" mean="3.5029733668779954" rms="4.991593148560511" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.882739089429379" rms="11.477217684285133" flagged="false"/>
        <position-residual position="D024" samples="90" mean="10.992363436846063" rms="11.5253517911701" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.7599449792760424" rms="4.055766190888356" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.670126645709388" rms="3.8479817302085757" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-5.139604966505431" rms="6.102079873390747" flagged="false"/>
        <position-residual position="D028" samples="300" mean="4.857422872853931" rms="6.04590779112077" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-8.05405981990043" rms="8.797227716658396" flagged="false"/>
        <position-residual position="D030" samples="150" mean="8.804316703346558" rms="9.520821300153333" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.15159100620076" rms="9.951976159651563" flagged="false"/>
        <position-residual position="D032" samples="90" mean="8.316271144431084" rms="8.973459431622528" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.8821632874720109" rms="3.5835590899675656" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.9981180004018348" rms="3.6775366481811007" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.731831012084683" rms="4.506454515123061" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.4751227189520293" rms="4.551679099972606" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.992714169527019" rms="6.234291129572373" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.249101564266624" rms="6.404933584951855" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.74321411502396" rms="10.450832498201686" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.156075239041144" rms="10.715843097480038" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.0599684032190524" rms="3.61382363499151" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.289753127495409" rms="3.7815098371154066" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.635169250149005" rms="5.064154615257863" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.401218807912514" rms="4.981819161156138" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.687795570143322" rms="7.585967581130526" flagged="false"/>
        <position-residual position="D046" samples="150" mean="6.690405607592879" rms="7.5998885203909685" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.629560618791004" rms="10.32668673237888" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.97117821302703" rms="9.731879087409208" flagged="false"/>
        <position-residual position="D049" samples="900" mean="-0.6792758541232615" rms="3.5924570652637184" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.9616857116343454" rms="3.721687213399692" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7604374847287545" rms="3.9733624339073272" flagged="false"/>
        <position-residual position="D052" samples="300" mean="2.0126161251973826" rms="4.152217635084197" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-2.7095912151562516" rms="4.572001648691454" flagged="false"/>
        <position-residual position="D054" samples="150" mean="2.6443228314456064" rms="4.726294009168322" flagged="false"/>
        <position-residual position="D055" samples="90" mean="1.5559270668891259" rms="3.8193788145444603" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.7274896311573684" rms="3.51343137544248" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.06098984502023086" rms="3.50230096725773" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.10615251192939468" rms="3.6714404426967566" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.6438182932324708" rms="3.574675625409262" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.5818270307499915" rms="3.773518843838315" flagged="false"/>
        <position-residual position="D061" samples="150" mean="0.7381581491790712" rms="3.4714685282321365" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.5107723751571029" rms="3.410498287743491" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.5451170259620994" rms="4.04463051919442" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.016400901600718498" rms="3.5505876551021416" flagged="false"/>
        <position-residual position="D065" samples="900" mean="0.08908548779436387" rms="3.5023834767365734" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.4862431507499423" rms="3.7057390779226496" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.4235893852310255" rms="3.5802362556714313" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5300192699651234" rms="3.6233316290576756" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.6722015673294663" rms="3.773453347799182" flagged="false"/>
        <position-residual position="D070" samples="150" mean="0.3244314911426045" rms="3.7065745214338244" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.4070724018383771" rms="3.6352342599595624" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.04158806428313255" rms="3.266074431491711" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.4440082956716651" rms="3.621953810196308" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6493454809096875" rms="3.611741128153404" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.1534942074213177" rms="3.5700634397448083" flagged="false"/>
        <position-residual position="D076" samples="300" mean="0.7970560163375922" rms="3.575173629752884" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-1.0127902841195464" rms="3.3933820720608954" flagged="false"/>
        <position-residual position="D078" samples="150" mean="1.1749435322126374" rms="3.8093851397604177" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.9021227962803096" rms="3.6258880636301876" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.07195033482275903" rms="3.014443225967108" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.7534556438113214" rms="3.737016549796737" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.4863856795418542" rms="3.61611182960197" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.9484933765634196" rms="3.7289205906863327" flagged="false"/>
        <position-residual position="D084" samples="300" mean="1.6346845230145846" rms="4.140832663947958" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-1.4787862141383812" rms="3.9459519198786337" flagged="false"/>
        <position-residual position="D086" samples="150" mean="1.1922336095012724" rms="3.2992055415058408" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.030754782492294908" rms="3.227196057003415" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-1.175662945723161" rms="3.4067771183861244" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.4597066699061543" rms="3.5957703965467234" flagged="false"/>
        <position-residual position="D090" samples="900" mean="-0.3717187754518818" rms="3.5700896090994916" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-0.577426127914805" rms="3.5056210907051972" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.4853124769870192" rms="3.5317943280107973" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.5106138053815812" rms="3.8287404030831045" flagged="false"/>
        <position-residual position="D094" samples="150" mean="1.3274274602299556" rms="3.835273027411532" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.4125095484778285" rms="3.556990206289513" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.3456459823064506" rms="3.2322520331949884" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6169369076342264" rms="3.5701534713591605" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.8985543354028778" rms="3.594347832959121" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-1.9872073835722404" rms="4.080432025489923" flagged="false"/>
        <position-residual position="D100" samples="300" mean="1.9124000007141149" rms="4.236407876216505" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-2.2367623630561866" rms="4.6850347658313325" flagged="false"/>
        <position-residual position="D102" samples="150" mean="2.206937911134446" rms="4.540929258785249" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.8278562340128701" rms="3.622103417078302" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-1.137968059600098" rms="3.93330919416401" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="4.464149979890301e-07" sigma="4.829820661758038e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="2.000091304880565e-06" sigma="1.515099131485485e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-6.744706704638984e-05" sigma="6.070208095551078e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="8.39199390400669e-05" sigma="8.951873797691712e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="1.314039109026963e-08" sigma="8.342086979974349e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-1.1763347235126987e-09" sigma="1.0074324740012423e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="3.3333453525634596e-09" sigma="9.438706933602712e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="0.00010278542998642948" sigma="1.0964322727579588e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.9552489934778385" sigma="6.07016362122891e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.1022848579144595" noise-sigma="3.5677372612058558" condition-number="13.982117481119058" rank="23" n-samples="49440" dof="49417" bias-instability="0.131497234362724" bias-instability-data="0.131497234362724" quantisation-floor="2.1956307129929953e-110" adequacy-chi2="21.732162464716307" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>0.23599944209073076 0.0019625426426400586 -0.0038805767159495754 0.013501363153773371 288652.6149574448 -47.59427907648989 408290.84454456496 -2.3844745168703163 0.006359533812451979 -6.73281717855399 0.02937816766418992 0.014641274416274318 -4.822542964112303 2.2803223289232024 0.10027104036792019 7.6802130242318745 -0.9844986012831137 1.149665086111246 12.338335406170817 0.09753745485684154 0.39111754099047863 -1.0472153838962772 5.58587534736918</coefficients>
      <covariance>
        <row>0.07347021987326438 0.004559745933246874 0.0010633981085840713 0.001922759487504068 -0.00019267616817117541 0.00014173876241045644 -0.00013457392609549462 -0.018985314015522094 0.00545528561021855 0.026200002933886843 -0.01879538522885918 -0.00230676215538738 -0.021977972876900117 -4.290386255254964e-05 -1.3740038879239547e-05 9.732134412139643e-05 0.00013771455414208876 -0.00015762745643795815 -6.566217975510216e-05 -1.3432634031586676e-05 -4.965808330932916e-05 0.0001440930777335349 7.132101972179922e-07</row>
        <row>0.004559745933246874 0.00272309541798792 -6.006349168333164e-06 -0.0002659724369512666 1.2447514407304065e-05 1.4545796393650051e-05 2.3185392529213502e-05 0.001384287279629397 0.001346754440903393 0.0048620082280544106 0.0020787934793930624 -0.0037846216310072293 -0.001163408656587571 -5.662199270794462e-06 -1.5489521994005528e-06 1.1365515746033009e-05 1.4578004067565495e-05 -1.7180298827397778e-05 -8.518060423232773e-06 -1.3642179568093873e-06 -5.977652434277249e-06 1.6452873073825853e-05 -1.2725620851740782e-08</row>
        <row>0.0010633981085840713 -6.006349168333164e-06 0.002675264524137751 1.321901318116309e-08 -1.1915926218273923e-06 1.1655977321047066e-05 4.268880913818302e-06 -0.0002638519323523645 0.008374891930791434 -0.0013468157776502466 0.0003998913694636433 0.003542904201459486 0.00033827266397827446 -1.2877010888956722e-06 -1.3200542663781074e-06 3.7158952724387864e-06 4.323786298860531e-06 -6.039074284937275e-06 -2.398893361963966e-06 -1.222598921919746e-06 -1.6399974432310694e-06 4.005244590631e-06 -1.2444068787584988e-07</row>
        <row>0.001922759487504068 -0.0002659724369512666 1.321901318116309e-08 0.002303022431727236 2.7847238195327096e-05 8.796850144041377e-06 5.726154197009473e-05 -0.0011105677395045108 -0.0016934506174383153 0.008720649389746479 -5.73743542781654e-05 0.00411252499481164 -0.0003780032134044528 -2.452185249510523e-06 -6.77089860742601e-07 4.721946146867596e-06 8.186112739698547e-06 -1.0011807376034977e-05 -4.255408954110175e-06 -8.098608208371694e-07 -3.6574163115366647e-06 8.357523244671334e-06 -8.910072070916742e-07</row>
        <row>-0.00019267616817117541 1.2447514407304065e-05 -1.1915926218273923e-06 2.7847238195327096e-05 6.3021611761 -0.8465483189208269 5.442569847037435 -5.892829796330275e-05 -7.342927807274567e-06 -0.00015773099023688888 -7.1516584656322805e-06 3.7986237513705554e-05 -0.00017277881783456806 0.06617130585667454 0.08018076165453727 -0.4234637867759989 -0.9008220331584337 0.8355881094612083 0.15306124572480498 0.08181964850397547 0.31530090213372025 -0.7547333735218454 0.05213266462718729</row>
        <row>0.00014173876241045644 1.4545796393650051e-05 1.1655977321047066e-05 8.796850144041377e-06 -0.8465483189208269 20.43369909225758 0.05185553913454817 1.2959501218143e-05 -0.000257493522536334 -8.703747852558119e-06 -4.298731270752532e-07 -0.0004517717881236615 2.6329728458277747e-05 -0.3345233827284699 -0.26869772663117036 0.7423060024881794 1.084824075012996 -1.2209606941619957 -0.4945621182110293 -0.2918661602707007 -0.39869433071943106 0.9446347749156965 -0.004271648139381539</row>
        <row>-0.00013457392609549462 2.3185392529213502e-05 4.268880913818302e-06 5.726154197009473e-05 5.442569847037435 0.05185553913454817 10.08778100381338 -8.891528800559696e-05 -2.6387326387718696e-06 -0.00022458710348542975 -1.9166825594452228e-05 2.026653009807841e-05 -0.00020242008297261072 0.01904597524117929 -0.004666530439882879 -0.14037953600490513 0.13202239270416993 -0.0878376912488373 0.03639965800002016 -0.004054324730628373 -0.20910576433147499 0.08341089106393788 -0.17800526546331571</row>
        <row>-0.018985314015522094 0.001384287279629397 -0.0002638519323523645 -0.0011105677395045108 -5.892829796330275e-05 1.2959501218143e-05 -8.891528800559696e-05 0.2580140515060842 -0.05073372701075714 -0.1786658904634743 -0.0750379651137118 0.10295122425503644 -0.011237601976173682 -1.5014061575921048e-05 1.8799152104853777e-06 -1.9676287056848904e-06 1.1143268536727065e-05 -1.3800005169642245e-05 6.0338334017796075e-06 -1.2327178453189785e-06 2.623090301238495e-06 4.207676813606734e-06 8.673083665531359e-07</row>
        <row>0.00545528561021855 0.001346754440903393 0.008374891930791434 -0.0016934506174383153 -7.342927807274567e-06 -0.000257493522536334 -2.6387326387718696e-06 -0.05073372701075714 0.6705764319913108 0.15418865574086024 0.0023815692243009013 -0.2432562596588048 -0.02465400773681319 -9.849968127488317e-07 -4.543065691151506e-05 1.530318985004628e-05 1.0711279049665666e-05 -4.85444808504562e-05 -2.7857924650365794e-05 -3.5461852392149274e-06 -5.576347547098396e-06 3.0590352039688196e-05 1.962360669787243e-06</row>
        <row>0.026200002933886843 0.0048620082280544106 -0.0013468157776502466 0.008720649389746479 -0.00015773099023688888 -8.703747852558119e-06 -0.00022458710348542975 -0.1786658904634743 0.15418865574086024 1.1087829903115507 0.02306811540005653 -0.21365107670434533 -0.15489805384201055 6.4229469801141365e-06 -1.0277471405110961e-05 -2.3341526712624652e-05 -3.6589726069035504e-06 -1.9797623901711554e-05 -8.132128753885662e-05 9.374392074454843e-07 -1.6078960823430385e-05 3.720997704231727e-05 3.9985018895399965e-06</row>
        <row>-0.01879538522885918 0.0020787934793930624 0.0003998913694636433 -5.73743542781654e-05 -7.1516584656322805e-06 -4.298731270752532e-07 -1.9166825594452228e-05 -0.0750379651137118 0.0023815692243009013 0.02306811540005653 0.2701589580318702 -0.06907244112965012 -0.029264911189469413 2.015151795042026e-06 9.6380583939561e-08 -2.9773869667259106e-06 -1.5377588391683902e-05 1.1002020964988359e-05 5.149497499755664e-06 1.1182685343935372e-07 -1.1874006713501449e-05 -3.755418483324067e-06 1.1898912882627765e-06</row>
        <row>-0.00230676215538738 -0.0037846216310072293 0.003542904201459486 0.00411252499481164 3.7986237513705554e-05 -0.0004517717881236615 2.026653009807841e-05 0.10295122425503644 -0.2432562596588048 -0.21365107670434533 -0.06907244112965012 1.1510185653273424 -0.00797391062736721 1.2237782956251584e-05 1.6944927432826536e-05 -7.34371860418329e-05 -4.5756502648317114e-05 3.833061390915492e-05 8.234718056234726e-05 2.861952300491222e-06 2.4634993461038937e-05 -0.0001521543882037556 3.2026849847047826e-07</row>
        <row>-0.021977972876900117 -0.001163408656587571 0.00033827266397827446 -0.0003780032134044528 -0.00017277881783456806 2.6329728458277747e-05 -0.00020242008297261072 -0.011237601976173682 -0.02465400773681319 -0.15489805384201055 -0.029264911189469413 -0.00797391062736721 0.2241294476782614 -7.430225117538547e-06 -7.475194367011285e-07 2.028296286282105e-05 2.8009429723474682e-05 -2.0577846261698944e-05 -1.2397202780951551e-05 -2.582117134501375e-06 -1.0253327696720831e-05 2.134883046349524e-05 -1.244664682889832e-05</row>
        <row>-4.290386255254964e-05 -5.662199270794462e-06 -1.2877010888956722e-06 -2.452185249510523e-06 0.06617130585667454 -0.3345233827284699 0.01904597524117929 -1.5014061575921048e-05 -9.849968127488317e-07 6.4229469801141365e-06 2.015151795042026e-06 1.2237782956251584e-05 -7.430225117538547e-06 0.15941816222497326 0.03155986057182203 -0.30333692072588625 -0.3532223190692554 0.4187360103889651 0.20854949816377286 0.03144087407916599 0.15558595773091294 -0.3872160290435137 -0.002143469353142561</row>
        <row>-1.3740038879239547e-05 -1.5489521994005528e-06 -1.3200542663781074e-06 -6.77089860742601e-07 0.08018076165453727 -0.26869772663117036 -0.004666530439882879 1.8799152104853777e-06 -4.543065691151506e-05 -1.0277471405110961e-05 9.6380583939561e-08 1.6944927432826536e-05 -7.475194367011285e-07 0.03155986057182203 0.25135272906227635 0.1554442091780837 -0.10244962042888237 -0.11013679236210983 -0.17888367064217098 -0.012004508191735546 0.03761389565778324 -0.048707373831070475 0.00039607430334077633</row>
        <row>9.732134412139643e-05 1.1365515746033009e-05 3.7158952724387864e-06 4.721946146867596e-06 -0.4234637867759989 0.7423060024881794 -0.14037953600490513 -1.9676287056848904e-06 1.530318985004628e-05 -2.3341526712624652e-05 -2.9773869667259106e-06 -7.34371860418329e-05 2.028296286282105e-05 -0.30333692072588625 0.1554442091780837 5.467876851658094 1.1453249899863125 -3.8830374791635083 -4.549412528028081 -0.11022074321662623 -2.2090650842611605 3.3296676013304696 -0.03692535959481965</row>
        <row>0.00013771455414208876 1.4578004067565495e-05 4.323786298860531e-06 8.186112739698547e-06 -0.9008220331584337 1.084824075012996 0.13202239270416993 1.1143268536727065e-05 1.0711279049665666e-05 -3.6589726069035504e-06 -1.5377588391683902e-05 -4.5756502648317114e-05 2.8009429723474682e-05 -0.3532223190692554 -0.10244962042888237 1.1453249899863125 1.2882828845839354 -1.4191983377202464 -0.8707957212252724 -0.10270428447086674 -0.6173787960919986 1.3166015313467383 -0.012840549952241159</row>
        <row>-0.00015762745643795815 -1.7180298827397778e-05 -6.039074284937275e-06 -1.0011807376034977e-05 0.8355881094612083 -1.2209606941619957 -0.0878376912488373 -1.3800005169642245e-05 -4.85444808504562e-05 -1.9797623901711554e-05 1.1002020964988359e-05 3.833061390915492e-05 -2.0577846261698944e-05 0.4187360103889651 -0.11013679236210983 -3.8830374791635083 -1.4191983377202464 3.875336409434512 3.245319218317951 0.15549937301130828 1.5789109749486676 -2.9790866911081006 0.03440000511444914</row>
        <row>-6.566217975510216e-05 -8.518060423232773e-06 -2.398893361963966e-06 -4.255408954110175e-06 0.15306124572480498 -0.4945621182110293 0.03639965800002016 6.0338334017796075e-06 -2.7857924650365794e-05 -8.132128753885662e-05 5.149497499755664e-06 8.234718056234726e-05 -1.2397202780951551e-05 0.20854949816377286 -0.17888367064217098 -4.549412528028081 -0.8707957212252724 3.245319218317951 4.079385576336063 0.08655357957482118 1.787994994173664 -2.7154850300905307 0.022366441809056448</row>
        <row>-1.3432634031586676e-05 -1.3642179568093873e-06 -1.222598921919746e-06 -8.098608208371694e-07 0.08181964850397547 -0.2918661602707007 -0.004054324730628373 -1.2327178453189785e-06 -3.5461852392149274e-06 9.374392074454843e-07 1.1182685343935372e-07 2.861952300491222e-06 -2.582117134501375e-06 0.03144087407916599 -0.012004508191735546 -0.11022074321662623 -0.10270428447086674 0.15549937301130828 0.08655357957482118 0.07013814967935858 0.037603073242960944 -0.12664896421807256 0.0003381656397010459</row>
        <row>-4.965808330932916e-05 -5.977652434277249e-06 -1.6399974432310694e-06 -3.6574163115366647e-06 0.31530090213372025 -0.39869433071943106 -0.20910576433147499 2.623090301238495e-06 -5.576347547098396e-06 -1.6078960823430385e-05 -1.1874006713501449e-05 2.4634993461038937e-05 -1.0253327696720831e-05 0.15558595773091294 0.03761389565778324 -2.2090650842611605 -0.6173787960919986 1.5789109749486676 1.787994994173664 0.037603073242960944 1.29608835941187 -1.5412493274134909 0.02171022313060645</row>
        <row>0.0001440930777335349 1.6452873073825853e-05 4.005244590631e-06 8.357523244671334e-06 -0.7547333735218454 0.9446347749156965 0.08341089106393788 4.207676813606734e-06 3.0590352039688196e-05 3.720997704231727e-05 -3.755418483324067e-06 -0.0001521543882037556 2.134883046349524e-05 -0.3872160290435137 -0.048707373831070475 3.3296676013304696 1.3166015313467383 -2.9790866911081006 -2.7154850300905307 -0.12664896421807256 -1.5412493274134909 2.891133587483735 -0.03402658659209895</row>
        <row>7.132101972179922e-07 -1.2725620851740782e-08 -1.2444068787584988e-07 -8.910072070916742e-07 0.05213266462718729 -0.004271648139381539 -0.17800526546331571 8.673083665531359e-07 1.962360669787243e-06 3.9985018895399965e-06 1.1898912882627765e-06 3.2026849847047826e-07 -1.244664682889832e-05 -0.002143469353142561 0.00039607430334077633 -0.03692535959481965 -0.012840549952241159 0.03440000511444914 0.022366441809056448 0.0003381656397010459 0.02171022313060645 -0.03402658659209895 0.04489241989308221</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="26.641258000681344" rms-held-out="28.184178915286232" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="24.8074302706653" rms-held-out="30.55699882331011" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.101330534215355" rms-held-out="4.499289245633057" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.023354783027997428" rms="3.476105499821648" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.16477113454831027" rms="3.3838808381472787" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.3391969702317642" rms="3.8600842716985433" flagged="false"/>
        <position-residual position="S04" samples="500" mean="-0.1566771285286741" rms="3.6541898859533815" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.06664639966778907" rms="3.6370616907867657" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.14132173839141515" rms="3.4118950502238454" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.21680414584823965" rms="3.475446451559423" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.01077226756529015" rms="3.56071510258101" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.02743208645114059" rms="3.733716180880257" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.05529921761794654" rms="3.3834322814959896" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.3078727504796799" rms="3.726918516749187" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.00685856180013289" rms="3.5280338773699387" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.022126125916736683" rms="3.556252742065456" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.04930034953592255" rms="3.6368137874332196" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.2805690372153613" rms="3.4920542642753927" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.20285743002703072" rms="3.6262398068684285" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.07539182696811508" rms="3.5912070293389635" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.10269241807652918" rms="3.5060932293266838" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.4439129766273311" rms="3.4040568048753475" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.10278642413678796" rms="3.451690172797498" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.1260858311690498" rms="3.5855406338265947" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.5106912673821853" rms="3.5596771722419454" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.17939070138027802" rms="3.6932501978259906" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.11078527329759069" rms="3.401402266239565" flagged="false"/>
        <position-residual position="D001" samples="900" mean="1.2952577900578035" rms="3.838010065381743" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.0866134469106328" rms="3.666388734558976" flagged="false"/>
        <position-residual position="D003" samples="300" mean="2.957785672682803" rms="4.361698192598219" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-3.4390672118752263" rms="4.871969547103368" flagged="false"/>
        <position-residual position="D005" samples="150" mean="4.255727732786909" rms="5.42702592764612" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-4.433842458063737" rms="5.832790113419814" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.693152306950651" rms="3.578575815110776" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.7911860788008198" rms="3.8136858700570793" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.7626406420313288" rms="3.5721136759858947" flagged="false"/>
        <position-residual position="D010" samples="900" mean="1.1632736522442428" rms="3.81515629085394" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-3.1194446316803806" rms="4.730493546256661" flagged="false"/>
        <position-residual position="D012" samples="300" mean="2.9028707580291666" rms="4.624204489909161" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-3.754237820277922" rms="5.283509307029148" flagged="false"/>
        <position-residual position="D014" samples="150" mean="3.792924047796987" rms="5.290481745240433" flagged="false"/>
        <position-residual position="D015" samples="90" mean="1.7869139296235517" rms="4.059815108938791" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.734771660878323" rms="3.5256260423614556" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.798747712714345" rms="3.6068116888763027" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.7346990286013977" rms="3.572417859689367" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.604857770936839" rms="4.259773798651596" flagged="false"/>
        <position-residual position="D020" samples="300" mean="1.7512782266387887" rms="4.051260642023925" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-4.77502816561659" rms="5.989550699018531" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.108031968193956" rms="6.199312199754345" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.142559743785341" rms="10.753295143547025" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.717094442659942" rms="10.325994438135544" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.3826351357692275" rms="3.757386482091841" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.2994786238628446" rms="3.821491544830289" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.8415820511610974" rms="4.988538249075013" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.768963454106675" rms="5.1509532202557775" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-7.101386336485959" rms="7.769817480691883" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.83558320205691" rms="7.637241410050385" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-8.945391985989687" rms="9.60298680490098" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.15055883704295" rms="10.014988582368195" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-1.1215669609373435" rms="3.585000771057501" flagged="false"/>
        <position-residual position="D034" samples="900" mean="1.292690782021964" rms="3.7405364077073067" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.541210122173652" rms="4.318563232316981" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.6021604085108265" rms="4.306612511993233" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-5.940620787907392" rms="6.78925522469679" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.549318727804348" rms="6.712466127789329" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.96592545742169" rms="10.534534605174048" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.422124007716775" rms="10.053314010736289" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.3192459550336935" rms="3.788267596489639" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.42235117268865" rms="3.6737983351874073" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-2.722550748323556" rms="4.498644915887946" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.2549766662996262" rms="4.833990380566734" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.180861546541564" rms="7.086819003710028" flagged="false"/>
        <position-residual position="D046" samples="150" mean="5.757661495124921" rms="7.021553571832807" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.312900178134441" rms="10.015813011469268" flagged="false"/>
        <position-residual position="D048" samples="90" mean="9.835376841248944" rms="10.40945541585179" flagged="false"/>
        <position-residual position="D049" samples="900" mean="-0.23149770856252871" rms="3.5840955877197564" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.6480177947814809" rms="3.6815207364454836" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7265252507932018" rms="3.8300614322172226" flagged="false"/>
        <position-residual position="D052" samples="300" mean="1.9667952786840033" rms="4.261671395913909" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-1.631928137561772" rms="3.9469655686495404" flagged="false"/>
        <position-residual position="D054" samples="150" mean="1.6786042184685357" rms="4.00710259195341" flagged="false"/>
        <position-residual position="D055" samples="90" mean="0.8847961410647258" rms="3.7458277453278312" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.648120527039282" rms="3.557313760093786" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.0322727663005935" rms="3.7076359456316395" flagged="false"/>
        <position-residual position="D058" samples="900" mean="1.0355240834905999" rms="3.6760513845733813" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.7743570065358654" rms="4.528738637178288" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.308250261208741" rms="4.962762476562158" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-3.6063087953953072" rms="5.005555929969274" flagged="false"/>
        <position-residual position="D062" samples="150" mean="4.0019519222551025" rms="5.359945319250092" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.343949137139134" rms="4.192083353147779" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.963170510600321" rms="4.1354329165460015" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.10574057442136109" rms="3.434987456924274" flagged="false"/>
        <position-residual position="D066" samples="900" mean="-0.14045919000636786" rms="3.57241828277088" flagged="false"/>
        <position-residual position="D067" samples="300" mean="0.704374561610166" rms="3.7662916126522616" flagged="false"/>
        <position-residual position="D068" samples="300" mean="-0.17250407143728808" rms="3.4665447816890107" flagged="false"/>
        <position-residual position="D069" samples="150" mean="0.38416350225452334" rms="3.7412594296333883" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.8238059026189148" rms="3.75301312947532" flagged="false"/>
        <position-residual position="D071" samples="90" mean="-0.2823729761876166" rms="3.7029708775357926" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.23173705604858696" rms="3.448868519170924" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.8831700207520043" rms="3.648054761531531" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6390728912956547" rms="3.583681292963691" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.8533181188977323" rms="4.059259313128539" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.8988053863868117" rms="4.115595531926681" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.183705214294605" rms="3.97504615555304" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.4944564879406244" rms="4.119472543356551" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.2344259944511577" rms="3.831098385896449" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8025551013415679" rms="3.36218989571607" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.17665853741345927" rms="3.6281579218539375" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.5929332696832716" rms="3.6719074719735483" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.654518656374421" rms="3.5256453154594043" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.23165763268480077" rms="3.4260970605084617" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.46008465136401355" rms="3.5212661435046835" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.2272237838478759" rms="3.2529054388123617" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.12225794233381748" rms="3.677871309250581" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.21264930278994143" rms="3.509537949268784" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.7719140074041206" rms="3.792198618564585" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.2529448493733071" rms="3.6533723668663107" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.5600687974365428" rms="3.8860817448226608" flagged="false"/>
        <position-residual position="D092" samples="300" mean="2.0992993995314464" rms="4.138675280958778" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.2314625413855538" rms="4.228874002310219" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.3296173330163583" rms="4.179973776959465" flagged="false"/>
        <position-residual position="D095" samples="90" mean="1.2015326293185353" rms="3.469743127839754" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.780001979554072" rms="4.055905935592472" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-1.240662792341027" rms="3.824229678027355" flagged="false"/>
        <position-residual position="D098" samples="900" mean="1.1070571315212874" rms="3.664517685832422" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-3.294955643155845" rms="4.611167510693482" flagged="false"/>
        <position-residual position="D100" samples="300" mean="3.640381404722575" rms="5.226992903666911" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-4.5191069492721" rms="5.716452464834564" flagged="false"/>
        <position-residual position="D102" samples="150" mean="4.842097094893688" rms="6.110151477709375" flagged="false"/>
        <position-residual position="D103" samples="90" mean="1.8698092639097013" rms="3.9168976150090775" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-2.1479010723996907" rms="3.802185138871042" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.719783553385273e-07" sigma="5.420842343498833e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="1.9999130131717586e-06" sigma="1.494248364932277e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="8.608796753202582e-05" sigma="3.1193101658561033e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-9.518441857399255e-05" sigma="9.040317867165323e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-2.431272303235832e-08" sigma="9.363962585267914e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="3.2695644704799e-09" sigma="1.0505655923479587e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="1.4245015532929034e-08" sigma="1.0486939351462902e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="1.5706797572477296" sigma="1.1071436649807279e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.9554025292247761" sigma="3.1192479765092626e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.011496300688121" noise-sigma="3.5221351296824897" condition-number="13.982117481119058" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.2977898095603672e-107" adequacy-chi2="11.654497627734711" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>-0.26551823312652445 0.0004859570415303898 -0.006861785855241344 0.000823318846232505 288622.3774667269 408268.8599056852 -33.78151961895924 1.896529654629903 5.4039111647042875 -0.008043105480781411 3.828325932463798 -0.05699262313368888 -0.010537001757795449 -2.6218142579532886 -11.05768961085285 -0.6195982199496434 -16.981858246636133 0.7211710705445186 0.3072559809038811 -7.9060544429100865 0.07925487545998917 -0.8143331689470094 0.10950074677077203</coefficients>
      <covariance>
        <row>0.058394236689839424 0.0008960929369538838 0.0016574340746768853 0.0018201726258610528 8.051604568157183e-05 -0.00020787441594473935 0.00012005371538963863 -0.018098005391185532 0.02302969816359137 0.015977314915633242 -0.019546783232258787 -0.0034327925440132186 -0.021931068702165383 -1.5301230410725274e-05 -6.972225652860249e-05 5.630762476836573e-05 3.911471881104483e-05 -7.351973978376585e-05 -2.8624489613466407e-05 8.469831623320202e-06 -4.342955373456987e-06 7.750791249298132e-05 -1.1402339967240522e-05</row>
        <row>0.0008960929369538838 0.0012441619579373025 -0.0001694842866275175 -0.00017850168381758352 4.595570271417592e-05 3.0099770925695017e-05 9.700062026007648e-06 -0.00261991956631532 0.0052556198729601065 0.006429908607725241 0.0007724454221822072 -0.0064664235817847495 0.0004972984717134084 -1.6583876235270986e-06 -6.683724486978272e-06 5.410141735854093e-06 3.238602394018436e-06 -6.708702110127257e-06 -3.1653326511535357e-06 1.0167295367014845e-06 -3.9772796447604806e-07 7.335195077108678e-06 -8.881348542176437e-07</row>
        <row>0.0016574340746768853 -0.0001694842866275175 0.0021845835727542784 3.6457589768314704e-05 2.7224470693176783e-05 5.251724632520414e-05 -3.34144734187647e-06 -0.0006500361814752289 0.008330434828528958 -0.0030443724024969226 -0.0005279034159081348 0.004283322969452816 0.0008871107664849388 4.0947411625355675e-07 1.1844826797683423e-06 -1.9176149423879456e-06 -7.889607411010465e-07 2.467114780108483e-06 1.171937335710378e-06 -7.537322579047178e-07 3.566946018067646e-07 -3.1754593680308438e-06 3.186025713350779e-07</row>
        <row>0.0018201726258610528 -0.00017850168381758352 3.6457589768314704e-05 0.0030269644595018216 8.542249115453332e-06 -2.4450139793986716e-07 1.1785334010220825e-05 -8.325182213542307e-05 -0.0019216277096481657 0.007563015006522308 -0.000179076829082547 0.004927990405733737 0.0004933398793159341 -5.411347544154578e-07 -3.0710587201741393e-06 1.7479473986672428e-06 1.8780651692845392e-06 -2.758127203277856e-06 -8.240708886259361e-07 4.312459244912924e-07 -7.658966283586854e-07 3.276606085013637e-06 -1.3421540955955957e-06</row>
        <row>8.051604568157183e-05 4.595570271417592e-05 2.7224470693176783e-05 8.542249115453332e-06 7.600280983436435 4.179178425386405 1.6181718928665971 4.541699444751982e-06 0.0002168501896428221 1.2478608530599271e-05 0.00014296956593569282 -1.6272412731110388e-07 5.74825818229153e-05 -0.3252559233665539 -1.0481286940914476 0.9221144019972061 0.51071020368738 -1.1917478930785035 -0.5530949741954437 0.16830390733917686 -0.032514930409040396 1.2826328293500802 -0.14720350610531957</row>
        <row>-0.00020787441594473935 3.0099770925695017e-05 5.251724632520414e-05 -2.4450139793986716e-07 4.179178425386405 10.846960832949483 -1.1938276726114356 0.00012289803777248872 0.0002658017169273555 2.499327380356284e-06 0.00010327204748749177 -5.2607461894008575e-06 -6.0705260510759214e-05 0.16753152782298053 0.5203057608626018 -0.583242758301475 -0.3650053572507173 0.7627709486682838 0.31843143788932415 -0.24770498592077186 0.046721713061651425 -0.9636765807819522 0.11365213437914784</row>
        <row>0.00012005371538963863 9.700062026007648e-06 -3.34144734187647e-06 1.1785334010220825e-05 1.6181718928665971 -1.1938276726114356 21.13903852667441 -3.838107601855332e-05 1.444216262784827e-05 0.00024211125914441801 3.6637825307619536e-05 0.00034214303371592366 5.331846679122738e-05 -0.1520230337331993 -0.8500970042268627 0.5318991459652925 0.5336209231674461 -0.9352430135252429 -0.33694723001613314 0.11338322293028251 -0.28320989515606304 1.0042131120703532 -0.36319199988269796</row>
        <row>-0.018098005391185532 -0.00261991956631532 -0.0006500361814752289 -8.325182213542307e-05 4.541699444751982e-06 0.00012289803777248872 -3.838107601855332e-05 0.09317491669307687 -0.06960170044964936 -0.07288519340315558 -0.011004717356237736 0.058420656104363 -0.011408357083474872 7.003606734277797e-06 3.0029028283339355e-05 -1.9210433054926097e-05 -1.4187987099289534e-05 2.1586217689444036e-05 1.0290759907554667e-05 -4.773777395253824e-06 2.7821158227462144e-06 -2.6102177985674876e-05 3.6616898495468906e-06</row>
        <row>0.02302969816359137 0.0052556198729601065 0.008330434828528958 -0.0019216277096481657 0.0002168501896428221 0.0002658017169273555 1.444216262784827e-05 -0.06960170044964936 0.7908729495043038 0.22877982677270586 -0.05958803800897434 -0.17270239779967078 -0.0568683821059964 -2.6956029596893073e-06 -2.523864340696982e-05 1.1574793783113888e-05 2.6591494557155147e-05 -9.430656417543093e-06 -6.709176179638817e-06 1.6696777836302414e-07 -4.561783860047205e-06 1.3794301961900975e-05 -1.2472188116254248e-06</row>
        <row>0.015977314915633242 0.006429908607725241 -0.0030443724024969226 0.007563015006522308 1.2478608530599271e-05 2.499327380356284e-06 0.00024211125914441801 -0.07288519340315558 0.22877982677270586 1.1575478907156511 0.009475294228465858 -0.3928733445914882 -0.1684903639059421 -1.4487904219129356e-06 -5.4358800957430455e-06 5.509000096580604e-06 3.510063566877649e-06 2.526241172453596e-05 -1.3395611653628044e-05 1.4145140223059718e-06 -1.5088490553778664e-05 1.2765253445968392e-05 -1.2371004733858918e-06</row>
        <row>-0.019546783232258787 0.0007724454221822072 -0.0005279034159081348 -0.000179076829082547 0.00014296956593569282 0.00010327204748749177 3.6637825307619536e-05 -0.011004717356237736 -0.05958803800897434 0.009475294228465858 0.19440510290146126 -0.028980238405634746 -0.03518200707324736 -4.54021712815932e-06 -2.050744266843708e-05 1.22150225872156e-05 8.51116732376536e-06 -1.719299198730598e-05 -3.6971814869062794e-06 1.0456480625523666e-05 -2.3754256089564415e-06 1.9672887310432822e-05 -3.2323744381654586e-06</row>
        <row>-0.0034327925440132186 -0.0064664235817847495 0.004283322969452816 0.004927990405733737 -1.6272412731110388e-07 -5.2607461894008575e-06 0.00034214303371592366 0.058420656104363 -0.17270239779967078 -0.3928733445914882 -0.028980238405634746 1.1721483305254599 -0.0005210302735790596 2.311507101056864e-07 -8.698604258046208e-07 -4.315867114664842e-06 -2.4565020308606085e-07 -1.892040926201776e-05 1.4396456825789291e-05 -1.837842003093901e-06 2.9439545017890303e-05 -1.0958578718988791e-05 -1.2484247302598218e-06</row>
        <row>-0.021931068702165383 0.0004972984717134084 0.0008871107664849388 0.0004933398793159341 5.74825818229153e-05 -6.0705260510759214e-05 5.331846679122738e-05 -0.011408357083474872 -0.0568683821059964 -0.1684903639059421 -0.03518200707324736 -0.0005210302735790596 0.306467029731043 -6.7956229283824955e-06 -3.0391058200402977e-05 2.851733801990822e-05 1.874322625909337e-05 -3.495864625648042e-05 -1.7329015823771492e-05 2.9632035873753646e-06 -3.907061176237151e-06 3.8911361559397385e-05 -5.357657375453952e-06</row>
        <row>-1.5301230410725274e-05 -1.6583876235270986e-06 4.0947411625355675e-07 -5.411347544154578e-07 -0.3252559233665539 0.16753152782298053 -0.1520230337331993 7.003606734277797e-06 -2.6956029596893073e-06 -1.4487904219129356e-06 -4.54021712815932e-06 2.311507101056864e-07 -6.7956229283824955e-06 0.03752126380381096 0.09896280970723068 -0.09996815123915438 -0.05427573501915969 0.11898499046493093 0.05906193767475445 -0.015964376709234306 0.009358993335110607 -0.12760171584854033 0.013822161259148433</row>
        <row>-6.972225652860249e-05 -6.683724486978272e-06 1.1844826797683423e-06 -3.0710587201741393e-06 -1.0481286940914476 0.5203057608626018 -0.8500970042268627 3.0029028283339355e-05 -2.523864340696982e-05 -5.4358800957430455e-06 -2.050744266843708e-05 -8.698604258046208e-07 -3.0391058200402977e-05 0.09896280970723068 0.7717814862236422 -0.3094725471950883 -0.37497630328440174 0.35853639866607573 0.09514035328703938 -0.07360271077899934 0.11155376462049252 -0.6083229990189619 0.08027975846698387</row>
        <row>5.630762476836573e-05 5.410141735854093e-06 -1.9176149423879456e-06 1.7479473986672428e-06 0.9221144019972061 -0.583242758301475 0.5318991459652925 -1.9210433054926097e-05 1.1574793783113888e-05 5.509000096580604e-06 1.22150225872156e-05 -4.315867114664842e-06 2.851733801990822e-05 -0.09996815123915438 -0.3094725471950883 5.412866149281889 0.6501669912637688 -3.5054530570679647 -4.384385620512009 0.02905179902353017 -2.2230265070261064 3.3327610688602496 -0.12730838661782723</row>
        <row>3.911471881104483e-05 3.238602394018436e-06 -7.889607411010465e-07 1.8780651692845392e-06 0.51071020368738 -0.3650053572507173 0.5336209231674461 -1.4187987099289534e-05 2.6591494557155147e-05 3.510063566877649e-06 8.51116732376536e-06 -2.4565020308606085e-07 1.874322625909337e-05 -0.05427573501915969 -0.37497630328440174 0.6501669912637688 0.4304596897183161 -0.4851446320659979 -0.5073951142176553 0.03428453579117382 -0.26623069760949064 0.5785582897835319 -0.050984524199159324</row>
        <row>-7.351973978376585e-05 -6.708702110127257e-06 2.467114780108483e-06 -2.758127203277856e-06 -1.1917478930785035 0.7627709486682838 -0.9352430135252429 2.1586217689444036e-05 -9.430656417543093e-06 2.526241172453596e-05 -1.719299198730598e-05 -1.892040926201776e-05 -3.495864625648042e-05 0.11898499046493093 0.35853639866607573 -3.5054530570679647 -0.4851446320659979 3.071825023136078 2.855160379126438 -0.04606475533359651 1.1638856333729652 -2.355468334952868 0.12823791360687462</row>
        <row>-2.8624489613466407e-05 -3.1653326511535357e-06 1.171937335710378e-06 -8.240708886259361e-07 -0.5530949741954437 0.31843143788932415 -0.33694723001613314 1.0290759907554667e-05 -6.709176179638818e-06 -1.3395611653628044e-05 -3.6971814869062794e-06 1.4396456825789291e-05 -1.7329015823771492e-05 0.05906193767475445 0.09514035328703938 -4.384385620512009 -0.5073951142176553 2.855160379126438 3.8905450265613686 -0.004185130496386397 1.8494767946363324 -2.6733093381004265 0.07128763685092862</row>
        <row>8.469831623320202e-06 1.0167295367014845e-06 -7.537322579047178e-07 4.312459244912924e-07 0.16830390733917686 -0.24770498592077186 0.11338322293028251 -4.773777395253824e-06 1.6696777836302414e-07 1.4145140223059718e-06 1.0456480625523666e-05 -1.837842003093901e-06 2.9632035873753646e-06 -0.015964376709234306 -0.07360271077899934 0.02905179902353017 0.03428453579117382 -0.04606475533359651 -0.004185130496386397 0.051053281821251156 -0.004460824157782872 0.066715963969834 -0.010786584168960112</row>
        <row>-4.342955373456987e-06 -3.9772796447604806e-07 3.566946018067646e-07 -7.658966283586854e-07 -0.032514930409040396 0.046721713061651425 -0.28320989515606304 2.7821158227462144e-06 -4.561783860047205e-06 -1.5088490553778664e-05 -2.3754256089564415e-06 2.9439545017890303e-05 -3.907061176237151e-06 0.009358993335110607 0.11155376462049252 -2.2230265070261064 -0.26623069760949064 1.1638856333729652 1.8494767946363324 -0.004460824157782872 1.411308795533852 -1.4240264619945306 0.029655539307928958</row>
        <row>7.750791249298132e-05 7.335195077108678e-06 -3.1754593680308438e-06 3.276606085013637e-06 1.2826328293500802 -0.9636765807819522 1.0042131120703532 -2.6102177985674876e-05 1.3794301961900975e-05 1.2765253445968392e-05 1.9672887310432822e-05 -1.0958578718988791e-05 3.8911361559397385e-05 -0.12760171584854033 -0.6083229990189619 3.3327610688602496 0.5785582897835319 -2.355468334952868 -2.6733093381004265 0.066715963969834 -1.4240264619945306 2.665229911826155 -0.13496828319237253</row>
        <row>-1.1402339967240522e-05 -8.881348542176437e-07 3.186025713350779e-07 -1.3421540955955957e-06 -0.14720350610531957 0.11365213437914784 -0.36319199988269796 3.6616898495468906e-06 -1.2472188116254248e-06 -1.2371004733858918e-06 -3.2323744381654586e-06 -1.2484247302598218e-06 -5.357657375453952e-06 0.013822161259148433 0.08027975846698387 -0.12730838661782723 -0.050984524199159324 0.12823791360687462 0.07128763685092862 -0.010786584168960112 0.029655539307928958 -0.13496828319237253 0.07728629306871923</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="35.19999599264237" rms-held-out="37.27862735470253" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="34.3467717580994" rms-held-out="41.73073458835897" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.010563097327964" rms-held-out="4.385738666860212" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.21950898989432588" rms="3.595896021389448" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.10889621672204441" rms="3.5709766711666395" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.1587365891393162" rms="3.5735491188357265" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.031141782831357823" rms="3.3630542384323667" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.16152746265122886" rms="3.674789126084725" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.056105316519781456" rms="3.479612594318768" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.1902998633266506" rms="3.3498229860668953" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.23193262956629468" rms="3.328872593635499" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.03711905819639405" rms="3.442112988337457" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.07967879722488291" rms="3.5973313317968376" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.05429574193060205" rms="3.703086284113808" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.12490639622792443" rms="3.4029113429266205" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.26725933661985835" rms="3.571905871241638" flagged="false"/>
        <position-residual position="S14" samples="500" mean="-0.161284764590377" rms="3.4734387536401083" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.07208259941832296" rms="3.372182068207306" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.11005716502343432" rms="3.444620237351716" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.03504752831273272" rms="3.645568862227242" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.21861689404071072" rms="3.5915703176131752" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.16177576118476722" rms="3.5898935077390393" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.1786548665815495" rms="3.3297774041748314" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.09118777883262652" rms="3.604194113946753" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.03158044032150187" rms="3.8057058903981145" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.009988931590298122" rms="3.7406544586147374" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.07161841342625408" rms="3.4747162757758647" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.7191146463883342" rms="3.6777744078424304" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.5635929740528809" rms="3.5323543345772874" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.8898961567902006" rms="4.242386457298142" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.2874990195850842" rms="3.7877895376948194" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.1208651554770768" rms="4.227235192704321" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.364013324608095" rms="3.9553721168430283" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.7641537340823561" rms="3.5779000883131613" flagged="false"/>
        <position-residual position="D008" samples="90" mean="0.8693426171084866" rms="3.5799636494431732" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.5648550455807708" rms="3.7146945358263572" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.48706071339256596" rms="3.4992377476619194" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.3955602354835719" rms="3.7415683256267616" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.2727926899096929" rms="3.9866146872706034" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.502339726081118" rms="3.659751453288771" flagged="false"/>
        <position-residual position="D014" samples="150" mean="1.7377875852398574" rms="3.569347665582331" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.6207607809919864" rms="3.620791142943256" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.0762097403639928" rms="3.8470218218994456" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.3725918855925556" rms="3.745674802014679" flagged="false"/>
        <position-residual position="D018" samples="900" mean="1.324304180627223" rms="3.7365158683203856" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-4.093933820200618" rms="5.440015305231041" flagged="false"/>
        <position-residual position="D020" samples="300" mean="3.8493593820021488" rms="5.329494768359976" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-6.827272837748751" rms="7.694076402179734" flagged="false"/>
        <position-residual position="D022" samples="150" mean="6.809397341567092" rms="7.682453721979472" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-9.346043213037774" rms="9.801497791612217" flagged="false"/>
        <position-residual position="D024" samples="90" mean="8.940096073783934" rms="9.538076157437585" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.7463003779121209" rms="3.5268399466125904" flagged="false"/>
        <position-residual position="D026" samples="900" mean="0.41744799181469716" rms="3.7253288005276683" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-2.245788058731705" rms="4.293740255469894" flagged="false"/>
        <position-residual position="D028" samples="300" mean="2.3561853800783865" rms="4.0916168657290095" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-4.296124009764753" rms="5.482984886275481" flagged="false"/>
        <position-residual position="D030" samples="150" mean="5.031072426354513" rms="6.091083252282998" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-10.220123943174258" rms="10.85902074342193" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.933514462318271" rms="10.762656362557788" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.43243133227261055" rms="3.5283043627852524" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.5162660739201907" rms="3.6199100196010154" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.9759866364641212" rms="3.994000389693353" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.6436585336251355" rms="3.916845659119438" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.605700232929706" rms="6.078034721785211" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.615905863281611" rms="5.892865757884466" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.48937077420507" rms="11.180261015607334" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.874718093108257" rms="10.517387474103712" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.0961857429935389" rms="3.58399088838583" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.6273372993641217" rms="3.8166710428953787" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.9731973487996477" rms="5.05708218840409" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.2738188267623265" rms="5.423972685618921" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.284150399210951" rms="8.02183817944112" flagged="false"/>
        <position-residual position="D046" samples="150" mean="7.754232862546758" rms="8.442632801757085" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.000581335503696" rms="9.819005519796555" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.835312060464688" rms="9.523852698391401" flagged="false"/>
        <position-residual position="D049" samples="900" mean="0.34713477425975725" rms="3.5135167764114748" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.531396606558701" rms="3.562577261656615" flagged="false"/>
        <position-residual position="D051" samples="300" mean="1.1641822933452204" rms="3.4971981030183756" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-1.0327997779240832" rms="4.064812049791131" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.2197990919230506" rms="3.6417749790666685" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.00103356980253" rms="4.0265729379507045" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.6455069135408849" rms="3.4178733015096863" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.3605383282992989" rms="3.655199040473164" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.4371408642582537" rms="3.8058719996225534" flagged="false"/>
        <position-residual position="D058" samples="900" mean="0.9119113203159941" rms="3.6502708536036215" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.7471821883227676" rms="4.433445136996434" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.1547391277126735" rms="4.581108902107036" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-4.090355062275194" rms="5.23855931423492" flagged="false"/>
        <position-residual position="D062" samples="150" mean="3.895649716083426" rms="5.0761493589943125" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.7485924462671392" rms="4.038693295422238" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.681005926511716" rms="4.163747015950851" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.0032171174534596503" rms="3.572561561877676" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.23291903313656803" rms="3.605360911475536" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.2972676020290237" rms="3.6748074510755866" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5489641609892715" rms="3.407764829977924" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.5127961982507259" rms="3.8323884466463136" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.2158586552250199" rms="3.96209688611944" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.30522571108303964" rms="3.673639038188556" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.11985435907263309" rms="2.6724784345528447" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-1.072709018320893" rms="3.622757355511171" flagged="false"/>
        <position-residual position="D074" samples="900" mean="1.0824727680592332" rms="3.769322677349642" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-2.5756937256082892" rms="4.306603842004723" flagged="false"/>
        <position-residual position="D076" samples="300" mean="2.1483656856580637" rms="4.129189780604452" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-3.393425752292387" rms="4.722479111418732" flagged="false"/>
        <position-residual position="D078" samples="150" mean="3.713829588610679" rms="4.952083848810539" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.6533790579997003" rms="3.660620767423801" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-1.3519317616010085" rms="3.7908238640955267" flagged="false"/>
        <position-residual position="D081" samples="900" mean="0.13670183377689682" rms="3.4954773720691996" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.3022746740607545" rms="3.532490747404968" flagged="false"/>
        <position-residual position="D083" samples="300" mean="0.36689353035762906" rms="3.375969503044531" flagged="false"/>
        <position-residual position="D084" samples="300" mean="-0.14164738019462675" rms="3.54659324988821" flagged="false"/>
        <position-residual position="D085" samples="150" mean="0.7302761299069971" rms="3.454342572040255" flagged="false"/>
        <position-residual position="D086" samples="150" mean="-0.4518492199713364" rms="3.476301468569427" flagged="false"/>
        <position-residual position="D087" samples="90" mean="-0.32203207653947175" rms="3.5255281507515" flagged="false"/>
        <position-residual position="D088" samples="90" mean="0.15367757715284824" rms="3.7797688625380985" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.6135718294863182" rms="3.631829742139596" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.7462019332670025" rms="3.6221356545046888" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.5539518845907878" rms="3.6625751451229145" flagged="false"/>
        <position-residual position="D092" samples="300" mean="1.9353214093571296" rms="3.890114543311367" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.1386787780502345" rms="3.767642329073781" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.5687105153338052" rms="4.190107296852702" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.9233446207654197" rms="3.375357391611668" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-1.0989530707593076" rms="3.5864733385753" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6483768151083495" rms="3.6253089505149143" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.19998841502820142" rms="3.6179045072830895" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-0.9425896434113383" rms="3.904550208586781" flagged="false"/>
        <position-residual position="D100" samples="300" mean="0.83608818607172" rms="3.531372628684177" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-1.1887507288483903" rms="3.8677759743561815" flagged="false"/>
        <position-residual position="D102" samples="150" mean="1.2302843689685687" rms="3.7548730997046023" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.740245709894225" rms="3.3222289617392833" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-0.2991720854770392" rms="3.4735619160187947" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="5.310509748866277e-07" sigma="4.833111934363176e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="2.0000546427015878e-06" sigma="1.4808881050633175e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.00011008664803714424" sigma="4.355488238561663e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="6.756488561233177e-05" sigma="9.195692118663028e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="1.0644403764138606e-08" sigma="8.273842438149253e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-7.3283097949996335e-09" sigma="9.39259624052209e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="-4.999548814843493e-09" sigma="1.0077955017211229e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="3.1416753969064146" sigma="1.1261450376656609e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.9554265263162451" sigma="4.3555764411939365e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="4.71238898038469" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="3.9562258180710432" noise-sigma="3.5186187663218207" condition-number="13.982117481119058" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="2.1156519648518632e-107" adequacy-chi2="13.343900704590899" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>0.14553323302660748 0.0043581654500297095 0.0076121977064754435 0.0024808560411893913 288729.02809922624 32.53741688494854 -408247.4066066951 -3.3416984485889523 0.001771391913165865 9.501878266746255 -0.01979690377869254 0.002181121718413672 -6.6903156963943085 2.206919646386003 -0.0005015407214130255 -9.783024933516591 0.21540444831517197 0.2728560033187649 13.284599343045874 0.013396533743972339 -0.39062739086336234 -0.20932577918881237 -6.108159413883464</coefficients>
      <covariance>
        <row>0.07445026420367915 0.004192960127600346 0.0015160556021339736 0.0007409143887236525 0.00020116046287462852 1.3775759206811199e-05 0.00023143283831185193 -0.018650385656636445 0.00921588467304571 0.004515771365771221 -0.01876204979639487 -0.005152205478810461 -0.021256832452811486 1.3354929490847578e-06 -1.9552274562735696e-06 2.4353374641251316e-05 -1.2675872073161532e-05 -1.6784876847792855e-05 7.141694122868284e-07 -1.3298896709600758e-06 1.9135949221736815e-05 1.6557818789110712e-05 -1.349016364420605e-05</row>
        <row>0.004192960127600346 0.0027859408726690735 -7.694529005776135e-05 -9.974136393743915e-05 6.558664300916266e-05 7.057990805837751e-07 -5.1258529648108184e-05 0.0015522991066141338 0.0012460340415884864 0.0041832411903696765 0.002378178610541651 -0.005638504093481467 -0.0007540132130184846 -9.486910151036152e-07 -3.0559262070622124e-07 2.2102909136205162e-06 -1.2263060639863143e-06 -1.2041374453477096e-06 -8.614446778132842e-07 -5.7412780450675356e-08 1.1085873720326906e-06 1.3408495352398293e-06 -4.831980033712663e-07</row>
        <row>0.0015160556021339736 -7.694529005776135e-05 0.0027684833159177004 4.8460443942450516e-05 5.688515593502572e-06 5.8889766852505954e-06 1.8572096821042843e-06 -0.00027297303416321043 0.009627011457025415 -0.002999712942733037 0.0002495998170227856 0.005591990011877383 0.0001551188108134352 2.335277264875832e-08 -9.675946553486545e-07 -3.392479303031386e-07 -3.551541340835495e-07 5.414656042211645e-07 8.46455835686517e-07 -7.41562262119583e-07 6.662966528404155e-07 -6.369914532983486e-07 -5.528965780352452e-08</row>
        <row>0.0007409143887236525 -9.974136393743915e-05 4.8460443942450516e-05 0.002384948239315612 -4.2495540793010984e-05 -8.832674976272883e-07 4.8000179533251744e-05 -0.0005591799464505022 0.00030476300292360244 0.009805296943521826 0.00017166464297306712 0.004210754097201141 0.00017353934295796745 3.0426120915211996e-07 2.130684629927277e-07 -3.0476853409694134e-06 6.435968687419121e-07 1.0653890372138256e-06 1.5999465650530672e-06 1.2147589724883188e-07 -1.6034727314508037e-06 -8.291558707988285e-07 -3.2743957310917245e-07</row>
        <row>0.00020116046287462852 6.558664300916266e-05 5.688515593502572e-06 -4.2495540793010984e-05 23.146117612298525 0.6159640075618743 0.6717522886259651 -0.0005272290568614548 1.9102076305359032e-05 0.0005268869430910069 0.0002207928271341461 -2.5261042965923395e-05 4.780328926049253e-05 -0.16248956532177866 -0.05813840566124604 1.9188575416911084 -1.1153683352515424 -1.1777222659365765 -0.37554882692680497 -0.05630345665432656 1.501853804638759 1.1223154571674865 -0.6225919931245686</row>
        <row>1.3775759206811199e-05 7.057990805837751e-07 5.8889766852505954e-06 -8.832674976272883e-07 0.6159640075618743 19.42474283181721 0.3177580003758827 -2.194958079587292e-05 -0.0003822757470486017 8.343162916941202e-06 1.0685934750851648e-05 0.000570367588477196 1.208321367184266e-05 0.01836145441035079 -0.1737103769910699 0.094728787630822 -0.026493849113276652 -0.0761330322974008 0.0012576321304523196 -0.19686216821427327 0.06811109975152763 -0.13404031181616466 -0.02948966539396888</row>
        <row>0.00023143283831185193 -5.1258529648108184e-05 1.8572096821042843e-06 4.8000179533251744e-05 0.6717522886259651 0.3177580003758827 12.860758081661059 -6.797619335754763e-05 3.030400918683912e-06 -0.00021609025641442385 9.878115369897388e-05 5.121627303684117e-06 0.0003753354670574548 0.029114368759467452 -0.029949542622745292 0.5417531332597445 -0.35466332300211906 -0.4473530959084723 -0.05275015727799457 -0.029225038925560044 0.40189709853943284 0.4184795741626768 -0.4402378837919936</row>
        <row>-0.018650385656636445 0.0015522991066141338 -0.00027297303416321043 -0.0005591799464505022 -0.0005272290568614548 -2.194958079587292e-05 -6.797619335754763e-05 0.2575574072548108 -0.051677302847338485 -0.14453155692223676 -0.07836946220740601 0.11936764535983957 -0.013892226774362852 -1.514934394386676e-05 5.807379954559858e-06 -3.139640269108688e-05 2.4092899274602374e-05 2.3118978765506006e-05 -1.5606196622380096e-06 2.0697934575062034e-06 -3.8843520152416894e-05 -2.614460532836641e-05 1.6615408194426983e-05</row>
        <row>0.00921588467304571 0.0012460340415884864 0.009627011457025415 0.00030476300292360244 1.9102076305359032e-05 -0.0003822757470486017 3.030400918683912e-06 -0.051677302847338485 0.7080925799683475 0.26905098992867005 -0.01126962213455675 -0.10722983429510748 -0.04151480354649268 2.920158685659726e-06 -5.521271599934994e-05 -1.8272654150581834e-05 6.443949425845736e-07 5.979235666869404e-05 1.9021477873535827e-05 -3.0241129755680035e-06 -1.4395522638747221e-06 -1.2064808053018362e-05 -2.899714475394953e-06</row>
        <row>0.004515771365771221 0.0041832411903696765 -0.002999712942733037 0.009805296943521826 0.0005268869430910069 8.343162916941202e-06 -0.00021609025641442385 -0.14453155692223676 0.26905098992867005 1.4859840958360546 0.046557332848945435 -0.4158267627146145 -0.09239442429893334 9.704394920413985e-06 -1.919374398099319e-05 -4.472085740297116e-05 -1.4440481736387112e-05 1.3123814145784029e-06 6.816543490223876e-05 -6.79333487118648e-07 7.642375780037764e-06 2.1543865683509984e-05 -2.1943434479644116e-05</row>
        <row>-0.01876204979639487 0.002378178610541651 0.0002495998170227856 0.00017166464297306712 0.0002207928271341461 1.0685934750851648e-05 9.878115369897388e-05 -0.07836946220740601 -0.01126962213455675 0.046557332848945435 0.2739661014132859 -0.0693102103693762 -0.03262841785255878 2.4267774379984426e-06 -4.0814041091917385e-07 1.779319378976608e-05 -2.8581972659687713e-05 -8.958090979624338e-06 2.693128673136707e-06 -1.031660748668334e-06 3.2137799692589906e-05 8.399611488479242e-06 -9.953534159496795e-06</row>
        <row>-0.005152205478810461 -0.005638504093481467 0.005591990011877383 0.004210754097201141 -2.5261042965923395e-05 0.000570367588477196 5.121627303684117e-06 0.11936764535983957 -0.10722983429510748 -0.4158267627146145 -0.0693102103693762 1.2459497169987306 0.0008100493957183826 -4.458105324322663e-06 1.1143151799090738e-05 6.215447630718061e-07 3.276507242355208e-06 -7.171238118715149e-05 6.902126568946789e-06 3.6041527096733565e-07 1.643596427571125e-07 4.92885587601446e-05 -1.3984619583380734e-06</row>
        <row>-0.021256832452811486 -0.0007540132130184846 0.0001551188108134352 0.00017353934295796748 4.780328926049253e-05 1.208321367184266e-05 0.0003753354670574548 -0.013892226774362852 -0.04151480354649268 -0.09239442429893334 -0.03262841785255878 0.0008100493957183826 0.21980205045162873 8.821900546271955e-07 1.7725480545680402e-06 3.610629679628058e-05 -1.1664116209489567e-05 -1.859467965228845e-05 -2.6775925502705984e-05 -1.172611148286504e-06 1.9924207369301504e-05 1.3910967101454345e-05 7.518906705973217e-06</row>
        <row>1.3354929490847578e-06 -9.486910151036152e-07 2.335277264875832e-08 3.0426120915211996e-07 -0.16248956532177866 0.01836145441035079 0.029114368759467452 -1.514934394386676e-05 2.920158685659726e-06 9.704394920413985e-06 2.4267774379984426e-06 -4.458105324322663e-06 8.821900546271955e-07 0.05217592338470718 -0.0017640298165108763 -0.06749731892142993 -0.016145818230765864 0.03286265102631659 0.05315092283306589 -0.0019121106586202719 0.03282761905275125 -0.03485896264948704 -0.00312145522678157</row>
        <row>-1.9552274562735696e-06 -3.0559262070622124e-07 -9.675946553486545e-07 2.130684629927277e-07 -0.05813840566124604 -0.1737103769910699 -0.029949542622745292 5.807379954559858e-06 -5.521271599934994e-05 -1.919374398099319e-05 -4.0814041091917385e-07 1.1143151799090738e-05 1.7725480545680402e-06 -0.0017640298165108763 0.24241501178322333 0.21653908400098687 0.0024819503155920648 -0.21843278479645553 -0.22567573329040244 -0.02097523104744472 -0.0064623680568860606 0.05311839332986512 0.002785101168002161</row>
        <row>2.4353374641251316e-05 2.2102909136205162e-06 -3.392479303031386e-07 -3.0476853409694134e-06 1.9188575416911084 0.094728787630822 0.5417531332597445 -3.139640269108688e-05 -1.8272654150581834e-05 -4.472085740297116e-05 1.779319378976608e-05 6.215447630718061e-07 3.610629679628058e-05 -0.06749731892142993 0.21653908400098687 7.15459410430194 0.3303676795695304 -4.531691264101641 -5.569310372981811 -0.049016325341540164 -2.9377334291262174 3.862520768450728 -0.10139564618343587</row>
        <row>-1.2675872073161532e-05 -1.2263060639863143e-06 -3.551541340835495e-07 6.435968687419121e-07 -1.1153683352515424 -0.026493849113276652 -0.35466332300211906 2.4092899274602374e-05 6.443949425845736e-07 -1.4440481736387112e-05 -2.8581972659687713e-05 3.276507242355208e-06 -1.1664116209489567e-05 -0.016145818230765864 0.0024819503155920648 0.3303676795695304 0.2873230524586076 -0.15347147552725474 -0.37502063075953607 0.002326281403088733 -0.3018274417220981 0.1557205779710556 0.03316300211489082</row>
        <row>-1.6784876847792855e-05 -1.2041374453477096e-06 5.414656042211645e-07 1.0653890372138256e-06 -1.1777222659365765 -0.0761330322974008 -0.4473530959084723 2.3118978765506006e-05 5.979235666869404e-05 1.3123814145784029e-06 -8.958090979624338e-06 -7.171238118715149e-05 -1.859467965228845e-05 0.03286265102631659 -0.21843278479645553 -4.531691264101641 -0.15347147552725474 3.606620903431455 3.7266724262325233 0.047082213981331625 1.6962593754290525 -2.4648175344471417 0.06837700970094453</row>
        <row>7.141694122868284e-07 -8.614446778132842e-07 8.46455835686517e-07 1.5999465650530672e-06 -0.375548826926805 0.0012576321304523192 -0.05275015727799457 -1.5606196622380096e-06 1.9021477873535827e-05 6.816543490223876e-05 2.693128673136707e-06 6.902126568946789e-06 -2.6775925502705984e-05 0.05315092283306589 -0.22567573329040244 -5.569310372981811 -0.37502063075953607 3.7266724262325233 4.880009643657784 0.03969874282431629 2.440882261910781 -3.0669367527736564 0.03064815817805623</row>
        <row>-1.3298896709600758e-06 -5.7412780450675356e-08 -7.41562262119583e-07 1.2147589724883188e-07 -0.05630345665432656 -0.19686216821427327 -0.029225038925560044 2.0697934575062034e-06 -3.0241129755680035e-06 -6.79333487118648e-07 -1.031660748668334e-06 3.6041527096733565e-07 -1.172611148286504e-06 -0.0019121106586202719 -0.02097523104744472 -0.049016325341540164 0.002326281403088733 0.047082213981331625 0.03969874282431629 0.06116096679381788 -0.006505509548804862 -0.024692980430235368 0.002716514679017177</row>
        <row>1.9135949221736815e-05 1.1085873720326906e-06 6.662966528404155e-07 -1.6034727314508037e-06 1.501853804638759 0.06811109975152763 0.40189709853943284 -3.8843520152416894e-05 -1.4395522638747221e-06 7.642375780037764e-06 3.2137799692589906e-05 1.643596427571125e-07 1.9924207369301504e-05 0.03282761905275125 -0.0064623680568860606 -2.9377334291262174 -0.3018274417220981 1.6962593754290525 2.440882261910781 -0.006505509548804862 1.9457479052631377 -1.702814167987677 -0.036038131405534406</row>
        <row>1.6557818789110712e-05 1.3408495352398293e-06 -6.369914532983486e-07 -8.291558707988285e-07 1.1223154571674865 -0.13404031181616466 0.4184795741626768 -2.614460532836641e-05 -1.2064808053018362e-05 2.1543865683509984e-05 8.399611488479242e-06 4.92885587601446e-05 1.3910967101454345e-05 -0.03485896264948704 0.05311839332986512 3.862520768450728 0.1557205779710556 -2.4648175344471417 -3.0669367527736564 -0.024692980430235368 -1.702814167987677 2.4813555742514386 -0.06569401957632043</row>
        <row>-1.349016364420605e-05 -4.831980033712663e-07 -5.528965780352452e-08 -3.2743957310917245e-07 -0.6225919931245686 -0.02948966539396888 -0.4402378837919936 1.6615408194426983e-05 -2.899714475394953e-06 -2.1943434479644116e-05 -9.953534159496795e-06 -1.3984619583380734e-06 7.518906705973217e-06 -0.00312145522678157 0.002785101168002161 -0.10139564618343587 0.03316300211489082 0.06837700970094453 0.03064815817805623 0.002716514679017177 -0.036038131405534406 -0.06569401957632043 0.06968680272240553</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="21.17232300033072" rms-held-out="22.626065020565548" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="18.52234155566916" rms-held-out="23.068737311637648" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="3.9553054724139787" rms-held-out="4.314965368936984" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.16078883169189206" rms="3.3862659447239" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.008684971258347218" rms="3.613595913868312" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.05251154725483076" rms="3.680409415078043" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.09198532774391666" rms="3.690102613819859" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.19985529793599194" rms="3.365567729241693" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.1309482305636358" rms="3.4260898177204515" flagged="false"/>
        <position-residual position="S07" samples="500" mean="-0.01357791948553455" rms="3.6063638695918567" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.11761852954837693" rms="3.465809302095706" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.08698892817676196" rms="3.540977700244008" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.08091556501439356" rms="3.7144328407795437" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.031435118301207154" rms="3.4523447346206035" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.2053617664157663" rms="3.627602163289878" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.28250157296572986" rms="3.468149814919782" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.013849121646316576" rms="3.3802058810330435" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.09807752647023094" rms="3.3395501495259086" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.12042820980542857" rms="3.5701544719685363" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.32977130343729755" rms="3.5483394866572078" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.2773518519211642" rms="3.4838524724454247" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.0798046970865709" rms="3.5955484685478902" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.027318447083061415" rms="3.3396560148540795" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.07873824390119744" rms="3.55978927902378" flagged="false"/>
        <position-residual position="S22" samples="500" mean="0.23228543454478512" rms="3.407030455264769" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.07083766260926438" rms="3.482510872121429" flagged="false"/>
        <position-residual position="S24" samples="500" mean="0.13361513556213467" rms="3.4854636713716127" flagged="false"/>
        <position-residual position="D001" samples="900" mean="-0.06767636303266045" rms="3.5491778439862114" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.11721332451270428" rms="3.622504447050395" flagged="false"/>
        <position-residual position="D003" samples="300" mean="-0.018351842183619738" rms="3.4478691632471543" flagged="false"/>
        <position-residual position="D004" samples="300" mean="0.24860837898449972" rms="3.5494908174625874" flagged="false"/>
        <position-residual position="D005" samples="150" mean="0.05263315257616341" rms="3.4440230304798236" flagged="false"/>
        <position-residual position="D006" samples="150" mean="0.17249189142603427" rms="3.483704970920864" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.22990516060963273" rms="3.7107541772494903" flagged="false"/>
        <position-residual position="D008" samples="90" mean="-0.29268888977821916" rms="3.5788726804067883" flagged="false"/>
        <position-residual position="D009" samples="900" mean="0.24013172883132938" rms="3.5145641329751762" flagged="false"/>
        <position-residual position="D010" samples="900" mean="-0.16756049649848137" rms="3.563146568051468" flagged="false"/>
        <position-residual position="D011" samples="300" mean="0.5572940176352859" rms="3.5091935389456936" flagged="false"/>
        <position-residual position="D012" samples="300" mean="0.045312902657315135" rms="3.818183608112826" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-0.03868605347815901" rms="3.5938809762742125" flagged="false"/>
        <position-residual position="D014" samples="150" mean="0.38474675349425524" rms="3.32669739130965" flagged="false"/>
        <position-residual position="D015" samples="90" mean="-0.212072828784585" rms="3.3530197176447487" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.3104698568349704" rms="3.865899483149679" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.1619683891537012" rms="3.658552764324552" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.9945717132686536" rms="3.6440748127125344" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.3762215956761885" rms="4.1423019017949745" flagged="false"/>
        <position-residual position="D020" samples="300" mean="2.5074152799410996" rms="4.352496911538347" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-5.941891385581279" rms="7.0613299255932835" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.949994202018949" rms="6.763447958518549" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.222823829965506" rms="10.85885739938299" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.748538416491527" rms="10.338289982429812" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.9976053415508286" rms="3.614187010053357" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.1269623346438085" rms="3.5861117962029203" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.154753719341535" rms="4.729255514993549" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.2149327408917685" rms="4.626382848843503" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-5.97548719158695" rms="6.9897108602855385" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.065940559180646" rms="7.1096426270239546" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.730231861118568" rms="10.31735781599097" flagged="false"/>
        <position-residual position="D032" samples="90" mean="10.053928123037466" rms="10.820313068483156" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.51400511036627" rms="3.593397851061904" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.2706302594160661" rms="3.6756458841173103" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.9375690589658916" rms="3.91439825034751" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.2661292615230195" rms="3.726792931303328" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-3.5402431956026703" rms="4.9948365359137075" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.393250869819894" rms="5.842229897377932" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.554230484878644" rms="11.166006920314244" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.51827414194122" rms="11.115541265270275" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.6883310571720358" rms="4.145510558457053" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.490351812564768" rms="3.779440398100344" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-4.238303769379854" rms="5.487375757662392" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.1312859620084055" rms="5.430496388816523" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.700094164232723" rms="8.615962105234988" flagged="false"/>
        <position-residual position="D046" samples="150" mean="8.012987874099053" rms="8.634866587493748" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.314490724820644" rms="9.971191768624488" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.46840926609002" rms="9.276913083559018" flagged="false"/>
        <position-residual position="D049" samples="900" mean="0.563338234758703" rms="3.5536284014552133" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.24327174430072773" rms="3.566364356438636" flagged="false"/>
        <position-residual position="D051" samples="300" mean="0.5239671925082803" rms="3.611758563639366" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-0.851449047884671" rms="3.55463979040041" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.6569579189526848" rms="3.7682091982395773" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.3624154416611418" rms="4.062948745529616" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.9300714128185064" rms="3.5037718956240753" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.2886715673375875" rms="4.05790465613919" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.12104189256206155" rms="3.5892539185179473" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.3496626118721906" rms="3.664276522793704" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.6268013301014435" rms="3.6471722652627956" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.10618042753776535" rms="3.5092124520820787" flagged="false"/>
        <position-residual position="D061" samples="150" mean="1.185567769978661" rms="3.6832184722321526" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.8679230603156611" rms="3.734792104753731" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.3236144323600456" rms="4.091714810862077" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.48630322772078216" rms="3.3445259633090214" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.14397252738126554" rms="3.703213944807962" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.37013327282329556" rms="3.431614600010261" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.5432096880831523" rms="3.612473645843489" flagged="false"/>
        <position-residual position="D068" samples="300" mean="1.0439616234216373" rms="3.7754109386998636" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.8010546599107329" rms="3.578876587155998" flagged="false"/>
        <position-residual position="D070" samples="150" mean="1.7593851946876384" rms="4.245180680935109" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.5613335591624491" rms="3.587303833153255" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.5084957270300947" rms="3.8621241713409713" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.6350560513383243" rms="3.5030146975879637" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6124922638118733" rms="3.6518610511247385" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.3789137793355621" rms="3.7948471311120486" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.5214689217391424" rms="3.5961166021764286" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.3497068602591753" rms="4.1716978129918925" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.0132883907062933" rms="4.131059445670266" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.9799337032018229" rms="3.6488251139239947" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8642896228702739" rms="3.2625966513775815" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.12754363442581962" rms="3.620349753890296" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.01407588790243608" rms="3.5532640692568616" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.7078909778065281" rms="3.7715384012861293" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.7599997128418181" rms="3.4644765392204437" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.7903983696596697" rms="3.9653016064383393" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.44342330674408004" rms="3.427307946202206" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.47340808605076745" rms="3.515921309748692" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.10389042316819541" rms="3.2641665703627756" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.3385721937775088" rms="3.5858475639419622" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.5017947965097846" rms="3.5858870052653486" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.1343287361960392" rms="3.4720356773832326" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.12420483083405998" rms="3.534504824640101" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.6774527643283363" rms="3.656882839763165" flagged="false"/>
        <position-residual position="D094" samples="150" mean="0.7656177274766378" rms="3.4125949314210544" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.12014753429684788" rms="4.154561884569611" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.5209768581262324" rms="3.6675269822887344" flagged="false"/>
        <position-residual position="D097" samples="900" mean="0.2667437379423063" rms="3.5158601148393314" flagged="false"/>
        <position-residual position="D098" samples="900" mean="-0.46213878237176687" rms="3.559066757960483" flagged="false"/>
        <position-residual position="D099" samples="300" mean="0.6317456868709996" rms="3.6373743346930425" flagged="false"/>
        <position-residual position="D100" samples="300" mean="-0.7909272488905117" rms="3.592494888328202" flagged="false"/>
        <position-residual position="D101" samples="150" mean="0.9770280461525545" rms="3.2671041345700407" flagged="false"/>
        <position-residual position="D102" samples="150" mean="-0.8231557714752853" rms="3.5146105465708426" flagged="false"/>
        <position-residual position="D103" samples="90" mean="-0.03994064428843558" rms="2.9071776272206638" flagged="false"/>
        <position-residual position="D104" samples="90" mean="0.7435207790695131" rms="3.7055025170274365" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-2.9104877214887265e-07" sigma="5.456783406833893e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="1.9998784201795403e-06" sigma="1.5825501632789442e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-8.884283290486408e-05" sigma="9.021685235310716e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-6.507087817916854e-05" sigma="8.814163345172245e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-9.81097193616726e-10" sigma="1.0222195369329353e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-1.7822176103584125e-08" sigma="1.0253184778800502e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="3.7070615283545308e-09" sigma="1.0388224645313212e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="4.712309280143391" sigma="1.0795798468043991e-05" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.9552275967190085" sigma="9.02167121833343e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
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
        <coefficients>-0.22319730949267225 -0.0044157787959060585 0.004924018659065122 -0.001594339895880772 288689.56219812087 -408210.130031399 41.95805388779288 2.8747518355158572 -8.13094188739424 -0.03528046781087387 5.721581215288427 0.01499211247036203 0.016744123433461957 2.534443467113223 -10.583154293579689 -0.503614677165253 13.845351066823595 0.562155414316621 0.19821583916818952 -6.498352703791551 0.0056562179391709926 -0.4889698178462996 0.05524022213407753</coefficients>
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
        <coefficients>0.23599944209073076 0.0019625426426400586 -0.0038805767159495754 0.013501363153773371 288652.6149574448 -47.59427907648989 408290.84454456496 -2.3844745168703163 0.006359533812451979 -6.73281717855399 0.02937816766418992 0.014641274416274318 -4.822542964112303 2.2803223289232024 0.10027104036792019 7.6802130242318745 -0.9844986012831137 1.149665086111246 12.338335406170817 0.09753745485684154 0.39111754099047863 -1.0472153838962772 5.58587534736918</coefficients>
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
        <coefficients>-0.26551823312652445 0.0004859570415303898 -0.006861785855241344 0.000823318846232505 288622.3774667269 408268.8599056852 -33.78151961895924 1.896529654629903 5.4039111647042875 -0.008043105480781411 3.828325932463798 -0.05699262313368888 -0.010537001757795449 -2.6218142579532886 -11.05768961085285 -0.6195982199496434 -16.981858246636133 0.7211710705445186 0.3072559809038811 -7.9060544429100865 0.07925487545998917 -0.8143331689470094 0.10950074677077203</coefficients>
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
        <coefficients>0.14553323302660748 0.0043581654500297095 0.0076121977064754435 0.0024808560411893913 288729.02809922624 32.53741688494854 -408247.4066066951 -3.3416984485889523 0.001771391913165865 9.501878266746255 -0.01979690377869254 0.002181121718413672 -6.6903156963943085 2.206919646386003 -0.0005015407214130255 -9.783024933516591 0.21540444831517197 0.2728560033187649 13.284599343045874 0.013396533743972339 -0.39062739086336234 -0.20932577918881237 -6.108159413883464</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>8.660246582300118e-07 8.660281385853264e-07 8.659320099300809e-07 8.661376375946287e-07</row>
          <row>-1.224644652725595e-06 1.295418210366795e-10 1.2248978688391803e-06 -9.766596813529112e-11</row>
          <row>-6.557727335165629e-11 1.224789859601555e-06 1.748068338634392e-10 -1.2245748886582122e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>1.7323077443021863e-06 -3.471224525079029e-11 1.7320585460944775e-06 0.0</row>
          <row>-1.2247423350945486e-06 2.2719935619159265e-10 1.2248002041228452e-06 0.0</row>
          <row>-1.2248461059424188e-06 2.4492590121858614e-06 -1.2243843862442235e-06 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="11">
        <pinv>
          <row>-6.386644778610107e-11 1.7318964774848892e-06 0.0 1.7320807464616342e-06</row>
          <row>-2.449763918370435e-06 1.2249373452639786e-06 0.0 1.2248159027920882e-06</row>
          <row>-2.404157030529594e-10 1.2249646535820634e-06 0.0 -1.2244000795837904e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>1.7322730232297943e-06 0.0 1.7320238312966848e-06 3.471524274317912e-11</row>
          <row>-1.2245150779627519e-06 0.0 1.2250274201859846e-06 -2.2721897544283026e-10</row>
          <row>1.2250357399670788e-06 0.0 1.2250547305121682e-06 -2.4494705120275508e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="14">
        <pinv>
          <row>0.0 1.7318326272738768e-06 6.385490619328815e-11 1.7320168907369913e-06</row>
          <row>0.0 -1.2242037693635509e-06 2.4493212105285452e-06 -1.2245367014963727e-06</row>
          <row>0.0 1.224724298999921e-06 2.403722564512052e-10 -1.2246404549211738e-06</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="0.39562258180710436" false-alarm="1e-06">
      <residual-sigma>4.034188230332885 4.1022848579144595 4.011496300688121 3.9562258180710432</residual-sigma>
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
        <coefficients>-0.18058334859999606 -0.009174372722227918 0.02180856355690843 -0.003308675794779033 288689.28856994153 -408210.44567674 41.86505205730629</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="3.611831133113849e-07" sigma-noise="9.307061845711669e-08" sigma-stand="2.642669092606107e-10" sigma-total="9.307099365803273e-08" unit="rad/s" sigma-model="6.737904081301364e-14" formula-value="3.6112350980007245e-07" sigma-noise-corrected="9.307061847594136e-08" coverage-factor="2.14" effective-dof="19.285705744905865">
            <stand-contributions>0.0 3.077378629701144e-21 2.61943688785398e-12 1.3204215662131979e-20 4.973495166879709e-11 2.491726196239209e-10 7.259138708073815e-11 2.61943688785398e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000090906008334e-06" sigma-noise="2.304928547060564e-13" sigma-stand="1.5227498288497106e-11" sigma-total="1.5229945338135288e-11" unit="rad/s per reading unit" sigma-model="3.731185505114777e-13" formula-value="1.9997610141213092e-06" sigma-noise-corrected="2.7300343662028965e-13" coverage-factor="2.0">
            <stand-contributions>7.888609052210119e-36 1.7061079578725884e-20 1.4505418284844634e-11 7.307218830564823e-20 7.943381306242534e-21 3.95665376475999e-12 1.9262304891950953e-12 1.4505418284844632e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.620886078180133e-08" sigma-noise="1.6423280683194333e-08" sigma-stand="5.4802593828244255e-11" sigma-total="1.6423372103600865e-08" unit="rad/s/(m/s^2)" sigma-model="1.1544056116044056e-12" formula-value="4.518872505607375e-08" sigma-noise-corrected="1.6423280668887225e-08" coverage-factor="2.14" effective-dof="19.28582426459404">
            <stand-contributions>9.415468723368982e-14 8.421833096411098e-12 4.487438485702161e-11 2.026788278715071e-11 7.166117142873985e-12 1.7995912184343967e-11 1.0608839197095914e-11 4.4874384857021605e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.1891976023606018e-08" sigma-noise="1.6423280683200673e-08" sigma-stand="3.577380785489256e-11" sigma-total="1.6423319630713418e-08" unit="rad/s/(m/s^2)" sigma-model="1.2119906754332522e-12" formula-value="-1.1704810933138742e-08" sigma-noise-corrected="1.6423280668832532e-08" coverage-factor="2.14" effective-dof="19.285577793826626">
            <stand-contributions>2.4230964887455806e-14 4.636277169470238e-21 4.66204369770394e-12 2.825946289620413e-20 9.479546637899644e-12 2.9367816329337926e-11 1.7478052034811473e-11 4.66204369770394e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.5395287816729663e-09" sigma-noise="1.6423280683224045e-08" sigma-stand="4.219041457286343e-11" sigma-total="1.6423334859491377e-08" unit="rad/s/(m/s^2)" sigma-model="1.0835195655645694e-12" formula-value="-2.3655536810858423e-09" sigma-noise-corrected="1.642328066726934e-08" coverage-factor="2.14" effective-dof="19.285649328990072">
            <stand-contributions>5.174517053957325e-15 2.2129402910825438e-21 4.847889447713726e-12 3.696387147218162e-20 9.479065526978382e-12 3.714481840778427e-11 1.6932329574639567e-11 4.847889447713725e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00010255752236121296" sigma-noise="1.411477242792247e-07" sigma-stand="1.09233398592866e-05" sigma-total="1.0924717119305137e-05" unit="rad" sigma-model="2.341662770969151e-07" formula-value="0.00010418618191154749" sigma-noise-corrected="1.7346600635090446e-07" coverage-factor="2.0">
            <stand-contributions>1.6543612251060555e-29 9.687227692157206e-16 9.97577789417581e-07 9.166455835234429e-15 2.5687731082184978e-14 2.666417470708858e-06 1.0545352459400268e-05 9.975777894175809e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552498048259659" sigma-noise="1.1524118929477094e-07" sigma-stand="6.925819810038105e-06" sigma-total="6.927023918217352e-06" unit="rad" sigma-model="1.800219407663724e-07" formula-value="0.9552908115872578" sigma-noise-corrected="1.2915232262338504e-07" coverage-factor="2.0">
            <stand-contributions>2.0679515313825694e-30 2.9160436414326417e-16 7.190036742690223e-07 9.288271410061454e-16 1.2707082684398056e-14 6.815781824403417e-06 9.949684501529645e-07 7.190036742690222e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.18933334605568497 0.0033831959939518747 0.001642643602754323 0.0037729044600033116 288652.11318793846 -47.720595025285604 408290.8273721285</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.786504525647776e-07" sigma-noise="8.280258088214573e-08" sigma-stand="2.69680551745863e-10" sigma-total="8.280302006105049e-08" unit="rad/s" sigma-model="6.351530966866844e-14" formula-value="-3.785962024669021e-07" sigma-noise-corrected="8.280258089957548e-08" coverage-factor="2.15" effective-dof="18.509631884560847">
            <stand-contributions>1.6543612251060555e-29 1.8802653878324804e-21 2.7376640520176435e-12 1.338718628462708e-20 4.973495166899329e-11 2.550464363041549e-10 7.209563196533019e-11 2.737664052017643e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.999914227752635e-06" sigma-noise="2.217307171195762e-13" sigma-stand="1.483241391021934e-11" sigma-total="1.4834168120755032e-11" unit="rad/s per reading unit" sigma-model="3.354679329218172e-13" formula-value="1.9996278299308222e-06" sigma-noise-corrected="2.2812590987581355e-13" coverage-factor="2.0">
            <stand-contributions>1.262177448353619e-34 9.919140595748504e-21 1.4459492842219503e-11 7.073548841972304e-20 7.007781649419309e-21 2.172639154989528e-12 2.0279149192053514e-12 1.4459492842219506e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-1.006685876184656e-08" sigma-noise="1.4611378433429738e-08" sigma-stand="6.183215857260234e-11" sigma-total="1.4611509247106987e-08" unit="rad/s/(m/s^2)" sigma-model="1.0284229890648216e-12" formula-value="-1.0944854423212579e-08" sigma-noise-corrected="1.4611378417605207e-08" coverage-factor="2.15" effective-dof="18.509902151060768">
            <stand-contributions>2.0512125209559068e-14 8.421833118793502e-12 4.432907019674855e-11 2.0267882777895563e-11 7.165339221502379e-12 3.449288878425298e-11 1.0755578814059686e-11 4.432907019674854e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.4968195892039367e-09" sigma-noise="1.4611378433437847e-08" sigma-stand="3.3174998668878196e-11" sigma-total="1.4611416080242417e-08" unit="rad/s/(m/s^2)" sigma-model="1.1084447616449418e-12" formula-value="1.6508964063213563e-09" sigma-noise-corrected="1.4611378418528143e-08" coverage-factor="2.15" effective-dof="18.509430057769514">
            <stand-contributions>3.049903803780007e-15 3.744573271249885e-21 7.084214732243952e-12 1.677938441262562e-20 9.479325965303524e-12 2.5637823689825267e-11 1.7399337450456148e-11 7.084214732243951e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-3.150326054860801e-09" sigma-noise="1.4611378433425866e-08" sigma-stand="4.753152438747813e-11" sigma-total="1.4611455729289553e-08" unit="rad/s/(m/s^2)" sigma-model="1.0838757615034937e-12" formula-value="-3.0163272131675718e-09" sigma-noise-corrected="1.4611378418314198e-08" coverage-factor="2.15" effective-dof="18.509630964986762">
            <stand-contributions>6.41907113400166e-15 8.418733505460852e-21 5.8038040791985974e-12 3.767196123131974e-20 9.479874247605505e-12 4.301131419683903e-11 1.6893301083438786e-11 5.803804079198597e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5706794478654453" sigma-noise="1.3577927809302822e-07" sigma-stand="1.1113171339701902e-05" sigma-total="1.111412310079931e-05" unit="rad" sigma-model="2.103969532230188e-07" formula-value="1.5706823776886107" sigma-noise-corrected="1.4544783996023042e-07" coverage-factor="2.0">
            <stand-contributions>5.37667398159468e-29 6.568325002302071e-16 1.1697668518728477e-06 2.9272487099313216e-15 1.2371815980023205e-14 3.426962050885342e-06 1.0506020668871045e-05 1.1697668518728475e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554033288168398" sigma-noise="1.1087011334918188e-07" sigma-stand="2.7759358118959605e-06" sigma-total="2.779174317470141e-06" unit="rad" sigma-model="1.8549771589654862e-07" formula-value="0.9554365287412014" sigma-noise-corrected="1.3412775670657094e-07" coverage-factor="2.0">
            <stand-contributions>4.1359030627651386e-29 1.402035667989179e-15 1.1480914002289075e-06 6.273962934853738e-15 9.823500924567393e-15 2.1611483591165273e-06 1.3053591075800014e-06 1.1480914002289075e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.25758334346195183 0.0033774042917463954 -0.01319676572391775 -0.004971439701132789 288622.1389396074 408268.9936554574 -33.962588281849435</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.151807913039573e-07" sigma-noise="7.971673934423666e-08" sigma-stand="2.6320085048972597e-10" sigma-total="7.971717386453878e-08" unit="rad/s" sigma-model="8.479178730180599e-14" formula-value="5.152808433671577e-07" sigma-noise-corrected="7.971673936044679e-08" coverage-factor="2.0">
            <stand-contributions>0.0 3.825992300754422e-21 3.732281757004415e-12 1.585494896529222e-20 4.973495166867916e-11 2.480739961338355e-10 7.243166087308914e-11 3.732281757004415e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000054756568744e-06" sigma-noise="2.1810601388720146e-13" sigma-stand="1.4820282114017046e-11" sigma-total="1.4821973819050463e-11" unit="rad/s per reading unit" sigma-model="3.291818359455194e-13" formula-value="2.000443261211864e-06" sigma-noise-corrected="2.2393292201866019e-13" coverage-factor="2.0">
            <stand-contributions>8.283039504820624e-35 1.4832162201734333e-20 1.4489608577365598e-11 6.160375825813166e-20 7.985091301643969e-21 1.9189830239189562e-12 1.9773775058003e-12 1.4489608577365597e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.7652437618833548e-08" sigma-noise="1.4066849531689747e-08" sigma-stand="5.354984816386827e-11" sigma-total="1.4066951442744049e-08" unit="rad/s/(m/s^2)" sigma-model="1.0138210194689147e-12" formula-value="1.8847584998734435e-08" sigma-noise-corrected="1.4066849516017455e-08" coverage-factor="2.0">
            <stand-contributions>3.596842066204042e-14 8.421833103509674e-12 4.46199783140332e-11 2.0267882750815854e-11 7.165218808028417e-12 1.4475481917096488e-11 1.0683574960214307e-11 4.461997831403319e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.64126764108177e-09" sigma-noise="1.4066849531746138e-08" sigma-stand="3.99555433539925e-11" sigma-total="1.4066906261448503e-08" unit="rad/s/(m/s^2)" sigma-model="1.0219407605421122e-12" formula-value="-7.911606707640702e-09" sigma-noise-corrected="1.4066849516609409e-08" coverage-factor="2.0">
            <stand-contributions>1.556976633144604e-14 4.404571542562796e-21 4.985019626696088e-12 2.835801349508977e-20 9.479840731789363e-12 3.464145560149128e-11 1.6776425451198945e-11 4.985019626696087e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.1706112590659902e-08" sigma-noise="1.406684953170962e-08" sigma-stand="2.743115438460472e-11" sigma-total="1.4066876263023964e-08" unit="rad/s/(m/s^2)" sigma-model="1.1124550422134695e-12" formula-value="-2.1956015146260964e-08" sigma-noise-corrected="1.4066849516895963e-08" coverage-factor="2.0">
            <stand-contributions>4.4228146019079766e-14 5.902782689720665e-21 7.091586010449182e-12 2.6303801518643508e-20 9.479450499137464e-12 1.7506548466949408e-11 1.7473796258593548e-11 7.091586010449181e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1416758403826464" sigma-noise="1.3354802487777218e-07" sigma-stand="1.131791267367944e-05" sigma-total="1.1318926963884223e-05" unit="rad" sigma-model="2.1424817737347425e-07" formula-value="3.1416725912190095" sigma-noise-corrected="1.5152664686981013e-07" coverage-factor="2.0">
            <stand-contributions>8.271806125530277e-30 1.4604164105242943e-15 1.3054266718632501e-06 7.728037029065413e-15 1.772549687723545e-14 3.893894394961313e-06 1.0545688860683995e-05 1.30542667186325e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554270703088334" sigma-noise="1.0905002134110572e-07" sigma-stand="4.902617853448234e-06" sigma-total="4.904083371770449e-06" unit="rad" sigma-model="1.715150818580445e-07" formula-value="0.9553680105417663" sigma-noise-corrected="1.1988286085191547e-07" coverage-factor="2.0">
            <stand-contributions>2.0679515313825693e-29 1.9835731984610243e-16 9.171398813122267e-07 1.2486012682299641e-16 1.338179445674628e-14 4.716596724511374e-06 9.69443210180774e-07 9.171398813122267e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>0.15750001781681533 0.0010283823265826413 0.000530847906665005 0.007240592838229696 288729.02554861153 32.52400951051711 -408247.64220727247</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.149807665691637e-07" sigma-noise="7.851576906940009e-08" sigma-stand="2.6964372495355475e-10" sigma-total="7.851623209843502e-08" unit="rad/s" sigma-model="5.7346750077479e-14" formula-value="-3.149326798482968e-07" sigma-noise-corrected="7.851576908619637e-08" coverage-factor="2.0">
            <stand-contributions>1.6543612251060555e-29 2.9610980334382475e-21 2.2776298044768276e-12 1.659795810267478e-20 4.973495166889261e-11 2.5495322704573437e-10 7.230342685368318e-11 2.277629804476827e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.999877656747383e-06" sigma-noise="2.13275612959994e-13" sigma-stand="1.553259220470255e-11" sigma-total="1.553475968655561e-11" unit="rad/s per reading unit" sigma-model="3.641060209087576e-13" formula-value="1.999572570465391e-06" sigma-noise-corrected="2.5949551334618814e-13" coverage-factor="2.0">
            <stand-contributions>0.0 1.8791326639712626e-20 1.4461140734269174e-11 1.0540630355800346e-19 7.679299984844294e-21 4.845344821891714e-12 2.5628532741557927e-12 1.4461140734269173e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.0634754238349839e-08" sigma-noise="1.385492580892317e-08" sigma-stand="5.864256838773353e-11" sigma-total="1.3855049899220086e-08" unit="rad/s/(m/s^2)" sigma-model="1.1200566661433056e-12" formula-value="9.69667793232932e-09" sigma-noise-corrected="1.3854925794065135e-08" coverage-factor="2.0">
            <stand-contributions>2.1669263041285308e-14 8.421833091401802e-12 4.4484639874823864e-11 2.0267882885291182e-11 7.166228190334384e-12 2.7713199385040147e-11 1.1797785597734206e-11 4.448463987482386e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.851093583885041e-09" sigma-noise="1.3854925808939184e-08" sigma-stand="2.9686615049043197e-11" sigma-total="1.3854957596900417e-08" unit="rad/s/(m/s^2)" sigma-model="9.873923090875298e-13" formula-value="-7.668450263957983e-09" sigma-noise-corrected="1.3854925792540194e-08" coverage-factor="2.0">
            <stand-contributions>1.59973054588754e-14 6.871433803901096e-21 4.815856378415189e-12 8.943966819095778e-21 9.479077242706296e-12 2.208276288066448e-11 1.6744227003816966e-11 4.815856378415188e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.348089370447179e-09" sigma-noise="1.3854925808942972e-08" sigma-stand="2.9080647842602584e-11" sigma-total="1.3854956313245423e-08" unit="rad/s/(m/s^2)" sigma-model="1.0315270543946873e-12" formula-value="-6.162936138516421e-09" sigma-noise-corrected="1.3854925794022148e-08" coverage-factor="2.0">
            <stand-contributions>1.2934799930003042e-14 1.419198786267728e-21 4.331382487081762e-12 1.949927504468541e-21 9.47945097644645e-12 2.1170093267233542e-11 1.6991250362651544e-11 4.331382487081762e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="4.712309313030664" sigma-noise="1.3062029357746865e-07" sigma-stand="1.0747519866027926e-05" sigma-total="1.0748405546372644e-05" unit="rad" sigma-model="2.0454788508632964e-07" formula-value="4.712308927787287" sigma-noise-corrected="1.3798013853190148e-07" coverage-factor="2.0">
            <stand-contributions>3.308722450212111e-29 1.163838114556174e-15 9.767705668637249e-07 1.5207534213520546e-15 2.2698593317877688e-14 2.041853687928686e-06 1.0506017096886085e-05 9.767705668637248e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552278729481116" sigma-noise="1.0664433008710502e-07" sigma-stand="9.287657333365132e-06" sigma-total="9.28825697391322e-06" unit="rad" sigma-model="1.6100201777085383e-07" formula-value="0.9552699051007358" sigma-noise-corrected="1.0554085197885636e-07" coverage-factor="2.0">
            <stand-contributions>3.6189151799194966e-29 6.114637544762849e-16 6.861529129423856e-07 7.180311345429143e-16 6.988746681948207e-15 9.203029589347328e-06 1.0437007432544804e-06 6.861529129423857e-08</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.007716965260651947"/>
      <normalised-error channel="G1" parameter="beta" value="0.6602191656325418"/>
      <normalised-error channel="G1" parameter="tau" value="0.0013617415496836223"/>
      <normalised-error channel="G1" parameter="rho" value="0.001361736232815893"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.0013617362352103726"/>
      <normalised-error channel="G1" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.2426457662934272"/>
      <normalised-error channel="G2" parameter="mu" value="0.006865598335374392"/>
      <normalised-error channel="G2" parameter="beta" value="0.7986518040028262"/>
      <normalised-error channel="G2" parameter="tau" value="0.0012115098107966784"/>
      <normalised-error channel="G2" parameter="rho" value="0.0012115039113873914"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.001211503909233168"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.9999652879470071"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.6803807609801943"/>
      <normalised-error channel="G3" parameter="mu" value="0.006609735476381803"/>
      <normalised-error channel="G3" parameter="beta" value="0.6602115890108847"/>
      <normalised-error channel="G3" parameter="tau" value="0.0011663597590829077"/>
      <normalised-error channel="G3" parameter="rho" value="0.0011663536064394997"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.0011663536017967363"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.9999586465099051"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.24256441421571137"/>
      <normalised-error channel="G4" parameter="mu" value="0.006510159380755471"/>
      <normalised-error channel="G4" parameter="beta" value="0.7986795083509002"/>
      <normalised-error channel="G4" parameter="tau" value="0.0011487892734811662"/>
      <normalised-error channel="G4" parameter="rho" value="0.00114878302134067"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.0011487830223179164"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.999994395794215"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.6802505458288991"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.0003900900835943602" sigma-channel="0.5168884914866281" sigma-noise="0.15527535281058666" total="0.5397076060164869">
        <stand>8.832221768434183e-08 2.3866788954823853e-05 0.0 5.7419583615197544e-05 0.00024362773300550867 0.00017203106911682317 0.00024362773300550867 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00013047503286782097 0.23638456096819707 0.2854289636056101 0.26742043832825513 0.00018365908348871258 0.00014965399588818144</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00019948366113603486" sigma-channel="0.5663948394028421" sigma-noise="0.15443319089880647" total="0.5870713451933159">
        <stand>3.922760574431689e-08 4.683676709003671e-05 0.0 6.18968008560532e-05 2.840519002938336e-08 0.0001837629755964499 2.840519002938336e-08 0.0</stand>
        <channel-parameters>0.27105390623473463 0.0002568026568000584 0.26530685917780383 0.29770842955427523 0.29717804084724814 2.1622482628538004e-08 3.941047333437838e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.00039029855041092313" sigma-channel="0.5154850175764601" sigma-noise="0.15308884479350324" total="0.5377370640740429">
        <stand>9.734248813212643e-09 2.3856973124312166e-05 0.0 5.7428352472158536e-05 0.00024366278413501144 0.00017240267625225926 0.00024366278413501144 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012680856455845132 0.23439619547269025 0.26615230132165074 0.28557289717989087 0.0001886632919746655 0.00010749035779269013</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0005592640601158617" sigma-channel="0.5739524432714408" sigma-noise="0.14934059247053816" total="0.5930635147039454">
        <stand>8.715890060533687e-08 8.947412312123211e-07 0.0 0.00017674829872458 1.9418962270732242e-08 0.0005305992074273272 1.9418962270732242e-08 0.0</stand>
        <channel-parameters>0.2728557572186817 5.976178198671884e-06 0.28969962852631476 0.2905230096415822 0.2943493513380652 1.4414004891775432e-08 0.000329122369312679</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.00017673203598674971" sigma-channel="0.5168884682273873" sigma-noise="0.15527535281058666" total="0.539707471702143">
        <stand>8.832221768434183e-08 8.935764275577859e-07 0.0 0.00017672955346220267 2.5041381381791268e-08 2.644679274709212e-07 2.5041381381791268e-08 0.0</stand>
        <channel-parameters>0.24148000893621457 3.573617251237325e-06 0.23638456096819707 0.2854289636056101 0.26742043832825513 1.8877477933791327e-08 0.00022156956783418993</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004993858875668224" sigma-channel="0.566394830626253" sigma-noise="0.15443319089880647" total="0.5870715152326791">
        <stand>3.922760574431689e-08 2.3858695423229155e-05 0.0 5.743840463405101e-05 0.00024367590499443456 0.00035603646180999655 0.00024367590499443456 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00013161002430612498 0.26530685917780383 0.29770842955427523 0.29717804084724814 0.0001854899762080493 7.636118799811128e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.761777237115638e-05" sigma-channel="0.5154850203198449" sigma-noise="0.15308884479350324" total="0.5377369306630138">
        <stand>9.734248813212643e-09 4.683303039544624e-05 0.0 6.189639137759921e-05 2.016146694255681e-08 1.4723636038239182e-07 2.016146694255681e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0002508621719888166 0.23439619547269025 0.26615230132165074 0.28557289717989087 1.561062653832909e-08 5.590120492151381e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0005009623297400744" sigma-channel="0.5739524371136846" sigma-noise="0.14934059247053816" total="0.5930634566312827">
        <stand>8.715890060533687e-08 2.3869521271319696e-05 0.0 5.7430188095800915e-05 0.0002436499803895531 0.00035828011636682936 0.0002436499803895531 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0001385503009764983 0.28969962852631476 0.2905230096415822 0.2943493513380652 0.00018085271294384045 0.00022222700295378638</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00039032695454347825" sigma-channel="0.5168884914843245" sigma-noise="0.15527535281058666" total="0.5397076061855384">
        <stand>8.832221768434183e-08 2.3862066817118607e-05 0.0 5.744410774766521e-05 0.00024362773300550867 0.000172560004971765 0.00024362773300550867 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0001304489483157009 0.23638456096819707 0.2854289636056101 0.26742043832825513 0.00018365908348871258 0.00014966877811480633</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005570917915078441" sigma-channel="0.5663947911841837" sigma-noise="0.15443319089880647" total="0.5870715291027375">
        <stand>3.922760574431689e-08 8.859802188633976e-07 0.0 0.00017674579166508428 2.840519002935352e-08 0.0005283099480235432 2.840519002935352e-08 0.0</stand>
        <channel-parameters>0.27105390623473463 6.446575707327297e-06 0.26530685917780383 0.29770842955427523 0.29717804084724814 2.162248262851529e-08 0.000113303289009743</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00039016589209971706" sigma-channel="0.5154850175797303" sigma-noise="0.15308884479350324" total="0.5377370639809084">
        <stand>9.734248813212643e-09 2.3860775040100717e-05 0.0 5.7408607455759356e-05 0.00024366278413501144 0.0001721082035314945 0.00024366278413501144 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012682909207381874 0.23439619547269025 0.26615230132165074 0.28557289717989087 0.0001886632919746655 0.00010748182118379747</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.0002015026504818856" sigma-channel="0.5739524244938077" sigma-noise="0.14934059247053816" total="0.5930632670677636">
        <stand>8.715890060533687e-08 4.6840639412247575e-05 0.0 6.186890468424806e-05 1.9418962270702404e-08 0.00018596102530633144 1.9418962270702404e-08 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0002711032930592506 0.28969962852631476 0.2905230096415822 0.2943493513380652 1.4414004891753285e-08 0.00011534867440999699</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.759514986647976e-05" sigma-channel="0.5168884906393075" sigma-noise="0.15527535281058666" total="0.5397074698082666">
        <stand>8.832221768434183e-08 4.683527934438468e-05 0.0 6.186586209933995e-05 2.5041381381821103e-08 2.6446792747096343e-07 2.5041381381821103e-08 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00025735036393228453 0.23638456096819707 0.2854289636056101 0.26742043832825513 1.887747793381382e-08 7.775320616879783e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004993829446467474" sigma-channel="0.5663948306318737" sigma-noise="0.15443319089880647" total="0.5870715152355984">
        <stand>3.922760574431689e-08 2.3864051885670955e-05 0.0 5.741058617498009e-05 0.00024367590499443456 0.00035603646180999655 0.00024367590499443456 0.0</stand>
        <channel-parameters>0.27105390623473463 0.0001316392082012607 0.26530685917780383 0.29770842955427523 0.29717804084724814 0.0001854899762080493 7.63525743460101e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.00017673562961519944" sigma-channel="0.5154849807983303" sigma-noise="0.15308884479350324" total="0.5377369162186534">
        <stand>9.734248813212643e-09 8.847177689666402e-07 0.0 0.00017673335130551708 2.016146694258665e-08 1.4723636038234968e-07 2.016146694258665e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 2.7754846434534127e-06 0.23439619547269025 0.26615230132165074 0.28557289717989087 1.5610626538352194e-08 0.0001590709740549738</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005009643358317934" sigma-channel="0.5739524371151812" sigma-noise="0.14934059247053816" total="0.5930634566344256">
        <stand>8.715890060533687e-08 2.3865859372140208e-05 0.0 5.744920594453099e-05 0.0002436499803895531 0.00035828011636682936 0.0002436499803895531 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013852917028142422 0.28969962852631476 0.2905230096415822 0.2943493513380652 0.00018085271294384045 0.0002222440407688896</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.00039009008359436017" sigma-channel="0.5168884923512621" sigma-noise="0.15527535281058666" total="0.5397076068445638">
        <stand>8.832221768434183e-08 2.3866788954823857e-05 0.0 5.7419583615197524e-05 0.00024362773300550867 0.0001720310691168231 0.00024362773300550867 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0001338565389914371 0.23638456096819707 0.28542896360561015 0.26742043832825513 0.00018365908348871258 0.00014965399588818144</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.0001994836611360349" sigma-channel="0.5663948378148783" sigma-noise="0.15443319089880647" total="0.5870713436612799">
        <stand>3.922760574431686e-08 4.683676709003671e-05 0.0 6.189680085605322e-05 2.840519002938336e-08 0.00018376297559644992 2.840519002938342e-08 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00025327608561274734 0.2653068591778038 0.2977084295542753 0.2971780408472482 2.162248262853805e-08 3.9410473334378403e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.0003902985504109231" sigma-channel="0.5154850185587024" sigma-noise="0.15308884479350324" total="0.537737065015639">
        <stand>9.73424881321264e-09 2.3856973124312166e-05 0.0 5.742835247215853e-05 0.00024366278413501144 0.00017240267625225924 0.00024366278413501138 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00013074048506421691 0.23439619547269025 0.2661523013216507 0.2855728971798909 0.00018866329197466544 0.00010749035779269013</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.0005592640601158617" sigma-channel="0.5739524432520798" sigma-noise="0.14934059247053816" total="0.5930635146852082">
        <stand>8.715890060533687e-08 8.947412312123294e-07 0.0 0.00017674829872458 1.9418962270732242e-08 0.0005305992074273272 1.941896227073237e-08 0.0</stand>
        <channel-parameters>0.2728557572186817 3.6729017658166346e-06 0.2896996285263148 0.2905230096415821 0.29434935133806517 1.4414004891775528e-08 0.000329122369312679</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.759514986647976e-05" sigma-channel="0.5168884923339654" sigma-noise="0.15527535281058666" total="0.5397074714312738">
        <stand>8.832221768434183e-08 4.683527934438468e-05 0.0 6.186586209933995e-05 2.5041381381782533e-08 2.6446792747095226e-07 2.504138138180535e-08 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0002607318700559007 0.23638456096819707 0.28542896360561015 0.26742043832825513 1.8877477933801944e-08 7.775320616879783e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004993829446467474" sigma-channel="0.5663948298232211" sigma-noise="0.15443319089880647" total="0.5870715144554266">
        <stand>3.922760574431686e-08 2.3864051885670958e-05 0.0 5.741058617498004e-05 0.00024367590499443456 0.00035603646180999655 0.00024367590499443456 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00012811263701394956 0.2653068591778038 0.2977084295542753 0.2971780408472482 0.0001854899762080493 7.635257434601009e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.00017673562961519944" sigma-channel="0.5154849808344962" sigma-noise="0.15308884479350324" total="0.5377369162533228">
        <stand>9.73424881321264e-09 8.847177689666402e-07 0.0 0.00017673335130551708 2.0161466942505876e-08 1.4723636038236085e-07 2.0161466942570926e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 6.707405149218989e-06 0.23439619547269025 0.2661523013216507 0.2855728971798909 1.5610626538340018e-08 0.0001590709740549738</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005009643358317934" sigma-channel="0.5739524365638838" sigma-noise="0.14934059247053816" total="0.5930634561008934">
        <stand>8.715890060533687e-08 2.3865859372140208e-05 0.0 5.744920594453104e-05 0.0002436499803895531 0.00035828011636682936 0.0002436499803895531 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013622589384856894 0.2896996285263148 0.2905230096415821 0.29434935133806517 0.00018085271294384045 0.00022224404076888962</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.0003903269545434783" sigma-channel="0.516888492348788" sigma-noise="0.15527535281058666" total="0.5397076070134519">
        <stand>8.832221768434183e-08 2.386206681711861e-05 0.0 5.744410774766518e-05 0.00024362773300550867 0.00017256000497176504 0.00024362773300550872 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00013383045443931705 0.23638456096819707 0.28542896360561015 0.26742043832825513 0.00018365908348871263 0.0001496687781148063</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005570917915078441" sigma-channel="0.5663947911550238" sigma-noise="0.15443319089880647" total="0.5870715290746047">
        <stand>3.922760574431686e-08 8.859802188633921e-07 0.0 0.00017674579166508428 2.8405190029413205e-08 0.0005283099480235432 2.840519002941314e-08 0.0</stand>
        <channel-parameters>0.27105390623473463 2.9200045200161443e-06 0.2653068591778038 0.2977084295542753 0.2971780408472482 2.162248262856068e-08 0.000113303289009743</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.0003901658920997171" sigma-channel="0.5154850185621292" sigma-noise="0.15308884479350324" total="0.5377370649226547">
        <stand>9.73424881321264e-09 2.386077504010071e-05 0.0 5.74086074557594e-05 0.00024366278413501144 0.00017210820353149453 0.00024366278413501144 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00013076101257958423 0.23439619547269025 0.2661523013216507 0.2855728971798909 0.0001886632919746655 0.00010748182118379746</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00020150265048188556" sigma-channel="0.573952423410489" sigma-noise="0.14934059247053816" total="0.5930632660193538">
        <stand>8.715890060533687e-08 4.684063941224758e-05 0.0 6.186890468424805e-05 1.941896227076208e-08 0.00018596102530633136 1.941896227076195e-08 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0002688000166263953 0.2896996285263148 0.2905230096415821 0.29434935133806517 1.4414004891797484e-08 0.00011534867440999696</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.00017673203598674971" sigma-channel="0.5168884682618271" sigma-noise="0.15527535281058666" total="0.5397074717351267">
        <stand>8.832221768434183e-08 8.935764275577859e-07 0.0 0.00017672955346220267 2.5041381381752698e-08 2.644679274709945e-07 2.504138138168768e-08 0.0</stand>
        <channel-parameters>0.24148000893621457 6.955123374853418e-06 0.23638456096819707 0.28542896360561015 0.26742043832825513 1.8877477933713237e-08 0.00022156956783418993</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004993858875668224" sigma-channel="0.566394829817782" sigma-noise="0.15443319089880647" total="0.5870715144526825">
        <stand>3.922760574431686e-08 2.385869542322915e-05 0.0 5.7438404634051025e-05 0.00024367590499443456 0.0003560364618099966 0.00024367590499443456 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00012808345311881385 0.2653068591778038 0.2977084295542753 0.2971780408472482 0.0001854899762080493 7.63611879981113e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.761777237115638e-05" sigma-channel="0.5154850222483202" sigma-noise="0.15308884479350324" total="0.5377369325116874">
        <stand>9.73424881321264e-09 4.683303039544624e-05 0.0 6.189639137759921e-05 2.0161466942476035e-08 1.4723636038231866e-07 2.0161466942453175e-08 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0002547940924945822 0.23439619547269025 0.2661523013216507 0.2855728971798909 1.5610626538248846e-08 5.590120492151381e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0005009623297400744" sigma-channel="0.5739524365623024" sigma-noise="0.14934059247053816" total="0.5930634560976683">
        <stand>8.715890060533687e-08 2.386952127131971e-05 0.0 5.7430188095800895e-05 0.0002436499803895531 0.0003582801163668293 0.0002436499803895531 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013624702454364306 0.2896996285263148 0.2905230096415821 0.29434935133806517 0.00018085271294384045 0.00022222700295378636</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.109988655266366e-05" sigma-channel="0.49653580308234546" sigma-noise="0.15527535281058666" total="0.5202482499194786">
        <stand>9.847113853227214e-08 4.998973151550283e-05 0.0 3.1590760389993986e-06 2.5041381381791268e-08 1.0107676308741445e-05 2.644679274709537e-07 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00027819443607792556 0.3342502986097603 0.2018217758717858 0.18915559806693716 1.9936949119982336e-07 4.218475087586249e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0005073541099119534" sigma-channel="0.5821130840247134" sigma-noise="0.15443319089880647" total="0.6022503718987171">
        <stand>7.764301114117862e-08 1.6247030392396243e-05 0.0 8.434805430051877e-05 0.00024367590499443456 0.00025276415438550763 0.00035603646180999655 0.0</stand>
        <channel-parameters>0.27105390623473463 8.647155535676344e-05 4.374493090420211e-05 0.3645701878417089 0.36396966229506206 0.0002710206199166169 5.225331507912611e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005238038954637118" sigma-channel="0.4944584402415863" sigma-noise="0.15308884479350324" total="0.5176153184526832">
        <stand>1.3723328335747796e-07 1.7508016775510183e-05 0.0 0.00016556961396166296 2.016146694255681e-08 0.0004966393583538552 1.4723636038240326e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 9.306297992532922e-05 0.33156357567215156 0.18812725174857556 0.20191239243754538 1.1400221230633566e-07 0.00014872728590815246</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.0005088121211220544" sigma-channel="0.5753700729841195" sigma-noise="0.14934059247053816" total="0.5944355241192916">
        <stand>1.5223999853231477e-07 1.6244706261920822e-05 0.0 8.43863271065709e-05 0.0002436499803895531 0.00025253683694062405 0.00035828011636682936 0.0</stand>
        <channel-parameters>0.2728557572186817 9.317837737057357e-05 3.2646795671765256e-05 0.3558225896069247 0.3605421446207039 0.0002659385850767513 0.00015114477138371</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00040127908353007483" sigma-channel="0.49653580608779224" sigma-noise="0.15527535281058666" total="0.5202484050361026">
        <stand>9.847113853227214e-08 3.3746917457669195e-05 0.0 8.119698226893572e-05 0.00017229553704429412 0.00025373540931425013 0.00024336326507803775 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00018847097684950346 0.3342502986097603 0.2018217758717858 0.18915559806693716 0.00018345971399751274 0.00010590480441622706</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.0004848580580026429" sigma-channel="0.5821130894466268" sigma-noise="0.15443319089880647" total="0.6022503586081291">
        <stand>7.764301114117862e-08 2.2979327801041927e-05 0.0 0.00011931182786389229 0.0001722734862135466 0.000252792559575537 0.0003560080566199672 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00012315148427081304 4.374493090420211e-05 0.3645701878417089 0.36396966229506206 0.0002709989974339884 3.695272763537668e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.0004008781749305076" sigma-channel="0.4944584839117111" sigma-noise="0.15308884479350324" total="0.5176152503701841">
        <stand>1.3723328335747796e-07 3.3751312232488436e-05 0.0 8.121105553680422e-05 0.00017225543989187684 0.0002529765742188437 0.00024351554777462902 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001807646849749161 0.33156357567215156 0.18812725174857556 0.20191239243754538 0.00018854928976235917 7.576249914671796e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.0004863851805947536" sigma-channel="0.5753700709149886" sigma-noise="0.14934059247053816" total="0.5944355033430576">
        <stand>1.5223999853231477e-07 2.2975638785402828e-05 0.0 0.00011930212871699044 0.00017231909106049792 0.00025251741797835327 0.0003582606974045586 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013313947336034024 3.2646795671765256e-05 0.3558225896069247 0.3605421446207039 0.0002659241710718595 0.00010689933110898854</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005244924536013248" sigma-channel="0.49653577833480744" sigma-noise="0.15527535281058666" total="0.5202484881759284">
        <stand>9.847113853227214e-08 1.7499381262130316e-05 0.0 0.00016557756470933854 2.5041381381812368e-08 0.0004973631423197589 2.6446792747092383e-07 0.0</stand>
        <channel-parameters>0.24148000893621457 9.872143306896129e-05 0.3342502986097603 0.2018217758717858 0.18915559806693716 1.9936949119980083e-07 0.00020757635151824301</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005073853117938754" sigma-channel="0.582113084642039" sigma-noise="0.15443319089880647" total="0.6022503725216877">
        <stand>7.764301114117862e-08 1.6239161661485713e-05 0.0 8.436699109387167e-05 0.00024367590499443456 0.0002528209647655664 0.00035603646180999655 0.0</stand>
        <channel-parameters>0.27105390623473463 9.052466790786846e-05 4.374493090420211e-05 0.3645701878417089 0.36396966229506206 0.0002710206199166169 5.22659546745149e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.094753315849193e-05" sigma-channel="0.49445848199477693" sigma-noise="0.15308884479350324" total="0.5176150958119745">
        <stand>1.3723328335747796e-07 4.999080577367814e-05 0.0 3.1277578716553237e-06 2.0161466942535717e-08 9.313790083832263e-06 1.4723636038237343e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0002684458625091356 0.33156357567215156 0.18812725174857556 0.20191239243754538 1.1400221230631257e-07 2.7891757763907864e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0005087908707308806" sigma-channel="0.5753700731652478" sigma-noise="0.14934059247053816" total="0.5944355242764215">
        <stand>1.5223999853231477e-07 1.6250085651691213e-05 0.0 8.437338113172377e-05 0.0002436499803895531 0.00025249799901608255 0.00035828011636682936 0.0</stand>
        <channel-parameters>0.2728557572186817 9.43302092306755e-05 3.2646795671765256e-05 0.3558225896069247 0.3605421446207039 0.0002659385850767513 0.000151119804068415</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00040160464918234407" sigma-channel="0.4965358062222252" sigma-noise="0.15527535281058666" total="0.520248405415626">
        <stand>9.847113853227214e-08 3.374219531996395e-05 0.0 8.122150640140342e-05 0.00017229553704429412 0.0002537354093142502 0.00024389220093297968 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0001884448922973834 0.3342502986097603 0.2018217758717858 0.18915559806693716 0.0001838584529799125 0.00010589002218960217</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.00048490405968046644" sigma-channel="0.582113090337543" sigma-noise="0.15443319089880647" total="0.6022503595062927">
        <stand>7.764301114117862e-08 2.29714590701314e-05 0.0 0.00011933076465724522 0.00017227348621354658 0.000252792559575537 0.00035606486700002593 0.0</stand>
        <channel-parameters>0.27105390623473463 0.0001272045968219181 4.374493090420211e-05 0.3645701878417089 0.36396966229506206 0.00027104224239924546 3.694008803998791e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00040106080089417196" sigma-channel="0.4944584839898954" sigma-noise="0.15308884479350324" total="0.5176152505863414">
        <stand>1.3723328335747796e-07 3.3747510316699895e-05 0.0 8.123080055320339e-05 0.00017225543989187684 0.00025297657421884367 0.00024381002049539386 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0001807441574595487 0.33156357567215156 0.18812725174857556 0.20191239243754538 0.0001887772941869718 7.57539625378253e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.0004864167098135694" sigma-channel="0.5753700706582963" sigma-noise="0.14934059247053816" total="0.5944355031203973">
        <stand>1.5223999853231477e-07 2.2970259395632427e-05 0.0 0.00011931507469183759 0.00017231909106049794 0.00025251741797835327 0.0003582995353291001 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013198764150023842 3.2646795671765256e-05 0.3558225896069247 0.3605421446207039 0.00026595299908164306 0.00010687436379369355</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005244924536013248" sigma-channel="0.49653577767400947" sigma-noise="0.15527535281058666" total="0.5202484875452492">
        <stand>9.847113853227214e-08 1.7499381262130316e-05 0.0 0.00016557756470933849 2.504138138176143e-08 0.0004973631423197589 2.6446792747090975e-07 0.0</stand>
        <channel-parameters>0.24148000893621457 9.533992694534525e-05 0.3342502986097603 0.2018217758717858 0.18915559806693716 1.9936949119979021e-07 0.00020757635151824293</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005073853117938754" sigma-channel="0.5821130841043027" sigma-noise="0.15443319089880647" total="0.6022503720019314">
        <stand>7.764301114117865e-08 1.623916166148571e-05 0.0 8.43669910938717e-05 0.00024367590499443456 0.0002528209647655664 0.00035603646180999655 0.0</stand>
        <channel-parameters>0.27105390623473463 8.69980967205573e-05 4.374493090428057e-05 0.3645701878417089 0.36396966229506206 0.0002710206199166169 5.226595467451488e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.0947533158491936e-05" sigma-channel="0.4944584841450845" sigma-noise="0.15308884479350324" total="0.5176150978660835">
        <stand>1.3723328335747796e-07 4.999080577367814e-05 0.0 3.1277578716553398e-06 2.016146694252697e-08 9.313790083832313e-06 1.4723636038235935e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 0.0002723777830149011 0.33156357567215156 0.18812725174857556 0.20191239243754538 1.1400221230630165e-07 2.789175776390801e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0005087908707308806" sigma-channel="0.5753700727922426" sigma-noise="0.14934059247053816" total="0.5944355239153798">
        <stand>1.5223999853231477e-07 1.6250085651691216e-05 0.0 8.437338113172376e-05 0.0002436499803895531 0.00025249799901608255 0.00035828011636682936 0.0</stand>
        <channel-parameters>0.2728557572186817 9.202693279782019e-05 3.264679567177995e-05 0.3558225896069247 0.3605421446207039 0.0002659385850767513 0.00015111980406841495</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.0004012790835300749" sigma-channel="0.4965358048157823" sigma-noise="0.15527535281058666" total="0.52024840382207">
        <stand>9.847113853227214e-08 3.3746917457669195e-05 0.0 8.119698226893577e-05 0.00017229553704429406 0.00025373540931425013 0.00024336326507803783 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00018508947072588738 0.3342502986097603 0.2018217758717858 0.18915559806693716 0.0001834597139975128 0.00010590480441622705</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.0004848580580026429" sigma-channel="0.5821130902033884" sigma-noise="0.15443319089880647" total="0.6022503593395871">
        <stand>7.764301114117865e-08 2.2979327801041927e-05 0.0 0.00011931182786389228 0.00017227348621354666 0.000252792559575537 0.0003560080566199672 0.0</stand>
        <channel-parameters>0.27105390623473463 0.0001266780554581242 4.374493090428057e-05 0.3645701878417089 0.36396966229506206 0.0002709989974339884 3.6952727635376697e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00040087817493050765" sigma-channel="0.4944584853647802" sigma-noise="0.15308884479350324" total="0.5176152517582466">
        <stand>1.3723328335747796e-07 3.3751312232488436e-05 0.0 8.121105553680422e-05 0.0001722554398918769 0.0002529765742188437 0.00024351554777462907 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00018469660548068166 0.33156357567215156 0.18812725174857556 0.20191239243754538 0.00018854928976235922 7.576249914671797e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.0004863851805947536" sigma-channel="0.5753700703866252" sigma-noise="0.14934059247053816" total="0.5944355028316406">
        <stand>1.5223999853231477e-07 2.2975638785402828e-05 0.0 0.00011930212871699048 0.00017231909106049786 0.00025251741797835327 0.0003582606974045586 0.0</stand>
        <channel-parameters>0.2728557572186817 0.000130836196927485 3.264679567177995e-05 0.3558225896069247 0.3605421446207039 0.0002659241710718595 0.00010689933110898858</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.109988655266364e-05" sigma-channel="0.4965358011993012" sigma-noise="0.15527535281058666" total="0.5202482481222618">
        <stand>9.847113853227214e-08 4.998973151550283e-05 0.0 3.159076038999366e-06 2.504138138174033e-08 1.0107676308741347e-05 2.6446792747087994e-07 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00027481292995430956 0.3342502986097603 0.2018217758717858 0.18915559806693716 1.9936949119976772e-07 4.218475087586208e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0005073541099119534" sigma-channel="0.5821130845592597" sigma-noise="0.15443319089880647" total="0.6022503724153899">
        <stand>7.764301114117865e-08 1.6247030392396254e-05 0.0 8.434805430051878e-05 0.00024367590499443456 0.00025276415438550763 0.00035603646180999655 0.0</stand>
        <channel-parameters>0.27105390623473463 8.999812654407463e-05 4.374493090428057e-05 0.3645701878417089 0.36396966229506206 0.0002710206199166169 5.225331507912611e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.000523803895463712" sigma-channel="0.4944584409972539" sigma-noise="0.15308884479350324" total="0.517615319174544">
        <stand>1.3723328335747796e-07 1.7508016775510183e-05 0.0 0.00016556961396166296 2.0161466942548062e-08 0.0004966393583538553 1.4723636038232951e-07 0.0</stand>
        <channel-parameters>0.24164899454120994 9.699490043109474e-05 0.33156357567215156 0.18812725174857556 0.20191239243754538 1.1400221230627856e-07 0.00014872728590815246</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.0005088121211220544" sigma-channel="0.575370073361734" sigma-noise="0.14934059247053816" total="0.5944355244847949">
        <stand>1.5223999853231477e-07 1.6244706261920812e-05 0.0 8.438632710657088e-05 0.0002436499803895531 0.00025253683694062405 0.00035828011636682936 0.0</stand>
        <channel-parameters>0.2728557572186817 9.548165380342887e-05 3.264679567177995e-05 0.3558225896069247 0.3605421446207039 0.0002659385850767513 0.00015114477138371006</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.0004016046491823439" sigma-channel="0.49653580495039296" sigma-noise="0.15527535281058666" total="0.5202484042017631">
        <stand>9.847113853227214e-08 3.3742195319963955e-05 0.0 8.122150640140336e-05 0.00017229553704429406 0.0002537354093142501 0.00024389220093297957 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00018506338617376738 0.3342502986097603 0.2018217758717858 0.18915559806693716 0.0001838584529799124 0.0001058900221896021</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.00048490405968046644" sigma-channel="0.5821130895775914" sigma-noise="0.15443319089880647" total="0.6022503587717514">
        <stand>7.764301114117865e-08 2.2971459070131387e-05 0.0 0.0001193307646572452 0.0001722734862135467 0.000252792559575537 0.00035606486700002593 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00012367802563460688 4.374493090428057e-05 0.3645701878417089 0.36396966229506206 0.00027104224239924546 3.694008803998793e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.000401060800894172" sigma-channel="0.49445848544280135" sigma-noise="0.15308884479350324" total="0.5176152519742481">
        <stand>1.3723328335747796e-07 3.374751031669988e-05 0.0 8.123080055320339e-05 0.0001722554398918769 0.0002529765742188438 0.0002438100204953938 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00018467607796531424 0.33156357567215156 0.18812725174857556 0.20191239243754538 0.00018877729418697177 7.575396253782533e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.00048641670981356934" sigma-channel="0.575370071191269" sigma-noise="0.14934059247053816" total="0.5944355036362758">
        <stand>1.5223999853231477e-07 2.297025939563244e-05 0.0 0.00011931507469183761 0.00017231909106049783 0.00025251741797835327 0.0003582995353291001 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0001342909179330937 3.264679567177995e-05 0.3558225896069247 0.3605421446207039 0.00026595299908164306 0.00010687436379369342</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0005096304118499548" sigma-channel="0.5364806460781031" sigma-noise="0.15527535281058666" total="0.5584999360160999">
        <stand>3.189691948440592e-08 1.6241706677935918e-05 0.0 8.437666750129621e-05 0.00024362773300550867 0.00025376045069563187 0.00035859601501390264 0.0</stand>
        <channel-parameters>0.24148000893621457 9.128951201660774e-05 3.4356060786699954e-05 0.3496151231568934 0.32751803252391176 0.00027032807245581036 0.00010168982292652748</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236463301787802" sigma-channel="0.5502157686681318" sigma-noise="0.15443319089880647" total="0.5714781507177064">
        <stand>2.7002159225059616e-07 1.7508132600608905e-05 0.0 0.0001655828243620067 2.840519002938336e-08 0.0004964684645699715 5.124918187705122e-07 0.0</stand>
        <channel-parameters>0.27105390623473463 9.616362940548453e-05 0.37526894261166194 0.21051578620837114 0.21005588753887594 3.901169271238919e-07 0.00010647446044105154</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0005094727819521695" sigma-channel="0.5356684233354947" sigma-noise="0.15308884479350324" total="0.5571149914707552">
        <stand>1.6477732118060035e-08 1.624418703731323e-05 0.0 8.434196542767828e-05 0.00024366278413501144 0.0002529564127519012 0.00035892419173012705 0.0</stand>
        <channel-parameters>0.24164899454120994 8.973235632508553e-05 2.7434669984553647e-05 0.3259589041279127 0.3497100579833892 0.0002779079284575154 7.296278657858526e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.088480337195546e-05" sigma-channel="0.5725323500628785" sigma-noise="0.14934059247053816" total="0.5916890289816409">
        <stand>4.963699805501182e-08 4.999503380148202e-05 0.0 3.163193989296332e-06 1.9418962270732242e-08 8.867437588800275e-06 1.0581695792169503e-06 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0002875334599469309 0.4096197837099561 0.20549794659941287 0.20814699529807001 7.854416357844821e-07 5.500332421538143e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.00048727600859547153" sigma-channel="0.5364806488759876" sigma-noise="0.15527535281058666" total="0.55849991875269">
        <stand>3.189691948440592e-08 2.2967383009663104e-05 0.0 0.00011930605490789857 0.00017229553704429406 0.00025373540931425013 0.00035862105639528443 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00012844138385264924 3.4356060786699954e-05 0.3496151231568934 0.32751803252391176 0.00027034694993374416 7.189729612149693e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00040056151174121707" sigma-channel="0.5502158147508708" sigma-noise="0.15443319089880647" total="0.5714780955580682">
        <stand>2.7002159225059616e-07 3.374855039632899e-05 0.0 8.123921089434702e-05 0.0001722734862135466 0.000252792559575537 0.00024316341317566403 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00018464714909023261 0.37526894261166194 0.21051578620837114 0.21005588753887594 0.00018509985928092537 5.4210518738180446e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0004871092880145914" sigma-channel="0.5356684272354437" sigma-noise="0.15308884479350324" total="0.557114975218367">
        <stand>1.6477732118060035e-08 2.2971363775010546e-05 0.0 0.00011932159183053902 0.0001722554398918769 0.0002529765742188437 0.00035894435319706967 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012200242863949924 2.7434669984553647e-05 0.3259589041279127 0.3497100579833892 0.0002779235390840537 5.157861607943443e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.00040005771419217073" sigma-channel="0.5725323603638168" sigma-noise="0.14934059247053816" total="0.5916891720062059">
        <stand>4.963699805501182e-08 3.374580689508625e-05 0.0 8.122616905421606e-05 0.00017231909106049792 0.00025251741797835327 0.0002425918108103361 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0001937686012987693 0.4096197837099561 0.20549794659941287 0.20814699529807001 0.00018006727130805595 0.000156624101240049</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.0005096029332643039" sigma-channel="0.5364806455544365" sigma-noise="0.15527535281058666" total="0.5584999354880058">
        <stand>3.189691948440592e-08 1.6248643575436596e-05 0.0 8.435997324704167e-05 0.00024362773300550867 0.0002537103679328683 0.00035859601501390264 0.0</stand>
        <channel-parameters>0.24148000893621457 8.818349099235653e-05 3.4356060786699954e-05 0.3496151231568934 0.32751803252391176 0.00027032807245581036 0.0001016680535041293</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.091849431576786e-05" sigma-channel="0.5502158177723872" sigma-noise="0.15443319089880647" total="0.5714779603543929">
        <stand>2.7002159225059616e-07 4.999432465449086e-05 0.0 3.132221032383695e-06 2.840519002940446e-08 9.116654581102394e-06 5.124918187704824e-07 0.0</stand>
        <channel-parameters>0.27105390623473463 0.0002731598526701164 0.37526894261166194 0.21051578620837114 0.21005588753887594 3.9011692712386906e-07 1.9551906874105346e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.000509494850910422" sigma-channel="0.5356684226689877" sigma-noise="0.15308884479350324" total="0.5571149908500881">
        <stand>1.6477732118060035e-08 1.623860196085473e-05 0.0 8.435540640564e-05 0.00024366278413501144 0.00025299673568578623 0.00035892419173012705 0.0</stand>
        <channel-parameters>0.24164899454120994 8.565052625872083e-05 2.7434669984553647e-05 0.3259589041279127 0.3497100579833892 0.0002779079284575154 7.297532355317642e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005233657170320917" sigma-channel="0.572532369291896" sigma-noise="0.14934059247053816" total="0.5916892768659215">
        <stand>4.963699805501182e-08 1.7500241887869982e-05 0.0 0.00016559651424899837 1.9418962270711136e-08 0.0004961673983679064 1.0581695792169202e-06 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0001000248733456818 0.4096197837099561 0.20549794659941287 0.20814699529807001 7.854416357844598e-07 0.0003077649078736631</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.0004872353898423134" sigma-channel="0.5364806481252452" sigma-noise="0.15527535281058666" total="0.558499917996109">
        <stand>3.189691948440592e-08 2.2974319907163792e-05 0.0 0.00011928936065364406 0.00017229553704429403 0.00025373540931425013 0.0003585709736325209 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00012533536282839804 3.4356060786699954e-05 0.3496151231568934 0.32751803252391176 0.0002703091949778766 7.191906554389515e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.00040117937978950387" sigma-channel="0.5502158150245483" sigma-noise="0.15443319089880647" total="0.5714780962549745">
        <stand>2.7002159225059616e-07 3.3753906858770796e-05 0.0 8.121139243527603e-05 0.0001722734862135466 0.00025279255957553695 0.00024418839681320507 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00018467633298536833 0.37526894261166194 0.21051578620837114 0.21005588753887594 0.0001858800931351732 5.421913239028162e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00048707654626855423" sigma-channel="0.535668428165672" sigma-noise="0.15308884479350324" total="0.5571149760841588">
        <stand>1.6477732118060035e-08 2.2976948851469047e-05 0.0 0.0001193081508525773 0.00017225543989187692 0.0002529765742188437 0.0003589040302631845 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012608425870586394 2.7434669984553647e-05 0.3259589041279127 0.3497100579833892 0.0002778923178309771 5.159115305402558e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00040134103291607996" sigma-channel="0.5725323608718438" sigma-noise="0.14934059247053816" total="0.5916891733668643">
        <stand>4.963699805501182e-08 3.374946879426574e-05 0.0 8.1207151205486e-05 0.00017231909106049792 0.0002525174179783533 0.00024470814996877004 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00019378973199384337 0.4096197837099561 0.20549794659941287 0.20814699529807001 0.00018163815457962498 0.00015664113905515225</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.0005096029332643039" sigma-channel="0.5364806461209254" sigma-noise="0.15527535281058666" total="0.5584999360321604">
        <stand>3.189691948440593e-08 1.6248643575436603e-05 0.0 8.435997324704167e-05 0.00024362773300550867 0.00025371036793286824 0.00035859601501390264 0.0</stand>
        <channel-parameters>0.24148000893621457 9.15649971159726e-05 3.435606078671194e-05 0.34961512315689347 0.3275180325239117 0.00027032807245581036 0.00010166805350412924</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.0918494315767886e-05" sigma-channel="0.5502158160328892" sigma-noise="0.15443319089880647" total="0.5714779586796138">
        <stand>2.7002159225059616e-07 4.999432465449086e-05 0.0 3.132221032383728e-06 2.840519002935352e-08 9.116654581102492e-06 5.124918187705558e-07 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00026963328148280524 0.37526894261166194 0.21051578620837108 0.210055887538876 3.9011692712392497e-07 1.9551906874105557e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0005094948509104221" sigma-channel="0.5356684233121114" sigma-noise="0.15308884479350324" total="0.5571149914684542">
        <stand>1.6477732118060052e-08 1.6238601960854728e-05 0.0 8.435540640564e-05 0.00024366278413501144 0.0002529967356857863 0.00035892419173012705 0.0</stand>
        <channel-parameters>0.24164899454120994 8.958244676448631e-05 2.743466998462296e-05 0.32595890412791273 0.34971005798338917 0.0002779079284575154 7.297532355317642e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005233657170320915" sigma-channel="0.5725323696989254" sigma-noise="0.14934059247053816" total="0.5916892772597727">
        <stand>4.9636998055011795e-08 1.7500241887869982e-05 0.0 0.00016559651424899837 1.9418962270702404e-08 0.0004961673983679062 1.058169579216994e-06 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00010232814977853712 0.4096197837099561 0.20549794659941284 0.20814699529807007 7.854416357845146e-07 0.0003077649078736631</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00048727600859547164" sigma-channel="0.5364806480770621" sigma-noise="0.15527535281058666" total="0.5584999179852628">
        <stand>3.189691948440593e-08 2.2967383009663104e-05 0.0 0.00011930605490789857 0.00017229553704429412 0.00025373540931425013 0.0003586210563952845 0.0</stand>
        <channel-parameters>0.24148000893621457 0.00012505987772903316 3.435606078671194e-05 0.34961512315689347 0.3275180325239117 0.0002703469499337442 7.189729612149692e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.00040056151174121707" sigma-channel="0.550215813578689" sigma-noise="0.15443319089880647" total="0.5714780944294983">
        <stand>2.7002159225059616e-07 3.3748550396328993e-05 0.0 8.123921089434696e-05 0.00017227348621354666 0.000252792559575537 0.00024316341317566397 0.0</stand>
        <channel-parameters>0.27105390623473463 0.0001811205779029215 0.37526894261166194 0.21051578620837108 0.210055887538876 0.00018509985928092534 5.4210518738180446e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.0004871092880145914" sigma-channel="0.5356684281453982" sigma-noise="0.15308884479350324" total="0.5571149760932921">
        <stand>1.6477732118060052e-08 2.2971363775010546e-05 0.0 0.00011932159183053904 0.00017225543989187684 0.0002529765742188437 0.00035894435319706967 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012593434914526477 2.743466998462296e-05 0.32595890412791273 0.34971005798338917 0.0002779235390840537 5.157861607943443e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.0004000577141921707" sigma-channel="0.5725323611479738" sigma-noise="0.14934059247053816" total="0.5916891727649746">
        <stand>4.9636998055011795e-08 3.374580689508625e-05 0.0 8.122616905421607e-05 0.00017231909106049786 0.00025251741797835327 0.00024259181081033604 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0001960718777316246 0.4096197837099561 0.20549794659941284 0.20814699529807007 0.00018006727130805592 0.000156624101240049</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0005096304118499548" sigma-channel="0.5364806455133506" sigma-noise="0.15527535281058666" total="0.5584999354736133">
        <stand>3.189691948440593e-08 1.6241706677935918e-05 0.0 8.437666750129623e-05 0.00024362773300550867 0.0002537604506956319 0.00035859601501390264 0.0</stand>
        <channel-parameters>0.24148000893621457 8.79080058929917e-05 3.435606078671194e-05 0.34961512315689347 0.3275180325239117 0.00027032807245581036 0.00010168982292652751</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236463301787803" sigma-channel="0.5502157680630791" sigma-noise="0.15443319089880647" total="0.5714781501351652">
        <stand>2.7002159225059616e-07 1.7508132600608905e-05 0.0 0.00016558282436200677 2.840519002933242e-08 0.0004964684645699715 5.124918187705259e-07 0.0</stand>
        <channel-parameters>0.27105390623473463 9.263705821817338e-05 0.37526894261166194 0.21051578620837108 0.210055887538876 3.9011692712390226e-07 0.00010647446044105154</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0005094727819521695" sigma-channel="0.5356684226912706" sigma-noise="0.15308884479350324" total="0.557114990851331">
        <stand>1.6477732118060052e-08 1.624418703731323e-05 0.0 8.434196542767827e-05 0.00024366278413501144 0.00025295641275190116 0.00035892419173012705 0.0</stand>
        <channel-parameters>0.24164899454120994 8.580043581932e-05 2.743466998462296e-05 0.32595890412791273 0.34971005798338917 0.0002779079284575154 7.296278657858528e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.088480337195544e-05" sigma-channel="0.572532351224248" sigma-noise="0.14934059247053816" total="0.5916890301054095">
        <stand>4.9636998055011795e-08 4.999503380148202e-05 0.0 3.163193989296299e-06 1.9418962270723504e-08 8.867437588800176e-06 1.0581695792169643e-06 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00028983673637978616 0.4096197837099561 0.20549794659941284 0.20814699529807007 7.854416357844926e-07 5.500332421538082e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00048723538984231336" sigma-channel="0.5364806489259071" sigma-noise="0.15527535281058666" total="0.5584999187652041">
        <stand>3.189691948440593e-08 2.297431990716379e-05 0.0 0.00011928936065364404 0.00017229553704429414 0.00025373540931425013 0.00035857097363252086 0.0</stand>
        <channel-parameters>0.24148000893621457 0.0001287168689520141 3.435606078671194e-05 0.34961512315689347 0.3275180325239117 0.00027030919497787655 7.191906554389522e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.00040117937978950403" sigma-channel="0.5502158138521794" sigma-noise="0.15443319089880647" total="0.5714780951262245">
        <stand>2.7002159225059616e-07 3.3753906858770776e-05 0.0 8.121139243527607e-05 0.00017227348621354666 0.00025279255957553706 0.0002441883968132051 0.0</stand>
        <channel-parameters>0.27105390623473463 0.00018114976179805714 0.37526894261166194 0.21051578620837108 0.210055887538876 0.00018588009313517324 5.4219132390281637e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.0004870765462685542" sigma-channel="0.5356684272546172" sigma-noise="0.15308884479350324" total="0.5571149752081758">
        <stand>1.6477732118060052e-08 2.2976948851469064e-05 0.0 0.00011930815085257731 0.00017225543989187684 0.0002529765742188437 0.00035890403026318443 0.0</stand>
        <channel-parameters>0.24164899454120994 0.00012215233820009843 2.743466998462296e-05 0.32595890412791273 0.34971005798338917 0.00027789231783097705 5.1591153054025536e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.0004013410329160799" sigma-channel="0.5725323616560857" sigma-noise="0.14934059247053816" total="0.5916891741257152">
        <stand>4.9636998055011795e-08 3.374946879426575e-05 0.0 8.120715120548597e-05 0.00017231909106049786 0.0002525174179783532 0.0002447081499687701 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00019609300842669865 0.4096197837099561 0.20549794659941284 0.20814699529807007 0.000181638154579625 0.00015664113905515217</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.012743354103287" sigma-channel="1.2643145719510755" sigma-noise="0.15527535281058666" total="1.627344730940147">
        <stand>8.832221768434182e-08 2.3864427885971233e-05 1.0077172772233087 5.743184568143136e-05 1.0506665598939583e-20 0.0002132837031706323 1.7855590170875467e-20 0.10077172772233084</stand>
        <channel-parameters>0.24148000893621452 0.7634909424867994 0.23638456096819704 0.2854289636056102 0.26742043832825524 1.3460459880644638e-20 0.8651007329252702</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.307382395674208" sigma-channel="1.0418475814381334" sigma-noise="0.15443319089880647" total="2.5363969549869205">
        <stand>3.922760574431688e-08 2.3861373654450057e-05 1.0077552436985717 5.742449540451555e-05 6.428493803963975e-22 2.0732310962568357 6.428493803963975e-22 0.10077552436985715</stand>
        <channel-parameters>0.2710539062347347 0.7529575080197588 0.2653068591778039 0.2977084295542752 0.2971780408472481 4.893471772591156e-22 0.44463280070613553</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.0125064509986574" sigma-channel="1.099003618960249" sigma-noise="0.15308884479350324" total="1.502136632334699">
        <stand>9.734248813212643e-09 2.385887408220644e-05 1.0074815576930258 5.7418479963958956e-05 1.9635407840641187e-20 0.00017165455874021084 1.9635407840641187e-20 0.10074815576930256</stand>
        <channel-parameters>0.24164899454120997 0.746090608787842 0.23439619547269017 0.26615230132165063 0.28557289717989076 2.089343681583563e-20 0.6208325199672895</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.3071561183299845" sigma-channel="1.618375650108566" sigma-noise="0.14934059247053816" total="2.822128932520847">
        <stand>8.715890060533689e-08 2.3867690321729952e-05 1.007686916530082 5.7439697020165954e-05 7.51630461028242e-21 2.0730128073688125 7.51630461028242e-21 0.10076869165300816</stand>
        <channel-parameters>0.27285575721868177 0.7976771241763478 0.2896996285263148 0.2905230096415821 0.29434935133806517 5.5790855304339495e-21 1.2858575549609168</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.012743319386058" sigma-channel="1.2639522062278756" sigma-noise="0.15527535281058666" total="1.6270631966152564">
        <stand>8.832221768434182e-08 2.3864427885971237e-05 1.0077172427890775 5.7431845681431356e-05 1.0506665598939583e-20 0.00021275476731569043 1.0506665598939583e-20 0.10077172427890772</stand>
        <channel-parameters>0.24148000893621452 0.763230018505616 0.23638456096819704 0.2854289636056102 0.26742043832825524 7.920463531054563e-21 0.8648014101512674</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.3065947741235404" sigma-channel="1.041592166590279" sigma-noise="0.15443319089880647" total="2.535575537026544">
        <stand>3.922760574431688e-08 2.3861373654450057e-05 1.0074201666373106 5.742449540451556e-05 1.5340698524268164e-20 2.0725190233332156 1.5340698524268164e-20 0.10074201666373107</stand>
        <channel-parameters>0.2710539062347347 0.7526942587872516 0.2653068591778039 0.2977084295542752 0.2971780408472481 1.1677583815052825e-20 0.4444800869437915</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125064788109457" sigma-channel="1.0987100018869096" sigma-noise="0.15308884479350324" total="1.5019218462625417">
        <stand>9.734248813212643e-09 2.385887408220644e-05 1.0074815854169203 5.741847996395895e-05 1.9635407840641187e-20 0.00017136008601944616 1.9635407840641187e-20 0.10074815854169202</stand>
        <channel-parameters>0.24164899454120997 0.7458369711312098 0.23439619547269017 0.26615230132165063 0.28557289717989076 1.5203309342586777e-20 0.6206175477883131</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.306660159220391" sigma-channel="1.6178859435637605" sigma-noise="0.14934059247053816" total="2.821442650325413">
        <stand>8.715890060533689e-08 2.3867690321729952e-05 1.0080219579425969 5.7439697020165954e-05 7.181544533589347e-21 2.072296247136079 7.181544533589347e-21 0.10080219579425967</stand>
        <channel-parameters>0.27285575721868177 0.7974000447050901 0.2896996285263148 0.2905230096415821 0.29434935133806517 5.330605034115279e-21 1.2854130839171944</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.0382300224996244" sigma-channel="3.499469120991947" sigma-noise="0.15527535281058666" total="4.6369425523274135">
        <stand>8.832221768434182e-08 2.3864427885971233e-05 3.023151797235135 5.7431845681431356e-05 2.6008303367866836e-20 0.0006393221736569551 2.0496609938914924e-20 0.3023151797235135</stand>
        <channel-parameters>0.24148000893621455 2.2902119034792148 0.23638456096819707 0.28542896360561015 0.2674204383282552 1.9606393330971127e-20 2.5950028760018076</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359560821403" sigma-channel="2.6834672467058867" sigma-noise="0.15443319089880647" total="7.424962238608915">
        <stand>3.922760574431688e-08 2.386137365445005e-05 3.022930648590638 5.742449540451556e-05 1.2951934999093018e-20 6.2189812158468865 2.3975321856996842e-20 0.30229306485906376</stand>
        <channel-parameters>0.27105390623473463 2.258609274826769 0.26530685917780383 0.2977084295542751 0.2971780408472481 1.8250396488467908e-20 1.3337456883560628</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.0375193757175194" sigma-channel="2.9567797668470566" sigma-noise="0.15308884479350324" total="4.241757506257954">
        <stand>9.734248813212642e-09 2.3858874082206443e-05 3.0224447008034216 5.741847996395894e-05 3.1347756377164e-20 0.0005146692034998679 2.583606294821209e-20 0.3022444700803421</stand>
        <channel-parameters>0.24164899454120994 2.238018188706894 0.23439619547269022 0.2661523013216508 0.2855728971798909 2.4271950003077133e-20 1.8622825877228921</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972341016285" sigma-channel="4.575164730305827" sigma-noise="0.14934059247053816" total="8.297848701145755">
        <stand>8.715890060533687e-08 2.3867690321729952e-05 3.023395796445997 5.7439697020165954e-05 5.02140115039612e-22 6.218321861873704 1.1525526972943436e-20 0.3023395796445996</stand>
        <channel-parameters>0.2728557572186817 2.3927542930577856 0.2896996285263147 0.2905230096415822 0.2943493513380652 8.554988667889928e-21 3.857128193839028</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.0382299877835197" sigma-channel="3.499076400583102" sigma-noise="0.15527535281058666" total="4.636646153306837">
        <stand>8.832221768434182e-08 2.3864427885971233e-05 3.023151762802023 5.7431845681431356e-05 2.6008303367866836e-20 0.0006387932378020131 2.6008303367866836e-20 0.30231517628020227</stand>
        <channel-parameters>0.24148000893621455 2.289950979498031 0.23638456096819707 0.28542896360561015 0.2674204383282552 1.9606393330971127e-20 2.594703553227805</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.920571944073255" sigma-channel="2.6831697746889778" sigma-noise="0.15443319089880647" total="7.424120532652306">
        <stand>3.922760574431688e-08 2.3861373654450053e-05 3.0225955824170097 5.742449540451556e-05 1.9285481411891926e-21 6.2182691429232655 1.9285481411891926e-21 0.3022595582417009</stand>
        <channel-parameters>0.27105390623473463 2.2583460255942613 0.26530685917780383 0.2977084295542751 0.2971780408472481 1.4680415317773471e-21 1.3335929745937185</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.0375194035289024" sigma-channel="2.9564523894207997" sigma-noise="0.15308884479350324" total="4.241529329396031">
        <stand>9.734248813212642e-09 2.3858874082206437e-05 3.0224447285264153 5.741847996395895e-05 2.0324369519260175e-20 0.0005143747307791031 2.583606294821209e-20 0.30224447285264144</stand>
        <channel-parameters>0.24164899454120994 2.237764551050261 0.23439619547269022 0.2661523013216508 0.2855728971798909 2.0004354398140494e-20 1.8620676155439153</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920476377098884" sigma-channel="4.574645106889169" sigma-noise="0.14934059247053816" total="8.297148531425009">
        <stand>8.715890060533687e-08 2.3867690321729952e-05 3.0237308269720384 5.7439697020165954e-05 5.02140115039612e-22 6.21760530164097 5.02140115039612e-22 0.3023730826972037</stand>
        <channel-parameters>0.2728557572186817 2.3924772135865275 0.2896996285263147 0.2905230096415822 0.2943493513380652 3.7272074447800677e-22 3.8566837227953052</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.076460026684464" sigma-channel="6.941243909181382" sigma-noise="0.15527535281058666" total="9.226502256967818">
        <stand>8.832221768434183e-08 2.386442788597124e-05 6.046303577251826 5.7431845681431356e-05 2.8591909662688045e-20 0.0012783798793864394 2.996983301992602e-20 0.6046303577251825</stand>
        <channel-parameters>0.24148000893621455 4.580293344967838 0.23638456096819707 0.28542896360561015 0.2674204383282552 1.8957175008753544e-20 5.189856090616614</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.84232530474209" sigma-channel="5.276360509192291" sigma-noise="0.15443319089880647" total="14.814648145525371">
        <stand>3.922760574431688e-08 2.386137365445005e-05 6.045693745721061 5.742449540451556e-05 1.488048314028221e-20 12.437606395231963 1.488048314028221e-20 0.6045693745721059</stand>
        <channel-parameters>0.27105390623473463 4.517086925037285 0.2653068591778038 0.2977084295542751 0.2971780408472481 1.1327260541899977e-20 2.667415019830953</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.07503876438766" sigma-channel="5.845603150792858" sigma-noise="0.15308884479350324" total="8.432117668757495">
        <stand>9.734248813212643e-09 2.3858874082206437e-05 6.044889415469861 5.741847996395895e-05 2.4113658751664618e-20 0.0010291911706393534 2.962535218061653e-20 0.6044889415469858</stand>
        <channel-parameters>0.24164899454121 4.47590955858547 0.23439619547269022 0.26615230132165074 0.28557289717989087 2.0271079123449036e-20 3.7244576893562957</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.841696697442796" sigma-channel="9.09590625942256" sigma-noise="0.14934059247053816" total="16.563525613732143">
        <stand>8.715890060533687e-08 2.386769032172995e-05 6.046959126526462 5.7439697020165954e-05 1.004280230079224e-21 12.436285443631041 1.2027667087983048e-20 0.6046959126526462</stand>
        <channel-parameters>0.2728557572186817 4.785370046379941 0.28969962852631476 0.29052300964158223 0.2943493513380652 8.927709412367934e-21 7.714034152156193</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.076459991972156" sigma-channel="6.940847935478095" sigma-noise="0.15527535281058666" total="9.226204340499903">
        <stand>8.832221768434183e-08 2.3864427885971233e-05 6.04630354282249 5.743184568143136e-05 1.687956112616523e-20 0.0012778509435314972 2.3080216233736133e-20 0.6046303542822489</stand>
        <channel-parameters>0.24148000893621455 4.580032420986655 0.23638456096819707 0.28542896360561015 0.2674204383282552 1.8957175008753544e-20 5.18955676784261</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.841537704203747" sigma-channel="5.2760579388674635" sigma-noise="0.15443319089880647" total="14.813804474260873">
        <stand>3.922760574431688e-08 2.386137365445005e-05 6.045358716294237 5.742449540451556e-05 3.857096282378385e-21 12.436894322308344 3.857096282378385e-21 0.6045358716294233</stand>
        <channel-parameters>0.27105390623473463 4.516823675804776 0.2653068591778038 0.2977084295542751 0.2971780408472481 2.9360830635546942e-21 2.667262306068609</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.075038792195987" sigma-channel="5.845271976487581" sigma-noise="0.15308884479350324" total="8.431888104107959">
        <stand>9.734248813212643e-09 2.3858874082206437e-05 6.044889443189814 5.7418479963958956e-05 2.4113658751664618e-20 0.0010288966979185887 3.031431385923552e-20 0.6044889443189814</stand>
        <channel-parameters>0.24164899454121 4.475655920928838 0.23439619547269022 0.26615230132165074 0.28557289717989087 2.2404876925917354e-20 3.7242427171773187</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.841200717312054" sigma-channel="9.095383541627244" sigma-noise="0.14934059247053816" total="16.56282408524533">
        <stand>8.715890060533687e-08 2.386769032172995e-05 6.047294120309608 5.7439697020165954e-05 1.2027667087983048e-20 12.43556888339831 1.2027667087983048e-20 0.6047294120309608</stand>
        <channel-parameters>0.2728557572186817 4.7850929669086835 0.28969962852631476 0.29052300964158223 0.2943493513380652 8.927709412367934e-21 7.713589681112472</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.12743336589268" sigma-channel="11.54806098004583" sigma-noise="0.15527535281058666" total="15.360557588012353">
        <stand>8.832221768434182e-08 2.386442788597123e-05 10.077172617272126 5.743184568143136e-05 1.1482694643649817e-21 0.002130456820359085 0.0 1.007717261727212</stand>
        <channel-parameters>0.24148000893621452 7.633735266952669 0.23638456096819707 0.28542896360561015 0.2674204383282552 4.328122148117247e-21 8.649660376769688</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.070279621694354" sigma-channel="8.761346244946875" sigma-noise="0.15443319089880647" total="24.6783881049282">
        <stand>3.9227605744316884e-08 2.3861373654450053e-05 10.076044522837838 5.742449540451553e-05 6.046566652715381e-22 20.729106634412066 1.9323432334435483e-21 1.0076044522837837</stand>
        <channel-parameters>0.27105390623473463 7.528390458651307 0.2653068591778038 0.2977084295542751 0.2971780408472481 1.4709304163881743e-21 4.4456407951308075</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125064616246418" sigma-channel="9.718287172146043" sigma-noise="0.15308884479350324" total="14.035151414853484">
        <stand>9.734248813212643e-09 2.3858874082206437e-05 10.074815701693357 5.741847996395896e-05 4.0189431252774365e-21 0.0017152204601586678 5.7413473218249085e-22 1.0074815701693356</stand>
        <channel-parameters>0.24164899454120997 7.459764718423576 0.23439619547269022 0.2661523013216508 0.2855728971798909 1.3336236265426996e-21 6.207357824867501</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.0693291844267" sigma-channel="15.14034155116272" sigma-noise="0.14934059247053816" total="27.594314521615956">
        <stand>8.715890060533687e-08 2.3867690321729952e-05 10.078376919022173 5.743969702016596e-05 1.627474326583949e-21 20.726903552640824 8.380390698330243e-22 1.0078376919022172</stand>
        <channel-parameters>0.2728557572186817 7.97552438414282 0.28969962852631476 0.29052300964158223 0.2943493513380652 6.220465894966002e-22 12.856575429912418</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433331189362" sigma-channel="11.547664301782499" sigma-noise="0.15527535281058666" total="15.360259344800712">
        <stand>8.832221768434182e-08 2.386442788597123e-05 10.077172582851738 5.743184568143136e-05 5.167212589642418e-21 0.002129927884504143 2.870673660912454e-21 1.0077172582851737</stand>
        <channel-parameters>0.24148000893621452 7.633474342971484 0.23638456096819707 0.28542896360561015 0.2674204383282552 4.7609343629289715e-21 8.649361053995685</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.069492059582135" sigma-channel="8.761042552652171" sigma-noise="0.15443319089880647" total="24.6775440452845">
        <stand>3.9227605744316884e-08 2.3861373654450053e-05 10.075709580520988 5.742449540451554e-05 4.203721716756823e-21 20.728394561488447 3.23486935619887e-21 1.007570958052099</stand>
        <channel-parameters>0.27105390623473463 7.528127209418796 0.2653068591778038 0.2977084295542751 0.2971780408472481 2.4624340265861764e-21 4.445488081368463</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125064644047502" sigma-channel="9.71795517060479" sigma-noise="0.15308884479350324" total="14.03492155084685">
        <stand>9.734248813212643e-09 2.3858874082206437e-05 10.074815729406103 5.741847996395894e-05 4.0189431252774365e-21 0.0017149259874379027 5.7413473218249085e-22 1.0074815729406101</stand>
        <channel-parameters>0.24164899454120997 7.459511080766942 0.23439619547269022 0.2661523013216508 0.2855728971798909 4.445412088475666e-22 6.207142852688524</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.06883316586232" sigma-channel="15.13981816604919" sigma-noise="0.14934059247053816" total="27.593612673007893">
        <stand>8.715890060533687e-08 2.3867690321729952e-05 10.078711825704614 5.743969702016596e-05 4.282847462927969e-21 20.726186992408092 2.775743790948931e-21 1.007871182570461</stand>
        <channel-parameters>0.2728557572186817 7.975247304671561 0.28969962852631476 0.29052300964158223 0.2943493513380652 2.060335872908852e-21 12.856130958868693</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127421788576765" sigma-channel="1.2643166139689301" sigma-noise="0.15527535281058666" total="1.627345586034419">
        <stand>8.832221768434182e-08 2.3864427885971233e-05 1.0077161078101904 5.7431845681431356e-05 1.0506665598939583e-20 0.00021328370317081187 2.5385987248959593e-16 0.10077161078101902</stand>
        <channel-parameters>0.24148000893621452 0.763494323992923 0.23638456096819704 0.28542896360561026 0.2674204383282551 1.9138367514362324e-16 0.8651007329252702</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.3073823956140633" sigma-channel="1.0418450327397153" sigma-noise="0.15443319089880647" total="2.5363959080327545">
        <stand>3.9227605744316864e-08 2.386137365445005e-05 1.0077552435622266 5.742449540451554e-05 1.5340698524268164e-20 2.0732310962568357 2.878565910935778e-20 0.10077552435622267</stand>
        <channel-parameters>0.2710539062347347 0.7529539814485714 0.2653068591778037 0.2977084295542752 0.2971780408472481 2.1912101746168718e-20 0.44463280070613564</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.012507626413362" sigma-channel="1.0990062882627705" sigma-noise="0.15308884479350324" total="1.5021393775500798">
        <stand>9.734248813212643e-09 2.385887408220644e-05 1.0074827272743896 5.7418479963958956e-05 1.2286483268705305e-20 0.00017165455874003144 2.539058032681705e-16 0.10074827272743896</stand>
        <channel-parameters>0.24164899454120997 0.7460945407083477 0.23439619547269017 0.26615230132165063 0.28557289717989076 1.9659994996118813e-16 0.6208325199672895</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.307156118371103" sigma-channel="1.6183745148536501" sigma-noise="0.14934059247053816" total="2.8221282815323003">
        <stand>8.715890060533689e-08 2.3867690321729955e-05 1.0076869166232931 5.743969702016596e-05 7.181544533589347e-21 2.0730128073688125 7.203880561317198e-21 0.1007686916623293</stand>
        <channel-parameters>0.27285575721868177 0.7976748208999154 0.28969962852631487 0.2905230096415821 0.29434935133806517 5.347184272925446e-21 1.2858575549609168</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.0127421441404472" sigma-channel="1.2639501643283986" sigma-noise="0.15527535281058666" total="1.6270608788900396">
        <stand>8.832221768434182e-08 2.3864427885971233e-05 1.007716073375959 5.743184568143136e-05 2.5204514742811348e-20 0.0002127547673158699 2.5375796357463354e-16 0.10077160733759588</stand>
        <channel-parameters>0.24148000893621452 0.7632266369994923 0.23638456096819704 0.28542896360561026 0.2674204383282551 1.912791077125247e-16 0.8648014101512674</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.3065947740633956" sigma-channel="1.0415947150280858" sigma-noise="0.15443319089880647" total="2.535576583848769">
        <stand>3.9227605744316864e-08 2.386137365445005e-05 1.0074201665009657 5.742449540451554e-05 6.428493803963975e-22 2.072519023333216 1.537365240013147e-20 0.10074201665009655</stand>
        <channel-parameters>0.2710539062347347 0.7526977853584387 0.2653068591778037 0.2977084295542752 0.2971780408472481 1.1702663494749036e-20 0.4444800869437915</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.0125076542256501" sigma-channel="1.0987073327863208" sigma-noise="0.15308884479350324" total="1.5019206861163372">
        <stand>9.734248813212643e-09 2.385887408220644e-05 1.007482754998284 5.7418479963958956e-05 1.2286483268705305e-20 0.00017136008601926673 2.537929283798234e-16 0.1007482754998284</stand>
        <channel-parameters>0.24164899454120997 0.7458330392107039 0.23439619547269017 0.26615230132165063 0.28557289717989076 1.9649548277710895e-16 0.6206175477883131</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.3066601592615323" sigma-channel="1.6178870787703217" sigma-noise="0.14934059247053816" total="2.821443301315101">
        <stand>8.715890060533689e-08 2.386769032172996e-05 1.008021958035808 5.743969702016596e-05 7.181544533589347e-21 2.072296247136079 7.53892448147528e-21 0.10080219580358078</stand>
        <channel-parameters>0.27285575721868177 0.7974023479815229 0.28969962852631487 0.2905230096415821 0.29434935133806517 5.5958754561508664e-21 1.2854130839171942</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.0382264967627854" sigma-channel="3.4994713340044292" sigma-noise="0.15527535281058666" total="4.636941912331947">
        <stand>8.832221768434182e-08 2.3864427885971233e-05 3.0231482889957793 5.7431845681431356e-05 3.151999679681875e-20 0.0006393221736574936 7.614857464400759e-16 0.302314828899578</stand>
        <channel-parameters>0.24148000893621455 2.2902152849853388 0.23638456096819707 0.2854289636056102 0.267420438328255 5.740470206556504e-16 2.5950028760018076</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.92135956064097" sigma-channel="2.6834642784771563" sigma-noise="0.15443319089880647" total="7.424961165689035">
        <stand>3.9227605744316864e-08 2.3861373654450047e-05 3.0229306481816036 5.742449540451555e-05 9.094838716714632e-21 6.2189812158468865 8.65542590489743e-20 0.30229306481816026</stand>
        <channel-parameters>0.27105390623473463 2.2586057482555817 0.2653068591778038 0.29770842955427523 0.29717804084724814 6.588647922356651e-20 1.3337456883560628</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.0375229019616388" sigma-channel="2.9567827429608036" sigma-noise="0.15308884479350324" total="4.241762105942821">
        <stand>9.73424881321264e-09 2.3858874082206437e-05 3.0224482095475134 5.741847996395894e-05 2.0324369519260175e-20 0.0005146692034993296 7.615908130960652e-16 0.30224482095475125</stand>
        <channel-parameters>0.24164899454120994 2.2380221206273996 0.23439619547269022 0.2661523013216507 0.2855728971798909 5.896847581645938e-16 1.8622825877228921</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972341139664" sigma-channel="4.575163525721299" sigma-noise="0.14934059247053816" total="8.29784803707987">
        <stand>8.715890060533687e-08 2.3867690321729952e-05 3.0233957967256315 5.743969702016596e-05 5.02140115039612e-22 6.218321861873704 5.481668046714612e-20 0.302339579672563</stand>
        <channel-parameters>0.2728557572186817 2.392751989781353 0.2896996285263148 0.2905230096415822 0.2943493513380652 4.068847188581211e-20 3.8571281938390274</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.038226462046681" sigma-channel="3.499074187576267" sigma-noise="0.15527535281058666" total="4.636642172955948">
        <stand>8.832221768434182e-08 2.3864427885971233e-05 3.023148254562667 5.7431845681431356e-05 2.6008303367866836e-20 0.0006387932378025514 7.613565661253349e-16 0.30231482545626676</stand>
        <channel-parameters>0.24148000893621455 2.2899475979919077 0.23638456096819707 0.2854289636056102 0.267420438328255 5.739287330773423e-16 2.594703553227805</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.9205719438928215" sigma-channel="2.6831727429021384" sigma-noise="0.15443319089880647" total="7.42412160523389">
        <stand>3.9227605744316864e-08 2.3861373654450047e-05 3.022595582007974 5.742449540451554e-05 2.3975321856996842e-20 6.218269142923266 1.0143516269809355e-19 0.3022595582007974</stand>
        <channel-parameters>0.27105390623473463 2.2583495521654484 0.2653068591778038 0.29770842955427523 0.29717804084724814 7.72140438585834e-20 1.3335929745937187</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.0375229297730213" sigma-channel="2.9564494133170562" sigma-noise="0.15308884479350324" total="4.241529780256158">
        <stand>9.73424881321264e-09 2.3858874082206443e-05 3.0224482372705066 5.741847996395894e-05 2.0324369519260175e-20 0.0005143747307785648 7.614671444747532e-16 0.30224482372705075</stand>
        <channel-parameters>0.24164899454120994 2.237760619129755 0.23439619547269022 0.2661523013216507 0.2855728971798909 5.895632650522158e-16 1.8620676155439153</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.920476377222286" sigma-channel="4.574646311471859" sigma-noise="0.14934059247053816" total="8.297149195676443">
        <stand>8.715890060533687e-08 2.386769032172996e-05 3.023730827251672 5.743969702016596e-05 1.0521246742864213e-20 6.21760530164097 6.684518857280327e-20 0.3023730827251671</stand>
        <channel-parameters>0.2728557572186817 2.3924795168629616 0.2896996285263148 0.2905230096415822 0.2943493513380652 4.961679775246276e-20 3.856683722795305</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.076452975210786" sigma-channel="6.9412461405239805" sigma-noise="0.15527535281058666" total="9.226499291631551">
        <stand>8.832221768434183e-08 2.3864427885971233e-05 6.046296560773114 5.743184568143136e-05 2.7213986305450064e-20 0.0012783798793875158 1.5228870950745208e-15 0.6046296560773115</stand>
        <channel-parameters>0.24148000893621455 4.580296726473962 0.23638456096819707 0.2854289636056102 0.2674204383282551 1.1480324954143545e-15 5.189856090616614</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325304381221" sigma-channel="5.276357490098559" sigma-noise="0.15443319089880647" total="14.81464706991304">
        <stand>3.9227605744316864e-08 2.3861373654450047e-05 6.04569374490299 5.742449540451554e-05 1.488048314028221e-20 12.437606395231963 1.7370034223520953e-19 0.6045693744902989</stand>
        <channel-parameters>0.27105390623473463 4.517083398466097 0.2653068591778038 0.2977084295542752 0.2971780408472481 1.3222346439741312e-19 2.6674150198309534</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.075045816875899" sigma-channel="5.845606161418678" sigma-noise="0.15308884479350324" total="8.432124836952877">
        <stand>9.734248813212642e-09 2.3858874082206437e-05 6.044896432958043 5.7418479963958956e-05 2.4113658751664618e-20 0.0010291911706382768 1.523107562811679e-15 0.6044896432958042</stand>
        <channel-parameters>0.24164899454121 4.4759134905059765 0.23439619547269022 0.2661523013216507 0.28557289717989087 1.1793116370637957e-15 3.7244576893562953</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.841696697689562" sigma-channel="9.095905047665552" sigma-noise="0.14934059247053816" total="16.56352494849865">
        <stand>8.715890060533687e-08 2.386769032172996e-05 6.04695912708573 5.743969702016596e-05 1.2027667087983048e-20 12.436285443631041 9.901454562851203e-20 0.6046959127085728</stand>
        <channel-parameters>0.2728557572186817 4.78536774310351 0.28969962852631476 0.29052300964158223 0.2943493513380652 7.349497491929975e-20 7.714034152156191</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.076452940498476" sigma-channel="6.9408457041362475" sigma-noise="0.15527535281058666" total="9.226198017705324">
        <stand>8.832221768434183e-08 2.3864427885971233e-05 6.046296526343778 5.7431845681431356e-05 2.6525024626831077e-20 0.0012778509435325742 1.5227499917004758e-15 0.6046296526343778</stand>
        <channel-parameters>0.24148000893621455 4.5800290394805305 0.23638456096819707 0.2854289636056102 0.2674204383282551 1.1479275817334841e-15 5.18955676784261</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537703842878" sigma-channel="5.276060957959005" sigma-noise="0.15443319089880647" total="14.813805549198168">
        <stand>3.9227605744316864e-08 2.3861373654450047e-05 6.045358715476166 5.742449540451554e-05 2.5903869998186035e-20 12.436894322308344 1.9243872062466051e-19 0.6045358715476165</stand>
        <channel-parameters>0.27105390623473463 4.516827202375963 0.2653068591778038 0.2977084295542752 0.2971780408472481 1.4648741618910163e-19 2.66726230606861</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.075045844684226" sigma-channel="5.845268965862898" sigma-noise="0.15308884479350324" total="8.431891098246894">
        <stand>9.734248813212642e-09 2.3858874082206437e-05 6.044896460677997 5.741847996395895e-05 2.7558467144759564e-20 0.001028896697917512 1.522964947744205e-15 0.6044896460677996</stand>
        <channel-parameters>0.24164899454121 4.475651989008332 0.23439619547269022 0.2661523013216507 0.28557289717989087 1.179208147870376e-15 3.724242717177319</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.841200717558845" sigma-channel="9.095384753384147" sigma-noise="0.14934059247053816" total="16.562824750881227">
        <stand>8.715890060533687e-08 2.386769032172996e-05 6.047294120868877 5.743969702016596e-05 1.004280230079224e-21 12.43556888339831 1.120482170328062e-19 0.6047294120868876</stand>
        <channel-parameters>0.2728557572186817 4.785095270185119 0.28969962852631476 0.29052300964158223 0.2943493513380652 8.316940554850174e-20 7.713589681112472</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421613436548" sigma-channel="11.548063215358393" sigma-noise="0.15527535281058666" total="15.360551519961964">
        <stand>8.832221768434182e-08 2.386442788597123e-05 10.077160923140939 5.743184568143136e-05 5.7413473218249085e-22 0.0021304568203608797 2.538076262289673e-15 1.0077160923140935</stand>
        <channel-parameters>0.24148000893621452 7.633738648458792 0.23638456096819707 0.28542896360561026 0.2674204383282551 1.9133329580181914e-15 8.64966037676969</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.070279621092904" sigma-channel="8.761343214658774" sigma-noise="0.15443319089880647" total="24.67838702855017">
        <stand>3.9227605744316864e-08 2.3861373654450053e-05 10.076044521474385 5.742449540451553e-05 1.1787913974540289e-21 20.729106634412066 2.9321990097089686e-19 1.0076044521474388</stand>
        <channel-parameters>0.27105390623473463 7.528386932080117 0.2653068591778038 0.2977084295542752 0.2971780408472481 2.23203654280305e-19 4.445640795130809</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125076370393483" sigma-channel="9.718290190291578" sigma-noise="0.15308884479350324" total="14.035161984224414">
        <stand>9.734248813212643e-09 2.3858874082206437e-05 10.074827397506994 5.741847996395894e-05 5.7413473218249085e-22 0.001715220460156873 2.5384454309224664e-15 1.0074827397506994</stand>
        <channel-parameters>0.24164899454120997 7.4597686503440785 0.23439619547269022 0.26615230132165074 0.2855728971798909 1.965467383784891e-15 6.207357824867501</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.069329184837986" sigma-channel="15.140340337858818" sigma-noise="0.14934059247053816" total="27.594313856248938">
        <stand>8.715890060533687e-08 2.3867690321729952e-05 10.078376919954287 5.743969702016598e-05 1.1714324928056938e-21 20.72690355264082 2.0116087988030132e-19 1.0078376919954284</stand>
        <channel-parameters>0.2728557572186817 7.975522080866386 0.2896996285263148 0.29052300964158223 0.2943493513380652 1.4931456512476036e-19 12.856575429912414</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.127421578733232" sigma-channel="11.547662066470117" sigma-noise="0.15527535281058666" total="15.360249915609279">
        <stand>8.832221768434182e-08 2.386442788597123e-05 10.077160888720552 5.743184568143136e-05 2.2965389287299634e-21 0.0021299278845059375 2.5379964575618996e-15 1.0077160888720553</stand>
        <channel-parameters>0.24148000893621452 7.6334709614653615 0.23638456096819707 0.28542896360561026 0.2674204383282551 1.9132641408760362e-15 8.649361053995687</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.06949205898069" sigma-channel="8.761045582939717" sigma-noise="0.15443319089880647" total="24.677545120537655">
        <stand>3.9227605744316864e-08 2.3861373654450053e-05 10.075709579157538 5.7424495404515524e-05 1.8477859147938686e-22 20.728394561488447 2.980404390667965e-19 1.0075709579157535</stand>
        <channel-parameters>0.27105390623473463 7.528130735989984 0.2653068591778038 0.2977084295542752 0.2971780408472481 2.2687312458242146e-19 4.445488081368464</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.12507639819457" sigma-channel="9.717952152459421" sigma-noise="0.15308884479350324" total="14.034927940718743">
        <stand>9.734248813212643e-09 2.3858874082206437e-05 10.074827425219743 5.741847996395896e-05 4.0189431252774365e-21 0.0017149259874361083 2.538358736577907e-15 1.007482742521974</stand>
        <channel-parameters>0.24164899454120997 7.459507148846436 0.23439619547269022 0.26615230132165074 0.2855728971798909 1.965397590815102e-15 6.207142852688524</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.06883316627363" sigma-channel="15.139819379353135" sigma-noise="0.14934059247053816" total="27.593613339056603">
        <stand>8.715890060533687e-08 2.386769032172996e-05 10.078711826636725 5.743969702016598e-05 3.852246413791101e-21 20.726186992408092 2.0433190197807511e-19 1.0078711826636724</stand>
        <channel-parameters>0.2728557572186817 7.975249607947995 0.2896996285263148 0.29052300964158223 0.2943493513380652 1.5166830202336528e-19 12.856130958868693</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.049381489444046" sigma-channel="1.3365499708854713" sigma-noise="0.15527535281058666" total="2.451620025440383">
        <stand>9.847113853227215e-08 3.374455638881657e-05 1.4250406229523986 8.120924433516956e-05 8.309699658582211e-21 1.4659182280117495 0.0002132837031707592 0.14250406229523985</stand>
        <channel-parameters>0.24148000893621452 1.0795883455908388 0.3342502986097603 0.20182177587178576 0.18915559806693708 0.0001607841971198515 0.6118064044730008</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.5390255669950226" sigma-channel="1.682110768726191" sigma-noise="0.15443319089880647" total="3.0495896574080588">
        <stand>7.76430111411786e-08 3.934365455262961e-09 0.0002839965959335515 9.468396676471165e-09 1.6248012920764493e-20 1.465729705609961 2.073231096256835 2.8399659593355155e-05</stand>
        <channel-parameters>0.2710539062347347 0.00012210259875059255 4.374493090420211e-05 0.364570187841709 0.36396966229506195 1.5781764993434684 3.664314815936915e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491145745829393" sigma-channel="1.2453674702431647" sigma-noise="0.15308884479350324" total="2.40275817969855">
        <stand>1.3723328335747796e-07 3.3749411274594166e-05 1.4250087340597275 8.122092804500381e-05 3.21167128535507e-22 1.4655763751845485 0.00017165455874033783 0.14250087340597276</stand>
        <channel-parameters>0.24164899454120997 1.0553788604405934 0.3315635756721515 0.18812725174857556 0.20191239243754536 0.00013290874209360805 0.4388923112389131</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.539071141542999" sigma-channel="1.6427784821583522" sigma-noise="0.14934059247053816" total="3.027855018956228">
        <stand>1.5223999853231477e-07 2.689694885195249e-09 5.485147566105524e-06 6.472987423561609e-09 2.1128158144315666e-20 1.4661173767031517 2.0730128073688125 5.485147566105517e-07</stand>
        <channel-parameters>0.27285575721868177 9.045203810195076e-05 3.2646795671765256e-05 0.3558225896069248 0.3605421446207039 1.538723662446277 7.24801779946983e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.0488521130698922" sigma-channel="1.3361485803033322" sigma-noise="0.15527535281058666" total="2.450958678776128">
        <stand>9.847113853227215e-08 3.374455638881657e-05 1.4248037005442413 8.12092443351696e-05 9.607750866463284e-22 1.4654107571931212 0.00021275476731581733 0.1424803700544241</stand>
        <channel-parameters>0.24148000893621452 1.079211429721692 0.3342502986097603 0.20182177587178576 0.18915559806693708 0.0001603854581374519 0.611594609646395</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.5381522467313036" sigma-channel="1.681602229894412" sigma-noise="0.15443319089880647" total="3.0485820470546976">
        <stand>7.76430111411786e-08 3.934365455262961e-09 4.710450972199505e-05 9.468396676466265e-09 2.3596937492700374e-20 1.46522412049081 2.072519023333216 4.710450972199509e-06</stand>
        <channel-parameters>0.2710539062347347 0.00012615571130169758 4.374493090420211e-05 0.364570187841709 0.36396966229506195 1.577634458103636 3.6630508563980364e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.048919142616047" sigma-channel="1.2450077241225177" sigma-noise="0.15308884479350324" total="2.402405061704503">
        <stand>1.3723328335747796e-07 3.3749411274594166e-05 1.4252456013305663 8.122092804500381e-05 3.21167128535507e-22 1.4650704220361108 0.00017136008601957307 0.14252456013305662</stand>
        <channel-parameters>0.24164899454120997 1.055017351598159 0.3315635756721515 0.18812725174857556 0.20191239243754536 0.00013268073766899542 0.4387407947772285</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.538194501341795" sigma-channel="1.6422803049877632" sigma-noise="0.14934059247053816" total="3.026849606331949">
        <stand>1.5223999853231477e-07 2.6896948851969048e-09 0.00023146964955688077 6.472987423566508e-09 1.3779233572379782e-20 1.465612341867195 2.072296247136079 2.3146964955688076e-05</stand>
        <channel-parameters>0.27285575721868177 8.930020624184888e-05 3.2646795671765256e-05 0.3558225896069248 0.3605421446207039 1.5381917852761235 7.245521067940327e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.1476150786951305" sigma-channel="3.755221944103542" sigma-noise="0.15527535281058666" total="7.205482179595407">
        <stand>9.847113853227215e-08 3.3744556388816565e-05 4.274884942599887 8.120924433516956e-05 2.882325259938985e-21 4.3972472132166205 0.0006393221736573357 0.42748849425998864</stand>
        <channel-parameters>0.24148000893621455 3.238388120903369 0.3342502986097603 0.20182177587178582 0.1891555980669371 0.0004819538523771549 1.8352074185923961</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203373282296" sigma-channel="4.769642853425425" sigma-noise="0.15443319089880647" total="8.987763703106577">
        <stand>7.764301114117862e-08 3.934365455261674e-09 0.0006150938529312131 9.468396676472771e-09 2.669726504648583e-20 4.396683531710733 6.2189812158468865 6.15093852931213e-05</stand>
        <channel-parameters>0.27105390623473463 0.00037036090880288264 4.3744930904202105e-05 0.3645701878417089 0.3639696622950621 4.733987456790572 0.00010991680488271866</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.1471482448026" sigma-channel="3.4640814454854607" sigma-noise="0.15308884479350324" total="7.057671570634081">
        <stand>1.37233283357478e-07 3.3749411274594166e-05 4.275263073298277 8.122092804500377e-05 9.635013856065212e-22 4.396223172405208 0.0005146692035002487 0.42752630732982755</stand>
        <channel-parameters>0.24164899454120994 3.165775072479345 0.3315635756721516 0.18812725174857559 0.20191239243754536 0.00039849822185621147 1.3165254172550545</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.6163367769794625" sigma-channel="4.651362717982124" sigma-noise="0.14934059247053816" total="8.925584779002628">
        <stand>1.5223999853231477e-07 2.689694885198386e-09 0.00022050320410138527 6.472987423564288e-09 3.031431385923552e-20 4.397847095273499 6.218321861873704 2.2050320410138516e-05</stand>
        <channel-parameters>0.2728557572186817 0.0002702042824457504 3.2646795671765256e-05 0.35582258960692476 0.3605421446207039 4.615639110168678 0.00021741556666879987</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.1470857077268715" sigma-channel="3.754793397964095" sigma-noise="0.15527535281058666" total="7.204807186505769">
        <stand>9.847113853227215e-08 3.3744556388816565e-05 4.274648027890031 8.120924433516956e-05 2.882325259938985e-21 4.396739742397992 0.0006387932378023938 0.42746480278900306</stand>
        <channel-parameters>0.24148000893621455 3.238011205034222 0.3342502986097603 0.20182177587178582 0.1891555980669371 0.00048155511339475517 1.8349956237657898</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.61533005301823" sigma-channel="4.7691048649821" sigma-noise="0.15443319089880647" total="8.986738153526549">
        <stand>7.764301114117862e-08 3.9343654552629165e-09 0.00037820946403542685 9.468396676465423e-09 2.669726504648583e-20 4.39617794659158 6.2182691429232655 3.782094640354268e-05</stand>
        <channel-parameters>0.27105390623473463 0.00037441402135398764 4.3744930904202105e-05 0.3645701878417089 0.3639696622950621 4.733445415550738 0.00010990416528732985</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.14695280742754" sigma-channel="3.463693484203135" sigma-noise="0.15308884479350324" total="7.057310930067683">
        <stand>1.37233283357478e-07 3.374941127459416e-05 4.275499932872606 8.122092804500381e-05 2.1083272330201126e-20 4.39571721925677 0.0005143747307794839 0.4275499932872604</stand>
        <channel-parameters>0.24164899454120994 3.165413563636911 0.3315635756721516 0.18812725174857559 0.20191239243754536 0.00039827021743159876 1.31637390079337</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.615460136777054" sigma-channel="4.650834926156663" sigma-noise="0.14934059247053816" total="8.924561682108456">
        <stand>1.5223999853231477e-07 2.689694885198386e-09 0.00045745030187094077 6.472987423571638e-09 3.031431385923552e-20 4.397342060437541 6.21760530164097 4.5745030187094066e-05</stand>
        <channel-parameters>0.2728557572186817 0.0002690524505856484 3.2646795671765256e-05 0.35582258960692476 0.3605421446207039 4.615107232998524 0.00021739059935350485</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.294965460801949" sigma-channel="7.460824732603969" sigma-noise="0.15527535281058666" total="14.382426492359988">
        <stand>9.847113853227215e-08 3.374455638881657e-05 8.549651414853594 8.120924433516956e-05 5.76465051987797e-21 8.794240691023925 0.0012783798793872003 0.8549651414853593</stand>
        <channel-parameters>0.24148000893621455 6.476587783872166 0.3342502986097603 0.2018217758717858 0.1891555980669371 0.0009637083352631097 3.6703089397714894</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.23197008503689" sigma-channel="9.485582384003907" sigma-noise="0.15443319089880647" total="17.944721659742598">
        <stand>7.764301114117864e-08 3.934365455262227e-09 0.0011117325218248583 9.468396676478858e-09 3.1347756377164e-20 8.793114270861887 12.437606395231963 0.00011117325218248578</stand>
        <channel-parameters>0.27105390623473463 0.0007427483738813178 4.374493090420212e-05 0.3645701878417089 0.36396966229506206 9.467703892961229 0.00021982728996774293</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.294198770725982" sigma-channel="6.874829878994091" sigma-noise="0.15308884479350324" total="14.086661970588716">
        <stand>1.37233283357478e-07 3.3749411274594166e-05 8.550644589371947 8.122092804500381e-05 1.9270027712130423e-21 8.792193368236198 0.0010291911706401151 0.8550644589371945</stand>
        <channel-parameters>0.24164899454121 6.331369390537474 0.3315635756721516 0.18812725174857553 0.20191239243754536 0.0007968824415001165 2.632975076279267</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235232461667" sigma-channel="9.248926361745099" sigma-noise="0.14934059247053816" total="17.820940817885834">
        <stand>1.522399985323148e-07 2.6896948851987452e-09 0.0005594929501158734 6.472987423571981e-09 5.511693428951913e-21 8.795441673129016 12.436285443631041 5.594929501158732e-05</stand>
        <channel-parameters>0.2728557572186817 0.0005398326489614495 3.264679567176526e-05 0.3558225896069248 0.36054214462070394 9.231012281752278 0.0004348186496799522</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.294436108082092" sigma-channel="7.460393348508577" sigma-noise="0.15527535281058666" total="14.381750191314486">
        <stand>9.847113853227215e-08 3.374455638881658e-05 8.549414526126244 8.120924433516957e-05 1.6788037377781797e-20 8.793733220205299 0.0012778509435322587 0.8549414526126239</stand>
        <channel-parameters>0.24148000893621455 6.476210868003018 0.3342502986097603 0.2018217758717858 0.1891555980669371 0.0009633095962807103 3.6700971449448843</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231096764774458" sigma-channel="9.485041364783427" sigma-noise="0.15443319089880647" total="17.943694378806914">
        <stand>7.764301114117864e-08 3.934365455262227e-09 0.0008748741121084216 9.46839667646416e-09 3.1347756377164e-20 8.792608685742737 12.436894322308344 8.748741121084214e-05</stand>
        <channel-parameters>0.27105390623473463 0.0007468014864324228 4.374493090420212e-05 0.3645701878417089 0.36396966229506206 9.467161851721395 0.0002198146503723541</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.294003315103016" sigma-channel="6.874438918793237" sigma-noise="0.15308884479350324" total="14.086300584411198">
        <stand>1.37233283357478e-07 3.3749411274594166e-05 8.550881422969816 8.122092804500381e-05 1.9270027712130423e-21 8.791687415087758 0.0010288966979193502 0.8550881422969817</stand>
        <channel-parameters>0.24164899454121 6.331007881695038 0.3315635756721516 0.18812725174857553 0.20191239243754536 0.0007966544370755039 2.632823559817582</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231358592258015" sigma-channel="9.248395514749175" sigma-noise="0.14934059247053816" total="17.81991601483419">
        <stand>1.522399985323148e-07 2.6896948851975032e-09 0.0007964140618287789 6.472987423564633e-09 1.6535080286855738e-20 8.794936638293061 12.43556888339831 7.964140618287787e-05</stand>
        <channel-parameters>0.2728557572186817 0.0005386808171013477 3.264679567176526e-05 0.3558225896069248 0.36054214462070394 9.230480404582126 0.0004347936823646572</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.491432628096547" sigma-channel="12.41692703984741" sigma-noise="0.15527535281058666" total="23.960446546337653">
        <stand>9.847113853227215e-08 3.374455638881658e-05 14.24934003105052 8.120924433516956e-05 3.3195668444608984e-22 14.656898661433669 0.0021304568203603536 1.4249340031050515</stand>
        <channel-parameters>0.24148000893621452 10.794187334497229 0.3342502986097603 0.2018217758717858 0.1891555980669371 0.0016060476457777167 6.117110968010282</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325701142706" sigma-channel="15.790059536917319" sigma-noise="0.15443319089880647" total="29.896745013367983">
        <stand>7.764301114117861e-08 3.934365455263501e-09 0.0017739039407211412 9.468396676460026e-09 6.889616786189891e-21 14.655021923063433 20.729106634412066 0.0001773903940721141</stand>
        <channel-parameters>0.27105390623473463 0.0012392649939858983 4.374493090420211e-05 0.364570187841709 0.3639696622950621 15.779325807855438 0.00036637460341444193</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490266150985335" sigma-channel="11.438936639756047" sigma-noise="0.15308884479350324" total="23.46750337340913">
        <stand>1.3723328335747796e-07 3.3749411274594166e-05 14.251153290941723 8.122092804500381e-05 4.036779708448877e-21 14.653486962677517 0.0017152204601599372 1.4251153290941725</stand>
        <channel-parameters>0.24164899454120997 10.552161814614978 0.33156357567215156 0.18812725174857556 0.20191239243754538 0.0013280614010253238 4.3882412883115505</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.38676650687303" sigma-channel="15.39559844694467" sigma-noise="0.14934059247053816" total="29.690649501595868">
        <stand>1.5223999853231477e-07 2.689694885196255e-09 0.0010114927546637116 6.472987423572364e-09 5.741347321824908e-21 14.658901110269712 20.726903552640827 0.00010114927546637117</stand>
        <channel-parameters>0.2728557572186817 0.000899337137649049 3.2646795671765256e-05 0.35582258960692487 0.360542144620704 15.384843177197082 0.0007246894270281553</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.49090331863554" sigma-channel="12.416495042991007" sigma-noise="0.15527535281058666" total="23.95976999892694">
        <stand>9.847113853227215e-08 3.374455638881657e-05 14.249103203915881 8.120924433516956e-05 7.62557733582958e-22 14.65639119061504 0.002129927884505412 1.4249103203915876</stand>
        <channel-parameters>0.24148000893621452 10.793810418628079 0.3342502986097603 0.2018217758717858 0.1891555980669371 0.0016056489067953169 6.1168991731836755</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.38545238088431" sigma-channel="15.789517864475977" sigma-noise="0.15443319089880647" total="29.895717361943365">
        <stand>7.764301114117861e-08 3.934365455263534e-09 0.0015371071158343259 9.468396676460218e-09 0.0 14.654516337944278 20.728394561488447 0.00015371071158343255</stand>
        <channel-parameters>0.27105390623473463 0.001243318106537003 4.374493090420211e-05 0.364570187841709 0.3639696622950621 15.778783766615605 0.00036636196381905316</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.49007065210521" sigma-channel="11.438545030737174" sigma-noise="0.15308884479350324" total="23.467141793215156">
        <stand>1.3723328335747796e-07 3.3749411274594166e-05 14.251390062961216 8.122092804500381e-05 1.7222990693382106e-21 14.652981009529078 0.0017149259874391723 1.4251390062961218</stand>
        <channel-parameters>0.24164899454120997 10.551800305772545 0.33156357567215156 0.18812725174857556 0.20191239243754538 0.0013278333966007109 4.388089771849866</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.385889866666584" sigma-channel="15.395066941285025" sigma-noise="0.14934059247053816" total="29.689624333455818">
        <stand>1.5223999853231477e-07 2.6896948851961905e-09 0.001248352265244042 6.472987423570259e-09 5.7413473218249085e-22 14.658396075433751 20.726186992408092 0.0001248352265244042</stand>
        <channel-parameters>0.2728557572186817 0.000898185305788947 3.2646795671765256e-05 0.35582258960692487 0.360542144620704 15.384311300026926 0.0007246644597128602</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.049215104711094" sigma-channel="1.336547239500417" sigma-noise="0.15527535281058666" total="2.4514794520825043">
        <stand>9.847113853227215e-08 3.374455638881658e-05 1.4248037005442413 8.120924433516956e-05 6.4212995986101504e-21 1.4659182280117493 0.00021328370317050537 0.1424803700544241</stand>
        <channel-parameters>0.24148000893621452 1.0795849640847153 0.3342502986097603 0.20182177587178576 0.18915559806693708 0.00016078419711966014 0.6118064044730006</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.539025551394631" sigma-channel="1.6821107689858776" sigma-noise="0.15443319089880647" total="3.049589644562733">
        <stand>7.764301114117868e-08 3.934365455270499e-09 4.710450972229299e-05 9.468396676462648e-09 2.3596937492700374e-20 1.4657297056099607 2.073231096256835 4.710450972229297e-06</stand>
        <channel-parameters>0.2710539062347347 0.0001256291699381263 4.374493090428056e-05 0.364570187841709 0.36396966229506195 1.5781764993434684 3.664314815935318e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.049280952688893" sigma-channel="1.2453708023263133" sigma-noise="0.15308884479350324" total="2.4029017983972194">
        <stand>1.3723328335747796e-07 3.374941127459416e-05 1.4252456013305663 8.122092804500381e-05 7.636934578670177e-21 1.4655763751845488 0.00017165455874008394 0.14252456013305662</stand>
        <channel-parameters>0.24164899454120997 1.0553827923610992 0.3315635756721515 0.18812725174857556 0.20191239243754536 0.00013290874209341143 0.43889231123891315</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.5390711521932703" sigma-channel="1.6427784820331475" sigma-noise="0.14934059247053816" total="3.0278550278193053">
        <stand>1.5223999853231477e-07 2.689694885195909e-09 0.0002314696495569319 6.4729874235810726e-09 1.3779233572379782e-20 1.4661173767031517 2.0730128073688125 2.3146964955693182e-05</stand>
        <channel-parameters>0.27285575721868177 8.814876166913587e-05 3.264679567177995e-05 0.3558225896069248 0.3605421446207039 1.538723662446277 7.248017799496714e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.049018527278551" sigma-channel="1.3361513115579988" sigma-noise="0.15527535281058666" total="2.4510992814856305">
        <stand>9.847113853227215e-08 3.374455638881658e-05 1.4250406229523986 8.120924433516956e-05 8.276549545261615e-21 1.4654107571931212 0.00021275476731556352 0.14250406229523985</stand>
        <channel-parameters>0.24148000893621452 1.0792148112278155 0.3342502986097603 0.20182177587178576 0.18915559806693708 0.00016038545813726055 0.6115946096463947</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.5381522623370625" sigma-channel="1.6816022296335424" sigma-noise="0.15443319089880647" total="3.048582059903659">
        <stand>7.764301114117868e-08 3.934365455270499e-09 0.0002839965959338495 9.468396676462648e-09 1.6248012920764493e-20 1.46522412049081 2.072519023333216 2.8399659593384936e-05</stand>
        <channel-parameters>0.2710539062347347 0.000122629140114609 4.374493090428056e-05 0.364570187841709 0.36396966229506195 1.577634458103636 3.663050856396442e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527351276924" sigma-channel="1.2450043922217597" sigma-noise="0.15308884479350324" total="2.402261413906672">
        <stand>1.3723328335747796e-07 3.3749411274594166e-05 1.4250087340597275 8.122092804500381e-05 7.636934578670177e-21 1.4650704220361113 0.00017136008601931926 0.14250087340597276</stand>
        <channel-parameters>0.24164899454120997 1.055013419677653 0.3315635756721515 0.18812725174857556 0.20191239243754536 0.00013268073766879886 0.4387407947772286</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.5381944906878453" sigma-channel="1.6422803051146206" sigma-noise="0.14934059247053816" total="3.026849597466804">
        <stand>1.5223999853231477e-07 2.689694885196737e-09 5.4851475660543755e-06 6.472987423571274e-09 2.1128158144315666e-20 1.465612341867195 2.072296247136079 5.485147566054438e-07</stand>
        <channel-parameters>0.27285575721868177 9.160348267474457e-05 3.264679567177995e-05 0.3558225896069248 0.3605421446207039 1.5381917852761235 7.245521067967201e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.14744868954393" sigma-channel="3.755219027996862" sigma-noise="0.15527535281058666" total="7.205338699464137">
        <stand>9.847113853227215e-08 3.374455638881658e-05 4.274648027890031 8.120924433516956e-05 2.7828749199771987e-21 4.39724721321662 0.0006393221736565743 0.42746480278900306</stand>
        <channel-parameters>0.24148000893621455 3.2383847393972456 0.3342502986097603 0.20182177587178582 0.1891555980669371 0.00048195385237658086 1.8352074185923957</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203357680623" sigma-channel="4.7696428537005655" sigma-noise="0.15443319089880647" total="8.98776369003178">
        <stand>7.764301114117865e-08 3.934365455270628e-09 0.00037820946403632066 9.468396676454572e-09 2.669726504648583e-20 4.396683531710733 6.2189812158468865 3.7820946403632065e-05</stand>
        <channel-parameters>0.27105390623473463 0.00037388747999086156 4.374493090428057e-05 0.3645701878417089 0.3639696622950621 4.733987456790572 0.00010991680488267078</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147314627295922" sigma-channel="3.4640850388124056" sigma-noise="0.15308884479350324" total="7.057818251945182">
        <stand>1.37233283357478e-07 3.374941127459416e-05 4.275499932872606 8.122092804500383e-05 1.0159356837700942e-20 4.39622317240521 0.000514669203499487 0.4275499932872604</stand>
        <channel-parameters>0.24164899454120994 3.165779004399851 0.3315635756721516 0.18812725174857559 0.20191239243754536 0.0003984982218556218 1.3165254172550547</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.616336787630613" sigma-channel="4.651362717848894" sigma-noise="0.14934059247053816" total="8.925584788021988">
        <stand>1.5223999853231477e-07 2.689694885195398e-09 0.000457450301871094 6.472987423571235e-09 3.031431385923552e-20 4.397847095273498 6.218321861873704 4.5745030187109394e-05</stand>
        <channel-parameters>0.2728557572186817 0.00026790100601301633 3.264679567177995e-05 0.35582258960692476 0.3605421446207039 4.615639110168678 0.00021741556666960628</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252106702988" sigma-channel="3.754796314064935" sigma-noise="0.15527535281058666" total="7.204950677046332">
        <stand>9.847113853227215e-08 3.374455638881657e-05 4.274884942599887 8.120924433516956e-05 2.7828749199771987e-21 4.396739742397991 0.0006387932378016324 0.42748849425998864</stand>
        <channel-parameters>0.24148000893621455 3.238014586540346 0.3342502986097603 0.20182177587178582 0.1891555980669371 0.0004815551133941813 1.8349956237657892</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615330068621692" sigma-channel="4.769104864706539" sigma-noise="0.15443319089880647" total="8.986738166602631">
        <stand>7.764301114117865e-08 3.9343654552693875e-09 0.0006150938529321068 9.46839667646192e-09 2.669726504648583e-20 4.39617794659158 6.2182691429232655 6.150938529321069e-05</stand>
        <channel-parameters>0.27105390623473463 0.00037088745016734424 4.374493090428057e-05 0.3645701878417089 0.3639696622950621 4.733445415550738 0.000109904165287282</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786415140404" sigma-channel="3.4636898908848224" sigma-noise="0.15308884479350324" total="7.057164238415636">
        <stand>1.37233283357478e-07 3.374941127459416e-05 4.275263073298277 8.122092804500383e-05 8.640300202028822e-22 4.395717219256771 0.0005143747307787224 0.42752630732982755</stand>
        <channel-parameters>0.24164899454120994 3.165409631716405 0.3315635756721516 0.18812725174857559 0.20191239243754536 0.00039827021743100917 1.3163739007933701</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.615460126124677" sigma-channel="4.650834926290479" sigma-noise="0.14934059247053816" total="8.924561673088359">
        <stand>1.5223999853231477e-07 2.6896948851966396e-09 0.00022050320410153855 6.4729874235785844e-09 3.031431385923552e-20 4.39734206043754 6.21760530164097 2.2050320410153854e-05</stand>
        <channel-parameters>0.2728557572186817 0.000271355727018625 3.264679567177995e-05 0.35582258960692476 0.3605421446207039 4.615107232998524 0.00021739059935431106</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.294799087442769" sigma-channel="7.460821797188567" sigma-noise="0.15527535281058666" total="14.382282743889373">
        <stand>9.847113853227215e-08 3.374455638881657e-05 8.549414526126244 8.120924433516957e-05 5.5657498399543974e-21 8.794240691023925 0.0012783798793856776 0.8549414526126239</stand>
        <channel-parameters>0.24148000893621455 6.4765844023660435 0.3342502986097603 0.2018217758717858 0.1891555980669371 0.0009637083352619618 3.6703089397714885</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.23197006943648" sigma-channel="9.485582384280704" sigma-noise="0.15443319089880647" total="17.944721646646858">
        <stand>7.764301114117866e-08 3.93436545526896e-09 0.0008748741121102094 9.468396676457156e-09 3.1347756377164e-20 8.793114270861887 12.437606395231963 8.748741121102091e-05</stand>
        <channel-parameters>0.27105390623473463 0.0007462749450699646 4.374493090428056e-05 0.3645701878417089 0.36396966229506206 9.467703892961229 0.00021982728996764722</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294365137420241" sigma-channel="6.8748335000934855" sigma-noise="0.15308884479350324" total="14.086808935334577">
        <stand>1.37233283357478e-07 3.3749411274594166e-05 8.550881422969816 8.122092804500383e-05 2.0318713675401884e-20 8.792193368236202 0.0010291911706385918 0.8550881422969817</stand>
        <channel-parameters>0.24164899454121 6.33137332245798 0.3315635756721516 0.18812725174857553 0.20191239243754536 0.0007968824414989372 2.6329750762792674</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235243111958" sigma-channel="9.24892636161095" sigma-noise="0.14934059247053816" total="17.82094082691942">
        <stand>1.522399985323148e-07 2.689694885196494e-09 0.0007964140618290853 6.472987423585876e-09 1.6535080286855738e-20 8.795441673129016 12.436285443631041 7.964140618290851e-05</stand>
        <channel-parameters>0.2728557572186817 0.0005375293725288371 3.264679567177994e-05 0.3558225896069248 0.36054214462070394 9.231012281752278 0.000434818649681565</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.294602486353192" sigma-channel="7.460396283923251" sigma-noise="0.15527535281058666" total="14.38189394502019">
        <stand>9.847113853227215e-08 3.374455638881658e-05 8.549651414853594 8.120924433516956e-05 5.5657498399543974e-21 8.793733220205299 0.0012778509435307358 0.8549651414853593</stand>
        <channel-parameters>0.24148000893621455 6.476214249509141 0.3342502986097603 0.2018217758717858 0.1891555980669371 0.0009633095962795623 3.6700971449448825</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.23109678037576" sigma-channel="9.485041364506419" sigma-noise="0.15443319089880647" total="17.943694391903296">
        <stand>7.764301114117866e-08 3.934365455271443e-09 0.001111732521826646 9.468396676464503e-09 3.1347756377164e-20 8.792608685742737 12.436894322308344 0.00011117325218266455</stand>
        <channel-parameters>0.27105390623473463 0.0007432749152464472 4.374493090428056e-05 0.3645701878417089 0.36396966229506206 9.467161851721395 0.00021981465037225844</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.29383694351239" sigma-channel="6.874435297695015" sigma-noise="0.15308884479350324" total="14.086153614463582">
        <stand>1.37233283357478e-07 3.3749411274594166e-05 8.550644589371947 8.122092804500383e-05 9.295326817498061e-21 8.79168741508776 0.0010288966979178273 0.8550644589371945</stand>
        <channel-parameters>0.24164899454121 6.331003949774532 0.3315635756721516 0.18812725174857553 0.20191239243754536 0.0007966544370743247 2.632823559817582</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.231358581607111" sigma-channel="9.248395514883617" sigma-noise="0.14934059247053816" total="17.819916005800234">
        <stand>1.522399985323148e-07 2.689694885192769e-09 0.0005594929501161799 6.472987423571178e-09 5.511693428951913e-21 8.794936638293061 12.43556888339831 5.594929501161799e-05</stand>
        <channel-parameters>0.2728557572186817 0.0005409840935344456 3.264679567177994e-05 0.3558225896069248 0.36054214462070394 9.230480404582126 0.00043479368236626993</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.491266297013475" sigma-channel="12.416924100262674" sigma-noise="0.15527535281058666" total="23.960302773587706">
        <stand>9.847113853227215e-08 3.374455638881657e-05 14.249103203915881 8.120924433516956e-05 1.0803572871817744e-22 14.656898661433669 0.0021304568203578157 1.4249103203915876</stand>
        <channel-parameters>0.24148000893621452 10.794183952991103 0.3342502986097603 0.2018217758717858 0.1891555980669371 0.0016060476457758037 6.11711096801028</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.386325685546172" sigma-channel="15.790059537194491" sigma-noise="0.15443319089880647" total="29.896745000270833">
        <stand>7.764301114117865e-08 3.934365455268902e-09 0.0015371071158373053 9.46839667646366e-09 0.0 14.655021923063433 20.729106634412066 0.00015371071158373051</stand>
        <channel-parameters>0.27105390623473463 0.0012427915651754351 4.3744930904280554e-05 0.364570187841709 0.3639696622950621 15.779325807855438 0.0003663746034142824</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.49043247540211" sigma-channel="11.438940266864394" sigma-noise="0.15308884479350324" total="23.467650364966353">
        <stand>1.3723328335747796e-07 3.3749411274594166e-05 14.251390062961216 8.122092804500381e-05 1.7677140237393647e-21 14.653486962677517 0.0017152204601573987 1.4251390062961218</stand>
        <channel-parameters>0.24164899454120997 10.552165746535485 0.33156357567215156 0.18812725174857556 0.20191239243754538 0.0013280614010233581 4.3882412883115505</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.386766517520677" sigma-channel="15.395598446810295" sigma-noise="0.14934059247053816" total="29.69064951063038">
        <stand>1.5223999853231477e-07 2.6896948851962873e-09 0.0012483522652445534 6.472987423575617e-09 5.7413473218249085e-22 14.658901110269714 20.726903552640827 0.0001248352265244553</stand>
        <channel-parameters>0.2728557572186817 0.0008970338612165979 3.264679567177994e-05 0.35582258960692487 0.360542144620704 15.384843177197082 0.0007246894270308435</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.491069652664997" sigma-channel="12.416497982575592" sigma-noise="0.15527535281058666" total="23.959913774821114">
        <stand>9.847113853227215e-08 3.374455638881658e-05 14.24934003105052 8.120924433516957e-05 2.727525444300792e-21 14.65639119061504 0.002129927884502873 1.4249340031050515</stand>
        <channel-parameters>0.24148000893621452 10.793813800134204 0.3342502986097603 0.2018217758717858 0.1891555980669371 0.0016056489067934033 6.116899173183675</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.385452396481377" sigma-channel="15.789517864198677" sigma-noise="0.15443319089880647" total="29.8957173750409">
        <stand>7.764301114117865e-08 3.934365455268869e-09 0.0017739039407241206 9.468396676464619e-09 6.889616786189891e-21 14.654516337944278 20.728394561488447 0.00017739039407241205</stand>
        <channel-parameters>0.27105390623473463 0.0012397915353519176 4.3744930904280554e-05 0.364570187841709 0.3639696622950621 15.778783766615605 0.0003663619638188936</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.48990432475138" sigma-channel="11.438541403629117" sigma-noise="0.15308884479350324" total="23.4669947985336">
        <stand>1.3723328335747796e-07 3.374941127459416e-05 14.251153290941723 8.122092804500383e-05 1.4268215265060108e-21 14.652981009529084 0.0017149259874366342 1.4251153290941725</stand>
        <channel-parameters>0.24164899454120997 10.551796373852037 0.33156357567215156 0.18812725174857556 0.20191239243754538 0.0013278333965987452 4.388089771849867</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.385889856018576" sigma-channel="15.395066941419577" sigma-noise="0.14934059247053816" total="29.689624324421086">
        <stand>1.5223999853231477e-07 2.689694885196449e-09 0.001011492754664223 6.472987423576766e-09 5.741347321824908e-21 14.658396075433757 20.726186992408092 0.00010114927546642227</stand>
        <channel-parameters>0.2728557572186817 0.0009004885822222065 3.264679567177994e-05 0.35582258960692487 0.360542144620704 15.384311300026926 0.0007246644597155484</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.538801893634523" sigma-channel="1.6521299001225789" sigma-noise="0.15527535281058666" total="3.033011489788942">
        <stand>3.189691948440592e-08 3.46844875034287e-09 2.8584740095086408e-05 8.347127127246323e-09 4.191183544932183e-21 1.4659182280117495 2.072823871697707 2.858474009508643e-06</stand>
        <channel-parameters>0.24148000893621452 0.00010939357145868521 3.435606078669994e-05 0.3496151231568934 0.3275180325239117 1.562600972447245 6.288478457361177e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.049278140554955" sigma-channel="1.2392944923849676" sigma-noise="0.15443319089880647" total="2.3998419420168644">
        <stand>2.700215922505961e-07 3.375122862754989e-05 1.4250854626352643 8.122530166481151e-05 6.428493803963975e-22 1.4657297056099607 0.00024112161632988658 0.14250854626352638</stand>
        <channel-parameters>0.2710539062347347 1.065035280797928 0.37526894261166216 0.21051578620837116 0.21005588753887602 0.00018354561103322284 0.31434580371900156</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.5388482673683077" sigma-channel="1.6921986688875335" sigma-noise="0.15308884479350324" total="3.05495058128671">
        <stand>1.6477732118060042e-08 2.7925382292496927e-09 0.00023693817483667198 6.720488980845371e-09 4.937558696769422e-21 1.4655763751845488 2.0731223689205804 2.369381748366719e-05</stand>
        <channel-parameters>0.24164899454120997 8.935150621703505e-05 2.7434669984553654e-05 0.3259589041279126 0.3497100579833892 1.6051777959253566 3.6315405554446187e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.049615331303879" sigma-channel="1.55785482099945" sigma-noise="0.14934059247053816" total="2.5787860055046425">
        <stand>4.963699805501183e-08 3.3747637844676e-05 1.425170759048143 8.121666012985103e-05 7.181544533589347e-21 1.466117376703152 0.0001641328967226433 0.14251707590481424</stand>
        <channel-parameters>0.27285575721868177 1.1278706910107958 0.4096197837099561 0.20549794659941295 0.20814699529807001 0.0001218300104443348 0.9094097666428187</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.537923334228147" sigma-channel="1.6516185516755912" sigma-noise="0.15527535281058666" total="3.031997547137719">
        <stand>3.189691948440592e-08 3.46844875034287e-09 0.00026550714825236574 8.347127127251221e-09 1.7855590170875467e-20 1.4654107571931212 2.0721066796676784 2.6550714825236572e-05</stand>
        <channel-parameters>0.24148000893621452 0.00011249959248293638 3.435606078669994e-05 0.3496151231568934 0.3275180325239117 1.5620603163023328 6.286301515121357e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.04908297603032" sigma-channel="1.2389496089070886" sigma-noise="0.15443319089880647" total="2.3994971945221124">
        <stand>2.700215922505961e-07 3.375122862754989e-05 1.4253223547214762 8.122530166481151e-05 7.991773952332281e-21 1.4652241204908099 0.00024214659996742765 0.14253223547214755</stand>
        <channel-parameters>0.2710539062347347 1.064665957315853 0.37526894261166216 0.21051578620837116 0.21005588753887602 0.00018432584488747066 0.31423737406787294</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.5379700231223703" sigma-channel="1.6916714446540844" sigma-noise="0.15308884479350324" total="3.0539286680153506">
        <stand>1.6477732118060042e-08 2.7925382292505207e-09 7.090399794368242e-08 6.7204889808502695e-09 1.9635407840641187e-20 1.4650704220361108 2.07240452053712 7.090399794358407e-09</stand>
        <channel-parameters>0.24164899454120997 8.526967615067038e-05 2.7434669984553654e-05 0.3259589041279126 0.3497100579833892 1.6046219800684418 3.6302868579855046e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.049087670640171" sigma-channel="1.5573913726884865" sigma-noise="0.14934059247053816" total="2.578086651424568">
        <stand>4.963699805501183e-08 3.3747637844676e-05 1.42493380425102 8.121666012985103e-05 1.6738003834653734e-22 1.4656123418671954 0.00016624923588107722 0.14249338042510198</stand>
        <channel-parameters>0.27285575721868177 1.1274831326775034 0.4096197837099561 0.20549794659941295 0.20814699529807001 0.0001234008937159038 0.9090965014025238</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.615527114049683" sigma-channel="4.717863821947134" sigma-noise="0.15527535281058666" total="8.959832738531114">
        <stand>3.189691948440592e-08 3.4684487503435037e-09 0.0003226804775930478 8.347127127244103e-09 9.473223081011098e-21 4.3972472132166205 6.2177544230630915 3.226804775930477e-05</stand>
        <channel-parameters>0.24148000893621455 0.0003312867354003067 3.4356060786699954e-05 0.34961512315689347 0.3275180325239117 4.687262261196822 0.00018863258429843707</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147639210205982" sigma-channel="3.3761211715516453" sigma-noise="0.15443319089880647" total="7.015376799168557">
        <stand>2.7002159225059616e-07 3.3751228627549885e-05 4.275493283840662 8.12253016648115e-05 1.9285481411891926e-21 4.396683531710733 0.0007243898326272008 0.42754932838406623</stand>
        <channel-parameters>0.27105390623473463 3.1947365189117094 0.37526894261166194 0.21051578620837122 0.21005588753887597 0.0005514170669539163 0.9429289815058762</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615666550420249" sigma-channel="4.844682617961992" sigma-noise="0.15308884479350324" total="9.027334206196928">
        <stand>1.6477732118060035e-08 2.792538229246517e-09 0.0004739434054165644 6.720488980855245e-09 2.583606294821209e-20 4.396223172405209 6.218649258378282 4.7394340541656445e-05</stand>
        <channel-parameters>0.24164899454120994 0.0002639726885847405 2.7434669984553654e-05 0.3259589041279127 0.3497100579833892 4.8149775719191545 0.00010893367968874742</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318320088045" sigma-channel="4.383551910616045" sigma-noise="0.14934059247053816" total="7.5524597404259834">
        <stand>4.963699805501182e-08 3.3747637844676e-05 4.27527531849763 8.121666012985104e-05 5.02140115039612e-22 4.397847095273499 0.0004945150293263639 0.42752753184976294</stand>
        <channel-parameters>0.2728557572186817 3.3832245146990942 0.40961978370995616 0.20549794659941292 0.20814699529807001 0.0003670609146045734 2.7279160346881617</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.614648554641997" sigma-channel="4.7173266732883175" sigma-noise="0.15527535281058666" total="8.958803156025883">
        <stand>3.189691948440592e-08 3.4684487503435037e-09 0.0005595951874493083 8.347127127251451e-09 2.0496609938914924e-20 4.396739742397992 6.217037231033063 5.595951874493084e-05</stand>
        <channel-parameters>0.24148000893621455 0.00033439275642455795 3.4356060786699954e-05 0.34961512315689347 0.3275180325239117 4.68672160505191 0.00018861081487603893</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.147444040272756" sigma-channel="3.3757414072563647" sigma-noise="0.15443319089880647" total="7.015023014032199">
        <stand>2.7002159225059616e-07 3.3751228627549885e-05 4.275730168229558 8.122530166481151e-05 1.9285481411891926e-21 4.396177946591579 0.0007254148162647417 0.42757301682295573</stand>
        <channel-parameters>0.27105390623473463 3.1943671954296327 0.37526894261166194 0.21051578620837122 0.21005588753887597 0.0005521973008081641 0.9428205518547474</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614788306173815" sigma-channel="4.844130210244451" sigma-noise="0.15308884479350324" total="9.026296839570735">
        <stand>1.6477732118060035e-08 2.7925382292490008e-09 0.00023708383108728224 6.720488980855245e-09 2.583606294821209e-20 4.3957172192567695 6.217931409994821 2.370838310872823e-05</stand>
        <channel-parameters>0.24164899454120994 0.00025989085851837573 2.7434669984553654e-05 0.3259589041279127 0.3497100579833892 4.81442175606224 0.00010892114271415626</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147790664830856" sigma-channel="4.38305784656163" sigma-noise="0.14934059247053816" total="7.551743425027517">
        <stand>4.963699805501182e-08 3.3747637844676e-05 4.27503837139986 8.121666012985103e-05 1.1525526972943436e-20 4.397342060437541 0.0004966313684847977 0.4275038371399859</stand>
        <channel-parameters>0.2728557572186817 3.382836956365802 0.40961978370995616 0.20549794659941292 0.20814699529807001 0.00036863179787614234 2.727602769447866</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.230614946999792" sigma-channel="9.38959283861647" sigma-noise="0.15527535281058666" total="17.893020867756277">
        <stand>3.189691948440592e-08 3.4684487503450753e-09 0.0007638313013665548 8.347127127248121e-09 2.996983301992602e-20 8.794240691023925 12.43515025011117 7.638313013665546e-05</stand>
        <channel-parameters>0.24148000893621455 0.000664126481312739 3.4356060786699954e-05 0.3496151231568935 0.3275180325239117 9.374254194321189 0.0003772542838856751</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.295180835262789" sigma-channel="6.684459613014719" sigma-noise="0.15443319089880647" total="13.995617946353402">
        <stand>2.700215922505961e-07 3.3751228627549885e-05 8.551105022865361 8.122530166481151e-05 3.857096282378385e-21 8.793114270861885 0.0014492921570731722 0.8551105022865361</stand>
        <channel-parameters>0.27105390623473463 6.38928837608238 0.37526894261166194 0.21051578620837116 0.21005588753887594 0.0011032242508349566 1.8858037481861871</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.230893977321898" sigma-channel="9.64456450862297" sigma-noise="0.15308884479350324" total="18.02834413094587">
        <stand>1.647773211806004e-08 2.7925382292485835e-09 0.0008294440354395233 6.720488980851686e-09 2.962535218061653e-20 8.7921933682362 12.436939592564832 8.294440354395231e-05</stand>
        <channel-parameters>0.24164899454121 0.0005259044621362984 2.7434669984553654e-05 0.32595890412791273 0.3497100579833893 9.629677235909853 0.00021786109089019925</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296372801461642" sigma-channel="8.710591158570207" sigma-noise="0.14934059247053816" total="15.069753979970827">
        <stand>4.9636998055011814e-08 3.3747637844675997e-05 8.550432150453348 8.121666012985103e-05 1.004280230079224e-21 8.795441673129016 0.0009900882282319445 0.8550432150453345</stand>
        <channel-parameters>0.2728557572186817 6.766255250231543 0.4096197837099561 0.20549794659941292 0.20814699529807007 0.0007349072708449311 5.455675436756175</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.229736387590506" sigma-channel="9.389053065946387" sigma-noise="0.15527535281058666" total="17.89198978162703">
        <stand>3.189691948440592e-08 3.4684487503438333e-09 0.0010007200287181573 8.347127127255472e-09 1.8946446162022197e-20 8.793733220205299 12.434433058081138 0.00010007200287181573</stand>
        <channel-parameters>0.24148000893621455 0.0006672325023369904 3.4356060786699954e-05 0.3496151231568935 0.3275180325239117 9.373713538176274 0.00037723251446327696</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294985647080228" sigma-channel="6.684076008346761" sigma-noise="0.15443319089880647" total="13.995263261465173">
        <stand>2.700215922505961e-07 3.375122862754989e-05 8.551341881275079 8.122530166481151e-05 7.16629057552544e-21 8.792608685742735 0.0014503171407107133 0.8551341881275077</stand>
        <channel-parameters>0.27105390623473463 6.388919052600304 0.37526894261166194 0.21051578620837116 0.21005588753887594 0.0011040044846892046 1.8856953185350596</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230015733076609" sigma-channel="9.64400955054637" sigma-noise="0.15308884479350324" total="18.02730527935861">
        <stand>1.647773211806004e-08 2.7925382292461e-09 0.00059261043756817 6.720488980851686e-09 2.962535218061653e-20 8.79168741508776 12.436221744181372 5.926104375681701e-05</stand>
        <channel-parameters>0.24164899454121 0.000521822632069934 2.7434669984553654e-05 0.32595890412791273 0.3497100579833893 9.629121420052938 0.0002178485539156081</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.295845164454926" sigma-channel="8.710093902951979" sigma-noise="0.14934059247053816" total="15.069036024877315">
        <stand>4.9636998055011814e-08 3.3747637844675997e-05 8.550195229341632 8.121666012985103e-05 2.3051053945886872e-20 8.794936638293061 0.0009922045673903786 0.8550195229341632</stand>
        <channel-parameters>0.2728557572186817 6.76586769189825 0.4096197837099561 0.20549794659941292 0.20814699529807007 0.0007364781541165002 5.45536217151588</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.384065391368495" sigma-channel="15.632784913751802" sigma-noise="0.15527535281058666" total="29.81205880827569">
        <stand>3.189691948440593e-08 3.4684487503421326e-09 0.001352045874417667 8.34712712726125e-09 2.2965389287299634e-21 14.656898661433669 20.725011352841943 0.0001352045874417667</stand>
        <channel-parameters>0.24148000893621452 0.001107912809195982 3.4356060786699954e-05 0.34961512315689347 0.3275180325239117 15.623576771820344 0.000628749883335326</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.491903014364848" sigma-channel="11.11645711072125" sigma-noise="0.15443319089880647" total="23.31346300863712">
        <stand>2.7002159225059616e-07 3.3751228627549885e-05 14.251920688371257 8.122530166481151e-05 3.062670987427827e-21 14.65502192306343 0.002415828589667801 1.4251920688371256</stand>
        <channel-parameters>0.27105390623473463 10.64869085230994 0.375268942611662 0.2105157862083712 0.21005588753887597 0.0018389671626763446 3.1429701037599362</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.38453054695736" sigma-channel="16.058213688994684" sigma-noise="0.15308884479350324" total="30.03771053468003">
        <stand>1.647773211806004e-08 2.7925382292507697e-09 0.0013034314039195695 6.720488980845294e-09 1.1482694643649817e-21 14.653486962677515 20.72799337148024 0.00013034314039195695</stand>
        <channel-parameters>0.24164899454120997 0.0008751468268717095 2.7434669984553654e-05 0.3259589041279127 0.34971005798338933 16.04927678789745 0.0003630976391588018</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.493778767771516" sigma-channel="14.497401887106399" sigma-noise="0.14934059247053816" total="25.103623887223897">
        <stand>4.9636998055011814e-08 3.3747637844675997e-05 14.25064124625111 8.121666012985103e-05 6.1523947100390575e-22 14.658901110269714 0.0016508524934393855 1.4250641246251103</stand>
        <channel-parameters>0.2728557572186817 11.276962897608144 0.4096197837099561 0.20549794659941295 0.20814699529807004 0.0012253690791654082 9.092687972846862</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.383186831955587" sigma-channel="15.632244576298866" sigma-noise="0.15527535281058666" total="29.811027400517066">
        <stand>3.189691948440593e-08 3.4684487503421004e-09 0.0015888730090568531 8.347127127258954e-09 1.7224041965474727e-21 14.65639119061504 20.724294160811912 0.0001588873009056853</stand>
        <channel-parameters>0.24148000893621452 0.0011110188302202336 3.4356060786699954e-05 0.34961512315689347 0.3275180325239117 15.623036115675433 0.0006287281139129275</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.49170778292172" sigma-channel="11.116072671589468" sigma-noise="0.15443319089880647" total="23.313108096329927">
        <stand>2.7002159225059616e-07 3.3751228627549885e-05 14.252157485196147 8.122530166481151e-05 1.5662902907935056e-21 14.654516337944276 0.0024168535733053425 1.425215748519614</stand>
        <channel-parameters>0.27105390623473463 10.648321528827866 0.375268942611662 0.2105157862083712 0.21005588753887597 0.0018397473965305916 3.1428616741088082</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.383652302714957" sigma-channel="16.05765818225526" sigma-noise="0.15308884479350324" total="30.036671365477165">
        <stand>1.647773211806004e-08 2.7925382292507048e-09 0.0010666593844265856 6.720488980842806e-09 8.037886250554873e-21 14.652981009529078 20.727275523096775 0.00010666593844265853</stand>
        <channel-parameters>0.24164899454120997 0.0008710649968053446 2.7434669984553654e-05 0.3259589041279127 0.34971005798338933 16.048720972040538 0.0003630851021842106</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.493251174028558" sigma-channel="14.496903942580607" sigma-noise="0.14934059247053816" total="25.102905612992124">
        <stand>4.9636998055011814e-08 3.3747637844675997e-05 14.250404386740525 8.121666012985103e-05 1.2327566982084868e-21 14.658396075433759 0.0016529688325978194 1.4250404386740525</stand>
        <channel-parameters>0.2728557572186817 11.276575339274851 0.4096197837099561 0.20549794659941295 0.20814699529807004 0.0012269399624369774 9.092374707606565</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.5388019074941566" sigma-channel="1.6521299003499412" sigma-noise="0.15527535281058666" total="3.0330115015140855">
        <stand>3.189691948440592e-08 3.4684487503427373e-09 0.0002655071482524168 8.34712712727369e-09 1.7855590170875467e-20 1.4659182280117495 2.072823871697707 2.6550714825241684e-05</stand>
        <channel-parameters>0.24148000893621452 0.00011277507758233994 3.435606078671193e-05 0.3496151231568934 0.3275180325239117 1.562600972447245 6.288478457379266e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.049444531769847" sigma-channel="1.239291461691995" sigma-noise="0.15443319089880647" total="2.399982463743266">
        <stand>2.700215922505961e-07 3.3751228627549885e-05 1.4253223547214762 8.122530166481151e-05 1.408815688527658e-20 1.4657297056099612 0.0002411216163296327 0.14253223547214755</stand>
        <channel-parameters>0.2710539062347347 1.0650317542267407 0.37526894261166216 0.21051578620837114 0.21005588753887602 0.00018354561103302959 0.31434580371900156</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.538848256201612" sigma-channel="1.692198668684488" sigma-noise="0.15308884479350324" total="3.0549505718940413">
        <stand>1.6477732118060052e-08 2.7925382292571464e-09 7.090399824153554e-08 6.720488980852873e-09 1.9635407840641187e-20 1.4655763751845485 2.0731223689205804 7.0903998241602824e-09</stand>
        <channel-parameters>0.24164899454120997 8.541958571149014e-05 2.7434669984622955e-05 0.3259589041279126 0.3497100579833891 1.6051777959253566 3.63154055544239e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.0494489276163597" sigma-channel="1.557856488548447" sigma-noise="0.14934059247053816" total="2.5786547575004675">
        <stand>4.9636998055011814e-08 3.374763784467599e-05 1.42493380425102 8.1216660129851e-05 7.483150992721516e-21 1.4661173767031515 0.00016413289672238942 0.14249338042510198</stand>
        <channel-parameters>0.27285575721868177 1.1278729942872288 0.4096197837099561 0.20549794659941287 0.20814699529807001 0.00012183001044414637 0.9094097666428186</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.5379233203637157" sigma-channel="1.6516185514487225" sigma-noise="0.15527535281058666" total="3.0319975354089617">
        <stand>3.189691948440592e-08 3.4684487503410817e-09 2.8584740095137484e-05 8.34712712726879e-09 4.191183544932183e-21 1.4654107571931212 2.0721066796676784 2.8584740095137457e-06</stand>
        <channel-parameters>0.24148000893621452 0.00010911808635935902 3.435606078671193e-05 0.3496151231568934 0.3275180325239117 1.5620603163023328 6.286301515139438e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.048916555453716" sigma-channel="1.238952639395083" sigma-noise="0.15443319089880647" total="2.3993566438375833">
        <stand>2.700215922505961e-07 3.3751228627549885e-05 1.4250854626352643 8.122530166481151e-05 7.958616830531067e-21 1.46522412049081 0.00024214659996717384 0.14250854626352638</stand>
        <channel-parameters>0.2710539062347347 1.06466948388704 0.37526894261166216 0.21051578620837114 0.21005588753887602 0.00018432584488727748 0.31423737406787305</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.53797003429293" sigma-channel="1.6916714448568444" sigma-noise="0.15308884479350324" total="3.053928677410969">
        <stand>1.6477732118060052e-08 2.7925382292579745e-09 0.0002369381748369699 6.720488980857771e-09 4.937558696769422e-21 1.4650704220361108 2.07240452053712 2.369381748369699e-05</stand>
        <channel-parameters>0.24164899454120997 8.920159665665644e-05 2.7434669984622955e-05 0.3259589041279126 0.3497100579833891 1.6046219800684418 3.630286857983277e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.0492541036625065" sigma-channel="1.5573897052180536" sigma-noise="0.14934059247053816" total="2.5782179286973106">
        <stand>4.9636998055011814e-08 3.374763784467599e-05 1.425170759048143 8.121666012985103e-05 7.214698151150251e-21 1.465612341867195 0.0001662492358808234 0.14251707590481424</stand>
        <channel-parameters>0.27285575721868177 1.1274808294010705 0.4096197837099561 0.20549794659941287 0.20814699529807001 0.0001234008937157154 0.9090965014025237</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.615527127910465" sigma-channel="4.717863822185794" sigma-noise="0.15527535281058666" total="8.959832750437934">
        <stand>3.189691948440592e-08 3.4684487503418638e-09 0.0005595951874494616 8.34712712728211e-09 2.0496609938914924e-20 4.3972472132166205 6.2177544230630915 5.5959518744946166e-05</stand>
        <channel-parameters>0.24148000893621455 0.00033466824152403893 3.4356060786711935e-05 0.3496151231568935 0.3275180325239117 4.687262261196822 0.00018863258429897966</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805605800919" sigma-channel="3.3761178344483427" sigma-noise="0.15443319089880647" total="7.015521007683503">
        <stand>2.7002159225059616e-07 3.3751228627549885e-05 4.275730168229558 8.122530166481153e-05 1.8290767757855537e-21 4.396683531710733 0.0007243898326264392 0.42757301682295573</stand>
        <channel-parameters>0.27105390623473463 3.194732992340521 0.37526894261166194 0.21051578620837108 0.21005588753887597 0.0005514170669533367 0.9429289815058763</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.615666539252629" sigma-channel="4.844682617749348" sigma-noise="0.15308884479350324" total="9.027334196661549">
        <stand>1.6477732118060052e-08 2.7925382292601863e-09 0.00023708383108817603 6.720488980855705e-09 2.583606294821209e-20 4.396223172405209 6.218649258378282 2.37083831088176e-05</stand>
        <channel-parameters>0.24164899454120994 0.00026004076807963674 2.7434669984622965e-05 0.32595890412791273 0.3497100579833892 4.8149775719191545 0.00010893367968868056</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.1481519120298485" sigma-channel="4.383553688284595" sigma-noise="0.14934059247053816" total="7.5523253031122275">
        <stand>4.9636998055011795e-08 3.3747637844676e-05 4.27503837139986 8.121666012985103e-05 1.0620707595546925e-20 4.397847095273498 0.0004945150293256023 0.4275038371399859</stand>
        <channel-parameters>0.2728557572186817 3.3832268179755283 0.40961978370995616 0.2054979465994128 0.20814699529807001 0.0003670609146040082 2.727916034688161</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.6146485407796165" sigma-channel="4.717326673049828" sigma-noise="0.15527535281058666" total="8.958803144117798">
        <stand>3.189691948440592e-08 3.4684487503418638e-09 0.00032268047759320104 8.347127127274761e-09 9.473223081011098e-21 4.396739742397992 6.217037231033063 3.2268047759320096e-05</stand>
        <channel-parameters>0.24148000893621455 0.00033101125030105796 3.4356060786711935e-05 0.3496151231568935 0.3275180325239117 4.68672160505191 0.00018861081487658136</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.1472776348909" sigma-channel="3.375744744349644" sigma-noise="0.15443319089880647" total="7.014878795095842">
        <stand>2.7002159225059616e-07 3.3751228627549885e-05 4.275493283840662 8.122530166481153e-05 1.8290767757855537e-21 4.39617794659158 0.0007254148162639803 0.42754932838406623</stand>
        <channel-parameters>0.27105390623473463 3.19437072200082 0.37526894261166194 0.21051578620837108 0.21005588753887597 0.0005521973008075845 0.9428205518547474</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.614788317342725" sigma-channel="4.8441302104569965" sigma-noise="0.15308884479350324" total="9.026296849107148">
        <stand>1.6477732118060052e-08 2.7925382292577027e-09 0.00047394340541745807 6.720488980841007e-09 2.583606294821209e-20 4.395717219256771 6.217931409994821 4.7394340541745804e-05</stand>
        <channel-parameters>0.24164899454120994 0.000263822779024803 2.7434669984622965e-05 0.32595890412791273 0.3497100579833892 4.81442175606224 0.00010892114271408946</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.147957082667006" sigma-channel="4.38305606889685" sigma-noise="0.14934059247053816" total="7.551877872818677">
        <stand>4.9636998055011795e-08 3.3747637844676e-05 4.27527531849763 8.121666012985103e-05 1.1426066120260724e-20 4.39734206043754 0.0004966313684840362 0.42752753184976294</stand>
        <channel-parameters>0.2728557572186817 3.3828346530893696 0.40961978370995616 0.2054979465994128 0.20814699529807001 0.00036863179787557715 2.7276027694478655</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.230614960859453" sigma-channel="9.389592838856254" sigma-noise="0.15527535281058666" total="17.89302087967951">
        <stand>3.189691948440592e-08 3.4684487503430384e-09 0.001000720028718464 8.347127127287392e-09 1.8946446162022197e-20 8.794240691023925 12.43515025011117 0.00010007200287184637</stand>
        <channel-parameters>0.24148000893621455 0.0006675079874365874 3.435606078671194e-05 0.3496151231568935 0.3275180325239117 9.374254194321189 0.0003772542838867602</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295347215055505" sigma-channel="6.684456242169346" sigma-noise="0.15443319089880647" total="13.995762501653887">
        <stand>2.700215922505961e-07 3.375122862754988e-05 8.551341881275079 8.122530166481153e-05 1.838862016423654e-20 8.793114270861889 0.0014492921570716491 0.8551341881275077</stand>
        <channel-parameters>0.27105390623473463 6.389284849511192 0.37526894261166194 0.21051578620837108 0.21005588753887594 0.0011032242508337972 1.8858037481861882</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230893966155183" sigma-channel="9.644564508409369" sigma-noise="0.15308884479350324" total="18.028344121397623">
        <stand>1.6477732118060052e-08 2.792538229258537e-09 0.0005926104375699575 6.720488980852605e-09 2.962535218061653e-20 8.792193368236202 12.436939592564832 5.9261043756995735e-05</stand>
        <channel-parameters>0.24164899454121 0.0005219725416318564 2.743466998462296e-05 0.32595890412791273 0.34971005798338917 9.629677235909853 0.00021786109089006557</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.296206409209276" sigma-channel="8.710592947720567" sigma-noise="0.14934059247053816" total="15.06961924440422">
        <stand>4.963699805501179e-08 3.3747637844675997e-05 8.550195229341632 8.1216660129851e-05 8.053585247137988e-22 8.795441673129016 0.0009900882282304214 0.8550195229341632</stand>
        <channel-parameters>0.2728557572186817 6.766257553507976 0.4096197837099561 0.2054979465994128 0.20814699529807007 0.0007349072708438009 5.455675436756174</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736373730043" sigma-channel="9.38905306570669" sigma-noise="0.15527535281058666" total="17.891989769703162">
        <stand>3.189691948440592e-08 3.4684487503417964e-09 0.0007638313013668615 8.347127127280044e-09 2.996983301992602e-20 8.793733220205299 12.434433058081138 7.638313013668613e-05</stand>
        <channel-parameters>0.24148000893621455 0.0006638509962136065 3.435606078671194e-05 0.3496151231568935 0.3275180325239117 9.373713538176274 0.00037723251446436187</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.294819262394594" sigma-channel="6.68407937919089" sigma-noise="0.15443319089880647" total="13.995118700915873">
        <stand>2.700215922505961e-07 3.3751228627549885e-05 8.551105022865361 8.122530166481153e-05 3.6581535515711074e-21 8.792608685742739 0.00145031714070919 0.8551105022865361</stand>
        <channel-parameters>0.27105390623473463 6.388922579171489 0.37526894261166194 0.21051578620837108 0.21005588753887594 0.001104004484688045 1.8856953185350598</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.230015744243973" sigma-channel="9.644009550759922" sigma-noise="0.15308884479350324" total="18.027305288907385">
        <stand>1.6477732118060052e-08 2.792538229258537e-09 0.0008294440354413106 6.720488980852605e-09 2.962535218061653e-20 8.791687415087761 12.436221744181372 8.294440354413105e-05</stand>
        <channel-parameters>0.24164899454121 0.0005257545525770229 2.743466998462296e-05 0.32595890412791273 0.34971005798338917 9.629121420052938 0.0002178485539154745</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.296011561595732" sigma-channel="8.710092113802204" sigma-noise="0.14934059247053816" total="15.069170765718155">
        <stand>4.963699805501179e-08 3.3747637844676e-05 8.550432150453348 8.1216660129851e-05 1.1828745382617624e-20 8.794936638293061 0.0009922045673888555 0.8550432150453345</stand>
        <channel-parameters>0.2728557572186817 6.765865388621818 0.4096197837099561 0.2054979465994128 0.20814699529807007 0.0007364781541153697 5.455362171515879</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.38406540522471" sigma-channel="15.63278491399182" sigma-noise="0.15527535281058666" total="29.8120588201997">
        <stand>3.189691948440593e-08 3.4684487503436203e-09 0.0015888730090573638 8.347127127271967e-09 1.7224041965474727e-21 14.656898661433665 20.725011352841943 0.00015888730090573633</stand>
        <channel-parameters>0.24148000893621452 0.0011112943153199855 3.435606078671193e-05 0.34961512315689347 0.3275180325239117 15.623576771820344 0.0006287498833371343</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.49206935187599" sigma-channel="11.1164537325437" sigma-noise="0.15443319089880647" total="23.313607604151084">
        <stand>2.7002159225059616e-07 3.3751228627549885e-05 14.252157485196147 8.122530166481151e-05 3.603024843034151e-21 14.655021923063433 0.002415828589665263 1.425215748519614</stand>
        <channel-parameters>0.27105390623473463 10.648687325738752 0.375268942611662 0.2105157862083711 0.21005588753887597 0.0018389671626744119 3.142970103759938</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.38453053579342" sigma-channel="16.05821368878088" sigma-noise="0.15308884479350324" total="30.037710525131214">
        <stand>1.6477732118060052e-08 2.792538229257043e-09 0.0010666593844295648 6.720488980857542e-09 8.037886250554873e-21 14.653486962677517 20.72799337148024 0.00010666593844295646</stand>
        <channel-parameters>0.24164899454120997 0.0008712149063681497 2.743466998462296e-05 0.3259589041279127 0.34971005798338917 16.04927678789745 0.00036309763915857887</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.493612417804858" sigma-channel="14.497403678735278" sigma-noise="0.14934059247053816" total="25.10348911940275">
        <stand>4.9636998055011795e-08 3.3747637844675997e-05 14.250404386740525 8.1216660129851e-05 2.8202126004667276e-21 14.65890111026971 0.0016508524934368473 1.4250404386740525</stand>
        <channel-parameters>0.2728557572186817 11.276965200884577 0.4096197837099561 0.20549794659941284 0.20814699529807004 0.0012253690791635243 9.092687972846859</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.38318681809889" sigma-channel="15.632244576058902" sigma-noise="0.15527535281058666" total="29.811027388592674">
        <stand>3.189691948440593e-08 3.4684487503443317e-09 0.001352045874418178 8.347127127267949e-09 2.2965389287299634e-21 14.65639119061504 20.724294160811912 0.00013520458744181775</stand>
        <channel-parameters>0.24148000893621452 0.0011076373240970045 3.435606078671193e-05 0.34961512315689347 0.3275180325239117 15.623036115675433 0.0006287281139147359</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491541442475594" sigma-channel="11.116076049766773" sigma-noise="0.15443319089880647" total="23.312963497662505">
        <stand>2.7002159225059616e-07 3.3751228627549885e-05 14.251920688371257 8.122530166481151e-05 5.098704691606726e-21 14.654516337944282 0.002416853573302803 1.4251920688371256</stand>
        <channel-parameters>0.27105390623473463 10.648325055399056 0.375268942611662 0.2105157862083711 0.21005588753887597 0.001839747396528659 3.1428616741088087</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.38365231387929" sigma-channel="16.057658182469034" sigma-noise="0.15308884479350324" total="30.0366713750263">
        <stand>1.6477732118060052e-08 2.792538229257237e-09 0.0013034314039225487 6.720488980859073e-09 1.1482694643649817e-21 14.65298100952908 20.727275523096775 0.00013034314039225484</stand>
        <channel-parameters>0.24164899454120997 0.0008749969173133161 2.743466998462296e-05 0.3259589041279127 0.34971005798338917 16.048720972040538 0.00036308510218398786</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.49341752692751" sigma-channel="14.496902150951902" sigma-noise="0.14934059247053816" total="25.103040383981636">
        <stand>4.9636998055011795e-08 3.3747637844676e-05 14.25064124625111 8.121666012985103e-05 7.155378371204052e-21 14.658396075433755 0.001652968832595281 1.4250641246251103</stand>
        <channel-parameters>0.2728557572186817 11.276573035998418 0.4096197837099561 0.20549794659941284 0.20814699529807004 0.0012269399624350932 9.092374707606561</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.519795408252662" sigma-channel="1.1944139802908589" sigma-noise="0.15527535281058666" total="2.7928666439620606">
        <stand>7.1763707532970385e-09 6.986305863356425e-06 0.2952110375306059 1.6813159827034165e-05 1.5658624230518095e-20 2.502268535574878 0.00015081435282862258 0.029521103753060583</stand>
        <channel-parameters>0.24148000893621452 0.22351391691747496 0.06920152673217288 0.3445383020226264 0.3228480114623165 0.00011369159609108154 1.0443310520371292</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.9328949105642774" sigma-channel="1.3989323267862859" sigma-noise="0.15443319089880647" total="2.3910131745066074">
        <stand>2.716379365815122e-08 1.686975710299459e-05 0.7122714404781496 4.0598554939251784e-05 8.899088348828609e-21 1.036597912953363 1.465995767130028 0.07122714404781495</stand>
        <channel-parameters>0.2710539062347347 0.5323342899137115 0.18756934688264462 0.04727840268710019 0.46750202425783804 1.1159393045950134 0.3144287791358228</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.7813081491243121" sigma-channel="1.3653908925904175" sigma-noise="0.15308884479350324" total="2.2496193469353316">
        <stand>9.015543192098786e-08 4.0735209228323396e-05 1.7201492650181422 9.803286554282612e-05 3.21167128535507e-22 0.429599892053468 0.00012137810250687743 0.17201492650181424</stand>
        <channel-parameters>0.24164899454120997 1.2738320921193564 0.40019399205530415 0.05517204165553799 0.05915691022080179 9.398067281336416e-05 0.12865115536233085</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329145940653" sigma-channel="1.629775327553494" sigma-noise="0.14934059247053816" total="2.5327117993984576">
        <stand>1.6928058498882787e-07 1.6878907579248422e-05 0.7126566666353519 4.0620576365561825e-05 1.3779233572379782e-20 1.036585479597942 1.4658414135770494 0.0712656666635352</stand>
        <channel-parameters>0.27285575721868177 0.5641063859278251 0.20487165660878445 0.45703535621870184 0.04680537299583316 1.0880419360879625 0.9091873455274563</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.518887628188284" sigma-channel="1.194082904012347" sigma-noise="0.15527535281058666" total="2.791906033570079">
        <stand>7.1763707532970385e-09 6.986305863356423e-06 0.2948066196663847 1.6813159827034165e-05 1.3737074057225438e-20 2.501402568169926 0.00015044033869878045 0.02948066196663846</stand>
        <channel-parameters>0.24148000893621452 0.22343329893263097 0.06920152673217288 0.3445383020226264 0.3228480114623165 0.00011340964505270336 1.0439696373157552</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.9323840794657723" sigma-channel="1.3985309506709533" sigma-noise="0.15443319089880647" total="2.390365382323081">
        <stand>2.716379365815122e-08 1.6869757102994583e-05 0.7124389760981555 4.0598554939251784e-05 2.3596937492700374e-20 1.0362411350600251 1.465492255537037 0.07124389760981555</stand>
        <channel-parameters>0.2710539062347347 0.5321467393665078 0.18756934688264462 0.04727840268710019 0.46750202425783804 1.1155560235586448 0.31432078526134505</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.7812042998071431" sigma-channel="1.3649793476153609" sigma-noise="0.15308884479350324" total="2.249287347465441">
        <stand>9.015543192098786e-08 4.07352092283234e-05 1.720079832967262 9.803286554282612e-05 3.21167128535507e-22 0.42945005949588216 0.00012116987884915018 0.1720079832967262</stand>
        <channel-parameters>0.24164899454120997 1.2733954892036443 0.40019399205530415 0.05517204165553799 0.05915691022080179 9.381944933858002e-05 0.12860628539432867</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.93240045506445" sigma-channel="1.6292811713675577" sigma-noise="0.14934059247053816" total="2.5320014349651516">
        <stand>1.6928058498882787e-07 1.6878907579248422e-05 0.7128242000974435 4.062057636556182e-05 9.186155714919853e-22 1.0362268695629315 1.4653347289773546 0.07128242000974437</stand>
        <channel-parameters>0.27285575721868177 0.5639106007349884 0.20487165660878445 0.45703535621870184 0.04680537299583316 1.0876658421341885 0.9088730746929571</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.558478431698296" sigma-channel="3.2479129914361433" sigma-noise="0.15527535281058666" total="8.228222495629202">
        <stand>7.176370753297037e-09 6.986305863356423e-06 0.8852286881572377 1.6813159827034172e-05 8.14106159796484e-21 7.5059396393196804 0.0004520690443560256 0.08852286881572374</stand>
        <channel-parameters>0.24148000893621455 0.6704611327675807 0.06920152673217286 0.3445383020226265 0.32284801146231645 0.0003407928372348664 3.1326317413900133</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.798173874711791" sigma-channel="3.869647146946113" sigma-noise="0.15443319089880647" total="6.972577639131007">
        <stand>2.716379365815122e-08 1.6869757102994583e-05 2.1369818597763155 4.0598554939251784e-05 3.2208958475437735e-20 3.1094369609667503 4.397483789797093 0.21369818597763152</stand>
        <channel-parameters>0.27105390623473463 1.5968153191939307 0.18756934688264457 0.047278402687100166 0.46750202425783804 3.3474346327486715 0.9431783435329903</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.343820585425731" sigma-channel="3.8696919146120163" sigma-noise="0.15308884479350324" total="6.599573483008855">
        <stand>9.015543192098786e-08 4.073520922832339e-05 5.160378361875522 9.803286554282609e-05 9.635013856065212e-22 1.288649843602818 0.000363926083862905 0.5160378361875522</stand>
        <channel-parameters>0.24164899454120994 3.821059673442357 0.40019399205530415 0.055172041655538004 0.059156910220801794 0.0002817807949653083 0.3859085961189905</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.79822961711784" sigma-channel="4.613102947172093" sigma-noise="0.14934059247053816" total="7.41097079380224">
        <stand>1.692805849888278e-07 1.6878907579248425e-05 2.1381375360899733 4.0620576365561825e-05 3.031431385923552e-20 3.1093978287588158 4.397017556131454 0.21381375360899726</stand>
        <channel-parameters>0.2728557572186817 1.6921233725906386 0.20487165660878442 0.45703535621870184 0.04680537299583314 3.2637497143101135 2.7272477657478693</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.557570653186586" sigma-channel="3.2475477634610086" sigma-noise="0.15527535281058666" total="8.227244440823316">
        <stand>7.176370753297037e-09 6.9863058633564265e-06 0.8848242834337341 1.6813159827034172e-05 2.882325259938985e-21 7.505073671914731 0.0004516950302261834 0.08848242834337339</stand>
        <channel-parameters>0.24148000893621455 0.670380514782737 0.06920152673217286 0.3445383020226265 0.32284801146231645 0.0003405108861964882 3.1322703266686394</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.7976630415843395" sigma-channel="3.869211875439096" sigma-noise="0.15443319089880647" total="6.971911279645137">
        <stand>2.716379365815122e-08 1.686975710299459e-05 2.1371493899525995 4.0598554939251764e-05 2.669726504648583e-20 3.109080183073412 4.3969802782041025 0.21371493899525998</stand>
        <channel-parameters>0.27105390623473463 1.5966277686467276 0.18756934688264457 0.047278402687100166 0.46750202425783804 3.3470513517123033 0.943070349658513</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.343716738308735" sigma-channel="3.8692563243543856" sigma-noise="0.15308884479350324" total="6.599233991702185">
        <stand>9.015543192098786e-08 4.073520922832339e-05 5.160308932080691 9.803286554282609e-05 9.635013856065212e-22 1.2885000110452327 0.0003637178602051778 0.516030893208069</stand>
        <channel-parameters>0.24164899454120994 3.820623070526645 0.40019399205530415 0.055172041655538004 0.059156910220801794 0.0002816195714905242 0.3858637261509883</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.7977154760869585" sigma-channel="4.6125792516140125" sigma-noise="0.14934059247053816" total="7.410242553833023">
        <stand>1.692805849888278e-07 1.6878907579248425e-05 2.138305064108413 4.0620576365561825e-05 1.9290927001331693e-20 3.109039218723805 4.396510871531758 0.2138305064108413</stand>
        <channel-parameters>0.2728557572186817 1.6919275873978017 0.20487165660878442 0.45703535621870184 0.04680537299583314 3.2633736203563406 2.72693349491337</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.116502969227072" sigma-channel="6.429250811306754" sigma-noise="0.15527535281058666" total="16.42766077226243">
        <stand>7.176370753297037e-09 6.986305863356421e-06 1.770255151777132 1.6813159827034176e-05 1.628212319592968e-20 15.011446294936889 0.0009039510816471301 0.17702551517771314</stand>
        <channel-parameters>0.24148000893621455 1.3408819565427395 0.06920152673217286 0.3445383020226265 0.3228480114623165 0.0006814446989505437 6.265082775419339</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596092331236722" sigma-channel="7.674957322830798" sigma-noise="0.15443319089880647" total="13.906767304887659">
        <stand>2.716379365815122e-08 1.6869757102994586e-05 4.2740474938273145 4.0598554939251784e-05 2.583606294821209e-20 6.218695532986831 8.79471582379769 0.42740474938273143</stand>
        <channel-parameters>0.27105390623473463 3.193536863114259 0.18756934688264454 0.047278402687100166 0.46750202425783793 6.694677624979159 1.886302690128742</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.68758924141783" sigma-channel="7.695414999529195" sigma-noise="0.15308884479350324" total="13.170702790764405">
        <stand>9.015543192098786e-08 4.0735209228323396e-05 10.320722005046434 9.803286554282612e-05 3.58469065773887e-21 2.577224770926844 0.0007277480558969463 1.0320722005046434</stand>
        <channel-parameters>0.24164899454121 7.641901045426859 0.40019399205530415 0.05517204165553802 0.059156910220801794 0.0005634809781932245 0.7717947572539798</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.596202162062278" sigma-channel="9.172543779564228" sigma-noise="0.14934059247053816" total="14.78613426775233">
        <stand>1.6928058498882776e-07 1.6878907579248425e-05 4.27635884537559 4.062057636556181e-05 2.7558467144759564e-20 6.218616352500125 8.793781769963061 0.4276358845375588</stand>
        <channel-parameters>0.2728557572186817 3.384148852584859 0.20487165660878442 0.45703535621870184 0.04680537299583314 6.52731138164334 5.454338396078489</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.115595195960575" sigma-channel="6.428881811538492" sigma-noise="0.15527535281058666" total="16.426681037570166">
        <stand>7.176370753297037e-09 6.986305863356421e-06 1.7698507914048118 1.6813159827034176e-05 1.628212319592968e-20 15.010580327531937 0.0009035770675172879 0.17698507914048106</stand>
        <channel-parameters>0.24148000893621455 1.340801338557896 0.06920152673217286 0.3445383020226265 0.3228480114623165 0.0006811627479121655 6.264721360697968</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.59558149126916" sigma-channel="7.674518414703007" sigma-noise="0.15443319089880647" total="13.906099116169518">
        <stand>2.716379365815122e-08 1.6869757102994583e-05 4.274215005630516 4.0598554939251784e-05 2.0324369519260175e-20 6.218338755093494 8.7942123122047 0.4274215005630516</stand>
        <channel-parameters>0.27105390623473463 3.193349312567057 0.18756934688264454 0.047278402687100166 0.46750202425783793 6.69429434394279 1.8861946962542648</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687485401727365" sigma-channel="7.694976932653176" sigma-noise="0.15308884479350324" total="13.170362576656734">
        <stand>9.015543192098786e-08 4.073520922832339e-05 10.32065258286599 9.803286554282612e-05 8.28843943262914e-22 2.577074938369258 0.0007275398322392191 1.032065258286599</stand>
        <channel-parameters>0.24164899454121 7.641464442511145 0.40019399205530415 0.05517204165553802 0.059156910220801794 0.0005633197547184404 0.7717498872859773</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595688014187735" sigma-channel="9.172017035006363" sigma-noise="0.14934059247053816" total="14.785404276697458">
        <stand>1.6928058498882776e-07 1.687890757924843e-05 4.276526355021183 4.0620576365561825e-05 3.3070160573711475e-20 6.2182577424651155 8.793275085363366 0.42765263550211824</stand>
        <channel-parameters>0.2728557572186817 3.383953067392022 0.20487165660878442 0.45703535621870184 0.04680537299583314 6.526935287689567 5.454024125243991</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.193869017257864" sigma-channel="10.69154028640092" sigma-noise="0.15527535281058666" total="27.369036888236863">
        <stand>7.1763707532970385e-09 6.9863058633564265e-06 2.950290413602863 1.6813159827034162e-05 1.3904475121013829e-21 25.018788502426492 0.0015064604647019365 0.2950290413602861</stand>
        <channel-parameters>0.24148000893621452 2.2347763882429534 0.06920152673217285 0.3445383020226264 0.3228480114623165 0.0011356471812381138 10.441684154125111</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.326650278386047" sigma-channel="12.768535232873802" sigma-noise="0.15443319089880647" total="23.164169585517854">
        <stand>2.716379365815122e-08 1.686975710299458e-05 7.123468348757042 4.0598554939251784e-05 2.870673660912454e-21 10.364373629013606 14.657691869131826 0.7123468348757042</stand>
        <channel-parameters>0.27105390623473463 5.322498921674699 0.18756934688264457 0.04727840268710017 0.46750202425783793 11.157668281286478 3.1438018189230785</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.81261411289508" sigma-channel="12.809935823009518" sigma-noise="0.15308884479350324" total="21.94099162569759">
        <stand>9.015543192098786e-08 4.0735209228323396e-05 17.20118019199212 9.803286554282609e-05 7.758738467561359e-22 4.295324674025541 0.0012128440186090017 1.7201180191992116</stand>
        <channel-parameters>0.24164899454120997 12.73635620807286 0.40019399205530415 0.055172041655538004 0.059156910220801794 0.0009390812224971131 1.2863096387672988</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.326832227117503" sigma-channel="15.268343261588434" sigma-noise="0.14934059247053816" total="24.630693301273517">
        <stand>1.692805849888278e-07 1.6878907579248425e-05 7.127320600618015 4.062057636556182e-05 3.4448083930949455e-21 10.364241050821875 14.656134055071872 0.7127320600618016</stand>
        <channel-parameters>0.2728557572186817 5.640182825910486 0.20487165660878445 0.45703535621870184 0.04680537299583314 10.878726938087645 9.090459236519314</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.19296125642568" sigma-channel="10.69117046675138" sigma-noise="0.15527535281058666" total="27.368056804458966">
        <stand>7.1763707532970385e-09 6.9863058633564265e-06 2.949886158367044 1.6813159827034162e-05 1.1751469875329486e-21 25.017922535021544 0.001506086450572094 0.2949886158367042</stand>
        <channel-parameters>0.24148000893621452 2.234695770258108 0.06920152673217285 0.3445383020226264 0.3228480114623165 0.0011353652301997355 10.441322739403736</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.32613942220416" sigma-channel="12.768095537068504" sigma-noise="0.15443319089880647" total="23.16350099230757">
        <stand>2.716379365815122e-08 1.6869757102994583e-05 7.123635817006012 4.059855493925178e-05 5.7413473218249085e-22 10.36401685112027 14.65718835753883 0.7123635817006011</stand>
        <channel-parameters>0.27105390623473463 5.322311371127496 0.18756934688264457 0.04727840268710017 0.46750202425783793 11.157285000250106 3.1436938250485995</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.81251029080959" sigma-channel="12.809497222299496" sigma-noise="0.15308884479350324" total="21.94065126979362">
        <stand>9.015543192098786e-08 4.0735209228323396e-05 17.201110787861925 9.803286554282609e-05 1.6585569381223933e-22 4.295174841467958 0.0012126357949512746 1.7201110787861922</stand>
        <channel-parameters>0.24164899454120997 12.735919605157148 0.40019399205530415 0.055172041655538004 0.059156910220801794 0.000938919999022329 1.286264768799296</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.326318063020228" sigma-channel="15.267815859657217" sigma-noise="0.14934059247053816" total="24.629962923439038">
        <stand>1.692805849888278e-07 1.6878907579248425e-05 7.127488066709941 4.0620576365561825e-05 2.2965389287299634e-21 10.363882440786865 14.655627370472176 0.7127488066709938</stand>
        <channel-parameters>0.2728557572186817 5.6399870407176484 0.20487165660878445 0.45703535621870184 0.04680537299583314 10.878350844133871 9.090144965684818</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.781219323823126" sigma-channel="1.3993668872674905" sigma-noise="0.15527535281058666" total="2.2704802135081628">
        <stand>1.3208284886136205e-07 4.073570343797163e-05 1.7201700973274494 9.803405490183307e-05 9.27624973325733e-22 0.4291470961907269 0.0001508143528284431 0.17201700973274495</stand>
        <channel-parameters>0.24148000893621452 1.3032521721111103 0.403499778789007 0.05911920940252386 0.05534159927725989 0.00011369159609094622 0.17910613728469255</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.9327990981334113" sigma-channel="1.3992614003841675" sigma-noise="0.15443319089880647" total="2.3911282756894447">
        <stand>8.264000572118891e-08 1.6875321135980753e-05 0.7125052493537569 4.061194527424556e-05 8.899088348828609e-21 1.036256915493368 1.465995767130028 0.07125052493537566</stand>
        <channel-parameters>0.2710539062347347 0.5325094627272665 0.18763121155721454 0.4683017013955515 0.047228808452194064 1.1159393045950134 0.3143769578987277</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.519801757488095" sigma-channel="0.9457588146060206" sigma-noise="0.15308884479350324" total="2.695792430222566">
        <stand>1.0392173861214743e-07 6.993665918315113e-06 0.2955218261186775 1.683087244694753e-05 7.636934578670177e-21 2.5022378785330552 0.00012137810250669789 0.029552182611867744</stand>
        <channel-parameters>0.24164899454120997 0.21870178604524476 0.06870771344917051 0.32122415253035114 0.3447041540171772 9.398067281322514e-05 0.7493386143376752</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.9329797101830462" sigma-channel="1.6314698982268947" sigma-noise="0.14934059247053816" total="2.533852245368553">
        <stand>4.6019285671231846e-08 1.6875103776263136e-05 0.7124971951242122 4.061142217895833e-05 2.1128158144315666e-20 1.036817598566519 1.4658414135770494 0.07124971951242123</stand>
        <channel-parameters>0.27285575721868177 0.5639800960911816 0.20482548706757747 0.04617377580212684 0.46307821773384805 1.0880419360879625 0.9092898479781797</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.7811159481166043" sigma-channel="1.3989420806501884" sigma-noise="0.15527535281058666" total="2.270137308807474">
        <stand>1.3208284886136205e-07 4.073570343797163e-05 1.7201007383460742 9.803405490183307e-05 9.09606169658238e-22 0.42899880089998776 0.00015044033869860096 0.17201007383460742</stand>
        <channel-parameters>0.24148000893621452 1.3028045327337547 0.403499778789007 0.05911920940252386 0.05534159927725989 0.00011340964505256808 0.17904424567954466</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.932287527463384" sigma-channel="1.398860386586658" sigma-noise="0.15443319089880647" total="2.3904800941240065">
        <stand>8.264000572118891e-08 1.6875321135980757e-05 0.7126727297348902 4.061194527424556e-05 1.6248012920764493e-20 1.0358986880542684 1.465492255537037 0.07126727297348899</stand>
        <channel-parameters>0.2710539062347347 0.532322656822001 0.18763121155721454 0.4683017013955515 0.047228808452194064 1.1155560235586448 0.31426898189933733</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.5188945452534073" sigma-channel="0.9455349535716489" sigma-noise="0.15308884479350324" total="2.694865910009869">
        <stand>1.0392173861214743e-07 6.9936659183151105e-06 0.2951174131608944 1.6830872446947535e-05 7.06091456520159e-21 2.501372520171025 0.00012116987884897072 0.02951174131608944</stand>
        <channel-parameters>0.24164899454120997 0.21862157767776352 0.06870771344917051 0.32122415253035114 0.3447041540171772 9.381944933844107e-05 0.749079467734636</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324671507784423" sigma-channel="1.630975668306584" sigma-noise="0.14934059247053816" total="2.5331430145187834">
        <stand>4.6019285671231846e-08 1.6875103776263133e-05 0.7126647663498812 4.061142217895833e-05 1.3779233572379782e-20 1.0364619814870486 1.4653347289773546 0.07126647663498811</stand>
        <channel-parameters>0.27285575721868177 0.5637826825098138 0.20482548706757747 0.04617377580212684 0.46307821773384805 1.0876658421341885 0.9089755418345643</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.343554583202422" sigma-channel="3.9747984879571057" sigma-noise="0.15527535281058666" total="6.661584574162528">
        <stand>1.3208284886136205e-07 4.073570343797163e-05 5.160440931874134 9.803405490183307e-05 2.702820550124238e-23 1.2872929932814414 0.0004520690443554872 0.5160440931874134</stand>
        <channel-parameters>0.24148000893621455 3.9093088769559756 0.403499778789007 0.05911920940252386 0.05534159927725989 0.0003407928372344605 0.5372565202489299</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.797885697800377" sigma-channel="3.8699255383131996" sigma-noise="0.15443319089880647" total="6.972492513247903">
        <stand>8.264000572118891e-08 1.6875321135980753e-05 2.137683231163367 4.061194527424556e-05 2.1185571617533912e-20 3.108412519041003 4.397483789797093 0.21376832311633667</stand>
        <channel-parameters>0.27105390623473463 1.5973415822765338 0.18763121155721452 0.4683017013955515 0.04722880845219407 3.3474346327486715 0.9430228976967926</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558498047236833" sigma-channel="2.401645298373709" sigma-noise="0.15308884479350324" total="7.932353311828954">
        <stand>1.0392173861214743e-07 6.9936659183151105e-06 0.8861610588279704 1.683087244694754e-05 8.640300202028822e-22 7.505848277237136 0.0003639260838623665 0.08861610588279696</stand>
        <channel-parameters>0.24164899454120994 0.6560251497682527 0.06870771344917052 0.32122415253035114 0.34470415401717724 0.00028178079496489136 2.2477566964099864</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.798426545155595" sigma-channel="4.613739364619878" sigma-noise="0.14934059247053816" total="7.411521027209431">
        <stand>4.6019285671231846e-08 1.6875103776263133e-05 2.137659159320745 4.061142217895833e-05 2.4802620430283605e-20 3.110097178620086 4.397017556131454 0.21376591593207445</stand>
        <channel-parameters>0.2728557572186817 1.6917428746921772 0.2048254870675775 0.046173775802126844 0.4630782177338481 3.2637497143101135 2.727555237790924</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.343451209693897" sigma-channel="3.9743498587021264" sigma-noise="0.15527535281058666" total="6.661233974642779">
        <stand>1.3208284886136205e-07 4.073570343797164e-05 5.160371575146436 9.803405490183307e-05 2.702820550124238e-23 1.2871446979907024 0.00045169503022564507 0.5160371575146435</stand>
        <channel-parameters>0.24148000893621455 3.9088612375786203 0.403499778789007 0.05911920940252386 0.05534159927725989 0.0003405108861960824 0.537194628643782</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.7973741251013005" sigma-channel="3.869490588663791" sigma-noise="0.15443319089880647" total="6.971825713011112">
        <stand>8.264000572118891e-08 1.6875321135980753e-05 2.1378507061025736 4.061194527424556e-05 1.5673878188582e-20 3.108054291601904 4.3969802782041025 0.21378507061025728</stand>
        <channel-parameters>0.27105390623473463 1.5971547763712688 0.18763121155721452 0.4683017013955515 0.04722880845219407 3.3470513517123033 0.9429149216974024</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.557590836556428" sigma-channel="2.4013808482335346" sigma-noise="0.15308884479350324" total="7.931408791977924">
        <stand>1.0392173861214743e-07 6.993665918315112e-06 0.8857566590107454 1.683087244694754e-05 1.1887416878106707e-20 7.504982918875106 0.00036371786020463935 0.08857566590107448</stand>
        <channel-parameters>0.24164899454120994 0.6559449414007719 0.06870771344917052 0.32122415253035114 0.34470415401717724 0.0002816195714901073 2.2474975498069476</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797913983721043" sigma-channel="4.613215118548662" sigma-noise="0.14934059247053816" total="7.410793675794341">
        <stand>4.6019285671231846e-08 1.6875103776263136e-05 2.1378267251015353 4.061142217895833e-05 3.031431385923552e-20 3.1097415615406168 4.396510871531758 0.21378267251015343</stand>
        <channel-parameters>0.2728557572186817 1.6915454611108094 0.2048254870675775 0.046173775802126844 0.4630782177338481 3.2633736203563406 2.7272409316473083</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.687057473791976" sigma-channel="7.906293593499833" sigma-noise="0.15527535281058666" total="13.294614935000558">
        <stand>1.3208284886136205e-07 4.073570343797163e-05 10.320847181581234 9.803405490183307e-05 5.457637017949428e-21 2.5745118389175126 0.0009039510816460534 1.0320847181581232</stand>
        <channel-parameters>0.24148000893621455 7.818393934223275 0.40349977878900706 0.05911920940252386 0.0553415992772599 0.000681444698949732 1.0744820946952858</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515607619372" sigma-channel="7.675369051738757" sigma-noise="0.15443319089880647" total="13.906513649990956">
        <stand>8.264000572118891e-08 1.6875321135980757e-05 4.2754502089798505 4.061194527424556e-05 2.0324369519260175e-20 6.216645924362457 8.79471582379769 0.42754502089798496</stand>
        <channel-parameters>0.27105390623473463 3.194589761600435 0.18763121155721452 0.4683017013955515 0.047228808452194085 6.694677624979159 1.8859918073938906</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116542484217701" sigma-channel="4.713275681670281" sigma-noise="0.15308884479350324" total="15.835032697250211">
        <stand>1.0392173861214743e-07 6.9936659183151105e-06 1.7721198955720057 1.6830872446947538e-05 9.295326817498061e-21 15.011263875293256 0.0007277480558958695 0.1772119895572005</stand>
        <channel-parameters>0.24164899454121 1.3120101953527648 0.06870771344917051 0.32122415253035114 0.3447041540171773 0.0005634809781923908 4.495383819518453</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.5965968079524" sigma-channel="9.17292727003741" sigma-noise="0.14934059247053816" total="14.78668167102299">
        <stand>4.6019285671231826e-08 1.6875103776263133e-05 4.275402110720378 4.061142217895834e-05 2.2046773715807652e-20 6.220016548700437 8.793781769963061 0.42754021107203766</stand>
        <channel-parameters>0.2728557572186817 3.3833870425936707 0.2048254870675775 0.046173775802126844 0.4630782177338481 6.52731138164334 5.454953322510041</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.686954107702626" sigma-channel="7.905842519656931" sigma-noise="0.15527535281058666" total="13.294263593029436">
        <stand>1.3208284886136205e-07 4.073570343797163e-05 10.320777832459909 9.803405490183307e-05 5.457637017949428e-21 2.574363543626774 0.0009035770675162112 1.0320777832459906</stand>
        <channel-parameters>0.24148000893621455 7.817946294845914 0.40349977878900706 0.05911920940252386 0.0553415992772599 0.0006811627479113539 1.0744202030901377</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.59500402807985" sigma-channel="7.674930460123205" sigma-noise="0.15443319089880647" total="13.905845015293611">
        <stand>8.264000572118891e-08 1.6875321135980757e-05 4.275617665552032 4.061194527424555e-05 2.0324369519260175e-20 6.216287696923358 8.7942123122047 0.4275617665552031</stand>
        <channel-parameters>0.27105390623473463 3.1944029556951707 0.18763121155721452 0.4683017013955515 0.047228808452194085 6.69429434394279 1.8858838313944999</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115635278787957" sigma-channel="4.713006188150933" sigma-noise="0.15308884479350324" total="15.834086440501968">
        <stand>1.0392173861214743e-07 6.993665918315112e-06 1.7717155401054254 1.683087244694754e-05 9.295326817498061e-21 15.010398516931225 0.0007275398322381424 0.17717155401054246</stand>
        <channel-parameters>0.24164899454121 1.3119299869852843 0.06870771344917051 0.32122415253035114 0.3447041540171773 0.0005633197547176067 4.495124672915414</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.59608423967441" sigma-channel="9.17239992107419" sigma-noise="0.14934059247053816" total="14.78595254348892">
        <stand>4.6019285671231826e-08 1.6875103776263136e-05 4.275569658124181 4.0611422178958325e-05 3.3070160573711475e-20 6.219660931620968 8.793275085363366 0.4275569658124181</stand>
        <channel-parameters>0.2728557572186817 3.383189629012302 0.2048254870675775 0.046173775802126844 0.4630782177338481 6.526935287689567 5.454639016366424</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.811727991398985" sigma-channel="13.161637763709297" sigma-noise="0.15527535281058666" total="22.14747103165224">
        <stand>1.3208284886136205e-07 4.073570343797164e-05 17.20138884391266 9.803405490183306e-05 6.365452520809905e-22 4.290803633098941 0.0015064604647001417 1.7201388843912657</stand>
        <channel-parameters>0.24148000893621452 13.030507343913007 0.40349977878900706 0.05911920940252386 0.05534159927725989 0.0011356471812367609 1.7907828606237597</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.32568882583038" sigma-channel="12.769169401789462" sigma-noise="0.15443319089880647" total="23.16371700342742">
        <stand>8.264000572118891e-08 1.6875321135980753e-05 7.125806188927079 4.061194527424557e-05 0.0 10.360957131457731 14.657691869131826 0.7125806188927077</stand>
        <channel-parameters>0.27105390623473463 5.3242540006989705 0.18763121155721454 0.4683017013955515 0.04722880845219408 11.157668281286478 3.1432836869900207</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.193935064848265" sigma-channel="7.823039726341254" sigma-noise="0.15308884479350324" total="26.38101117861301">
        <stand>1.0392173861214743e-07 6.993665918315112e-06 2.9533983215635367 1.6830872446947528e-05 1.9282783146854203e-21 25.01848467270142 0.0012128440186072072 0.2953398321563535</stand>
        <channel-parameters>0.24164899454120997 2.186656922798782 0.06870771344917051 0.32122415253035114 0.3447041540171772 0.0009390812224957234 7.492219983663076</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.327490496805513" sigma-channel="15.268663840647692" sigma-noise="0.14934059247053816" total="24.631408546718745">
        <stand>4.601928567123184e-08 1.6875103776263133e-05 7.125726055450309 4.061142217895833e-05 4.593077857459927e-21 10.366575708807572 14.656134055071872 0.7125726055450309</stand>
        <channel-parameters>0.2728557572186817 5.6389125997956615 0.2048254870675775 0.046173775802126844 0.46307821773384805 10.878726938087645 9.091484102135528</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.81162464289717" sigma-channel="13.161186163162894" sigma-noise="0.15527535281058666" total="22.14711954354522">
        <stand>1.3208284886136205e-07 4.073570343797163e-05 17.201319512822586 9.803405490183306e-05 1.2249071999169293e-21 4.290655337808201 0.0015060864505702994 1.7201319512822582</stand>
        <channel-parameters>0.24148000893621452 13.03005970453565 0.40349977878900706 0.05911920940252386 0.05534159927725989 0.0011353652301983824 1.7907209690186117</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.325177230075752" sigma-channel="12.768730021312193" sigma-noise="0.15443319089880647" total="23.163047963112472">
        <stand>8.264000572118891e-08 1.6875321135980753e-05 7.125973601959391 4.061194527424556e-05 0.0 10.360598904018632 14.65718835753883 0.7125973601959389</stand>
        <channel-parameters>0.27105390623473463 5.324067194793703 0.18763121155721454 0.4683017013955515 0.04722880845219408 11.157285000250106 3.1431757109906298</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.19302787186576" sigma-channel="7.822769119060143" sigma-noise="0.15308884479350324" total="26.380064560897615">
        <stand>1.0392173861214743e-07 6.993665918315112e-06 2.9529940712321827 1.6830872446947528e-05 6.723585880362215e-22 25.01761931433939 0.0012126357949494796 0.29529940712321817</stand>
        <channel-parameters>0.24164899454120997 2.1865767144313013 0.06870771344917051 0.32122415253035114 0.3447041540171772 0.0009389199990209391 7.491960837060036</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.32697791230532" sigma-channel="15.26813582257437" sigma-noise="0.14934059247053816" total="24.6306790270158">
        <stand>4.601928567123184e-08 1.6875103776263133e-05 7.125893559290625 4.061142217895833e-05 2.2965389287299634e-21 10.366220091728104 14.655627370472176 0.7125893559290624</stand>
        <channel-parameters>0.2728557572186817 5.638715186214293 0.2048254870675775 0.046173775802126844 0.46307821773384805 10.878350844133871 9.091169795991917</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.932691948165988" sigma-channel="1.4669168355001119" sigma-noise="0.15527535281058666" total="2.431306974441886">
        <stand>8.500776712041723e-08 1.6877151350939168e-05 0.7125836905136185 4.0616349847594564e-05 3.1577410270036996e-21 1.036409905339247 1.465707815882802 0.07125836905136185</stand>
        <channel-parameters>0.24148000893621452 0.5399476760759697 0.16717341943197417 0.04538646867703412 0.4206850271283221 1.10492574390614 0.6116741284033055</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.7814262630745077" sigma-channel="1.3954460549381351" sigma-noise="0.15443319089880647" total="2.2681708122328876">
        <stand>2.1867220497870434e-07 4.073826175540572e-05 1.7202781609670874 9.804021171785987e-05 6.428493803963975e-22 0.42956835290666306 0.0001704987299975238 0.17202781609670872</stand>
        <channel-parameters>0.2710539062347347 1.285514298744422 0.45295549330934104 0.06165450937946889 0.061604665395923984 0.0001297863462186203 0.09212681907003384</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.932736594165593" sigma-channel="1.422149764538855" sigma-noise="0.15308884479350324" total="2.4044577121681607">
        <stand>1.853466946483539e-08 1.686879703228551e-05 0.7122297430032071 4.0596244444608044e-05 1.9635407840641187e-20 1.036440371342301 1.4659188852932619 0.07122297430032068</stand>
        <channel-parameters>0.24164899454120997 0.5275033621249271 0.16572374006188115 0.4186858485899273 0.04535182133020572 1.1350321045088958 0.4390205637195321</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.5200672782427946" sigma-channel="1.6718324683945553" sigma-noise="0.14934059247053816" total="3.027881355305675">
        <stand>9.672930758124032e-08 6.986177891242378e-06 0.29520565606103305 1.6812851850880685e-05 7.51630461028242e-21 2.50254295265928 0.00011605948428837231 0.0295205656061033</stand>
        <channel-parameters>0.27285575721868177 0.23348258723697987 0.08479635493129595 0.35073978176864345 0.35531857422787727 8.614682653721703e-05 1.5522884096232312</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.9321775411589917" sigma-channel="1.4664730163705566" sigma-noise="0.15527535281058666" total="2.430630287290237">
        <stand>8.500776712041723e-08 1.6877151350939168e-05 0.7127511956063629 4.0616349847594564e-05 1.0506665598939583e-20 1.0360514432962704 1.4652006845349568 0.07127511956063631</stand>
        <channel-parameters>0.24148000893621452 0.5397639705823318 0.16717341943197417 0.04538646867703412 0.4206850271283221 1.104543442279783 0.6114624906333506</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.781323344732723" sigma-channel="1.3950332849617824" sigma-noise="0.15443319089880647" total="2.2678360467838554">
        <stand>2.1867220497870434e-07 4.0738261755405716e-05 1.7202087337054195 9.804021171785983e-05 6.428493803963975e-22 0.42942234397989065 0.0001712235028782343 0.17202087337054192</stand>
        <channel-parameters>0.2710539062347347 1.2850684630419618 0.45295549330934104 0.06165450937946889 0.061604665395923984 0.00013033805486787023 0.0920955054746944</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.932222020103248" sigma-channel="1.42172311439231" sigma-noise="0.15308884479350324" total="2.4037917429281292">
        <stand>1.853466946483539e-08 1.6868797032285513e-05 0.7123972530604122 4.0596244444608044e-05 1.9635407840641187e-20 1.03608240021642 1.4654112898334535 0.07123972530604118</stand>
        <channel-parameters>0.24164899454120997 0.5273252708528782 0.16572374006188115 0.4186858485899273 0.04535182133020572 1.13463908334738 0.4388685465690316</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.5191616517097657" sigma-channel="1.6713239474176314" sigma-noise="0.14934059247053816" total="3.0268468374227626">
        <stand>9.672930758124032e-08 6.9861778912423764e-06 0.29480119366238505 1.6812851850880685e-05 7.51630461028242e-21 2.501679154502345 0.00011755596205859157 0.029480119366238493</stand>
        <channel-parameters>0.27285575721868177 0.23340351283612087 0.08479635493129595 0.35073978176864345 0.35531857422787727 8.725760875099596e-05 1.5517526091584508</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.797561411400154" sigma-channel="4.152148350400132" sigma-noise="0.15527535281058666" total="7.132752952253227">
        <stand>8.500776712041723e-08 1.6877151350939168e-05 2.137918579354965 4.061634984759455e-05 2.6008303367866836e-20 3.1088712539747645 4.396616316300562 0.21379185793549646</stand>
        <channel-parameters>0.24148000893621455 1.6196593227342715 0.1671734194319742 0.04538646867703413 0.4206850271283223 3.3143949300920625 1.8348107474399615</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175858426923" sigma-channel="3.9028308769111306" sigma-noise="0.15443319089880647" total="6.619377166321257">
        <stand>2.186722049787043e-07 4.073826175540572e-05 5.160765054511647 9.804021171785987e-05 8.272985732867636e-22 1.2885590497932167 0.000512220962873282 0.5160765054511646</stand>
        <channel-parameters>0.27105390623473463 3.856097060530806 0.45295549330934104 0.06165450937946889 0.06160466539592398 0.0003899107473051108 0.276349143614762</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.797695182353866" sigma-channel="4.011638488617145" sigma-noise="0.15308884479350324" total="7.0519464678373645">
        <stand>1.8534669464835387e-08 1.6868797032285513e-05 2.1368567417882716 4.0596244444608044e-05 2.583606294821209e-20 3.108963142901022 4.397249060419977 0.21368567417882714</stand>
        <channel-parameters>0.24164899454120994 1.5823319951027324 0.16572374006188112 0.4186858485899273 0.04535182133020573 3.4047032923651717 1.3169096740080959</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.559296195176056" sigma-channel="4.743714839777406" sigma-noise="0.14934059247053816" total="8.925698407412556">
        <stand>9.672930758124032e-08 6.9861778912423764e-06 0.8852124992133689 1.6812851850880678e-05 1.1525526972943436e-20 7.506765059820904 0.00034967493063533617 0.08852124992133685</stand>
        <channel-parameters>0.2728557572186817 0.7003686873100805 0.08479635493129595 0.3507397817686434 0.3553185742278773 0.00025955126182543 4.656329428404912</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.79704700236344" sigma-channel="4.1516780029451255" sigma-noise="0.15527535281058666" total="7.132061036119912">
        <stand>8.500776712041723e-08 1.6877151350939168e-05 2.1380860790049794 4.061634984759455e-05 3.703169022577066e-20 3.1085127919317874 4.396109184952715 0.213808607900498</stand>
        <channel-parameters>0.24148000893621455 1.6194756172406333 0.1671734194319742 0.04538646867703413 0.4206850271283223 3.3140126284657057 1.834599109670007</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.344072942285183" sigma-channel="3.902388163099293" sigma-noise="0.15443319089880647" total="6.619033056150519">
        <stand>2.186722049787043e-07 4.073826175540572e-05 5.160695629505873 9.804021171785987e-05 1.9285481411891926e-21 1.2884130408664443 0.0005129457357539925 0.5160695629505873</stand>
        <channel-parameters>0.27105390623473463 3.855651224828345 0.45295549330934104 0.06165450937946889 0.06160466539592398 0.0003904624559543608 0.2763178300194228</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.797180606262799" sigma-channel="4.011184780960956" sigma-noise="0.15308884479350324" total="7.051265313618721">
        <stand>1.8534669464835387e-08 1.6868797032285513e-05 2.1370242464025857 4.0596244444608044e-05 3.685944980611592e-20 3.1086051717751415 4.396741464960168 0.2137024246402586</stand>
        <channel-parameters>0.24164899454120994 1.5821539038306833 0.16572374006188112 0.4186858485899273 0.04535182133020573 3.404310271203656 1.3167576568575954</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.55839057019567" sigma-channel="4.743177235316498" sigma-noise="0.14934059247053816" total="8.92464570220056">
        <stand>9.672930758124032e-08 6.986177891242373e-06 0.8848080499568852 1.681285185088069e-05 2.1544633600768036e-20 7.505901261663971 0.00035117140840555547 0.0884808049956885</stand>
        <channel-parameters>0.2728557572186817 0.7002896129092218 0.08479635493129595 0.3507397817686434 0.3553185742278773 0.00026066204403920896 4.655793627940133</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865616620933" sigma-channel="8.256000952725383" sigma-noise="0.15527535281058666" total="14.234696021836617">
        <stand>8.500776712041725e-08 1.6877151350939168e-05 4.275920917719804 4.061634984759455e-05 2.445813959097411e-20 6.217563276928041 8.7929790669272 0.4275920917719804</stand>
        <channel-parameters>0.24148000893621455 3.2392267927217238 0.1671734194319742 0.04538646867703414 0.4206850271283224 6.628598709370948 3.669515675994945</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.68830025294091" sigma-channel="7.750238309239833" sigma-noise="0.15443319089880647" total="13.203401295025333">
        <stand>2.1867220497870434e-07 4.073826175540572e-05 10.321495392713476 9.804021171785984e-05 4.4104438610494835e-21 2.5770450951230477 0.001024804312186919 1.0321495392713476</stand>
        <channel-parameters>0.27105390623473463 7.711971203210382 0.45295549330934104 0.06165450937946889 0.06160466539592398 0.0007800973489348465 0.5526826304318543</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.59513307500152" sigma-channel="7.97368757939742" sigma-noise="0.15308884479350324" total="14.073032396581453">
        <stand>1.8534669464835383e-08 1.6868797032285513e-05 4.273797245068841 4.059624444460804e-05 2.962535218061653e-20 6.217747300239103 8.79424432311005 0.427379724506884</stand>
        <channel-parameters>0.24164899454121 3.1645749445694404 0.16572374006188112 0.4186858485899273 0.04535182133020573 6.809210074149584 2.6337433394409415</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139572943797" sigma-channel="9.434696094718966" sigma-noise="0.14934059247053816" total="17.821165426516696">
        <stand>9.672930758124032e-08 6.986177891242375e-06 1.7702227516204627 1.6812851850880688e-05 1.004280230079224e-21 15.01309822056334 0.000700098100155782 0.1770222751620462</stand>
        <channel-parameters>0.2728557572186817 1.4006978374197312 0.08479635493129595 0.35073978176864345 0.3553185742278772 0.0005196579147577494 9.312390956577435</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.59435120074163" sigma-channel="8.255527867085073" sigma-noise="0.15527535281058666" total="14.234002619275701">
        <stand>8.500776712041725e-08 1.6877151350939168e-05 4.276088399000083 4.061634984759455e-05 1.8946446162022197e-20 6.217204814885064 8.792471935579353 0.42760883990000836</stand>
        <channel-parameters>0.24148000893621455 3.2390430872280853 0.1671734194319742 0.04538646867703414 0.4206850271283224 6.62821640774459 3.6693040382249906</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.688197344225252" sigma-channel="7.749792441960096" sigma-noise="0.15443319089880647" total="13.203056273947208">
        <stand>2.1867220497870434e-07 4.0738261755405716e-05 10.321425975321562 9.804021171785984e-05 3.857096282378385e-21 2.576899086196275 0.0010255290850676297 1.0321425975321563</stand>
        <channel-parameters>0.27105390623473463 7.71152536750792 0.45295549330934104 0.06165450937946889 0.06160466539592398 0.0007806490575840966 0.5526513168365151</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.594618492071215" sigma-channel="7.9732310628222365" sigma-noise="0.15308884479350324" total="14.0723497594479">
        <stand>1.8534669464835383e-08 1.6868797032285517e-05 4.273964731312875 4.059624444460804e-05 2.4113658751664618e-20 6.217389329113224 8.793736727650241 0.4273964731312874</stand>
        <channel-parameters>0.24164899454121 3.1643968532973914 0.16572374006188112 0.4186858485899273 0.04535182133020573 6.80881705298807 2.6335913222904415</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117233953208538" sigma-channel="9.434155500557848" sigma-noise="0.14934059247053816" total="17.820110970959366">
        <stand>9.672930758124032e-08 6.986177891242375e-06 1.769818346720046 1.6812851850880688e-05 1.004280230079224e-21 15.012234422406408 0.0007015945779260013 0.17698183467200454</stand>
        <channel-parameters>0.2728557572186817 1.4006187630188731 0.08479635493129595 0.35073978176864345 0.3553185742278772 0.0005207686969715285 9.311855156112657</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.32460456204484" sigma-channel="13.742695068139774" sigma-noise="0.15527535281058666" total="23.71341644829922">
        <stand>8.500776712041723e-08 1.6877151350939168e-05 7.126590711732915 4.061634984759457e-05 5.7413473218249085e-22 10.362485974199075 14.65479606776272 0.7126590711732915</stand>
        <channel-parameters>0.24148000893621452 5.398650086038325 0.1671734194319742 0.04538646867703413 0.4206850271283223 11.047537081742794 6.115788914068259</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.813799442437357" sigma-channel="12.897202649632591" sigma-noise="0.15443319089880647" total="21.99302472084098">
        <stand>2.1867220497870434e-07 4.0738261755405716e-05 17.20246917303399 9.804021171785984e-05 1.1115099835263934e-21 4.295026488896152 0.0017082487779384356 1.7202469173033985</stand>
        <channel-parameters>0.27105390623473463 12.853136726783152 0.45295549330934104 0.06165450937946889 0.06160466539592398 0.0013003461511078276 0.9211272795213111</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.32505027032556" sigma-channel="13.271709794362057" sigma-noise="0.15308884479350324" total="23.443960523144888">
        <stand>1.8534669464835387e-08 1.6868797032285513e-05 7.123051258969872 4.059624444460804e-05 4.593077857459927e-21 10.362792843356548 14.656904673363483 0.712305125896987</stand>
        <channel-parameters>0.24164899454120997 5.274232210525051 0.16572374006188112 0.4186858485899273 0.04535182133020573 11.34855244986214 4.3895215600180695</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.19659740796132" sigma-channel="15.705595927524527" sigma-noise="0.14934059247053816" total="29.69101828819816">
        <stand>9.672930758124032e-08 6.986177891242378e-06 2.950236398493259 1.681285185088067e-05 1.9213749612772202e-22 25.02154243488659 0.0011673289928497098 0.295023639849326</stand>
        <channel-parameters>0.2728557572186817 2.3344700375659344 0.08479635493129596 0.3507397817686434 0.35531857422787727 0.0008664667853341755 15.520472994140796</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.324090129945343" sigma-channel="13.742221392139125" sigma-noise="0.15527535281058666" total="23.712722715369647">
        <stand>8.500776712041723e-08 1.6877151350939168e-05 7.1267581494669 4.0616349847594564e-05 0.0 10.362127512156102 14.654288936414872 0.71267581494669</stand>
        <channel-parameters>0.24148000893621452 5.398466380544691 0.1671734194319742 0.04538646867703413 0.4206850271283223 11.047154780116436 6.1155772762983025</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.813696551325613" sigma-channel="12.896756100848712" sigma-noise="0.15443319089880647" total="21.992679517465344">
        <stand>2.1867220497870434e-07 4.0738261755405716e-05 17.20239977369108 9.804021171785987e-05 1.2023048499256141e-22 4.2948804799693825 0.0017089735508191456 1.7202399773691077</stand>
        <channel-parameters>0.27105390623473463 12.85269089108069 0.45295549330934104 0.06165450937946889 0.06160466539592398 0.0013008978597570775 0.921095965925971</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.32453567118301" sigma-channel="13.271252671769913" sigma-noise="0.15308884479350324" total="23.443277556245945">
        <stand>1.8534669464835387e-08 1.6868797032285513e-05 7.123218701666322 4.059624444460804e-05 4.0189431252774365e-21 10.362434872230667 14.656397077903673 0.7123218701666321</stand>
        <channel-parameters>0.24164899454120997 5.274054119253003 0.16572374006188112 0.4186858485899273 0.04535182133020573 11.348159428700619 4.389369542867569</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.195691800660175" sigma-channel="15.7050546890805" sigma-noise="0.14934059247053816" total="29.689963467701055">
        <stand>9.672930758124032e-08 6.986177891242378e-06 2.9498320987409214 1.6812851850880668e-05 8.843651267144483e-22 25.02067863672966 0.0011688254706199294 0.2949832098740923</stand>
        <channel-parameters>0.2728557572186817 2.334390963165075 0.08479635493129596 0.3507397817686434 0.35531857422787727 0.0008675775675479547 15.519937193676022</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.307171614282373" sigma-channel="1.4998078395622039" sigma-noise="0.15527535281058666" total="2.7561884639031904">
        <stand>4.70750817409448e-08 2.385855208703246e-05 1.0075866072550388 5.741770505423851e-05 1.1109507067731198e-20 1.4659182280117495 1.465858630235631 0.10075866072550387</stand>
        <channel-parameters>0.24148000893621452 0.7633061867882025 0.2363263593570328 0.10450567807955802 0.3653434278510625 1.1050394355022313 0.432567991118613</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.307224923449482" sigma-channel="1.4775310950819471" sigma-noise="0.15443319089880647" total="2.7441272920132027">
        <stand>1.360321992575154e-07 2.3862940619424977e-05 1.0075358404384087 5.7428266443614296e-05 2.2965389287299633e-22 1.465729705609961 1.4661662658600256 0.10075358404384088</stand>
        <channel-parameters>0.2710539062347347 0.7530065993027496 0.2653242817521266 0.40664719201608246 0.10883347384811805 1.116069090941232 0.2222501388286939</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.307038191017837" sigma-channel="1.4888325963655875" sigma-noise="0.15308884479350324" total="2.749997074401309">
        <stand>8.538706914731201e-08 2.3862462950600628e-05 1.0075148553315736 5.742711689155556e-05 1.0822439701639952e-20 1.4655763751845485 1.4660402633957685 0.10075148553315737</stand>
        <channel-parameters>0.24164899454120997 0.7462031822099191 0.23443145351105163 0.09746169605957626 0.390055975347383 1.135126085181709 0.31031805061814316</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.3074121612110705" sigma-channel="1.6002807123102754" sigma-noise="0.14934059247053816" total="2.8120013962401362">
        <stand>1.4274859325247218e-07 2.3861281667505513e-05 1.007702711711442 5.742427402983902e-05 1.2745791054451298e-20 1.466117376703152 1.4659574730613378 0.1007702711711442</stand>
        <channel-parameters>0.27285575721868177 0.7974615316899452 0.28962184199887336 0.39691355757077035 0.10775964350597089 1.0881280829144997 0.6429985616450512</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.3064222362283435" sigma-channel="1.4993467304816186" sigma-noise="0.15527535281058666" total="2.755310252070522">
        <stand>4.70750817409448e-08 2.3858552087032463e-05 1.0073496848468817 5.7417705054238506e-05 1.1109507067731198e-20 1.4654107571931212 1.4653511248736557 0.10073496848468814</stand>
        <channel-parameters>0.24148000893621452 0.7630388713983608 0.2363263593570328 0.10450567807955802 0.3653434278510625 1.1046568519248359 0.43241824495380593</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.306688774011627" sigma-channel="1.4770966670015162" sigma-noise="0.15443319089880647" total="2.7434425954026156">
        <stand>1.360321992575154e-07 2.3862940619424977e-05 1.0077727325246204 5.7428266443614296e-05 1.492750303674476e-20 1.46522412049081 1.4656634790399152 0.10077727325246207</stand>
        <channel-parameters>0.2710539062347347 0.7527440429343669 0.2653242817521266 0.40664719201608246 0.10883347384811805 1.1156863616135124 0.22217347642464289</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.306498624672247" sigma-channel="1.4883830149532549" sigma-noise="0.15308884479350324" total="2.749301020117026">
        <stand>8.538706914731201e-08 2.3862462950600628e-05 1.0077517226024124 5.742711689155556e-05 3.47351512970407e-21 1.4650704220361108 1.4655324597123025 0.10077517226024124</stand>
        <channel-parameters>0.24164899454120997 0.7459488144908947 0.23443145351105163 0.09746169605957626 0.390055975347383 1.1347329027967188 0.31021092116560434</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.306665789359831" sigma-channel="1.5998001184622157" sigma-noise="0.14934059247053816" total="2.8111154539424708">
        <stand>1.4274859325247218e-07 2.3861281667505513e-05 1.0074657569143193 5.742427402983901e-05 5.3968664825154144e-21 1.4656123418671947 1.4654522849394134 0.10074657569143192</stand>
        <channel-parameters>0.27285575721868177 0.7971873469841513 0.28962184199887336 0.39691355757077035 0.10775964350597089 1.0877530997429397 0.6427770673238865</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.9207654593848735" sigma-channel="4.262884318023072" sigma-noise="0.15527535281058666" total="8.129777837545882">
        <stand>4.70750817409448e-08 2.3858552087032463e-05 3.022522895507808 5.741770505423851e-05 2.230513434528977e-20 4.397247213216621 4.397068385344918 0.30225228955078076</stand>
        <channel-parameters>0.24148000893621455 2.289651244974765 0.23632635935703286 0.104505678079558 0.3653434278510624 3.3147357229292984 1.2975542271910319</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.921138580259282" sigma-channel="4.13224408802305" sigma-noise="0.15443319089880647" total="8.062347676738217">
        <stand>1.3603219925751542e-07 2.3862940619424977e-05 3.022844417250096 5.7428266443614296e-05 3.375912225233046e-20 4.396683531710732 4.397996010759967 0.30228444172500957</stand>
        <channel-parameters>0.27105390623473463 2.2587572415398656 0.2653242817521266 0.40664719201608246 0.10883347384811805 3.347824543495976 0.6666737540820307</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574965799625" sigma-channel="4.2125560202299255" sigma-noise="0.15308884479350324" total="8.103297000309693">
        <stand>8.538706914731205e-08 2.3862462950600628e-05 3.0227814371138146 5.742711689155557e-05 6.028414687916154e-22 4.396223172405209 4.397612986503839 0.3022781437113814</stand>
        <channel-parameters>0.24164899454120994 2.2383551789107323 0.23443145351105166 0.09746169605957626 0.39005597534738307 3.4049850731601365 0.9308470224018904</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.92149010641687" sigma-channel="4.519247964877824" sigma-noise="0.14934059247053816" total="8.2675830853907">
        <stand>1.4274859325247218e-07 2.3861281667505513e-05 3.0228711764875267 5.742427402983902e-05 1.6190599447546244e-20 4.397847095273499 4.397367231062089 0.30228711764875266</stand>
        <channel-parameters>0.2728557572186817 2.392110410364041 0.28962184199887336 0.39691355757077024 0.1077596435059709 3.264009265571939 1.9287741906139888</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016084726211" sigma-channel="4.262397669930396" sigma-noise="0.15527535281058666" total="8.12888472945016">
        <stand>4.70750817409448e-08 2.3858552087032463e-05 3.022285980797952 5.741770505423851e-05 1.1281747487385945e-20 4.396739742397992 4.3965608799829425 0.3022285980797952</stand>
        <channel-parameters>0.24148000893621455 2.2893839295849245 0.23632635935703286 0.104505678079558 0.3653434278510624 3.3143531393519026 1.2974044810262249</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.920602427422418" sigma-channel="4.131778126085701" sigma-noise="0.15443319089880647" total="8.061648593935146">
        <stand>1.3603219925751542e-07 2.3862940619424977e-05 3.023081301638992 5.7428266443614276e-05 2.273573539442664e-20 4.396177946591579 4.397493223939857 0.3023081301638991</stand>
        <channel-parameters>0.27105390623473463 2.258494685171484 0.2653242817521266 0.40664719201608246 0.10883347384811805 3.3474418141682585 0.6665970916779798</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.920035396055135" sigma-channel="4.212079382107765" sigma-noise="0.15308884479350324" total="8.102588401136607">
        <stand>8.538706914731205e-08 2.3862462950600628e-05 3.023018296688144 5.742711689155557e-05 4.3490705962823684e-20 4.3957172192567695 4.397105182820374 0.3023018296688143</stand>
        <channel-parameters>0.24164899454120994 2.2381008111917087 0.23443145351105166 0.09746169605957626 0.39005597534738307 3.404591890775147 0.9307398929493518</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920743737961503" sigma-channel="4.518737473074827" sigma-noise="0.14934059247053816" total="8.266679191166396">
        <stand>1.4274859325247218e-07 2.3861281667505513e-05 3.0226342293897583 5.742427402983902e-05 1.6190599447546244e-20 4.397342060437541 4.396862042940164 0.3022634229389756</stand>
        <channel-parameters>0.2728557572186817 2.391836225658248 0.28962184199887336 0.39691355757077024 0.1077596435059709 3.2636342824003792 1.928552696292824</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.841156225014183" sigma-channel="8.479911664833402" sigma-noise="0.15527535281058666" total="16.233010131328598">
        <stand>4.70750817409448e-08 2.3858552087032463e-05 6.044927320669437 5.741770505423851e-05 1.1540108116868067e-20 8.794240691023925 8.793883018008847 0.6044927320669436</stand>
        <channel-parameters>0.24148000893621455 4.57916883225461 0.2363263593570328 0.10450567807955802 0.36534342785106233 6.629280154069897 2.5950335812996603</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.842009081889962" sigma-channel="8.205771892461014" sigma-noise="0.15443319089880647" total="16.092226613637983">
        <stand>1.3603219925751545e-07 2.3862940619424977e-05 6.045807289684229 5.7428266443614296e-05 2.3424697073045627e-20 8.793114270861889 8.795740628109879 0.6045807289684229</stand>
        <channel-parameters>0.27105390623473463 4.517383204895539 0.2653242817521265 0.40664719201608246 0.10883347384811803 6.695457722328094 1.3333091769620358</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.840880144468414" sigma-channel="8.375769388637751" sigma-noise="0.15308884479350324" total="16.17859425968713">
        <stand>8.538706914731205e-08 2.3862462950600628e-05 6.045681317003022 5.742711689155557e-05 3.186447763612825e-20 8.7921933682362 8.79497207116595 0.604568131700302</stand>
        <channel-parameters>0.24164899454121 4.476583173961953 0.23443145351105163 0.09746169605957626 0.39005597534738307 6.809773555127778 1.8616404800775117</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607022187114" sigma-channel="8.983726614852218" sigma-noise="0.14934059247053816" total="16.50295172609032">
        <stand>1.427485932524722e-07 2.3861281667505513e-05 6.04562386643314 5.742427402983902e-05 1.0334425179284836e-20 8.795441673129018 8.794481868063215 0.6045623866433139</stand>
        <channel-parameters>0.2728557572186817 4.784083728375187 0.2896218419988734 0.39691355757077024 0.10775964350597088 6.527831039558098 3.8574376340673955</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840406861816534" sigma-channel="8.479422398898388" sigma-noise="0.15527535281058666" total="16.232115597011635">
        <stand>4.70750817409448e-08 2.3858552087032463e-05 6.044690431942084 5.7417705054238506e-05 1.1540108116868067e-20 8.793733220205299 8.793375512646872 0.6044690431942085</stand>
        <channel-parameters>0.24148000893621455 4.578901516864769 0.2363263593570328 0.10450567807955802 0.36534342785106233 6.628897570492503 2.594883835134854</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.841472917591885" sigma-channel="8.205302609380157" sigma-noise="0.15443319089880647" total="16.091526125584906">
        <stand>1.3603219925751545e-07 2.3862940619424977e-05 6.046044148093946 5.7428266443614296e-05 1.2401310215141802e-20 8.792608685742737 8.795237841289767 0.6046044148093944</stand>
        <channel-parameters>0.27105390623473463 4.517120648527159 0.2653242817521265 0.40664719201608246 0.10883347384811803 6.695074993000374 1.3332325145579846</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840340563263208" sigma-channel="8.375289955986306" sigma-noise="0.15308884479350324" total="16.177884439825693">
        <stand>8.538706914731205e-08 2.3862462950600628e-05 6.045918150600893 5.742711689155557e-05 2.0841090778224418e-20 8.791687415087758 8.794464267482482 0.6045918150600893</stand>
        <channel-parameters>0.24164899454121 4.476328806242928 0.23443145351105163 0.09746169605957626 0.39005597534738307 6.8093803727427895 1.8615333506249727</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841860665194444" sigma-channel="8.983213025162026" sigma-noise="0.14934059247053816" total="16.50204610170076">
        <stand>1.427485932524722e-07 2.3861281667505513e-05 6.045386945321427 5.742427402983902e-05 2.135781203718866e-20 8.794936638293061 8.79397667994129 0.6045386945321426</stand>
        <channel-parameters>0.2728557572186817 4.783809543669393 0.2896218419988734 0.39691355757077024 0.10775964350597088 6.527456056386536 3.8572161397462317</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.06834390679259" sigma-channel="14.116751660520848" sigma-noise="0.15527535281058666" total="27.045429900115536">
        <stand>4.70750817409448e-08 2.3858552087032463e-05 10.074799874076922 5.7417705054238506e-05 2.0094715626387183e-21 14.656898661433669 14.65630252822742 1.0074799874076916</stand>
        <channel-parameters>0.24148000893621452 7.631858948627738 0.23632635935703286 0.10450567807955803 0.3653434278510624 11.048672728924032 4.325006053444498</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.069836425811523" sigma-channel="13.65524571144877" sigma-noise="0.15443319089880647" total="26.80871011004057">
        <stand>1.3603219925751545e-07 2.386294061942497e-05 10.076424466402703 5.74282664436143e-05 5.454279955733663e-21 14.655021923063432 14.659400117909762 1.0076424466402703</stand>
        <channel-parameters>0.27105390623473463 7.528884489369775 0.2653242817521265 0.40664719201608246 0.10883347384811805 11.158968627437584 2.2221564074687095</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.067953724455506" sigma-channel="13.941934142558654" sigma-noise="0.15308884479350324" total="26.954247399314706">
        <stand>8.538706914731203e-08 2.386246295060063e-05 10.076214503660184 5.742711689155557e-05 0.0 14.653486962677517 14.65811751738209 1.0076214503660184</stand>
        <channel-parameters>0.24164899454120997 7.460887167363585 0.2344314535110516 0.09746169605957626 0.39005597534738307 11.349491531084634 3.1026984236450073</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.07076290415003" sigma-channel="14.95325204543551" sigma-noise="0.14934059247053816" total="27.49331101061467">
        <stand>1.427485932524722e-07 2.3861281667505516e-05 10.075960772884097 5.742427402983902e-05 4.306010491368681e-21 14.658901110269714 14.657301384064718 1.0075960772884096</stand>
        <channel-parameters>0.2728557572186817 7.97338148572338 0.28962184199887336 0.3969135575707703 0.10775964350597089 10.879593404872976 6.42898889200527</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.06759457076387" sigma-channel="14.116261830624806" sigma-noise="0.15527535281058666" total="27.04453508173287">
        <stand>4.70750817409448e-08 2.3858552087032463e-05 10.07456304694228 5.7417705054238506e-05 1.1482694643649817e-21 14.65639119061504 14.655795022865442 1.0074563046942278</stand>
        <channel-parameters>0.24148000893621452 7.631591633237897 0.23632635935703286 0.10450567807955803 0.3653434278510624 11.048290145346636 4.324856307279691</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.069300234344784" sigma-channel="13.654775710621152" sigma-noise="0.15443319089880647" total="26.80800929983726">
        <stand>1.3603219925751545e-07 2.3862940619424977e-05 10.07666126322759 5.742826644361428e-05 5.7413473218249085e-22 14.654516337944278 14.658897331089653 1.0076661263227589</stand>
        <channel-parameters>0.27105390623473463 7.52862193300139 0.2653242817521265 0.40664719201608246 0.10883347384811805 11.158585898109866 2.2220797450646588</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067414116082833" sigma-channel="13.941454107353692" sigma-noise="0.15308884479350324" total="26.95353729707303">
        <stand>8.538706914731203e-08 2.3862462950600635e-05 10.076451275679677 5.742711689155557e-05 4.880145223551172e-21 14.65298100952908 14.657609713698623 1.0076451275679676</stand>
        <channel-parameters>0.24164899454120997 7.460632799644555 0.2344314535110516 0.09746169605957626 0.39005597534738307 11.349098348699645 3.102591294192468</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.070016574330282" sigma-channel="14.95273778753295" sigma-noise="0.14934059247053816" total="27.492405036575995">
        <stand>1.427485932524722e-07 2.386128166750552e-05 10.075723913373515 5.742427402983902e-05 2.0094715626387183e-21 14.658396075433755 14.656796195942798 1.0075723913373518</stand>
        <channel-parameters>0.2728557572186817 7.973107301017585 0.28962184199887336 0.3969135575707703 0.10775964350597089 10.87921842170142 6.4287673976841075</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801712934924235" sigma-channel="1.3590923634324943" sigma-noise="0.15527535281058666" total="2.7452609846599962">
        <stand>1.2556212867104806e-08 5.702292340926166e-06 0.2409538269523837 1.3723068297270926e-05 1.845843163966708e-20 2.043056950437295 1.1968685597107926 0.024095382695238365</stand>
        <channel-parameters>0.24148000893621452 0.18243452464718515 0.05648297449085431 0.07946396013272207 0.4526969217604337 0.9022609208778763 0.8526564267976696</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836469774984175" sigma-channel="1.4971043706977742" sigma-noise="0.15443319089880647" total="2.411077983610752">
        <stand>1.3371789432598637e-07 3.326037992927283e-05 1.404449066890616 8.004403107969301e-05 1.492750303674476e-20 0.3504686798990224 1.1971197431462823 0.14044490668906154</stand>
        <channel-parameters>0.2710539062347347 1.0495468392257898 0.36981135545187516 0.1601439999818103 0.26043798116787964 0.9112665968326314 0.07524238871388356</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835023756707314" sigma-channel="1.4815042740299562" sigma-noise="0.15308884479350324" total="2.4012230857474544">
        <stand>6.409817884155249e-08 3.3258546785603224e-05 1.4043708408720634 8.003961945814282e-05 1.0822439701639952e-20 0.3503595140725696 1.197016862565028 0.14043708408720634</stand>
        <channel-parameters>0.24164899454120997 1.0400287350625532 0.3267411868068726 0.23324024441755478 0.15360378118149629 0.9268265674727405 0.10506419519491736</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.380436459129912" sigma-channel="1.6612652910161239" sigma-noise="0.14934059247053816" total="2.906644580207441">
        <stand>1.6687495304964913e-07 5.702637465886273e-06 0.24096924850842702 1.3723898870857006e-05 1.2745791054451298e-20 2.043316753060365 1.1969492645400313 0.024096924850842704</stand>
        <channel-parameters>0.27285575721868177 0.19058596524569082 0.06921708524026789 0.491812100502742 0.08195729674620783 0.8884528593111305 1.2673963326208293</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.3793223757939512" sigma-channel="1.3586909716875029" sigma-noise="0.15527535281058666" total="2.744326248770243">
        <stand>1.2556212867104806e-08 5.70229234092617e-06 0.24062362707922383 1.3723068297270926e-05 1.845843163966708e-20 2.0423500257659293 1.1964541833179372 0.024062362707922377</stand>
        <channel-parameters>0.24148000893621452 0.18236823887165976 0.05648297449085431 0.07946396013272207 0.4526969217604337 0.9019485426950139 0.8523613454819526</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.8834061245864469" sigma-channel="1.496657017349684" sigma-noise="0.15443319089880647" total="2.4106120526046864">
        <stand>1.3371789432598637e-07 3.326037992927283e-05 1.404505709777712 8.004403107969301e-05 7.57857846480888e-21 0.3503469923794387 1.1967092194267268 0.14045057097777117</stand>
        <channel-parameters>0.2710539062347347 1.0491818647624065 0.36981135545187516 0.1601439999818103 0.26043798116787964 0.9109540996451274 0.07521681397287852</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.883259197886568" sigma-channel="1.4810511587847337" sigma-noise="0.15308884479350324" total="2.400752785224287">
        <stand>6.409817884155249e-08 3.3258546785603224e-05 1.4044274662354164 8.003961945814282e-05 3.47351512970407e-21 0.3502393452141356 1.1966022425936957 0.14044274662354164</stand>
        <channel-parameters>0.24164899454120997 1.039673058345832 0.3267411868068726 0.23324024441755478 0.15360378118149629 0.9265055353997148 0.10502755178123158</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.3795894914182347" sigma-channel="1.660760377630712" sigma-noise="0.14934059247053816" total="2.9056623671954127">
        <stand>1.6687495304964913e-07 5.7026374658862735e-06 0.24063900654425352 1.3723898870857013e-05 1.2745791054451298e-20 2.0426109953616858 1.1965367801657547 0.024063900654425357</stand>
        <channel-parameters>0.27285575721868177 0.19052115914001722 0.06921708524026789 0.491812100502742 0.08195729674620783 0.888146686833646 1.266958867788163</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.139664953575357" sigma-channel="3.79985524002541" sigma-noise="0.15527535281058666" total="8.089364989271484">
        <stand>1.2556212867104806e-08 5.702292340926167e-06 0.7225312756194122 1.3723068297270926e-05 2.230513434528977e-20 6.128463926640521 3.5901913027395222 0.0722531275619412</stand>
        <channel-parameters>0.24148000893621455 0.5472372881660299 0.05648297449085431 0.07946396013272206 0.45269692176043375 2.706470384450766 2.557674199077292</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650700052205244" sigma-channel="4.211678713829047" sigma-noise="0.15443319089880647" total="7.04929062239345">
        <stand>1.3371789432598631e-07 3.326037992927283e-05 4.213403844479191 8.004403107969301e-05 1.7224041965474725e-20 1.0512843521774837 3.5909487057192906 0.42134038444791894</stand>
        <channel-parameters>0.27105390623473463 3.1482755432139853 0.36981135545187516 0.1601439999818103 0.2604379811678797 2.7334872933103895 0.22570159140064552</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.650263921514544" sigma-channel="4.219534718826568" sigma-noise="0.15308884479350324" total="7.053608425518951">
        <stand>6.409817884155248e-08 3.3258546785603224e-05 4.213169148899505 8.003961945814282e-05 1.868808553254008e-20 1.0509583733592747 3.5906359677237525 0.42131691488995043</stand>
        <channel-parameters>0.24164899454120994 3.1197305284709373 0.32674118680687253 0.23324024441755478 0.15360378118149634 2.780158670345195 0.3151559421710663</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.140462400458418" sigma-channel="4.71280059426246" sigma-noise="0.14934059247053816" total="8.556809881386897">
        <stand>1.6687495304964916e-07 5.702637465886271e-06 0.7225774981958445 1.3723898870857027e-05 2.7213986305450064e-20 6.129244501482417 3.5904353092458168 0.07225774981958447</stand>
        <channel-parameters>0.2728557572186817 0.571693089631399 0.06921708524026789 0.4918121005027419 0.0819572967462078 2.6650524054559055 3.8017515330298206</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.138816036972314" sigma-channel="3.7994245824548734" sigma-noise="0.15527535281058666" total="8.088413441626605">
        <stand>1.2556212867104806e-08 5.702292340926167e-06 0.7222010864754105 1.3723068297270926e-05 3.3328521203193596e-20 6.1277570019691545 3.589776926346667 0.07222010864754105</stand>
        <channel-parameters>0.24148000893621455 0.5471710023905049 0.05648297449085431 0.07946396013272206 0.45269692176043375 2.706158006267904 2.5573791177615743</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650459197905965" sigma-channel="4.211201702718563" sigma-noise="0.15443319089880647" total="7.048812562313673">
        <stand>1.3371789432598631e-07 3.3260379929272826e-05 4.213460485525794 8.004403107969299e-05 1.997988867995068e-20 1.0511626646579002 3.5905381819997353 0.4213460485525793</stand>
        <channel-parameters>0.27105390623473463 3.147910568750603 0.36981135545187516 0.1601439999818103 0.2604379811678797 2.7331747961228863 0.22567601665964063</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.650020742343442" sigma-channel="4.219057490280091" sigma-noise="0.15308884479350324" total="7.053128149239874">
        <stand>6.409817884155248e-08 3.3258546785603224e-05 4.213225772422934 8.003961945814282e-05 1.868808553254008e-20 1.0508382045008409 3.5902213477524194 0.42132257724229333</stand>
        <channel-parameters>0.24164899454120994 3.119374851754217 0.32674118680687253 0.23324024441755478 0.15360378118149634 2.77983763827217 0.31511929875738043</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.139615433842259" sigma-channel="4.712266698267435" sigma-noise="0.14934059247053816" total="8.55580905533301">
        <stand>1.6687495304964916e-07 5.702637465886271e-06 0.722247266962197 1.372389887085702e-05 2.7213986305450064e-20 6.1285387437837375 3.590022824871541 0.0722247266962197</stand>
        <channel-parameters>0.2728557572186817 0.5716282835257254 0.06921708524026789 0.4918121005027419 0.0819572967462078 2.6647462329784224 3.8013140681971547</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905445375962" sigma-channel="7.545466898493383" sigma-noise="0.15527535281058666" total="16.150706543970053">
        <stand>1.2556212867104807e-08 5.702292340926167e-06 1.4448974385608537 1.3723068297270936e-05 1.1540108116868067e-20 12.256574390945357 7.180175417282616 0.1444897438560854</stand>
        <channel-parameters>0.24148000893621455 1.0944414334442976 0.05648297449085431 0.07946396013272206 0.4526969217604337 5.412784579810101 5.115200857496725</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279674336595" sigma-channel="8.368860033988616" sigma-noise="0.15443319089880647" total="14.063448729117498">
        <stand>1.3371789432598631e-07 3.3260379929272826e-05 8.426836012587604 8.004403107969301e-05 1.7913003644093716e-20 2.102507860595176 7.181692149578805 0.8426836012587601</stand>
        <channel-parameters>0.27105390623473463 6.29636859919628 0.3698113554518752 0.16014399998181034 0.26043798116787964 5.466818338027029 0.4513903954307886</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300406250455747" sigma-channel="8.395499874603681" sigma-noise="0.15308884479350324" total="14.078602052910295">
        <stand>6.409817884155247e-08 3.3258546785603224e-05 8.426366612665683 8.00396194581428e-05 2.0841090778224418e-20 2.101856662289333 7.181064625461839 0.8426366612665682</stand>
        <channel-parameters>0.24164899454121 6.239283218583515 0.32674118680687264 0.23324024441755478 0.1536037811814963 5.560156824653879 0.6302935626352895</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.280501314132351" sigma-channel="9.373015166581789" sigma-noise="0.14934059247053816" total="17.08240128636684">
        <stand>1.6687495304964916e-07 5.70263746588627e-06 1.444989862666588 1.3723898870857027e-05 2.135781203718866e-20 12.258136124115493 7.180664376304497 0.1444989862666588</stand>
        <channel-parameters>0.2728557572186817 1.143353776209961 0.06921708524026787 0.49181210050274177 0.0819572967462078 5.329951724673071 7.603284333643311</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056532473476" sigma-channel="7.545033157083339" sigma-noise="0.15527535281058666" total="16.14975337648182">
        <stand>1.2556212867104807e-08 5.702292340926167e-06 1.4445672856287912 1.372306829727093e-05 1.1540108116868067e-20 12.25586746627399 7.179761040889759 0.1444567285628791</stand>
        <channel-parameters>0.24148000893621455 1.094375147668772 0.05648297449085431 0.07946396013272206 0.4526969217604337 5.412472201627237 5.114905776181007</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.301038815358938" sigma-channel="8.368379930034843" sigma-noise="0.15443319089880647" total="14.06296947910044">
        <stand>1.3371789432598631e-07 3.3260379929272826e-05 8.426892647422365 8.004403107969299e-05 2.066885035856967e-20 2.1023861730755917 7.181281625859248 0.8426892647422364</stand>
        <channel-parameters>0.27105390623473463 6.296003624732897 0.3698113554518752 0.16014399998181034 0.26043798116787964 5.466505840839524 0.4513648206897836</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.300163066607613" sigma-channel="8.395020182839458" sigma-noise="0.15308884479350324" total="14.078120804873242">
        <stand>6.409817884155247e-08 3.3258546785603224e-05 8.426423229979195 8.003961945814282e-05 1.8085244063748462e-20 2.1017364934308986 7.180650005490504 0.8426423229979191</stand>
        <channel-parameters>0.24164899454121 6.2389275418667935 0.32674118680687264 0.23324024441755478 0.1536037811814963 5.559835792580852 0.6302569192216041</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279654351217044" sigma-channel="9.37247829027155" sigma-noise="0.14934059247053816" total="17.081398663587322">
        <stand>1.6687495304964916e-07 5.702637465886271e-06 1.444659667649495 1.3723898870857035e-05 1.0334425179284836e-20 12.257430366416813 7.18025189193022 0.1444659667649495</stand>
        <channel-parameters>0.2728557572186817 1.1432889701042874 0.06921708524026787 0.49181210050274177 0.0819572967462078 5.329645552195586 7.6028468688106425</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.79789276636245" sigma-channel="12.556339740702757" sigma-noise="0.15527535281058666" total="26.907721535619253">
        <stand>1.2556212867104806e-08 5.70229234092617e-06 2.4080523037030432 1.3723068297270917e-05 1.435336830456227e-21 20.427388343351808 11.966820903340077 0.24080523037030413</stand>
        <channel-parameters>0.24148000893621452 1.8240469604819873 0.05648297449085431 0.07946396013272203 0.45269692176043375 9.021203506955882 8.52523640205597</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.835385841242022" sigma-channel="13.92857176409256" sigma-noise="0.15443319089880647" total="23.426496126958213">
        <stand>1.3371789432598631e-07 3.3260379929272826e-05 14.044745573286987 8.004403107969301e-05 4.593077857459927e-21 3.5041392051520983 11.969350074724822 1.404474557328698</stand>
        <channel-parameters>0.27105390623473463 10.493826007172672 0.3698113554518752 0.16014399998181034 0.2604379811678797 9.111259730982546 0.752308800804313</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.83392935979317" sigma-channel="13.97688486414595" sigma-noise="0.15308884479350324" total="23.45407516466321">
        <stand>6.409817884155249e-08 3.3258546785603224e-05 14.043963234241089 8.003961945814282e-05 2.2965389287299634e-21 3.5030543808627415 11.968302835779287 1.404396323424109</stand>
        <channel-parameters>0.24164899454120997 10.398686805400285 0.3267411868068726 0.2332402444175548 0.15360378118149629 9.26682103039879 1.0504770565875876</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.800553197617404" sigma-channel="15.602847364977244" sigma-noise="0.14934059247053816" total="28.459400573799034">
        <stand>1.6687495304964916e-07 5.702637465886274e-06 2.408206329845452 1.3723898870857011e-05 1.1482694643649817e-21 20.429991620959598 11.96763646571607 0.24082063298454506</stand>
        <channel-parameters>0.2728557572186817 1.9055680249813762 0.06921708524026789 0.4918121005027419 0.08195729674620782 8.883150816962624 12.671994734461293</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.797043862232517" sigma-channel="12.555905332790523" sigma-noise="0.15527535281058666" total="26.906768028550108">
        <stand>1.2556212867104806e-08 5.70229234092617e-06 2.4077222366130333 1.3723068297270915e-05 6.0284146879161544e-21 20.42668141868044 11.96640652694722 0.24077222366130321</stand>
        <channel-parameters>0.24148000893621452 1.823980674706462 0.05648297449085431 0.07946396013272203 0.45269692176043375 9.020891128773021 8.524941320740252</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.835144971174312" sigma-channel="13.928090992511263" sigma-noise="0.15443319089880647" total="23.42601661382655">
        <stand>1.3371789432598631e-07 3.326037992927282e-05 14.0448021933963 8.004403107969301e-05 8.612020982737364e-22 3.504017517632514 11.96893955100527 1.4044802193396293</stand>
        <channel-parameters>0.27105390623473463 10.493461032709291 0.3698113554518752 0.16014399998181034 0.2604379811678797 9.110947233795045 0.7522832260633081</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.833686164858168" sigma-channel="13.976404641941286" sigma-noise="0.15308884479350324" total="23.45359370045555">
        <stand>6.409817884155249e-08 3.3258546785603224e-05 14.044019836833707 8.003961945814285e-05 3.1577410270036996e-21 3.5029342120043094 11.967888215807951 1.4044019836833705</stand>
        <channel-parameters>0.24164899454120997 10.398331128683568 0.3267411868068726 0.2332402444175548 0.15360378118149629 9.266499998325761 1.050440413173902</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.79970624347534" sigma-channel="15.602309846382028" sigma-noise="0.14934059247053816" total="28.458397573138022">
        <stand>1.6687495304964916e-07 5.702637465886273e-06 2.4078762206813535 1.3723898870857006e-05 9.186155714919854e-21 20.429285863260915 11.967223981341794 0.2407876220681353</stand>
        <channel-parameters>0.2728557572186817 1.9055032188757033 0.06921708524026789 0.4918121005027419 0.08195729674620782 8.88284464448514 12.67155726962863</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.8834254172798317" sigma-channel="1.487582665352152" sigma-noise="0.15527535281058666" total="2.405057987638213">
        <stand>1.262608895451373e-07 3.3262565088609336e-05 1.404541327946002 8.004928985792154e-05 4.306010491368682e-22 0.3506033463307467 1.1966222809039142 0.14045413279460014</stand>
        <channel-parameters>0.24148000893621452 1.064164766921051 0.32947602526726144 0.15357975312308558 0.2342788508350921 0.9020752632788994 0.14620324216882175</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772925047984" sigma-channel="1.4971207512605915" sigma-noise="0.15443319089880647" total="2.4110337142283957">
        <stand>2.2337232109209148e-07 3.3264922943182206e-05 1.404640092380214 8.00549642424329e-05 9.013915295265107e-21 0.35027180492370136 1.1968413198860914 0.1404640092380214</stand>
        <channel-parameters>0.2710539062347347 1.049689867229129 0.3698618677471417 0.2608253921960358 0.1598379838379427 0.9110546566167542 0.07520007685097604</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.3801877762873382" sigma-channel="1.23926884033152" sigma-noise="0.15308884479350324" total="2.6878462201927595">
        <stand>9.436516733487971e-08 5.7119165831534375e-06 0.24136105418351647 1.3746229883085512e-05 1.926222026472257e-20 2.0430568401410105 1.1968186529536358 0.024136105418351633</stand>
        <channel-parameters>0.24164899454120997 0.1786200733776433 0.05611545252871038 0.4504708832954439 0.07954456707157997 0.9266730976766897 0.6118533832730043</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.380469535754125" sigma-channel="1.6631425983291264" sigma-noise="0.14934059247053816" total="2.9077450241707696">
        <stand>8.916655218471083e-09 5.705743258018284e-06 0.24109957987006617 1.3731373232919945e-05 1.842972490305796e-20 2.043450767009357 1.19675974019582 0.02410995798700661</stand>
        <channel-parameters>0.27285575721868177 0.1906890804655162 0.06925478251280644 0.0809435647161265 0.4982755052481445 0.8883121821324794 1.2674800255213816</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.8831826604225455" sigma-channel="1.4871274276477984" sigma-noise="0.15527535281058666" total="2.4045863165561236">
        <stand>1.262608895451373e-07 3.326256508860933e-05 1.4045979926298207 8.004928985792155e-05 1.794171038070284e-20 0.3504820064997678 1.196208515273575 0.14045979926298205</stand>
        <channel-parameters>0.24148000893621452 1.0637997323664903 0.32947602526726144 0.15357975312308558 0.2342788508350921 0.9017633455201544 0.1461527204534123</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.8833355783984624" sigma-channel="1.4966732916789858" sigma-noise="0.15443319089880647" total="2.410567039793307">
        <stand>2.2337232109209148e-07 3.3264922943182206e-05 1.404696703375132 8.00549642424329e-05 9.013915295265107e-21 0.35014928050848215 1.1964296126173775 0.14046967033751317</stand>
        <channel-parameters>0.2710539062347347 1.049325500763342 0.3698618677471417 0.2608253921960358 0.1598379838379427 0.9107412584927986 0.07517451670491859</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793394097265024" sigma-channel="1.2389149668010488" sigma-noise="0.15308884479350324" total="2.6869318033849527">
        <stand>9.436516733487971e-08 5.711916583153438e-06 0.2410308542768574 1.3746229883085519e-05 4.564371120850802e-21 2.0423505505318573 1.1964043730101122 0.024103085427685727</stand>
        <channel-parameters>0.24164899454120997 0.17855377544865159 0.05611545252871038 0.4504708832954439 0.07954456707157997 0.9263523288804957 0.611641783719438</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379622807202789" sigma-channel="1.6626374165887654" sigma-noise="0.14934059247053816" total="2.906762889566347">
        <stand>8.916655218471083e-09 5.705743258018284e-06 0.24076931610308114 1.373137323291994e-05 1.0965973384685576e-20 2.042746737294365 1.1963448120835778 0.024076931610308123</stand>
        <channel-parameters>0.27285575721868177 0.19062560393351058 0.06925478251280644 0.0809435647161265 0.4982755052481445 0.8880041957552357 1.2670425318589433</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.650033467305069" sigma-channel="4.2366653960226754" sigma-noise="0.15527535281058666" total="7.063732886704718">
        <stand>1.2626088954513727e-07 3.3262565088609336e-05 4.213680649442424 8.004928985792155e-05 1.2487430424969176e-20 1.0516886991612617 3.5894530770814024 0.4213680649442424</stand>
        <channel-parameters>0.24148000893621455 3.192129266208592 0.3294760252672615 0.1535797531230856 0.2342788508350921 2.7059138720779528 0.4385592047910558</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.6504901358930315" sigma-channel="4.2115967192047234" sigma-noise="0.15443319089880647" total="7.049073365449648">
        <stand>2.2337232109209156e-07 3.3264922943182206e-05 4.213976889055289 8.00549642424329e-05 1.8774205742367453e-20 1.0506928903558848 3.59011225238956 0.4213976889055288</stand>
        <channel-parameters>0.27105390623473463 3.1487052352215996 0.3698618677471417 0.2608253921960358 0.15983798383794273 2.732850571726307 0.22557467040687054</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.1397149531023265" sigma-channel="3.4136634059442654" sigma-noise="0.15308884479350324" total="7.915305657713805">
        <stand>9.436516733487974e-08 5.711916583153437e-06 0.7237529572793108 1.3746229883085532e-05 1.3693113362552408e-20 6.128464230813879 3.590041678917384 0.07237529572793104</stand>
        <channel-parameters>0.24164899454120994 0.535793922203938 0.05611545252871038 0.4504708832954439 0.07954456707157999 2.779698524233875 1.8353485502654465</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.140561869490305" sigma-channel="4.713463072861956" sigma-noise="0.14934059247053816" total="8.557257771261282">
        <stand>8.916655218471081e-09 5.705743258018284e-06 0.7229684704775963 1.3731373232919949e-05 2.1874533296152902e-20 6.129648271313079 3.5898642924752173 0.0722968470477596</stand>
        <channel-parameters>0.2728557572186817 0.572003764864543 0.06925478251280641 0.08094356471612649 0.4982755052481446 2.664628560020194 3.8020025829017063</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.649790709059664" sigma-channel="4.236185911557047" sigma-noise="0.15527535281058666" total="7.063251133057761">
        <stand>1.2626088954513727e-07 3.3262565088609336e-05 4.213737312285042 8.004928985792154e-05 1.2487430424969176e-20 1.0515673593302823 3.589039311451064 0.4213737312285042</stand>
        <channel-parameters>0.24148000893621455 3.1917642316540307 0.3294760252672615 0.1535797531230856 0.2342788508350921 2.705601954319208 0.4385086830756462</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.650248420399918" sigma-channel="4.211119580316663" sigma-noise="0.15443319089880647" total="7.048594536672495">
        <stand>2.2337232109209156e-07 3.3264922943182206e-05 4.21403349821075 8.00549642424329e-05 1.0506665598939583e-20 1.0505703659406658 3.589700545120847 0.4214033498210749</stand>
        <channel-parameters>0.27105390623473463 3.1483408687558136 0.3698618677471417 0.2608253921960358 0.15983798383794273 2.732537173602352 0.22554911026081323</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866587638766" sigma-channel="3.4132780370377156" sigma-noise="0.15308884479350324" total="7.914374220911557">
        <stand>9.436516733487974e-08 5.711916583153436e-06 0.7234227681018109 1.3746229883085524e-05 3.573988707836006e-20 6.127757941204725 3.5896273989738603 0.07234227681018106</stand>
        <channel-parameters>0.24164899454120994 0.5357276242749466 0.05611545252871038 0.4504708832954439 0.07954456707157999 2.7793777554376815 1.83513695071188</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.139715142035137" sigma-channel="4.712928364533594" sigma-noise="0.14934059247053816" total="8.556256698532986">
        <stand>8.916655218471081e-09 5.705743258018285e-06 0.7226382174418458 1.3731373232919956e-05 1.0851146438249078e-20 6.128944241598085 3.589449364362976 0.07226382174418455</stand>
        <channel-parameters>0.2728557572186817 0.5719402883325375 0.06925478251280641 0.08094356471612649 0.4982755052481446 2.6643205736429514 3.801565089239268</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945552508357" sigma-channel="8.429546300759116" sigma-noise="0.15527535281058666" total="14.0985861263279">
        <stand>1.262608895451373e-07 3.3262565088609336e-05 8.427389633413274 8.004928985792155e-05 2.0841090778224418e-20 2.1033167284070333 7.178699271347637 0.8427389633413273</stand>
        <channel-parameters>0.24148000893621455 6.384076015139904 0.32947602526726155 0.1535797531230856 0.2342788508350921 5.411671785276534 0.8770931487244069</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859411088704" sigma-channel="8.368669575199995" sigma-noise="0.15443319089880647" total="14.062997671141149">
        <stand>2.2337232109209156e-07 3.3264922943182206e-05 8.427982085792479 8.005496424243292e-05 1.5501637768927253e-20 2.1013245185041605 7.180018651144763 0.8427982085792478</stand>
        <channel-parameters>0.27105390623473463 6.297228287210307 0.36986186774714175 0.2608253921960358 0.15983798383794273 5.465544444390636 0.4511365607407124</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.279005719997562" sigma-channel="6.767375915748856" sigma-noise="0.15308884479350324" total="15.802240895872362">
        <stand>9.436516733487974e-08 5.711916583153436e-06 1.4473408018639002 1.3746229883085527e-05 1.6362839867200988e-20 12.25657531682318 7.179876217863006 0.14473408018638997</stand>
        <channel-parameters>0.24164899454121 1.07155469544338 0.05611545252871038 0.45047088329544377 0.07954456707157999 5.559236664069654 3.67059130075411</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700371775382" sigma-channel="9.373348680293953" sigma-noise="0.14934059247053816" total="17.082750691951027">
        <stand>8.916655218471081e-09 5.705743258018284e-06 1.4457717963278445 1.3731373232919957e-05 1.067890601859433e-20 12.258944527768662 7.179521120894315 0.14457717963278438</stand>
        <channel-parameters>0.2728557572186817 1.1439757914630833 0.06925478251280642 0.08094356471612649 0.4982755052481445 5.329103126851768 7.603786418972194</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299702789581913" sigma-channel="8.429064339265572" sigma-noise="0.15527535281058666" total="14.098103390298792">
        <stand>1.262608895451373e-07 3.3262565088609336e-05 8.427446290041662 8.004928985792154e-05 1.6707320706510482e-20 2.1031953885760544 7.178285505717297 0.842744629004166</stand>
        <channel-parameters>0.24148000893621455 6.383710980585342 0.32947602526726155 0.1535797531230856 0.2342788508350921 5.411359867517788 0.8770426270089973</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.300617690919038" sigma-channel="8.368189341064102" sigma-noise="0.15443319089880647" total="14.062517649932476">
        <stand>2.2337232109209156e-07 3.3264922943182206e-05 8.428038688739598 8.00549642424329e-05 1.9635407840641187e-20 2.1012019940889406 7.179606943876049 0.8428038688739597</stand>
        <channel-parameters>0.27105390623473463 6.296863920744519 0.36986186774714175 0.2608253921960358 0.15983798383794273 5.465231046266682 0.4511110005946551</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278157358240794" sigma-channel="6.766987143710245" sigma-noise="0.15308884479350324" total="15.801307817526551">
        <stand>9.436516733487974e-08 5.711916583153434e-06 1.4470106488983425 1.3746229883085522e-05 5.339453009297165e-21 12.255869027214027 7.1794619379194815 0.14470106488983425</stand>
        <channel-parameters>0.24164899454121 1.071488397514389 0.05611545252871038 0.45047088329544377 0.07954456707157999 5.55891589527346 3.6703797012005435</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.279853648023261" sigma-channel="9.372810930684155" sigma-noise="0.14934059247053816" total="17.08174779007918">
        <stand>8.916655218471081e-09 5.705743258018283e-06 1.4454415795110398 1.373137323291995e-05 1.067890601859433e-20 12.25824049805367 7.179106192782071 0.14454415795110392</stand>
        <channel-parameters>0.2728557572186817 1.1439123149310777 0.06925478251280642 0.08094356471612649 0.4982755052481445 5.328795140474523 7.603348925309753</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.833161670195217" sigma-channel="14.033551851483526" sigma-noise="0.15527535281058666" total="23.487287338029855">
        <stand>1.262608895451373e-07 3.326256508860933e-05 14.045668281930476 8.004928985792155e-05 2.870673660912454e-21 3.5054874340680637 11.964360863702613 1.4045668281930475</stand>
        <channel-parameters>0.24148000893621452 10.640005013714989 0.3294760252672615 0.1535797531230856 0.2342788508350921 9.01934900287464 1.4618050739688748</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.834685115420257" sigma-channel="13.928244824771934" sigma-noise="0.15443319089880647" total="23.425738342820075">
        <stand>2.2337232109209156e-07 3.326492294318221e-05 14.046655684661749 8.005496424243289e-05 5.7413473218249085e-22 3.5021666893685266 11.966560516151702 1.4046655684661749</stand>
        <channel-parameters>0.27105390623473463 10.49525902319525 0.3698618677471417 0.2608253921960358 0.15983798383794273 9.109136274609742 0.751885747852502</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798060074440002" sigma-channel="11.25746861984837" sigma-noise="0.15308884479350324" total="26.326824708420997">
        <stand>9.436516733487971e-08 5.711916583153438e-06 2.4121245758636167 1.3746229883085512e-05 5.167212589642418e-21 20.427390098168917 11.966322269790503 0.24121245758636167</stand>
        <channel-parameters>0.24164899454120997 1.78590239309597 0.05611545252871038 0.4504708832954439 0.07954456707157997 9.265287517184026 6.117581634738994</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.80088504007419" sigma-channel="15.60304814570547" sigma-noise="0.14934059247053816" total="28.45978817104213">
        <stand>8.916655218471081e-09 5.705743258018286e-06 2.4095095453448074 1.3731373232919939e-05 6.889616786189891e-21 20.431339536376104 11.96573022545311 0.2409509545344807</stand>
        <channel-parameters>0.2728557572186817 1.9066051602611358 0.06925478251280642 0.0809435647161265 0.4982755052481445 8.881735882627197 12.672831533732841</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.832918896172405" sigma-channel="14.03306935657122" sigma-noise="0.15527535281058666" total="23.486804383554105">
        <stand>1.262608895451373e-07 3.326256508860933e-05 14.04572492382775 8.004928985792154e-05 2.2965389287299634e-21 3.505366094237082 11.963947098072275 1.4045724923827747</stand>
        <channel-parameters>0.24148000893621452 10.639639979160426 0.3294760252672615 0.1535797531230856 0.2342788508350921 9.019037085115897 1.4617545522534663</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.83444338416486" sigma-channel="13.92776392248546" sigma-noise="0.15443319089880647" total="23.425258057964918">
        <stand>2.2337232109209156e-07 3.3264922943182206e-05 14.046712272891712 8.005496424243289e-05 4.0189431252774365e-21 3.5020441649533094 11.966148808882988 1.4046712272891708</stand>
        <channel-parameters>0.27105390623473463 10.494894656729462 0.3698618677471417 0.2608253921960358 0.15983798383794273 9.108822876485789 0.7518601877064447</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.797211721470564" sigma-channel="11.257079110068512" sigma-noise="0.15308884479350324" total="26.32589128597999">
        <stand>9.436516733487971e-08 5.711916583153439e-06 2.411794508740121 1.3746229883085512e-05 3.73187575918619e-21 20.426683808559766 11.965907989846977 0.24117945087401207</stand>
        <channel-parameters>0.24164899454120997 1.7858360951669785 0.05611545252871038 0.4504708832954439 0.07954456707157997 9.264966748387831 6.117370035185429</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.800038325100523" sigma-channel="15.602509740546328" sigma-noise="0.14934059247053816" total="28.458784884331518">
        <stand>8.916655218471081e-09 5.705743258018286e-06 2.4091794143866663 1.3731373232919939e-05 4.593077857459927e-21 20.430635506661112 11.965315297340869 0.24091794143866657</stand>
        <channel-parameters>0.2728557572186817 1.9065416837291311 0.06925478251280642 0.0809435647161265 0.4982755052481445 8.881427896249955 12.672394040070406</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.380214335262437" sigma-channel="1.3692053610520034" sigma-noise="0.15527535281058666" total="2.7503188974576753">
        <stand>2.427517723417836e-08 5.706297360565531e-06 0.24112378677997112 1.3732706729458689e-05 4.018943125277436e-22 2.0432310958517017 1.1966222809039138 0.024112378677997103</stand>
        <channel-parameters>0.24148000893621452 0.18256279377651458 0.056522645452741355 0.4831647310675154 0.07451167327615961 0.9020752632788991 0.8527290398922728</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.3803701445494596" sigma-channel="1.1797991330397313" sigma-noise="0.15443319089880647" total="2.6611910171641013">
        <stand>1.7807618361979975e-07 5.71218193792023e-06 0.2413714484156367 1.3746868482681967e-05 2.0008595416559808e-20 2.04325478146577 1.1968413198860917 0.024137144841563672</stand>
        <channel-parameters>0.2710539062347347 0.18024793683765086 0.06351189461882327 0.08293869169032714 0.5029896275987513 0.9110546566167548 0.4382176575054732</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834535283779459" sigma-channel="1.4832029062144734" sigma-noise="0.15308884479350324" total="2.402233179556598">
        <stand>8.312502498954547e-08 3.326177133099999e-05 1.4045078412065601 8.004737961038717e-05 8.267540143427869e-21 0.35021935871225734 1.1968186529536353 0.14045078412065595</stand>
        <channel-parameters>0.24164899454120997 1.0401296391995245 0.3267728656350741 0.14314467766845698 0.25020661104856246 0.9266730976766894 0.10502226177657215</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.8836339596244103" sigma-channel="1.5490957601197315" sigma-noise="0.14934059247053816" total="2.443374138446815">
        <stand>1.0955908467199726e-07 3.3265778122389094e-05 1.4046761684269145 8.005702230644666e-05 1.0937266648076451e-20 0.3507088836243434 1.1967597401958205 0.14046761684269143</stand>
        <channel-parameters>0.27285575721868177 1.1117682586839222 0.4037710995404113 0.2545235109285691 0.15839015078649726 0.8883121821324798 0.21730038547101682</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.379365333696735" sigma-channel="1.3688072006300893" sigma-noise="0.15527535281058666" total="2.7493859276000174">
        <stand>2.427517723417836e-08 5.706297360565533e-06 0.24079355879137906 1.373270672945868e-05 1.4295954831344022e-20 2.042523739306019 1.1962085152735749 0.024079355879137895</stand>
        <channel-parameters>0.24148000893621452 0.18249618989819666 0.056522645452741355 0.4831647310675154 0.07451167327615961 0.9017633455201541 0.8524339334393919</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.37952581334171" sigma-channel="1.1794923606067218" sigma-noise="0.15443319089880647" total="2.6602997830207653">
        <stand>1.7807618361979975e-07 5.712181937920234e-06 0.24104121625367364 1.3746868482681958e-05 5.31074627268804e-21 2.0425516888386794 1.196429612617378 0.02410412162536737</stand>
        <channel-parameters>0.2710539062347347 0.180190525411094 0.06351189461882327 0.08293869169032714 0.5029896275987513 0.910741258492799 0.4380668789879338</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832106446955397" sigma-channel="1.482750364237509" sigma-noise="0.15308884479350324" total="2.401763345823494">
        <stand>8.312502498954547e-08 3.3261771330999986e-05 1.4045644439334481 8.004737961038719e-05 1.194200242939581e-20 0.3500994302897931 1.1964043730101122 0.14045644439334476</stand>
        <channel-parameters>0.24164899454120997 1.0397737893821533 0.3267728656350741 0.14314467766845698 0.25020661104856246 0.9263523288804957 0.10498563283933769</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833905924220113" sigma-channel="1.5486319618484845" sigma-noise="0.14934059247053816" total="2.442892484216584">
        <stand>1.0955908467199726e-07 3.326577812238911e-05 1.4047328502233003 8.005702230644666e-05 1.4611728934044395e-20 0.35058819490571963 1.1963448120835782 0.14047328502233</stand>
        <channel-parameters>0.27285575721868177 1.1113828913789525 0.4037710995404113 0.2545235109285691 0.15839015078649726 0.888004195755236 0.21722464817997506</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.139793995020337" sigma-channel="3.803311530301497" sigma-noise="0.15527535281058666" total="8.091102973207253">
        <stand>2.427517723417836e-08 5.706297360565533e-06 0.7230411269862852 1.3732706729458699e-05 2.0841090778224418e-20 6.1289859310094235 3.589453077081401 0.07230411269862852</stand>
        <channel-parameters>0.24148000893621455 0.5476217774512258 0.056522645452741355 0.4831647310675153 0.07451167327615962 2.7059138720779523 2.5578920132239373</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.1402660932113795" sigma-channel="3.1346628878500002" sigma-noise="0.15443319089880647" total="7.799574405874938">
        <stand>1.7807618361979975e-07 5.712181937920233e-06 0.7237841077198434 1.3746868482681974e-05 1.5932238818064124e-20 6.129061251770219 3.5901122523895608 0.07237841077198431</stand>
        <channel-parameters>0.27105390623473463 0.5406863990863956 0.06351189461882327 0.08293869169032715 0.5029896275987512 2.7328505717263076 1.31450219399888</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.6501176737712395" sigma-channel="4.220052454454587" sigma-noise="0.15308884479350324" total="7.053801006564512">
        <stand>8.312502498954547e-08 3.326177133099999e-05 4.2135801272661615 8.004737961038717e-05 1.3779233572379782e-20 1.0505381477143076 3.5900416789173826 0.4213580127266161</stand>
        <channel-parameters>0.24164899454120994 3.1200330677812023 0.326772865635074 0.143144677668457 0.25020661104856246 2.7796985242338743 0.31503015639248205</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.650658483905572" sigma-channel="4.355933909654506" sigma-noise="0.14934059247053816" total="7.1362738273956">
        <stand>1.0955908467199725e-07 3.32657781223891e-05 4.214085187998007 8.005702230644666e-05 1.9032566371849573e-20 1.0520059621544064 3.5898642924752187 0.4214085187998007</stand>
        <channel-parameters>0.2728557572186817 3.334919408746796 0.40377109954041124 0.2545235109285691 0.1583901507864972 2.664628560020195 0.6518254191220088</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.138944994550911" sigma-channel="3.8028815511154184" sigma-noise="0.15527535281058666" total="8.090151677331395">
        <stand>2.427517723417836e-08 5.706297360565532e-06 0.7227109097277651 1.3732706729458689e-05 2.0841090778224418e-20 6.12827857446374 3.589039311451063 0.07227109097277651</stand>
        <channel-parameters>0.24148000893621455 0.5475551735729082 0.056522645452741355 0.4831647310675153 0.07451167327615962 2.705601954319207 2.5575969067710562</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.1394217631009775" sigma-channel="3.13431653214685" sigma-noise="0.15443319089880647" total="7.798662247179327">
        <stand>1.7807618361979975e-07 5.712181937920233e-06 0.7234538862880877 1.3746868482681974e-05 1.5932238818064124e-20 6.128358159143127 3.589700545120848 0.07234538862880877</stand>
        <channel-parameters>0.27105390623473463 0.5406289876598389 0.06351189461882327 0.08293869169032715 0.5029896275987512 2.7325371736023527 1.314351415481341</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874788702283" sigma-channel="4.219575341580998" sigma-noise="0.15308884479350324" total="7.053321018193647">
        <stand>8.312502498954547e-08 3.326177133099999e-05 4.213636728153862 8.004737961038717e-05 1.3779233572379782e-20 1.0504182192918432 3.589627398973859 0.4213636728153861</stand>
        <channel-parameters>0.24164899454120994 3.1196772179638312 0.326772865635074 0.143144677668457 0.25020661104856246 2.7793777554376806 0.31499352745524734</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415115314648" sigma-channel="4.3554391354938335" sigma-noise="0.14934059247053816" total="7.135779120105034">
        <stand>1.0955908467199725e-07 3.3265778122389094e-05 4.214141867952637 8.005702230644666e-05 1.9032566371849573e-20 1.0518852734357826 3.589449364362976 0.4214141867952636</stand>
        <channel-parameters>0.2728557572186817 3.334534041441827 0.40377109954041124 0.2545235109285691 0.1583901507864972 2.6643205736429523 0.6517496818309668</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.27916348633179" sigma-channel="7.546914673353224" sigma-noise="0.15527535281058666" total="16.151611108228668">
        <stand>2.4275177234178356e-08 5.706297360565528e-06 1.4459171272357993 1.3732706729458695e-05 8.612020982737363e-21 12.257618183746004 7.178699271347633 0.14459171272357993</stand>
        <channel-parameters>0.24148000893621455 1.095210252963293 0.05652264545274135 0.48316473106751523 0.07451167327615962 5.411671785276531 5.115636473221435</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280110017886436" sigma-channel="6.1879019201351" sigma-noise="0.15443319089880647" total="15.56391730595493">
        <stand>1.780761836197998e-07 5.71218193792023e-06 1.447403086616069 1.3746868482681975e-05 2.0841090778224418e-20 12.25777095722689 7.180018651144765 0.1447403086616069</stand>
        <channel-parameters>0.27105390623473463 1.0813440924595132 0.06351189461882327 0.08293869169032715 0.5029896275987513 5.465544444390638 2.6289289987389903</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113902025847" sigma-channel="8.395626157557837" sigma-noise="0.15308884479350324" total="14.078442704029001">
        <stand>8.312502498954547e-08 3.3261771330999986e-05 8.427188558079893 8.004737961038717e-05 1.6535080286855738e-20 2.1010163312173833 7.1798762178630025 0.842718855807989</stand>
        <channel-parameters>0.24164899454121 6.239888210653721 0.326772865635074 0.143144677668457 0.2502066110485625 5.559236664069651 0.6300419983163463</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195280520714" sigma-channel="8.655072355812019" sigma-noise="0.14934059247053816" total="14.235504728156446">
        <stand>1.0955908467199725e-07 3.32657781223891e-05 8.428198719081383 8.005702230644666e-05 1.8774205742367453e-20 2.103951579949501 7.179521120894318 0.842819871908138</stand>
        <channel-parameters>0.2728557572186817 6.669646133841109 0.4037710995404111 0.2545235109285691 0.15839015078649724 5.32910312685177 1.3036129695984968</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314489565783" sigma-channel="7.54648130438641" sigma-noise="0.15527535281058666" total="16.15065804156562">
        <stand>2.4275177234178356e-08 5.706297360565532e-06 1.4455869461923014 1.3732706729458689e-05 3.0658794698545013e-20 12.25691082720032 7.1782855057172945 0.14455869461923013</stand>
        <channel-parameters>0.24148000893621455 1.0951436490849749 0.05652264545274135 0.48316473106751523 0.07451167327615962 5.4113598675177865 5.115341366768554</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.279265691483062" sigma-channel="6.187551016327991" sigma-noise="0.15443319089880647" total="15.56300311244838">
        <stand>1.780761836197998e-07 5.712181937920233e-06 1.4470729013997932 1.3746868482681975e-05 3.186447763612825e-20 12.2570678645998 7.179606943876051 0.14470729013997932</stand>
        <channel-parameters>0.27105390623473463 1.0812866810329558 0.06351189461882327 0.08293869169032715 0.5029896275987513 5.465231046266683 2.628778220221451</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.299871012281148" sigma-channel="8.39514653042636" sigma-noise="0.15308884479350324" total="14.077961725900584">
        <stand>8.312502498954547e-08 3.3261771330999986e-05 8.427245152760154 8.004737961038717e-05 1.6535080286855738e-20 2.100896402794919 7.179461937919478 0.8427245152760154</stand>
        <channel-parameters>0.24164899454121 6.239532360836345 0.326772865635074 0.143144677668457 0.2502066110485625 5.558915895273457 0.6300053693791121</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300951907247406" sigma-channel="8.65457434884974" sigma-noise="0.14934059247053816" total="14.235008738397251">
        <stand>1.0955908467199725e-07 3.32657781223891e-05 8.428255392819905 8.005702230644664e-05 1.8774205742367453e-20 2.1038308912308774 7.179106192782074 0.8428255392819902</stand>
        <channel-parameters>0.2728557572186817 6.669260766536138 0.4037710995404111 0.2545235109285691 0.15839015078649724 5.328795140474525 1.3035372323074543</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.79832280666444" sigma-channel="12.556791878651955" sigma-noise="0.15527535281058666" total="26.90831286292723">
        <stand>2.427517723417836e-08 5.706297360565533e-06 2.4097517754538185 1.3732706729458682e-05 5.7413473218249085e-22 20.429127854061445 11.96436086370261 0.24097517754538197</stand>
        <channel-parameters>0.24148000893621452 1.8253282203127148 0.05652264545274135 0.48316473106751523 0.07451167327615964 9.019349002874637 8.525962419884763</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.799901916036962" sigma-channel="10.283932661623371" sigma-noise="0.15443319089880647" total="25.927175932064696">
        <stand>1.7807618361979975e-07 5.712181937920233e-06 2.4122283730294662 1.3746868482681958e-05 7.176684152281136e-21 20.42938389783579 11.966560516151707 0.24122283730294664</stand>
        <channel-parameters>0.27105390623473463 1.8022210169570025 0.06351189461882327 0.08293869169032715 0.5029896275987513 9.109136274609742 4.381498071725805</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.833442210445188" sigma-channel="13.976770017643233" sigma-noise="0.15308884479350324" total="23.453615538220745">
        <stand>8.312502498954547e-08 3.326177133099999e-05 14.045333135717415 8.004737961038719e-05 2.8706736609124542e-22 3.501653909221485 11.966322269790503 1.4045333135717413</stand>
        <channel-parameters>0.24164899454120997 10.399695067817076 0.3267728656350741 0.14314467766845698 0.25020661104856246 9.265287517184024 1.0500577875481667</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.835244346762565" sigma-channel="14.404768570505546" sigma-noise="0.14934059247053816" total="23.71257239914377">
        <stand>1.0955908467199725e-07 3.326577812238911e-05 14.047016763749598 8.005702230644664e-05 2.0094715626387183e-21 3.506545737009627 11.965730225453111 1.4047016763749591</stand>
        <channel-parameters>0.2728557572186817 11.115948433966857 0.40377109954041124 0.2545235109285691 0.1583901507864972 8.881735882627199 2.1726630369004805</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.79747381867777" sigma-channel="12.556357776099409" sigma-noise="0.15527535281058666" total="26.907359424277523">
        <stand>2.427517723417836e-08 5.706297360565533e-06 2.4094216802596824 1.3732706729458682e-05 4.880145223551172e-21 20.428420497515766 11.963947098072273 0.24094216802596832</stand>
        <channel-parameters>0.24148000893621452 1.8252616164343973 0.05652264545274135 0.48316473106751523 0.07451167327615964 9.019037085115894 8.525667313431883</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.799057598421467" sigma-channel="10.283580764154436" sigma-noise="0.15443319089880647" total="25.92626131003699">
        <stand>1.7807618361979975e-07 5.712181937920233e-06 2.411898273663637 1.3746868482681958e-05 1.7224041965474727e-21 20.428680805208703 11.966148808882991 0.24118982736636374</stand>
        <channel-parameters>0.27105390623473463 1.8021636055304462 0.06351189461882327 0.08293869169032715 0.5029896275987513 9.108822876485789 4.381347293208266</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.833199309616685" sigma-channel="13.976289848973684" sigma-noise="0.15308884479350324" total="23.453134340055094">
        <stand>8.312502498954547e-08 3.326177133099999e-05 14.04538971568267 8.004737961038719e-05 1.435336830456227e-21 3.5015339807990205 11.965907989846976 1.4045389715682666</stand>
        <channel-parameters>0.24164899454120997 10.399339217999705 0.3267728656350741 0.14314467766845698 0.25020661104856246 9.26496674838783 1.0500211586109327</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.835000962389696" sigma-channel="14.40426986564061" sigma-noise="0.14934059247053816" total="23.712076126479992">
        <stand>1.0955908467199725e-07 3.32657781223891e-05 14.047073422752549 8.005702230644664e-05 0.0 3.5064250482910024 11.96531529734087 1.404707342275255</stand>
        <channel-parameters>0.2728557572186817 11.115563066661892 0.40377109954041124 0.2545235109285691 0.1583901507864972 8.881427896249956 2.1725872996094386</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="3.742315746007009e-08" sigma-stand="4.794384647190972e-07" bound="8.177254365607547e-12" sigma-canonical="9.307099365803273e-08" sigma-bias-instability="4.4832377596581516e-08" sigma-total="4.829820661758038e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="9.851167057953693e-08" sigma-stand="7.574024162936637e-06" bound="9.15880335835904e-06" sigma-canonical="7.614626561414818e-06" sigma-bias-instability="8.572297092866243e-08" sigma-total="7.575149833352026e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="9.299718432090587e-08" sigma-stand="6.068956178228692e-06" bound="8.635415459781317e-06" sigma-bias-instability="8.092437050737833e-08" sigma-total="6.070208095551078e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="1.0235897892037022e-07" sigma-stand="8.950845407969317e-06" bound="1.5372124318096315e-09" sigma-bias-instability="8.907082501237555e-08" sigma-total="8.951873797691712e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.936938165382517e-09" sigma-stand="8.291120909205579e-08" bound="2.407005160954254e-13" sigma-canonical="1.6423372103600865e-08" sigma-bias-instability="7.037449130159633e-09" sigma-total="8.342086979974349e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.2210777390825194e-09" sigma-stand="1.0028506567150751e-07" bound="1.1495157318865132e-13" sigma-canonical="1.6423319630713418e-08" sigma-bias-instability="7.307919796245426e-09" sigma-total="1.0074324740012426e-07"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.840137371476357e-09" sigma-stand="9.395541634981644e-08" bound="1.3470720938201757e-13" sigma-canonical="1.6423334859491377e-08" sigma-bias-instability="6.8695991046729816e-09" sigma-total="9.438706933602711e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.25368414281039e-07" sigma-stand="1.0963063180969618e-05" bound="1.8827830694365723e-09" sigma-canonical="1.0924717119305137e-05" sigma-bias-instability="1.0909319542150829e-07" sigma-total="1.0964322727579588e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="9.29982760331696e-08" sigma-stand="6.068911665335769e-06" bound="8.63541544458183e-06" sigma-canonical="6.927023918217352e-06" sigma-bias-instability="8.0925320494497e-08" sigma-total="6.07016362122891e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="3.772250257017449e-08" sigma-stand="5.396155691931007e-07" bound="9.095871255894592e-12" sigma-canonical="8.280302006105049e-08" sigma-bias-instability="3.53180890613916e-08" sigma-total="5.420842343498834e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="9.177595388144725e-08" sigma-stand="7.470742393609545e-06" bound="9.635898715493597e-06" sigma-canonical="7.417402164004124e-06" sigma-bias-instability="6.241425535898263e-08" sigma-total="7.4715667886098535e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="1.0827260447370471e-07" sigma-stand="3.116560782483025e-06" bound="9.084260432110584e-06" sigma-bias-instability="7.363316523486847e-08" sigma-total="3.1193101658561037e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="9.564346579903067e-08" sigma-stand="9.039577904273004e-06" bound="1.8343748222655295e-09" sigma-bias-instability="6.504444186714288e-08" sigma-total="9.040317867165323e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.947314854971518e-09" sigma-stand="9.328996295089057e-08" bound="4.685498732753063e-13" sigma-canonical="1.4611509247106987e-08" sigma-bias-instability="5.476475916776636e-09" sigma-total="9.363962585267914e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.114420185717807e-09" sigma-stand="1.047269519571724e-07" bound="2.1243957928291092e-13" sigma-canonical="1.4611416080242417e-08" sigma-bias-instability="5.635604475720385e-09" sigma-total="1.0505655923479585e-07"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.08565043240136e-09" sigma-stand="1.0454252907297525e-07" bound="3.1819791407752734e-13" sigma-canonical="1.4611455729289553e-08" sigma-bias-instability="5.6048345173479906e-09" sigma-total="1.0486939351462904e-07"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.1713204894253376e-07" sigma-stand="1.1070530436295567e-05" bound="2.246504679269545e-09" sigma-canonical="1.111412310079931e-05" sigma-bias-instability="7.96582253118125e-08" sigma-total="1.1071436649807277e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.0827237299144369e-07" sigma-stand="3.1164985500341157e-06" bound="9.084260411527069e-06" sigma-canonical="2.779174317470141e-06" sigma-bias-instability="7.363300781026818e-08" sigma-total="3.1192479765092626e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="3.724297807754901e-08" sigma-stand="4.807731281270496e-07" bound="9.672934547039462e-12" sigma-canonical="7.971717386453878e-08" sigma-bias-instability="3.255563784791266e-08" sigma-total="4.833111934363176e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="9.193004107615352e-08" sigma-stand="7.403437409621582e-06" bound="9.1073503340282e-06" sigma-canonical="7.41078401497305e-06" sigma-bias-instability="5.8371042153908256e-08" sigma-total="7.404238231526503e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="9.862007001454395e-08" sigma-stand="4.3539213077222085e-06" bound="8.585824727201545e-06" sigma-bias-instability="6.261888055404179e-08" sigma-total="4.355488238561664e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="1.0186455422407424e-07" sigma-stand="9.194900422785033e-06" bound="1.2306741633529092e-09" sigma-bias-instability="6.46789680010326e-08" sigma-total="9.195692118663028e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.83470145789369e-09" sigma-stand="8.237944997468453e-08" bound="2.0410581366899458e-13" sigma-canonical="1.4066951442744049e-08" sigma-bias-instability="5.022882628298399e-09" sigma-total="8.273842438149252e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.883784663113606e-09" sigma-stand="9.360377194565741e-08" bound="1.334829693187041e-13" sigma-canonical="1.4066906261448503e-08" sigma-bias-instability="5.079504831224598e-09" sigma-total="9.39259624052209e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.193188468783507e-09" sigma-stand="1.004491468665558e-07" bound="1.1227412722820723e-13" sigma-canonical="1.4066876263023964e-08" sigma-bias-instability="5.303870592739729e-09" sigma-total="1.0077955017211228e-07"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.2474920735578725e-07" sigma-stand="1.1260480809511194e-05" bound="1.5071447376633133e-09" sigma-canonical="1.1318926963884223e-05" sigma-bias-instability="7.920959407499067e-08" sigma-total="1.1261450376656609e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="9.861938499307427e-08" sigma-stand="4.354009563868454e-06" bound="8.585824717398374e-06" sigma-canonical="4.904083371770449e-06" sigma-bias-instability="6.261844559919653e-08" sigma-total="4.3555764411939365e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="3.7202517970151106e-08" sigma-stand="5.434345787226982e-07" bound="5.409065315355009e-12" sigma-canonical="7.851623209843502e-08" sigma-bias-instability="3.255276940816739e-08" sigma-total="5.456783406833894e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.0850580453124969e-07" sigma-stand="7.91218736186053e-06" bound="9.292369240074048e-06" sigma-canonical="7.767855015602038e-06" sigma-bias-instability="6.896468604613559e-08" sigma-total="7.91323186104918e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="8.843402896241337e-08" sigma-stand="9.021076689618884e-06" bound="8.761481087518321e-06" sigma-bias-instability="5.620736214797368e-08" sigma-total="9.021685235310716e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="9.432573735719594e-08" sigma-stand="8.813454707602334e-06" bound="1.2093252502225113e-09" sigma-bias-instability="5.995204493756553e-08" sigma-total="8.814163345172245e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.259100055172995e-09" sigma-stand="1.0188933221213615e-07" bound="9.351973015101976e-14" sigma-canonical="1.3855049899220086e-08" sigma-bias-instability="5.358681249909978e-09" sigma-total="1.0222195369329352e-07"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.764377326305484e-09" sigma-stand="1.0224947934172043e-07" bound="3.3122048203225573e-13" sigma-canonical="1.3854957596900417e-08" sigma-bias-instability="4.959409159334824e-09" sigma-total="1.0253184778800503e-07"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.8635712571445064e-09" sigma-stand="1.0359200283229823e-07" bound="2.0005762553327139e-13" sigma-canonical="1.3854956313245423e-08" sigma-bias-instability="5.08297250187199e-09" sigma-total="1.038822464531321e-07"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.1553185219123731e-07" sigma-stand="1.0794930520349974e-05" bound="1.4812081350654159e-09" sigma-canonical="1.0748405546372644e-05" sigma-bias-instability="7.343033819137092e-08" sigma-total="1.0795798468043991e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="8.843436266126165e-08" sigma-stand="9.021062667103268e-06" bound="8.761481078247318e-06" sigma-canonical="9.28825697391322e-06" sigma-bias-instability="5.620757424203014e-08" sigma-total="9.021671218333428e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9566348202774518e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333318795446152" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941693411636755" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0034458915176110282" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088790609633586" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170295050604" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
