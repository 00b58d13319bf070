<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1" simulated="true" seal="5f3409b11e8f52553afadcb47262c3fbc9547c4ee2ea5dd6e883a7550a4008fa">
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.034188230333212" noise-sigma="3.539110142564428" condition-number="13.982117481119005" rank="23" n-samples="49440" dof="49417" bias-instability="0.16690620302477163" bias-instability-data="0.16690620302477163" quantisation-floor="1.2180032544837293e-108" adequacy-chi2="21.703858452471344" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>-0.2231973094926749 -0.004415778795907875 0.004924018659066882 -0.0015943398958807834 288689.56219812075 -408210.1300313988 41.958053887800396 2.874751835515857 -8.130941887394236 -0.03528046781087775 5.721581215288428 0.014992112470367237 0.016744123433462498 2.53444346711649 -10.583154293614161 -0.50361467729942 13.845351066831626 0.5621554144107636 0.19821583928722725 -6.498352703812929 0.0056562179944078346 -0.4889698179545386 0.055240222134952686</coefficients>
      <covariance>
        <row>0.05814418676487903 0.0007374323888075321 -0.00012534849006666578 0.0023867048860527432 0.00012916007308595373 0.0003530111407819578 5.421994057695926e-05 -0.016866826743622516 -0.008548735127189332 0.01820367291653993 -0.018948541321568636 0.0013106861521079273 -0.02294315007723539 -2.0200873081627672e-05 6.469374784714977e-05 6.0892899774519194e-05 3.815303774882178e-05 -7.477030888463401e-05 -2.7056660945147015e-05 -2.160730963969745e-05 3.0109936005060756e-06 5.7699038222953276e-05 -5.171303114099172e-06</row>
        <row>0.0007374323888075321 0.00120340568187036 0.0001033784534185065 -0.00019934852883810432 5.2024371074131467e-05 -1.8472612146184063e-05 3.5911672220808806e-06 -0.0017959406094730389 -0.0003270455591231528 0.004210639535367793 0.0010953378265945422 -0.003548393723569146 0.00028530691699287853 -2.1097818697606456e-06 6.663213338517606e-06 5.584750020072434e-06 2.930872196430171e-06 -7.3777747254190175e-06 -2.5411570686590226e-06 -2.335709424235404e-06 1.0981125940454523e-06 5.08828885385718e-06 -3.1041843745900603e-07</row>
        <row>-0.00012534849006666578 0.0001033784534185065 0.002147044422950464 1.3893067489246331e-05 -9.634891639422853e-06 6.897861509172224e-05 5.3926916300894835e-06 2.1424601366484997e-05 0.008800986018382119 -0.0005960363072368761 0.0004545175427846125 0.003378156225470607 0.001042270749187966 -1.8286032866034697e-06 5.355854271337776e-06 5.935407818002365e-06 3.5961013009600024e-06 -6.927021600373255e-06 -2.7195916537202235e-06 -2.7219648007069017e-06 -1.735207993875079e-07 5.044843040972e-06 -5.104741507136097e-07</row>
        <row>0.0023867048860527432 -0.00019934852883810432 1.3893067489246331e-05 0.0031396985216016983 5.986532131901341e-06 7.694014707960574e-06 8.829011697411402e-06 -0.0007033060067147218 -0.0013573384441909484 0.010904744072795215 -0.0005054495099784227 0.005628642913253804 0.0002624513217588393 -5.372691534823343e-07 2.0701859660411105e-06 2.4836491144360643e-06 1.743755272514974e-06 -3.4256672729760733e-06 -1.6688710966536583e-06 -8.067748480275806e-07 -1.438984583732065e-06 2.8287202218498753e-06 -1.0522825650230313e-06</row>
        <row>0.00012916007308595373 5.2024371074131467e-05 -9.634891639422853e-06 5.986532131901341e-06 8.772494706521721 -1.6604895606840664 0.6121150582427903 1.0127316467628251e-05 -0.0002667950062341665 8.65306128929912e-05 0.0001856622380347149 -0.00015145543931491088 4.811494813166538e-05 -0.4357777554074749 1.0765419847687172 1.0710917613807716 0.590039818165615 -1.263025281358902 -0.5303842602751033 -0.4046032648408955 0.0856229508127092 0.9519238145938386 -0.05201314211551059</row>
        <row>0.00035301114078195773 -1.8472612146184063e-05 6.897861509172224e-05 7.694014707960574e-06 -1.6604895606840664 14.781384582079257 1.1033354354137768 -0.00022364843014216316 0.0003813787946523248 0.0001158626169674268 -0.00017138500236563598 -0.00018956172620453245 8.466848749220928e-05 -0.4054772011294111 1.1328532705652141 1.2360673249894112 0.8239656483235359 -1.4900871183805506 -0.502481946909896 -0.6189900354194696 0.04662358278788367 0.9767724263878856 -0.1034573268124866</row>
        <row>5.421994057695926e-05 3.59116722208088e-06 5.3926916300894835e-06 8.829011697411404e-06 0.6121150582427903 1.1033354354137768 20.03115270333888 -2.0555267871733542e-05 -7.070600437907795e-06 0.0003901240874564552 8.753045231245945e-06 -0.0005110915092372467 1.7519429318441643e-05 -0.05689362546381023 0.3070625887157543 0.09581508412893124 0.23859067629818512 -0.3775958013447785 -0.09144361873603302 -0.10371020990353527 -0.22460213780614838 0.2818975941491433 -0.25890470352439693</row>
        <row>-0.016866826743622516 -0.0017959406094730389 2.1424601366484997e-05 -0.0007033060067147218 1.012731646762825e-05 -0.00022364843014216316 -2.0555267871733545e-05 0.08469959128307074 0.023030129099219164 -0.05050226209595289 -0.013287945246104774 0.023175744407088767 -0.009610285046001655 1.0104433805814753e-05 -3.56616693535729e-05 -2.1344853477845442e-05 -1.205790302587341e-05 3.3580629044218794e-05 8.061166751959378e-06 1.1151998855922848e-05 -7.063716746318126e-06 -1.8935392029724734e-05 1.9633336882821942e-06</row>
        <row>-0.008548735127189332 -0.0003270455591231528 0.008800986018382119 -0.0013573384441909484 -0.0002667950062341665 0.0003813787946523248 -7.070600437907795e-06 0.023030129099219164 0.7963850976570398 0.2083314494034121 0.03487776377575283 -0.19886259237364895 -0.05607315951135099 -5.8966367069436e-07 -7.4843833585689764e-06 1.6324897881600882e-05 -3.479363980485932e-05 -2.0983573700921336e-05 -1.8681508282367363e-05 -1.74674273569867e-07 5.134944875550476e-06 1.3876271785343213e-05 6.15930665254092e-07</row>
        <row>0.01820367291653993 0.004210639535367793 -0.0005960363072368761 0.010904744072795215 8.65306128929912e-05 0.0001158626169674268 0.0003901240874564552 -0.05050226209595289 0.2083314494034121 1.1961538601478034 0.005853056929631466 -0.11174095040083401 -0.20916417084195477 -1.0047707770902904e-05 3.390799504441639e-05 5.601300143108764e-05 8.258174300131345e-06 -0.00011843942993274278 -3.587363712956341e-05 -1.149033950854995e-05 1.836091769394798e-06 5.872982949264635e-05 -4.040462680055679e-06</row>
        <row>-0.018948541321568636 0.0010953378265945422 0.0004545175427846125 -0.0005054495099784227 0.0001856622380347149 -0.00017138500236563598 8.753045231245945e-06 -0.013287945246104774 0.03487776377575283 0.005853056929631466 0.19270064052719052 -0.032421499180312056 -0.03677203523395331 -3.340978045907026e-06 1.1830383550995108e-05 4.315098958484882e-06 5.0037914322483735e-06 -8.400177114901134e-06 1.0815865839272752e-06 -1.5494957839110596e-05 3.785562806884972e-06 3.125939694262594e-06 -7.754467516008421e-07</row>
        <row>0.0013106861521079273 -0.003548393723569146 0.003378156225470607 0.005628642913253804 -0.00015145543931491088 -0.00018956172620453245 -0.0005110915092372467 0.023175744407088767 -0.19886259237364895 -0.11174095040083401 -0.032421499180312056 1.1602624168344677 -0.010288265513996194 1.6063883816687904e-05 -5.1806173585957706e-05 -0.00011249999209424238 -2.2668572542599323e-05 0.0001147835161165071 7.813149952003283e-05 1.954464761319024e-05 -5.0352795168187434e-05 -0.00010037283884045862 1.5121068227826407e-06</row>
        <row>-0.02294315007723539 0.00028530691699287853 0.001042270749187966 0.0002624513217588393 4.811494813166538e-05 8.466848749220928e-05 1.7519429318441643e-05 -0.009610285046001655 -0.05607315951135099 -0.20916417084195477 -0.03677203523395331 -0.010288265513996194 0.31542157527947956 -5.6550304196833874e-06 1.8758445218902407e-05 9.84343176990069e-06 1.383846888571147e-05 -2.766899597409003e-06 3.128362961641266e-07 -5.146065857705856e-06 2.843529317002065e-07 -6.494434552894358e-06 -1.782497903944831e-06</row>
        <row>-2.0200873081627672e-05 -2.109781869760646e-06 -1.8286032866034697e-06 -5.372691534823344e-07 -0.4357777554074749 -0.4054772011294111 -0.05689362546381023 1.0104433805814753e-05 -5.8966367069436e-07 -1.0047707770902904e-05 -3.3409780459070263e-06 1.6063883816687904e-05 -5.6550304196833874e-06 0.04801303654977232 -0.10184224934275518 -0.11411405239697574 -0.06168607588735997 0.1257867819138202 0.056946836140703304 0.038193581568247564 -0.0017950791626938976 -0.09640507384687737 0.004830962162485435</row>
        <row>6.469374784714977e-05 6.663213338517606e-06 5.355854271337776e-06 2.0701859660411105e-06 1.0765419847687172 1.1328532705652141 0.3070625887157543 -3.56616693535729e-05 -7.484383358568976e-06 3.390799504441639e-05 1.1830383550995108e-05 -5.1806173585957706e-05 1.8758445218902407e-05 -0.10184224934275518 0.6216130462888939 0.7479447598838486 0.3059708936426082 -0.7383359264708835 -0.550813254036081 -0.13143149127655132 -0.06782943680533574 0.4245631555932388 -0.029093965590974897</row>
        <row>6.0892899774519194e-05 5.584750020072434e-06 5.935407818002364e-06 2.4836491144360647e-06 1.0710917613807716 1.2360673249894112 0.09581508412893124 -2.1344853477845442e-05 1.632489788160088e-05 5.601300143108764e-05 4.315098958484882e-06 -0.00011249999209424238 9.84343176990069e-06 -0.11411405239697574 0.7479447598838486 6.723331478903937 0.7772078601465675 -4.61041321897928 -5.684015939941567 -0.14296245712904573 -2.520603620709265 3.4767998656885726 -0.08600455658207096</row>
        <row>3.815303774882178e-05 2.930872196430171e-06 3.5961013009600024e-06 1.743755272514974e-06 0.590039818165615 0.8239656483235359 0.23859067629818512 -1.205790302587341e-05 -3.479363980485932e-05 8.258174300131345e-06 5.0037914322483735e-06 -2.2668572542599323e-05 1.383846888571147e-05 -0.06168607588735997 0.3059708936426082 0.7772078601465675 0.40562698979853934 -0.5825094701673674 -0.6314383099041784 -0.07807355559423612 -0.2407270906615449 0.44391264987280865 -0.023094482257048687</row>
        <row>-7.477030888463401e-05 -7.3777747254190175e-06 -6.927021600373255e-06 -3.4256672729760733e-06 -1.263025281358902 -1.4900871183805506 -0.3775958013447785 3.3580629044218794e-05 -2.098357370092134e-05 -0.00011843942993274278 -8.400177114901134e-06 0.00011478351611650712 -2.766899597409002e-06 0.1257867819138202 -0.7383359264708835 -4.61041321897928 -0.5825094701673674 3.9597451411798827 3.967558970706623 0.1669252131513227 1.6308600591644826 -2.587357045530036 0.07556213669193092</row>
        <row>-2.7056660945147015e-05 -2.5411570686590226e-06 -2.7195916537202235e-06 -1.6688710966536583e-06 -0.5303842602751033 -0.502481946909896 -0.09144361873603302 8.061166751959378e-06 -1.8681508282367363e-05 -3.587363712956341e-05 1.0815865839272752e-06 7.813149952003281e-05 3.1283629616412645e-07 0.056946836140703304 -0.550813254036081 -5.684015939941567 -0.6314383099041784 3.967558970706623 5.2009503991042525 0.07346834958428151 2.1673301810305583 -2.8861948765310093 0.04807915625226814</row>
        <row>-2.160730963969745e-05 -2.335709424235404e-06 -2.721964800706902e-06 -8.067748480275806e-07 -0.4046032648408955 -0.6189900354194696 -0.10371020990353527 1.1151998855922848e-05 -1.7467427356986707e-07 -1.149033950854995e-05 -1.5494957839110596e-05 1.9544647613190242e-05 -5.146065857705856e-06 0.038193581568247564 -0.13143149127655132 -0.14296245712904573 -0.07807355559423612 0.1669252131513227 0.07346834958428151 0.08630574088714381 -0.004452247596902821 -0.11673852061791201 0.009732371970019797</row>
        <row>3.0109936005060756e-06 1.0981125940454523e-06 -1.7352079938750796e-07 -1.4389845837320654e-06 0.0856229508127092 0.04662358278788367 -0.22460213780614838 -7.0637167463181255e-06 5.134944875550476e-06 1.8360917693947974e-06 3.785562806884972e-06 -5.035279516818744e-05 2.843529317002062e-07 -0.0017950791626938976 -0.06782943680533574 -2.520603620709265 -0.2407270906615449 1.6308600591644826 2.1673301810305583 -0.004452247596902821 1.4117022616834691 -1.3773872245241092 0.02428209148688449</row>
        <row>5.769903822295327e-05 5.08828885385718e-06 5.044843040972e-06 2.8287202218498753e-06 0.9519238145938386 0.9767724263878856 0.2818975941491433 -1.8935392029724734e-05 1.3876271785343214e-05 5.872982949264635e-05 3.1259396942625944e-06 -0.00010037283884045862 -6.4944345528943575e-06 -0.09640507384687737 0.4245631555932388 3.4767998656885726 0.44391264987280865 -2.587357045530036 -2.8861948765310093 -0.11673852061791201 -1.3773872245241092 2.265975280310724 -0.06669779454410707</row>
        <row>-5.171303114099172e-06 -3.1041843745900603e-07 -5.104741507136098e-07 -1.0522825650230315e-06 -0.05201314211551059 -0.1034573268124866 -0.25890470352439693 1.9633336882821942e-06 6.15930665254092e-07 -4.040462680055679e-06 -7.75446751600842e-07 1.512106822782641e-06 -1.7824979039448312e-06 0.004830962162485435 -0.029093965590974897 -0.08600455658207096 -0.023094482257048687 0.07556213669193092 0.04807915625226814 0.009732371970019797 0.02428209148688449 -0.06669779454410707 0.06743563382732962</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="29.98264194386494" rms-held-out="31.887904092100943" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="27.95475464934736" rms-held-out="35.112975652538026" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.033249748100655" rms-held-out="4.399337687716426" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.3059171600879793" rms="3.402746730045639" flagged="false"/>
        <position-residual position="S02" samples="500" mean="0.20424793733415314" rms="3.6814047889230075" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.04136059703254702" rms="3.588184317867029" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.3150298005718497" rms="3.705172030452615" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.23352256187634524" rms="3.5829201479945483" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.3553647380289533" rms="3.5465741352796196" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.013034000830014492" rms="3.5466116061922572" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.35814668171573705" rms="3.5421277568184903" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.027383829600296394" rms="3.500749330375366" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.4698306079757941" rms="3.391200495427968" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.02372083316736351" rms="3.5672716013679358" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.5072740451692148" rms="3.2975553000521964" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.20188455888463963" rms="3.7198523324341837" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.25422518539810923" rms="3.8240405914282216" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.09177835709919435" rms="3.4913497772110746" flagged="false"/>
        <position-residual position="S16" samples="500" mean="0.15366862244318824" rms="3.4360672353031134" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.1611873185471122" rms="3.4842332516151098" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.05037215982267895" rms="3.7181314331913007" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.03714972506590186" rms="3.5242820690280277" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.1904097437167387" rms="3.6097866793624074" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.2815443344230193" rms="3.4472643084402015" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.1312332406559591" rms="3.4934707904107425" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.07920729046092845" rms="3.609212905172285" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.10001514404704537" rms="3.4597021590071515" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.43407798947009724" rms="3.486982511200806" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.0950270788307535" rms="3.654226214535478" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.6678261507186107" rms="3.876506705092139" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.758589935139753" rms="3.9493856916059684" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.3089373686816543" rms="4.077259207495917" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.0844924154225737" rms="4.070522230203168" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.2733886275673285" rms="3.908811868431443" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.2837604652158916" rms="3.837498954942447" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.6840405046095839" rms="3.738377016185804" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.6088818143762182" rms="3.628956425413495" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.99052707554074" rms="4.0724766625705655" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.5606740955263376" rms="3.927181594602291" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.897473081247881" rms="4.140483454940137" flagged="false"/>
        <position-residual position="D014" samples="150" mean="2.4988602068042383" rms="4.545704716075241" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.4725158077199012" rms="3.9186437355195394" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.7909052229952067" rms="3.5341607787983493" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.3817899942805525" rms="3.624021595256955" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.1302126263617538" rms="3.562674629622256" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-1.08094363915734" rms="3.5731033921507103" flagged="false"/>
        <position-residual position="D020" samples="300" mean="0.741584591625724" rms="3.5139309348418495" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-3.2377622498897836" rms="4.868231298497197" flagged="false"/>
        <position-residual position="D022" samples="150" mean="3.502973367110826" rms="4.99159314872391" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.882739089196548" rms="11.477217684064353" flagged="false"/>
        <position-residual position="D024" samples="90" mean="10.992363436846063" rms="11.525351791170088" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.759944979188731" rms="4.055766190850462" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.6701266456220765" rms="3.8479817301707224" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-5.1396049662726" rms="6.102079873194654" flagged="false"/>
        <position-residual position="D028" samples="300" mean="4.857422872679308" rms="6.045907790980481" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-8.054059819551185" rms="8.797227716338657" flagged="false"/>
        <position-residual position="D030" samples="150" mean="8.804316703113727" rms="9.520821299938039" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.151591006433591" rms="9.951976159865673" flagged="false"/>
        <position-residual position="D032" samples="90" mean="8.316271144431084" rms="8.973459431622516" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.8821632874746577" rms="3.583559089968226" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.9981180004044656" rms="3.677536648181797" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.7318310120936005" rms="4.506454515128493" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.475122718960904" rms="4.551679099977446" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.992714169550823" rms="6.234291129591438" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.249101564290399" rms="6.404933584971331" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.743214115087426" rms="10.450832498260855" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.156075239104638" rms="10.715843097540198" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.059968403216418" rms="3.6138236349907418" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.2897531274927605" rms="3.781509837114465" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.6351692501400947" rms="5.064154615251481" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.401218807903703" rms="4.981819161150139" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.6877955701195475" rms="7.585967581109562" flagged="false"/>
        <position-residual position="D046" samples="150" mean="6.6904056075691045" rms="7.599888520370061" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.629560618727538" rms="10.326686732319697" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.971178212963565" rms="9.731879087350707" flagged="false"/>
        <position-residual position="D049" samples="900" mean="-0.6792758541669173" rms="3.592457065271906" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.9616857116488973" rms="3.7216872134034698" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7604374848451698" rms="3.9733624339587297" flagged="false"/>
        <position-residual position="D052" samples="300" mean="2.012616125270142" rms="4.152217635119515" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-2.7095912151853554" rms="4.572001648708699" flagged="false"/>
        <position-residual position="D054" samples="150" mean="2.644322831329191" rms="4.726294009103194" flagged="false"/>
        <position-residual position="D055" samples="90" mean="1.5559270672383718" rms="3.8193788146867456" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.7274896316230297" rms="3.513431375538894" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.06098984510754235" rms="3.502300967259272" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.10615251198760234" rms="3.6714404426984286" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.6438182934653014" rms="3.5746756254511958" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.5818270309246145" rms="3.7735188438652463" flagged="false"/>
        <position-residual position="D061" samples="150" mean="0.7381581494119018" rms="3.471468528281645" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.5107723753899336" rms="3.41049828777836" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.5451170259620994" rms="4.044630519194418" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.016400901833549142" rms="3.5505876551032163" flagged="false"/>
        <position-residual position="D065" samples="900" mean="0.0890854878234677" rms="3.502383476737249" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.48624315072083846" rms="3.7057390779187567" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.42358938517281786" rms="3.5802362556643144" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5300192698778119" rms="3.6233316290449604" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.6722015671548434" rms="3.773453347768065" flagged="false"/>
        <position-residual position="D070" samples="150" mean="0.3244314908515662" rms="3.706574521408353" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.4070724021876231" rms="3.635234259998674" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.04158806486520916" rms="3.2660744314991255" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.44400829571532086" rms="3.6219538102016235" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6493454809678951" rms="3.6117411281638425" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.1534942074795254" rms="3.5700634397637816" flagged="false"/>
        <position-residual position="D076" samples="300" mean="0.7970560166868381" rms="3.575173629830735" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-1.0127902841195464" rms="3.393382072060881" flagged="false"/>
        <position-residual position="D078" samples="150" mean="1.1749435322126374" rms="3.8093851397604177" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.9021227968623862" rms="3.625888063774997" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.071950335172005" rms="3.0144432259754375" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.7534556438331492" rms="3.7370165498011207" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.486385679574596" rms="3.6161118296063335" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.9484933766798349" rms="3.7289205907159704" flagged="false"/>
        <position-residual position="D084" samples="300" mean="1.634684523101896" rms="4.140832663982384" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-1.4787862144876271" rms="3.9459519200095015" flagged="false"/>
        <position-residual position="D086" samples="150" mean="1.19223360955948" rms="3.2992055415268826" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.030754782492294908" rms="3.2271960570033835" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-1.1756629454903305" rms="3.406777118305764" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.4597066698479466" rms="3.595770396539228" flagged="false"/>
        <position-residual position="D090" samples="900" mean="-0.3717187755391933" rms="3.5700896091086163" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-0.5774261277983896" rms="3.5056210906860827" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.48531247687060386" rms="3.5317943279948003" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.5106138052651659" rms="3.8287404030675805" flagged="false"/>
        <position-residual position="D094" samples="150" mean="1.3274274601135403" rms="3.8352730273712443" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.4125095484778285" rms="3.556990206289517" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.3456459818407893" rms="3.2322520331451967" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6169369076706062" rms="3.5701534713653786" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.8985543354283436" rms="3.5943478329655414" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-1.987207383630448" rms="4.08043202551808" flagged="false"/>
        <position-residual position="D100" samples="300" mean="1.9124000007432187" rms="4.2364078762294435" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-2.236762363172602" rms="4.685034765886917" flagged="false"/>
        <position-residual position="D102" samples="150" mean="2.2069379112508614" rms="4.54092925884182" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.8278562343039084" rms="3.6221034171447988" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-1.1379680595418904" rms="3.93330919414717" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="4.464149979890357e-07" sigma="4.822841301398525e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="2.000091304880566e-06" sigma="1.5150532766592554e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-6.744706704638986e-05" sigma="6.069953125213785e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="8.391993904008197e-05" sigma="8.951664344232652e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="1.314039109027461e-08" sigma="8.331123058102091e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-1.1763347235120564e-09" sigma="1.0064861255031009e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="3.3333453525641375e-09" sigma="9.429772291817495e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="0.00010278542998642948" sigma="1.0964066194099263e-05" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.9552489934778385" sigma="6.069908643036949e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
      <bias-length-groups>
        <bias-length-group shortest="1.8" longest="1.8" positions="26" sigma="0.12120342027738401" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="3.0" longest="3.0" positions="26" sigma="0.12120342027738401" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="6.0" longest="6.0" positions="26" sigma="0.12120342027738401" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="10.0" longest="10.0" positions="24" sigma="0.16701476665113837" sigma-data="0.16701476665113837" dof="5.5532618370168265"/>
        <bias-length-group shortest="18.0" longest="18.0" positions="26" sigma="0.12120342027738401" sigma-data="0.0" dof="INF"/>
      </bias-length-groups>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.102284857917158" noise-sigma="3.5677372612058558" condition-number="13.982117481119005" rank="23" n-samples="49440" dof="49417" bias-instability="0.13149723436271996" bias-instability-data="0.13149723436271996" quantisation-floor="2.1956307129929953e-110" adequacy-chi2="22.570158133819604" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>0.2359994420907321 0.0019625426426394736 -0.0038805767159494175 0.013501363153774973 288652.61495744466 -47.5942790764607 408290.84454456525 -2.384474516870317 0.006359533812451791 -6.732817178553992 0.0293781676641893 0.014641274416278102 -4.822542964112303 2.2803223289393824 0.10027104037344432 7.68021302444957 -0.9844986012430222 1.1496650859625854 12.338335405984882 0.09753745485360021 0.39111754085153894 -1.0472153837777807 5.585875347345272</coefficients>
      <covariance>
        <row>0.07343685989127327 0.004558849641113408 0.0010630937752404603 0.0019222668073900604 -0.00019267594398552422 0.00014173881408993363 -0.00013457388308299665 -0.01898187781513783 0.005454719069491368 0.026198834440541725 -0.018791993950319736 -0.0023068066670978585 -0.02197446127854749 -4.290389563682117e-05 -1.3740026769836133e-05 9.732123543124717e-05 0.0001377144261949769 -0.00015762732811164086 -6.566217076058622e-05 -1.3432643337665673e-05 -4.965806932606007e-05 0.00014409294727574912 7.131987604513912e-07</row>
        <row>0.004558849641113408 0.0027222365671635603 -5.981838139849371e-06 -0.0002659185250120111 1.24469870020838e-05 1.4545839164178362e-05 2.318549715070145e-05 0.0013840881526958739 0.0013464910369089663 0.0048613449206015395 0.002078604525914321 -0.0037840228509314648 -0.001163430241023684 -5.6621670354316e-06 -1.5489453092869947e-06 1.1365523401679745e-05 1.4578055375684429e-05 -1.718031289729248e-05 -8.518005856392174e-06 -1.3642213409691377e-06 -5.977659924504301e-06 1.6452857369594602e-05 -1.2734124706851464e-08</row>
        <row>0.0010630937752404603 -5.981838139849371e-06 0.0026743719665232877 3.1289689995234405e-08 -1.1915486977081423e-06 1.1655391674978882e-05 4.268914987599574e-06 -0.0002638435360581567 0.00837353766252741 -0.0013464594658646602 0.00039985567494774826 0.0035422196876813998 0.0003381866898765204 -1.2877045782059212e-06 -1.3199644521846367e-06 3.715900523555566e-06 4.323785264734256e-06 -6.039064496880402e-06 -2.3989144610836655e-06 -1.2225623048106292e-06 -1.6400022572126226e-06 4.00531631107429e-06 -1.2444345458600704e-07</row>
        <row>0.0019222668073900604 -0.0002659185250120111 3.1289689995234405e-08 0.0023020918870735626 2.7847352180601613e-05 8.796883810862647e-06 5.726087180595351e-05 -0.0011105093811865296 -0.0016932352661520951 0.008719307473508697 -5.739318944950578e-05 0.004111827776244545 -0.00037804804390443366 -2.452194621626637e-06 -6.771010452944254e-07 4.722060801843306e-06 8.186104096894898e-06 -1.001179411694785e-05 -4.255434819934602e-06 -8.098635482030257e-07 -3.657358735445034e-06 8.35753881852164e-06 -8.909634221932097e-07</row>
        <row>-0.00019267594398552422 1.24469870020838e-05 -1.1915486977081425e-06 2.7847352180601616e-05 6.301995915629181 -0.846537335613002 5.442603818663794 -5.892890469600971e-05 -7.343422136708436e-06 -0.00015773201842965914 -7.152218181432661e-06 3.798774221199089e-05 -0.00017277901728922996 0.06618642871013472 0.08017975658083598 -0.42346689549249333 -0.9008069103049439 0.8355881094612787 0.15307636857845655 0.08181864343026589 0.3152977934174361 -0.7547343785956672 0.052129555910840925</row>
        <row>0.00014173881408993363 1.4545839164178362e-05 1.1655391674978884e-05 8.796883810862649e-06 -0.846537335613002 20.433539962004865 0.051859881372586146 1.2959479422208905e-05 -0.00025749619809187056 -8.702933776529927e-06 -4.299807063408619e-07 -0.0004517731765555051 2.6329507113017948e-05 -0.33452438780218485 -0.2686831647489438 0.7423056051336112 1.084823069939301 -1.2209606941620836 -0.49456312328488894 -0.29185159838859903 -0.39869472807421963 0.9446493367979631 -0.004272045494116109</row>
        <row>-0.00013457388308299665 2.3185497150701448e-05 4.268914987599574e-06 5.726087180595351e-05 5.442603818663794 0.051859881372586146 10.087595820132936 -8.891518514686346e-05 -2.6381294620806385e-06 -0.00022458989788576032 -1.9166895344904942e-05 2.0264832708257933e-05 -0.0002024202576433473 0.019042866524831784 -0.0046669277946227656 -0.14036258999418388 0.13201928398783203 -0.08783769124890416 0.036396549283512845 -0.004054722085358037 -0.2090888183210634 0.08341049370931963 -0.17798831945289012</row>
        <row>-0.01898187781513783 0.0013840881526958739 -0.0002638435360581567 -0.0011105093811865296 -5.892890469600971e-05 1.2959479422208903e-05 -8.891518514686346e-05 0.2580103309858166 -0.050733039707402845 -0.17866388761863602 -0.07503761283992268 0.10294996537138779 -0.011237718703242056 -1.501400981964976e-05 1.879892698091588e-06 -1.9674584684746293e-06 1.11434271924151e-05 -1.3800096966783366e-05 6.033758104638548e-06 -1.232715838912469e-06 2.622961657399594e-06 4.2078202591756895e-06 8.672996839854399e-07</row>
        <row>0.005454719069491368 0.0013464910369089663 0.00837353766252741 -0.0016932352661520951 -7.343422136708435e-06 -0.00025749619809187056 -2.638129462080639e-06 -0.050733039707402845 0.6705633794095832 0.15418576802884743 0.002381523061512372 -0.2432542242969317 -0.024653593234228017 -9.849557741694561e-07 -4.5429957059819574e-05 1.5302996577113733e-05 1.071129957052027e-05 -4.854433999570313e-05 -2.7857676357831352e-05 -3.545963486453773e-06 -5.57636015398667e-06 3.0590452820611286e-05 1.9623090365229298e-06</row>
        <row>0.026198834440541725 0.0048613449206015395 -0.0013464594658646602 0.008719307473508697 -0.00015773201842965914 -8.702933776529926e-06 -0.00022458989788576032 -0.17866388761863602 0.15418576802884743 1.1087623875070143 0.02306757109153907 -0.2136472265959661 -0.15489628147352982 6.423030004406911e-06 -1.027743704812359e-05 -2.334100178029806e-05 -3.658937061180735e-06 -1.979737826310375e-05 -8.132087551053802e-05 9.373708421106761e-07 -1.60785131057095e-05 3.7209516577604324e-05 3.99873516591957e-06</row>
        <row>-0.018791993950319736 0.002078604525914321 0.00039985567494774826 -5.739318944950578e-05 -7.152218181432661e-06 -4.299807063408634e-07 -1.9166895344904942e-05 -0.07503761283992268 0.002381523061512372 0.02306757109153907 0.2701555062609287 -0.0690715561907993 -0.02926486111657675 2.0151994059947174e-06 9.63918319957185e-08 -2.9773695593810885e-06 -1.5377443420456337e-05 1.1001950532033972e-05 5.149524645669338e-06 1.1183595920141049e-07 -1.1873956381241303e-05 -3.7553779227869527e-06 1.189897119955349e-06</row>
        <row>-0.0023068066670978585 -0.0037840228509314648 0.0035422196876813998 0.004111827776244545 3.798774221199089e-05 -0.0004517731765555051 2.026483270825793e-05 0.10294996537138779 -0.2432542242969317 -0.2136472265959661 -0.0690715561907993 1.15100119995434 -0.007973710171638308 1.2237654984100732e-05 1.694497130743347e-05 -7.343645294057084e-05 -4.575661735536285e-05 3.833070369568175e-05 8.234636334830816e-05 2.862067673316506e-06 2.4635062390452614e-05 -0.0001521536050210416 3.204123479301054e-07</row>
        <row>-0.02197446127854749 -0.001163430241023684 0.0003381866898765204 -0.00037804804390443366 -0.00017277901728922996 2.6329507113017948e-05 -0.0002024202576433473 -0.011237718703242056 -0.024653593234228017 -0.15489628147352982 -0.02926486111657675 -0.007973710171638308 0.2241257029439814 -7.430207738968059e-06 -7.475152320696578e-07 2.028298453342446e-05 2.8009434180451428e-05 -2.0577954371418787e-05 -1.2397131384646359e-05 -2.5820984816675193e-06 -1.0253297697700248e-05 2.1348945358336568e-05 -1.2446631798428677e-05</row>
        <row>-4.290389563682117e-05 -5.6621670354316e-06 -1.2877045782059212e-06 -2.452194621626637e-06 0.06618642871013472 -0.33452438780218485 0.019042866524831784 -1.501400981964976e-05 -9.849557741694561e-07 6.423030004406911e-06 2.015199405994718e-06 1.2237654984100732e-05 -7.430207738968059e-06 0.15941642929921493 0.03155995244606721 -0.3033359354791656 -0.35322335091742685 0.41873565985020755 0.20854776523806018 0.03144096595341463 0.15558589136132608 -0.3872155866304962 -0.0021431851839574727</row>
        <row>-1.3740026769836133e-05 -1.5489453092869947e-06 -1.3199644521846367e-06 -6.771010452944253e-07 0.08017975658083598 -0.2686831647489438 -0.0046669277946227656 1.879892698091588e-06 -4.5429957059819574e-05 -1.027743704812359e-05 9.639183199571837e-08 1.694497130743347e-05 -7.475152320696578e-07 0.03155995244606721 0.25134824310473525 0.1554410906515812 -0.10244952855460665 -0.11013363751311847 -0.17888042391899883 -0.012005488761256322 0.03761393198002346 -0.04870905547802331 0.0003961106257168316</row>
        <row>9.732123543124717e-05 1.1365523401679745e-05 3.715900523555566e-06 4.722060801843306e-06 -0.42346689549249333 0.7423056051336112 -0.14036258999418388 -1.9674584684746293e-06 1.5302996577113733e-05 -2.334100178029806e-05 -2.977369559381089e-06 -7.343645294057084e-05 2.028298453342446e-05 -0.3033359354791656 0.1554410906515812 5.467801689476229 1.1453189644579018 -3.882991558586317 -4.5493512501151265 -0.11022035635550287 -2.209034909546272 3.3296292536589718 -0.036926207559882226</row>
        <row>0.0001377144261949769 1.4578055375684429e-05 4.323785264734256e-06 8.186104096894898e-06 -0.9008069103049439 1.084823069939301 0.13201928398783203 1.11434271924151e-05 1.0711299570520269e-05 -3.6589370611807355e-06 -1.5377443420456337e-05 -4.575661735536285e-05 2.8009434180451428e-05 -0.35322335091742685 -0.10244952855460665 1.1453189644579018 1.2882783473478343 -1.4191951828715559 -0.8707911444533163 -0.1027041925966243 -0.6173753570739705 1.316598468372216 -0.012840265783063368</row>
        <row>-0.00015762732811164086 -1.718031289729248e-05 -6.039064496880402e-06 -1.001179411694785e-05 0.8355881094612787 -1.2209606941620836 -0.08783769124890416 -1.3800096966783366e-05 -4.854433999570313e-05 -1.9797378263103752e-05 1.1001950532033972e-05 3.833070369568175e-05 -2.0577954371418787e-05 0.41873565985020755 -0.11013363751311847 -3.882991558586317 -1.4191951828715559 3.8752996028640467 3.245279607438307 0.1554990224725401 1.5788927469335645 -2.979062153395114 0.03439965457569703</row>
        <row>-6.566217076058622e-05 -8.518005856392174e-06 -2.3989144610836655e-06 -4.255434819934602e-06 0.15307636857845655 -0.49456312328488894 0.036396549283512845 6.033758104638548e-06 -2.7857676357831352e-05 -8.132087551053802e-05 5.149524645669338e-06 8.234636334830816e-05 -1.2397131384646359e-05 0.20854776523806018 -0.17888042391899883 -4.5493512501151265 -0.8707911444533163 3.245279607438307 4.079329509902582 0.08655332091031676 1.7879695137443747 -2.7154528639200746 0.02236637543951167</row>
        <row>-1.3432643337665673e-05 -1.3642213409691377e-06 -1.2225623048106292e-06 -8.098635482030256e-07 0.08181864343026589 -0.29185159838859903 -0.004054722085358037 -1.2327158389124691e-06 -3.5459634864537732e-06 9.373708421106761e-07 1.1183595920141053e-07 2.862067673316506e-06 -2.582098481667519e-06 0.03144096595341463 -0.012005488761256322 -0.11022035635550287 -0.1027041925966243 0.1554990224725401 0.08655332091031676 0.07013646803224584 0.037603109565362794 -0.12664994478761696 0.00033820196207919197</row>
        <row>-4.965806932606007e-05 -5.977659924504301e-06 -1.6400022572126226e-06 -3.657358735445034e-06 0.3152977934174361 -0.39869472807421963 -0.2090888183210634 2.622961657399595e-06 -5.57636015398667e-06 -1.6078513105709496e-05 -1.1873956381241303e-05 2.463506239045261e-05 -1.0253297697700248e-05 0.15558589136132608 0.03761393198002346 -2.209034909546272 -0.6173753570739705 1.5788927469335645 1.7879695137443747 0.037603109565362794 1.2960685823534321 -1.5412310630756354 0.021708674088066017</row>
        <row>0.00014409294727574912 1.6452857369594602e-05 4.00531631107429e-06 8.35753881852164e-06 -0.7547343785956672 0.9446493367979631 0.08341049370931963 4.20782025917569e-06 3.0590452820611286e-05 3.7209516577604324e-05 -3.7553779227869527e-06 -0.0001521536050210416 2.1348945358336568e-05 -0.3872155866304962 -0.04870905547802331 3.3296292536589718 1.316598468372216 -2.979062153395114 -2.7154528639200746 -0.12664994478761696 -1.5412310630756354 2.8911077186619267 -0.034026199730966225</row>
        <row>7.13198760451391e-07 -1.273412470685149e-08 -1.2444345458600707e-07 -8.909634221932098e-07 0.052129555910840925 -0.004272045494116109 -0.17798831945289012 8.672996839854398e-07 1.9623090365229298e-06 3.99873516591957e-06 1.189897119955349e-06 3.204123479301057e-07 -1.2446631798428677e-05 -0.0021431851839574727 0.0003961106257168316 -0.036926207559882226 -0.012840265783063368 0.03439965457569703 0.02236637543951167 0.00033820196207919197 0.021708674088066017 -0.034026199730966225 0.04489052031170856</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="26.641258000680793" rms-held-out="28.184178915285127" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="24.807430270668018" rms-held-out="30.55699882331578" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.1013305342154585" rms-held-out="4.499289245622435" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.02335478302797611" rms="3.476105499821644" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.16477113454831382" rms="3.3838808381472796" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.33919697023177353" rms="3.860084271698534" flagged="false"/>
        <position-residual position="S04" samples="500" mean="-0.15667712852867766" rms="3.654189885953382" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.06664639966778907" rms="3.637061690786765" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.1413217383914187" rms="3.4118950502238445" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.21680414584822127" rms="3.475446451559422" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.010772267565286597" rms="3.560715102581011" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.02743208645113704" rms="3.7337161808802586" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.05529921761793943" rms="3.383432281495989" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.3078727504796763" rms="3.7269185167491816" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.0068585618001222315" rms="3.5280338773699387" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.022126125916742012" rms="3.556252742065457" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.049300349535904786" rms="3.63681378743322" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.28056903721536663" rms="3.492054264275393" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.2028574300270165" rms="3.6262398068684267" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.07539182696810975" rms="3.5912070293389644" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.10269241807652563" rms="3.506093229326683" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.4439129766273311" rms="3.4040568048753443" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.1027864241367844" rms="3.451690172797499" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.12608583116905692" rms="3.5855406338265907" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.5106912673821817" rms="3.5596771722419467" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.1793907013802727" rms="3.6932501978259893" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.11078527329759069" rms="3.401402266239561" flagged="false"/>
        <position-residual position="D001" samples="900" mean="1.2952577901014592" rms="3.838010065396482" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.0866134469542885" rms="3.666388734571945" flagged="false"/>
        <position-residual position="D003" samples="300" mean="2.9577856727992184" rms="4.361698192677195" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-3.439067211933434" rms="4.8719695471445155" flagged="false"/>
        <position-residual position="D005" samples="150" mean="4.255727732903324" rms="5.427025927737459" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-4.433842458180152" rms="5.832790113508317" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.6931523071834818" rms="3.5785758152209084" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.7911860790336505" rms="3.8136858701664123" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.7626406420749845" rms="3.5721136759951606" flagged="false"/>
        <position-residual position="D010" samples="900" mean="1.1632736522878986" rms="3.8151562908672214" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-3.119444631738588" rms="4.730493546295053" flagged="false"/>
        <position-residual position="D012" samples="300" mean="2.9028707582037896" rms="4.6242044900187524" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-3.754237820394337" rms="5.283509307111855" flagged="false"/>
        <position-residual position="D014" samples="150" mean="3.7929240479134023" rms="5.290481745323842" flagged="false"/>
        <position-residual position="D015" samples="90" mean="1.786913929739967" rms="4.059815108990011" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.7347716611111537" rms="3.5256260424760395" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.7987477127243849" rms="3.6068116888784947" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.734699028611395" rms="3.572417859691391" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.604857770963676" rms="4.259773798667985" flagged="false"/>
        <position-residual position="D020" samples="300" mean="1.7512782266656473" rms="4.051260642035545" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-4.775028165647939" rms="5.989550699043537" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.108031968225291" rms="6.199312199780159" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.142559743749388" rms="10.75329514351312" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.717094442624017" rms="10.325994438101738" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-1.3826351357591946" rms="3.757386482088132" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.299478623852794" rms="3.821491544826892" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.8415820511342744" rms="4.988538249054364" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.768963454079824" rms="5.15095322023612" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-7.101386336454624" rms="7.769817480663222" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.835583202025546" rms="7.637241410022319" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-8.94539198602564" rms="9.602986804934464" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.150558837078904" rms="10.014988582401037" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-1.1215669610537589" rms="3.585000771093879" flagged="false"/>
        <position-residual position="D034" samples="900" mean="1.2926907821383793" rms="3.7405364077475864" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.5412101224646904" rms="4.318563232488233" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.6021604088600725" rms="4.30661251220426" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-5.940620788373053" rms="6.789255225104243" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.549318728153594" rms="6.712466128078049" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.96592545742169" rms="10.534534605174048" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.422124007716775" rms="10.053314010736289" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.3192459549754858" rms="3.788267596469366" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.4223511725722346" rms="3.673798335142355" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-2.7225507480325177" rms="4.49864491571184" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.2549766660667956" rms="4.83399038040996" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.1808615463087335" rms="7.0868190035069505" flagged="false"/>
        <position-residual position="D046" samples="150" mean="5.757661494775675" rms="7.021553571546427" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.312900178134441" rms="10.015813011469282" flagged="false"/>
        <position-residual position="D048" samples="90" mean="9.835376841248944" rms="10.409455415851799" flagged="false"/>
        <position-residual position="D049" samples="900" mean="-0.23149770853342488" rms="3.584095587717854" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.648017794766929" rms="3.681520736442795" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7265252506767865" rms="3.8300614321647286" flagged="false"/>
        <position-residual position="D052" samples="300" mean="1.9667952786257956" rms="4.261671395887069" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-1.6319281376781873" rms="3.9469655686976677" flagged="false"/>
        <position-residual position="D054" samples="150" mean="1.678604218584951" rms="4.007102592002162" flagged="false"/>
        <position-residual position="D055" samples="90" mean="0.8847961405990645" rms="3.7458277452178357" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.6481205264572054" rms="3.557313759987732" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.0322727662569378" rms="3.7076359456195065" flagged="false"/>
        <position-residual position="D058" samples="900" mean="1.035524083476048" rms="3.6760513845692255" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.77435700641945" rms="4.5287386371069545" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.308250261179637" rms="4.962762476542807" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-3.6063087953370996" rms="5.005555929927326" flagged="false"/>
        <position-residual position="D062" samples="150" mean="4.001951922196895" rms="5.359945319206623" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.3439491367898881" rms="4.192083353035811" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.9631705100182444" rms="4.135432916269673" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.10574057445046492" rms="3.43498745692518" flagged="false"/>
        <position-residual position="D066" samples="900" mean="-0.14045919000636786" rms="3.5724182827708773" flagged="false"/>
        <position-residual position="D067" samples="300" mean="0.704374561435543" rms="3.7662916126196007" flagged="false"/>
        <position-residual position="D068" samples="300" mean="-0.17250407120445743" rms="3.466544781677417" flagged="false"/>
        <position-residual position="D069" samples="150" mean="0.38416350190527737" rms="3.741259429597523" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.8238059023860842" rms="3.753013129424215" flagged="false"/>
        <position-residual position="D071" samples="90" mean="-0.2823729766532779" rms="3.7029708775713095" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.23173705744557083" rms="3.448868519264789" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.8831700208247639" rms="3.64805476154911" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6390728913684143" rms="3.583681292976641" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.8533181192469783" rms="4.059259313288166" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.8988053865614347" rms="4.11559553200719" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.1837052145274356" rms="3.9750461556809555" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.4944564882898703" rms="4.119472543568026" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.234425994567573" rms="3.8310983859339722" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8025551012251526" rms="3.3621898956882754" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.1766585374425631" rms="3.628157921855301" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.5929332697414793" rms="3.671907471982965" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.654518656549044" rms="3.5256453154918708" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.2316576328012161" rms="3.4260970605163084" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.46008465136401355" rms="3.5212661435046924" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.2272237838478759" rms="3.2529054388123617" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.12225794279947877" rms="3.6778713092660618" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.212649303721264" rms="3.5095379493252032" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.7719140074332245" rms="3.792198618570492" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.25294484943151474" rms="3.6533723668703226" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.5600687975529581" rms="3.886081744869484" flagged="false"/>
        <position-residual position="D092" samples="300" mean="2.099299399589654" rms="4.138675280988222" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.2314625413855538" rms="4.228874002310221" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.3296173327835277" rms="4.1799737768297" flagged="false"/>
        <position-residual position="D095" samples="90" mean="1.2015326300170273" rms="3.4697431280816367" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.7800019797869027" rms="4.055905935637247" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-1.2406627922609914" rms="3.824229678001436" flagged="false"/>
        <position-residual position="D098" samples="900" mean="1.1070571314594417" rms="3.664517685813769" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-3.294955642995774" rms="4.611167510579255" flagged="false"/>
        <position-residual position="D100" samples="300" mean="3.640381404547952" rms="5.226992903545254" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-4.519106949010165" rms="5.716452464627486" flagged="false"/>
        <position-residual position="D102" samples="150" mean="4.84209709460265" rms="6.110151477478727" flagged="false"/>
        <position-residual position="D103" samples="90" mean="1.869809263938805" rms="3.9168976150229655" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-2.1479010724870022" rms="3.802185138920387" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-4.719783553385299e-07" sigma="5.419611506464255e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="1.999913013171758e-06" sigma="1.4942405218349714e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="8.608796753254963e-05" sigma="3.119179423311554e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-9.518441857393414e-05" sigma="9.04028266600491e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-2.4312723032360254e-08" sigma="9.362134668701553e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="3.2695644704821035e-09" sigma="1.0503899451598317e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="1.4245015532930791e-08" sigma="1.0485216287983345e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="1.5706797572477296" sigma="1.1071393539852007e-05" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.9554025292247765" sigma="3.1191172319170197e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
      <bias-length-groups>
        <bias-length-group shortest="1.8" longest="1.8" positions="26" sigma="0.12120342027738401" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="3.0" longest="3.0" positions="26" sigma="0.12120342027738401" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="6.0" longest="6.0" positions="26" sigma="0.12120342027738401" sigma-data="0.0" dof="INF"/>
        <bias-length-group shortest="10.0" longest="10.0" positions="24" sigma="0.1314586478205102" sigma-data="0.1314586478205102" dof="3.2702766917722714"/>
        <bias-length-group shortest="18.0" longest="18.0" positions="26" sigma="0.12120342027738401" sigma-data="0.0" dof="INF"/>
      </bias-length-groups>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.01149630068877" noise-sigma="3.5221351296824897" condition-number="13.982117481119005" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="1.2977898095603672e-107" adequacy-chi2="19.17029440008236" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>-0.26551823312651734 0.00048595704153063003 -0.006861785855241747 0.0008233188462329542 288622.3774667267 408268.8599056852 -33.781519618866696 1.8965296546299035 5.403911164704284 -0.008043105480783944 3.8283259324637955 -0.056992623133680524 -0.010537001757795417 -2.621814257930531 -11.057689610912364 -0.6195982205440987 -16.98185824666602 0.7211710709382111 0.30725598143511273 -7.906054442907043 0.07925487568855662 -0.8143331692676831 0.10950074676432399</coefficients>
      <covariance>
        <row>0.058394236689839424 0.0008960929369538911 0.001657434074676879 0.0018201726258610523 8.05160456815592e-05 -0.0002078744159446497 0.00012005371538978166 -0.018098005391185553 0.02302969816359156 0.0159773149156338 -0.0195467832322588 -0.00343279254401415 -0.021931068702165445 -1.5301230410721662e-05 -6.972225652858374e-05 5.630762476832065e-05 3.911471881102936e-05 -7.351973978373474e-05 -2.862448961345813e-05 8.469831623316961e-06 -4.342955373442914e-06 7.750791249294166e-05 -1.1402339967235982e-05</row>
        <row>0.0008960929369538911 0.0012441619579373034 -0.00016948428662751655 -0.000178501683817584 4.595570271417738e-05 3.0099770925714364e-05 9.700062025969105e-06 -0.0026199195663153207 0.0052556198729601525 0.006429908607725219 0.0007724454221821884 -0.006466423581784781 0.0004972984717133994 -1.6583876235262486e-06 -6.68372448697447e-06 5.410141735845233e-06 3.2386023940163962e-06 -6.7087021101161384e-06 -3.1653326511467154e-06 1.0167295367008924e-06 -3.9772796447528255e-07 7.335195077101666e-06 -8.881348542167344e-07</row>
        <row>0.001657434074676879 -0.00016948428662751655 0.002184583572754275 3.645758976831531e-05 2.722447069317055e-05 5.2517246325187466e-05 -3.3414473418614177e-06 -0.0006500361814752322 0.008330434828528934 -0.0030443724024968332 -0.0005279034159081277 0.00428332296945272 0.0008871107664849481 4.0947411625301057e-07 1.184482679765503e-06 -1.9176149423795663e-06 -7.88960741099387e-07 2.4671147800992933e-06 1.171937335702263e-06 -7.537322579049292e-07 3.566946018063518e-07 -3.175459368026685e-06 3.1860257133460016e-07</row>
        <row>0.0018201726258610523 -0.000178501683817584 3.645758976831531e-05 0.003026964459501821 8.542249115446808e-06 -2.445013979381732e-07 1.178533401024615e-05 -8.325182213542383e-05 -0.001921627709648167 0.007563015006522287 -0.00017907682908254276 0.004927990405733687 0.0004933398793159376 -5.411347544149993e-07 -3.0710587201709362e-06 1.7479473986649029e-06 1.8780651692832284e-06 -2.7581272032750934e-06 -8.240708886273187e-07 4.312459244909273e-07 -7.658966283581033e-07 3.2766060850093543e-06 -1.3421540955948736e-06</row>
        <row>8.05160456815592e-05 4.595570271417738e-05 2.722447069317055e-05 8.542249115446808e-06 7.600280983436433 4.17917842538641 1.618171892866595 4.54169944469003e-06 0.0002168501896429349 1.2478608530660502e-05 0.0001429695659357937 -1.627241278691792e-07 5.748258182289542e-05 -0.325255923366544 -1.0481286940914507 0.9221144019971618 0.5107102036873702 -1.191747893078499 -0.5530949741954287 0.16830390733917683 -0.03251493040903056 1.2826328293500822 -0.14720350610531951</row>
        <row>-0.0002078744159446497 3.0099770925714364e-05 5.2517246325187466e-05 -2.445013979381732e-07 4.17917842538641 10.846960832949508 -1.1938276726114379 0.00012289803777242107 0.0002658017169269831 2.499327380257429e-06 0.00010327204748744155 -5.260746189501074e-06 -6.0705260510698777e-05 0.16753152782297548 0.5203057608625983 -0.58324275830151 -0.3650053572507148 0.7627709486683185 0.3184314378893671 -0.24770498592077217 0.04672171306166815 -0.9636765807819857 0.11365213437914748</row>
        <row>0.00012005371538978166 9.700062025969105e-06 -3.3414473418614177e-06 1.178533401024615e-05 1.618171892866595 -1.1938276726114379 21.13903852667442 -3.8381076018485354e-05 1.4442162628025995e-05 0.00024211125914371204 3.6637825307459264e-05 0.00034214303371657114 5.331846679100959e-05 -0.15202303373319198 -0.8500970042268366 0.5318991459652651 0.5336209231674216 -0.935243013525294 -0.3369472300161164 0.11338322293027238 -0.28320989515603257 1.0042131120703817 -0.363191999882712</row>
        <row>-0.018098005391185553 -0.0026199195663153207 -0.0006500361814752322 -8.325182213542383e-05 4.54169944469003e-06 0.00012289803777242107 -3.8381076018485354e-05 0.09317491669307705 -0.06960170044964992 -0.07288519340315594 -0.011004717356237637 0.05842065610436349 -0.011408357083474922 7.003606734276889e-06 3.0029028283357166e-05 -1.9210433054949404e-05 -1.41879870992928e-05 2.158621768941339e-05 1.0290759907551657e-05 -4.773777395256245e-06 2.7821158227675144e-06 -2.6102177985713185e-05 3.661689849546805e-06</row>
        <row>0.02302969816359156 0.0052556198729601525 0.008330434828528934 -0.001921627709648167 0.0002168501896429349 0.0002658017169269831 1.4442162628025995e-05 -0.06960170044964992 0.7908729495043036 0.22877982677270867 -0.05958803800897458 -0.17270239779967458 -0.05686838210599681 -2.695602959711266e-06 -2.523864340722322e-05 1.1574793783315641e-05 2.6591494557285048e-05 -9.430656417734775e-06 -6.7091761798273e-06 1.669677783704882e-07 -4.561783860043879e-06 1.3794301961999491e-05 -1.2472188116496788e-06</row>
        <row>0.0159773149156338 0.006429908607725219 -0.0030443724024968332 0.007563015006522287 1.2478608530660502e-05 2.499327380257429e-06 0.00024211125914371204 -0.07288519340315594 0.22877982677270867 1.1575478907156438 0.009475294228464886 -0.3928733445914875 -0.16849036390594357 -1.4487904219243799e-06 -5.435880095815984e-06 5.509000096552592e-06 3.5100635669089445e-06 2.5262411724790678e-05 -1.33956116533508e-05 1.4145140223076362e-06 -1.5088490553723732e-05 1.2765253445958979e-05 -1.2371004734000893e-06</row>
        <row>-0.0195467832322588 0.0007724454221821884 -0.0005279034159081277 -0.00017907682908254276 0.0001429695659357937 0.00010327204748744155 3.6637825307459264e-05 -0.011004717356237637 -0.05958803800897458 0.009475294228464886 0.19440510290146099 -0.028980238405632432 -0.035182007073247264 -4.540217128162925e-06 -2.0507442668444244e-05 1.2215022587232288e-05 8.511167323794459e-06 -1.71929919872924e-05 -3.6971814869249802e-06 1.0456480625536436e-05 -2.375425608959873e-06 1.96728873104842e-05 -3.2323744381708067e-06</row>
        <row>-0.00343279254401415 -0.006466423581784781 0.00428332296945272 0.004927990405733687 -1.627241278691792e-07 -5.260746189501074e-06 0.00034214303371657114 0.05842065610436349 -0.17270239779967458 -0.3928733445914875 -0.028980238405632432 1.1721483305254634 -0.000521030273576515 2.3115071011626195e-07 -8.698604256664362e-07 -4.315867113890963e-06 -2.4565020308182675e-07 -1.8920409262626242e-05 1.4396456824906563e-05 -1.8378420031188593e-06 2.943954501768854e-05 -1.0958578718705352e-05 -1.2484247302565742e-06</row>
        <row>-0.021931068702165445 0.0004972984717133994 0.0008871107664849481 0.0004933398793159376 5.748258182289542e-05 -6.0705260510698777e-05 5.331846679100959e-05 -0.011408357083474922 -0.05686838210599681 -0.16849036390594357 -0.035182007073247264 -0.000521030273576515 0.3064670297310436 -6.7956229283778e-06 -3.039105820038948e-05 2.8517338019974642e-05 1.874322625908877e-05 -3.4958646256476135e-05 -1.7329015823792336e-05 2.9632035873739077e-06 -3.90706117629598e-06 3.891136155940586e-05 -5.357657375459291e-06</row>
        <row>-1.5301230410721662e-05 -1.6583876235262486e-06 4.0947411625301057e-07 -5.411347544149993e-07 -0.325255923366544 0.16753152782297548 -0.15202303373319198 7.003606734276889e-06 -2.695602959711266e-06 -1.4487904219243799e-06 -4.540217128162925e-06 2.3115071011626195e-07 -6.7956229283778e-06 0.03752126380380922 0.09896280970722648 -0.09996815123914954 -0.054275735019156474 0.11898499046492753 0.059061937674753685 -0.015964376709233757 0.009358993335110543 -0.12760171584853702 0.013822161259147722</row>
        <row>-6.972225652858374e-05 -6.68372448697447e-06 1.184482679765503e-06 -3.0710587201709362e-06 -1.0481286940914507 0.5203057608625983 -0.8500970042268366 3.0029028283357166e-05 -2.523864340722322e-05 -5.435880095815984e-06 -2.0507442668444244e-05 -8.698604256664362e-07 -3.039105820038948e-05 0.09896280970722648 0.7717814862236426 -0.30947254719508255 -0.3749763032843987 0.35853639866608156 0.09514035328704498 -0.07360271077899941 0.1115537646204942 -0.6083229990189701 0.08027975846698389</row>
        <row>5.630762476832065e-05 5.410141735845233e-06 -1.9176149423795663e-06 1.7479473986649029e-06 0.9221144019971618 -0.58324275830151 0.5318991459652651 -1.9210433054949404e-05 1.1574793783315641e-05 5.509000096552592e-06 1.2215022587232288e-05 -4.315867113890963e-06 2.8517338019974642e-05 -0.09996815123914955 -0.30947254719508255 5.412866149281856 0.650166991263761 -3.5054530570679607 -4.384385620512 0.029051799023529334 -2.223026507026089 3.332761068860241 -0.12730838661782612</row>
        <row>3.911471881102936e-05 3.2386023940163962e-06 -7.88960741099387e-07 1.8780651692832284e-06 0.5107102036873702 -0.3650053572507148 0.5336209231674216 -1.41879870992928e-05 2.6591494557285048e-05 3.510063566908945e-06 8.511167323794459e-06 -2.4565020308182675e-07 1.874322625908877e-05 -0.054275735019156474 -0.3749763032843987 0.650166991263761 0.43045968971831183 -0.48514463206599623 -0.5073951142176562 0.03428453579117334 -0.2662306976094912 0.5785582897835319 -0.050984524199158714</row>
        <row>-7.351973978373474e-05 -6.7087021101161384e-06 2.4671147800992933e-06 -2.7581272032750934e-06 -1.191747893078499 0.7627709486683185 -0.935243013525294 2.158621768941339e-05 -9.430656417734775e-06 2.5262411724790678e-05 -1.71929919872924e-05 -1.8920409262626242e-05 -3.4958646256476135e-05 0.11898499046492753 0.35853639866608156 -3.5054530570679607 -0.48514463206599623 3.0718250231360944 2.8551603791264495 -0.046064755333597426 1.1638856333729626 -2.3554683349528873 0.12823791360687542</row>
        <row>-2.862448961345813e-05 -3.1653326511467154e-06 1.171937335702263e-06 -8.240708886273187e-07 -0.5530949741954287 0.3184314378893671 -0.3369472300161164 1.0290759907551657e-05 -6.7091761798273e-06 -1.33956116533508e-05 -3.6971814869249802e-06 1.4396456824906563e-05 -1.7329015823792336e-05 0.059061937674753685 0.09514035328704498 -4.384385620512 -0.5073951142176562 2.855160379126449 3.890545026561367 -0.004185130496387011 1.8494767946363202 -2.6733093381004323 0.07128763685092923</row>
        <row>8.469831623316961e-06 1.0167295367008924e-06 -7.537322579049292e-07 4.312459244909273e-07 0.16830390733917683 -0.24770498592077217 0.11338322293027238 -4.773777395256245e-06 1.669677783704882e-07 1.4145140223076362e-06 1.0456480625536436e-05 -1.8378420031188593e-06 2.9632035873739077e-06 -0.015964376709233757 -0.07360271077899941 0.029051799023529334 0.03428453579117334 -0.046064755333597426 -0.004185130496387011 0.051053281821251115 -0.004460824157782827 0.0667159639698351 -0.010786584168960094</row>
        <row>-4.342955373442914e-06 -3.9772796447528255e-07 3.566946018063518e-07 -7.658966283581033e-07 -0.03251493040903056 0.04672171306166815 -0.28320989515603257 2.7821158227675144e-06 -4.561783860043879e-06 -1.5088490553723734e-05 -2.375425608959873e-06 2.943954501768854e-05 -3.90706117629598e-06 0.009358993335110543 0.1115537646204942 -2.223026507026089 -0.2662306976094912 1.1638856333729626 1.8494767946363202 -0.004460824157782827 1.4113087955338393 -1.4240264619945193 0.02965553930792909</row>
        <row>7.750791249294166e-05 7.335195077101666e-06 -3.175459368026685e-06 3.2766060850093543e-06 1.2826328293500822 -0.9636765807819857 1.0042131120703817 -2.6102177985713185e-05 1.3794301961999491e-05 1.2765253445958979e-05 1.96728873104842e-05 -1.0958578718705352e-05 3.891136155940586e-05 -0.12760171584853702 -0.6083229990189701 3.332761068860241 0.5785582897835319 -2.3554683349528873 -2.6733093381004323 0.0667159639698351 -1.4240264619945193 2.6652299118261706 -0.1349682831923736</row>
        <row>-1.1402339967235982e-05 -8.881348542167344e-07 3.1860257133460016e-07 -1.3421540955948736e-06 -0.14720350610531951 0.11365213437914748 -0.363191999882712 3.661689849546805e-06 -1.2472188116496788e-06 -1.2371004734000893e-06 -3.2323744381708067e-06 -1.2484247302565742e-06 -5.357657375459291e-06 0.013822161259147722 0.08027975846698389 -0.12730838661782612 -0.050984524199158714 0.12823791360687542 0.07128763685092923 -0.010786584168960094 0.02965553930792909 -0.1349682831923736 0.0772862930687193</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="35.19999599264146" rms-held-out="37.278627354699516" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="34.34677175809558" rms-held-out="41.73073458836221" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.010563097328407" rms-held-out="4.385738666856708" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.21950898989432588" rms="3.5958960213894438" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.10889621672204441" rms="3.570976671166639" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.15873658913932687" rms="3.5735491188357256" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.031141782831361375" rms="3.363054238432368" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.1615274626512111" rms="3.674789126084726" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.05610531651979922" rms="3.4796125943187683" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.19029986332662574" rms="3.349822986066894" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.23193262956627336" rms="3.328872593635498" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.03711905819637629" rms="3.442112988337452" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.07967879722489002" rms="3.5973313317968367" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.05429574193060205" rms="3.703086284113804" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.12490639622793864" rms="3.402911342926622" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.26725933661986545" rms="3.5719058712416394" flagged="false"/>
        <position-residual position="S14" samples="500" mean="-0.1612847645903841" rms="3.473438753640113" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.0720825994183194" rms="3.372182068207306" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.11005716502343432" rms="3.444620237351716" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.035047528312716736" rms="3.6455688622272433" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.21861689404070006" rms="3.591570317613175" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.16177576118476722" rms="3.58989350773904" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.17865486658154595" rms="3.3297774041748305" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.09118777883263895" rms="3.6041941139467557" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.031580440321508974" rms="3.805705890398114" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.009988931590299899" rms="3.7406544586147374" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.07161841342625763" rms="3.4747162757758643" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.7191146464610938" rms="3.677774407856536" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.5635929740965366" rms="3.5323543345841015" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.8898961569648236" rms="4.242386457375922" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.2874990197597072" rms="3.787789537754111" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.120865155593492" rms="4.227235192762729" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.3640133247245103" rms="3.955372116912594" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.7641537344316021" rms="3.577900088387769" flagged="false"/>
        <position-residual position="D008" samples="90" mean="0.8693426174577326" rms="3.5799636495280165" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.5648550456244266" rms="3.714694535833028" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.48706071346532553" rms="3.499237747672181" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.3955602355999872" rms="3.7415683256703027" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.2727926900261082" rms="3.986614687307877" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.5023397261975333" rms="3.6597514533365527" flagged="false"/>
        <position-residual position="D014" samples="150" mean="1.737787585472688" rms="3.5693476656957084" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.620760781224817" rms="3.620791142983182" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.076209740829654" rms="3.8470218220297516" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.3725918855925556" rms="3.7456748020146216" flagged="false"/>
        <position-residual position="D018" samples="900" mean="1.324304180627223" rms="3.7365158683203807" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-4.093933820200618" rms="5.440015305231021" flagged="false"/>
        <position-residual position="D020" samples="300" mean="3.8493593820021488" rms="5.329494768359946" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-6.827272837865166" rms="7.694076402283035" flagged="false"/>
        <position-residual position="D022" samples="150" mean="6.809397341567092" rms="7.68245372197947" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-9.346043213270605" rms="9.80149779183423" flagged="false"/>
        <position-residual position="D024" samples="90" mean="8.940096074016765" rms="9.53807615765581" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.7463003779121209" rms="3.526839946612541" flagged="false"/>
        <position-residual position="D026" samples="900" mean="0.41744799181469716" rms="3.7253288005276595" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-2.245788058731705" rms="4.293740255469912" flagged="false"/>
        <position-residual position="D028" samples="300" mean="2.3561853800783865" rms="4.091616865729063" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-4.296124009648338" rms="5.482984886184267" flagged="false"/>
        <position-residual position="D030" samples="150" mean="5.031072426354513" rms="6.091083252282998" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-10.220123942941427" rms="10.8590207432028" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.93351446208544" rms="10.762656362342904" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.43243133230458497" rms="3.5283043627891617" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.5162660739522043" rms="3.6199100196055456" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.9759866365536425" rms="3.9940003897376726" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.6436585337145644" rms="3.9168456591569254" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.605700233064283" rms="6.078034721887161" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.61590586341616" rms="5.892865757989868" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.48937077425387" rms="11.180261015653121" flagged="false"/>
        <position-residual position="D040" samples="90" mean="9.874718093157057" rms="10.517387474149535" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.0961857429615023" rms="3.5839908883760363" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.6273372993321242" rms="3.8166710428817185" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.9731973487101513" rms="5.057082188333799" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.273818826672819" rms="5.423972685548402" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.28415039907641" rms="8.02183817931894" flagged="false"/>
        <position-residual position="D046" samples="150" mean="7.754232862412174" rms="8.44263280163348" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.000581335454925" rms="9.819005519751842" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.835312060415859" rms="9.523852698346108" flagged="false"/>
        <position-residual position="D049" samples="900" mean="0.3471347742888611" rms="3.5135167764143596" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.5313966066169087" rms="3.562577261665283" flagged="false"/>
        <position-residual position="D051" samples="300" mean="1.164182293578051" rms="3.4971981030958945" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-1.0327997780987062" rms="4.064812049835472" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.2197990925051272" rms="3.6417749792616325" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.0010335703846067" rms="4.026572938095414" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.6455069123767316" rms="3.41787330128982" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.36053832713514566" rms="3.6551990403583337" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.437140864200046" rms="3.805871999600595" flagged="false"/>
        <position-residual position="D058" samples="900" mean="0.9119113202687004" rms="3.6502708535918336" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.747182188220904" rms="4.43344513693335" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.1547391275817063" rms="4.5811089020166555" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-4.090355062187882" rms="5.238559314166744" flagged="false"/>
        <position-residual position="D062" samples="150" mean="3.895649715937907" rms="5.076149358882655" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.7485924462089315" rms="4.038693295397032" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.6810059260460548" rms="4.163747015762828" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.00321711742435582" rms="3.5725615618777264" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.23291903312201612" rms="3.6053609114745915" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.29726760191260837" rms="3.674807451066278" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5489641609310638" rms="3.4077648299685968" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.5127961980761029" rms="3.832388446622945" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.21585865545785055" rms="3.9620968861321217" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.3052257118979469" rms="3.673639038256243" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.11985435802489519" rms="2.672478434505852" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-1.0727090183499968" rms="3.6227573555197172" flagged="false"/>
        <position-residual position="D074" samples="900" mean="1.082472768088337" rms="3.7693226773579247" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-2.5756937257247046" rms="4.306603842074309" flagged="false"/>
        <position-residual position="D076" samples="300" mean="2.1483656856580637" rms="4.129189780604358" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-3.3934257520595565" rms="4.722479111251421" flagged="false"/>
        <position-residual position="D078" samples="150" mean="3.7138295884942636" rms="4.952083848723238" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.6533790592802688" rms="3.660620768002193" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-1.3519317627651617" rms="3.79082386451067" flagged="false"/>
        <position-residual position="D081" samples="900" mean="0.13670183377689682" rms="3.495477372069202" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.3022746740898583" rms="3.532490747407463" flagged="false"/>
        <position-residual position="D083" samples="300" mean="0.3668935304158367" rms="3.375969503050855" flagged="false"/>
        <position-residual position="D084" samples="300" mean="-0.14164738019462675" rms="3.5465932498882573" flagged="false"/>
        <position-residual position="D085" samples="150" mean="0.7302761294413358" rms="3.4543425719418104" flagged="false"/>
        <position-residual position="D086" samples="150" mean="-0.45184921962209046" rms="3.476301468524036" flagged="false"/>
        <position-residual position="D087" samples="90" mean="-0.32203207770362496" rms="3.5255281508578347" flagged="false"/>
        <position-residual position="D088" samples="90" mean="0.15367757878266275" rms="3.7797688626043717" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.6135718294463004" rms="3.6318297421329198" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.7462019332597265" rms="3.6221356545030785" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.553951884576236" rms="3.6625751451164623" flagged="false"/>
        <position-residual position="D092" samples="300" mean="1.9353214093716815" rms="3.8901145433185698" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.138678778137546" rms="3.7676423291233427" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.5687105154502206" rms="4.190107296924061" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.9233446199505124" rms="3.3753573913887345" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-1.098953069653362" rms="3.5864733382363867" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.648376815021038" rms="3.6253089504993325" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.19998841499909759" rms="3.6179045072814584" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-0.9425896433531307" rms="3.90455020857265" flagged="false"/>
        <position-residual position="D100" samples="300" mean="0.8360881859553047" rms="3.531372628656633" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-1.1887507288483903" rms="3.8677759743561833" flagged="false"/>
        <position-residual position="D102" samples="150" mean="1.230284369084984" rms="3.754873099742758" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.7402457096613944" rms="3.322228961687382" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-0.2991720847785473" rms="3.4735619159586495" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="5.310509748866137e-07" sigma="4.833111934363177e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="2.000054642701588e-06" sigma="1.4808881050633194e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="0.00011008664803743532" sigma="4.355488238561667e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="6.756488561214669e-05" sigma="9.19569211866303e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="1.0644403764138986e-08" sigma="8.273842438149253e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-7.328309795000877e-09" sigma="9.392596240522088e-08" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="-4.999548814843465e-09" sigma="1.007795501721123e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="3.1416753969064146" sigma="1.1261450376656609e-05" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.9554265263162456" sigma="4.355576441193937e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="4.71238898038469" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="3.956225818075555" noise-sigma="3.5186187663218207" condition-number="13.982117481119005" rank="23" n-samples="49440" dof="49417" bias-instability="0.12120342027738401" bias-instability-data="0.0" quantisation-floor="2.1156519648518632e-107" adequacy-chi2="12.870013483756079" adequacy-dof="105" adequacy-p="1.0" adequate="true">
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
      <coefficients>0.1455332330266066 0.004358165450030114 0.00761219770647537 0.002480856041189502 288729.02809922636 32.53741688493313 -408247.4066066951 -3.341698448588952 0.0017713919131656683 9.501878266746253 -0.019796903778692757 0.002181121718412289 -6.690315696394306 2.2069196463723757 -0.0005015407096795989 -9.78302493357401 0.21540444829596136 0.27285600333560783 13.28459934307356 0.013396533743864902 -0.390627390794747 -0.20932577922951925 -6.108159413882874</coefficients>
      <covariance>
        <row>0.07445026420367916 0.0041929601276003495 0.0015160556021339708 0.0007409143887236547 0.00020116046287512154 1.377575920674872e-05 0.0002314328383118543 -0.018650385656636462 0.009215884673045717 0.004515771365771397 -0.018762049796394842 -0.005152205478810571 -0.021256832452811507 1.3354929490837854e-06 -1.9552274562762623e-06 2.4353374641376636e-05 -1.2675872073176208e-05 -1.6784876847852106e-05 7.141694122320136e-07 -1.3298896709600917e-06 1.9135949221720386e-05 1.6557818789198742e-05 -1.3490163644223783e-05</row>
        <row>0.0041929601276003495 0.002785940872669075 -7.694529005776126e-05 -9.974136393743946e-05 6.558664300919369e-05 7.057990806012915e-07 -5.125852964809319e-05 0.0015522991066141485 0.001246034041588488 0.004183241190369666 0.002378178610541635 -0.005638504093481462 -0.0007540132130184847 -9.486910151037048e-07 -3.0559262070706467e-07 2.2102909136208237e-06 -1.2263060639866294e-06 -1.2041374453482244e-06 -8.614446778137739e-07 -5.741278045094497e-08 1.1085873720374763e-06 1.3408495352407583e-06 -4.831980033725621e-07</row>
        <row>0.0015160556021339708 -7.694529005776126e-05 0.002768483315917698 4.8460443942450564e-05 5.688515593513528e-06 5.888976685234942e-06 1.857209682094328e-06 -0.00027297303416321005 0.009627011457025403 -0.0029997129427330217 0.00024959981702278654 0.005591990011877366 0.00015511881081343846 2.33527726483025e-08 -9.675946553482464e-07 -3.392479302862674e-07 -3.551541340840355e-07 5.414656042211428e-07 8.464558356892956e-07 -7.415622621193402e-07 6.662966528319353e-07 -6.369914532909846e-07 -5.528965780368626e-08</row>
        <row>0.0007409143887236547 -9.974136393743946e-05 4.8460443942450564e-05 0.0023849482393156133 -4.249554079297946e-05 -8.832674976291289e-07 4.80001795332607e-05 -0.0005591799464505046 0.0003047630029235967 0.009805296943521823 0.000171664642973066 0.004210754097201139 0.000173539342957969 3.042612091523373e-07 2.1306846299220107e-07 -3.047685340961691e-06 6.435968687392849e-07 1.0653890372165596e-06 1.599946565060998e-06 1.214758972486198e-07 -1.603472731449485e-06 -8.291558707970159e-07 -3.2743957311036173e-07</row>
        <row>0.00020116046287512154 6.558664300919369e-05 5.688515593513528e-06 -4.249554079297946e-05 23.14611761229853 0.6159640075618685 0.6717522886259549 -0.0005272290568616435 1.9102076305182365e-05 0.0005268869430920196 0.00022079282713412948 -2.5261042965987597e-05 4.780328926025987e-05 -0.16248956532178038 -0.05813840566124473 1.918857541691112 -1.1153683352515444 -1.1777222659365993 -0.3755488269268332 -0.05630345665432654 1.5018538046387537 1.122315457167499 -0.6225919931245683</row>
        <row>1.377575920674872e-05 7.057990806012915e-07 5.888976685234942e-06 -8.832674976291289e-07 0.6159640075618685 19.424742831817237 0.31775800037588675 -2.1949580795811607e-05 -0.0003822757470486469 8.343162916782014e-06 1.0685934751009345e-05 0.0005703675884767164 1.2083213671736372e-05 0.01836145441035067 -0.17371037699106912 0.09472878763082848 -0.026493849113276912 -0.07613303229740594 0.001257632130449338 -0.19686216821427677 0.0681110997515304 -0.13404031181615297 -0.029489665393970646</row>
        <row>0.0002314328383118543 -5.125852964809319e-05 1.857209682094328e-06 4.80001795332607e-05 0.6717522886259549 0.31775800037588675 12.860758081661043 -6.797619335743462e-05 3.0304009185992364e-06 -0.00021609025641425032 9.878115369889975e-05 5.121627303695377e-06 0.00037533546705757325 0.029114368759469073 -0.029949542622746194 0.5417531332597373 -0.3546633230021195 -0.44735309590846845 -0.05275015727799488 -0.0292250389255602 0.4018970985394311 0.41847957416267556 -0.44023788379199336</row>
        <row>-0.018650385656636462 0.0015522991066141485 -0.00027297303416321005 -0.0005591799464505046 -0.0005272290568616435 -2.1949580795811607e-05 -6.797619335743462e-05 0.2575574072548112 -0.051677302847338576 -0.14453155692223704 -0.078369462207406 0.11936764535983971 -0.01389222677436292 -1.5149343943844544e-05 5.807379954569327e-06 -3.139640269120637e-05 2.4092899274597373e-05 2.311897876557901e-05 -1.5606196621058295e-06 2.0697934575059992e-06 -3.884352015232674e-05 -2.6144605328478107e-05 1.6615408194424946e-05</row>
        <row>0.009215884673045717 0.001246034041588488 0.009627011457025403 0.0003047630029235967 1.9102076305182365e-05 -0.0003822757470486469 3.0304009185992364e-06 -0.051677302847338576 0.7080925799683473 0.26905098992867 -0.011269622134556631 -0.10722983429510817 -0.0415148035464927 2.920158685650518e-06 -5.521271599935123e-05 -1.827265415026179e-05 6.443949425599728e-07 5.979235666877746e-05 1.9021477873984453e-05 -3.024112975571688e-06 -1.4395522639386771e-06 -1.2064808053042088e-05 -2.899714475396874e-06</row>
        <row>0.004515771365771397 0.004183241190369666 -0.0029997129427330217 0.009805296943521823 0.0005268869430920196 8.343162916782014e-06 -0.00021609025641425032 -0.14453155692223704 0.26905098992867 1.4859840958360528 0.04655733284894526 -0.4158267627146139 -0.09239442429893373 9.704394920441684e-06 -1.9193743981064754e-05 -4.472085740342387e-05 -1.4440481736508554e-05 1.3123814148632075e-06 6.816543490316628e-05 -6.793334871263273e-07 7.64237578055883e-06 2.1543865682971996e-05 -2.194343447968539e-05</row>
        <row>-0.018762049796394842 0.002378178610541635 0.00024959981702278654 0.000171664642973066 0.00022079282713412948 1.0685934751009345e-05 9.878115369889975e-05 -0.078369462207406 -0.011269622134556631 0.04655733284894526 0.2739661014132853 -0.06931021036937582 -0.032628417852558704 2.426777437991192e-06 -4.0814041092587404e-07 1.779319378966862e-05 -2.858197265968959e-05 -8.95809097958935e-06 2.6931286731608776e-06 -1.031660748667898e-06 3.2137799692645986e-05 8.39961148839689e-06 -9.953534159487437e-06</row>
        <row>-0.005152205478810571 -0.005638504093481462 0.005591990011877366 0.004210754097201139 -2.5261042965987597e-05 0.0005703675884767164 5.121627303695377e-06 0.11936764535983971 -0.10722983429510817 -0.4158267627146139 -0.06931021036937582 1.2459497169987304 0.0008100493957185527 -4.458105324330055e-06 1.1143151799135455e-05 6.215447640059578e-07 3.2765072423360575e-06 -7.171238118745831e-05 6.90212656886178e-06 3.604152709775821e-07 1.643596421361222e-07 4.928855876063882e-05 -1.3984619583263405e-06</row>
        <row>-0.021256832452811507 -0.0007540132130184847 0.00015511881081343846 0.000173539342957969 4.780328926025987e-05 1.2083213671736372e-05 0.00037533546705757325 -0.01389222677436292 -0.0415148035464927 -0.09239442429893373 -0.032628417852558704 0.0008100493957185527 0.21980205045162893 8.821900546288653e-07 1.7725480545646622e-06 3.610629679610824e-05 -1.1664116209492296e-05 -1.8594679652211967e-05 -2.6775925502629684e-05 -1.172611148284757e-06 1.99242073693715e-05 1.3910967101336222e-05 7.518906705984211e-06</row>
        <row>1.3354929490837854e-06 -9.486910151037048e-07 2.33527726483025e-08 3.042612091523373e-07 -0.16248956532178038 0.01836145441035067 0.029114368759469073 -1.5149343943844544e-05 2.920158685650518e-06 9.704394920441684e-06 2.426777437991192e-06 -4.458105324330055e-06 8.821900546288653e-07 0.05217592338470727 -0.0017640298165108755 -0.06749731892143011 -0.016145818230765937 0.03286265102631662 0.05315092283306589 -0.001912110658620266 0.032827619052751264 -0.0348589626494871 -0.0031214552267815683</row>
        <row>-1.9552274562762623e-06 -3.0559262070706467e-07 -9.675946553482464e-07 2.1306846299220107e-07 -0.05813840566124472 -0.17371037699106912 -0.029949542622746194 5.807379954569327e-06 -5.521271599935123e-05 -1.9193743981064754e-05 -4.0814041092587404e-07 1.1143151799135455e-05 1.7725480545646622e-06 -0.0017640298165108755 0.24241501178322308 0.2165390840009873 0.0024819503155920734 -0.21843278479645567 -0.22567573329040247 -0.020975231047444615 -0.006462368056886241 0.053118393329865336 0.002785101168002135</row>
        <row>2.4353374641376636e-05 2.2102909136208237e-06 -3.392479302862674e-07 -3.047685340961691e-06 1.918857541691112 0.09472878763082848 0.5417531332597373 -3.139640269120637e-05 -1.827265415026179e-05 -4.472085740342387e-05 1.779319378966862e-05 6.215447640059578e-07 3.610629679610824e-05 -0.06749731892143011 0.2165390840009873 7.154594104301941 0.3303676795695299 -4.531691264101646 -5.569310372981814 -0.049016325341540115 -2.937733429126218 3.862520768450728 -0.10139564618343594</row>
        <row>-1.2675872073176208e-05 -1.2263060639866294e-06 -3.551541340840355e-07 6.435968687392849e-07 -1.1153683352515444 -0.026493849113276912 -0.3546633230021195 2.4092899274597373e-05 6.443949425599728e-07 -1.4440481736508554e-05 -2.858197265968959e-05 3.2765072423360575e-06 -1.1664116209492296e-05 -0.016145818230765937 0.0024819503155920734 0.3303676795695299 0.28732305245860773 -0.15347147552725368 -0.37502063075953457 0.0023262814030887416 -0.30182744172209786 0.15572057797105485 0.03316300211489089</row>
        <row>-1.6784876847852106e-05 -1.2041374453482244e-06 5.414656042211428e-07 1.0653890372165596e-06 -1.1777222659365993 -0.07613303229740594 -0.44735309590846845 2.311897876557901e-05 5.979235666877746e-05 1.3123814148632073e-06 -8.95809097958935e-06 -7.171238118745831e-05 -1.8594679652211967e-05 0.03286265102631662 -0.21843278479645567 -4.531691264101646 -0.15347147552725368 3.606620903431458 3.7266724262325246 0.04708221398133157 1.6962593754290518 -2.464817534447145 0.06837700970094518</row>
        <row>7.141694122320136e-07 -8.614446778137739e-07 8.464558356892956e-07 1.599946565060998e-06 -0.3755488269268332 0.0012576321304493376 -0.05275015727799488 -1.5606196621058295e-06 1.9021477873984453e-05 6.816543490316628e-05 2.6931286731608776e-06 6.90212656886178e-06 -2.6775925502629684e-05 0.05315092283306589 -0.22567573329040247 -5.569310372981814 -0.37502063075953457 3.7266724262325246 4.880009643657783 0.03969874282431634 2.4408822619107773 -3.066936752773657 0.030648158178057102</row>
        <row>-1.3298896709600917e-06 -5.741278045094497e-08 -7.415622621193402e-07 1.214758972486198e-07 -0.05630345665432654 -0.19686216821427677 -0.0292250389255602 2.0697934575059992e-06 -3.024112975571688e-06 -6.793334871263273e-07 -1.031660748667898e-06 3.604152709775821e-07 -1.1726111482847572e-06 -0.001912110658620266 -0.020975231047444615 -0.049016325341540115 0.0023262814030887416 0.04708221398133157 0.03969874282431634 0.06116096679381772 -0.006505509548804795 -0.024692980430235344 0.002716514679017181</row>
        <row>1.9135949221720386e-05 1.1085873720374763e-06 6.662966528319353e-07 -1.603472731449485e-06 1.5018538046387537 0.0681110997515304 0.4018970985394311 -3.884352015232674e-05 -1.4395522639386771e-06 7.64237578055883e-06 3.2137799692645986e-05 1.6435964213612221e-07 1.99242073693715e-05 0.032827619052751264 -0.006462368056886241 -2.937733429126218 -0.30182744172209786 1.6962593754290518 2.4408822619107773 -0.006505509548804795 1.9457479052631355 -1.7028141679876754 -0.03603813140553418</row>
        <row>1.6557818789198742e-05 1.3408495352407583e-06 -6.369914532909846e-07 -8.291558707970159e-07 1.122315457167499 -0.13404031181615297 0.41847957416267556 -2.6144605328478107e-05 -1.2064808053042088e-05 2.1543865682971996e-05 8.39961148839689e-06 4.928855876063882e-05 1.3910967101336222e-05 -0.0348589626494871 0.053118393329865336 3.862520768450728 0.15572057797105485 -2.464817534447145 -3.066936752773657 -0.024692980430235344 -1.7028141679876754 2.481355574251439 -0.06569401957632084</row>
        <row>-1.3490163644223783e-05 -4.831980033725621e-07 -5.528965780368626e-08 -3.2743957311036173e-07 -0.6225919931245683 -0.029489665393970646 -0.44023788379199336 1.6615408194424946e-05 -2.899714475396874e-06 -2.194343447968539e-05 -9.953534159487437e-06 -1.3984619583263405e-06 7.518906705984211e-06 -0.0031214552267815683 0.002785101168002135 -0.10139564618343594 0.03316300211489089 0.06837700970094518 0.030648158178057102 0.002716514679017181 -0.03603813140553418 -0.06569401957632084 0.06968680272240554</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="21.17232300032986" rms-held-out="22.62606502056161" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="18.522341555665637" rms-held-out="23.06873731163221" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="3.9553054724131873" rms-held-out="4.314965368939374" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.16078883169188896" rms="3.3862659447239" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.008684971258343666" rms="3.613595913868312" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.05251154725483076" rms="3.680409415078043" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.0919853277439131" rms="3.690102613819859" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.19985529793598866" rms="3.3655677292416923" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.1309482305636358" rms="3.4260898177204506" flagged="false"/>
        <position-residual position="S07" samples="500" mean="-0.013577919485541656" rms="3.6063638695918567" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.11761852954837693" rms="3.465809302095706" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.08698892817675485" rms="3.540977700244008" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.08091556501439001" rms="3.714432840779544" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.031435118301201825" rms="3.4523447346206035" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.20536176641576986" rms="3.6276021632898785" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.2825015729657263" rms="3.4681498149197814" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.013849121646313023" rms="3.3802058810330435" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.09807752647023449" rms="3.3395501495259086" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.12042820980543212" rms="3.5701544719685367" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.32977130343729755" rms="3.548339486657208" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.27735185192116063" rms="3.4838524724454243" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.07980469708657445" rms="3.5955484685478907" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.027318447083064967" rms="3.3396560148540795" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.07873824390120276" rms="3.55978927902378" flagged="false"/>
        <position-residual position="S22" samples="500" mean="0.23228543454478512" rms="3.407030455264769" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.07083766260927149" rms="3.482510872121428" flagged="false"/>
        <position-residual position="S24" samples="500" mean="0.13361513556213822" rms="3.4854636713716123" flagged="false"/>
        <position-residual position="D001" samples="900" mean="-0.06767636307631619" rms="3.5491778439870236" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.11721332446904853" rms="3.6225044470488714" flagged="false"/>
        <position-residual position="D003" samples="300" mean="-0.01835184230003506" rms="3.4478691632475873" flagged="false"/>
        <position-residual position="D004" samples="300" mean="0.24860837910091504" rms="3.5494908174709154" flagged="false"/>
        <position-residual position="D005" samples="150" mean="0.052633152226917446" rms="3.444023030474458" flagged="false"/>
        <position-residual position="D006" samples="150" mean="0.17249189130961895" rms="3.4837049709151073" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.2299051604932174" rms="3.710754177242278" flagged="false"/>
        <position-residual position="D008" samples="90" mean="-0.2926888900110498" rms="3.578872680425804" flagged="false"/>
        <position-residual position="D009" samples="900" mean="0.24013172887498513" rms="3.5145641329780646" flagged="false"/>
        <position-residual position="D010" samples="900" mean="-0.16756049654213712" rms="3.5631465680534236" flagged="false"/>
        <position-residual position="D011" samples="300" mean="0.5572940176934935" rms="3.5091935389547646" flagged="false"/>
        <position-residual position="D012" samples="300" mean="0.045312902599107474" rms="3.818183608112066" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-0.03868605336174369" rms="3.5938809762729593" flagged="false"/>
        <position-residual position="D014" samples="150" mean="0.3847467532614246" rms="3.3266973912827185" flagged="false"/>
        <position-residual position="D015" samples="90" mean="-0.21207282901741564" rms="3.353019717659454" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.3104698568349704" rms="3.865899483149679" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.1619683891482602" rms="3.6585527643228506" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.994571713263241" rms="3.644074812711053" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.376221595659924" rms="4.142301901785629" flagged="false"/>
        <position-residual position="D020" samples="300" mean="2.5074152799248317" rms="4.352496911528975" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-5.941891385548004" rms="7.061329925565282" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.949994201985675" rms="6.763447958489271" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.222823829907114" rms="10.858857399328022" flagged="false"/>
        <position-residual position="D024" samples="90" mean="9.748538416433192" rms="10.338289982374807" flagged="false"/>
        <position-residual position="D025" samples="900" mean="-0.997605341556195" rms="3.614187010054843" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.12696233464915" rms="3.586111796204554" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.154753719357757" rms="4.72925551500438" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.21493274090804" rms="4.626382848854818" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-5.975487191620218" rms="6.989710860313972" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.065940559213928" rms="7.109642627052354" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.730231861176904" rms="10.317357816045982" flagged="false"/>
        <position-residual position="D032" samples="90" mean="10.053928123095858" rms="10.820313068537411" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-0.51400511036627" rms="3.593397851061903" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.27063025944516994" rms="3.675645884119438" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.9375690590240993" rms="3.914398250376283" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.2661292615230195" rms="3.726792931303292" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-3.5402431957190856" rms="4.994836535996217" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.393250870052725" rms="5.842229897553022" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.554230485111475" rms="11.166006920534318" flagged="false"/>
        <position-residual position="D040" samples="90" mean="10.51827414194122" rms="11.115541265270274" flagged="false"/>
        <position-residual position="D041" samples="900" mean="-1.6883310571720358" rms="4.1455105584570004" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.4903518125938717" rms="3.7794403981117637" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-4.238303769438062" rms="5.48737575770735" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.1312859620084055" rms="5.430496388816567" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.700094164349139" rms="8.615962105339028" flagged="false"/>
        <position-residual position="D046" samples="150" mean="8.012987874099053" rms="8.634866587493752" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.314490725053474" rms="9.971191768841987" flagged="false"/>
        <position-residual position="D048" samples="90" mean="8.46840926609002" rms="9.276913083559014" flagged="false"/>
        <position-residual position="D049" samples="900" mean="0.5633382347441511" rms="3.5536284014529382" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.24327174428617582" rms="3.5663643564376484" flagged="false"/>
        <position-residual position="D051" samples="300" mean="0.5239671924209688" rms="3.6117585636267933" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-0.8514490478264634" rms="3.5546397903865152" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.6569579188362695" rms="3.768209198188378" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.3624154416611418" rms="4.062948745529625" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.9300714129349217" rms="3.503771895654972" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.2886715673375875" rms="4.057904656139194" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.12104189254750963" rms="3.589253918517614" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.3496626118576387" rms="3.664276522792293" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.6268013299850281" rms="3.6471722652427285" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.10618042747955769" rms="3.5092124520804004" flagged="false"/>
        <position-residual position="D061" samples="150" mean="1.185567769978661" rms="3.683218472232146" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.8679230603156611" rms="3.7347921047537374" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.32361443212721497" rms="4.091714810843657" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.4863032272551209" rms="3.3445259632413102" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.1439725274030934" rms="3.703213944808889" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.3701332728523994" rms="3.4316146000133814" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.5432096881850157" rms="3.612473645858571" flagged="false"/>
        <position-residual position="D068" samples="300" mean="1.043961623479845" rms="3.7754109387162096" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.8010546599398367" rms="3.578876587162509" flagged="false"/>
        <position-residual position="D070" samples="150" mean="1.7593851946876384" rms="4.245180680935115" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.5613335594534874" rms="3.5873038331987908" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.5084957275539637" rms="3.8621241714099397" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.6350560513383243" rms="3.503014697587929" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.6124922638264252" rms="3.651861051127179" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.3789137793355621" rms="3.794847131112144" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.5214689215645194" rms="3.5961166021026454" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.3497068603755906" rms="4.171697813057449" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.0132883907062933" rms="4.131059445670266" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.979933702852577" rms="3.6488251138302035" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8642896222881973" rms="3.2625966512233653" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.12754363445128547" rms="3.6203497538911082" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.014075887895160122" rms="3.5532640692569233" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.7078909779229434" rms="3.7715384013081596" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.7599997129436815" rms="3.4644765392425305" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.7903983696887735" rms="3.965301606444134" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.443423306918703" rms="3.4273079462248126" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.4734080859052483" rms="3.5159213097291095" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.10389042290626094" rms="3.264166570354445" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.3385721937956987" rms="3.5858475639434815" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.5017947965388885" rms="3.5858870052694667" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.1343287363124546" rms="3.4720356774214305" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.12420483092137147" rms="3.53450482464331" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.6774527645902708" rms="3.6568828398116797" flagged="false"/>
        <position-residual position="D094" samples="150" mean="0.7656177276803646" rms="3.4125949314667463" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.12014753377297893" rms="4.154561884554432" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.5209768577769864" rms="3.667526982239096" flagged="false"/>
        <position-residual position="D097" samples="900" mean="0.2667437379423063" rms="3.515860114839315" flagged="false"/>
        <position-residual position="D098" samples="900" mean="-0.46213878234266303" rms="3.5590667579566446" flagged="false"/>
        <position-residual position="D099" samples="300" mean="0.6317456867545843" rms="3.6373743346728413" flagged="false"/>
        <position-residual position="D100" samples="300" mean="-0.7909272487740964" rms="3.5924948883026104" flagged="false"/>
        <position-residual position="D101" samples="150" mean="0.9770280461525545" rms="3.2671041345700442" flagged="false"/>
        <position-residual position="D102" samples="150" mean="-0.8231557714752853" rms="3.514610546570853" flagged="false"/>
        <position-residual position="D103" samples="90" mean="-0.039940644055604935" rms="2.907177627217465" flagged="false"/>
        <position-residual position="D104" samples="90" mean="0.7435207788366824" rms="3.705502516980715" flagged="false"/>
      </residuals>
      <flagged-positions/>
      <parameters>
        <physical-parameter name="mu" value="-2.910487721488708e-07" sigma="5.456783406833892e-07" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="beta" value="1.99987842017954e-06" sigma="1.582550163278944e-11" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="delta_1" value="-8.88428329050387e-05" sigma="9.021685235310712e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="delta_2" value="-6.507087817913772e-05" sigma="8.814163345172252e-06" unit="rad" nominal="0.0" coverage-factor="2.0"/>
        <physical-parameter name="tau" value="-9.810971936170114e-10" sigma="1.0222195369329354e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="rho" value="-1.7822176103584575e-08" sigma="1.0253184778800498e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="epsilon" value="3.707061528353866e-09" sigma="1.0388224645313206e-07" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_x" value="4.712309280143391" sigma="1.0795798468044002e-05" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
        <physical-parameter name="alpha_z" value="0.9552275967190085" sigma="9.021671218333423e-06" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true" coverage-factor="2.0"/>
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
        <coefficients>-0.2231973094926749 -0.004415778795907875 0.004924018659066882 -0.0015943398958807834 288689.56219812075 -408210.1300313988 41.958053887800396 2.874751835515857 -8.130941887394236 -0.03528046781087775 5.721581215288428 0.014992112470367237 0.016744123433462498 2.53444346711649 -10.583154293614161 -0.50361467729942 13.845351066831626 0.5621554144107636 0.19821583928722725 -6.498352703812929 0.0056562179944078346 -0.4889698179545386 0.055240222134952686</coefficients>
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
        <coefficients>0.2359994420907321 0.0019625426426394736 -0.0038805767159494175 0.013501363153774973 288652.61495744466 -47.5942790764607 408290.84454456525 -2.384474516870317 0.006359533812451791 -6.732817178553992 0.0293781676641893 0.014641274416278102 -4.822542964112303 2.2803223289393824 0.10027104037344432 7.68021302444957 -0.9844986012430222 1.1496650859625854 12.338335405984882 0.09753745485360021 0.39111754085153894 -1.0472153837777807 5.585875347345272</coefficients>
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
        <coefficients>-0.26551823312651734 0.00048595704153063003 -0.006861785855241747 0.0008233188462329542 288622.3774667267 408268.8599056852 -33.781519618866696 1.8965296546299035 5.403911164704284 -0.008043105480783944 3.8283259324637955 -0.056992623133680524 -0.010537001757795417 -2.621814257930531 -11.057689610912364 -0.6195982205440987 -16.98185824666602 0.7211710709382111 0.30725598143511273 -7.906054442907043 0.07925487568855662 -0.8143331692676831 0.10950074676432399</coefficients>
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
        <coefficients>0.1455332330266066 0.004358165450030114 0.00761219770647537 0.002480856041189502 288729.02809922636 32.53741688493313 -408247.4066066951 -3.341698448588952 0.0017713919131656683 9.501878266746253 -0.019796903778692757 0.002181121718412289 -6.690315696394306 2.2069196463723757 -0.0005015407096795989 -9.78302493357401 0.21540444829596136 0.27285600333560783 13.28459934307356 0.013396533743864902 -0.390627390794747 -0.20932577922951925 -6.108159413882874</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>8.660246582300108e-07 8.660281385853257e-07 8.659320099300799e-07 8.661376375946286e-07</row>
          <row>-1.2246446527255941e-06 1.2954182103584536e-10 1.2248978688391808e-06 -9.766596813451883e-11</row>
          <row>-6.557727335008685e-11 1.2247898596015548e-06 1.7480683386309787e-10 -1.2245748886582112e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>1.732307744302188e-06 -3.471224525147978e-11 1.7320585460944777e-06 0.0</row>
          <row>-1.2247423350945495e-06 2.271993561909955e-10 1.2248002041228465e-06 0.0</row>
          <row>-1.2248461059424186e-06 2.4492590121858606e-06 -1.2243843862442227e-06 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="11">
        <pinv>
          <row>-6.386644778485074e-11 1.731896477484888e-06 0.0 1.7320807464616348e-06</row>
          <row>-2.4497639183704376e-06 1.2249373452639788e-06 0.0 1.224815902792089e-06</row>
          <row>-2.404157030528232e-10 1.2249646535820634e-06 0.0 -1.2244000795837902e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>1.7322730232297937e-06 0.0 1.7320238312966843e-06 3.471524274478427e-11</row>
          <row>-1.2245150779627523e-06 0.0 1.2250274201859858e-06 -2.2721897544210834e-10</row>
          <row>1.2250357399670775e-06 0.0 1.2250547305121672e-06 -2.44947051202755e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="14">
        <pinv>
          <row>0.0 1.7318326272738764e-06 6.385490619278465e-11 1.7320168907369923e-06</row>
          <row>0.0 -1.2242037693635515e-06 2.449321210528545e-06 -1.2245367014963725e-06</row>
          <row>0.0 1.224724298999921e-06 2.4037225645079397e-10 -1.2246404549211724e-06</row>
        </pinv>
      </mask-table>
    </masks>
    <limits step-tolerance="0.39562258180755555" false-alarm="1e-06">
      <residual-sigma>4.034188230333212 4.102284857917158 4.01149630068877 3.956225818075555</residual-sigma>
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
        <coefficients>-0.18058334859999606 -0.009174372722227918 0.021808563556909875 -0.0033086757947790985 288689.28856994153 -408210.4456767398 41.86505205729563</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="3.6118311331138506e-07" sigma-noise="9.31030746779238e-08" sigma-stand="2.6426690926061085e-10" sigma-total="9.31034497480541e-08" unit="rad/s" sigma-model="6.196557188722633e-14" formula-value="3.6112350980007245e-07" sigma-noise-corrected="9.310307469675265e-08" coverage-factor="2.14" effective-dof="19.292551803567086">
            <stand-contributions>1.6543612251060555e-29 3.0773772419223636e-21 2.6194368878539794e-12 1.3204215662131979e-20 4.97349516687971e-11 2.4917261962392106e-10 7.259138708073816e-11 2.6194368878539793e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.0000909060083348e-06" sigma-noise="2.2091528670444124e-13" sigma-stand="1.5227498288497112e-11" sigma-total="1.5229403386238788e-11" unit="rad/s per reading unit" sigma-model="3.4314088327409303e-13" formula-value="1.9997610141213092e-06" sigma-noise-corrected="2.4088041555718156e-13" coverage-factor="2.0">
            <stand-contributions>7.888609052210119e-36 1.706107957870206e-20 1.4505418284844634e-11 7.30721883056502e-20 7.943381306244249e-21 3.956653764760017e-12 1.9262304891950953e-12 1.4505418284844632e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="4.620886078180371e-08" sigma-noise="1.6429007920370516e-08" sigma-stand="5.480259382824427e-11" sigma-total="1.6429099305343188e-08" unit="rad/s/(m/s^2)" sigma-model="1.0616511486028201e-12" formula-value="4.518872505607375e-08" sigma-noise-corrected="1.6429007902503964e-08" coverage-factor="2.14" effective-dof="19.292670349198694">
            <stand-contributions>9.415468723369463e-14 8.421833096411096e-12 4.487438485702161e-11 2.0267882787150706e-11 7.1661171428739866e-12 1.7995912184344015e-11 1.0608839197095911e-11 4.4874384857021605e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.1891976023607308e-08" sigma-noise="1.6429007920376342e-08" sigma-stand="3.577380785489253e-11" sigma-total="1.6429046849993806e-08" unit="rad/s/(m/s^2)" sigma-model="1.1120579017668966e-12" formula-value="-1.1704810933138742e-08" sigma-noise-corrected="1.642900790169519e-08" coverage-factor="2.14" effective-dof="19.29242397320757">
            <stand-contributions>2.423096488745843e-14 4.636276735789369e-21 4.6620436977039465e-12 2.825946289620413e-20 9.479546637899646e-12 2.9367816329337874e-11 1.7478052034811496e-11 4.662043697703945e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.5395287816740566e-09" sigma-noise="1.6429007920397803e-08" sigma-stand="4.219041457286337e-11" sigma-total="1.642906207509995e-08" unit="rad/s/(m/s^2)" sigma-model="9.998407157522055e-13" formula-value="-2.3655536810858423e-09" sigma-noise-corrected="1.642900790176953e-08" coverage-factor="2.14" effective-dof="19.2924954612937">
            <stand-contributions>5.1745170539595596e-15 2.212940117610196e-21 4.847889447713731e-12 3.696387095886517e-20 9.479065526978382e-12 3.7144818407784206e-11 1.693232957463958e-11 4.847889447713731e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.00010255752236121296" sigma-noise="1.352826751032688e-07" sigma-stand="1.0923339859286572e-05" sigma-total="1.0924411971589517e-05" unit="rad" sigma-model="2.1509700037757802e-07" formula-value="0.00010418618191154749" sigma-noise-corrected="1.5304654040369387e-07" coverage-factor="2.0">
            <stand-contributions>6.410649747285964e-29 9.687227692189299e-16 9.975777894175824e-07 9.166455835246363e-15 2.568773108218364e-14 2.666417470708864e-06 1.0545352459400241e-05 9.975777894175823e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552498048259654" sigma-noise="1.1045262294868944e-07" sigma-stand="6.9258198100380855e-06" sigma-total="6.926757415826614e-06" unit="rad" sigma-model="1.6586068378678047e-07" formula-value="0.9552908115872578" sigma-noise-corrected="1.139660326281901e-07" coverage-factor="2.0">
            <stand-contributions>1.757758801675184e-29 2.9160436415031146e-16 7.190036742690232e-07 9.288271410134923e-16 1.2707082684401869e-14 6.815781824403398e-06 9.949684501529656e-07 7.190036742690231e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.18933334605568497 0.003383195993951151 0.0016426436027545655 0.0037729044600051213 288652.11318793835 -47.72059502524611 408290.8273721288</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.7865045256477745e-07" sigma-noise="8.279236953215325e-08" sigma-stand="2.696805517458629e-10" sigma-total="8.27928087652201e-08" unit="rad/s" sigma-model="6.244999373434768e-14" formula-value="-3.785962024669021e-07" sigma-noise-corrected="8.279236954958057e-08" coverage-factor="2.15" effective-dof="18.511288430116398">
            <stand-contributions>2.4815418376590834e-29 1.880268163390042e-21 2.7376640520176464e-12 1.3387194497690304e-20 4.973495166899329e-11 2.550464363041548e-10 7.209563196533016e-11 2.737664052017646e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9999142277526342e-06" sigma-noise="2.197969886599669e-13" sigma-stand="1.4832413910219354e-11" sigma-total="1.483407374207485e-11" unit="rad/s per reading unit" sigma-model="3.298412664308281e-13" formula-value="1.9996278299308222e-06" sigma-noise-corrected="2.2190399105463498e-13" coverage-factor="2.0">
            <stand-contributions>3.1554436208840475e-35 9.919140595745195e-21 1.4459492842219516e-11 7.073548841978767e-20 7.007781649424479e-21 2.1726391549895177e-12 2.0279149192053522e-12 1.4459492842219514e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-1.0066858761848675e-08" sigma-noise="1.4609576534021752e-08" sigma-stand="6.183215857260241e-11" sigma-total="1.4609707363211052e-08" unit="rad/s/(m/s^2)" sigma-model="1.0111741289088807e-12" formula-value="-1.0944854423212579e-08" sigma-noise-corrected="1.460957651757331e-08" coverage-factor="2.15" effective-dof="18.51155885504284">
            <stand-contributions>2.051212520956338e-14 8.421833118793502e-12 4.4329070196748576e-11 2.0267882777895557e-11 7.165339221502376e-12 3.4492888784253094e-11 1.0755578814059688e-11 4.432907019674857e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.4968195892065897e-09" sigma-noise="1.4609576534029723e-08" sigma-stand="3.317499866887829e-11" sigma-total="1.4609614184610633e-08" unit="rad/s/(m/s^2)" sigma-model="1.0888994013862965e-12" formula-value="1.6508964063213563e-09" sigma-noise-corrected="1.4609576518251292e-08" coverage-factor="2.15" effective-dof="18.511086621482843">
            <stand-contributions>3.0499038037854124e-15 3.744572143679626e-21 7.084214732243948e-12 1.67793862092332e-20 9.479325965303527e-12 2.5637823689825393e-11 1.7399337450456148e-11 7.084214732243947e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-3.1503260548588322e-09" sigma-noise="1.4609576534017947e-08" sigma-stand="4.753152438747828e-11" sigma-total="1.4609653838624732e-08" unit="rad/s/(m/s^2)" sigma-model="1.0650247517627743e-12" formula-value="-3.0163272131675718e-09" sigma-noise-corrected="1.460957651811413e-08" coverage-factor="2.15" effective-dof="18.51128759046196">
            <stand-contributions>6.419071133997651e-15 8.418733635565112e-21 5.803804079198595e-12 3.767195956304127e-20 9.479874247605507e-12 4.30113141968392e-11 1.6893301083438783e-11 5.803804079198594e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5706794478654453" sigma-noise="1.3459513789953355e-07" sigma-stand="1.111317133970195e-05" sigma-total="1.1114071952317946e-05" unit="rad" sigma-model="2.0680711947416406e-07" formula-value="1.5706823776886107" sigma-noise-corrected="1.414854611881341e-07" coverage-factor="2.0">
            <stand-contributions>0.0 6.568325002216745e-16 1.169766851872847e-06 2.927248709921023e-15 1.2371815980019575e-14 3.42696205088534e-06 1.0506020668871095e-05 1.1697668518728469e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554033288168406" sigma-noise="1.0990320765253999e-07" sigma-stand="2.7759358118959546e-06" sigma-total="2.7790008750177105e-06" unit="rad" sigma-model="1.8217657298295933e-07" formula-value="0.9554365287412014" sigma-noise-corrected="1.3048460285699583e-07" coverage-factor="2.0">
            <stand-contributions>5.37667398159468e-29 1.4020356679862517e-15 1.1480914002289073e-06 6.273962934826789e-15 9.823500924566113e-15 2.1611483591165184e-06 1.3053591075800035e-06 1.148091400228907e-07</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.25758334346195183 0.0033774042917445856 -0.01319676572391775 -0.004971439701132307 288622.1389396071 408268.9936554574 -33.96258828177086</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="5.151807913039574e-07" sigma-noise="7.971673934423667e-08" sigma-stand="2.632008504897259e-10" sigma-total="7.971717386453878e-08" unit="rad/s" sigma-model="8.479178730180609e-14" formula-value="5.152808433671577e-07" sigma-noise-corrected="7.971673936044679e-08" coverage-factor="2.0">
            <stand-contributions>1.6543612251060555e-29 3.8259950763119834e-21 3.7322817570044185e-12 1.5854940752228997e-20 4.9734951668679147e-11 2.4807399613383545e-10 7.243166087308915e-11 3.732281757004418e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.0000547565687444e-06" sigma-noise="2.1810601388720172e-13" sigma-stand="1.4820282114017052e-11" sigma-total="1.482197381905047e-11" unit="rad/s per reading unit" sigma-model="3.291818359455198e-13" formula-value="2.000443261211864e-06" sigma-noise-corrected="2.2393292201866054e-13" coverage-factor="2.0">
            <stand-contributions>3.944304526105059e-35 1.4832162201762126e-20 1.448960857736561e-11 6.160375825816886e-20 7.985091301643785e-21 1.9189830239189195e-12 1.9773775058002983e-12 1.4489608577365607e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.7652437618835656e-08" sigma-noise="1.4066849531689755e-08" sigma-stand="5.354984816386829e-11" sigma-total="1.4066951442744057e-08" unit="rad/s/(m/s^2)" sigma-model="1.0138210194689159e-12" formula-value="1.8847584998734435e-08" sigma-noise-corrected="1.4066849516017464e-08" coverage-factor="2.0">
            <stand-contributions>3.596842066204473e-14 8.421833103509677e-12 4.461997831403323e-11 2.0267882750815864e-11 7.165218808028414e-12 1.4475481917096448e-11 1.0683574960214307e-11 4.461997831403322e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.641267641080353e-09" sigma-noise="1.406684953174614e-08" sigma-stand="3.9955543353992094e-11" sigma-total="1.4066906261448504e-08" unit="rad/s/(m/s^2)" sigma-model="1.0219407605421126e-12" formula-value="-7.911606707640702e-09" sigma-noise-corrected="1.406684951660941e-08" coverage-factor="2.0">
            <stand-contributions>1.5569766331443176e-14 4.404570631832971e-21 4.9850196266960905e-12 2.8358015933342914e-20 9.47984073178936e-12 3.464145560149082e-11 1.677642545119893e-11 4.98501962669609e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.1706112590657126e-08" sigma-noise="1.4066849531709621e-08" sigma-stand="2.7431154384604618e-11" sigma-total="1.4066876263023966e-08" unit="rad/s/(m/s^2)" sigma-model="1.11245504221347e-12" formula-value="-2.1956015146260964e-08" sigma-noise-corrected="1.4066849516895964e-08" coverage-factor="2.0">
            <stand-contributions>4.4228146019074105e-14 5.902784034131359e-21 7.091586010449188e-12 2.63037984387448e-20 9.479450499137463e-12 1.7506548466949266e-11 1.7473796258593522e-11 7.091586010449187e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1416758403826464" sigma-noise="1.3354802487777212e-07" sigma-stand="1.1317912673679526e-05" sigma-total="1.1318926963884309e-05" unit="rad" sigma-model="2.1424817737347417e-07" formula-value="3.1416725912190095" sigma-noise-corrected="1.5152664686981008e-07" coverage-factor="2.0">
            <stand-contributions>2.7917345673664684e-29 1.4604164105209983e-15 1.3054266718632493e-06 7.728037029094928e-15 1.7725496877226955e-14 3.893894394961316e-06 1.0545688860684086e-05 1.3054266718632492e-07</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9554270703088343" sigma-noise="1.0905002134110572e-07" sigma-stand="4.90261785344813e-06" sigma-total="4.904083371770344e-06" unit="rad" sigma-model="1.7151508185804455e-07" formula-value="0.9553680105417663" sigma-noise-corrected="1.1988286085191544e-07" coverage-factor="2.0">
            <stand-contributions>4.135903062765139e-30 1.9835731983846966e-16 9.171398813122279e-07 1.2486012682761625e-16 1.3381794456741103e-14 4.716596724511266e-06 9.694432101807753e-07 9.171398813122277e-08</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>0.15750001781681533 0.001028382326584089 0.0005308479066650131 0.007240592838229696 288729.02554861177 32.52400951051842 -408247.64220727247</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.1498076656916363e-07" sigma-noise="7.851576906940008e-08" sigma-stand="2.696437249535547e-10" sigma-total="7.8516232098435e-08" unit="rad/s" sigma-model="5.734675007747897e-14" formula-value="-3.149326798482968e-07" sigma-noise-corrected="7.851576908619636e-08" coverage-factor="2.0">
            <stand-contributions>1.6543612251060555e-29 2.9610973395488572e-21 2.277629804476829e-12 1.6597960155940587e-20 4.973495166889262e-11 2.549532270457343e-10 7.230342685368317e-11 2.2776298044768285e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9998776567473824e-06" sigma-noise="2.1327561295999387e-13" sigma-stand="1.5532592204702568e-11" sigma-total="1.5534759686555625e-11" unit="rad/s per reading unit" sigma-model="3.6410602090875745e-13" formula-value="1.999572570465391e-06" sigma-noise-corrected="2.59495513346188e-13" coverage-factor="2.0">
            <stand-contributions>3.9443045261050593e-36 1.879132663972983e-20 1.4461140734269187e-11 1.0540630355798975e-19 7.679299984839843e-21 4.845344821891721e-12 2.5628532741557927e-12 1.4461140734269185e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.0634754238348163e-08" sigma-noise="1.3854925808923168e-08" sigma-stand="5.864256838773354e-11" sigma-total="1.3855049899220084e-08" unit="rad/s/(m/s^2)" sigma-model="1.1200566661433052e-12" formula-value="9.69667793232932e-09" sigma-noise-corrected="1.3854925794065133e-08" coverage-factor="2.0">
            <stand-contributions>2.166926304128189e-14 8.421833091401803e-12 4.4484639874823896e-11 2.0267882885291185e-11 7.166228190334387e-12 2.7713199385040124e-11 1.1797785597734206e-11 4.448463987482389e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.851093583886724e-09" sigma-noise="1.3854925808939182e-08" sigma-stand="2.9686615049043197e-11" sigma-total="1.3854957596900416e-08" unit="rad/s/(m/s^2)" sigma-model="9.873923090875298e-13" formula-value="-7.668450263957983e-09" sigma-noise-corrected="1.3854925792540193e-08" coverage-factor="2.0">
            <stand-contributions>1.599730545887884e-14 6.871431722232924e-21 4.8158563784151856e-12 8.943969898994487e-21 9.479077242706299e-12 2.2082762880664477e-11 1.674422700381697e-11 4.815856378415185e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-6.348089370448841e-09" sigma-noise="1.3854925808942972e-08" sigma-stand="2.9080647842602578e-11" sigma-total="1.3854956313245423e-08" unit="rad/s/(m/s^2)" sigma-model="1.0315270543946873e-12" formula-value="-6.162936138516421e-09" sigma-noise-corrected="1.3854925794022148e-08" coverage-factor="2.0">
            <stand-contributions>1.293479993000643e-14 1.4192006077273778e-21 4.331382487081761e-12 1.9499239112533808e-21 9.479450976446451e-12 2.1170093267233533e-11 1.699125036265154e-11 4.3313824870817603e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="4.712309313030664" sigma-noise="1.3062029357746867e-07" sigma-stand="1.0747519866027954e-05" sigma-total="1.0748405546372672e-05" unit="rad" sigma-model="2.0454788508632972e-07" formula-value="4.712308927787287" sigma-noise-corrected="1.3798013853190148e-07" coverage-factor="2.0">
            <stand-contributions>1.6543612251060555e-29 1.1638381145554802e-15 9.767705668637249e-07 1.5207534213371684e-15 2.269859331787851e-14 2.041853687928687e-06 1.0506017096886116e-05 9.767705668637248e-08</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552278729481116" sigma-noise="1.0664433008710501e-07" sigma-stand="9.287657333365127e-06" sigma-total="9.288256973913214e-06" unit="rad" sigma-model="1.6100201777085386e-07" formula-value="0.9552699051007358" sigma-noise-corrected="1.055408519788564e-07" coverage-factor="2.0">
            <stand-contributions>3.4121200267812397e-29 6.114637544703327e-16 6.861529129423854e-07 7.180311345418716e-16 6.988746681946505e-15 9.203029589347323e-06 1.0437007432544804e-06 6.861529129423853e-08</stand-contributions>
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
      <normalised-error channel="G1" parameter="mu" value="0.007719699373906595"/>
      <normalised-error channel="G1" parameter="beta" value="0.6602172181043395"/>
      <normalised-error channel="G1" parameter="tau" value="0.0013622240114683545"/>
      <normalised-error channel="G1" parameter="rho" value="0.0013622186964244345"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.0013622186988179348"/>
      <normalised-error channel="G1" parameter="alpha_x" value="1.0"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.24263180759984776"/>
      <normalised-error channel="G2" parameter="mu" value="0.006864789925450399"/>
      <normalised-error channel="G2" parameter="beta" value="0.7986553361778312"/>
      <normalised-error channel="G2" parameter="tau" value="0.0012113671588588194"/>
      <normalised-error channel="G2" parameter="rho" value="0.0012113612586890329"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.0012113612565345488"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.9999697602580017"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.6803834743090081"/>
      <normalised-error channel="G3" parameter="mu" value="0.006609772312982638"/>
      <normalised-error channel="G3" parameter="beta" value="0.6602152684245102"/>
      <normalised-error channel="G3" parameter="tau" value="0.001166366259302021"/>
      <normalised-error channel="G3" parameter="rho" value="0.0011663601066243235"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.001166360101981534"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.9999642193618958"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.24256576604719285"/>
      <normalised-error channel="G4" parameter="mu" value="0.006510195662410512"/>
      <normalised-error channel="G4" parameter="beta" value="0.7986839594576574"/>
      <normalised-error channel="G4" parameter="tau" value="0.0011487956757785136"/>
      <normalised-error channel="G4" parameter="rho" value="0.0011487894236031737"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.0011487894245804256"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.9999999688454404"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.6802543369212829"/>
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
      <budget-entry position="S01" channel="G1" sigma-stand="0.00039009008359435995" sigma-channel="0.5163043764101898" sigma-noise="0.15527535281058666" total="0.5391482138160529">
        <stand>8.832221768437812e-08 2.3866788954823836e-05 0.0 5.74195836151975e-05 0.00024362773300550854 0.00017203106911682306 0.00024362773300550854 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00013047108401072303 0.236073883092926 0.2851608411477726 0.267167299223575 0.00018365478639667575 0.00014964770964819314</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00019948366113603494" sigma-channel="0.56628934587899" sigma-noise="0.15443319089880647" total="0.5869695677809649">
        <stand>3.922760574430507e-08 4.6836767090036724e-05 0.0 6.18968008560533e-05 2.840519002938338e-08 0.00018376297559644995 2.840519002938338e-08 0.0</stand>
        <channel-parameters>0.2709923617062241 0.0002568013088794097 0.26525506926529147 0.29765865479588455 0.29712921281344834 2.1622398434924447e-08 3.940882142779545e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.0003902985504109231" sigma-channel="0.5154850175764601" sigma-noise="0.15308884479350324" total="0.5377370640740429">
        <stand>9.73424881321752e-09 2.3856973124312146e-05 0.0 5.742835247215849e-05 0.00024366278413501144 0.00017240267625225915 0.00024366278413501144 0.0</stand>
        <channel-parameters>0.24164899454121 0.00012680856455845135 0.23439619547269006 0.2661523013216507 0.285572897179891 0.0001886632919746655 0.0001074903577926902</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0005592640601158618" sigma-channel="0.5739524432714407" sigma-noise="0.14934059247053816" total="0.5930635147039451">
        <stand>8.715890060534497e-08 8.947412312123211e-07 0.0 0.00017674829872458002 1.9418962270732242e-08 0.0005305992074273272 1.9418962270732242e-08 0.0</stand>
        <channel-parameters>0.2728557572186817 5.9761781986718584e-06 0.2896996285263148 0.29052300964158206 0.2943493513380651 1.4414004891775445e-08 0.00032912236931267885</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.5163043531249887" sigma-noise="0.15527535281058666" total="0.5391480793626902">
        <stand>8.832221768437812e-08 8.935764275577851e-07 0.0 0.00017672955346220256 2.5041381381791248e-08 2.644679274709228e-07 2.5041381381791248e-08 0.0</stand>
        <channel-parameters>0.24113105684875308 3.5735090948834125e-06 0.236073883092926 0.2851608411477726 0.267167299223575 1.8877036255337072e-08 0.0002215602607691213</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004993858875668225" sigma-channel="0.5662893371006634" sigma-noise="0.15443319089880647" total="0.586969737849713">
        <stand>3.922760574430507e-08 2.385869542322915e-05 0.0 5.743840463405099e-05 0.0002436759049944347 0.00035603646180999655 0.0002436759049944347 0.0</stand>
        <channel-parameters>0.2709923617062241 0.0001316093335038118 0.26525506926529147 0.29765865479588455 0.29712921281344834 0.0001854892539472597 7.635798728676572e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.76177723711564e-05" sigma-channel="0.5154850203198448" sigma-noise="0.15308884479350324" total="0.5377369306630136">
        <stand>9.73424881321752e-09 4.683303039544622e-05 0.0 6.189639137759924e-05 2.0161466942556814e-08 1.4723636038245596e-07 2.0161466942556814e-08 0.0</stand>
        <channel-parameters>0.24164899454121 0.0002508621719888167 0.23439619547269006 0.2661523013216507 0.285572897179891 1.5610626538329093e-08 5.590120492151389e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0005009623297400744" sigma-channel="0.5739524371136845" sigma-noise="0.14934059247053816" total="0.5930634566312826">
        <stand>8.715890060534497e-08 2.38695212713197e-05 0.0 5.743018809580092e-05 0.0002436499803895531 0.00035828011636682947 0.0002436499803895531 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013855030097649832 0.2896996285263148 0.29052300964158206 0.2943493513380651 0.00018085271294384064 0.00022222700295378625</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00039032695454347804" sigma-channel="0.5163043764078835" sigma-noise="0.15527535281058666" total="0.5391482139852798">
        <stand>8.832221768437812e-08 2.386206681711859e-05 0.0 5.744410774766517e-05 0.00024362773300550854 0.0001725600049717649 0.00024362773300550854 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00013044500024805798 0.236073883092926 0.2851608411477726 0.267167299223575 0.00018365478639667575 0.00014966249125388827</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005570917915078441" sigma-channel="0.5662892976511247" sigma-noise="0.15443319089880647" total="0.5869697517220589">
        <stand>3.922760574430507e-08 8.859802188633756e-07 0.0 0.00017674579166508436 2.8405190029353536e-08 0.0005283099480235432 2.8405190029353536e-08 0.0</stand>
        <channel-parameters>0.2709923617062241 6.446541870167545e-06 0.26525506926529147 0.29765865479588455 0.29712921281344834 2.162239843490173e-08 0.00011329853985467963</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.000390165892099717" sigma-channel="0.5154850175797303" sigma-noise="0.15308884479350324" total="0.5377370639809084">
        <stand>9.73424881321752e-09 2.38607750401007e-05 0.0 5.7408607455759315e-05 0.00024366278413501144 0.00017210820353149434 0.00024366278413501144 0.0</stand>
        <channel-parameters>0.24164899454121 0.00012682909207381877 0.23439619547269006 0.2661523013216507 0.285572897179891 0.0001886632919746655 0.00010748182118379754</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.0002015026504818857" sigma-channel="0.5739524244938076" sigma-noise="0.14934059247053816" total="0.5930632670677635">
        <stand>8.715890060534497e-08 4.684063941224758e-05 0.0 6.186890468424807e-05 1.9418962270702404e-08 0.0001859610253063315 1.9418962270702404e-08 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0002711032930592506 0.2896996285263148 0.29052300964158206 0.2943493513380651 1.4414004891753298e-08 0.00011534867440999692</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.75951498664797e-05" sigma-channel="0.516304375561885" sigma-noise="0.15527535281058666" total="0.5391480774664855">
        <stand>8.832221768437812e-08 4.683527934438465e-05 0.0 6.18658620993399e-05 2.5041381381821083e-08 2.6446792747096507e-07 2.5041381381821083e-08 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00025734257516389766 0.236073883092926 0.2851608411477726 0.267167299223575 1.887703625535956e-08 7.77499401329601e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004993829446467476" sigma-channel="0.5662893371062854" sigma-noise="0.15443319089880647" total="0.586969737852633">
        <stand>3.922760574430507e-08 2.3864051885670945e-05 0.0 5.7410586174980063e-05 0.0002436759049944347 0.0003560364618099966 0.0002436759049944347 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00013163851724576537 0.26525506926529147 0.29765865479588455 0.29712921281344834 0.0001854892539472597 7.634937399570939e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.0001767356296151994" sigma-channel="0.5154849807983303" sigma-noise="0.15308884479350324" total="0.5377369162186534">
        <stand>9.73424881321752e-09 8.847177689666205e-07 0.0 0.00017673335130551706 2.0161466942586652e-08 1.4723636038241382e-07 2.0161466942586652e-08 0.0</stand>
        <channel-parameters>0.24164899454121 2.7754846434533395e-06 0.23439619547269006 0.2661523013216507 0.285572897179891 1.5610626538352194e-08 0.00015907097405497384</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005009643358317934" sigma-channel="0.5739524371151811" sigma-noise="0.14934059247053816" total="0.5930634566344255">
        <stand>8.715890060534497e-08 2.3865859372140208e-05 0.0 5.7449205944531006e-05 0.0002436499803895531 0.0003582801163668294 0.0002436499803895531 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013852917028142424 0.2896996285263148 0.29052300964158206 0.2943493513380651 0.00018085271294384064 0.00022224404076888945</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0003900900835943599" sigma-channel="0.5163043772757496" sigma-noise="0.15527535281058666" total="0.5391482146449389">
        <stand>8.832221768437812e-08 2.386678895482384e-05 0.0 5.7419583615197484e-05 0.00024362773300550854 0.000172031069116823 0.00024362773300550848 0.0</stand>
        <channel-parameters>0.24113105684875308 0.0001338524877922729 0.236073883092926 0.2851608411477727 0.26716729922357496 0.0001836547863966757 0.00014964770964819317</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00019948366113603497" sigma-channel="0.5662893442907472" sigma-noise="0.15443319089880647" total="0.5869695662486792">
        <stand>3.922760574430503e-08 4.683676709003672e-05 0.0 6.189680085605331e-05 2.840519002938338e-08 0.00018376297559644997 2.840519002938344e-08 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00025327475620256953 0.2652550692652914 0.29765865479588455 0.2971292128134484 2.1622398434924493e-08 3.940882142779546e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.000390298550410923" sigma-channel="0.5154850185587024" sigma-noise="0.15308884479350324" total="0.537737065015639">
        <stand>9.73424881321752e-09 2.3856973124312146e-05 0.0 5.7428352472158475e-05 0.00024366278413501144 0.00017240267625225913 0.00024366278413501138 0.0</stand>
        <channel-parameters>0.24164899454121 0.00013074048506421683 0.23439619547269006 0.26615230132165063 0.285572897179891 0.00018866329197466544 0.0001074903577926902</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.0005592640601158618" sigma-channel="0.5739524432520798" sigma-noise="0.14934059247053816" total="0.5930635146852082">
        <stand>8.715890060534497e-08 8.947412312123295e-07 0.0 0.00017674829872458002 1.9418962270732242e-08 0.0005305992074273274 1.941896227073237e-08 0.0</stand>
        <channel-parameters>0.2728557572186817 3.672901765816609e-06 0.28969962852631487 0.29052300964158206 0.2943493513380651 1.4414004891775541e-08 0.00032912236931267885</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.75951498664797e-05" sigma-channel="0.5163043772583574" sigma-noise="0.15527535281058666" total="0.5391480790910784">
        <stand>8.832221768437812e-08 4.683527934438465e-05 0.0 6.18658620993399e-05 2.5041381381782516e-08 2.644679274709539e-07 2.504138138180533e-08 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00026072397894544747 0.236073883092926 0.2851608411477727 0.26716729922357496 1.8877036255347686e-08 7.77499401329601e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004993829446467476" sigma-channel="0.5662893362974906" sigma-noise="0.15443319089880647" total="0.586969737072334">
        <stand>3.922760574430503e-08 2.3864051885670948e-05 0.0 5.741058617498003e-05 0.0002436759049944347 0.0003560364618099966 0.0002436759049944347 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00012811196456892517 0.2652550692652914 0.29765865479588455 0.2971292128134484 0.0001854892539472597 7.634937399570937e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.0001767356296151994" sigma-channel="0.5154849808344961" sigma-noise="0.15308884479350324" total="0.5377369162533226">
        <stand>9.73424881321752e-09 8.847177689666205e-07 0.0 0.00017673335130551706 2.0161466942505876e-08 1.47236360382425e-07 2.0161466942570932e-08 0.0</stand>
        <channel-parameters>0.24164899454121 6.707405149218818e-06 0.23439619547269006 0.26615230132165063 0.285572897179891 1.561062653834002e-08 0.00015907097405497384</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005009643358317934" sigma-channel="0.5739524365638838" sigma-noise="0.14934059247053816" total="0.5930634561008934">
        <stand>8.715890060534497e-08 2.3865859372140208e-05 0.0 5.7449205944531046e-05 0.0002436499803895531 0.0003582801163668294 0.0002436499803895531 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013622589384856896 0.28969962852631487 0.29052300964158206 0.2943493513380651 0.00018085271294384064 0.00022224404076888948</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.0003903269545434781" sigma-channel="0.5163043772732726" sigma-noise="0.15527535281058666" total="0.5391482148140021">
        <stand>8.832221768437812e-08 2.3862066817118593e-05 0.0 5.744410774766514e-05 0.00024362773300550854 0.00017256000497176493 0.0002436277330055086 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00013382640402960787 0.236073883092926 0.2851608411477727 0.26716729922357496 0.00018365478639667578 0.00014966249125388824</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005570917915078441" sigma-channel="0.5662892976219598" sigma-noise="0.15443319089880647" total="0.5869697516939215">
        <stand>3.922760574430503e-08 8.859802188633674e-07 0.0 0.00017674579166508436 2.8405190029413225e-08 0.0005283099480235432 2.840519002941316e-08 0.0</stand>
        <channel-parameters>0.2709923617062241 2.9199891933273334e-06 0.2652550692652914 0.29765865479588455 0.2971292128134484 2.1622398434947118e-08 0.00011329853985467962</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.00039016589209971706" sigma-channel="0.5154850185621291" sigma-noise="0.15308884479350324" total="0.5377370649226546">
        <stand>9.73424881321752e-09 2.386077504010069e-05 0.0 5.740860745575935e-05 0.00024366278413501144 0.00017210820353149436 0.0002436627841350115 0.0</stand>
        <channel-parameters>0.24164899454121 0.00013076101257958417 0.23439619547269006 0.26615230132165063 0.285572897179891 0.00018866329197466552 0.00010748182118379753</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.0002015026504818856" sigma-channel="0.573952423410489" sigma-noise="0.14934059247053816" total="0.5930632660193538">
        <stand>8.715890060534497e-08 4.684063941224759e-05 0.0 6.186890468424805e-05 1.941896227076208e-08 0.00018596102530633142 1.941896227076195e-08 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0002688000166263954 0.28969962852631487 0.29052300964158206 0.2943493513380651 1.4414004891797498e-08 0.00011534867440999686</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.0001767320359867496" sigma-channel="0.5163043531594653" sigma-noise="0.15527535281058666" total="0.5391480793957061">
        <stand>8.832221768437812e-08 8.935764275577851e-07 0.0 0.00017672955346220256 2.504138138175268e-08 2.6446792747099615e-07 2.5041381381687662e-08 0.0</stand>
        <channel-parameters>0.24113105684875308 6.95491287643325e-06 0.236073883092926 0.2851608411477727 0.26716729922357496 1.8877036255258983e-08 0.0002215602607691213</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004993858875668225" sigma-channel="0.5662893362920504" sigma-noise="0.15443319089880647" total="0.5869697370695893">
        <stand>3.922760574430503e-08 2.385869542322914e-05 0.0 5.743840463405101e-05 0.0002436759049944347 0.0003560364618099966 0.0002436759049944347 0.0</stand>
        <channel-parameters>0.2709923617062241 0.0001280827808269716 0.2652550692652914 0.29765865479588455 0.2971292128134484 0.0001854892539472597 7.635798728676572e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.76177723711564e-05" sigma-channel="0.51548502224832" sigma-noise="0.15308884479350324" total="0.5377369325116873">
        <stand>9.73424881321752e-09 4.683303039544622e-05 0.0 6.189639137759924e-05 2.0161466942476038e-08 1.472363603823828e-07 2.0161466942453178e-08 0.0</stand>
        <channel-parameters>0.24164899454121 0.0002547940924945823 0.23439619547269006 0.26615230132165063 0.285572897179891 1.5610626538248846e-08 5.590120492151389e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0005009623297400744" sigma-channel="0.5739524365623024" sigma-noise="0.14934059247053816" total="0.5930634560976683">
        <stand>8.715890060534497e-08 2.3869521271319713e-05 0.0 5.74301880958009e-05 0.0002436499803895531 0.00035828011636682936 0.0002436499803895531 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0001362470245436431 0.28969962852631487 0.29052300964158206 0.2943493513380651 0.00018085271294384064 0.00022222700295378622</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.109988655266367e-05" sigma-channel="0.49592511563678315" sigma-noise="0.15527535281058666" total="0.5196654290223733">
        <stand>9.847113853230734e-08 4.998973151550279e-05 0.0 3.1590760389993965e-06 2.5041381381791248e-08 1.0107676308741686e-05 2.644679274709553e-07 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00027818601645886604 0.3338109967697608 0.20163219122029039 0.18897654414331322 1.993648265296284e-07 4.218297889866856e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.0005073541099119534" sigma-channel="0.5820088605516277" sigma-noise="0.15443319089880647" total="0.6021496339116915">
        <stand>7.764301114117547e-08 1.6247030392396237e-05 0.0 8.434805430051873e-05 0.0002436759049944347 0.00025276415438550763 0.00035603646180999655 0.0</stand>
        <channel-parameters>0.2709923617062241 8.647110147985866e-05 4.373639156167851e-05 0.36450923426695303 0.3639098600198939 0.0002710195646166435 5.22511248594242e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005238038954637117" sigma-channel="0.49445844024158614" sigma-noise="0.15308884479350324" total="0.517615318452683">
        <stand>1.37233283357486e-07 1.75080167755102e-05 0.0 0.00016556961396166285 2.0161466942556814e-08 0.0004966393583538549 1.472363603824674e-07 0.0</stand>
        <channel-parameters>0.24164899454121 9.306297992532945e-05 0.33156357567215156 0.18812725174857534 0.20191239243754522 1.1400221230638536e-07 0.00014872728590815246</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.0005088121211220544" sigma-channel="0.5753700729841194" sigma-noise="0.14934059247053816" total="0.5944355241192916">
        <stand>1.5223999853231326e-07 1.6244706261920826e-05 0.0 8.438632710657092e-05 0.0002436499803895531 0.000252536836940624 0.00035828011636682947 0.0</stand>
        <channel-parameters>0.2728557572186817 9.317837737057363e-05 3.264679567176526e-05 0.3558225896069246 0.3605421446207038 0.0002659385850767516 0.00015114477138370987</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.00040127908353007467" sigma-channel="0.49592511864594974" sigma-noise="0.15527535281058666" total="0.5196655843129834">
        <stand>9.847113853230734e-08 3.374691745766917e-05 0.0 8.119698226893566e-05 0.00017229553704429398 0.0002537354093142502 0.00024336326507803753 0.0</stand>
        <channel-parameters>0.24113105684875308 0.0001884652727317245 0.3338109967697608 0.20163219122029039 0.18897654414331322 0.00018345542157014607 0.00010590035586801081</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00048485805800264285" sigma-channel="0.582008865974541" sigma-noise="0.15443319089880647" total="0.6021496206189081">
        <stand>7.764301114117547e-08 2.2979327801041937e-05 0.0 0.00011931182786389237 0.00017227348621354655 0.00025279255957553706 0.0003560080566199671 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00012315083786617443 4.373639156167851e-05 0.36450923426695303 0.3639098600198939 0.00027099794221820855 3.6951178746239495e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00040087817493050733" sigma-channel="0.49445848391171093" sigma-noise="0.15308884479350324" total="0.5176152503701839">
        <stand>1.37233283357486e-07 3.375131223248844e-05 0.0 8.121105553680422e-05 0.0001722554398918767 0.00025297657421884345 0.00024351554777462896 0.0</stand>
        <channel-parameters>0.24164899454121 0.00018076468497491634 0.33156357567215156 0.18812725174857534 0.20191239243754522 0.00018854928976235909 7.57624991467179e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.00048638518059475366" sigma-channel="0.5753700709149885" sigma-noise="0.14934059247053816" total="0.5944355033430575">
        <stand>1.5223999853231326e-07 2.297563878540283e-05 0.0 0.00011930212871699045 0.00017231909106049794 0.00025251741797835327 0.0003582606974045587 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013313947336034032 3.264679567176526e-05 0.3558225896069246 0.3605421446207038 0.0002659241710718598 0.00010689933110898849</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005244924536013247" sigma-channel="0.49592509085925096" sigma-noise="0.15527535281058666" total="0.5196656675464931">
        <stand>9.847113853230734e-08 1.74993812621303e-05 0.0 0.00016557756470933843 2.504138138181235e-08 0.0004973631423197587 2.6446792747092547e-07 0.0</stand>
        <channel-parameters>0.24113105684875308 9.871844524191792e-05 0.3338109967697608 0.20163219122029039 0.18897654414331322 1.9936482652960594e-07 0.00020756763224045967</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005073853117938754" sigma-channel="0.5820088611690573" sigma-noise="0.15443319089880647" total="0.6021496345347598">
        <stand>7.764301114117547e-08 1.623916166148571e-05 0.0 8.436699109387164e-05 0.0002436759049944347 0.0002528209647655664 0.00035603646180999655 0.0</stand>
        <channel-parameters>0.2709923617062241 9.05241927567519e-05 4.373639156167851e-05 0.36450923426695303 0.3639098600198939 0.0002710195646166435 5.2263763925019025e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.094753315849186e-05" sigma-channel="0.49445848199477677" sigma-noise="0.15308884479350324" total="0.5176150958119744">
        <stand>1.37233283357486e-07 4.999080577367813e-05 0.0 3.1277578716552407e-06 2.0161466942535717e-08 9.313790083831965e-06 1.4723636038243756e-07 0.0</stand>
        <channel-parameters>0.24164899454121 0.0002684458625091358 0.33156357567215156 0.18812725174857534 0.20191239243754522 1.1400221230636227e-07 2.7891757763907025e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0005087908707308806" sigma-channel="0.5753700731652476" sigma-noise="0.14934059247053816" total="0.5944355242764213">
        <stand>1.5223999853231326e-07 1.6250085651691216e-05 0.0 8.43733811317238e-05 0.0002436499803895531 0.00025249799901608255 0.00035828011636682947 0.0</stand>
        <channel-parameters>0.2728557572186817 9.433020923067552e-05 3.264679567176526e-05 0.3558225896069246 0.3605421446207038 0.0002659385850767516 0.00015111980406841492</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00040160464918234396" sigma-channel="0.4959251187805422" sigma-noise="0.15527535281058666" total="0.5196655846929266">
        <stand>9.847113853230734e-08 3.374219531996392e-05 0.0 8.122150640140336e-05 0.00017229553704429398 0.00025373540931425024 0.00024389220093297954 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00018843918896905947 0.3338109967697608 0.20163219122029039 0.18897654414331322 0.0001838541512232054 0.0001058855742623157</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.0004849040596804665" sigma-channel="0.5820088668656075" sigma-noise="0.15443319089880647" total="0.6021496215172129">
        <stand>7.764301114117547e-08 2.297145907013141e-05 0.0 0.0001193307646572453 0.00017227348621354652 0.00025279255957553706 0.00035606486700002593 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00012720392914306774 4.373639156167851e-05 0.36450923426695303 0.3639098600198939 0.0002710411870150784 3.693853968064468e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00040106080089417174" sigma-channel="0.4944584839898952" sigma-noise="0.15308884479350324" total="0.5176152505863412">
        <stand>1.37233283357486e-07 3.3747510316699895e-05 0.0 8.12308005532034e-05 0.0001722554398918767 0.0002529765742188434 0.00024381002049539391 0.0</stand>
        <channel-parameters>0.24164899454121 0.00018074415745954892 0.33156357567215156 0.18812725174857534 0.20191239243754522 0.00018877729418697187 7.575396253782525e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.0004864167098135694" sigma-channel="0.575370070658296" sigma-noise="0.14934059247053816" total="0.594435503120397">
        <stand>1.5223999853231326e-07 2.297025939563243e-05 0.0 0.0001193150746918376 0.00017231909106049797 0.00025251741797835327 0.00035829953532910013 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013198764150023845 3.264679567176526e-05 0.3558225896069246 0.3605421446207038 0.00026595299908164333 0.00010687436379369347</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005244924536013246" sigma-channel="0.4959250901976793" sigma-noise="0.15527535281058666" total="0.5196656669151449">
        <stand>9.847113853230734e-08 1.74993812621303e-05 0.0 0.0001655775647093384 2.5041381381761413e-08 0.0004973631423197586 2.6446792747091144e-07 0.0</stand>
        <channel-parameters>0.24113105684875308 9.53370414603681e-05 0.3338109967697608 0.20163219122029039 0.18897654414331322 1.9936482652959532e-07 0.00020756763224045958</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005073853117938754" sigma-channel="0.5820088606312304" sigma-noise="0.15443319089880647" total="0.6021496340149222">
        <stand>7.764301114117551e-08 1.6239161661485707e-05 0.0 8.436699109387166e-05 0.0002436759049944347 0.0002528209647655664 0.00035603646180999655 0.0</stand>
        <channel-parameters>0.2709923617062241 8.699764007991172e-05 4.373639156175695e-05 0.36450923426695303 0.3639098600198939 0.0002710195646166435 5.2263763925019004e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.0947533158491875e-05" sigma-channel="0.4944584841450843" sigma-noise="0.15308884479350324" total="0.5176150978660834">
        <stand>1.37233283357486e-07 4.999080577367813e-05 0.0 3.1277578716552733e-06 2.0161466942526973e-08 9.313790083832064e-06 1.4723636038242348e-07 0.0</stand>
        <channel-parameters>0.24164899454121 0.00027237778301490126 0.33156357567215156 0.18812725174857534 0.20191239243754522 1.1400221230635135e-07 2.7891757763907318e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0005087908707308806" sigma-channel="0.5753700727922424" sigma-noise="0.14934059247053816" total="0.5944355239153796">
        <stand>1.5223999853231326e-07 1.6250085651691216e-05 0.0 8.437338113172377e-05 0.0002436499803895531 0.00025249799901608255 0.00035828011636682947 0.0</stand>
        <channel-parameters>0.2728557572186817 9.202693279782023e-05 3.264679567177995e-05 0.3558225896069246 0.3605421446207038 0.0002659385850767516 0.00015111980406841487</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.0004012790835300747" sigma-channel="0.49592511737245054" sigma-noise="0.15527535281058666" total="0.5196655830976628">
        <stand>9.847113853230734e-08 3.3746917457669174e-05 0.0 8.119698226893572e-05 0.00017229553704429395 0.0002537354093142502 0.00024336326507803764 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00018508386895017465 0.3338109967697608 0.20163219122029039 0.18897654414331322 0.00018345542157014615 0.0001059003558680108</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00048485805800264285" sigma-channel="0.5820088667314303" sigma-noise="0.15443319089880647" total="0.6021496213504808">
        <stand>7.764301114117551e-08 2.2979327801041937e-05 0.0 0.00011931182786389234 0.0001722734862135466 0.00025279255957553706 0.0003560080566199671 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00012667739054301466 4.373639156175695e-05 0.36450923426695303 0.3639098600198939 0.00027099794221820855 3.69511787462395e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.00040087817493050744" sigma-channel="0.49445848536478004" sigma-noise="0.15308884479350324" total="0.5176152517582464">
        <stand>1.37233283357486e-07 3.375131223248844e-05 0.0 8.121105553680423e-05 0.00017225543989187676 0.00025297657421884345 0.00024351554777462907 0.0</stand>
        <channel-parameters>0.24164899454121 0.0001846966054806818 0.33156357567215156 0.18812725174857534 0.20191239243754522 0.00018854928976235917 7.576249914671792e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.00048638518059475366" sigma-channel="0.5753700703866251" sigma-noise="0.14934059247053816" total="0.5944355028316405">
        <stand>1.5223999853231326e-07 2.297563878540283e-05 0.0 0.0001193021287169905 0.0001723190910604979 0.00025251741797835327 0.0003582606974045587 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0001308361969274851 3.264679567177995e-05 0.3558225896069246 0.3605421446207038 0.0002659241710718598 0.0001068993311089885</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.109988655266365e-05" sigma-channel="0.4959251137515342" sigma-noise="0.15527535281058666" total="0.5196654272232497">
        <stand>9.847113853230734e-08 4.998973151550279e-05 0.0 3.159076038999364e-06 2.5041381381740314e-08 1.0107676308741586e-05 2.6446792747088153e-07 0.0</stand>
        <channel-parameters>0.24113105684875308 0.0002748046126773162 0.3338109967697608 0.20163219122029039 0.18897654414331322 1.993648265295728e-07 4.218297889866815e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.0005073541099119534" sigma-channel="0.5820088610862642" sigma-noise="0.15443319089880647" total="0.6021496344284454">
        <stand>7.764301114117551e-08 1.6247030392396247e-05 0.0 8.434805430051874e-05 0.0002436759049944347 0.00025276415438550763 0.00035603646180999655 0.0</stand>
        <channel-parameters>0.2709923617062241 8.999765415669889e-05 4.373639156175695e-05 0.36450923426695303 0.3639098600198939 0.0002710195646166435 5.22511248594242e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.0005238038954637117" sigma-channel="0.4944584409972538" sigma-noise="0.15308884479350324" total="0.5176153191745438">
        <stand>1.37233283357486e-07 1.75080167755102e-05 0.0 0.0001655696139616629 2.016146694254807e-08 0.0004966393583538549 1.4723636038239365e-07 0.0</stand>
        <channel-parameters>0.24164899454121 9.699490043109488e-05 0.33156357567215156 0.18812725174857534 0.20191239243754522 1.1400221230632825e-07 0.0001487272859081525</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.0005088121211220544" sigma-channel="0.5753700733617338" sigma-noise="0.14934059247053816" total="0.5944355244847948">
        <stand>1.5223999853231326e-07 1.6244706261920816e-05 0.0 8.43863271065709e-05 0.0002436499803895531 0.000252536836940624 0.00035828011636682947 0.0</stand>
        <channel-parameters>0.2728557572186817 9.548165380342888e-05 3.264679567177995e-05 0.3558225896069246 0.3605421446207038 0.0002659385850767516 0.00015114477138370997</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.0004016046491823438" sigma-channel="0.49592511750722085" sigma-noise="0.15527535281058666" total="0.5196655834777758">
        <stand>9.847113853230734e-08 3.374219531996393e-05 0.0 8.12215064014033e-05 0.00017229553704429395 0.00025373540931425013 0.00024389220093297943 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00018505778518750968 0.3338109967697608 0.20163219122029039 0.18897654414331322 0.00018385415122320532 0.00010588557426231564</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0004849040596804665" sigma-channel="0.5820088661055279" sigma-noise="0.15443319089880647" total="0.6021496207825565">
        <stand>7.764301114117551e-08 2.29714590701314e-05 0.0 0.00011933076465724528 0.00017227348621354663 0.00025279255957553706 0.00035606486700002593 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00012367737646622746 4.373639156175695e-05 0.36450923426695303 0.3639098600198939 0.0002710411870150784 3.69385396806447e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.0004010608008941718" sigma-channel="0.4944584854428012" sigma-noise="0.15308884479350324" total="0.517615251974248">
        <stand>1.37233283357486e-07 3.374751031669988e-05 0.0 8.123080055320339e-05 0.00017225543989187676 0.0002529765742188435 0.00024381002049539386 0.0</stand>
        <channel-parameters>0.24164899454121 0.00018467607796531434 0.33156357567215156 0.18812725174857534 0.20191239243754522 0.00018877729418697182 7.57539625378253e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0004864167098135694" sigma-channel="0.5753700711912688" sigma-noise="0.14934059247053816" total="0.5944355036362756">
        <stand>1.5223999853231326e-07 2.2970259395632444e-05 0.0 0.00011931507469183763 0.00017231909106049786 0.00025251741797835327 0.00035829953532910013 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00013429091793309373 3.264679567177995e-05 0.3558225896069246 0.3605421446207038 0.00026595299908164333 0.00010687436379369336</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0005096304118499548" sigma-channel="0.5359202939429758" sigma-noise="0.15527535281058666" total="0.5579616979448808">
        <stand>3.1896919484406153e-08 1.6241706677935908e-05 0.0 8.437666750129616e-05 0.00024362773300550854 0.000253760450695632 0.0003585960150139027 0.0</stand>
        <channel-parameters>0.24113105684875308 9.128674911837673e-05 3.4310906958022744e-05 0.34928670635947445 0.3272080052797789 0.00027032174755978357 0.00010168555142928144</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236463301787804" sigma-channel="0.5501088442944151" sigma-noise="0.15443319089880647" total="0.5713752052964877">
        <stand>2.7002159225062824e-07 1.7508132600608935e-05 0.0 0.00016558282436200672 2.840519002938338e-08 0.0004964684645699716 5.124918187704897e-07 0.0</stand>
        <channel-parameters>0.2709923617062241 9.616312465626054e-05 0.37519568726588376 0.210480589447528 0.21002137416787653 3.9011540808675144e-07 0.00010646999751921285</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.0005094727819521695" sigma-channel="0.5356684233354946" sigma-noise="0.15308884479350324" total="0.557114991470755">
        <stand>1.6477732118069022e-08 1.6244187037313218e-05 0.0 8.434196542767821e-05 0.00024366278413501144 0.00025295641275190094 0.0003589241917301271 0.0</stand>
        <channel-parameters>0.24164899454121 8.973235632508551e-05 2.7434669984553647e-05 0.3259589041279125 0.34971005798338917 0.00027790792845751544 7.296278657858529e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.088480337195545e-05" sigma-channel="0.5725323500628785" sigma-noise="0.14934059247053816" total="0.5916890289816409">
        <stand>4.963699805501405e-08 4.999503380148202e-05 0.0 3.1631939892963325e-06 1.9418962270732242e-08 8.867437588800225e-06 1.0581695792169393e-06 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00028753345994693105 0.4096197837099562 0.20549794659941278 0.20814699529806996 7.854416357844747e-07 5.500332421538104e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.0004872760085954715" sigma-channel="0.5359202967437297" sigma-noise="0.15527535281058666" total="0.5579616806647639">
        <stand>3.1896919484406153e-08 2.296738300966309e-05 0.0 0.00011930605490789849 0.00017229553704429395 0.0002537354093142502 0.0003586210563952844 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00012843749654440977 3.4310906958022744e-05 0.34928670635947445 0.3272080052797789 0.0002703406245960389 7.189427606409549e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.00040056151174121723" sigma-channel="0.5501088903862713" sigma-noise="0.15443319089880647" total="0.5713751501270654">
        <stand>2.7002159225062824e-07 3.374855039632901e-05 0.0 8.123921089434707e-05 0.00017227348621354655 0.00025279255957553706 0.00024316341317566422 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00018464617990358905 0.37519568726588376 0.210480589447528 0.21002137416787653 0.00018509913853917296 5.420824648146309e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0004871092880145912" sigma-channel="0.5356684272354436" sigma-noise="0.15308884479350324" total="0.5571149752183668">
        <stand>1.6477732118069022e-08 2.2971363775010546e-05 0.0 0.000119321591830539 0.00017225543989187676 0.00025297657421884345 0.00035894435319706967 0.0</stand>
        <channel-parameters>0.24164899454121 0.00012200242863949934 2.7434669984553647e-05 0.3259589041279125 0.34971005798338917 0.0002779235390840537 5.157861607943441e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.0004000577141921708" sigma-channel="0.5725323603638168" sigma-noise="0.14934059247053816" total="0.5916891720062059">
        <stand>4.963699805501405e-08 3.374580689508625e-05 0.0 8.122616905421606e-05 0.00017231909106049794 0.00025251741797835327 0.00024259181081033614 0.0</stand>
        <channel-parameters>0.2728557572186817 0.0001937686012987694 0.4096197837099562 0.20549794659941278 0.20814699529806996 0.00018006727130805616 0.00015662410124004888</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.0005096029332643039" sigma-channel="0.5359202934187937" sigma-noise="0.15527535281058666" total="0.557961697416308">
        <stand>3.1896919484406153e-08 1.6248643575436586e-05 0.0 8.43599732470416e-05 0.00024362773300550854 0.00025371036793286834 0.0003585960150139027 0.0</stand>
        <channel-parameters>0.24113105684875308 8.818082209857137e-05 3.4310906958022744e-05 0.34928670635947445 0.3272080052797789 0.00027032174755978357 0.00010166378292131135</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.091849431576786e-05" sigma-channel="0.5501088934084545" sigma-noise="0.15443319089880647" total="0.5713750148991069">
        <stand>2.7002159225062824e-07 4.999432465449089e-05 0.0 3.132221032383613e-06 2.8405190029404477e-08 9.116654581102249e-06 5.124918187704598e-07 0.0</stand>
        <channel-parameters>0.2709923617062241 0.0002731584188928711 0.37519568726588376 0.210480589447528 0.21002137416787653 3.901154080867287e-07 1.9551087347696364e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.000509494850910422" sigma-channel="0.5356684226689876" sigma-noise="0.15308884479350324" total="0.557114990850088">
        <stand>1.6477732118069022e-08 1.6238601960854717e-05 0.0 8.435540640563994e-05 0.00024366278413501144 0.000252996735685786 0.0003589241917301271 0.0</stand>
        <channel-parameters>0.24164899454121 8.565052625872087e-05 2.7434669984553647e-05 0.3259589041279125 0.34971005798338917 0.00027790792845751544 7.297532355317646e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005233657170320917" sigma-channel="0.5725323692918961" sigma-noise="0.14934059247053816" total="0.5916892768659217">
        <stand>4.963699805501405e-08 1.7500241887869982e-05 0.0 0.00016559651424899837 1.941896227071114e-08 0.0004961673983679064 1.0581695792169094e-06 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00010002487334568186 0.4096197837099562 0.20549794659941278 0.20814699529806996 7.854416357844525e-07 0.0003077649078736629</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00048723538984231336" sigma-channel="0.5359202959922473" sigma-noise="0.15527535281058666" total="0.5579616799074962">
        <stand>3.1896919484406153e-08 2.2974319907163775e-05 0.0 0.00011928936065364398 0.00017229553704429395 0.0002537354093142502 0.0003585709736325209 0.0</stand>
        <channel-parameters>0.24113105684875308 0.00012533156952460443 3.4310906958022744e-05 0.34928670635947445 0.3272080052797789 0.0002703028705235282 7.191604457206566e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.000401179379789504" sigma-channel="0.5501088906599999" sigma-noise="0.15443319089880647" total="0.5713751508240954">
        <stand>2.7002159225062824e-07 3.375390685877082e-05 0.0 8.121139243527608e-05 0.00017227348621354655 0.000252792559575537 0.0002441883968132052 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00018467536364554264 0.37519568726588376 0.210480589447528 0.21002137416787653 0.00018587936935534645 5.421685977251942e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.00048707654626855407" sigma-channel="0.5356684281656718" sigma-noise="0.15308884479350324" total="0.5571149760841587">
        <stand>1.6477732118069022e-08 2.2976948851469047e-05 0.0 0.0001193081508525773 0.0001722554398918768 0.00025297657421884345 0.00035890403026318454 0.0</stand>
        <channel-parameters>0.24164899454121 0.00012608425870586404 2.7434669984553647e-05 0.3259589041279125 0.34971005798338917 0.0002778923178309771 5.159115305402555e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.00040134103291607996" sigma-channel="0.5725323608718438" sigma-noise="0.14934059247053816" total="0.5916891733668643">
        <stand>4.963699805501405e-08 3.374946879426575e-05 0.0 8.1207151205486e-05 0.00017231909106049794 0.0002525174179783533 0.00024470814996877 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00019378973199384348 0.4096197837099562 0.20549794659941278 0.20814699529806996 0.00018163815457962509 0.00015664113905515214</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.0005096029332643039" sigma-channel="0.5359202939858404" sigma-noise="0.15527535281058666" total="0.5579616979609544">
        <stand>3.189691948440616e-08 1.624864357543659e-05 0.0 8.43599732470416e-05 0.00024362773300550854 0.0002537103679328683 0.0003585960150139027 0.0</stand>
        <channel-parameters>0.24113105684875308 9.156222588012122e-05 3.431090695803471e-05 0.3492867063594745 0.32720800527977884 0.00027032174755978357 0.00010166378292131128</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.091849431576787e-05" sigma-channel="0.5501088916686366" sigma-noise="0.15443319089880647" total="0.5713750132240437">
        <stand>2.7002159225062824e-07 4.999432465449089e-05 0.0 3.1322210323836457e-06 2.8405190029353536e-08 9.116654581102348e-06 5.124918187705333e-07 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00026963186621603097 0.37519568726588376 0.21048058944752798 0.21002137416787658 3.9011540808678463e-07 1.9551087347696576e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.000509494850910422" sigma-channel="0.5356684233121113" sigma-noise="0.15308884479350324" total="0.5571149914684541">
        <stand>1.647773211806904e-08 1.623860196085471e-05 0.0 8.435540640563994e-05 0.00024366278413501144 0.00025299673568578607 0.0003589241917301271 0.0</stand>
        <channel-parameters>0.24164899454121 8.958244676448626e-05 2.743466998462296e-05 0.3259589041279125 0.3497100579833891 0.00027790792845751544 7.297532355317645e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005233657170320916" sigma-channel="0.5725323696989254" sigma-noise="0.14934059247053816" total="0.5916892772597727">
        <stand>4.963699805501401e-08 1.7500241887869982e-05 0.0 0.00016559651424899837 1.9418962270702404e-08 0.0004961673983679063 1.0581695792169833e-06 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00010232814977853716 0.4096197837099562 0.20549794659941276 0.20814699529807001 7.854416357845074e-07 0.0003077649078736629</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00048727600859547153" sigma-channel="0.5359202959440172" sigma-noise="0.15527535281058666" total="0.5579616798966428">
        <stand>3.189691948440616e-08 2.2967383009663087e-05 0.0 0.00011930605490789849 0.00017229553704429398 0.0002537354093142502 0.00035862105639528443 0.0</stand>
        <channel-parameters>0.24113105684875308 0.0001250560927628599 3.431090695803471e-05 0.3492867063594745 0.32720800527977884 0.0002703406245960389 7.189427606409548e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.0004005615117412172" sigma-channel="0.550108889213874" sigma-noise="0.15443319089880647" total="0.5713751489983041">
        <stand>2.7002159225062824e-07 3.374855039632901e-05 0.0 8.123921089434702e-05 0.0001722734862135466 0.00025279255957553706 0.00024316341317566416 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00018111962722674885 0.37519568726588376 0.21048058944752798 0.21002137416787658 0.00018509913853917293 5.420824648146309e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.00048710928801459124" sigma-channel="0.535668428145398" sigma-noise="0.15308884479350324" total="0.5571149760932919">
        <stand>1.647773211806904e-08 2.2971363775010546e-05 0.0 0.00011932159183053904 0.0001722554398918767 0.00025297657421884345 0.0003589443531970697 0.0</stand>
        <channel-parameters>0.24164899454121 0.0001259343491452648 2.743466998462296e-05 0.3259589041279125 0.3497100579833891 0.0002779235390840538 5.15786160794344e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.0004000577141921707" sigma-channel="0.5725323611479738" sigma-noise="0.14934059247053816" total="0.5916891727649746">
        <stand>4.963699805501401e-08 3.374580689508625e-05 0.0 8.122616905421607e-05 0.0001723190910604979 0.00025251741797835327 0.0002425918108103361 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00019607187773162471 0.4096197837099562 0.20549794659941276 0.20814699529807001 0.0001800672713080561 0.00015662410124004888</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0005096304118499549" sigma-channel="0.5359202933776671" sigma-noise="0.15527535281058666" total="0.5579616974019038">
        <stand>3.189691948440616e-08 1.6241706677935908e-05 0.0 8.437666750129617e-05 0.00024362773300550854 0.00025376045069563203 0.0003585960150139027 0.0</stand>
        <channel-parameters>0.24113105684875308 8.790534533682688e-05 3.431090695803471e-05 0.3492867063594745 0.32720800527977884 0.00027032174755978357 0.00010168555142928148</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236463301787805" sigma-channel="0.5501088436892512" sigma-noise="0.15443319089880647" total="0.5713752047138476">
        <stand>2.7002159225062824e-07 1.7508132600608935e-05 0.0 0.00016558282436200677 2.840519002933244e-08 0.0004964684645699717 5.124918187705035e-07 0.0</stand>
        <channel-parameters>0.2709923617062241 9.263657197942036e-05 0.37519568726588376 0.21048058944752798 0.21002137416787658 3.9011540808676187e-07 0.00010646999751921289</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0005094727819521694" sigma-channel="0.5356684226912705" sigma-noise="0.15308884479350324" total="0.5571149908513309">
        <stand>1.647773211806904e-08 1.6244187037313218e-05 0.0 8.43419654276782e-05 0.00024366278413501144 0.0002529564127519009 0.0003589241917301271 0.0</stand>
        <channel-parameters>0.24164899454121 8.58004358193201e-05 2.743466998462296e-05 0.3259589041279125 0.3497100579833891 0.00027790792845751544 7.296278657858532e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.0884803371955436e-05" sigma-channel="0.572532351224248" sigma-noise="0.14934059247053816" total="0.5916890301054095">
        <stand>4.963699805501401e-08 4.999503380148202e-05 0.0 3.1631939892963e-06 1.9418962270723507e-08 8.867437588800127e-06 1.0581695792169535e-06 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00028983673637978627 0.4096197837099562 0.20549794659941276 0.20814699529807001 7.854416357844851e-07 5.500332421538043e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00048723538984231336" sigma-channel="0.5359202967936979" sigma-noise="0.15527535281058666" total="0.5579616806772867">
        <stand>3.189691948440616e-08 2.2974319907163772e-05 0.0 0.00011928936065364394 0.000172295537044294 0.0002537354093142502 0.00035857097363252086 0.0</stand>
        <channel-parameters>0.24113105684875308 0.0001287129733061543 3.431090695803471e-05 0.3492867063594745 0.32720800527977884 0.0002703028705235282 7.191604457206572e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.00040117937978950403" sigma-channel="0.5501088894874154" sigma-noise="0.15443319089880647" total="0.5713751496951538">
        <stand>2.7002159225062824e-07 3.37539068587708e-05 0.0 8.121139243527611e-05 0.0001722734862135466 0.00025279255957553706 0.00024418839681320523 0.0</stand>
        <channel-parameters>0.2709923617062241 0.00018114881096870236 0.37519568726588376 0.21048058944752798 0.21002137416787658 0.0001858793693553465 5.421685977251943e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.000487076546268554" sigma-channel="0.535668427254617" sigma-noise="0.15308884479350324" total="0.5571149752081757">
        <stand>1.647773211806904e-08 2.2976948851469064e-05 0.0 0.00011930815085257731 0.0001722554398918767 0.00025297657421884345 0.00035890403026318454 0.0</stand>
        <channel-parameters>0.24164899454121 0.00012215233820009867 2.743466998462296e-05 0.3259589041279125 0.3497100579833891 0.0002778923178309771 5.159115305402551e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.0004013410329160799" sigma-channel="0.5725323616560857" sigma-noise="0.14934059247053816" total="0.5916891741257152">
        <stand>4.963699805501401e-08 3.3749468794265754e-05 0.0 8.120715120548597e-05 0.0001723190910604979 0.0002525174179783532 0.00024470814996877004 0.0</stand>
        <channel-parameters>0.2728557572186817 0.00019609300842669879 0.4096197837099562 0.20549794659941276 0.20814699529807001 0.00018163815457962514 0.00015664113905515203</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.0127433541032864" sigma-channel="1.2640370554661107" sigma-noise="0.15527535281058666" total="1.6271291325713095">
        <stand>8.832221768437816e-08 2.3864427885971216e-05 1.007717277223308 5.743184568143132e-05 1.8027830590530213e-20 0.0002132837031706322 1.067890601859433e-20 0.1007717277223308</stand>
        <channel-parameters>0.24113105684875305 0.7634678352565403 0.23607388309292607 0.2851608411477727 0.26716729922357507 1.35899855712421e-20 0.8650643942308769</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.307382395674209" sigma-channel="1.0417794236887805" sigma-noise="0.15443319089880647" total="2.5363689593471546">
        <stand>3.922760574430507e-08 2.386137365445005e-05 1.0077552436985715 5.742449540451554e-05 6.4287040583825e-22 2.073231096256837 6.4287040583825e-22 0.10077552436985712</stand>
        <channel-parameters>0.27099236170622415 0.7529535558528089 0.2652550692652914 0.29765865479588455 0.2971292128134484 4.893612766778582e-22 0.44461416373508894</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.0125064509986565" sigma-channel="1.099003618960249" sigma-noise="0.15308884479350324" total="1.5021366323346983">
        <stand>9.734248813217522e-09 2.3858874082206423e-05 1.007481557693025 5.741847996395892e-05 1.9635407840641187e-20 0.00017165455874021098 1.9635407840641187e-20 0.10074815576930247</stand>
        <channel-parameters>0.24164899454121008 0.746090608787842 0.23439619547269008 0.2661523013216506 0.2855728971798908 1.5203309342586777e-20 0.6208325199672897</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.307156118329985" sigma-channel="1.6183756501085655" sigma-noise="0.14934059247053816" total="2.822128932520847">
        <stand>8.715890060534497e-08 2.3867690321729955e-05 1.007686916530082 5.743969702016596e-05 7.181544533589347e-21 2.073012807368813 7.181544533589347e-21 0.10076869165300817</stand>
        <channel-parameters>0.2728557572186817 0.7976771241763483 0.28969962852631487 0.290523009641582 0.29434935133806506 5.330605034115284e-21 1.285857554960916</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.0127433193860573" sigma-channel="1.2636746369156537" sigma-noise="0.15527535281058666" total="1.6268475817160781">
        <stand>8.832221768437816e-08 2.3864427885971216e-05 1.0077172427890766 5.7431845681431336e-05 1.8027830590530213e-20 0.0002127547673156903 1.067890601859433e-20 0.10077172427890765</stand>
        <channel-parameters>0.24113105684875305 0.7632069191722816 0.23607388309292607 0.2851608411477727 0.26716729922357507 1.35899855712421e-20 0.8647650840299751</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.306594774123542" sigma-channel="1.0415239995882222" sigma-noise="0.15443319089880647" total="2.5355475353823422">
        <stand>3.922760574430507e-08 2.386137365445005e-05 1.0074201666373106 5.7424495404515524e-05 1.405497873803352e-20 2.0725190233332174 1.405497873803352e-20 0.10074201666373103</stand>
        <channel-parameters>0.27099236170622415 0.7526903080020595 0.2652550692652914 0.29765865479588455 0.2971292128134484 1.0698831796364836e-20 0.44446145637380646</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125064788109448" sigma-channel="1.0987100018869096" sigma-noise="0.15308884479350324" total="1.5019218462625412">
        <stand>9.734248813217522e-09 2.3858874082206423e-05 1.0074815854169195 5.7418479963958895e-05 1.9635407840641187e-20 0.0001713600860194461 1.9635407840641187e-20 0.10074815854169192</stand>
        <channel-parameters>0.24164899454121008 0.7458369711312098 0.23439619547269008 0.2661523013216506 0.2855728971798908 1.5203309342586777e-20 0.6206175477883132</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.3066601592203915" sigma-channel="1.6178859435637596" sigma-noise="0.14934059247053816" total="2.821442650325413">
        <stand>8.715890060534497e-08 2.3867690321729955e-05 1.0080219579425969 5.7439697020165954e-05 7.181544533589347e-21 2.0722962471360793 7.51630461028242e-21 0.10080219579425968</stand>
        <channel-parameters>0.2728557572186817 0.7974000447050903 0.28969962852631487 0.290523009641582 0.29434935133806506 5.579085530433955e-21 1.2854130839171933</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.038230022499621" sigma-channel="3.4992566962913694" sigma-noise="0.15527535281058666" total="4.636782238939897">
        <stand>8.832221768437813e-08 2.386442788597122e-05 3.023151797235132 5.743184568143133e-05 3.203671805578299e-20 0.0006393221736569546 3.203671805578299e-20 0.30231517972351324</stand>
        <channel-parameters>0.24113105684875308 2.290142589685362 0.2360738830929261 0.28516084114777257 0.26716729922357496 2.415035652469137e-20 2.5948938724917285</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359560821407" sigma-channel="2.683407218369229" sigma-noise="0.15443319089880647" total="7.424940543884588">
        <stand>3.922760574430507e-08 2.386137365445005e-05 3.0229306485906373 5.742449540451554e-05 1.9286112175147496e-21 6.21898121584689 1.9286112175147496e-21 0.30229306485906365</stand>
        <channel-parameters>0.2709923617062241 2.258597419707678 0.26525506926529147 0.29765865479588455 0.29712921281344834 1.4680838300335745e-21 1.3336897838439843</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.0375193757175176" sigma-channel="2.9567797668470575" sigma-noise="0.15308884479350324" total="4.241757506257953">
        <stand>9.73424881321752e-09 2.3858874082206423e-05 3.02244470080342 5.74184799639589e-05 3.1347756377164e-20 0.000514669203499868 3.1347756377164e-20 0.3022444700803419</stand>
        <channel-parameters>0.24164899454121005 2.238018188706895 0.23439619547269014 0.2661523013216507 0.285572897179891 2.4271950003077133e-20 1.8622825877228928</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972341016286" sigma-channel="4.575164730305826" sigma-noise="0.14934059247053816" total="8.297848701145755">
        <stand>8.715890060534497e-08 2.3867690321729952e-05 3.023395796445997 5.7439697020165954e-05 1.1525526972943436e-20 6.218321861873705 5.02140115039612e-22 0.3023395796445997</stand>
        <channel-parameters>0.27285575721868166 2.392754293057786 0.28969962852631476 0.29052300964158206 0.2943493513380651 3.727207444780071e-22 3.8571281938390256</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.038229987783517" sigma-channel="3.4988639810254716" sigma-noise="0.15527535281058666" total="4.636485851544776">
        <stand>8.832221768437813e-08 2.386442788597122e-05 3.0231517628020206 5.743184568143133e-05 1.5501637768927253e-20 0.0006387932378020126 2.6525024626831077e-20 0.302315176280202</stand>
        <channel-parameters>0.24113105684875308 2.2898816736011036 0.2360738830929261 0.28516084114777257 0.26716729922357496 1.584055643017391e-20 2.594594562290827</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.9205719440732585" sigma-channel="2.683109748386531" sigma-noise="0.15443319089880647" total="7.42409883860876">
        <stand>3.922760574430507e-08 2.386137365445005e-05 3.0225955824170088 5.742449540451554e-05 9.094775640389076e-21 6.21826914292327 9.094775640389076e-21 0.3022595582417008</stand>
        <channel-parameters>0.2709923617062241 2.2583341718569274 0.26525506926529147 0.29765865479588455 0.29712921281344834 6.923060974748445e-21 1.3335370764827017</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.0375194035289006" sigma-channel="2.9564523894207997" sigma-noise="0.15308884479350324" total="4.2415293293960294">
        <stand>9.73424881321752e-09 2.385887408220642e-05 3.0224447285264135 5.74184799639589e-05 2.0324369519260175e-20 0.0005143747307791032 2.583606294821209e-20 0.3022444728526413</stand>
        <channel-parameters>0.24164899454121005 2.237764551050261 0.23439619547269014 0.2661523013216507 0.285572897179891 1.5736758793203855e-20 1.862067615543916</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920476377098884" sigma-channel="4.574645106889167" sigma-noise="0.14934059247053816" total="8.297148531425007">
        <stand>8.715890060534497e-08 2.3867690321729952e-05 3.0237308269720384 5.743969702016596e-05 1.0521246742864213e-20 6.21760530164097 5.02140115039612e-22 0.30237308269720375</stand>
        <channel-parameters>0.27285575721868166 2.3924772135865284 0.28969962852631476 0.29052300964158206 0.2943493513380651 3.727207444780071e-22 3.856683722795302</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.076460026684459" sigma-channel="6.9409459665975834" sigma-noise="0.15527535281058666" total="9.226278112126893">
        <stand>8.832221768437813e-08 2.386442788597121e-05 6.0463035772518205 5.743184568143132e-05 2.5491582108902595e-20 0.0012783798793864383 2.6869505466140573e-20 0.604630357725182</stand>
        <channel-parameters>0.24113105684875308 4.5801547213285945 0.2360738830929261 0.2851608411477726 0.267167299223575 2.1293862742200994e-20 5.189638089883007</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.842325304742097" sigma-channel="5.276272366353217" sigma-noise="0.15443319089880647" total="14.814616752946973">
        <stand>3.922760574430508e-08 2.3861373654450047e-05 6.045693745721058 5.742449540451553e-05 1.4880609292933324e-20 12.43760639523197 1.4880609292933324e-20 0.6045693745721057</stand>
        <channel-parameters>0.27099236170622404 4.51706321548998 0.26525506926529147 0.29765865479588455 0.29712921281344834 1.1327312464849169e-20 2.667303214007327</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.0750387643876556" sigma-channel="5.84560315079286" sigma-noise="0.15308884479350324" total="8.432117668757494">
        <stand>9.73424881321752e-09 2.385887408220642e-05 6.044889415469856 5.7418479963958915e-05 2.6180543787521586e-20 0.0010291911706393538 2.5491582108902595e-20 0.6044889415469855</stand>
        <channel-parameters>0.2416489945412101 4.475909558585471 0.23439619547269008 0.26615230132165063 0.2855728971798909 1.6536932969129476e-20 3.724457689356297</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.8416966974428" sigma-channel="9.095906259422557" sigma-noise="0.14934059247053816" total="16.563525613732143">
        <stand>8.715890060534497e-08 2.3867690321729952e-05 6.046959126526462 5.743969702016596e-05 1.004280230079224e-21 12.436285443631043 1.0019106627824601e-20 0.6046959126526463</stand>
        <channel-parameters>0.27285575721868166 4.785370046379943 0.2896996285263148 0.2905230096415821 0.29434935133806517 7.436826434455915e-21 7.71403415215619</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.0764599919721505" sigma-channel="6.940550005120783" sigma-noise="0.15527535281058666" total="9.225980210406412">
        <stand>8.832221768437813e-08 2.386442788597122e-05 6.046303542822485 5.743184568143133e-05 2.3424697073045627e-20 0.0012778509435314965 2.3424697073045627e-20 0.6046303542822484</stand>
        <channel-parameters>0.24113105684875308 4.579893805244336 0.2360738830929261 0.2851608411477726 0.267167299223575 1.973577522447897e-20 5.189338779682105</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.84153770420375" sigma-channel="5.2759697998116035" sigma-noise="0.15443319089880647" total="14.813773083042324">
        <stand>3.922760574430508e-08 2.3861373654450047e-05 6.045358716294234 5.7424495404515524e-05 1.4880609292933324e-20 12.43689432230835 1.4880609292933324e-20 0.6045358716294232</stand>
        <channel-parameters>0.27099236170622404 4.516799967639231 0.26525506926529147 0.29765865479588455 0.29712921281344834 1.1327312464849169e-20 2.667150506646045</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.075038792195984" sigma-channel="5.845271976487584" sigma-noise="0.15308884479350324" total="8.431888104107959">
        <stand>9.73424881321752e-09 2.385887408220642e-05 6.044889443189811 5.74184799639589e-05 2.6180543787521586e-20 0.0010288966979185889 2.824742882337855e-20 0.6044889443189809</stand>
        <channel-parameters>0.2416489945412101 4.475655920928839 0.23439619547269008 0.26615230132165063 0.2855728971798909 1.6536932969129476e-20 3.72424271717732</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.841200717312054" sigma-channel="9.09538354162724" sigma-noise="0.14934059247053816" total="16.56282408524533">
        <stand>8.715890060534497e-08 2.3867690321729952e-05 6.047294120309608 5.7439697020165954e-05 1.2027667087983048e-20 12.43556888339831 1.2027667087983048e-20 0.6047294120309609</stand>
        <channel-parameters>0.27285575721868166 4.785092966908686 0.2896996285263148 0.2905230096415821 0.29434935133806517 8.927709412367943e-21 7.713589681112466</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.127433365892669" sigma-channel="11.547609984978301" sigma-noise="0.15527535281058666" total="15.360218532981786">
        <stand>8.832221768437813e-08 2.3864427885971216e-05 10.077172617272115 5.743184568143133e-05 2.2965389287299634e-21 0.002130456820359083 0.0 1.0077172617272114</stand>
        <channel-parameters>0.24113105684875305 7.63350423018624 0.2360738830929261 0.2851608411477726 0.267167299223575 1.7312083530244712e-21 8.64929704640471</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.070279621694365" sigma-channel="8.76121091997688" sigma-noise="0.15443319089880647" total="24.678340062045088">
        <stand>3.922760574430508e-08 2.3861373654450047e-05 10.076044522837833 5.7424495404515524e-05 1.4656485091267505e-21 20.72910663441208 1.1785811430355051e-21 1.0076044522837835</stand>
        <channel-parameters>0.2709923617062241 7.52835094319972 0.26525506926529147 0.29765865479588455 0.2971292128134484 8.971512261048433e-22 4.445454454225119</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125064616246409" sigma-channel="9.718287172146047" sigma-noise="0.15308884479350324" total="14.03515141485348">
        <stand>9.734248813217522e-09 2.3858874082206423e-05 10.074815701693348 5.741847996395892e-05 4.0189431252774365e-21 0.0017152204601586678 5.7413473218249085e-22 1.0074815701693347</stand>
        <channel-parameters>0.24164899454121008 7.459764718423578 0.23439619547269014 0.2661523013216507 0.285572897179891 2.2227060442378324e-21 6.207357824867504</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.069329184426703" sigma-channel="15.140341551162713" sigma-noise="0.14934059247053816" total="27.594314521615953">
        <stand>8.715890060534499e-08 2.3867690321729952e-05 10.078376919022173 5.743969702016597e-05 2.499119060977704e-21 20.726903552640827 1.5625407536631633e-22 1.0078376919022172</stand>
        <channel-parameters>0.2728557572186817 7.975524384142822 0.2896996285263148 0.2905230096415821 0.29434935133806517 1.1598184162932648e-22 12.856575429912407</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433331189353" sigma-channel="11.547213320498381" sigma-noise="0.15527535281058666" total="15.359920305195947">
        <stand>8.832221768437813e-08 2.3864427885971216e-05 10.077172582851729 5.743184568143131e-05 5.7413473218249085e-22 0.0021299278845041407 5.7413473218249085e-22 1.007717258285173</stand>
        <channel-parameters>0.24113105684875305 7.633243314101979 0.2360738830929261 0.2851608411477726 0.267167299223575 1.2984062647683532e-21 8.648997736203807</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.06949205958215" sigma-channel="8.760907231861964" sigma-noise="0.15443319089880647" total="24.67749600390741">
        <stand>3.922760574430508e-08 2.3861373654450047e-05 10.075709580520984 5.7424495404515504e-05 3.1880527056742232e-21 20.728394561488464 1.1179577856944583e-21 1.0075709580520984</stand>
        <channel-parameters>0.2709923617062241 7.528087695348966 0.26525506926529147 0.29765865479588455 0.2971292128134484 8.510039415580773e-22 4.445301746863835</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125064644047496" sigma-channel="9.717955170604792" sigma-noise="0.15308884479350324" total="14.034921550846848">
        <stand>9.734248813217522e-09 2.3858874082206423e-05 10.074815729406097 5.741847996395892e-05 2.870673660912454e-21 0.0017149259874379027 5.7413473218249085e-22 1.0074815729406092</stand>
        <channel-parameters>0.24164899454121008 7.459511080766943 0.23439619547269014 0.2661523013216507 0.285572897179891 2.2227060442378324e-21 6.207142852688526</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.06883316586232" sigma-channel="15.139818166049187" sigma-noise="0.14934059247053816" total="27.59361267300789">
        <stand>8.715890060534499e-08 2.3867690321729952e-05 10.078711825704614 5.743969702016598e-05 5.5097170374177875e-22 20.726186992408092 2.4886764248576854e-21 1.007871182570461</stand>
        <channel-parameters>0.2728557572186817 7.975247304671564 0.2896996285263148 0.2905230096415821 0.29434935133806517 1.8472559790700018e-21 12.856130958868686</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127421788576756" sigma-channel="1.2640390978086553" sigma-noise="0.15527535281058666" total="1.6271299876828413">
        <stand>8.832221768437816e-08 2.3864427885971216e-05 1.0077161078101895 5.743184568143133e-05 1.8027830590530213e-20 0.00021328370317081166 2.5386004473001555e-16 0.10077161078101897</stand>
        <channel-parameters>0.24113105684875305 0.7634712166603217 0.23607388309292607 0.28516084114777274 0.2671672992235749 1.9137932715908147e-16 0.8650643942308769</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.3073823956140647" sigma-channel="1.0417768748503726" sigma-noise="0.15443319089880647" total="2.5363679123924228">
        <stand>3.922760574430502e-08 2.3861373654450043e-05 1.0077552435622261 5.7424495404515524e-05 1.405497873803352e-20 2.073231096256837 2.878563808391593e-20 0.10077552435622264</stand>
        <channel-parameters>0.27099236170622415 0.7529500293001321 0.2652550692652914 0.29765865479588455 0.2971292128134484 2.191200041999778e-20 0.44461416373508905</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.012507626413361" sigma-channel="1.0990062882627707" sigma-noise="0.15308884479350324" total="1.5021393775500793">
        <stand>9.734248813217522e-09 2.3858874082206423e-05 1.0074827272743887 5.7418479963958895e-05 1.9635407840641187e-20 0.0001716545587400315 2.539131521927424e-16 0.10074827272743886</stand>
        <channel-parameters>0.24164899454121008 0.7460945407083478 0.23439619547269008 0.2661523013216506 0.28557289717989104 1.965942598337149e-16 0.6208325199672896</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.307156118371103" sigma-channel="1.6183745148536492" sigma-noise="0.14934059247053816" total="2.8221282815322994">
        <stand>8.715890060534497e-08 2.386769032172996e-05 1.0076869166232931 5.743969702016597e-05 7.181544533589347e-21 2.0730128073688125 2.1901726200948655e-20 0.1007686916623293</stand>
        <channel-parameters>0.2728557572186817 0.7976748208999156 0.28969962852631487 0.290523009641582 0.29434935133806506 1.6256872236401767e-20 1.285857554960916</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.0127421441404465" sigma-channel="1.2636725946912901" sigma-noise="0.15527535281058666" total="1.626845263779705">
        <stand>8.832221768437816e-08 2.3864427885971216e-05 1.0077160733759583 5.7431845681431336e-05 2.5376755162466098e-20 0.00021275476731586978 2.5375773392074063e-16 0.10077160733759581</stand>
        <channel-parameters>0.24113105684875305 0.7632035377684998 0.23607388309292607 0.28516084114777274 0.2671672992235749 1.912799990798267e-16 0.8647650840299751</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.306594774063397" sigma-channel="1.0415265481660676" sigma-noise="0.15443319089880647" total="2.535548582205138">
        <stand>3.922760574430502e-08 2.3861373654450043e-05 1.0074201665009652 5.7424495404515524e-05 6.4287040583825e-22 2.0725190233332174 1.537367342557332e-20 0.10074201665009652</stand>
        <channel-parameters>0.27099236170622415 0.7526938345547362 0.2652550692652914 0.29765865479588455 0.2971292128134484 1.1702633931761515e-20 0.44446145637380646</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.0125076542256493" sigma-channel="1.0987073327863208" sigma-noise="0.15308884479350324" total="1.5019206861163368">
        <stand>9.734248813217522e-09 2.3858874082206423e-05 1.0074827549982832 5.741847996395892e-05 1.2286483268705305e-20 0.0001713600860192667 2.537855794552515e-16 0.1007482754998283</stand>
        <channel-parameters>0.24164899454121008 0.745833039210704 0.23439619547269008 0.2661523013216506 0.28557289717989104 1.9648974819551486e-16 0.6206175477883132</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.3066601592615323" sigma-channel="1.617887078770321" sigma-noise="0.14934059247053816" total="2.8214433013151003">
        <stand>8.715890060534497e-08 2.386769032172996e-05 1.008021958035808 5.743969702016597e-05 7.51630461028242e-21 2.072296247136079 7.538927985715588e-21 0.10080219580358081</stand>
        <channel-parameters>0.2728557572186817 0.7974023479815232 0.28969962852631487 0.290523009641582 0.29434935133806506 5.595875456150872e-21 1.2854130839171931</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.038226496762783" sigma-channel="3.499258909304233" sigma-noise="0.15527535281058666" total="4.636781598821208">
        <stand>8.832221768437813e-08 2.386442788597122e-05 3.0231482889957766 5.743184568143133e-05 2.6525024626831077e-20 0.0006393221736574931 7.614917748547639e-16 0.3023148288995778</stand>
        <channel-parameters>0.24113105684875308 2.2901459710891436 0.2360738830929261 0.2851608411477727 0.26716729922357496 5.740339791354365e-16 2.5948938724917285</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.921359560640974" sigma-channel="2.683404250105258" sigma-noise="0.15443319089880647" total="7.424939470972836">
        <stand>3.922760574430503e-08 2.386137365445004e-05 3.0229306481816023 5.7424495404515524e-05 9.094775640389076e-21 6.218981215846892 7.55308091147449e-20 0.30229306481816015</stand>
        <channel-parameters>0.2709923617062241 2.2585938931550005 0.26525506926529147 0.2976586547958846 0.29712921281344845 5.749502985552426e-20 1.3336897838439845</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.037522901961635" sigma-channel="2.9567827429608036" sigma-noise="0.15308884479350324" total="4.2417621059428186">
        <stand>9.73424881321752e-09 2.385887408220642e-05 3.0224482095475103 5.74184799639589e-05 2.583606294821209e-20 0.0005146692034993297 7.615908130960652e-16 0.302244820954751</stand>
        <channel-parameters>0.24164899454121005 2.2380221206273996 0.23439619547269014 0.2661523013216507 0.285572897179891 5.896932933558037e-16 1.8622825877228928</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972341139665" sigma-channel="4.575163525721298" sigma-noise="0.14934059247053816" total="8.29784803707987">
        <stand>8.715890060534497e-08 2.386769032172996e-05 3.0233957967256315 5.743969702016596e-05 1.0521246742864213e-20 6.218321861873705 6.584005681232901e-20 0.30233957967256303</stand>
        <channel-parameters>0.27285575721868166 2.3927519897813543 0.28969962852631487 0.29052300964158206 0.2943493513380651 4.8870732006005313e-20 3.8571281938390256</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.038226462046679" sigma-channel="3.498861768018243" sigma-noise="0.15527535281058666" total="4.636481871157363">
        <stand>8.832221768437813e-08 2.386442788597122e-05 3.023148254562665 5.743184568143132e-05 3.7548411484734906e-20 0.000638793237802551 7.613450260172179e-16 0.3023148254562665</stand>
        <channel-parameters>0.24113105684875308 2.2898782921973218 0.2360738830929261 0.2851608411477727 0.26716729922357496 5.739149152809572e-16 2.594594562290827</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.920571943892824" sigma-channel="2.6831127166349362" sigma-noise="0.15443319089880647" total="7.424099911182217">
        <stand>3.922760574430503e-08 2.3861373654450033e-05 3.0225955820079733 5.742449540451552e-05 1.9286112175147496e-21 6.218269142923271 9.041183891651527e-20 0.3022595582007973</stand>
        <channel-parameters>0.2709923617062241 2.258337698409604 0.26525506926529147 0.2976586547958846 0.29712921281344845 6.882264641230628e-20 1.3335370764827021</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.0375229297730195" sigma-channel="2.9564494133170567" sigma-noise="0.15308884479350324" total="4.241529780256157">
        <stand>9.73424881321752e-09 2.385887408220642e-05 3.022448237270505 5.74184799639589e-05 2.0324369519260175e-20 0.0005143747307785648 7.614561210878953e-16 0.3022448237270504</stand>
        <channel-parameters>0.24164899454121005 2.2377606191297557 0.23439619547269014 0.2661523013216507 0.285572897179891 5.895675326478207e-16 1.862067615543916</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.920476377222286" sigma-channel="4.574646311471858" sigma-noise="0.14934059247053816" total="8.297149195676441">
        <stand>8.715890060534497e-08 2.386769032172996e-05 3.023730827251672 5.743969702016596e-05 1.1525526972943436e-20 6.21760530164097 5.582181222762037e-20 0.30237308272516716</stand>
        <channel-parameters>0.27285575721868166 2.3924795168629625 0.28969962852631487 0.29052300964158206 0.2943493513380651 4.1434537632269647e-20 3.8566837227953017</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.076452975210781" sigma-channel="6.9409481979008945" sigma-noise="0.15527535281058666" total="9.226275146616976">
        <stand>8.832221768437813e-08 2.386442788597122e-05 6.0462965607731105 5.743184568143132e-05 2.3424697073045627e-20 0.0012783798793875153 1.5228815833810919e-15 0.604629656077311</stand>
        <channel-parameters>0.24113105684875308 4.5801581027323754 0.2360738830929261 0.2851608411477727 0.26716729922357496 1.1480014798701167e-15 5.189638089883007</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325304381228" sigma-channel="5.276269347240743" sigma-noise="0.15443319089880647" total="14.814615677343651">
        <stand>3.9227605744305045e-08 2.386137365445004e-05 6.0456937449029855 5.742449540451552e-05 1.4880609292933324e-20 12.437606395231972 1.7370021608255843e-19 0.6045693744902986</stand>
        <channel-parameters>0.27099236170622404 4.517059688937302 0.26525506926529147 0.29765865479588455 0.2971292128134484 1.322228535167128e-19 2.6673032140073274</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.075045816875894" sigma-channel="5.845606161418679" sigma-noise="0.15308884479350324" total="8.432124836952875">
        <stand>9.73424881321752e-09 2.385887408220642e-05 6.044896432958039 5.74184799639589e-05 2.4802620430283605e-20 0.001029191170638277 1.523107562811679e-15 0.6044896432958039</stand>
        <channel-parameters>0.2416489945412101 4.475913490505977 0.23439619547269008 0.26615230132165063 0.285572897179891 1.1793084363670921e-15 3.724457689356297</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.841696697689564" sigma-channel="9.09590504766555" sigma-noise="0.14934059247053816" total="16.56352494849865">
        <stand>8.715890060534497e-08 2.386769032172996e-05 6.04695912708573 5.743969702016597e-05 1.2027667087983048e-20 12.436285443631041 1.1003793248641588e-19 0.604695912708573</stand>
        <channel-parameters>0.27285575721868166 4.785367743103511 0.2896996285263148 0.29052300964158206 0.2943493513380651 8.167724284271176e-20 7.714034152156187</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.076452940498473" sigma-channel="6.940547773818221" sigma-noise="0.15527535281058666" total="9.22597388755984">
        <stand>8.832221768437813e-08 2.3864427885971213e-05 6.046296526343775 5.743184568143132e-05 2.273573539442664e-20 0.0012778509435325733 1.5227499917004758e-15 0.6046296526343773</stand>
        <channel-parameters>0.24113105684875308 4.5798904238405544 0.2360738830929261 0.2851608411477727 0.26716729922357496 1.1479002041814648e-15 5.189338779682105</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537703842882" sigma-channel="5.275972818921886" sigma-noise="0.15443319089880647" total="14.813774157970608">
        <stand>3.9227605744305045e-08 2.386137365445004e-05 6.045358715476161 5.742449540451552e-05 3.857222435029499e-21 12.436894322308351 1.8141545991940781e-19 0.6045358715476161</stand>
        <channel-parameters>0.27099236170622404 4.5168034941919055 0.26525506926529147 0.29765865479588455 0.2971292128134484 1.380957970207128e-19 2.6671505066460455</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.075045844684224" sigma-channel="5.845268965862901" sigma-noise="0.15308884479350324" total="8.431891098246894">
        <stand>9.73424881321752e-09 2.385887408220642e-05 6.044896460677994 5.7418479963958915e-05 2.6180543787521586e-20 0.001028896697917512 1.5229663256675621e-15 0.6044896460677992</stand>
        <channel-parameters>0.2416489945412101 4.475651989008334 0.23439619547269008 0.26615230132165063 0.285572897179891 1.1792038802747711e-15 3.7242427171773205</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.841200717558845" sigma-channel="9.095384753384144" sigma-noise="0.14934059247053816" total="16.562824750881223">
        <stand>8.715890060534497e-08 2.386769032172996e-05 6.047294120868877 5.743969702016597e-05 1.004280230079224e-21 12.43556888339831 1.2307160389071003e-19 0.6047294120868876</stand>
        <channel-parameters>0.27285575721868166 4.785095270185121 0.2896996285263148 0.29052300964158206 0.2943493513380651 9.135167347191374e-20 7.713589681112466</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421613436537" sigma-channel="11.547612220242856" sigma-noise="0.15527535281058666" total="15.360212464695731">
        <stand>8.832221768437813e-08 2.3864427885971216e-05 10.077160923140928 5.743184568143131e-05 5.7413473218249085e-22 0.002130456820360878 2.53807281748128e-15 1.0077160923140929</stand>
        <channel-parameters>0.24113105684875305 7.633507611590019 0.2360738830929261 0.2851608411477727 0.26716729922357496 1.913286460345467e-15 8.649297046404712</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.070279621092915" sigma-channel="8.761207889673786" sigma-noise="0.15443319089880647" total="24.678338985676252">
        <stand>3.922760574430503e-08 2.3861373654450047e-05 10.076044521474381 5.7424495404515504e-05 2.9121288237647424e-21 20.72910663441208 2.9971458987429275e-19 1.007604452147438</stand>
        <channel-parameters>0.2709923617062241 7.52834741664704 0.26525506926529147 0.2976586547958846 0.29712921281344845 2.2814662645517284e-19 4.445454454225119</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125076370393478" sigma-channel="9.71829019029158" sigma-noise="0.15308884479350324" total="14.03516198422441">
        <stand>9.734248813217522e-09 2.3858874082206423e-05 10.074827397506988 5.741847996395892e-05 1.7224041965474727e-21 0.0017152204601568737 2.538441411979341e-15 1.0074827397506985</stand>
        <channel-parameters>0.24164899454121008 7.45976865034408 0.23439619547269014 0.2661523013216507 0.285572897179891 1.965466939243682e-15 6.207357824867504</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.06932918483799" sigma-channel="15.140340337858815" sigma-noise="0.14934059247053816" total="27.594313856248938">
        <stand>8.715890060534499e-08 2.3867690321729962e-05 10.078376919954287 5.743969702016598e-05 6.227385452645901e-22 20.726903552640827 2.0733279320885999e-19 1.0078376919954288</stand>
        <channel-parameters>0.2728557572186817 7.975522080866391 0.28969962852631487 0.29052300964158206 0.2943493513380651 1.5389575683156658e-19 12.856575429912407</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.127421578733225" sigma-channel="11.547211085234004" sigma-noise="0.15527535281058666" total="15.359910875898105">
        <stand>8.832221768437813e-08 2.3864427885971216e-05 10.077160888720545 5.743184568143133e-05 2.2965389287299634e-21 0.002129927884505936 2.5379976058313642e-15 1.0077160888720544</stand>
        <channel-parameters>0.24113105684875305 7.633239932698198 0.2360738830929261 0.2851608411477727 0.26716729922357496 1.9132202416259633e-15 8.648997736203807</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.069492058980703" sigma-channel="8.760910262164506" sigma-noise="0.15443319089880647" total="24.677497079151365">
        <stand>3.922760574430503e-08 2.3861373654450043e-05 10.075709579157534 5.7424495404515504e-05 4.12102164547077e-21 20.728394561488464 2.958517606547693e-19 1.0075709579157532</stand>
        <channel-parameters>0.2709923617062241 7.5280912219016445 0.26525506926529147 0.2976586547958846 0.29712921281344845 2.252061908381534e-19 4.445301746863836</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.125076398194562" sigma-channel="9.717952152459425" sigma-noise="0.15308884479350324" total="14.034927940718738">
        <stand>9.734248813217522e-09 2.3858874082206423e-05 10.074827425219734 5.741847996395892e-05 6.315482054007399e-21 0.0017149259874361083 2.5383604589821036e-15 1.007482742521973</stand>
        <channel-parameters>0.24164899454121008 7.459507148846438 0.23439619547269014 0.2661523013216507 0.285572897179891 1.965398035356311e-15 6.207142852688528</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.06883316627363" sigma-channel="15.139819379353128" sigma-noise="0.14934059247053816" total="27.5936133390566">
        <stand>8.715890060534499e-08 2.386769032172996e-05 10.078711826636725 5.743969702016598e-05 1.878658271913789e-21 20.726186992408092 1.9898530732702873e-19 1.0078711826636724</stand>
        <channel-parameters>0.2728557572186817 7.975249607947998 0.28969962852631487 0.29052300964158206 0.2943493513380651 1.4769971501134602e-19 12.856130958868684</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.049381489444045" sigma-channel="1.3362850550704148" sigma-noise="0.15527535281058666" total="2.4514756113147214">
        <stand>9.847113853230733e-08 3.3744556388816544e-05 1.4250406229523975 8.12092443351695e-05 9.607540612044758e-22 1.4659182280117486 0.00021328370317075907 0.1425040622952397</stand>
        <channel-parameters>0.24113105684875305 1.0795556715994414 0.33381099676976084 0.20163219122029039 0.18897654414331325 0.0001607804352340794 0.6117807054473108</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.539025566995023" sigma-channel="1.6820689383484346" sigma-noise="0.15443319089880647" total="3.0495665845595523">
        <stand>7.76430111411755e-08 3.934365455261299e-09 0.00028399659593355154 9.468396676466303e-09 1.6075772501109746e-20 1.4657297056099603 2.0732310962568365 2.8399659593355158e-05</stand>
        <channel-parameters>0.27099236170622415 0.00012210195785140497 4.3736391561678503e-05 0.36450923426695303 0.3639098600198937 1.578170354240494 3.664161224638603e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491145745829384" sigma-channel="1.2453674702431654" sigma-noise="0.15308884479350324" total="2.4027581796985498">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 1.4250087340597275 8.122092804500381e-05 3.2117063277581577e-22 1.4655763751845476 0.00017165455874033794 0.14250087340597276</stand>
        <channel-parameters>0.24164899454121008 1.0553788604405943 0.3315635756721515 0.18812725174857528 0.2019123924375452 0.00013290874209360813 0.43889231123891287</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.539071141542999" sigma-channel="1.6427784821583538" sigma-noise="0.14934059247053816" total="3.0278550189562288">
        <stand>1.522399985323133e-07 2.689694885196074e-09 5.48514756610551e-06 6.472987423571426e-09 1.3779233572379782e-20 1.4661173767031517 2.0730128073688125 5.485147566105497e-07</stand>
        <channel-parameters>0.2728557572186817 9.045203810195079e-05 3.2646795671765256e-05 0.3558225896069246 0.3605421446207037 1.5387236624462786 7.248017799469824e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.048852113069891" sigma-channel="1.3358836114709618" sigma-noise="0.15527535281058666" total="2.450814240169603">
        <stand>9.847113853230733e-08 3.3744556388816544e-05 1.4248037005442404 8.12092443351695e-05 6.388170510731407e-21 1.46541075719312 0.00021275476731581717 0.142480370054424</stand>
        <channel-parameters>0.24113105684875305 1.0791787671377406 0.33381099676976084 0.20163219122029039 0.18897654414331325 0.00016038170558102015 0.6115689195171803</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.5381522467313045" sigma-channel="1.681560390827265" sigma-noise="0.15443319089880647" total="3.0485589687649965">
        <stand>7.76430111411755e-08 3.9343654552637826e-09 4.710450972199522e-05 9.468396676461404e-09 3.0773621644981505e-20 1.4652241204908096 2.0725190233332174 4.710450972199523e-06</stand>
        <channel-parameters>0.27099236170622415 0.00012615504912829822 4.3736391561678503e-05 0.36450923426695303 0.3639098600198937 1.5776283151112613 3.662897318079122e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.0489191426160462" sigma-channel="1.2450077241225184" sigma-noise="0.15308884479350324" total="2.4024050617045027">
        <stand>1.37233283357486e-07 3.374941127459417e-05 1.4252456013305663 8.122092804500381e-05 3.2117063277581577e-22 1.4650704220361102 0.00017136008601957301 0.14252456013305662</stand>
        <channel-parameters>0.24164899454121008 1.0550173515981598 0.3315635756721515 0.18812725174857528 0.2019123924375452 0.00013268073766899534 0.4387407947772283</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.5381945013417955" sigma-channel="1.6422803049877643" sigma-noise="0.14934059247053816" total="3.0268496063319503">
        <stand>1.522399985323133e-07 2.6896948851969014e-09 0.00023146964955688082 6.472987423571426e-09 6.430309000443898e-21 1.4656123418671954 2.072296247136079 2.3146964955688072e-05</stand>
        <channel-parameters>0.2728557572186817 8.930020624184889e-05 3.2646795671765256e-05 0.3558225896069246 0.3605421446207037 1.5381917852761249 7.245521067940324e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.147615078695128" sigma-channel="3.7550190470201374" sigma-noise="0.15527535281058666" total="7.205376439470333">
        <stand>9.847113853230733e-08 3.374455638881655e-05 4.2748849425998845 8.120924433516952e-05 2.882262183613428e-21 4.397247213216618 0.0006393221736573354 0.42748849425998836</stand>
        <channel-parameters>0.24113105684875308 3.2382901103366235 0.3338109967697609 0.20163219122029039 0.18897654414331325 0.000481942576049179 1.8351303304118016</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203373282299" sigma-channel="4.76961183909959" sigma-noise="0.15443319089880647" total="8.987747244405954">
        <stand>7.76430111411755e-08 3.934365455262897e-09 0.0006150938529312133 9.468396676465537e-09 1.515715692961776e-20 4.396683531710731 6.218981215846891 6.150938529312132e-05</stand>
        <channel-parameters>0.2709923617062241 0.0003703589648311081 4.373639156167852e-05 0.364509234266953 0.3639098600198939 4.733969023592249 0.00010991219767356328</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.147148244802598" sigma-channel="3.464081445485463" sigma-noise="0.15308884479350324" total="7.0576715706340805">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 4.275263073298277 8.122092804500381e-05 9.635118983274472e-22 4.396223172405205 0.0005146692035002489 0.4275263073298276</stand>
        <channel-parameters>0.24164899454121005 3.1657750724793483 0.3315635756721516 0.18812725174857534 0.20191239243754522 0.00039849822185621163 1.3165254172550542</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.6163367769794625" sigma-channel="4.651362717982129" sigma-noise="0.14934059247053816" total="8.925584779002632">
        <stand>1.5223999853231326e-07 2.6896948851983763e-09 0.00022050320410138527 6.472987423556997e-09 1.9290927001331693e-20 4.397847095273499 6.218321861873704 2.205032041013852e-05</stand>
        <channel-parameters>0.27285575721868166 0.00027020428244575045 3.264679567176527e-05 0.3558225896069246 0.3605421446207037 4.615639110168682 0.00021741556666879974</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.147085707726868" sigma-channel="3.7545905060952376" sigma-noise="0.15527535281058666" total="7.204701451260203">
        <stand>9.847113853230733e-08 3.3744556388816544e-05 4.274648027890028 8.120924433516952e-05 8.141124674290397e-21 4.396739742397989 0.0006387932378023932 0.42746480278900273</stand>
        <channel-parameters>0.24113105684875308 3.2379132058749227 0.3338109967697609 0.20163219122029039 0.18897654414331325 0.00048154384639611955 1.8349185444816705</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.615330053018233" sigma-channel="4.769073851347503" sigma-noise="0.15443319089880647" total="8.98672169517118">
        <stand>7.76430111411755e-08 3.934365455264138e-09 0.0003782094640354271 9.468396676465537e-09 1.515715692961776e-20 4.396177946591579 6.21826914292327 3.782094640354271e-05</stand>
        <channel-parameters>0.2709923617062241 0.00037441205610800135 4.373639156167852e-05 0.364509234266953 0.3639098600198939 4.733426984463016 0.00010989955860796843</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.146952807427537" sigma-channel="3.4636934842031377" sigma-noise="0.15308884479350324" total="7.057310930067682">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 4.275499932872606 8.122092804500381e-05 9.635118983274472e-22 4.395717219256767 0.0005143747307794839 0.4275499932872605</stand>
        <channel-parameters>0.24164899454121005 3.165413563636914 0.3315635756721516 0.18812725174857534 0.20191239243754522 0.00039827021743159876 1.3163739007933695</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.615460136777054" sigma-channel="4.6508349261566675" sigma-noise="0.14934059247053816" total="8.924561682108457">
        <stand>1.5223999853231326e-07 2.6896948851983763e-09 0.00045745030187094077 6.472987423564346e-09 8.267540143427869e-21 4.397342060437542 6.21760530164097 4.574503018709407e-05</stand>
        <channel-parameters>0.27285575721868166 0.00026905245058564853 3.264679567176527e-05 0.3558225896069246 0.3605421446207037 4.615107232998528 0.0002173905993535047</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.29496546080194" sigma-channel="7.460538112628844" sigma-noise="0.15527535281058666" total="14.382277811511313">
        <stand>9.847113853230737e-08 3.3744556388816544e-05 8.549651414853587 8.12092443351695e-05 5.2588624906769695e-21 8.794240691023921 0.0012783798793871996 0.8549651414853586</stand>
        <channel-parameters>0.24113105684875308 6.476391768442397 0.3338109967697608 0.20163219122029036 0.18897654414331325 0.0009636857872718282 3.6701547678585373</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.231970085036895" sigma-channel="9.485539192685446" sigma-noise="0.15443319089880647" total="17.944698828843066">
        <stand>7.764301114117547e-08 3.934365455264672e-09 0.001111732521824859 9.468396676464389e-09 3.031431385923552e-20 8.793114270861885 12.437606395231972 0.00011117325218248585</stand>
        <channel-parameters>0.27099236170622404 0.000742744475300663 4.373639156167852e-05 0.364509234266953 0.36390986001989384 9.467667027619884 0.0002198180758143292</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.294198770725977" sigma-channel="6.874829878994098" sigma-noise="0.15308884479350324" total="14.086661970588715">
        <stand>1.37233283357486e-07 3.374941127459417e-05 8.550644589371947 8.122092804500381e-05 1.9270237966548944e-21 8.792193368236191 0.0010291911706401151 0.8550644589371945</stand>
        <channel-parameters>0.2416489945412101 6.331369390537481 0.3315635756721516 0.18812725174857534 0.20191239243754522 0.0007968824415001167 2.6329750762792656</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235232461669" sigma-channel="9.24892636174511" sigma-noise="0.14934059247053816" total="17.82094081788584">
        <stand>1.5223999853231326e-07 2.6896948851974838e-09 0.0005594929501158733 6.472987423564747e-09 2.7558467144759564e-20 8.795441673129016 12.436285443631043 5.5949295011587325e-05</stand>
        <channel-parameters>0.27285575721868166 0.00053983264896145 3.264679567176526e-05 0.3558225896069246 0.3605421446207038 9.231012281752289 0.0004348186496799519</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.294436108082081" sigma-channel="7.460106740519232" sigma-noise="0.15527535281058666" total="14.381601518288685">
        <stand>9.847113853230737e-08 3.3744556388816544e-05 8.549414526126236 8.120924433516952e-05 5.2588624906769695e-21 8.79373322020529 0.001277850943532258 0.8549414526126234</stand>
        <channel-parameters>0.24113105684875308 6.476014863980695 0.3338109967697608 0.20163219122029036 0.18897654414331325 0.0009632870576187692 3.669942981928407</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231096764774462" sigma-channel="9.484998175214729" sigma-noise="0.15443319089880647" total="17.943671548827485">
        <stand>7.764301114117547e-08 3.934365455262189e-09 0.0008748741121084221 9.468396676486436e-09 3.031431385923552e-20 8.792608685742733 12.436894322308353 8.748741121084223e-05</stand>
        <channel-parameters>0.27099236170622404 0.0007467975665775561 4.373639156167852e-05 0.364509234266953 0.36390986001989384 9.467124988490651 0.0002198054367487343</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.294003315103012" sigma-channel="6.874438918793242" sigma-noise="0.15308884479350324" total="14.086300584411198">
        <stand>1.37233283357486e-07 3.374941127459417e-05 8.550881422969816 8.122092804500381e-05 1.9270237966548944e-21 8.791687415087752 0.0010288966979193502 0.8550881422969817</stand>
        <channel-parameters>0.2416489945412101 6.331007881695045 0.3315635756721516 0.18812725174857534 0.20191239243754522 0.0007966544370755039 2.6328235598175813</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231358592258015" sigma-channel="9.248395514749184" sigma-noise="0.14934059247053816" total="17.8199160148342">
        <stand>1.5223999853231326e-07 2.6896948851974838e-09 0.0007964140618287789 6.472987423572097e-09 2.7558467144759564e-20 8.794936638293061 12.43556888339831 7.964140618287788e-05</stand>
        <channel-parameters>0.27285575721868166 0.0005386808171013479 3.264679567176526e-05 0.3558225896069246 0.3605421446207038 9.230480404582135 0.0004347936823646569</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.491432628096533" sigma-channel="12.41649205454489" sigma-noise="0.15527535281058666" total="23.960221128520203">
        <stand>9.847113853230734e-08 3.3744556388816544e-05 14.249340031050508 8.12092443351695e-05 2.3595802118840346e-21 14.656898661433658 0.0021304568203603523 1.4249340031050506</stand>
        <channel-parameters>0.24113105684875305 10.793860645916762 0.33381099676976084 0.20163219122029036 0.18897654414331325 0.0016060100689020275 6.116854017787522</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325701142717" sigma-channel="15.789994295198637" sigma-noise="0.15443319089880647" total="29.896710555801217">
        <stand>7.764301114117549e-08 3.934365455263567e-09 0.0017739039407211421 9.468396676461556e-09 1.7224041965474727e-21 14.655021923063428 20.72910663441208 0.00017739039407211425</stand>
        <channel-parameters>0.2709923617062241 0.0012392584892600693 4.373639156167851e-05 0.36450923426695303 0.3639098600198939 15.779264366323394 0.0003663592466686837</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490266150985327" sigma-channel="11.438936639756056" sigma-noise="0.15308884479350324" total="23.46750337340913">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 14.251153290941723 8.122092804500381e-05 2.4937575733053456e-21 14.653486962677505 0.0017152204601599372 1.4251153290941725</stand>
        <channel-parameters>0.24164899454121008 10.552161814614989 0.33156357567215156 0.1881272517485753 0.2019123924375452 0.001328061401025324 4.388241288311549</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.386766506873034" sigma-channel="15.395598446944687" sigma-noise="0.14934059247053816" total="29.69064950159588">
        <stand>1.5223999853231326e-07 2.6896948851965135e-09 0.001011492754663712 6.472987423571025e-09 3.4448083930949455e-21 14.658901110269714 20.72690355264083 0.00010114927546637118</stand>
        <channel-parameters>0.2728557572186817 0.0008993371376490493 3.264679567176526e-05 0.35582258960692464 0.36054214462070383 15.3848431771971 0.0007246894270281547</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.49090331863552" sigma-channel="12.416060071153728" sigma-noise="0.15527535281058666" total="23.959544589565063">
        <stand>9.847113853230734e-08 3.3744556388816544e-05 14.249103203915869 8.12092443351695e-05 8.699276566424765e-22 14.65639119061503 0.00212992788450541 1.424910320391587</stand>
        <channel-parameters>0.24113105684875305 10.793483741455061 0.33381099676976084 0.20163219122029036 0.18897654414331325 0.001605611339248968 6.116642231857391</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.385452380884317" sigma-channel="15.789452624737523" sigma-noise="0.15443319089880647" total="29.89568290542009">
        <stand>7.764301114117549e-08 3.93436545526279e-09 0.001537107115834327 9.468396676461174e-09 5.7413473218249085e-22 14.654516337944273 20.72839456148846 0.00015371071158343268</stand>
        <channel-parameters>0.2709923617062241 0.0012433115805369627 4.373639156167851e-05 0.36450923426695303 0.3639098600198939 15.778722327194162 0.00036634660760308886</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.4900706521052" sigma-channel="11.438545030737183" sigma-noise="0.15308884479350324" total="23.467141793215156">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 14.251390062961216 8.122092804500381e-05 4.3779175025038425e-21 14.652981009529066 0.0017149259874391725 1.4251390062961218</stand>
        <channel-parameters>0.24164899454121008 10.551800305772554 0.33156357567215156 0.1881272517485753 0.2019123924375452 0.001327833396600711 4.388089771849865</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.38588986666659" sigma-channel="15.395066941285043" sigma-noise="0.14934059247053816" total="29.689624333455832">
        <stand>1.5223999853231326e-07 2.6896948851962873e-09 0.001248352265244042 6.472987423571407e-09 1.7224041965474727e-21 14.658396075433757 20.726186992408095 0.0001248352265244042</stand>
        <channel-parameters>0.2728557572186817 0.0008981853057889474 3.264679567176526e-05 0.35582258960692464 0.36054214462070383 15.384311300026944 0.0007246644597128599</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.049215104711093" sigma-channel="1.3362823233092307" sigma-noise="0.15527535281058666" total="2.4513350297654672">
        <stand>9.847113853230733e-08 3.3744556388816544e-05 1.4248037005442404 8.120924433516949e-05 9.276039478838805e-22 1.4659182280117482 0.00021328370317050523 0.142480370054424</stand>
        <channel-parameters>0.24113105684875305 1.0795522901956602 0.33381099676976084 0.20163219122029039 0.18897654414331325 0.00016078043523388806 0.6117807054473107</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.539025551394632" sigma-channel="1.6820689386081251" sigma-noise="0.15443319089880647" total="3.049566571714129">
        <stand>7.764301114117551e-08 3.934365455269678e-09 4.710450972229313e-05 9.468396676467509e-09 3.0773621644981505e-20 1.4657297056099603 2.0732310962568365 4.7104509722293135e-06</stand>
        <channel-parameters>0.27099236170622415 0.00012562851052846775 4.3736391561756925e-05 0.36450923426695303 0.3639098600198937 1.578170354240494 3.664161224637008e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.0492809526888927" sigma-channel="1.2453708023263141" sigma-noise="0.15308884479350324" total="2.4029017983972194">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 1.4252456013305663 8.122092804500381e-05 2.8801351097460283e-22 1.4655763751845479 0.00017165455874008405 0.14252456013305662</stand>
        <channel-parameters>0.24164899454121008 1.0553827923611 0.3315635756721515 0.18812725174857528 0.2019123924375452 0.00013290874209341154 0.438892311238913</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.5390711521932703" sigma-channel="1.642778482033149" sigma-noise="0.14934059247053816" total="3.027855027819306">
        <stand>1.522399985323133e-07 2.689694885195912e-09 0.0002314696495569319 6.472987423581053e-09 6.430309000443898e-21 1.466117376703152 2.0730128073688125 2.3146964955693192e-05</stand>
        <channel-parameters>0.2728557572186817 8.814876166913592e-05 3.264679567177995e-05 0.3558225896069246 0.3605421446207037 1.5387236624462786 7.24801779949671e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.0490185272785486" sigma-channel="1.3358863431020103" sigma-noise="0.15527535281058666" total="2.4509548510749166">
        <stand>9.847113853230733e-08 3.3744556388816544e-05 1.4250406229523975 8.120924433516949e-05 8.276528519819763e-21 1.4654107571931199 0.00021275476731556344 0.1425040622952397</stand>
        <channel-parameters>0.24113105684875305 1.0791821485415223 0.33381099676976084 0.20163219122029039 0.18897654414331325 0.00016038170558082884 0.6115689195171803</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.5381522623370634" sigma-channel="1.6815603905663916" sigma-noise="0.15443319089880647" total="3.0485589816140566">
        <stand>7.764301114117551e-08 3.934365455269678e-09 0.0002839965959338494 9.468396676462609e-09 1.6075772501109746e-20 1.4652241204908096 2.0725190233332174 2.8399659593384946e-05</stand>
        <channel-parameters>0.27099236170622415 0.0001226284964516806 4.3736391561756925e-05 0.36450923426695303 0.3639098600198937 1.5776283151112613 3.6628973180775266e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527351276915" sigma-channel="1.2450043922217608" sigma-noise="0.15308884479350324" total="2.402261413906672">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 1.4250087340597275 8.122092804500381e-05 7.060911060961281e-21 1.4650704220361102 0.0001713600860193192 0.14250087340597276</stand>
        <channel-parameters>0.24164899454121008 1.0550134196776542 0.3315635756721515 0.18812725174857528 0.2019123924375452 0.00013268073766879883 0.43874079477722844</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.5381944906878458" sigma-channel="1.642280305114622" sigma-noise="0.14934059247053816" total="3.026849597466805">
        <stand>1.522399985323133e-07 2.6896948851950845e-09 5.485147566054425e-06 6.4729874235663546e-09 1.3779233572379782e-20 1.4656123418671954 2.072296247136079 5.485147566054428e-07</stand>
        <channel-parameters>0.2728557572186817 9.160348267474463e-05 3.264679567177995e-05 0.3558225896069246 0.3605421446207037 1.5381917852761249 7.245521067967196e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.1474486895439275" sigma-channel="3.75501613093241" sigma-noise="0.15527535281058666" total="7.2052329573254195">
        <stand>9.847113853230733e-08 3.374455638881655e-05 4.274648027890028 8.12092443351695e-05 8.240575014252183e-21 4.397247213216618 0.0006393221736565738 0.42746480278900273</stand>
        <channel-parameters>0.24113105684875308 3.2382867289328425 0.3338109967697609 0.20163219122029039 0.18897654414331325 0.00048194257604860494 1.8351303304118012</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203357680626" sigma-channel="4.769611839374729" sigma-noise="0.15443319089880647" total="8.98774723133113">
        <stand>7.764301114117553e-08 3.93436545527189e-09 0.000378209464036321 9.468396676461806e-09 1.515715692961776e-20 4.396683531710731 6.218981215846891 3.782094640363209e-05</stand>
        <channel-parameters>0.2709923617062241 0.0003738855175086161 4.3736391561756945e-05 0.364509234266953 0.3639098600198939 4.733969023592249 0.00010991219767351543</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147314627295919" sigma-channel="3.4640850388124083" sigma-noise="0.15308884479350324" total="7.057818251945181">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 4.275499932872606 8.122092804500383e-05 1.0159346324980017e-20 4.3962231724052065 0.0005146692034994873 0.4275499932872605</stand>
        <channel-parameters>0.24164899454121005 3.165779004399854 0.3315635756721516 0.18812725174857534 0.20191239243754522 0.0003984982218556219 1.3165254172550542</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.616336787630614" sigma-channel="4.651362717848897" sigma-noise="0.14934059247053816" total="8.92558478802199">
        <stand>1.5223999853231326e-07 2.6896948851954076e-09 0.000457450301871094 6.4729874235785265e-09 8.267540143427869e-21 4.397847095273499 6.218321861873704 4.57450301871094e-05</stand>
        <channel-parameters>0.27285575721868166 0.0002679010060130165 3.264679567177995e-05 0.3558225896069246 0.3605421446207037 4.615639110168682 0.0002174155666696062</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252106702984" sigma-channel="3.7545934221771393" sigma-noise="0.15527535281058666" total="7.204844943814583">
        <stand>9.847113853230733e-08 3.374455638881655e-05 4.2748849425998845 8.120924433516948e-05 2.7828118436516414e-21 4.396739742397989 0.000638793237801632 0.42748849425998836</stand>
        <channel-parameters>0.24113105684875308 3.237916587278704 0.3338109967697609 0.20163219122029039 0.18897654414331325 0.0004815438463955457 1.8349185444816705</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615330068621695" sigma-channel="4.769073851071943" sigma-noise="0.15443319089880647" total="8.98672170824729">
        <stand>7.764301114117553e-08 3.93436545527189e-09 0.000615093852932107 9.468396676454456e-09 1.515715692961776e-20 4.396177946591579 6.21826914292327 6.150938529321072e-05</stand>
        <channel-parameters>0.2709923617062241 0.000370885503431829 4.3736391561756945e-05 0.364509234266953 0.3639098600198939 4.733426984463016 0.00010989955860792061</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786415140403" sigma-channel="3.463689890884824" sigma-noise="0.15308884479350324" total="7.057164238415636">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 4.275263073298277 8.122092804500383e-05 8.640405329238084e-22 4.395717219256768 0.0005143747307787224 0.4275263073298276</stand>
        <channel-parameters>0.24164899454121005 3.1654096317164075 0.3315635756721516 0.18812725174857534 0.20191239243754522 0.0003982702174310091 1.3163739007933697</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.615460126124677" sigma-channel="4.650834926290483" sigma-noise="0.14934059247053816" total="8.924561673088363">
        <stand>1.5223999853231326e-07 2.689694885196649e-09 0.00022050320410153858 6.472987423585876e-09 1.9290927001331693e-20 4.397342060437541 6.21760530164097 2.2050320410153854e-05</stand>
        <channel-parameters>0.27285575721868166 0.00027135572701862513 3.264679567177995e-05 0.3558225896069246 0.3605421446207037 4.615107232998528 0.000217390599354311</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.294799087442758" sigma-channel="7.460535177278353" sigma-noise="0.15527535281058666" total="14.382134061646815">
        <stand>9.847113853230737e-08 3.374455638881655e-05 8.549414526126236 8.120924433516949e-05 1.6589010545207106e-20 8.794240691023917 0.0012783798793856768 0.8549414526126234</stand>
        <channel-parameters>0.24113105684875308 6.476388387038616 0.3338109967697608 0.20163219122029036 0.18897654414331325 0.0009636857872706802 3.670154767858537</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.231970069436485" sigma-channel="9.48553919296224" sigma-noise="0.15443319089880647" total="17.94469881574731">
        <stand>7.76430111411755e-08 3.93436545527024e-09 0.0008748741121102099 9.468396676456924e-09 3.031431385923552e-20 8.793114270861885 12.437606395231972 8.748741121102097e-05</stand>
        <channel-parameters>0.27099236170622404 0.0007462710279788387 4.373639156175695e-05 0.364509234266953 0.36390986001989384 9.467667027619884 0.00021981807581423346</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294365137420233" sigma-channel="6.874833500093491" sigma-noise="0.15308884479350324" total="14.08680893533457">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 8.550881422969816 8.122092804500383e-05 9.295305792056208e-21 8.792193368236193 0.0010291911706385923 0.8550881422969817</stand>
        <channel-parameters>0.2416489945412101 6.331373322457986 0.3315635756721516 0.18812725174857534 0.20191239243754522 0.0007968824414989375 2.632975076279266</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235243111958" sigma-channel="9.24892636161096" sigma-noise="0.14934059247053816" total="17.820940826919426">
        <stand>1.5223999853231326e-07 2.689694885195272e-09 0.0007964140618290853 6.472987423571064e-09 2.7558467144759564e-20 8.795441673129016 12.436285443631043 7.964140618290853e-05</stand>
        <channel-parameters>0.27285575721868166 0.0005375293725288372 3.264679567177994e-05 0.3558225896069246 0.3605421446207038 9.231012281752289 0.00043481864968156474</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.294602486353181" sigma-channel="7.460109675868996" sigma-noise="0.15527535281058666" total="14.381745273388294">
        <stand>9.847113853230737e-08 3.374455638881655e-05 8.549651414853587 8.120924433516949e-05 5.565623687303283e-21 8.793733220205292 0.001277850943530735 0.8549651414853586</stand>
        <channel-parameters>0.24113105684875308 6.476018245384478 0.3338109967697608 0.20163219122029036 0.18897654414331325 0.0009632870576176212 3.669942981928407</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.231096780375767" sigma-channel="9.484998174937722" sigma-noise="0.15443319089880647" total="17.94367156192389">
        <stand>7.76430111411755e-08 3.9343654552727236e-09 0.0011117325218266466 9.468396676471623e-09 3.031431385923552e-20 8.792608685742735 12.436894322308353 0.0001111732521826646</stand>
        <channel-parameters>0.27099236170622404 0.0007432710139020516 4.373639156175695e-05 0.364509234266953 0.36390986001989384 9.467124988490651 0.00021980543674863864</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.293836943512385" sigma-channel="6.874435297695021" sigma-noise="0.15308884479350324" total="14.08615361446358">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 8.550644589371947 8.122092804500383e-05 2.0318692649960033e-20 8.791687415087752 0.0010288966979178273 0.8550644589371945</stand>
        <channel-parameters>0.2416489945412101 6.331003949774538 0.3315635756721516 0.18812725174857534 0.20191239243754522 0.0007966544370743247 2.6328235598175818</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.231358581607113" sigma-channel="9.248395514883628" sigma-noise="0.14934059247053816" total="17.81991600580024">
        <stand>1.5223999853231326e-07 2.68969488519403e-09 0.0005594929501161799 6.472987423571064e-09 2.7558467144759564e-20 8.794936638293061 12.43556888339831 5.594929501161799e-05</stand>
        <channel-parameters>0.27285575721868166 0.0005409840935344458 3.264679567177994e-05 0.3558225896069246 0.3605421446207038 9.230480404582135 0.0004347936823662696</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.491266297013457" sigma-channel="12.416489115035109" sigma-noise="0.15527535281058666" total="23.960077354509842">
        <stand>9.847113853230734e-08 3.3744556388816544e-05 14.249103203915869 8.12092443351695e-05 3.407172852179174e-22 14.656898661433656 0.0021304568203578144 1.424910320391587</stand>
        <channel-parameters>0.24113105684875305 10.79385726451298 0.33381099676976084 0.20163219122029036 0.18897654414331325 0.001606010068900114 6.11685401778752</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.386325685546183" sigma-channel="15.789994295475807" sigma-noise="0.15443319089880647" total="29.89671054270405">
        <stand>7.764301114117551e-08 3.934365455269192e-09 0.0015371071158373063 9.468396676464045e-09 5.7413473218249085e-22 14.655021923063428 20.72910663441208 0.00015371071158373062</stand>
        <channel-parameters>0.2709923617062241 0.0012427850419391355 4.373639156175694e-05 0.36450923426695303 0.3639098600198939 15.779264366323394 0.0003663592466685242</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.490432475402102" sigma-channel="11.4389402668644" sigma-noise="0.15308884479350324" total="23.467650364966346">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 14.251390062961216 8.122092804500383e-05 4.296549042535107e-21 14.653486962677507 0.0017152204601573989 1.4251390062961218</stand>
        <channel-parameters>0.24164899454121008 10.55216574653549 0.33156357567215156 0.1881272517485753 0.2019123924375452 0.0013280614010233586 4.38824128831155</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.38676651752068" sigma-channel="15.395598446810313" sigma-noise="0.14934059247053816" total="29.69064951063039">
        <stand>1.5223999853231326e-07 2.6896948851964812e-09 0.0012483522652445532 6.47298742357313e-09 1.7224041965474727e-21 14.658901110269715 20.72690355264083 0.0001248352265244553</stand>
        <channel-parameters>0.2728557572186817 0.0008970338612165982 3.264679567177994e-05 0.35582258960692464 0.36054214462070383 15.3848431771971 0.0007246894270308429</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.49106965266498" sigma-channel="12.41606301066336" sigma-noise="0.15527535281058666" total="23.959688366719654">
        <stand>9.847113853230734e-08 3.3744556388816544e-05 14.249340031050508 8.12092443351695e-05 2.2245968751917158e-21 14.656391190615027 0.0021299278845028718 1.4249340031050506</stand>
        <channel-parameters>0.24113105684875305 10.793487122858844 0.33381099676976084 0.20163219122029036 0.18897654414331325 0.0016056113392470546 6.116642231857391</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.385452396481387" sigma-channel="15.789452624460225" sigma-noise="0.15443319089880647" total="29.895682918517643">
        <stand>7.764301114117551e-08 3.9343654552685455e-09 0.001773903940724122 9.46839667646213e-09 1.7224041965474727e-21 14.654516337944276 20.72839456148846 0.0001773903940724122</stand>
        <channel-parameters>0.2709923617062241 0.001239785027862348 4.373639156175694e-05 0.36450923426695303 0.3639098600198939 15.778722327194162 0.0003663466076029293</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.48990432475137" sigma-channel="11.438541403629126" sigma-noise="0.15308884479350324" total="23.466994798533598">
        <stand>1.37233283357486e-07 3.3749411274594166e-05 14.251153290941723 8.122092804500381e-05 2.3767860317999042e-21 14.652981009529073 0.0017149259874366342 1.4251153290941725</stand>
        <channel-parameters>0.24164899454121008 10.551796373852047 0.33156357567215156 0.1881272517485753 0.2019123924375452 0.0013278333965987456 4.388089771849865</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.385889856018583" sigma-channel="15.395066941419595" sigma-noise="0.14934059247053816" total="29.6896243244211">
        <stand>1.5223999853231326e-07 2.689694885196158e-09 0.001011492754664223 6.472987423574087e-09 3.4448083930949455e-21 14.658396075433759 20.726186992408095 0.00010114927546642227</stand>
        <channel-parameters>0.2728557572186817 0.0009004885822222069 3.264679567177994e-05 0.35582258960692464 0.36054214462070383 15.384311300026944 0.0007246644597155478</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.538801893634521" sigma-channel="1.651913444339345" sigma-noise="0.15527535281058666" total="3.032893588291841">
        <stand>3.189691948440615e-08 3.468448750342055e-09 2.8584740095086408e-05 8.347127127256064e-09 1.067890601859433e-20 1.4659182280117486 2.072823871697705 2.8584740095086313e-06</stand>
        <channel-parameters>0.24113105684875305 0.00010939026063690078 3.4310906958022744e-05 0.34928670635947445 0.327208005279779 1.5625644120982114 6.288214308819669e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.049278140554955" sigma-channel="1.2392388778519836" sigma-noise="0.15443319089880647" total="2.3998132227711815">
        <stand>2.7002159225062824e-07 3.3751228627549925e-05 1.425085462635265 8.122530166481156e-05 6.706054166097633e-21 1.4657297056099603 0.00024112161632988677 0.14250854626352652</stand>
        <channel-parameters>0.27099236170622415 1.0650296905791024 0.37519568726588387 0.21048058944752807 0.21002137416787656 0.00018354489634340158 0.31433262778228843</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.538848267368307" sigma-channel="1.6921986688875335" sigma-noise="0.15308884479350324" total="3.0549505812867093">
        <stand>1.647773211806903e-08 2.7925382292496766e-09 0.00023693817483667193 6.720488980845446e-09 1.9635407840641187e-20 1.4655763751845479 2.0731223689205804 2.3693817483667183e-05</stand>
        <channel-parameters>0.24164899454121008 8.935150621703515e-05 2.7434669984553654e-05 0.32595890412791245 0.3497100579833891 1.6051777959253566 3.631540555444618e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.0496153313038796" sigma-channel="1.55785482099945" sigma-noise="0.14934059247053816" total="2.578786005504643">
        <stand>4.963699805501406e-08 3.3747637844676e-05 1.425170759048143 8.121666012985103e-05 1.6738003834653734e-22 1.4661173767031523 0.00016413289672264332 0.1425170759048143</stand>
        <channel-parameters>0.2728557572186817 1.1278706910107963 0.40961978370995616 0.20549794659941284 0.20814699529806993 0.00012183001044433494 0.909409766642818</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.537923334228145" sigma-channel="1.6514020528026114" sigma-noise="0.15527535281058666" total="3.0318796192479076">
        <stand>3.189691948440615e-08 3.468448750342883e-09 0.00026550714825236547 8.347127127256064e-09 1.8027830590530213e-20 1.4654107571931199 2.072106679667677 2.6550714825236555e-05</stand>
        <channel-parameters>0.24113105684875305 0.00011249618765670611 3.4310906958022744e-05 0.34928670635947445 0.327208005279779 1.5620237686030913 6.286037458022654e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.04908297603032" sigma-channel="1.2388939845304119" sigma-noise="0.15443319089880647" total="2.3994684740613077">
        <stand>2.7002159225062824e-07 3.3751228627549925e-05 1.4253223547214764 8.122530166481156e-05 6.4287040583825e-22 1.4652241204908094 0.00024214659996742779 0.14253223547214766</stand>
        <channel-parameters>0.27099236170622415 1.0646603690355534 0.37519568726588387 0.21048058944752807 0.21002137416787656 0.00018432512715957513 0.31422420267603435</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.53797002312237" sigma-channel="1.6916714446540844" sigma-noise="0.15308884479350324" total="3.05392866801535">
        <stand>1.647773211806903e-08 2.7925382292505046e-09 7.09039979437389e-08 6.720488980845446e-09 1.9635407840641187e-20 1.4650704220361102 2.07240452053712 7.09039979437458e-09</stand>
        <channel-parameters>0.24164899454121008 8.526967615067046e-05 2.7434669984553654e-05 0.32595890412791245 0.3497100579833891 1.6046219800684418 3.630286857985503e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.049087670640171" sigma-channel="1.557391372688486" sigma-noise="0.14934059247053816" total="2.5780866514245675">
        <stand>4.963699805501406e-08 3.374763784467601e-05 1.4249338042510202 8.121666012985103e-05 1.6738003834653734e-22 1.4656123418671954 0.0001662492358810772 0.142493380425102</stand>
        <channel-parameters>0.2728557572186817 1.1274831326775037 0.40961978370995616 0.20549794659941284 0.20814699529806993 0.0001234008937159039 0.9090965014025232</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.615527114049677" sigma-channel="4.717691177178047" sigma-noise="0.15527535281058666" total="8.959741832398958">
        <stand>3.1896919484406153e-08 3.468448750342301e-09 0.00032268047759304757 8.34712712725128e-09 2.1013331197879165e-20 4.397247213216618 6.217754423063087 3.2268047759304754e-05</stand>
        <channel-parameters>0.24113105684875308 0.00033127670893050765 3.4310906958022744e-05 0.34928670635947445 0.32720800527977895 4.687152592799514 0.00018862466075661986</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147639210205982" sigma-channel="3.376076841066467" sigma-noise="0.15443319089880647" total="7.015355465412893">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 4.275493283840664 8.122530166481155e-05 2.39753849333224e-20 4.396683531710731 0.0007243898326272013 0.4275493283840664</stand>
        <channel-parameters>0.2709923617062241 3.1947197501937583 0.37519568726588376 0.210480589447528 0.21002137416787647 0.0005514149198463782 0.942889458240611</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615666550420247" sigma-channel="4.844682617961992" sigma-noise="0.15308884479350324" total="9.027334206196926">
        <stand>1.6477732118069022e-08 2.7925382292477104e-09 0.00047394340541656436 6.720488980855476e-09 3.78928923240444e-21 4.396223172405205 6.218649258378282 4.739434054165643e-05</stand>
        <channel-parameters>0.24164899454121005 0.0002639726885847408 2.7434669984553654e-05 0.3259589041279124 0.3497100579833893 4.814977571919155 0.00010893367968874738</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318320088045" sigma-channel="4.383551910616045" sigma-noise="0.14934059247053816" total="7.5524597404259834">
        <stand>4.963699805501405e-08 3.3747637844676e-05 4.27527531849763 8.121666012985104e-05 5.02140115039612e-22 4.397847095273499 0.0004945150293263639 0.42752753184976294</stand>
        <channel-parameters>0.27285575721868166 3.383224514699096 0.4096197837099562 0.2054979465994128 0.20814699529806993 0.0003670609146045737 2.7279160346881595</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.614648554641992" sigma-channel="4.717154033997447" sigma-noise="0.15527535281058666" total="8.958712252682314">
        <stand>3.1896919484406153e-08 3.468448750342301e-09 0.000559595187449308 8.34712712725128e-09 4.306010491368682e-20 4.396739742397989 6.217037231033058 5.5959518744930804e-05</stand>
        <channel-parameters>0.24113105684875308 0.0003343826359503129 3.4310906958022744e-05 0.34928670635947445 0.32720800527977895 4.686611949304394 0.00018860289224864978</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.147444040272756" sigma-channel="3.375697077991851" sigma-noise="0.15443319089880647" total="7.01500168218789">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 4.275730168229559 8.122530166481155e-05 9.094775640389076e-21 4.396177946591578 0.0007254148162647423 0.427573016822956</stand>
        <channel-parameters>0.2709923617062241 3.1943504286502087 0.37519568726588376 0.210480589447528 0.21002137416787647 0.0005521951506625518 0.942781033134357</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614788306173814" sigma-channel="4.844130210244451" sigma-noise="0.15308884479350324" total="9.026296839570733">
        <stand>1.6477732118069022e-08 2.792538229250194e-09 0.00023708383108728243 6.720488980855476e-09 4.7882836664019735e-20 4.395717219256767 6.217931409994821 2.3708383108728244e-05</stand>
        <channel-parameters>0.24164899454121005 0.000259890858518376 2.7434669984553654e-05 0.3259589041279124 0.3497100579833893 4.81442175606224 0.0001089211427141562</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147790664830857" sigma-channel="4.3830578465616306" sigma-noise="0.14934059247053816" total="7.551743425027518">
        <stand>4.963699805501405e-08 3.3747637844676e-05 4.2750383713998605 8.121666012985104e-05 5.02140115039612e-22 4.397342060437541 0.0004966313684847977 0.42750383713998596</stand>
        <channel-parameters>0.27285575721868166 3.3828369563658036 0.4096197837099562 0.2054979465994128 0.20814699529806993 0.00036863179787614267 2.7276027694478646</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.23061494699978" sigma-channel="9.389341866273789" sigma-noise="0.15527535281058666" total="17.892889168066883">
        <stand>3.189691948440616e-08 3.468448750345153e-09 0.0007638313013665543 8.347127127247777e-09 3.1003275537854507e-20 8.79424069102392 12.435150250111159 7.638313013665542e-05</stand>
        <channel-parameters>0.24113105684875308 0.000664106381370918 3.4310906958022744e-05 0.3492867063594745 0.327208005279779 9.374034863851467 0.0003772384372592548</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.295180835262792" sigma-channel="6.684396457544969" sigma-noise="0.15443319089880647" total="13.995587782722966">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 8.551105022865366 8.122530166481156e-05 3.857222435029499e-21 8.793114270861885 0.0014492921570731735 0.8551105022865365</stand>
        <channel-parameters>0.27099236170622404 6.389254839615741 0.37519568726588376 0.210480589447528 0.21002137416787645 0.0011032199551008436 1.8857247039280944</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.230893977321895" sigma-channel="9.64456450862297" sigma-noise="0.15308884479350324" total="18.02834413094587">
        <stand>1.647773211806902e-08 2.7925382292484867e-09 0.0008294440354395233 6.720488980852145e-09 1.8601965322712703e-20 8.792193368236191 12.436939592564832 8.294440354395231e-05</stand>
        <channel-parameters>0.2416489945412101 0.000525904462136299 2.7434669984553654e-05 0.3259589041279124 0.3497100579833892 9.629677235909853 0.00021786109089019914</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296372801461642" sigma-channel="8.710591158570208" sigma-noise="0.14934059247053816" total="15.069753979970827">
        <stand>4.963699805501406e-08 3.3747637844676e-05 8.550432150453348 8.121666012985103e-05 1.2027667087983048e-20 8.795441673129016 0.0009900882282319445 0.8550432150453346</stand>
        <channel-parameters>0.27285575721868166 6.766255250231547 0.40961978370995616 0.2054979465994128 0.20814699529807 0.0007349072708449319 5.455675436756173</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.229736387590494" sigma-channel="9.388802104434378" sigma-noise="0.15527535281058666" total="17.89185808760286">
        <stand>3.189691948440616e-08 3.468448750343911e-09 0.0010007200287181566 8.347127127255126e-09 3.1003275537854507e-20 8.793733220205292 12.43443305808113 0.00010007200287181565</stand>
        <channel-parameters>0.24113105684875308 0.0006672123083907235 3.4310906958022744e-05 0.3492867063594745 0.327208005279779 9.373494220356347 0.0003772166687512847</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294985647080232" sigma-channel="6.684012855522834" sigma-noise="0.15443319089880647" total="13.995233100064986">
        <stand>2.7002159225062824e-07 3.375122862754992e-05 8.551341881275082 8.122530166481156e-05 7.166164422874324e-21 8.792608685742733 0.0014503171407107144 0.8551341881275081</stand>
        <channel-parameters>0.27099236170622404 6.388885518072192 0.37519568726588376 0.210480589447528 0.21002137416787645 0.001104000185917017 1.885616278821841</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230015733076607" sigma-channel="9.64400955054637" sigma-noise="0.15308884479350324" total="18.02730527935861">
        <stand>1.647773211806902e-08 2.7925382292497283e-09 0.0005926104375681702 6.7204889808594934e-09 2.962535218061653e-20 8.791687415087754 12.436221744181372 5.926104375681701e-05</stand>
        <channel-parameters>0.2416489945412101 0.0005218226320699345 2.7434669984553654e-05 0.3259589041279124 0.3497100579833892 9.629121420052938 0.00021784855391560805</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.29584516445493" sigma-channel="8.710093902951979" sigma-noise="0.14934059247053816" total="15.069036024877317">
        <stand>4.963699805501406e-08 3.3747637844676e-05 8.550195229341634 8.121666012985103e-05 1.2027667087983048e-20 8.794936638293064 0.0009922045673903786 0.8550195229341633</stand>
        <channel-parameters>0.27285575721868166 6.765867691898253 0.40961978370995616 0.2054979465994128 0.20814699529807 0.0007364781541165009 5.455362171515875</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.384065391368477" sigma-channel="15.63240036211034" sigma-noise="0.15527535281058666" total="29.81185715969015">
        <stand>3.189691948440615e-08 3.4684487503423593e-09 0.001352045874417666 8.347127127260868e-09 1.1482694643649817e-21 14.656898661433658 20.72501135284193 0.00013520458744176658</stand>
        <channel-parameters>0.24113105684875305 0.0011078792779581318 3.431090695802274e-05 0.34928670635947445 0.327208005279779 15.623211225254076 0.0006287234725961013</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.49190301436485" sigma-channel="11.116361031202542" sigma-noise="0.15443319089880647" total="23.313417195611308">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 14.251920688371262 8.122530166481156e-05 2.7469739780142493e-22 14.655021923063426 0.002415828589667803 1.4251920688371265</stand>
        <channel-parameters>0.2709923617062241 10.648634958845054 0.37519568726588376 0.21048058944752804 0.2100213741678765 0.001838960002106797 3.14283836484474</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.384530546957357" sigma-channel="16.058213688994684" sigma-noise="0.15308884479350324" total="30.03771053468003">
        <stand>1.6477732118069025e-08 2.7925382292506403e-09 0.00130343140391957 6.720488980842997e-09 2.2965389287299634e-21 14.65348696267751 20.72799337148024 0.00013034314039195695</stand>
        <channel-parameters>0.24164899454121008 0.0008751468268717105 2.7434669984553654e-05 0.32595890412791234 0.3497100579833892 16.04927678789745 0.00036309763915880157</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.493778767771516" sigma-channel="14.497401887106399" sigma-noise="0.14934059247053816" total="25.103623887223897">
        <stand>4.963699805501405e-08 3.3747637844675997e-05 14.25064124625111 8.121666012985103e-05 1.2790827550899108e-21 14.658901110269715 0.0016508524934393855 1.4250641246251106</stand>
        <channel-parameters>0.2728557572186817 11.276962897608149 0.40961978370995616 0.20549794659941284 0.20814699529806996 0.0012253690791654095 9.092687972846855</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.383186831955562" sigma-channel="15.63186003665026" sigma-noise="0.15527535281058666" total="29.810825758213678">
        <stand>3.189691948440615e-08 3.4684487503419713e-09 0.0015888730090568518 8.34712712725991e-09 1.1482694643649817e-21 14.656391190615025 20.724294160811894 0.00015888730090568516</stand>
        <channel-parameters>0.24113105684875305 0.001110985204977937 3.431090695802274e-05 0.34928670635947445 0.327208005279779 15.622670581758953 0.000628701704088131</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.491707782921722" sigma-channel="11.115976595031874" sigma-noise="0.15443319089880647" total="23.313062285602943">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 14.252157485196154 8.122530166481156e-05 4.825338905122619e-23 14.654516337944273 0.0024168535733053434 1.4252157485196153</stand>
        <channel-parameters>0.2709923617062241 10.648265637301504 0.37519568726588376 0.21048058944752804 0.2100213741678765 0.0018397402329229705 3.142729939738487</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.38365230271495" sigma-channel="16.057658182255256" sigma-noise="0.15308884479350324" total="30.036671365477158">
        <stand>1.6477732118069025e-08 2.792538229250511e-09 0.001066659384426586 6.72048898084472e-09 5.741347321824908e-21 14.652981009529068 20.727275523096775 0.00010666593844265857</stand>
        <channel-parameters>0.24164899454121008 0.0008710649968053456 2.7434669984553654e-05 0.32595890412791234 0.3497100579833892 16.048720972040535 0.0003630851021842105</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.493251174028558" sigma-channel="14.496903942580607" sigma-noise="0.14934059247053816" total="25.102905612992124">
        <stand>4.963699805501405e-08 3.3747637844676e-05 14.250404386740529 8.121666012985103e-05 2.901335763613851e-21 14.658396075433759 0.0016529688325978194 1.4250404386740525</stand>
        <channel-parameters>0.2728557572186817 11.276575339274856 0.40961978370995616 0.20549794659941284 0.20814699529806996 0.0012269399624369784 9.092374707606558</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.5388019074941544" sigma-channel="1.6519134445667236" sigma-noise="0.15527535281058666" total="3.0328936000174336">
        <stand>3.1896919484406153e-08 3.4684487503427245e-09 0.00026550714825241664 8.347127127273767e-09 1.8027830590530213e-20 1.4659182280117486 2.072823871697705 2.6550714825241664e-05</stand>
        <channel-parameters>0.24113105684875305 0.00011277166441848934 3.431090695803471e-05 0.3492867063594745 0.327208005279779 1.5625644120982114 6.288214308837757e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.0494445317698466" sigma-channel="1.2392358470548162" sigma-noise="0.15443319089880647" total="2.3999537461955764">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 1.4253223547214764 8.122530166481158e-05 6.097097797967283e-22 1.4657297056099607 0.0002411216163296329 0.14253223547214766</stand>
        <channel-parameters>0.27099236170622415 1.0650261640264254 0.37519568726588387 0.21048058944752807 0.21002137416787667 0.00018354489634320835 0.31433262778228843</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.5388482562016113" sigma-channel="1.692198668684488" sigma-noise="0.15308884479350324" total="3.0549505718940404">
        <stand>1.647773211806904e-08 2.792538229257166e-09 7.090399824170488e-08 6.720488980852796e-09 1.9635407840641187e-20 1.4655763751845476 2.0731223689205804 7.0903998241683714e-09</stand>
        <channel-parameters>0.24164899454121008 8.541958571149033e-05 2.7434669984622955e-05 0.32595890412791245 0.3497100579833891 1.6051777959253566 3.6315405554423886e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.0494489276163597" sigma-channel="1.557856488548447" sigma-noise="0.14934059247053816" total="2.5786547575004675">
        <stand>4.9636998055014025e-08 3.374763784467601e-05 1.4249338042510202 8.121666012985103e-05 1.3422642078563314e-22 1.4661173767031515 0.00016413289672238945 0.142493380425102</stand>
        <channel-parameters>0.2728557572186817 1.1278729942872292 0.40961978370995616 0.20549794659941278 0.20814699529806993 0.0001218300104441465 0.909409766642818</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.537923320363714" sigma-channel="1.6514020525757267" sigma-noise="0.15527535281058666" total="3.031879607518701">
        <stand>3.1896919484406153e-08 3.468448750343552e-09 2.8584740095137426e-05 8.347127127278666e-09 1.067890601859433e-20 1.46541075719312 2.072106679667677 2.8584740095137457e-06</stand>
        <channel-parameters>0.24113105684875305 0.00010911478387519496 3.431090695803471e-05 0.3492867063594745 0.327208005279779 1.5620237686030913 6.286037458040733e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.048916555453716" sigma-channel="1.2388970151226557" sigma-noise="0.15443319089880647" total="2.39932792167793">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 1.425085462635265 8.122530166481158e-05 6.097097797967283e-22 1.4652241204908096 0.00024214659996717397 0.14250854626352652</stand>
        <channel-parameters>0.27099236170622415 1.0646638955882302 0.37519568726588387 0.21048058944752807 0.21002137416787667 0.00018432512715938192 0.3142242026760344</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.5379700342929294" sigma-channel="1.6916714448568444" sigma-noise="0.15308884479350324" total="3.053928677410968">
        <stand>1.647773211806904e-08 2.792538229257994e-09 0.0002369381748369698 6.720488980847897e-09 1.9635407840641187e-20 1.4650704220361102 2.07240452053712 2.3693817483696982e-05</stand>
        <channel-parameters>0.24164899454121008 8.920159665665646e-05 2.7434669984622955e-05 0.32595890412791245 0.3497100579833891 1.6046219800684418 3.6302868579832765e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.0492541036625065" sigma-channel="1.5573897052180536" sigma-noise="0.14934059247053816" total="2.5782179286973106">
        <stand>4.9636998055014025e-08 3.3747637844676e-05 1.425170759048143 8.121666012985103e-05 7.214698151150251e-21 1.465612341867195 0.0001662492358808234 0.1425170759048143</stand>
        <channel-parameters>0.2728557572186817 1.127480829401071 0.40961978370995616 0.20549794659941278 0.20814699529806993 0.0001234008937157155 0.9090965014025231</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.61552712791046" sigma-channel="4.717691177416701" sigma-noise="0.15527535281058666" total="8.959741844305894">
        <stand>3.1896919484406153e-08 3.468448750343067e-09 0.0005595951874494612 8.34712712728234e-09 4.306010491368682e-20 4.397247213216618 6.217754423063087 5.5959518744946125e-05</stand>
        <channel-parameters>0.24113105684875308 0.00033465811271217357 3.431090695803472e-05 0.3492867063594745 0.32720800527977895 4.687152592799514 0.00018862466075716245</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805605800919" sigma-channel="3.3760735039543777" sigma-noise="0.15443319089880647" total="7.015499674383228">
        <stand>2.7002159225062824e-07 3.3751228627549905e-05 4.275730168229559 8.122530166481156e-05 1.8291293393901848e-21 4.396683531710731 0.0007243898326264397 0.427573016822956</stand>
        <channel-parameters>0.2709923617062241 3.1947162236410804 0.37519568726588376 0.210480589447528 0.2100213741678766 0.0005514149198457986 0.9428894582406112</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.615666539252627" sigma-channel="4.844682617749349" sigma-noise="0.15308884479350324" total="9.027334196661547">
        <stand>1.647773211806904e-08 2.792538229257761e-09 0.0002370838310881762 6.720488980848126e-09 4.7882836664019735e-20 4.396223172405205 6.218649258378282 2.3708383108817616e-05</stand>
        <channel-parameters>0.24164899454121005 0.00026004076807963707 2.7434669984622965e-05 0.3259589041279124 0.34971005798338917 4.814977571919155 0.00010893367968868054</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.14815191202985" sigma-channel="4.383553688284595" sigma-noise="0.14934059247053816" total="7.552325303112229">
        <stand>4.963699805501401e-08 3.3747637844676e-05 4.2750383713998605 8.121666012985103e-05 4.026792623568994e-22 4.397847095273499 0.0004945150293256023 0.42750383713998596</stand>
        <channel-parameters>0.27285575721868166 3.3832268179755296 0.4096197837099562 0.20549794659941276 0.20814699529806993 0.0003670609146040085 2.727916034688159</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.61464854077961" sigma-channel="4.7171540337589635" sigma-noise="0.15527535281058666" total="8.958712240774116">
        <stand>3.1896919484406153e-08 3.4684487503418253e-09 0.00032268047759320077 8.347127127274991e-09 2.1013331197879165e-20 4.396739742397989 6.217037231033058 3.2268047759320075e-05</stand>
        <channel-parameters>0.24113105684875308 0.0003310012321688792 3.431090695803472e-05 0.3492867063594745 0.32720800527977895 4.686611949304394 0.00018860289224919224</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.147277634890901" sigma-channel="3.3757004150939207" sigma-noise="0.15443319089880647" total="7.014857462796113">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 4.275493283840664 8.122530166481156e-05 1.8291293393901848e-21 4.396177946591579 0.0007254148162639805 0.4275493283840664</stand>
        <channel-parameters>0.2709923617062241 3.1943539552028857 0.37519568726588376 0.210480589447528 0.2100213741678766 0.0005521951506619722 0.9427810331343571</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.614788317342723" sigma-channel="4.8441302104569965" sigma-noise="0.15308884479350324" total="9.026296849107144">
        <stand>1.647773211806904e-08 2.7925382292565194e-09 0.00047394340541745807 6.720488980848126e-09 3.78928923240444e-21 4.395717219256768 6.217931409994821 4.73943405417458e-05</stand>
        <channel-parameters>0.24164899454121005 0.00026382277902480325 2.7434669984622965e-05 0.3259589041279124 0.34971005798338917 4.81442175606224 0.0001089211427140894</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.1479570826670065" sigma-channel="4.38305606889685" sigma-noise="0.14934059247053816" total="7.551877872818678">
        <stand>4.963699805501401e-08 3.3747637844676e-05 4.27527531849763 8.121666012985103e-05 1.1426066120260724e-20 4.397342060437541 0.0004966313684840362 0.42752753184976294</stand>
        <channel-parameters>0.27285575721868166 3.382834653089371 0.4096197837099562 0.20549794659941276 0.20814699529806993 0.00036863179787557747 2.727602769447864</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.230614960859443" sigma-channel="9.389341866513565" sigma-noise="0.15527535281058666" total="17.8928891799902">
        <stand>3.189691948440616e-08 3.4684487503429602e-09 0.0010007200287184632 8.347127127287852e-09 3.1003275537854507e-20 8.79424069102392 12.435150250111159 0.0001000720028718463</stand>
        <channel-parameters>0.24113105684875308 0.0006674877851527 3.431090695803471e-05 0.3492867063594745 0.327208005279779 9.374034863851467 0.0003772384372603398</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295347215055507" sigma-channel="6.684393086703133" sigma-noise="0.15443319089880647" total="13.995732338351896">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 8.551341881275082 8.12253016648116e-05 7.365128179123456e-21 8.793114270861885 0.00144929215707165 0.8551341881275081</stand>
        <channel-parameters>0.27099236170622404 6.389251313063063 0.37519568726588376 0.210480589447528 0.21002137416787658 0.0011032199550996837 1.8857247039280955</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230893966155177" sigma-channel="9.644564508409369" sigma-noise="0.15308884479350324" total="18.02834412139762">
        <stand>1.647773211806904e-08 2.7925382292586536e-09 0.0005926104375699577 6.720488980852145e-09 2.962535218061653e-20 8.792193368236193 12.436939592564832 5.9261043756995756e-05</stand>
        <channel-parameters>0.2416489945412101 0.000521972541631857 2.743466998462296e-05 0.3259589041279124 0.3497100579833892 9.629677235909853 0.00021786109089006551</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.296206409209276" sigma-channel="8.710592947720567" sigma-noise="0.14934059247053816" total="15.06961924440422">
        <stand>4.9636998055014005e-08 3.3747637844676e-05 8.550195229341634 8.1216660129851e-05 2.2852132240521448e-20 8.795441673129016 0.0009900882282304218 0.8550195229341633</stand>
        <channel-parameters>0.27285575721868166 6.766257553507979 0.40961978370995616 0.20549794659941276 0.20814699529807 0.0007349072708438015 5.455675436756171</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736373730034" sigma-channel="9.388802104194689" sigma-noise="0.15527535281058666" total="17.89185807567891">
        <stand>3.189691948440616e-08 3.468448750340477e-09 0.0007638313013668608 8.347127127280504e-09 3.1003275537854507e-20 8.793733220205294 12.43443305808113 7.638313013668607e-05</stand>
        <channel-parameters>0.24113105684875308 0.0006638309046094057 3.431090695803471e-05 0.3492867063594745 0.327208005279779 9.373494220356347 0.0003772166687523696</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.294819262394594" sigma-channel="6.684016226363426" sigma-noise="0.15443319089880647" total="13.995088539187234">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 8.551105022865366 8.122530166481158e-05 3.6582586787803696e-21 8.792608685742735 0.001450317140709191 0.8551105022865365</stand>
        <channel-parameters>0.27099236170622404 6.388889044624868 0.37519568726588376 0.210480589447528 0.21002137416787658 0.0011040001859158573 1.8856162788218414</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.230015744243968" sigma-channel="9.644009550759922" sigma-noise="0.15308884479350324" total="18.027305288907378">
        <stand>1.647773211806904e-08 2.7925382292586536e-09 0.0008294440354413106 6.720488980852145e-09 1.8601965322712703e-20 8.791687415087754 12.436221744181372 8.294440354413105e-05</stand>
        <channel-parameters>0.2416489945412101 0.0005257545525770232 2.743466998462296e-05 0.3259589041279124 0.3497100579833892 9.629121420052938 0.00021784855391547442</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.296011561595732" sigma-channel="8.710092113802203" sigma-noise="0.14934059247053816" total="15.069170765718155">
        <stand>4.9636998055014005e-08 3.3747637844676e-05 8.550432150453348 8.121666012985103e-05 8.053585247137988e-22 8.794936638293061 0.0009922045673888555 0.8550432150453346</stand>
        <channel-parameters>0.27285575721868166 6.765865388621821 0.40961978370995616 0.20549794659941276 0.20814699529807 0.0007364781541153707 5.455362171515875</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.384065405224696" sigma-channel="15.63240036235035" sigma-noise="0.15527535281058666" total="29.811857171614232">
        <stand>3.189691948440616e-08 3.4684487503439756e-09 0.0015888730090573623 8.347127127272159e-09 1.1482694643649817e-21 14.656898661433656 20.72501135284193 0.00015888730090573625</stand>
        <channel-parameters>0.24113105684875305 0.0011112606817400687 3.431090695803471e-05 0.3492867063594745 0.327208005279779 15.623211225254076 0.0006287234725979097</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.492069351875994" sigma-channel="11.116357653031258" sigma-noise="0.15443319089880647" total="23.31356179142632">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 14.252157485196154 8.122530166481156e-05 2.4190471699232e-21 14.65502192306343 0.0024158285896652637 1.4252157485196153</stand>
        <channel-parameters>0.2709923617062241 10.648631432292376 0.37519568726588376 0.21048058944752804 0.2100213741678766 0.0018389600021048644 3.1428383648447418</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.384530535793413" sigma-channel="16.05821368878088" sigma-noise="0.15308884479350324" total="30.037710525131207">
        <stand>1.647773211806904e-08 2.7925382292575605e-09 0.001066659384429565 6.720488980859647e-09 5.741347321824908e-21 14.653486962677507 20.72799337148024 0.00010666593844295646</stand>
        <channel-parameters>0.24164899454121008 0.0008712149063681507 2.743466998462296e-05 0.32595890412791234 0.3497100579833892 16.04927678789745 0.0003630976391585788</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.49361241780486" sigma-channel="14.497403678735278" sigma-noise="0.14934059247053816" total="25.10348911940275">
        <stand>4.963699805501401e-08 3.3747637844676e-05 14.250404386740529 8.121666012985103e-05 6.133822236402783e-22 14.658901110269712 0.0016508524934368473 1.4250404386740525</stand>
        <channel-parameters>0.2728557572186817 11.27696520088458 0.40961978370995616 0.20549794659941278 0.20814699529806996 0.0012253690791635254 9.092687972846853</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.383186818098867" sigma-channel="15.631860036410302" sigma-noise="0.15527535281058666" total="29.81082574628922">
        <stand>3.189691948440616e-08 3.4684487503439437e-09 0.0013520458744181766 8.347127127268331e-09 1.1482694643649817e-21 14.656391190615027 20.724294160811894 0.00013520458744181762</stand>
        <channel-parameters>0.24113105684875305 0.0011076038011967743 3.431090695803471e-05 0.3492867063594745 0.327208005279779 15.622670581758953 0.0006287017040899394</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491541442475594" sigma-channel="11.115979973202913" sigma-noise="0.15443319089880647" total="23.312917686634467">
        <stand>2.7002159225062824e-07 3.375122862754991e-05 14.251920688371262 8.122530166481156e-05 3.8967152233088983e-23 14.654516337944276 0.002416853573302805 1.4251920688371265</stand>
        <channel-parameters>0.2709923617062241 10.648269163854183 0.37519568726588376 0.21048058944752804 0.2100213741678766 0.001839740232921038 3.142729939738487</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.38365231387928" sigma-channel="16.05765818246903" sigma-noise="0.15308884479350324" total="30.03667137502629">
        <stand>1.647773211806904e-08 2.7925382292574633e-09 0.0013034314039225487 6.720488980858307e-09 2.2965389287299634e-21 14.652981009529068 20.727275523096775 0.00013034314039225484</stand>
        <channel-parameters>0.24164899454121008 0.0008749969173133167 2.743466998462296e-05 0.32595890412791234 0.3497100579833892 16.048720972040535 0.0003630851021839877</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.493417526927512" sigma-channel="14.496902150951904" sigma-noise="0.14934059247053816" total="25.10304038398164">
        <stand>4.963699805501401e-08 3.3747637844676e-05 14.25064124625111 8.121666012985103e-05 4.9844314151390076e-21 14.658396075433757 0.0016529688325952814 1.4250641246251106</stand>
        <channel-parameters>0.2728557572186817 11.276573035998423 0.40961978370995616 0.20549794659941278 0.20814699529806996 0.0012269399624350948 9.092374707606556</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.51979540825266" sigma-channel="1.1941226794650557" sigma-noise="0.15527535281058666" total="2.7927420769298488">
        <stand>7.176370753296272e-09 6.986305863356419e-06 0.2952110375306056 1.681315982703416e-05 1.5658603205076244e-20 2.502268535574876 0.00015081435282862248 0.029521103753060555</stand>
        <channel-parameters>0.24113105684875305 0.223507152216996 0.06911057585449033 0.34421465422181985 0.32254240484122093 0.00011368893603614204 1.044287184744569</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.9328949105642776" sigma-channel="1.3988820671430555" sigma-noise="0.15443319089880647" total="2.3909837689768834">
        <stand>2.7163793658157356e-08 1.686975710299458e-05 0.712271440478149 4.059855493925177e-05 8.726847929173862e-21 1.0365979129533627 1.465995767130029 0.07122714404781491</stand>
        <channel-parameters>0.27099236170622415 0.5323314957666787 0.1875327319225371 0.04727049807024271 0.4674252110297244 1.1159349593510293 0.3144155997211604</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.781308149124312" sigma-channel="1.3653908925904183" sigma-noise="0.15308884479350324" total="2.249619346935332">
        <stand>9.015543192099007e-08 4.073520922832338e-05 1.7201492650181418 9.803286554282609e-05 3.2117063277581577e-22 0.4295998920534689 0.00012137810250687749 0.17201492650181416</stand>
        <channel-parameters>0.24164899454121008 1.2738320921193573 0.40019399205530404 0.05517204165553815 0.05915691022080195 9.39806728133642e-05 0.12865115536233118</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329145940653003" sigma-channel="1.6297753275534945" sigma-noise="0.14934059247053816" total="2.532711799398458">
        <stand>1.6928058498883242e-07 1.6878907579248425e-05 0.712656666635352 4.0620576365561825e-05 9.186155714919853e-22 1.036585479597942 1.4658414135770497 0.0712656666635352</stand>
        <channel-parameters>0.2728557572186817 0.5641063859278252 0.20487165660878448 0.4570353562187017 0.04680537299583315 1.0880419360879636 0.9091873455274555</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.5188876281882817" sigma-channel="1.1937915498691347" sigma-noise="0.15527535281058666" total="2.791781435422442">
        <stand>7.176370753296272e-09 6.986305863356419e-06 0.2948066196663845 1.681315982703416e-05 1.373709508266729e-20 2.5014025681699237 0.00015044033869878032 0.029480661966638438</stand>
        <channel-parameters>0.24113105684875305 0.22342653667207402 0.06911057585449033 0.34421465422181985 0.32254240484122093 0.00011340699159460369 1.043925785204478</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.9323840794657727" sigma-channel="1.3984806817685633" sigma-noise="0.15443319089880647" total="2.390335971846601">
        <stand>2.7163793658157356e-08 1.6869757102994576e-05 0.7124389760981552 4.0598554939251764e-05 2.3424697073045627e-20 1.0362411350600247 1.4654922555370382 0.0712438976098155</stand>
        <channel-parameters>0.27099236170622415 0.5321439462039013 0.1875327319225371 0.04727049807024271 0.4674252110297244 1.1155516798070801 0.3143076103732914</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.7812042998071427" sigma-channel="1.3649793476153615" sigma-noise="0.15308884479350324" total="2.249287347465441">
        <stand>9.015543192099007e-08 4.073520922832339e-05 1.7200798329672613 9.803286554282609e-05 1.516060510208155e-21 0.429450059495883 0.00012116987884915018 0.1720079832967261</stand>
        <channel-parameters>0.24164899454121008 1.2733954892036452 0.40019399205530404 0.05517204165553815 0.05915691022080195 9.381944933857999e-05 0.12860628539432897</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.9324004550644505" sigma-channel="1.6292811713675583" sigma-noise="0.14934059247053816" total="2.532001434965152">
        <stand>1.6928058498883242e-07 1.6878907579248425e-05 0.7128242000974436 4.0620576365561825e-05 1.3779233572379782e-20 1.0362268695629315 1.4653347289773553 0.07128242000974438</stand>
        <channel-parameters>0.2728557572186817 0.5639106007349886 0.20487165660878448 0.4570353562187017 0.04680537299583315 1.08766584213419 0.9088730746929563</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.5584784316982905" sigma-channel="3.247689339528429" sigma-noise="0.15527535281058666" total="8.228134216438457">
        <stand>7.176370753296272e-09 6.986305863356419e-06 0.8852286881572369 1.681315982703416e-05 8.141124674290397e-21 7.505939639319676 0.00045206904435602524 0.08852286881572367</stand>
        <channel-parameters>0.24113105684875308 0.6704408411060656 0.0691105758544903 0.34421465422181985 0.322542404841221 0.00034078486366688774 3.1325001546936164</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.798173874711793" sigma-channel="3.869607316342469" sigma-noise="0.15443319089880647" total="6.9725555339869985">
        <stand>2.7163793658157353e-08 1.6869757102994576e-05 2.136981859776314 4.0598554939251764e-05 2.066885035856967e-20 3.1094369609667494 4.397483789797096 0.2136981859776314</stand>
        <channel-parameters>0.2709923617062241 1.5968069377372585 0.18753273192253703 0.04727049807024271 0.4674252110297245 3.3474215985091385 0.9431388098156119</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.343820585425728" sigma-channel="3.8696919146120194" sigma-noise="0.15308884479350324" total="6.599573483008855">
        <stand>9.015543192099007e-08 4.073520922832338e-05 5.1603783618755195 9.803286554282608e-05 1.7923348161485088e-21 1.2886498436028204 0.0003639260838629051 0.5160378361875518</stand>
        <channel-parameters>0.24164899454121005 3.82105967344236 0.4001939920553039 0.05517204165553814 0.05915691022080197 0.0002817807949653084 0.38590859611899136</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.79822961711784" sigma-channel="4.613102947172095" sigma-noise="0.14934059247053816" total="7.410970793802241">
        <stand>1.6928058498883242e-07 1.6878907579248425e-05 2.1381375360899733 4.0620576365561825e-05 1.9290927001331693e-20 3.1093978287588167 4.397017556131454 0.21381375360899732</stand>
        <channel-parameters>0.27285575721868166 1.6921233725906393 0.20487165660878445 0.4570353562187016 0.046805372995833136 3.263749714310117 2.7272477657478675</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.55757065318658" sigma-channel="3.2473241166943962" sigma-noise="0.15527535281058666" total="8.227156163095636">
        <stand>7.176370753296272e-09 6.986305863356417e-06 0.8848242834337333 1.681315982703416e-05 2.882262183613428e-21 7.505073671914725 0.00045169503022618316 0.08848242834337332</stand>
        <channel-parameters>0.24113105684875308 0.6703602255611439 0.0691105758544903 0.34421465422181985 0.322542404841221 0.0003405029192253494 3.1321387551535254</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.797663041584341" sigma-channel="3.8691720459560184" sigma-noise="0.15443319089880647" total="6.971889175496959">
        <stand>2.7163793658157353e-08 1.6869757102994576e-05 2.1371493899525986 4.0598554939251764e-05 2.066885035856967e-20 3.109080183073411 4.396980278204105 0.2137149389952599</stand>
        <channel-parameters>0.2709923617062241 1.5966193881744812 0.18753273192253703 0.04727049807024271 0.4674252110297245 3.3470383189651893 0.9430308204677434</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.343716738308732" sigma-channel="3.8692563243543874" sigma-noise="0.15308884479350324" total="6.599233991702184">
        <stand>9.015543192099007e-08 4.073520922832338e-05 5.160308932080688 9.803286554282608e-05 4.5481815306244646e-21 1.2885000110452358 0.0003637178602051778 0.5160308932080687</stand>
        <channel-parameters>0.24164899454121005 3.820623070526647 0.4001939920553039 0.05517204165553814 0.05915691022080197 0.0002816195714905242 0.3858637261509893</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.797715476086959" sigma-channel="4.612579251614013" sigma-noise="0.14934059247053816" total="7.410242553833024">
        <stand>1.6928058498883242e-07 1.687890757924843e-05 2.1383050641084136 4.0620576365561825e-05 1.9290927001331693e-20 3.1090392187238054 4.396510871531759 0.2138305064108413</stand>
        <channel-parameters>0.27285575721868166 1.6919275873978026 0.20487165660878445 0.4570353562187016 0.046805372995833136 3.2633736203563437 2.7269334949133683</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.11650296922706" sigma-channel="6.428939149359884" sigma-noise="0.15527535281058666" total="16.427538800441567">
        <stand>7.176370753296271e-09 6.986305863356417e-06 1.7702551517771306 1.681315982703416e-05 2.730563620648462e-20 15.011446294936876 0.0009039510816471295 0.17702551517771303</stand>
        <channel-parameters>0.24113105684875308 1.3408413744396703 0.06911057585449032 0.3442146542218198 0.32254240484122104 0.0006814287551130064 6.264819609617187</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596092331236727" sigma-channel="7.674900382634151" sigma-noise="0.15443319089880647" total="13.90673588044212">
        <stand>2.7163793658157353e-08 1.6869757102994576e-05 4.274047493827313 4.059855493925175e-05 2.4802620430283605e-20 6.218695532986828 8.794715823797697 0.4274047493827312</stand>
        <channel-parameters>0.27099236170622404 3.1935201006931275 0.18753273192253703 0.04727049807024271 0.4674252110297244 6.694651557246302 1.8862236249572895</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.687589241417827" sigma-channel="7.6954149995292" sigma-noise="0.15308884479350324" total="13.170702790764405">
        <stand>9.015543192099007e-08 4.073520922832338e-05 10.320722005046429 9.803286554282609e-05 3.5846696322970176e-21 2.577224770926849 0.0007277480558969463 1.0320722005046428</stand>
        <channel-parameters>0.2416489945412101 7.641901045426865 0.4001939920553039 0.05517204165553815 0.059156910220801946 0.0005634809781932247 0.7717947572539818</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.59620216206228" sigma-channel="9.172543779564231" sigma-noise="0.14934059247053816" total="14.786134267752333">
        <stand>1.6928058498883245e-07 1.687890757924843e-05 4.27635884537559 4.0620576365561825e-05 3.3070160573711475e-20 6.218616352500126 8.793781769963063 0.42763588453755885</stand>
        <channel-parameters>0.27285575721868166 3.3841488525848606 0.20487165660878445 0.4570353562187016 0.046805372995833136 6.527311381643347 5.454338396078485</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.11559519596056" sigma-channel="6.428570162308962" sigma-noise="0.15527535281058666" total="16.426559070452505">
        <stand>7.176370753296271e-09 6.986305863356417e-06 1.7698507914048098 1.6813159827034165e-05 2.730563620648462e-20 15.010580327531924 0.0009035770675172871 0.17698507914048098</stand>
        <channel-parameters>0.24113105684875308 1.3407607588947492 0.06911057585449032 0.3442146542218198 0.32254240484122104 0.0006811468106714679 6.2644582100770965</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.595581491269163" sigma-channel="7.674461476897939" sigma-noise="0.15443319089880647" total="13.906067693331053">
        <stand>2.7163793658157353e-08 1.6869757102994576e-05 4.274215005630515 4.059855493925177e-05 1.9290927001331693e-20 6.218338755093492 8.794212312204706 0.42742150056305134</stand>
        <channel-parameters>0.27099236170622404 3.193332551130352 0.18753273192253703 0.04727049807024271 0.4674252110297244 6.694268277702354 1.886115635609421</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687485401727363" sigma-channel="7.694976932653182" sigma-noise="0.15308884479350324" total="13.170362576656736">
        <stand>9.015543192099007e-08 4.073520922832338e-05 10.320652582865986 9.803286554282609e-05 3.5846696322970176e-21 2.5770749383692633 0.0007275398322392193 1.0320652582865983</stand>
        <channel-parameters>0.2416489945412101 7.64146444251115 0.4001939920553039 0.05517204165553815 0.059156910220801946 0.0005633197547184405 0.7717498872859794</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595688014187736" sigma-channel="9.172017035006364" sigma-noise="0.14934059247053816" total="14.78540427669746">
        <stand>1.6928058498883245e-07 1.687890757924843e-05 4.2765263550211845 4.0620576365561825e-05 2.7558467144759564e-20 6.2182577424651155 8.793275085363366 0.4276526355021183</stand>
        <channel-parameters>0.27285575721868166 3.383953067392023 0.20487165660878445 0.4570353562187016 0.046805372995833136 6.526935287689574 5.454024125243987</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.193869017257846" sigma-channel="10.691069680416433" sigma-noise="0.15527535281058666" total="27.36885305242905">
        <stand>7.176370753296272e-09 6.986305863356421e-06 2.9502904136028603 1.681315982703415e-05 5.115840426716421e-22 25.018788502426478 0.0015064604647019354 0.2950290413602859</stand>
        <channel-parameters>0.24113105684875305 2.2347087522178124 0.06911057585449032 0.3442146542218198 0.322542404841221 0.0011356206103744979 10.441245549515283</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.32665027838605" sigma-channel="12.7684484930521" sigma-noise="0.15443319089880647" total="23.16412177297502">
        <stand>2.7163793658157356e-08 1.6869757102994576e-05 7.1234683487570365 4.059855493925177e-05 2.870673660912454e-21 10.364373629013603 14.657691869131837 0.7123468348757036</stand>
        <channel-parameters>0.2709923617062241 5.322470984634288 0.18753273192253703 0.04727049807024271 0.4674252110297244 11.157624835562524 3.143670045146194</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.812614112895076" sigma-channel="12.809935823009527" sigma-noise="0.15308884479350324" total="21.940991625697592">
        <stand>9.015543192099004e-08 4.0735209228323376e-05 17.201180191992112 9.803286554282608e-05 4.932568658569789e-22 4.29532467402555 0.001212844018609002 1.7201180191992114</stand>
        <channel-parameters>0.24164899454121008 12.736356208072868 0.4001939920553039 0.05517204165553815 0.05915691022080195 0.0009390812224971131 1.2863096387673019</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.326832227117503" sigma-channel="15.26834326158844" sigma-noise="0.14934059247053816" total="24.63069330127352">
        <stand>1.6928058498883242e-07 1.687890757924843e-05 7.127320600618016 4.0620576365561825e-05 5.7413473218249085e-22 10.364241050821875 14.656134055071872 0.7127320600618016</stand>
        <channel-parameters>0.2728557572186817 5.640182825910488 0.20487165660878448 0.4570353562187017 0.046805372995833136 10.878726938087656 9.090459236519308</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.192961256425665" sigma-channel="10.69069987516163" sigma-noise="0.15527535281058666" total="27.36787297404999">
        <stand>7.176370753296272e-09 6.9863058633564206e-06 2.9498861583670415 1.681315982703415e-05 3.84874217348237e-21 25.017922535021526 0.001506086450572093 0.29498861583670394</stand>
        <channel-parameters>0.24113105684875305 2.2346281366728893 0.06911057585449032 0.3442146542218198 0.322542404841221 0.0011353386659329597 10.44088414997519</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.326139422204164" sigma-channel="12.768008799917814" sigma-noise="0.15443319089880647" total="23.163453181503485">
        <stand>2.7163793658157356e-08 1.6869757102994576e-05 7.123635817006009 4.059855493925177e-05 8.612020982737363e-21 10.364016851120267 14.657188357538839 0.7123635817006008</stand>
        <channel-parameters>0.2709923617062241 5.322283435071511 0.18753273192253703 0.04727049807024271 0.4674252110297244 11.15724155601857 3.143562055798324</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.81251029080958" sigma-channel="12.809497222299507" sigma-noise="0.15308884479350324" total="21.940651269793616">
        <stand>9.015543192099004e-08 4.0735209228323396e-05 17.201110787861914 9.803286554282608e-05 1.1528950615725067e-21 4.295174841467967 0.0012126357949512748 1.7201110787861913</stand>
        <channel-parameters>0.24164899454121008 12.735919605157157 0.4001939920553039 0.05517204165553815 0.05915691022080195 0.0009389199990223291 1.286264768799299</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.32631806302023" sigma-channel="15.26781585965722" sigma-noise="0.14934059247053816" total="24.629962923439045">
        <stand>1.6928058498883242e-07 1.6878907579248425e-05 7.127488066709941 4.0620576365561825e-05 2.870673660912454e-21 10.363882440786867 14.655627370472178 0.7127488066709938</stand>
        <channel-parameters>0.2728557572186817 5.639987040717652 0.20487165660878448 0.4570353562187017 0.046805372995833136 10.878350844133882 9.09014496568481</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.7812193238231249" sigma-channel="1.3991117656006067" sigma-noise="0.15527535281058666" total="2.2703229830562455">
        <stand>1.3208284886141259e-07 4.0735703437971604e-05 1.720170097327448 9.803405490183299e-05 9.096271951000902e-22 0.4291470961907265 0.00015081435282844299 0.17201700973274486</stand>
        <channel-parameters>0.24113105684875305 1.303212728882185 0.40296946304658704 0.059063674787079905 0.055289213143349614 0.00011368893603600673 0.179098613902803</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.9327990981334116" sigma-channel="1.399210614422156" sigma-noise="0.15443319089880647" total="2.3910985566697462">
        <stand>8.264000572117835e-08 1.6875321135980747e-05 0.7125052493537566 4.061194527424555e-05 2.3424697073045627e-20 1.0362569154933676 1.465995767130029 0.07125052493537562</stand>
        <channel-parameters>0.27099236170622415 0.5325066676607766 0.1875945845206528 0.4682234046403139 0.047221048491704144 1.1159349593510293 0.3143637806561743</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.519801757488095" sigma-channel="0.9457588146060206" sigma-noise="0.15308884479350324" total="2.695792430222566">
        <stand>1.0392173861215656e-07 6.993665918315127e-06 0.29552182611867805 1.6830872446947575e-05 7.636938082910485e-21 2.5022378785330552 0.00012137810250669797 0.02955218261186781</stand>
        <channel-parameters>0.24164899454121008 0.21870178604524537 0.06870771344917063 0.321224152530351 0.3447041540171771 9.398067281322522e-05 0.7493386143376752</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.9329797101830462" sigma-channel="1.6314698982268954" sigma-noise="0.14934059247053816" total="2.5338522453685535">
        <stand>4.601928567122506e-08 1.6875103776263136e-05 0.7124971951242122 4.061142217895833e-05 2.847708271625155e-20 1.036817598566519 1.4658414135770497 0.07124971951242123</stand>
        <channel-parameters>0.2728557572186817 0.5639800960911817 0.2048254870675775 0.04617377580212682 0.46307821773384783 1.0880419360879636 0.9092898479781795</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.7811159481166035" sigma-channel="1.3986869074062178" sigma-noise="0.15527535281058666" total="2.2699800705678737">
        <stand>1.3208284886141259e-07 4.0735703437971604e-05 1.7201007383460734 9.803405490183299e-05 2.746858338084061e-21 0.4289988008999874 0.00015044033869860085 0.17201007383460729</stand>
        <channel-parameters>0.24113105684875305 1.3027651030527387 0.40296946304658704 0.059063674787079905 0.055289213143349614 0.0001134069915944684 0.17903672489742187</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.9322875274633846" sigma-channel="1.398809591226396" sigma-noise="0.15443319089880647" total="2.3904503700660062">
        <stand>8.264000572117835e-08 1.6875321135980753e-05 0.7126727297348899 4.061194527424556e-05 1.6075772501109746e-20 1.035898688054268 1.4654922555370382 0.07126727297348893</stand>
        <channel-parameters>0.27099236170622415 0.5323198627360286 0.1875945845206528 0.4682234046403139 0.047221048491704144 1.1155516798070801 0.31425580918264334</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.5188945452534064" sigma-channel="0.945534953571649" sigma-noise="0.15308884479350324" total="2.694865910009868">
        <stand>1.0392173861215656e-07 6.993665918315127e-06 0.29511741316089507 1.683087244694757e-05 7.636938082910485e-21 2.501372520171024 0.0001211698788489707 0.029511741316089503</stand>
        <channel-parameters>0.24164899454121008 0.2186215776777642 0.06870771344917063 0.321224152530351 0.3447041540171771 9.381944933844104e-05 0.749079467734636</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324671507784428" sigma-channel="1.6309756683065846" sigma-noise="0.14934059247053816" total="2.5331430145187843">
        <stand>4.601928567122506e-08 1.6875103776263136e-05 0.7126647663498812 4.061142217895833e-05 2.1128158144315666e-20 1.0364619814870486 1.4653347289773553 0.07126647663498813</stand>
        <channel-parameters>0.2728557572186817 0.5637826825098141 0.2048254870675775 0.04617377580212682 0.46307821773384783 1.08766584213419 0.9089755418345637</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.343554583202418" sigma-channel="3.974602529354004" sigma-noise="0.15527535281058666" total="6.661467652492299">
        <stand>1.3208284886141264e-07 4.073570343797161e-05 5.16044093187413 9.8034054901833e-05 2.696512917568523e-23 1.2872929932814408 0.000452069044355487 0.5160440931874131</stand>
        <channel-parameters>0.24113105684875308 3.90919056081711 0.40296946304658693 0.059063674787079905 0.0552892131433496 0.0003407848636664818 0.537233952703028</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.79788569780038" sigma-channel="3.8698855167989983" sigma-noise="0.15443319089880647" total="6.972470300283827">
        <stand>8.264000572117835e-08 1.687532113598075e-05 2.1376832311633662 4.0611945274245544e-05 2.6180543787521586e-20 3.108412519041002 4.397483789797096 0.2137683231163366</stand>
        <channel-parameters>0.2709923617062241 1.5973331980575816 0.18759458452065284 0.4682234046403138 0.04722104849170414 3.3474215985091385 0.942983370494992</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558498047236831" sigma-channel="2.40164529837371" sigma-noise="0.15308884479350324" total="7.932353311828952">
        <stand>1.0392173861215653e-07 6.993665918315125e-06 0.886161058827972 1.683087244694758e-05 8.640405329238084e-22 7.505848277237133 0.00036392608386236663 0.08861610588279714</stand>
        <channel-parameters>0.24164899454121005 0.6560251497682547 0.06870771344917063 0.32122415253035097 0.3447041540171771 0.0002817807949648914 2.247756696409987</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.798426545155595" sigma-channel="4.61373936461988" sigma-noise="0.14934059247053816" total="7.4115210272094325">
        <stand>4.6019285671225043e-08 1.6875103776263133e-05 2.1376591593207452 4.0611422178958345e-05 3.031431385923552e-20 3.1100971786200864 4.397017556131454 0.21376591593207445</stand>
        <channel-parameters>0.27285575721868166 1.6917428746921777 0.20482548706757753 0.046173775802126824 0.46307821773384794 3.263749714310117 2.727555237790922</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.343451209693892" sigma-channel="3.9741539053325323" sigma-noise="0.15527535281058666" total="6.661117063138839">
        <stand>1.3208284886141264e-07 4.0735703437971604e-05 5.160371575146431 9.803405490183299e-05 2.696512917568523e-23 1.2871446979907015 0.0004516950302256447 0.5160371575146433</stand>
        <channel-parameters>0.24113105684875308 3.908742934987664 0.40296946304658693 0.059063674787079905 0.0552892131433496 0.00034050291922494357 0.5371720636976467</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.797374125101301" sigma-channel="3.8694505682482414" sigma-noise="0.15443319089880647" total="6.971803501029121">
        <stand>8.264000572117835e-08 1.687532113598075e-05 2.1378507061025727 4.0611945274245544e-05 2.6180543787521586e-20 3.1080542916019036 4.396980278204105 0.2137850706102572</stand>
        <channel-parameters>0.2709923617062241 1.5971463931328338 0.18759458452065284 0.4682234046403138 0.04722104849170414 3.3470383189651893 0.9428753990214611</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.557590836556424" sigma-channel="2.401380848233535" sigma-noise="0.15308884479350324" total="7.931408791977921">
        <stand>1.0392173861215653e-07 6.993665918315124e-06 0.8857566590107473 1.683087244694758e-05 2.2910814248731457e-20 7.504982918875102 0.00036371786020463935 0.08857566590107464</stand>
        <channel-parameters>0.24164899454121005 0.6559449414007738 0.06870771344917063 0.32122415253035097 0.3447041540171771 0.0002816195714901073 2.2474975498069476</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797913983721044" sigma-channel="4.613215118548663" sigma-noise="0.14934059247053816" total="7.410793675794343">
        <stand>4.6019285671225043e-08 1.6875103776263136e-05 2.1378267251015357 4.061142217895833e-05 3.031431385923552e-20 3.109741561540617 4.396510871531759 0.21378267251015348</stand>
        <channel-parameters>0.27285575721868166 1.69154546111081 0.20482548706757753 0.046173775802126824 0.46307821773384794 3.2633736203563437 2.727240931647307</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.687057473791969" sigma-channel="7.90601498485039" sigma-noise="0.15527535281058666" total="13.294449248615082">
        <stand>1.320828488614126e-07 4.0735703437971604e-05 10.320847181581229 9.803405490183299e-05 5.393025835137046e-23 2.5745118389175112 0.0009039510816460528 1.0320847181581227</stand>
        <channel-parameters>0.24113105684875308 7.818157308719496 0.40296946304658693 0.05906367478707989 0.055289213143349614 0.0006814287551121947 1.0744369609033653</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515607619374" sigma-channel="7.675312018247928" sigma-noise="0.15443319089880647" total="13.906482171795165">
        <stand>8.264000572117835e-08 1.687532113598075e-05 4.275450208979848 4.0611945274245544e-05 2.4802620430283605e-20 6.216645924362455 8.794715823797697 0.4275450208979847</stand>
        <channel-parameters>0.27099236170622404 3.194572993652789 0.18759458452065284 0.4682234046403139 0.04722104849170415 6.694651557246302 1.8859127552532187</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116542484217698" sigma-channel="4.713275681670283" sigma-noise="0.15308884479350324" total="15.83503269725021">
        <stand>1.039217386121565e-07 6.993665918315125e-06 1.7721198955720097 1.683087244694758e-05 9.295305792056208e-21 15.01126387529325 0.0007277480558958698 0.1772119895572008</stand>
        <channel-parameters>0.2416489945412101 1.312010195352769 0.06870771344917063 0.32122415253035097 0.34470415401717713 0.0005634809781923909 4.4953838195184534</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.596596807952404" sigma-channel="9.172927270037416" sigma-noise="0.14934059247053816" total="14.786681671022997">
        <stand>4.601928567122504e-08 1.6875103776263136e-05 4.275402110720378 4.061142217895834e-05 2.7558467144759564e-20 6.220016548700438 8.793781769963063 0.4275402110720378</stand>
        <channel-parameters>0.27285575721868166 3.383387042593672 0.20482548706757753 0.046173775802126824 0.46307821773384794 6.527311381643347 5.454953322510038</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.68695410770262" sigma-channel="7.905563922613237" sigma-noise="0.15527535281058666" total="13.294097918619991">
        <stand>1.320828488614126e-07 4.073570343797161e-05 10.320777832459903 9.803405490183299e-05 2.701916456124586e-21 2.574363543626773 0.0009035770675162104 1.03207778324599</stand>
        <channel-parameters>0.24113105684875308 7.8177096828900465 0.40296946304658693 0.05906367478707989 0.055289213143349614 0.0006811468106706564 1.0743750718979839</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.595004028079854" sigma-channel="7.674873429017125" sigma-noise="0.15443319089880647" total="13.905813538699284">
        <stand>8.264000572117835e-08 1.6875321135980747e-05 4.275617665552029 4.0611945274245544e-05 2.4802620430283605e-20 6.216287696923356 8.794212312204706 0.4275617665552029</stand>
        <channel-parameters>0.27099236170622404 3.194386188728042 0.18759458452065284 0.4682234046403139 0.04722104849170415 6.694268277702354 1.8858047837796879</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115635278787954" sigma-channel="4.713006188150936" sigma-noise="0.15308884479350324" total="15.834086440501965">
        <stand>1.039217386121565e-07 6.993665918315124e-06 1.7717155401054294 1.6830872446947575e-05 1.728081065847617e-21 15.01039851693122 0.0007275398322381425 0.1771715540105428</stand>
        <channel-parameters>0.2416489945412101 1.3119299869852883 0.06870771344917063 0.32122415253035097 0.34470415401717713 0.0005633197547176067 4.4951246729154155</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.59608423967441" sigma-channel="9.172399921074193" sigma-noise="0.14934059247053816" total="14.785952543488921">
        <stand>4.601928567122504e-08 1.687510377626314e-05 4.275569658124182 4.0611422178958325e-05 3.3070160573711475e-20 6.219660931620969 8.793275085363366 0.42755696581241814</stand>
        <channel-parameters>0.27285575721868166 3.3831896290123034 0.20482548706757753 0.046173775802126824 0.46307821773384794 6.526935287689574 5.454639016366422</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.811727991398968" sigma-channel="13.16121397152123" sigma-noise="0.15527535281058666" total="22.147219186140312">
        <stand>1.320828488614126e-07 4.07357034379716e-05 17.201388843912646 9.803405490183297e-05 1.1570651075398967e-21 4.290803633098937 0.0015064604647001408 1.7201388843912644</stand>
        <channel-parameters>0.24113105684875305 13.030112972589345 0.40296946304658704 0.05906367478707989 0.055289213143349614 0.001135620610373145 1.7907076385038143</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.325688825830383" sigma-channel="12.769082610289015" sigma-noise="0.15443319089880647" total="23.163669159087508">
        <stand>8.264000572117835e-08 1.6875321135980747e-05 7.1258061889270765 4.061194527424555e-05 2.2965389287299634e-21 10.360957131457726 14.657691869131837 0.7125806188927074</stand>
        <channel-parameters>0.2709923617062241 5.324226054446401 0.18759458452065284 0.4682234046403139 0.04722104849170414 11.157624835562524 3.1431519349308545</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.19393506484826" sigma-channel="7.823039726341256" sigma-noise="0.15308884479350324" total="26.381011178613008">
        <stand>1.0392173861215653e-07 6.993665918315129e-06 2.9533983215635424 1.6830872446947565e-05 3.399463523499966e-21 25.018484672701415 0.0012128440186072072 0.2953398321563542</stand>
        <channel-parameters>0.24164899454121008 2.1866569227987895 0.06870771344917063 0.32122415253035097 0.3447041540171771 0.0009390812224957235 7.492219983663075</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.327490496805513" sigma-channel="15.268663840647697" sigma-noise="0.14934059247053816" total="24.63140854671875">
        <stand>4.6019285671225043e-08 1.6875103776263136e-05 7.1257260554503095 4.061142217895834e-05 2.870673660912454e-21 10.366575708807572 14.656134055071872 0.712572605545031</stand>
        <channel-parameters>0.2728557572186817 5.638912599795663 0.20482548706757753 0.046173775802126824 0.46307821773384783 10.878726938087656 9.09148410213552</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.811624642897158" sigma-channel="13.160762383967004" sigma-noise="0.15527535281058666" total="22.14686771039852">
        <stand>1.320828488614126e-07 4.0735703437971604e-05 17.201319512822575 9.803405490183299e-05 2.7048880519063898e-21 4.290655337808198 0.0015060864505702987 1.7201319512822564</stand>
        <channel-parameters>0.24113105684875305 13.029665346759899 0.40296946304658704 0.05906367478707989 0.055289213143349614 0.001135338665931607 1.7906457494984331</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.325177230075756" sigma-channel="12.768643232479263" sigma-noise="0.15443319089880647" total="23.16300012050745">
        <stand>8.264000572117835e-08 1.6875321135980747e-05 7.125973601959388 4.061194527424555e-05 3.4448083930949455e-21 10.36059890401863 14.657188357538839 0.7125973601959386</stand>
        <channel-parameters>0.2709923617062241 5.324039249521651 0.18759458452065284 0.4682234046403139 0.04722104849170414 11.15724155601857 3.1430439634573237</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.193027871865752" sigma-channel="7.822769119060144" sigma-noise="0.15308884479350324" total="26.38006456089761">
        <stand>1.0392173861215653e-07 6.993665918315128e-06 2.9529940712321885 1.6830872446947565e-05 8.047347699388446e-21 25.017619314339385 0.0012126357949494798 0.29529940712321884</stand>
        <channel-parameters>0.24164899454121008 2.186576714431308 0.06870771344917063 0.32122415253035097 0.3447041540171771 0.0009389199990209394 7.491960837060035</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.326977912305324" sigma-channel="15.268135822574374" sigma-noise="0.14934059247053816" total="24.630679027015805">
        <stand>4.6019285671225043e-08 1.6875103776263136e-05 7.125893559290627 4.061142217895834e-05 5.167212589642418e-21 10.366220091728106 14.655627370472178 0.7125893559290625</stand>
        <channel-parameters>0.2728557572186817 5.638715186214296 0.20482548706757753 0.046173775802126824 0.46307821773384783 10.878350844133882 9.09116979599191</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.9326919481659868" sigma-channel="1.4666827249440866" sigma-noise="0.15527535281058666" total="2.4311657321839455">
        <stand>8.500776712044311e-08 1.6877151350939154e-05 0.7125836905136179 4.061634984759454e-05 1.067890601859433e-20 1.0364099053392464 1.465707815882801 0.07125836905136179</stand>
        <channel-parameters>0.24113105684875305 0.5399313344344587 0.16695370507102697 0.04534383414064887 0.4202868083841406 1.1048998918354158 0.6116484349338929</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.7814262630745081" sigma-channel="1.3953980298438284" sigma-noise="0.15443319089880647" total="2.268141266084375">
        <stand>2.1867220497871853e-07 4.073826175540574e-05 1.7202781609670876 9.804021171785988e-05 6.4287040583825e-22 0.4295683529066643 0.00017049872999752393 0.17202781609670872</stand>
        <channel-parameters>0.27099236170622415 1.285507551262565 0.45286707295924844 0.06164420117854688 0.06159454340078747 0.00012978584085660122 0.09212295753562431</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.9327365941655923" sigma-channel="1.422149764538855" sigma-noise="0.15308884479350324" total="2.4044577121681603">
        <stand>1.8534669464845184e-08 1.6868797032285503e-05 0.7122297430032065 4.059624444460801e-05 1.2286483268705305e-20 1.0364403713422998 1.4659188852932619 0.07122297430032062</stand>
        <channel-parameters>0.24164899454121008 0.5275033621249271 0.16572374006188093 0.4186858485899272 0.04535182133020563 1.1350321045088958 0.43902056371953224</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.5200672782427955" sigma-channel="1.6718324683945542" sigma-noise="0.14934059247053816" total="3.027881355305675">
        <stand>9.67293075812476e-08 6.986177891242378e-06 0.29520565606103305 1.6812851850880675e-05 2.187939367746111e-20 2.502542952659281 0.00011605948428837237 0.029520565606103305</stand>
        <channel-parameters>0.2728557572186817 0.23348258723697998 0.08479635493129596 0.35073978176864334 0.35531857422787716 8.614682653721714e-05 1.5522884096232301</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.93217754115899" sigma-channel="1.4662388599396583" sigma-noise="0.15527535281058666" total="2.43048902078302">
        <stand>8.500776712044311e-08 1.6877151350939154e-05 0.7127511956063625 4.0616349847594523e-05 1.8027830590530213e-20 1.0360514432962695 1.4652006845349557 0.07127511956063624</stand>
        <channel-parameters>0.24113105684875305 0.5397476345007102 0.16695370507102697 0.04534383414064887 0.4202868083841406 1.1045175991538128 0.6114368060538162</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.7813233447327235" sigma-channel="1.3949852501426063" sigma-noise="0.15443319089880647" total="2.2678064990330182">
        <stand>2.1867220497871853e-07 4.073826175540572e-05 1.7202087337054197 9.804021171785988e-05 2.4801015488222206e-21 0.42942234397989193 0.0001712235028782344 0.17202087337054192</stand>
        <channel-parameters>0.27099236170622415 1.285061717900233 0.45286707295924844 0.06164420117854688 0.06159454340078747 0.00013033754735760822 0.09209164525280741</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.9322220201032474" sigma-channel="1.4217231143923097" sigma-noise="0.15308884479350324" total="2.403791742928129">
        <stand>1.8534669464845184e-08 1.68687970322855e-05 0.7123972530604115 4.059624444460801e-05 1.9635407840641187e-20 1.0360824002164195 1.4654112898334535 0.07123972530604114</stand>
        <channel-parameters>0.24164899454121008 0.5273252708528782 0.16572374006188093 0.4186858485899272 0.04535182133020563 1.13463908334738 0.43886854656903185</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.5191616517097657" sigma-channel="1.67132394741763" sigma-noise="0.14934059247053816" total="3.0268468374227617">
        <stand>9.67293075812476e-08 6.986177891242378e-06 0.29480119366238505 1.6812851850880675e-05 7.181544533589347e-21 2.501679154502345 0.0001175559620585916 0.029480119366238497</stand>
        <channel-parameters>0.2728557572186817 0.23340351283612096 0.08479635493129596 0.35073978176864334 0.35531857422787716 8.725760875099606e-05 1.5517526091584495</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.797561411400149" sigma-channel="4.151963354997934" sigma-noise="0.15527535281058666" total="7.132645263532474">
        <stand>8.50077671204431e-08 1.6877151350939158e-05 2.137918579354963 4.0616349847594523e-05 2.1013331197879165e-20 3.1088712539747623 4.396616316300558 0.2137918579354963</stand>
        <channel-parameters>0.24113105684875308 1.6196103033696276 0.16695370507102691 0.045343834140648874 0.4202868083841406 3.314317382824645 1.834733675921602</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175858426926" sigma-channel="3.9027952015813394" sigma-noise="0.15443319089880647" total="6.619356131961076">
        <stand>2.1867220497871853e-07 4.073826175540573e-05 5.160765054511649 9.804021171785987e-05 3.583082211437162e-21 1.2885590497932204 0.0005122209628732822 0.5160765054511647</stand>
        <channel-parameters>0.2709923617062241 3.8560768204253635 0.45286707295924844 0.06164420117854687 0.061594543400787446 0.00038990922907081063 0.27633756032405593</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.7976951823538645" sigma-channel="4.0116384886171454" sigma-noise="0.15308884479350324" total="7.051946467837364">
        <stand>1.853466946484519e-08 1.68687970322855e-05 2.1368567417882693 4.059624444460801e-05 9.300982661356351e-21 3.10896314290102 4.397249060419977 0.21368567417882697</stand>
        <channel-parameters>0.24164899454121005 1.5823319951027326 0.16572374006188098 0.4186858485899272 0.045351821330205655 3.4047032923651717 1.3169096740080966</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.559296195176058" sigma-channel="4.743714839777402" sigma-noise="0.14934059247053816" total="8.925698407412554">
        <stand>9.672930758124761e-08 6.9861778912423764e-06 0.8852124992133689 1.681285185088069e-05 2.2548913830847262e-20 7.506765059820906 0.0003496749306353363 0.08852124992133688</stand>
        <channel-parameters>0.27285575721868166 0.7003686873100807 0.08479635493129596 0.3507397817686433 0.3553185742278772 0.0002595512618254303 4.656329428404908</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.7970470023634375" sigma-channel="4.1514930130603505" sigma-noise="0.15527535281058666" total="7.131953352363592">
        <stand>8.50077671204431e-08 1.687715135093916e-05 2.138086079004978 4.061634984759451e-05 2.1013331197879165e-20 3.1085127919317856 4.396109184952713 0.21380860790049783</stand>
        <channel-parameters>0.24113105684875308 1.619426603435879 0.16695370507102691 0.045343834140648874 0.4202868083841406 3.3139350901430413 1.8345220470415253</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.344072942285186" sigma-channel="3.9023524885325904" sigma-noise="0.15443319089880647" total="6.619012023532842">
        <stand>2.1867220497871853e-07 4.073826175540573e-05 5.160695629505875 9.804021171785987e-05 3.583082211437162e-21 1.2884130408664483 0.0005129457357539927 0.5160695629505874</stand>
        <channel-parameters>0.2709923617062241 3.855630987063031 0.45286707295924844 0.06164420117854687 0.061594543400787446 0.0003904609355718176 0.27630624804123927</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.797180606262798" sigma-channel="4.011184780960957" sigma-noise="0.15308884479350324" total="7.051265313618721">
        <stand>1.853466946484519e-08 1.6868797032285506e-05 2.1370242464025844 4.059624444460801e-05 3.1347756377164e-20 3.108605171775139 4.396741464960169 0.21370242464025832</stand>
        <channel-parameters>0.24164899454121005 1.5821539038306836 0.16572374006188098 0.4186858485899272 0.045351821330205655 3.404310271203656 1.3167576568575958</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.558390570195672" sigma-channel="4.7431772353164945" sigma-noise="0.14934059247053816" total="8.92464570220056">
        <stand>9.672930758124761e-08 6.986177891242378e-06 0.8848080499568852 1.6812851850880688e-05 1.0521246742864213e-20 7.505901261663973 0.00035117140840555547 0.08848080499568853</stand>
        <channel-parameters>0.27285575721868166 0.700289612909222 0.08479635493129596 0.3507397817686433 0.3553185742278772 0.00026066204403920923 4.655793627940129</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865616620925" sigma-channel="8.255734298067322" sigma-noise="0.15527535281058666" total="14.23454136609163">
        <stand>8.50077671204431e-08 1.6877151350939158e-05 4.275920917719801 4.0616349847594523e-05 2.5491582108902595e-20 6.217563276928035 8.792979066927195 0.42759209177198004</stand>
        <channel-parameters>0.24113105684875308 3.239128756772381 0.16695370507102691 0.045343834140648874 0.4202868083841407 6.628443619308488 3.6693615374031654</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.688300252940914" sigma-channel="7.750188896268005" sigma-noise="0.15443319089880647" total="13.203372290263722">
        <stand>2.1867220497871853e-07 4.073826175540572e-05 10.321495392713478 9.804021171785987e-05 4.41031770839837e-21 2.577045095123055 0.0010248043121869198 1.0321495392713476</stand>
        <channel-parameters>0.27099236170622404 7.71193072416956 0.45286707295924844 0.06164420117854687 0.06159454340078743 0.0007800943113921248 0.5526594645067036</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.595133075001517" sigma-channel="7.97368757939742" sigma-noise="0.15308884479350324" total="14.073032396581448">
        <stand>1.8534669464845194e-08 1.6868797032285503e-05 4.273797245068836 4.0596244444608e-05 1.3090271893760793e-20 6.217747300239098 8.79424432311005 0.4273797245068836</stand>
        <channel-parameters>0.2416489945412101 3.164574944569441 0.16572374006188098 0.4186858485899272 0.045351821330205655 6.809210074149584 2.6337433394409424</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139572943804" sigma-channel="9.43469609471896" sigma-noise="0.14934059247053816" total="17.8211654265167">
        <stand>9.672930758124763e-08 6.986177891242375e-06 1.7702227516204627 1.681285185088069e-05 1.0019106627824601e-20 15.013098220563347 0.0007000981001557821 0.1770222751620462</stand>
        <channel-parameters>0.27285575721868166 1.4006978374197316 0.08479635493129596 0.3507397817686433 0.3553185742278771 0.0005196579147577501 9.31239095657743</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.59435120074162" sigma-channel="8.255261223775513" sigma-noise="0.15527535281058666" total="14.233847971441197">
        <stand>8.50077671204431e-08 1.6877151350939158e-05 4.2760883990000815 4.061634984759454e-05 3.1003275537854507e-20 6.21720481488506 8.792471935579346 0.4276088399000081</stand>
        <channel-parameters>0.24113105684875308 3.2389450568386327 0.16695370507102691 0.045343834140648874 0.4202868083841407 6.628061326626885 3.669149908523088</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.688197344225259" sigma-channel="7.749743030989881" sigma-noise="0.15443319089880647" total="13.203027271271209">
        <stand>2.1867220497871853e-07 4.073826175540572e-05 10.321425975321567 9.804021171785987e-05 3.857222435029499e-21 2.5768990861962826 0.00102552908506763 1.0321425975321565</stand>
        <channel-parameters>0.27099236170622404 7.7114848908072275 0.45286707295924844 0.06164420117854687 0.06159454340078743 0.0007806460178931317 0.5526281522238868</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.59461849207121" sigma-channel="7.9732310628222365" sigma-noise="0.15308884479350324" total="14.072349759447896">
        <stand>1.8534669464845194e-08 1.68687970322855e-05 4.273964731312871 4.0596244444608004e-05 1.8601965322712703e-20 6.217389329113217 8.793736727650241 0.42739647313128704</stand>
        <channel-parameters>0.2416489945412101 3.1643968532973914 0.16572374006188098 0.4186858485899272 0.045351821330205655 6.80881705298807 2.6335913222904423</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117233953208542" sigma-channel="9.43415550055784" sigma-noise="0.14934059247053816" total="17.820110970959366">
        <stand>9.672930758124763e-08 6.9861778912423764e-06 1.769818346720046 1.6812851850880688e-05 1.004280230079224e-21 15.012234422406411 0.0007015945779260013 0.17698183467200454</stand>
        <channel-parameters>0.27285575721868166 1.4006187630188736 0.08479635493129596 0.3507397817686433 0.3553185742278771 0.000520768696971529 9.31185515611265</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.324604562044826" sigma-channel="13.74228764644162" sigma-noise="0.15527535281058666" total="23.713180336516146">
        <stand>8.500776712044311e-08 1.6877151350939158e-05 7.12659071173291 4.061634984759454e-05 1.7224041965474727e-21 10.36248597419907 14.65479606776271 0.712659071173291</stand>
        <channel-parameters>0.24113105684875305 5.398486694642718 0.16695370507102694 0.04534383414064888 0.4202868083841407 11.047278601286948 6.115532019378585</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.813799442437368" sigma-channel="12.897128162375164" sigma-noise="0.15443319089880647" total="21.992981039926434">
        <stand>2.1867220497871853e-07 4.073826175540574e-05 17.202469173033993 9.804021171785988e-05 2.032985015110303e-21 4.2950264888961645 0.0017082487779384364 1.720246917303399</stand>
        <channel-parameters>0.2709923617062241 12.85306926249516 0.45286707295924844 0.06164420117854688 0.061594543400787446 0.0013003410878205438 0.921088670083567</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.32505027032555" sigma-channel="13.271709794362057" sigma-noise="0.15308884479350324" total="23.44396052314488">
        <stand>1.853466946484519e-08 1.68687970322855e-05 7.1230512589698645 4.059624444460801e-05 4.0189431252774365e-21 10.36279284335654 14.656904673363483 0.7123051258969865</stand>
        <channel-parameters>0.24164899454121008 5.274232210525051 0.16572374006188098 0.4186858485899272 0.04535182133020565 11.34855244986214 4.389521560018071</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.196597407961324" sigma-channel="15.705595927524518" sigma-noise="0.14934059247053816" total="29.69101828819816">
        <stand>9.672930758124761e-08 6.986177891242378e-06 2.950236398493259 1.681285185088067e-05 8.7392249059443e-22 25.02154243488659 0.00116732899284971 0.295023639849326</stand>
        <channel-parameters>0.2728557572186817 2.3344700375659353 0.08479635493129596 0.35073978176864334 0.35531857422787716 0.0008664667853341764 15.520472994140787</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.32409012994533" sigma-channel="13.74181398305985" sigma-noise="0.15527535281058666" total="23.71248661213033">
        <stand>8.500776712044311e-08 1.6877151350939158e-05 7.126758149466895 4.061634984759454e-05 1.1482694643649817e-21 10.362127512156095 14.654288936414863 0.7126758149466894</stand>
        <channel-parameters>0.24113105684875305 5.398302994708971 0.16695370507102694 0.04534383414064888 0.4202868083841407 11.04689630860534 6.115320390498508</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.813696551325616" sigma-channel="12.896681615863999" sigma-noise="0.15443319089880647" total="21.992635838710324">
        <stand>2.1867220497871853e-07 4.073826175540574e-05 17.202399773691084 9.804021171785988e-05 1.4163088055798178e-21 4.294880479969394 0.0017089735508191465 1.7202399773691084</stand>
        <channel-parameters>0.2709923617062241 12.852623429132825 0.45286707295924844 0.06164420117854688 0.061594543400787446 0.001300892794321551 0.9210573578007498</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.324535671183003" sigma-channel="13.271252671769918" sigma-noise="0.15308884479350324" total="23.443277556245942">
        <stand>1.853466946484519e-08 1.68687970322855e-05 7.123218701666315 4.0596244444608024e-05 8.037886250554873e-21 10.362434872230658 14.656397077903673 0.7123218701666313</stand>
        <channel-parameters>0.24164899454121008 5.274054119253003 0.16572374006188098 0.4186858485899272 0.04535182133020565 11.348159428700622 4.389369542867571</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.195691800660175" sigma-channel="15.705054689080491" sigma-noise="0.14934059247053816" total="29.68996346770105">
        <stand>9.672930758124761e-08 6.986177891242378e-06 2.9498320987409214 1.6812851850880675e-05 2.309259321050657e-21 25.02067863672966 0.0011688254706199294 0.2949832098740923</stand>
        <channel-parameters>0.2728557572186817 2.334390963165076 0.08479635493129596 0.35073978176864334 0.35531857422787716 0.0008675775675479555 15.519937193676013</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.3071716142823715" sigma-channel="1.4995756821450266" sigma-noise="0.15527535281058666" total="2.7560621399782512">
        <stand>4.707508174096953e-08 2.385855208703245e-05 1.0075866072550381 5.7417705054238465e-05 1.125304075077682e-20 1.4659182280117489 1.4658586302356298 0.1007586607255038</stand>
        <channel-parameters>0.24113105684875305 0.7632830851496173 0.2360157579755599 0.10440750892772874 0.3649975952407909 1.1050135807714523 0.43254982103108996</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.3072249234494824" sigma-channel="1.477483779971555" sigma-noise="0.15443319089880647" total="2.7441018162445596">
        <stand>1.3603219925754025e-07 2.386294061942499e-05 1.0075358404384094 5.742826644361434e-05 1.4353368304562271e-22 1.4657297056099605 1.4661662658600265 0.10075358404384097</stand>
        <channel-parameters>0.27099236170622415 0.7530026468781272 0.26527248843859563 0.40657920346176696 0.10881559189249164 1.116064745191886 0.22224082312055007</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.307038191017836" sigma-channel="1.4888325963655877" sigma-noise="0.15308884479350324" total="2.7499970744013083">
        <stand>8.538706914731132e-08 2.386246295060063e-05 1.0075148553315736 5.742711689155556e-05 1.0822439701639952e-20 1.4655763751845476 1.4660402633957685 0.10075148553315734</stand>
        <channel-parameters>0.24164899454121008 0.7462031822099197 0.23443145351105163 0.09746169605957629 0.39005597534738295 1.135126085181709 0.310318050618143</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.307412161211071" sigma-channel="1.6002807123102762" sigma-noise="0.14934059247053816" total="2.812001396240137">
        <stand>1.4274859325247268e-07 2.3861281667505513e-05 1.007702711711442 5.7424274029839027e-05 5.36815974590629e-21 1.4661173767031521 1.4659574730613383 0.1007702711711442</stand>
        <channel-parameters>0.2728557572186817 0.7974615316899455 0.28962184199887336 0.3969135575707702 0.10775964350597085 1.088128082914501 0.6429985616450509</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.3064222362283417" sigma-channel="1.4991145267163386" sigma-noise="0.15527535281058666" total="2.755183901515641">
        <stand>4.707508174096953e-08 2.385855208703245e-05 1.0073496848468808 5.741770505423846e-05 3.904116178840938e-21 1.46541075719312 1.4653511248736546 0.10073496848468806</stand>
        <channel-parameters>0.24113105684875305 0.763015777850138 0.2360157579755599 0.10440750892772874 0.3649975952407909 1.1046310061454074 0.43240008115639444</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.3066887740116275" sigma-channel="1.4770493425983113" sigma-noise="0.15443319089880647" total="2.7434171157650376">
        <stand>1.3603219925754025e-07 2.3862940619424994e-05 1.007772732524621 5.742826644361434e-05 7.492458254981505e-21 1.4652241204908094 1.4656634790399166 0.10077727325246214</stand>
        <channel-parameters>0.27099236170622415 0.7527400918878657 0.26527248843859563 0.40657920346176696 0.10881559189249164 1.1156820173544377 0.22216416392983596</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.306498624672247" sigma-channel="1.4883830149532553" sigma-noise="0.15308884479350324" total="2.749301020117026">
        <stand>8.538706914731132e-08 2.386246295060063e-05 1.0077517226024124 5.742711689155556e-05 1.0822439701639952e-20 1.4650704220361102 1.4655324597123027 0.10077517226024123</stand>
        <channel-parameters>0.24164899454121008 0.7459488144908953 0.23443145351105163 0.09746169605957629 0.39005597534738295 1.1347329027967188 0.3102109211656042</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.306665789359831" sigma-channel="1.5998001184622164" sigma-noise="0.14934059247053816" total="2.811115453942471">
        <stand>1.4274859325247268e-07 2.3861281667505516e-05 1.0074657569143193 5.7424274029839027e-05 1.2717084317842173e-20 1.4656123418671954 1.4654522849394136 0.10074657569143192</stand>
        <channel-parameters>0.2728557572186817 0.7971873469841515 0.28962184199887336 0.3969135575707702 0.10775964350597085 1.0877530997429408 0.6427770673238862</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.920765459384869" sigma-channel="4.2627012087065665" sigma-noise="0.15527535281058666" total="8.129681824875654">
        <stand>4.7075081740969525e-08 2.385855208703245e-05 3.022522895507806 5.7417705054238465e-05 1.1712348536522814e-20 4.397247213216618 4.397068385344915 0.3022522895507806</stand>
        <channel-parameters>0.24113105684875308 2.2895819481493724 0.23601575797555988 0.10440750892772875 0.364997595240791 3.3146581676883122 1.297499723218574</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.921138580259283" sigma-channel="4.132208015054842" sigma-noise="0.15443319089880647" total="8.062329188099936">
        <stand>1.360321992575403e-07 2.3862940619424983e-05 3.0228444172500977 5.742826644361433e-05 3.350076162284834e-20 4.39668353171073 4.39799601075997 0.3022844417250097</stand>
        <channel-parameters>0.2709923617062241 2.25874538564412 0.2652724884385957 0.40657920346176696 0.10881559189249161 3.347811507738208 0.666645810170936</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574965799623" sigma-channel="4.212556020229926" sigma-noise="0.15308884479350324" total="8.103297000309691">
        <stand>8.538706914731132e-08 2.3862462950600628e-05 3.0227814371138146 5.7427116891555576e-05 1.0420545389112209e-20 4.396223172405205 4.397612986503839 0.3022781437113814</stand>
        <channel-parameters>0.24164899454121005 2.238355178910734 0.23443145351105166 0.09746169605957627 0.39005597534738295 3.4049850731601365 0.9308470224018902</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.92149010641687" sigma-channel="4.5192479648778265" sigma-noise="0.14934059247053816" total="8.267583085390703">
        <stand>1.4274859325247266e-07 2.386128166750552e-05 3.0228711764875267 5.742427402983902e-05 5.081092379815044e-21 4.397847095273499 4.3973672310620895 0.30228711764875266</stand>
        <channel-parameters>0.27285575721868166 2.392110410364043 0.2896218419988734 0.3969135575707702 0.10775964350597086 3.264009265571942 1.9287741906139875</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016084726207" sigma-channel="4.262214566150103" sigma-noise="0.15527535281058666" total="8.128788720096123">
        <stand>4.7075081740969525e-08 2.3858552087032443e-05 3.02228598079795 5.7417705054238465e-05 2.273573539442664e-20 4.396739742397989 4.396560879982939 0.302228598079795</stand>
        <channel-parameters>0.24113105684875308 2.2893146408498932 0.23601575797555988 0.10440750892772875 0.364997595240791 3.3142755930622667 1.2973499833438789</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.920602427422421" sigma-channel="4.131742054007813" sigma-noise="0.15443319089880647" total="8.061630106234905">
        <stand>1.360321992575403e-07 2.3862940619424983e-05 3.0230813016389937 5.742826644361432e-05 2.2477374764944516e-20 4.396177946591578 4.39749322393986 0.3023081301638993</stand>
        <channel-parameters>0.2709923617062241 2.258482830653859 0.2652724884385957 0.40657920346176696 0.10881559189249161 3.3474287799007616 0.666569150980222</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.920035396055134" sigma-channel="4.212079382107766" sigma-noise="0.15308884479350324" total="8.102588401136607">
        <stand>8.538706914731132e-08 2.3862462950600628e-05 3.023018296688144 5.742711689155557e-05 3.2467319104919855e-20 4.395717219256767 4.397105182820374 0.3023018296688143</stand>
        <channel-parameters>0.24164899454121005 2.23810081119171 0.23443145351105166 0.09746169605957627 0.39005597534738295 3.404591890775147 0.9307398929493512</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920743737961504" sigma-channel="4.51873747307483" sigma-noise="0.14934059247053816" total="8.266679191166398">
        <stand>1.4274859325247266e-07 2.386128166750552e-05 3.0226342293897583 5.742427402983902e-05 1.6104479237718868e-20 4.397342060437541 4.396862042940165 0.3022634229389756</stand>
        <channel-parameters>0.27285575721868166 2.391836225658249 0.2896218419988734 0.3969135575707702 0.10775964350597086 3.263634282400383 1.9285526962928228</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.841156225014174" sigma-channel="8.479647529274017" sigma-noise="0.15527535281058666" total="16.232872151937933">
        <stand>4.707508174096952e-08 2.3858552087032443e-05 6.044927320669433 5.741770505423846e-05 2.3424697073045627e-20 8.79424069102392 8.793883018008842 0.6044927320669432</stand>
        <channel-parameters>0.24113105684875308 4.579030242649004 0.23601575797555982 0.10440750892772876 0.3649975952407909 6.6291250480636 2.594924576499801</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.842009081889964" sigma-channel="8.205721173003734" sigma-noise="0.15443319089880647" total="16.092200750756785">
        <stand>1.360321992575403e-07 2.386294061942499e-05 6.045807289684233 5.742826644361433e-05 1.1884588956177562e-20 8.793114270861885 8.795740628109883 0.6045807289684232</stand>
        <channel-parameters>0.27099236170622404 4.517359493793109 0.26527248843859574 0.40657920346176696 0.10881559189249163 6.695431651557694 1.3332532907465153</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.840880144468409" sigma-channel="8.375769388637753" sigma-noise="0.15308884479350324" total="16.178594259687127">
        <stand>8.538706914731132e-08 2.3862462950600628e-05 6.045681317003022 5.742711689155557e-05 3.186447763612825e-20 8.792193368236193 8.79497207116595 0.604568131700302</stand>
        <channel-parameters>0.2416489945412101 4.476583173961957 0.23443145351105163 0.09746169605957627 0.39005597534738295 6.80977355512778 1.8616404800775106</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607022187117" sigma-channel="8.983726614852221" sigma-noise="0.14934059247053816" total="16.502951726090327">
        <stand>1.4274859325247266e-07 2.3861281667505513e-05 6.04562386643314 5.7424274029839027e-05 2.1185571617533912e-20 8.79544167312902 8.794481868063215 0.6045623866433139</stand>
        <channel-parameters>0.27285575721868166 4.7840837283751885 0.2896218419988735 0.3969135575707702 0.10775964350597084 6.527831039558104 3.857437634067393</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840406861816525" sigma-channel="8.479158274682124" sigma-noise="0.15527535281058666" total="16.23197762390396">
        <stand>4.707508174096952e-08 2.385855208703245e-05 6.044690431942081 5.741770505423846e-05 1.2401310215141802e-20 8.793733220205292 8.793375512646866 0.604469043194208</stand>
        <channel-parameters>0.24113105684875308 4.578762935349526 0.23601575797555982 0.10440750892772876 0.3649975952407909 6.628742473437557 2.5947748366251058</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.84147291759189" sigma-channel="8.20525189201576" sigma-noise="0.15443319089880647" total="16.091500264124196">
        <stand>1.360321992575403e-07 2.3862940619424994e-05 6.04604414809395 5.742826644361433e-05 3.393136267198521e-20 8.792608685742735 8.795237841289772 0.6046044148093949</stand>
        <channel-parameters>0.27099236170622404 4.51709693880285 0.26527248843859574 0.40657920346176696 0.10881559189249163 6.695048923720245 1.3331766315558007</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840340563263204" sigma-channel="8.37528995598631" sigma-noise="0.15308884479350324" total="16.177884439825693">
        <stand>8.538706914731132e-08 2.3862462950600628e-05 6.045918150600893 5.7427116891555576e-05 2.0841090778224418e-20 8.791687415087752 8.794464267482482 0.6045918150600893</stand>
        <channel-parameters>0.2416489945412101 4.476328806242933 0.23443145351105163 0.09746169605957627 0.39005597534738295 6.8093803727427895 1.861533350624972</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841860665194446" sigma-channel="8.983213025162032" sigma-noise="0.14934059247053816" total="16.502046101700767">
        <stand>1.4274859325247266e-07 2.3861281667505513e-05 6.045386945321427 5.742427402983902e-05 3.2208958475437735e-20 8.794936638293061 8.793976679941293 0.6045386945321426</stand>
        <channel-parameters>0.27285575721868166 4.783809543669395 0.2896218419988735 0.3969135575707702 0.10775964350597084 6.527456056386545 3.8572161397462286</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.068343906792578" sigma-channel="14.11634796939109" sigma-noise="0.15527535281058666" total="27.04521918990816">
        <stand>4.707508174096952e-08 2.3858552087032453e-05 10.074799874076916 5.741770505423846e-05 4.880145223551172e-21 14.65689866143366 14.65630252822741 1.007479987407691</stand>
        <channel-parameters>0.24113105684875305 7.631627968648517 0.23601575797555982 0.10440750892772875 0.3649975952407909 11.048414221897321 4.3248243808747695</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.06983642581153" sigma-channel="13.655168863410806" sigma-noise="0.15443319089880647" total="26.808670966916946">
        <stand>1.3603219925754028e-07 2.3862940619424994e-05 10.076424466402711 5.742826644361434e-05 2.0094715626387183e-21 14.655021923063426 14.659400117909774 1.007642446640271</stand>
        <channel-parameters>0.2709923617062241 7.528844971325097 0.26527248843859574 0.40657920346176696 0.10881559189249164 11.158925176650344 2.222063264847287</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.0679537244555" sigma-channel="13.941934142558658" sigma-noise="0.15308884479350324" total="26.954247399314703">
        <stand>8.538706914731132e-08 2.386246295060063e-05 10.076214503660184 5.7427116891555576e-05 5.167212589642418e-21 14.653486962677507 14.65811751738209 1.0076214503660184</stand>
        <channel-parameters>0.24164899454121008 7.46088716736359 0.2344314535110516 0.09746169605957629 0.390055975347383 11.349491531084634 3.102698423645006</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.07076290415003" sigma-channel="14.953252045435518" sigma-noise="0.14934059247053816" total="27.493311010614672">
        <stand>1.4274859325247266e-07 2.3861281667505516e-05 10.075960772884097 5.742427402983902e-05 3.1577410270036996e-21 14.658901110269714 14.657301384064718 1.0075960772884096</stand>
        <channel-parameters>0.2728557572186817 7.973381485723382 0.2896218419988734 0.3969135575707701 0.10775964350597085 10.879593404872987 6.4289888920052665</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.067594570763855" sigma-channel="14.115858152101282" sigma-noise="0.15527535281058666" total="27.044324378445264">
        <stand>4.707508174096952e-08 2.385855208703245e-05 10.074563046942275 5.741770505423846e-05 1.7224041965474727e-21 14.65639119061503 14.655795022865435 1.007456304694227</stand>
        <channel-parameters>0.24113105684875305 7.631360661349038 0.23601575797555982 0.10440750892772875 0.3649975952407909 11.048031647271275 4.324674641000074</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.069300234344787" sigma-channel="13.654698864939299" sigma-noise="0.15443319089880647" total="26.807970158237758">
        <stand>1.3603219925754028e-07 2.3862940619424994e-05 10.076661263227596 5.742826644361433e-05 2.2965389287299634e-21 14.654516337944273 14.65889733108966 1.0076661263227595</stand>
        <channel-parameters>0.2709923617062241 7.528582416334833 0.26527248843859574 0.40657920346176696 0.10881559189249164 11.158542448812895 2.221986605656573</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067414116082823" sigma-channel="13.941454107353696" sigma-noise="0.15308884479350324" total="26.953537297073023">
        <stand>8.538706914731132e-08 2.386246295060063e-05 10.076451275679677 5.7427116891555576e-05 5.7413473218249085e-22 14.652981009529068 14.657609713698623 1.0076451275679676</stand>
        <channel-parameters>0.24164899454121008 7.460632799644562 0.2344314535110516 0.09746169605957629 0.390055975347383 11.349098348699645 3.102591294192467</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.070016574330282" sigma-channel="14.952737787532957" sigma-noise="0.14934059247053816" total="27.492405036576">
        <stand>1.4274859325247266e-07 2.386128166750552e-05 10.075723913373515 5.7424274029839027e-05 6.0284146879161544e-21 14.658396075433755 14.656796195942798 1.0075723913373518</stand>
        <channel-parameters>0.2728557572186817 7.9731073010175875 0.2896218419988734 0.3969135575707701 0.10775964350597085 10.879218421701431 6.428767397684102</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801712934924217" sigma-channel="1.3588430464834327" sigma-noise="0.15527535281058666" total="2.745137564227377">
        <stand>1.255621286710557e-08 5.7022923409261655e-06 0.24095382695238357 1.3723068297270912e-05 3.904116178840938e-21 2.0430569504372937 1.196868559710792 0.024095382695238348</stand>
        <channel-parameters>0.24113105684875305 0.1824290032240305 0.05640873947976925 0.07938931433633492 0.4522684006863441 0.9022398105785945 0.8526206108283421</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836469774984177" sigma-channel="1.497058910429305" sigma-noise="0.15443319089880647" total="2.411049756348029">
        <stand>1.337178943259998e-07 3.326037992927284e-05 1.404449066890616 8.004403107969303e-05 3.530928602922319e-21 0.3504686798990215 1.197119743146283 0.14044490668906157</stand>
        <channel-parameters>0.27099236170622415 1.049541330303592 0.3697391654685318 0.16011722502982526 0.26039518973379194 0.9112630485431485 0.07523923489748127</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835023756707312" sigma-channel="1.4815042740299567" sigma-noise="0.15308884479350324" total="2.4012230857474544">
        <stand>6.409817884154912e-08 3.325854678560322e-05 1.4043708408720628 8.00396194581428e-05 1.0822439701639952e-20 0.35035951407256855 1.1970168625650286 0.1404370840872063</stand>
        <channel-parameters>0.24164899454121008 1.0400287350625537 0.3267411868068726 0.23324024441755478 0.15360378118149615 0.9268265674727405 0.10506419519491761</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.3804364591299123" sigma-channel="1.6612652910161236" sigma-noise="0.14934059247053816" total="2.906644580207441">
        <stand>1.6687495304965437e-07 5.702637465886276e-06 0.24096924850842708 1.3723898870857016e-05 1.9807648260295934e-21 2.0433167530603655 1.196949264540032 0.024096924850842704</stand>
        <channel-parameters>0.2728557572186817 0.19058596524569088 0.06921708524026789 0.4918121005027417 0.08195729674620783 0.8884528593111314 1.2673963326208284</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.3793223757939495" sigma-channel="1.358441606872988" sigma-noise="0.15527535281058666" total="2.7442027990707762">
        <stand>1.255621286710557e-08 5.702292340926164e-06 0.24062362707922363 1.3723068297270909e-05 3.904116178840938e-21 2.042350025765928 1.1964541833179363 0.024062362707922356</stand>
        <channel-parameters>0.24113105684875305 0.18236271945465946 0.05640873947976925 0.07938931433633492 0.4522684006863441 0.9019274397044792 0.8523255419075626</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.8834061245864469" sigma-channel="1.4966115477683641" sigma-noise="0.15443319089880647" total="2.4105838225406195">
        <stand>1.337178943259998e-07 3.326037992927284e-05 1.404505709777712 8.004403107969303e-05 7.492458254981505e-21 0.3503469923794378 1.1967092194267273 0.1404505709777712</stand>
        <channel-parameters>0.27099236170622415 1.049176357755908 0.3697391654685318 0.16011722502982526 0.26039518973379194 0.9109505525724461 0.07521366122845229</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.8832591978865674" sigma-channel="1.481051158784734" sigma-noise="0.15308884479350324" total="2.4007527852242867">
        <stand>6.409817884154912e-08 3.325854678560322e-05 1.4044274662354157 8.00396194581428e-05 1.4496901987607894e-20 0.35023934521413447 1.1966022425936957 0.14044274662354156</stand>
        <channel-parameters>0.24164899454121008 1.0396730583458325 0.3267411868068726 0.23324024441755478 0.15360378118149615 0.9265055353997148 0.10502755178123183</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.379589491418235" sigma-channel="1.660760377630712" sigma-noise="0.14934059247053816" total="2.905662367195413">
        <stand>1.6687495304965437e-07 5.702637465886273e-06 0.24063900654425358 1.3723898870857018e-05 1.2717084317842173e-20 2.042610995361686 1.1965367801657547 0.024063900654425357</stand>
        <channel-parameters>0.2728557572186817 0.1905211591400173 0.06921708524026789 0.4918121005027417 0.08195729674620783 0.8881466868336468 1.2669588677881622</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.139664953575352" sigma-channel="3.7996595839607474" sigma-noise="0.15527535281058666" total="8.089273084677469">
        <stand>1.2556212867105568e-08 5.7022923409261655e-06 0.7225312756194116 1.3723068297270917e-05 1.1712348536522814e-20 6.128463926640516 3.59019130273952 0.07225312756194117</stand>
        <channel-parameters>0.24113105684875308 0.5472207259027202 0.056408739479769245 0.07938931433633495 0.4522684006863442 2.706407060861668 2.557566763564247</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650700052205245" sigma-channel="4.211644983864648" sigma-noise="0.15443319089880647" total="7.049270470095172">
        <stand>1.3371789432599984e-07 3.326037992927284e-05 4.213403844479191 8.004403107969303e-05 5.942294478088781e-21 1.0512843521774808 3.5909487057192937 0.421340384447919</stand>
        <channel-parameters>0.2709923617062241 3.148259018363092 0.3697391654685318 0.16011722502982528 0.26039518973379205 2.7334766496587433 0.22569213102341465</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.650263921514542" sigma-channel="4.21953471882657" sigma-noise="0.15308884479350324" total="7.0536084255189495">
        <stand>6.409817884154909e-08 3.325854678560321e-05 4.213169148899503 8.003961945814279e-05 2.1443932247016032e-20 1.050958373359272 3.5906359677237534 0.4213169148899502</stand>
        <channel-parameters>0.24164899454121005 3.1197305284709396 0.32674118680687253 0.23324024441755475 0.15360378118149612 2.780158670345195 0.315155942171067</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.14046240045842" sigma-channel="4.71280059426246" sigma-noise="0.14934059247053816" total="8.556809881386899">
        <stand>1.6687495304965437e-07 5.702637465886273e-06 0.7225774981958448 1.3723898870857027e-05 2.7127866095622697e-20 6.129244501482418 3.590435309245817 0.07225774981958447</stand>
        <channel-parameters>0.27285575721868166 0.5716930896313992 0.06921708524026789 0.4918121005027416 0.08195729674620782 2.6650524054559086 3.801751533029819</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.138816036972307" sigma-channel="3.799228931889552" sigma-noise="0.15527535281058666" total="8.08832153922123">
        <stand>1.2556212867105568e-08 5.702292340926162e-06 0.7222010864754101 1.3723068297270929e-05 3.375912225233046e-20 6.127757001969149 3.5897769263466643 0.07222010864754101</stand>
        <channel-parameters>0.24113105684875308 0.5471544421333494 0.056408739479769245 0.07938931433633495 0.4522684006863442 2.7060946899875526 2.5572716946434673</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650459197905965" sigma-channel="4.211167973492126" sigma-noise="0.15443319089880647" total="7.048792411372113">
        <stand>1.3371789432599984e-07 3.326037992927284e-05 4.213460485525794 8.004403107969299e-05 1.6965681335992605e-20 1.0511626646578973 3.5905381819997375 0.4213460485525793</stand>
        <channel-parameters>0.2709923617062241 3.1478940458154088 0.3697391654685318 0.16011722502982528 0.26039518973379205 2.7331641536880404 0.22566655735438576</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.650020742343441" sigma-channel="4.2190574902800915" sigma-noise="0.15308884479350324" total="7.053128149239874">
        <stand>6.409817884154909e-08 3.325854678560321e-05 4.213225772422933 8.00396194581428e-05 2.1443932247016032e-20 1.050838204500838 3.5902213477524194 0.4213225772422932</stand>
        <channel-parameters>0.24164899454121005 3.119374851754219 0.32674118680687253 0.23324024441755475 0.15360378118149612 2.77983763827217 0.31511929875738126</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.139615433842259" sigma-channel="4.712266698267434" sigma-noise="0.14934059247053816" total="8.555809055333008">
        <stand>1.6687495304965437e-07 5.702637465886271e-06 0.7222472669621971 1.3723898870857022e-05 3.8151252953526514e-20 6.1285387437837375 3.5900228248715416 0.0722247266962197</stand>
        <channel-parameters>0.27285575721868166 0.5716282835257255 0.06921708524026789 0.4918121005027416 0.08195729674620782 2.664746232978425 3.8013140681971525</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905445375951" sigma-channel="7.54518738609017" sigma-noise="0.15527535281058666" total="16.15057596014432">
        <stand>1.2556212867105568e-08 5.702292340926163e-06 1.4448974385608535 1.372306829727092e-05 1.2401310215141802e-20 12.256574390945348 7.180175417282611 0.1444897438560853</stand>
        <channel-parameters>0.24113105684875308 1.0944083099207556 0.056408739479769245 0.07938931433633495 0.4522684006863442 5.412657936286278 5.114985992668103</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279674336596" sigma-channel="8.368813217186252" sigma-noise="0.15443319089880647" total="14.06342086948179">
        <stand>1.3371789432599984e-07 3.326037992927283e-05 8.426836012587604 8.004403107969301e-05 2.015212909960543e-20 2.10250786059517 7.18169214957881 0.8426836012587601</stand>
        <channel-parameters>0.27099236170622404 6.296335550452343 0.3697391654685319 0.1601172250298253 0.260395189733792 5.466797051332136 0.4513714752123148</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300406250455744" sigma-channel="8.395499874603685" sigma-noise="0.15308884479350324" total="14.078602052910293">
        <stand>6.409817884154909e-08 3.325854678560321e-05 8.42636661266568 8.003961945814278e-05 1.8085244063748462e-20 2.1018566622893267 7.181064625461839 0.842636661266568</stand>
        <channel-parameters>0.2416489945412101 6.23928321858352 0.32674118680687264 0.23324024441755478 0.1536037811814961 5.560156824653879 0.6302935626352911</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.280501314132355" sigma-channel="9.373015166581787" sigma-noise="0.14934059247053816" total="17.082401286366842">
        <stand>1.6687495304965437e-07 5.70263746588627e-06 1.4449898626665885 1.3723898870857027e-05 3.2208958475437735e-20 12.258136124115495 7.180664376304499 0.1444989862666588</stand>
        <channel-parameters>0.27285575721868166 1.1433537762099615 0.06921708524026789 0.4918121005027416 0.0819572967462078 5.329951724673076 7.603284333643305</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056532473466" sigma-channel="7.544753656485938" sigma-noise="0.15527535281058666" total="16.149622797971368">
        <stand>1.2556212867105568e-08 5.702292340926163e-06 1.4445672856287903 1.3723068297270915e-05 2.3424697073045627e-20 12.255867466273981 7.179761040889755 0.14445672856287903</stand>
        <channel-parameters>0.24113105684875308 1.094342026151384 0.056408739479769245 0.07938931433633495 0.4522684006863442 5.412345565412162 5.1146909237473235</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.30103881535894" sigma-channel="8.3683331151346" sigma-noise="0.15443319089880647" total="14.062941621245498">
        <stand>1.3371789432599984e-07 3.326037992927284e-05 8.426892647422365 8.004403107969301e-05 1.4640435670653516e-20 2.102386173075586 7.1812816258592544 0.8426892647422366</stand>
        <channel-parameters>0.27099236170622404 6.295970577904659 0.3697391654685319 0.1601172250298253 0.260395189733792 5.466484555361434 0.45134590154328613</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.30016306660761" sigma-channel="8.39502018283946" sigma-noise="0.15308884479350324" total="14.07812080487324">
        <stand>6.409817884154909e-08 3.325854678560321e-05 8.426423229979191 8.003961945814279e-05 2.0841090778224418e-20 2.101736493430893 7.180650005490505 0.842642322997919</stand>
        <channel-parameters>0.2416489945412101 6.238927541866796 0.32674118680687264 0.23324024441755478 0.1536037811814961 5.559835792580852 0.6302569192216055</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279654351217046" sigma-channel="9.37247829027155" sigma-noise="0.14934059247053816" total="17.081398663587326">
        <stand>1.6687495304965437e-07 5.702637465886273e-06 1.4446596676494956 1.3723898870857027e-05 1.0162184759630087e-20 12.257430366416813 7.180251891930221 0.1444659667649495</stand>
        <channel-parameters>0.27285575721868166 1.1432889701042876 0.06921708524026789 0.4918121005027416 0.0819572967462078 5.3296455521955926 7.602846868810638</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.797892766362434" sigma-channel="12.55591398382153" sigma-noise="0.15527535281058666" total="26.90752286115541">
        <stand>1.2556212867105568e-08 5.702292340926166e-06 2.408052303703041 1.3723068297270905e-05 2.583606294821209e-21 20.42738834335179 11.966820903340071 0.240805230370304</stand>
        <channel-parameters>0.24113105684875305 1.823991755278135 0.056408739479769245 0.07938931433633493 0.4522684006863442 9.020992436852428 8.524878298139912</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.83538584124203" sigma-channel="13.928501133876182" sigma-noise="0.15443319089880647" total="23.426454132781213">
        <stand>1.337178943259998e-07 3.326037992927283e-05 14.044745573286987 8.004403107969304e-05 2.2965389287299634e-21 3.5041392051520894 11.969350074724833 1.4044745573286983</stand>
        <channel-parameters>0.2709923617062241 10.49377092657134 0.36973916546853186 0.1601172250298253 0.260395189733792 9.111224253563327 0.7522772674641823</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.83392935979317" sigma-channel="13.976884864145955" sigma-noise="0.15308884479350324" total="23.454075164663212">
        <stand>6.40981788415491e-08 3.325854678560322e-05 14.043963234241089 8.003961945814279e-05 5.7413473218249085e-22 3.5030543808627317 11.968302835779287 1.4043963234241086</stand>
        <channel-parameters>0.24164899454121008 10.39868680540029 0.3267411868068726 0.23324024441755478 0.15360378118149612 9.26682103039879 1.05047705658759</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.80055319761741" sigma-channel="15.602847364977242" sigma-noise="0.14934059247053816" total="28.45940057379904">
        <stand>1.6687495304965437e-07 5.702637465886274e-06 2.408206329845452 1.3723898870857011e-05 0.0 20.4299916209596 11.967636465716073 0.2408206329845451</stand>
        <channel-parameters>0.2728557572186817 1.9055680249813771 0.06921708524026789 0.4918121005027417 0.08195729674620782 8.883150816962633 12.671994734461284</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.7970438622325" sigma-channel="12.555479589095668" sigma-noise="0.15527535281058666" total="26.90656936007275">
        <stand>1.2556212867105568e-08 5.702292340926165e-06 2.4077222366130306 1.3723068297270905e-05 6.889616786189891e-21 20.426681418680424 11.966406526947214 0.240772223661303</stand>
        <channel-parameters>0.24113105684875305 1.823925471508764 0.056408739479769245 0.07938931433633493 0.4522684006863442 9.020680065978311 8.524583229219134</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.835144971174312" sigma-channel="13.928020364451244" sigma-noise="0.15443319089880647" total="23.425974621521572">
        <stand>1.337178943259998e-07 3.326037992927283e-05 14.0448021933963 8.004403107969304e-05 2.0094715626387183e-21 3.504017517632505 11.968939551005276 1.4044802193396293</stand>
        <channel-parameters>0.2709923617062241 10.49340595402366 0.36973916546853186 0.1601172250298253 0.260395189733792 9.110911757592623 0.7522516937951536</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.833686164858168" sigma-channel="13.97640464194129" sigma-noise="0.15308884479350324" total="23.45359370045555">
        <stand>6.40981788415491e-08 3.325854678560322e-05 14.044019836833703 8.00396194581428e-05 2.2965389287299634e-21 3.5029342120042997 11.967888215807957 1.4044019836833703</stand>
        <channel-parameters>0.24164899454121008 10.398331128683573 0.3267411868068726 0.23324024441755478 0.15360378118149612 9.266499998325761 1.0504404131739045</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.79970624347535" sigma-channel="15.602309846382026" sigma-noise="0.14934059247053816" total="28.45839757313803">
        <stand>1.6687495304965437e-07 5.702637465886273e-06 2.4078762206813544 1.3723898870857013e-05 2.2965389287299634e-21 20.42928586326092 11.967223981341794 0.24078762206813534</stand>
        <channel-parameters>0.2728557572186817 1.9055032188757042 0.06921708524026789 0.4918121005027417 0.08195729674620782 8.882844644485148 12.671557269628622</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.8834254172798304" sigma-channel="1.4873439573466238" sigma-noise="0.15527535281058666" total="2.4049103486620185">
        <stand>1.2626088954517872e-07 3.326256508860931e-05 1.404541327946001 8.004928985792148e-05 3.3873949198766965e-21 0.35060334633074647 1.1966222809039133 0.14045413279460003</stand>
        <channel-parameters>0.24113105684875305 1.0641325597278353 0.32904299820718824 0.15343548542032245 0.23405708342301015 0.9020541573234693 0.14619710087829424</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772925047989" sigma-channel="1.4970751936030473" sigma-noise="0.15443319089880647" total="2.4110054256663336">
        <stand>2.2337232109210138e-07 3.326492294318221e-05 1.4046400923802143 8.005496424243292e-05 5.253332799469791e-21 0.3502718049237004 1.1968413198860923 0.1404640092380214</stand>
        <channel-parameters>0.27099236170622415 1.0496843575561978 0.369789667903415 0.2607817840224339 0.1598117215526974 0.9110511091525242 0.07519692480809331</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.380187776287338" sigma-channel="1.23926884033152" sigma-noise="0.15308884479350324" total="2.687846220192759">
        <stand>9.436516733489232e-08 5.711916583153451e-06 0.24136105418351697 1.374622988308554e-05 1.9290927001331693e-20 2.04305684014101 1.1968186529536358 0.024136105418351688</stand>
        <channel-parameters>0.24164899454121008 0.1786200733776438 0.05611545252871053 0.4504708832954437 0.07954456707157997 0.9266730976766897 0.6118533832730044</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.3804695357541257" sigma-channel="1.6631425983291264" sigma-noise="0.14934059247053816" total="2.90774502417077">
        <stand>8.916655218464253e-09 5.705743258018284e-06 0.2410995798700662 1.3731373232919956e-05 1.0937266648076451e-20 2.0434507670093573 1.1967597401958203 0.02410995798700661</stand>
        <channel-parameters>0.2728557572186817 0.19068908046551625 0.06925478251280644 0.08094356471612646 0.49827550524814435 0.8883121821324804 1.267480025521381</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.8831826604225443" sigma-channel="1.4868886716392384" sigma-noise="0.15527535281058666" total="2.4044386641284246">
        <stand>1.2626088954517872e-07 3.32625650886093e-05 1.4045979926298202 8.004928985792148e-05 1.441078177778052e-20 0.3504820064997676 1.1962085152735742 0.14045979926298194</stand>
        <channel-parameters>0.24113105684875305 1.06376753622113 0.32904299820718824 0.15343548542032245 0.23405708342301015 0.9017422468626984 0.1461465812850575</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.883335578398463" sigma-channel="1.4966277246760413" sigma-noise="0.15443319089880647" total="2.4105387484090866">
        <stand>2.2337232109210138e-07 3.326492294318221e-05 1.4046967033751325 8.005496424243292e-05 5.253332799469791e-21 0.35014928050848115 1.1964296126173783 0.14046967033751323</stand>
        <channel-parameters>0.27099236170622415 1.0493199930029184 0.369789667903415 0.2607817840224339 0.1598117215526974 0.9107377122488781 0.07517136573340015</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793394097265015" sigma-channel="1.2389149668010488" sigma-noise="0.15308884479350324" total="2.686931803384952">
        <stand>9.436516733489232e-08 5.71191658315345e-06 0.2410308542768579 1.3746229883085554e-05 1.9290927001331693e-20 2.042350550531856 1.1964043730101122 0.02410308542768578</stand>
        <channel-parameters>0.24164899454121008 0.17855377544865217 0.05611545252871053 0.4504708832954437 0.07954456707157997 0.9263523288804957 0.611641783719438</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379622807202789" sigma-channel="1.6626374165887652" sigma-noise="0.14934059247053816" total="2.9067628895663464">
        <stand>8.916655218464253e-09 5.705743258018285e-06 0.24076931610308125 1.3731373232919942e-05 2.5635115791948218e-20 2.042746737294365 1.1963448120835778 0.024076931610308123</stand>
        <channel-parameters>0.2728557572186817 0.19062560393351063 0.06925478251280644 0.08094356471612646 0.49827550524814435 0.8880041957552366 1.2670425318589424</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.650033467305066" sigma-channel="4.236479246054761" sigma-noise="0.15527535281058666" total="7.063621239782784">
        <stand>1.2626088954517874e-07 3.32625650886093e-05 4.213680649442423 8.004928985792151e-05 7.406338045154133e-21 1.051688699161261 3.5894530770814006 0.4213680649442421</stand>
        <channel-parameters>0.24113105684875308 3.1920326556768006 0.32904299820718824 0.15343548542032248 0.23405708342301013 2.7058505615096364 0.438540783041646</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.650490135893032" sigma-channel="4.211562954157681" sigma-noise="0.15443319089880647" total="7.049053191961955">
        <stand>2.2337232109210138e-07 3.326492294318221e-05 4.213976889055289 8.005496424243292e-05 1.851584511288533e-20 1.050692890355882 3.5901122523895617 0.42139768890552887</stand>
        <channel-parameters>0.2709923617062241 3.148688708115314 0.36978966790341505 0.2607817840224339 0.15981172155269743 2.7328399305539257 0.2255652153495866</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.139714953102323" sigma-channel="3.4136634059442654" sigma-noise="0.15308884479350324" total="7.915305657713802">
        <stand>9.436516733489236e-08 5.711916583153449e-06 0.7237529572793121 1.3746229883085548e-05 1.3779233572379782e-20 6.128464230813876 3.590041678917384 0.07237529572793121</stand>
        <channel-parameters>0.24164899454121005 0.5357939222039396 0.05611545252871052 0.45047088329544355 0.07954456707157999 2.779698524233875 1.8353485502654467</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.1405618694903055" sigma-channel="4.7134630728619555" sigma-noise="0.14934059247053816" total="8.557257771261282">
        <stand>8.916655218464255e-09 5.705743258018284e-06 0.7229684704775963 1.3731373232919942e-05 3.2811799944229355e-20 6.12964827131308 3.589864292475218 0.0722968470477596</stand>
        <channel-parameters>0.27285575721868166 0.5720037648645434 0.06925478251280642 0.08094356471612646 0.49827550524814446 2.664628560020197 3.8020025829017037</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.649790709059661" sigma-channel="4.23599976693029" sigma-noise="0.15527535281058666" total="7.063139494360902">
        <stand>1.2626088954517874e-07 3.326256508860931e-05 4.213737312285041 8.004928985792148e-05 1.5673878188582e-20 1.0515673593302814 3.589039311451062 0.42137373122850397</stand>
        <channel-parameters>0.24113105684875308 3.191667632170095 0.32904299820718824 0.15343548542032248 0.23405708342301013 2.7055386510488666 0.4384902634484092</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.650248420399918" sigma-channel="4.211085816002273" sigma-noise="0.15443319089880647" total="7.048574364537731">
        <stand>2.2337232109210138e-07 3.326492294318221e-05 4.21403349821075 8.005496424243292e-05 1.5759998398409374e-20 1.0505703659406627 3.589700545120849 0.42140334982107497</stand>
        <channel-parameters>0.2709923617062241 3.1483243435620345 0.36978966790341505 0.2607817840224339 0.15981172155269743 2.732526533650281 0.22553965627489356</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866587638764" sigma-channel="3.413278037037716" sigma-noise="0.15308884479350324" total="7.914374220911554">
        <stand>9.436516733489236e-08 5.711916583153448e-06 0.7234227681018125 1.3746229883085554e-05 2.4802620430283605e-20 6.127757941204721 3.5896273989738603 0.07234227681018124</stand>
        <channel-parameters>0.24164899454121005 0.5357276242749482 0.05611545252871052 0.45047088329544355 0.07954456707157999 2.7793777554376815 1.8351369507118802</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.139715142035137" sigma-channel="4.712928364533593" sigma-noise="0.14934059247053816" total="8.556256698532986">
        <stand>8.916655218464255e-09 5.705743258018285e-06 0.7226382174418459 1.373137323291995e-05 1.0765026228421704e-20 6.128944241598086 3.589449364362976 0.07226382174418455</stand>
        <channel-parameters>0.27285575721868166 0.5719402883325377 0.06925478251280642 0.08094356471612646 0.49827550524814446 2.6643205736429536 3.8015650892392654</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945552508348" sigma-channel="8.429279157447644" sigma-noise="0.15527535281058666" total="14.098426402936779">
        <stand>1.2626088954517874e-07 3.326256508860931e-05 8.427389633413268 8.004928985792151e-05 1.7568522804784222e-20 2.1033167284070315 7.1786992713476305 0.8427389633413268</stand>
        <channel-parameters>0.24113105684875308 6.383882799600249 0.3290429982071883 0.15343548542032248 0.23405708342301013 5.411545167788888 0.8770563062866736</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859411088707" sigma-channel="8.368622740634624" sigma-noise="0.15443319089880647" total="14.062969800675473">
        <stand>2.233723210921014e-07 3.326492294318221e-05 8.427982085792479 8.005496424243293e-05 1.774076322443897e-20 2.1013245185041542 7.180018651144769 0.8427982085792479</stand>
        <channel-parameters>0.27099236170622404 6.297195233953989 0.369789667903415 0.2607817840224339 0.15981172155269743 5.46552316265603 0.4511176511618268</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.279005719997558" sigma-channel="6.767375915748856" sigma-noise="0.15308884479350324" total="15.802240895872359">
        <stand>9.436516733489234e-08 5.711916583153449e-06 1.447340801863903 1.3746229883085561e-05 1.6535080286855738e-20 12.256575316823177 7.179876217863008 0.1447340801863903</stand>
        <channel-parameters>0.2416489945412101 1.0715546954433834 0.05611545252871052 0.45047088329544366 0.07954456707157997 5.559236664069654 3.67059130075411</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700371775382" sigma-channel="9.373348680293953" sigma-noise="0.14934059247053816" total="17.082750691951027">
        <stand>8.916655218464252e-09 5.705743258018284e-06 1.445771796327845 1.3731373232919954e-05 1.0506665598939583e-20 12.258944527768662 7.179521120894315 0.14457717963278438</stand>
        <channel-parameters>0.27285575721868166 1.143975791463084 0.06925478251280644 0.08094356471612646 0.49827550524814435 5.3291031268517735 7.603786418972191</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299702789581907" sigma-channel="8.428797207226113" sigma-noise="0.15527535281058666" total="14.097943677310472">
        <stand>1.2626088954517874e-07 3.3262565088609316e-05 8.427446290041658 8.004928985792151e-05 1.7568522804784222e-20 2.1031953885760526 7.178285505717293 0.8427446290041656</stand>
        <channel-parameters>0.24113105684875308 6.383517776093543 0.3290429982071883 0.15343548542032248 0.23405708342301013 5.411233257328116 0.8770057866934368</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.30061769091904" sigma-channel="8.368142508398817" sigma-noise="0.15443319089880647" total="14.062489781245525">
        <stand>2.233723210921014e-07 3.326492294318221e-05 8.4280386887396 8.005496424243293e-05 1.774076322443897e-20 2.1012019940889357 7.1796069438760535 0.8428038688739597</stand>
        <channel-parameters>0.27099236170622404 6.29683086940071 0.369789667903415 0.2607817840224339 0.15981172155269743 5.465209765752383 0.45109209208713363</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278157358240788" sigma-channel="6.766987143710245" sigma-noise="0.15308884479350324" total="15.801307817526546">
        <stand>9.436516733489234e-08 5.711916583153447e-06 1.4470106488983456 1.3746229883085553e-05 5.511693428951913e-21 12.255869027214022 7.1794619379194815 0.1447010648898346</stand>
        <channel-parameters>0.2416489945412101 1.0714883975143918 0.05611545252871052 0.45047088329544366 0.07954456707157997 5.55891589527346 3.670379701200544</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.279853648023265" sigma-channel="9.372810930684155" sigma-noise="0.14934059247053816" total="17.081747790079184">
        <stand>8.916655218464252e-09 5.705743258018284e-06 1.44544157951104 1.373137323291995e-05 3.2553439314747235e-20 12.258240498053672 7.179106192782071 0.14454415795110392</stand>
        <channel-parameters>0.27285575721868166 1.1439123149310784 0.06925478251280644 0.08094356471612646 0.49827550524814435 5.3287951404745275 7.603348925309749</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.833161670195206" sigma-channel="14.033144237800748" sigma-noise="0.15527535281058666" total="23.487043792904647">
        <stand>1.2626088954517872e-07 3.326256508860931e-05 14.04566828193047 8.004928985792151e-05 1.7224041965474727e-21 3.5054874340680606 11.964360863702606 1.4045668281930466</stand>
        <channel-parameters>0.24113105684875305 10.63968299149818 0.3290429982071883 0.15343548542032248 0.23405708342301015 9.019137976161224 1.4617436706133768</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.834685115420267" sigma-channel="13.928174183758811" sigma-noise="0.15443319089880647" total="23.42569634185098">
        <stand>2.2337232109210138e-07 3.326492294318221e-05 14.046655684661754 8.005496424243292e-05 5.7413473218249085e-22 3.502166689368517 11.966560516151711 1.404665568466175</stand>
        <channel-parameters>0.2709923617062241 10.49520393507222 0.36978966790341505 0.2607817840224339 0.15981172155269743 9.109100805458834 0.7518542322448137</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798060074439995" sigma-channel="11.25746861984837" sigma-noise="0.15308884479350324" total="26.32682470842099">
        <stand>9.436516733489234e-08 5.711916583153449e-06 2.412124575863622 1.3746229883085548e-05 6.889616786189891e-21 20.42739009816891 11.966322269790503 0.24121245758636228</stand>
        <channel-parameters>0.24164899454121008 1.7859023930959759 0.05611545252871052 0.45047088329544366 0.07954456707157997 9.265287517184026 6.117581634738995</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.800885040074196" sigma-channel="15.603048145705468" sigma-noise="0.14934059247053816" total="28.459788171042135">
        <stand>8.916655218464253e-09 5.705743258018286e-06 2.4095095453448083 1.3731373232919939e-05 1.7224041965474727e-21 20.431339536376107 11.965730225453111 0.2409509545344807</stand>
        <channel-parameters>0.2728557572186817 1.9066051602611367 0.06925478251280644 0.08094356471612646 0.49827550524814435 8.881735882627206 12.672831533732833</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.83291889617239" sigma-channel="14.032661755449544" sigma-noise="0.15527535281058666" total="23.48656084929962">
        <stand>1.2626088954517872e-07 3.32625650886093e-05 14.045724923827738 8.004928985792148e-05 4.880145223551172e-21 3.50536609423708 11.963947098072268 1.4045724923827736</stand>
        <channel-parameters>0.24113105684875305 10.639317967991479 0.3290429982071883 0.15343548542032248 0.23405708342301015 9.018826065700454 1.461693151020141</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.834443384164864" sigma-channel="13.927693283627383" sigma-noise="0.15443319089880647" total="23.42521605886618">
        <stand>2.2337232109210138e-07 3.326492294318221e-05 14.046712272891714 8.005496424243292e-05 3.73187575918619e-21 3.5020441649532996 11.966148808882997 1.404671227289171</stand>
        <channel-parameters>0.2709923617062241 10.494839570518943 0.36978966790341505 0.2607817840224339 0.15981172155269743 9.10878740855519 0.7518286731701208</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.797211721470553" sigma-channel="11.257079110068513" sigma-noise="0.15308884479350324" total="26.32589128597998">
        <stand>9.436516733489234e-08 5.711916583153449e-06 2.411794508740126 1.3746229883085543e-05 6.0284146879161544e-21 20.426683808559755 11.965907989846977 0.2411794508740127</stand>
        <channel-parameters>0.24164899454121008 1.7858360951669843 0.05611545252871052 0.45047088329544366 0.07954456707157997 9.264966748387833 6.11737003518543</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.800038325100527" sigma-channel="15.60250974054633" sigma-noise="0.14934059247053816" total="28.458784884331525">
        <stand>8.916655218464253e-09 5.705743258018286e-06 2.4091794143866663 1.3731373232919939e-05 2.870673660912454e-21 20.430635506661115 11.965315297340869 0.2409179414386666</stand>
        <channel-parameters>0.2728557572186817 1.9065416837291318 0.06925478251280644 0.08094356471612646 0.49827550524814435 8.881427896249962 12.672394040070401</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.3802143352624356" sigma-channel="1.368939900661115" sigma-noise="0.15527535281058666" total="2.7501867515863925">
        <stand>2.4275177234177856e-08 5.706297360565528e-06 0.2411237867799709 1.3732706729458684e-05 2.913733765826141e-20 2.0432310958517004 1.1966222809039129 0.024112378677997086</stand>
        <channel-parameters>0.24113105684875305 0.18255726847126497 0.05644835830250604 0.4827108622183357 0.0744411408277826 0.9020541573234688 0.8526932208728205</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.38037014454946" sigma-channel="1.1797384139234781" sigma-noise="0.15443319089880647" total="2.6611640988109486">
        <stand>1.7807618361982328e-07 5.712181937920249e-06 0.24137144841563737 1.3746868482682004e-05 5.195919326251542e-21 2.04325478146577 1.1968413198860925 0.024137144841563745</stand>
        <channel-parameters>0.27099236170622415 0.18024699074184772 0.06349949661495734 0.08292482492361743 0.5029069835565895 0.9110511091525244 0.4381992894278546</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834535283779452" sigma-channel="1.483202906214474" sigma-noise="0.15308884479350324" total="2.402233179556598">
        <stand>8.312502498955252e-08 3.326177133099998e-05 1.4045078412065595 8.004737961038717e-05 1.5645171451972876e-20 0.35021935871225635 1.1968186529536353 0.14045078412065595</stand>
        <channel-parameters>0.24164899454121008 1.0401296391995254 0.3267728656350741 0.1431446776684568 0.2502066110485625 0.9266730976766894 0.1050222617765724</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.8836339596244103" sigma-channel="1.5490957601197322" sigma-noise="0.14934059247053816" total="2.4433741384468153">
        <stand>1.0955908467199978e-07 3.326577812238911e-05 1.4046761684269145 8.005702230644667e-05 1.4583022197435267e-20 0.3507088836243434 1.1967597401958205 0.14046761684269143</stand>
        <channel-parameters>0.2728557572186817 1.1117682586839226 0.40377109954041135 0.254523510928569 0.15839015078649718 0.8883121821324806 0.21730038547101668</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.379365333696733" sigma-channel="1.368541688608335" sigma-noise="0.15527535281058666" total="2.749253749628646">
        <stand>2.4275177234177856e-08 5.706297360565528e-06 0.24079355879137881 1.3732706729458682e-05 1.4956209773353888e-20 2.042523739306018 1.1962085152735737 0.024079355879137884</stand>
        <channel-parameters>0.24113105684875305 0.18249066660872887 0.05644835830250604 0.4827108622183357 0.0744411408277826 0.9017422468626983 0.8523981268159332</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.379525813341711" sigma-channel="1.1794316323697787" sigma-noise="0.15443319089880647" total="2.6602728586077706">
        <stand>1.7807618361982328e-07 5.71218193792025e-06 0.24104121625367436 1.3746868482682006e-05 5.195919326251542e-21 2.0425516888386794 1.1964296126173788 0.024104121625367438</stand>
        <channel-parameters>0.27099236170622415 0.18018957961663531 0.06349949661495734 0.08292482492361743 0.5029069835565895 0.9107377122488786 0.4380485172302602</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832106446955388" sigma-channel="1.4827503642375093" sigma-noise="0.15308884479350324" total="2.4017633458234937">
        <stand>8.312502498955252e-08 3.326177133099998e-05 1.4045644439334475 8.004737961038715e-05 1.5645171451972876e-20 0.3500994302897922 1.1964043730101122 0.14045644439334473</stand>
        <channel-parameters>0.24164899454121008 1.0397737893821537 0.3267728656350741 0.1431446776684568 0.2502066110485625 0.9263523288804957 0.10498563283933797</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833905924220116" sigma-channel="1.5486319618484854" sigma-noise="0.14934059247053816" total="2.4428924842165847">
        <stand>1.0955908467199978e-07 3.3265778122389114e-05 1.4047328502233003 8.005702230644666e-05 1.4583022197435267e-20 0.3505881949057197 1.1963448120835782 0.14047328502233</stand>
        <channel-parameters>0.2728557572186817 1.111382891378953 0.40377109954041135 0.254523510928569 0.15839015078649718 0.8880041957552369 0.2172246481799749</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.139793995020332" sigma-channel="3.803109580729104" sigma-noise="0.15527535281058666" total="8.091008046563317">
        <stand>2.427517723417786e-08 5.706297360565526e-06 0.7230411269862848 1.373270672945868e-05 3.2295078685265114e-20 6.128985931009419 3.5894530770813993 0.07230411269862846</stand>
        <channel-parameters>0.24113105684875308 0.5476052035512587 0.05644835830250604 0.48271086221833587 0.0744411408277826 2.7058505615096355 2.557784568561574</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.140266093211382" sigma-channel="3.1346108170800138" sigma-noise="0.15443319089880647" total="7.799553478685197">
        <stand>1.7807618361982336e-07 5.71218193792025e-06 0.7237841077198455 1.3746868482682004e-05 1.558775797875463e-20 6.12906125177022 3.590112252389563 0.07237841077198454</stand>
        <channel-parameters>0.2709923617062241 0.5406835611003306 0.06349949661495732 0.08292482492361745 0.5029069835565896 2.7328399305539266 1.3144470960859689</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.650117673771239" sigma-channel="4.220052454454588" sigma-noise="0.15308884479350324" total="7.053801006564512">
        <stand>8.31250249895525e-08 3.326177133099997e-05 4.213580127266161 8.004737961038715e-05 1.9377047211159067e-20 1.0505381477143048 3.5900416789173826 0.42135801272661594</stand>
        <channel-parameters>0.24164899454121005 3.120033067781204 0.326772865635074 0.14314467766845684 0.2502066110485625 2.7796985242338743 0.31503015639248266</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.6506584839055725" sigma-channel="4.355933909654508" sigma-noise="0.14934059247053816" total="7.136273827395603">
        <stand>1.0955908467199976e-07 3.32657781223891e-05 4.214085187998008 8.005702230644666e-05 1.6190599447546244e-20 1.0520059621544067 3.5898642924752187 0.4214085187998007</stand>
        <channel-parameters>0.27285575721868166 3.3349194087467975 0.4037710995404113 0.25452351092856906 0.15839015078649715 2.6646285600201978 0.6518254191220082</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.138944994550908" sigma-channel="3.802679606349209" sigma-noise="0.15527535281058666" total="8.090056752517754">
        <stand>2.427517723417786e-08 5.706297360565526e-06 0.7227109097277645 1.373270672945868e-05 3.2295078685265114e-20 6.128278574463735 3.5890393114510615 0.07227109097277644</stand>
        <channel-parameters>0.24113105684875308 0.547538601688723 0.05644835830250604 0.48271086221833587 0.0744411408277826 2.7055386510488657 2.557489474504687</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.139421763100979" sigma-channel="3.1342644631553207" sigma-noise="0.15443319089880647" total="7.798641320569205">
        <stand>1.7807618361982336e-07 5.712181937920249e-06 0.7234538862880898 1.3746868482682016e-05 1.558775797875463e-20 6.1283581591431275 3.589700545120849 0.07234538862880897</stand>
        <channel-parameters>0.2709923617062241 0.5406261499751183 0.06349949661495732 0.08292482492361745 0.5029069835565896 2.732526533650282 1.3142963238883751</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874788702281" sigma-channel="4.219575341581" sigma-noise="0.15308884479350324" total="7.053321018193647">
        <stand>8.31250249895525e-08 3.326177133099998e-05 4.21363672815386 8.004737961038715e-05 1.662120049668311e-20 1.0504182192918403 3.589627398973859 0.42136367281538595</stand>
        <channel-parameters>0.24164899454121005 3.119677217963833 0.326772865635074 0.14314467766845684 0.2502066110485625 2.7793777554376806 0.31499352745524806</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415115314649" sigma-channel="4.355439135493835" sigma-noise="0.14934059247053816" total="7.135779120105036">
        <stand>1.0955908467199976e-07 3.32657781223891e-05 4.214141867952637 8.005702230644666e-05 1.8946446162022197e-20 1.051885273435783 3.5894493643629772 0.4214141867952636</stand>
        <channel-parameters>0.27285575721868166 3.3345340414418287 0.4037710995404113 0.25452351092856906 0.15839015078649715 2.6643205736429545 0.6517496818309665</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.279163486331779" sigma-channel="7.546631957700817" sigma-noise="0.15527535281058666" total="16.151479009972196">
        <stand>2.4275177234177856e-08 5.706297360565527e-06 1.445917127235798 1.373270672945868e-05 3.151999679681875e-20 12.257618183745995 7.178699271347628 0.14459171272357985</stand>
        <channel-parameters>0.24113105684875308 1.09517710617125 0.05644835830250604 0.4827108622183357 0.0744411408277826 5.411545167788885 5.115421590094705</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280110017886441" sigma-channel="6.187825590210407" sigma-noise="0.15443319089880647" total="15.563886958862643">
        <stand>1.7807618361982336e-07 5.712181937920249e-06 1.4474030866160734 1.374686848268202e-05 4.2198902815413077e-20 12.25777095722689 7.1800186511447714 0.14474030866160725</stand>
        <channel-parameters>0.27099236170622404 1.0813384166380553 0.06349949661495731 0.08292482492361745 0.5029069835565895 5.465523162656032 2.6288188060731414</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113902025842" sigma-channel="8.39562615755784" sigma-noise="0.15308884479350324" total="14.078442704028998">
        <stand>8.312502498955249e-08 3.326177133099997e-05 8.427188558079887 8.004737961038715e-05 1.5329397349272507e-20 2.101016331217377 7.1798762178630025 0.8427188558079888</stand>
        <channel-parameters>0.2416489945412101 6.239888210653725 0.326772865635074 0.14314467766845684 0.25020661104856257 5.559236664069651 0.630041998316348</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195280520716" sigma-channel="8.655072355812024" sigma-noise="0.14934059247053816" total="14.235504728156451">
        <stand>1.0955908467199976e-07 3.32657781223891e-05 8.428198719081385 8.005702230644666e-05 1.5846118608236747e-20 2.103951579949501 7.179521120894318 0.842819871908138</stand>
        <channel-parameters>0.27285575721868166 6.669646133841113 0.4037710995404112 0.2545235109285691 0.15839015078649718 5.329103126851775 1.303612969598496</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314489565775" sigma-channel="7.5461986003558525" sigma-noise="0.15527535281058666" total="16.15052594853019">
        <stand>2.4275177234177856e-08 5.706297360565528e-06 1.4455869461923005 1.3732706729458689e-05 1.5501637768927253e-21 12.256910827200313 7.17828550571729 0.14455869461923002</stand>
        <channel-parameters>0.24113105684875308 1.0951105043087137 0.05644835830250604 0.4827108622183357 0.0744411408277826 5.411233257328116 5.115126496037818</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.279265691483067" sigma-channel="6.187474689705754" sigma-noise="0.15443319089880647" total="15.562972766607473">
        <stand>1.7807618361982336e-07 5.712181937920248e-06 1.4470729013997972 1.374686848268202e-05 2.015212909960543e-20 12.257067864599803 7.179606943876057 0.1447072901399797</stand>
        <channel-parameters>0.27099236170622404 1.0812810055128423 0.06349949661495731 0.08292482492361745 0.5029069835565895 5.465209765752386 2.628668033875547</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.299871012281148" sigma-channel="8.395146530426363" sigma-noise="0.15308884479350324" total="14.077961725900586">
        <stand>8.312502498955249e-08 3.326177133099997e-05 8.427245152760154 8.004737961038715e-05 1.6707320706510482e-20 2.100896402794913 7.17946193791948 0.8427245152760151</stand>
        <channel-parameters>0.2416489945412101 6.239532360836351 0.326772865635074 0.14314467766845684 0.25020661104856257 5.558915895273457 0.6300053693791137</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300951907247406" sigma-channel="8.654574348849744" sigma-noise="0.14934059247053816" total="14.235008738397253">
        <stand>1.0955908467199976e-07 3.326577812238911e-05 8.428255392819906 8.005702230644666e-05 1.7224041965474725e-20 2.103830891230878 7.179106192782074 0.8428255392819903</stand>
        <channel-parameters>0.27285575721868166 6.669260766536139 0.4037710995404112 0.2545235109285691 0.15839015078649718 5.32879514047453 1.3035372323074534</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.79832280666443" sigma-channel="12.556364185834374" sigma-noise="0.15527535281058666" total="26.90811328229274">
        <stand>2.4275177234177856e-08 5.706297360565526e-06 2.409751775453817 1.3732706729458672e-05 8.612020982737364e-22 20.429127854061434 11.964360863702606 0.24097517754538178</stand>
        <channel-parameters>0.24113105684875305 1.8252729763312372 0.05644835830250604 0.48271086221833576 0.07444114082778261 9.01913797616122 8.525604285472212</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.799901916036966" sigma-channel="10.283815489880016" sigma-noise="0.15443319089880647" total="25.92712945648491">
        <stand>1.7807618361982336e-07 5.712181937920251e-06 2.4122283730294733 1.3746868482681996e-05 2.870673660912454e-21 20.42938389783579 11.966560516151713 0.24122283730294733</stand>
        <channel-parameters>0.2709923617062241 1.8022115573550208 0.06349949661495731 0.08292482492361745 0.5029069835565895 9.109100805458837 4.381314419389372</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.833442210445185" sigma-channel="13.976770017643236" sigma-noise="0.15308884479350324" total="23.453615538220745">
        <stand>8.31250249895525e-08 3.326177133099998e-05 14.04533313571741 8.004737961038717e-05 1.435336830456227e-21 3.5016539092214733 11.966322269790503 1.4045333135717404</stand>
        <channel-parameters>0.24164899454121008 10.399695067817081 0.3267728656350741 0.1431446776684568 0.2502066110485625 9.265287517184024 1.0500577875481691</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.835244346762565" sigma-channel="14.404768570505556" sigma-noise="0.14934059247053816" total="23.712572399143777">
        <stand>1.0955908467199976e-07 3.326577812238911e-05 14.047016763749598 8.005702230644666e-05 8.612020982737364e-22 3.506545737009628 11.965730225453111 1.4047016763749591</stand>
        <channel-parameters>0.2728557572186817 11.115948433966864 0.4037710995404113 0.2545235109285691 0.15839015078649715 8.881735882627208 2.172663036900479</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.79747381867775" sigma-channel="12.555930096399594" sigma-noise="0.15527535281058666" total="26.907159849592386">
        <stand>2.4275177234177856e-08 5.706297360565529e-06 2.40942168025968 1.3732706729458672e-05 5.7413473218249085e-22 20.428420497515752 11.963947098072266 0.24094216802596813</stand>
        <channel-parameters>0.24113105684875305 1.8252063744687015 0.05644835830250604 0.48271086221833576 0.07444114082778261 9.018826065700454 8.525309191415328</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.799057598421474" sigma-channel="10.283463596054286" sigma-noise="0.15443319089880647" total="25.92621483585307">
        <stand>1.7807618361982336e-07 5.712181937920251e-06 2.411898273663645 1.3746868482682002e-05 2.583606294821209e-21 20.428680805208703 11.966148808883 0.2411898273663644</stand>
        <channel-parameters>0.2709923617062241 1.8021541462298094 0.06349949661495731 0.08292482492361745 0.5029069835565895 9.108787408555193 4.381163647191777</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.83319930961668" sigma-channel="13.97628984897369" sigma-noise="0.15308884479350324" total="23.453134340055094">
        <stand>8.31250249895525e-08 3.326177133099998e-05 14.045389715682663 8.004737961038715e-05 3.4448083930949455e-21 3.5015339807990102 11.965907989846976 1.4045389715682661</stand>
        <channel-parameters>0.24164899454121008 10.399339217999712 0.3267728656350741 0.1431446776684568 0.2502066110485625 9.264966748387831 1.050021158610935</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.835000962389703" sigma-channel="14.404269865640618" sigma-noise="0.14934059247053816" total="23.712076126480003">
        <stand>1.0955908467199976e-07 3.326577812238911e-05 14.047073422752556 8.005702230644667e-05 8.612020982737364e-22 3.5064250482910024 11.965315297340874 1.404707342275255</stand>
        <channel-parameters>0.2728557572186817 11.115563066661895 0.4037710995404113 0.2545235109285691 0.15839015078649715 8.881427896249967 2.172587299609437</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="3.742315746007011e-08" sigma-stand="4.794384647190975e-07" bound="8.177254365608303e-12" sigma-canonical="9.31034497480541e-08" sigma-bias-instability="3.6554726346503044e-08" sigma-total="4.822841301398525e-07"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="9.8511670579537e-08" sigma-stand="7.574024162936646e-06" bound="9.158803358359773e-06" sigma-canonical="7.6143555977826755e-06" sigma-bias-instability="6.225003681573171e-08" sigma-total="7.57492056968732e-06"/>
      <parameter-errors channel="G1" parameter="delta_1" unit="rad" sigma-noise="9.299718432090591e-08" sigma-stand="6.068956178228697e-06" bound="8.635415459782006e-06" sigma-bias-instability="5.876540428436826e-08" sigma-total="6.069953125213784e-06"/>
      <parameter-errors channel="G1" parameter="delta_2" unit="rad" sigma-noise="1.0235897892037026e-07" sigma-stand="8.950845407969317e-06" bound="1.5372124318100304e-09" sigma-bias-instability="6.468117094760149e-08" sigma-total="8.951664344232652e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.93693816538252e-09" sigma-stand="8.291120909205584e-08" bound="2.407005160955359e-13" sigma-canonical="1.6429099305343188e-08" sigma-bias-instability="5.5897507133909365e-09" sigma-total="8.33112305810209e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.2210777390825236e-09" sigma-stand="1.002850656715076e-07" bound="1.1495157318868722e-13" sigma-canonical="1.6429046849993806e-08" sigma-bias-instability="5.860631649245608e-09" sigma-total="1.0064861255031009e-07"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.840137371476361e-09" sigma-stand="9.395541634981652e-08" bound="1.3470720938206715e-13" sigma-canonical="1.642906207509995e-08" sigma-bias-instability="5.507547690925137e-09" sigma-total="9.429772291817494e-08"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.253684142810391e-07" sigma-stand="1.0963063180969621e-05" bound="1.8827830694370612e-09" sigma-canonical="1.0924411971589517e-05" sigma-bias-instability="7.922095277884935e-08" sigma-total="1.0964066194099263e-05"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="9.29982760331697e-08" sigma-stand="6.068911665335778e-06" bound="8.635415444582525e-06" sigma-canonical="6.926757415826614e-06" sigma-bias-instability="5.8766094143020986e-08" sigma-total="6.0699086430369495e-06"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="3.7722502570174484e-08" sigma-stand="5.396155691931007e-07" bound="9.09587125590063e-12" sigma-canonical="8.27928087652201e-08" sigma-bias-instability="3.3375726123137136e-08" sigma-total="5.419611506464255e-07"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="9.177595388144722e-08" sigma-stand="7.470742393609541e-06" bound="9.635898715499943e-06" sigma-canonical="7.417354972640182e-06" sigma-bias-instability="5.752836750896795e-08" sigma-total="7.471527571417636e-06"/>
      <parameter-errors channel="G2" parameter="delta_1" unit="rad" sigma-noise="1.0827260447370467e-07" sigma-stand="3.116560782483026e-06" bound="9.084260432116564e-06" sigma-bias-instability="6.786904316011875e-08" sigma-total="3.119179423311554e-06"/>
      <parameter-errors channel="G2" parameter="delta_2" unit="rad" sigma-noise="9.564346579903062e-08" sigma-stand="9.039577904273012e-06" bound="1.8343748222656116e-09" sigma-bias-instability="5.995265880619669e-08" sigma-total="9.040282666004911e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.9473148549715165e-09" sigma-stand="9.328996295089056e-08" bound="4.685498732756521e-13" sigma-canonical="1.4609707363211052e-08" sigma-bias-instability="5.154494555983232e-09" sigma-total="9.362134668701555e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.114420185717806e-09" sigma-stand="1.0472695195717245e-07" bound="2.1243957928307604e-13" sigma-canonical="1.4609614184610633e-08" sigma-bias-instability="5.298091022370524e-09" sigma-total="1.0503899451598317e-07"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.0856504324013595e-09" sigma-stand="1.0454252907297527e-07" bound="3.1819791407775776e-13" sigma-canonical="1.4609653838624732e-08" sigma-bias-instability="5.272621209593768e-09" sigma-total="1.0485216287983343e-07"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.171320489425337e-07" sigma-stand="1.1070530436295579e-05" bound="2.2465046792696456e-09" sigma-canonical="1.1114071952317946e-05" sigma-bias-instability="7.342245188268258e-08" sigma-total="1.1071393539852005e-05"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.0827237299144365e-07" sigma-stand="3.1164985500341174e-06" bound="9.084260411533047e-06" sigma-canonical="2.7790008750177105e-06" sigma-bias-instability="6.78688980589682e-08" sigma-total="3.119117231917019e-06"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="3.7242978077549014e-08" sigma-stand="4.807731281270497e-07" bound="9.67293454704072e-12" sigma-canonical="7.971717386453878e-08" sigma-bias-instability="3.2555637847912674e-08" sigma-total="4.833111934363178e-07"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="9.193004107615355e-08" sigma-stand="7.403437409621591e-06" bound="9.107350334029627e-06" sigma-canonical="7.410784014973052e-06" sigma-bias-instability="5.837104215390828e-08" sigma-total="7.404238231526509e-06"/>
      <parameter-errors channel="G3" parameter="delta_1" unit="rad" sigma-noise="9.862007001454401e-08" sigma-stand="4.353921307722211e-06" bound="8.585824727202889e-06" sigma-bias-instability="6.261888055404184e-08" sigma-total="4.355488238561667e-06"/>
      <parameter-errors channel="G3" parameter="delta_2" unit="rad" sigma-noise="1.0186455422407424e-07" sigma-stand="9.194900422785034e-06" bound="1.2306741633497307e-09" sigma-bias-instability="6.46789680010326e-08" sigma-total="9.19569211866303e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="5.834701457893691e-09" sigma-stand="8.237944997468452e-08" bound="2.0410581366903858e-13" sigma-canonical="1.4066951442744057e-08" sigma-bias-instability="5.022882628298399e-09" sigma-total="8.273842438149252e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.883784663113607e-09" sigma-stand="9.36037719456574e-08" bound="1.3348296931874766e-13" sigma-canonical="1.4066906261448504e-08" sigma-bias-instability="5.0795048312246e-09" sigma-total="9.392596240522088e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.1931884687835075e-09" sigma-stand="1.0044914686655581e-07" bound="1.1227412722823584e-13" sigma-canonical="1.4066876263023966e-08" sigma-bias-instability="5.30387059273973e-09" sigma-total="1.0077955017211229e-07"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.2474920735578723e-07" sigma-stand="1.1260480809511194e-05" bound="1.5071447376594205e-09" sigma-canonical="1.1318926963884309e-05" sigma-bias-instability="7.920959407499066e-08" sigma-total="1.1261450376656609e-05"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="9.86193849930743e-08" sigma-stand="4.354009563868455e-06" bound="8.585824717399717e-06" sigma-canonical="4.904083371770344e-06" sigma-bias-instability="6.261844559919657e-08" sigma-total="4.355576441193938e-06"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="3.72025179701511e-08" sigma-stand="5.434345787226981e-07" bound="5.409065315361144e-12" sigma-canonical="7.8516232098435e-08" sigma-bias-instability="3.2552769408167386e-08" sigma-total="5.456783406833893e-07"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.085058045312497e-07" sigma-stand="7.91218736186053e-06" bound="9.292369240084646e-06" sigma-canonical="7.767855015602048e-06" sigma-bias-instability="6.896468604613559e-08" sigma-total="7.913231861049181e-06"/>
      <parameter-errors channel="G4" parameter="delta_1" unit="rad" sigma-noise="8.84340289624134e-08" sigma-stand="9.02107668961888e-06" bound="8.761481087528314e-06" sigma-bias-instability="5.62073621479737e-08" sigma-total="9.021685235310712e-06"/>
      <parameter-errors channel="G4" parameter="delta_2" unit="rad" sigma-noise="9.432573735719594e-08" sigma-stand="8.813454707602343e-06" bound="1.2093252502233176e-09" sigma-bias-instability="5.995204493756553e-08" sigma-total="8.81416334517225e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.2591000551729944e-09" sigma-stand="1.0188933221213615e-07" bound="9.351973015113507e-14" sigma-canonical="1.3855049899220084e-08" sigma-bias-instability="5.358681249909978e-09" sigma-total="1.0222195369329353e-07"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="5.764377326305482e-09" sigma-stand="1.0224947934172039e-07" bound="3.312204820326418e-13" sigma-canonical="1.3854957596900416e-08" sigma-bias-instability="4.959409159334821e-09" sigma-total="1.0253184778800498e-07"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="5.863571257144504e-09" sigma-stand="1.0359200283229817e-07" bound="2.0005762553349752e-13" sigma-canonical="1.3854956313245423e-08" sigma-bias-instability="5.082972501871988e-09" sigma-total="1.0388224645313206e-07"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.1553185219123734e-07" sigma-stand="1.0794930520349986e-05" bound="1.4812081350664035e-09" sigma-canonical="1.0748405546372672e-05" sigma-bias-instability="7.343033819137095e-08" sigma-total="1.0795798468044002e-05"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="8.843436266126164e-08" sigma-stand="9.021062667103261e-06" bound="8.761481078257308e-06" sigma-canonical="9.288256973913214e-06" sigma-bias-instability="5.620757424203014e-08" sigma-total="9.021671218333421e-06"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.9566348202774535e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.003333331879544615" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.3941693411636757" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.003445891517611032" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088790609633594" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.00333331702950506" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
