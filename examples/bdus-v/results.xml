<?xml version='1.0' encoding='UTF-8'?>
<results xmlns="urn:strapcal:results:1">
  <header format-version="1" tool-version="0.1.0" created-from="undated (SOURCE_DATE_EPOCH not set)" model-hash="aefbb554f04c50465328fba883b5fd9b087b1c789999591399341c2c7a4a545a">
    <service-file path="service.xml" sha256="d769405f524c17963ab779194f0938cb13c8e20d7955f3f8be919c6553c9ffaf"/>
    <raw-files>
      <file-hash path="pos001.bin" sha256="d2fd2ba4dd1e02654882b2c8f850df16220e25c61609ac4de8c3733ab644d97f"/>
      <file-hash path="pos002.bin" sha256="06bda50839b6fc33769f1a39f4b0908fbb59731feae84e68dda45715272cb405"/>
      <file-hash path="pos003.bin" sha256="c8e7194013c26f1f4669f48ca754aae4985fca45584a35be0f02093c0b532fdd"/>
      <file-hash path="pos004.bin" sha256="fbdd0a85ee32e505f5bf9796159dc15953514516f697f8723ef4b89f8ba2341c"/>
      <file-hash path="pos005.bin" sha256="5e6908257fed51c25d32ff95745fd30f0418480898f78222422608498b90f694"/>
      <file-hash path="pos006.bin" sha256="968714963e7ef0e810bb06d0bea488311902ec91eb8c194b261ae87763b827f3"/>
      <file-hash path="pos007.bin" sha256="db54a0c75fcd1e526b39611c03d460be24fac85e41aa41556fe1a99719aefdb0"/>
      <file-hash path="pos008.bin" sha256="9a1f85bd701aa9c912f3bbdc5e321c4eb65bfeaeb83df071b42d1ca3efadb2a3"/>
      <file-hash path="pos009.bin" sha256="7a20df9209b57cb1902cefc18e649ee7a884edd244324a143ff596456f218dac"/>
      <file-hash path="pos010.bin" sha256="1368c2914d0c7f1a19b652608f32dcecb40c379efaaeb502afe6f676b8645882"/>
      <file-hash path="pos011.bin" sha256="4c76912e088a38cd3f5d6f228d6e3dece6ac59c78a4710207a03bb887c86c553"/>
      <file-hash path="pos012.bin" sha256="de8f84a6838a66b2556e312985651a3dc096a003e8a6894317198f94d85768d4"/>
      <file-hash path="pos013.bin" sha256="7fae12801560b0e21a9a0ded1eec603e7436561dd536202e619138363bef6ff2"/>
      <file-hash path="pos014.bin" sha256="ee0feb0cfc26ab014ac7650f862cc71c25d072eaef8ab57642ff5f6647bb4dfe"/>
      <file-hash path="pos015.bin" sha256="cfa77bdccabaedd291b792b03af391856fe23520e14cc535c07895c3b93b246b"/>
      <file-hash path="pos016.bin" sha256="47e4c9bb66abd46282258c2348268e782d15a9e6775950211ab4d617f870a925"/>
      <file-hash path="pos017.bin" sha256="c44a8b0cabc00fc4146e4609c0da06d419a5cc5580cd948b8fa2d80f3c929e38"/>
      <file-hash path="pos018.bin" sha256="3f27cf0be6bfefad0db14ef3733cf0d2dcd0c17e5ad4cb4e8c039bd65766c6da"/>
      <file-hash path="pos019.bin" sha256="27a32b1c73fe97bf2869cb55da1afc0aac72b8e5f9e83d5bf9d199b4d0842a95"/>
      <file-hash path="pos020.bin" sha256="3230243157a8bc146ae1b9a4b8376b7661334547b0d465e7058e0b43dac087f7"/>
      <file-hash path="pos021.bin" sha256="38a0a58a55885197de8eefa54a2e46dd4c43e9fbe2a91211a95eda84509f2edf"/>
      <file-hash path="pos022.bin" sha256="60a5f4cd4325edb1716bde53ff5331651be594250978150b8c56f443498147ce"/>
      <file-hash path="pos023.bin" sha256="d9bb118e4e2e3911f6456ddddce305d0ac017220ff9eabcfa23703feb2e5ecfa"/>
      <file-hash path="pos024.bin" sha256="df152b14a7ab975496fa7f27a547cc34a4261f928e8a50af5d53f7360a91da96"/>
      <file-hash path="pos025.bin" sha256="62ce99fac926a941234e2c1bf73bdca87b8dc646c2e720be68a211f1972fe372"/>
      <file-hash path="pos026.bin" sha256="32c7bbcabdf409b3b64759aa528aa54260993bc9766cd2a357837534870cbeda"/>
      <file-hash path="pos027.bin" sha256="31bf94278b57496ccafb5a51daebdb7640ef8d9529ee5f422cb15bdada0b25e4"/>
      <file-hash path="pos028.bin" sha256="436630bc493c215a41850e986b5930d0a061bc8394c07c7f5c22607fa30cd251"/>
      <file-hash path="pos029.bin" sha256="55950c858fefcacc8687be8e6827633871b706b6758d4387fdead6eafe07fd96"/>
      <file-hash path="pos030.bin" sha256="ac9551d21d80976f9838e14b92d2b0e14b5fddc028bb38df18f59b3641d3c0ca"/>
      <file-hash path="pos031.bin" sha256="1c9f8c7ed9d9b6965ebd8cca0a096858247c47f7a34030595124ecbc4a9b8fdd"/>
      <file-hash path="pos032.bin" sha256="37227a936f00180f970bb6f0459856439f560aec2f1224a17e1c11f50e418eea"/>
      <file-hash path="pos033.bin" sha256="9cd6880aa8c84fa1af2601bf8c44b4003aa24847fb17a7498ae4766a0891fd50"/>
      <file-hash path="pos034.bin" sha256="c34eaa426e295cf79f60075e84384e3d7ddee840c681cfefc50f79a105e35cd7"/>
      <file-hash path="pos035.bin" sha256="fedd6a43d65a39aab7e9a3381bb4f2c9666567d31897f0ed65efe1ef10049f23"/>
      <file-hash path="pos036.bin" sha256="392893d00ce59fdfc98feca5dd120c2eb3acea8eb325fb7f8ec304394c133ef0"/>
      <file-hash path="pos037.bin" sha256="d7f9ca111b0d2d1f0e0b99b315b15750da948c93377111651ab039b0ed5adb13"/>
      <file-hash path="pos038.bin" sha256="aaf9c9d667833ec340e837b63ceaa6f28a0d640da3d6154d7bcc904af9c4d136"/>
      <file-hash path="pos039.bin" sha256="c0958c4eb717b0cd988ad669aeb5d8680916ee45933ff442fda78b7347ee8b05"/>
      <file-hash path="pos040.bin" sha256="94ed74902f6b50b78e800fc2f4b3d058981e9793e735bfeb703a354aa44aa7f6"/>
      <file-hash path="pos041.bin" sha256="07f8a97dd598b55550480674da09de4406ee8b3585294cfb03ee749360c1dd0b"/>
      <file-hash path="pos042.bin" sha256="e8c46c80931d5f865c7f11bce0f2326eca548cae50fe236fee98ea307f705d7f"/>
      <file-hash path="pos043.bin" sha256="53fcd3c69c179304cfaac7a6ca33f7a0b380464b32a8ab0e9be73b23f7944198"/>
      <file-hash path="pos044.bin" sha256="05db07b5b24660a4781ccfd8218622f020ad87f7a0cc129fd2ef345a6b95d5d4"/>
      <file-hash path="pos045.bin" sha256="931149f97ba02a313c8f54c784ce7a5f078849baaaf714950264d3c071aa3b49"/>
      <file-hash path="pos046.bin" sha256="5e842c05c06ffb09cb61da87dc73e4f86fe09735585314ac0053998e426d8829"/>
      <file-hash path="pos047.bin" sha256="fd2dd3165568ac9f16d9c1b98236a2cd5e70afeda4938e18b95cce6779c0bb3a"/>
      <file-hash path="pos048.bin" sha256="0aa477a49713e7c287785c0374620d644b553043abd6670b3023a73d2a7c6e11"/>
      <file-hash path="pos049.bin" sha256="7b0d992508427619709f93ecea328c392fcfa82af14abdb1096835867689e759"/>
      <file-hash path="pos050.bin" sha256="517a3345d11d6c807861cdeeb386aedac6936841970233399067d061ed66f476"/>
      <file-hash path="pos051.bin" sha256="1dccdd4ad7225a2dd1a5422057ce74d4d1f451a8f5d25aedeef2fd5363148579"/>
      <file-hash path="pos052.bin" sha256="9b0f95af7ae2ab3ed428db53b3941c28284ce2eae5571f78bab5ee2b903063f0"/>
      <file-hash path="pos053.bin" sha256="dbbfdcaee8cdf307d0327c78df845eba74f87310679f9414421be78fa3e401cc"/>
      <file-hash path="pos054.bin" sha256="7298f88cf61aa9adae623e5d5d08fae7a96dc3084de52a689a1da77eb9160ba4"/>
      <file-hash path="pos055.bin" sha256="7cf54e81dcb2ed1f14dde6d61b835aa46337b5d16da4542a52287d8f8fac8732"/>
      <file-hash path="pos056.bin" sha256="a520c8613fbad7ef3c8f9387133deb95007f998bb81cc01799f7f6989e7a7bc8"/>
      <file-hash path="pos057.bin" sha256="48188cecae0ebc7908fcb015f59341415ca6a0670af6f9e5006650f881c1323d"/>
      <file-hash path="pos058.bin" sha256="d66d103603459b1d97e42f682ae57268c5004337c92511470ea1c2c42bed7f60"/>
      <file-hash path="pos059.bin" sha256="a8e1fbfca17d6ab88c54ae4a3b9bf9d6851d1baeea00c8529bac6b009cac77ef"/>
      <file-hash path="pos060.bin" sha256="8fd41e62dff795089d7ed3d2515e7409bfa4552ffde6c4b7b874d7daae369174"/>
      <file-hash path="pos061.bin" sha256="e92e99479d6882207dccb4ae7c1a23abec0f8c5b8b35148ffabf51f38641b71b"/>
      <file-hash path="pos062.bin" sha256="e544027474c74af24727d9096b6194c2d81b9d392b2ff97944c521434015a949"/>
      <file-hash path="pos063.bin" sha256="0b3a014f7d07bf175d2a22201e4271f9b70c4c5465cd67361038eec34876e4a8"/>
      <file-hash path="pos064.bin" sha256="7c22ff9e9072d7249b262bc00a01f90728236f9ab2373c75ea47321d2d55f944"/>
      <file-hash path="pos065.bin" sha256="f4d494b86e8b60d976731d5ccf21290717e440545424cfa34c6ac8bbed729b04"/>
      <file-hash path="pos066.bin" sha256="5dd902610c55f4fdc5a822155f25345851e791b90b874ad5f26e87239db90056"/>
      <file-hash path="pos067.bin" sha256="ebdb89b4b82e5720bb1643c6529a08670b48712d27a7d1bf95a05efc336d401e"/>
      <file-hash path="pos068.bin" sha256="7d225adcfc45b82d6546bf6ff7b3c116408e25a8d6b2a17cc31d394d24bdf2df"/>
      <file-hash path="pos069.bin" sha256="a7074b1daaac2e2298d859e51fbe45bd437119071ea0f1cf7482cf00687673ee"/>
      <file-hash path="pos070.bin" sha256="0558332397f25cc012d4a381b9db3006e317077d15e2c71ff59ca2369563daa6"/>
      <file-hash path="pos071.bin" sha256="daa6bb89099934bbf2d6b0a84ea36402039438fb295edfff9822ec04f2dfc92f"/>
      <file-hash path="pos072.bin" sha256="a46d76943ec1f19b2edb29eec943c070d63f803023ecca2caeaa2e34702a8e6f"/>
      <file-hash path="pos073.bin" sha256="a31cccf5e9e530c340b6cc7176be26b6bef43c2f71157838f517ba5e8e39d7ab"/>
      <file-hash path="pos074.bin" sha256="909e19d19a3aa9cb015011c52328cfe08508d8692cb6db31caf4446595207e69"/>
      <file-hash path="pos075.bin" sha256="542951ea71e0e63a6ac2b3256a179b208c7a9b71c7b2b7d1a080b6512c5d7e04"/>
      <file-hash path="pos076.bin" sha256="bb23a6610da69cedf90275f9360f373d30e6b4afe9fc2198b5cc9d0d10471104"/>
      <file-hash path="pos077.bin" sha256="df1df4b5ca7fa1ed6c0ee6e8a8a77999fa36dfa30b02a277db25385cf1b6f5cf"/>
      <file-hash path="pos078.bin" sha256="cba27bed31868a74705dc619dcc0cde05914b655842d2a47f21281d0fbb208ec"/>
      <file-hash path="pos079.bin" sha256="739fd7416436e02a74ec37a96b29f458c40765f25d46d66353e5806c5a4e1629"/>
      <file-hash path="pos080.bin" sha256="2d3b5bca5cc3573519c68c72a70f3302084e2328b985734885d56d57f781ee6e"/>
      <file-hash path="pos081.bin" sha256="03052e9defa6aeaa9d1b66e1cf77b2ee37c2fa62d0bbdfa697b3179a78b8e75f"/>
      <file-hash path="pos082.bin" sha256="e7c9417f18b00c571b868ae38e54c864ac6d9c1064c236c7a1bc8d88257d24fe"/>
      <file-hash path="pos083.bin" sha256="60c87f903cb1fd1cbdc925905261f298d2d2d49294f210607ca772221bd1c74e"/>
      <file-hash path="pos084.bin" sha256="699557a950bc20cb480ca718d0590e3caed1d0f9e7534a96e2e25ef445e33371"/>
      <file-hash path="pos085.bin" sha256="039c420aedb0742439aaf4103b956da1a00eb12984b2304427e4338e15d3db82"/>
      <file-hash path="pos086.bin" sha256="096b2315cfb5f6cedd229e398acf2f4abf4dbc29a111146b56f2cd598f9a2835"/>
      <file-hash path="pos087.bin" sha256="c59c81619c5e0c3f7f5b74fa96b6fa89ddcbf6bb14d1b19c240c991802912dd3"/>
      <file-hash path="pos088.bin" sha256="b50e821fc726fa28a746d38e2f90c9fdd0c8ffb19181637f00f844a8cd71379b"/>
      <file-hash path="pos089.bin" sha256="cb4e710ab0e0bbeea47354ef2a592868a811ed351b3d5f5957d89b4b5ebea41e"/>
      <file-hash path="pos090.bin" sha256="0ee9c0e7f3795641889305b06d6fac0520a7f4f10a2717117195cd6e5e4c754e"/>
      <file-hash path="pos091.bin" sha256="1febd79e7bf24eb975a38f4eebdb478115bab149d41eaa2b257022e35885ba35"/>
      <file-hash path="pos092.bin" sha256="4f73a237c83adb329c07698c5f90a7d6b9973dc6c4cdfffd11c86ab02598905d"/>
      <file-hash path="pos093.bin" sha256="eace68cb694d4282562386fe4c62d12d49a59e7c2f5e9bd7af05fab3572f69b3"/>
      <file-hash path="pos094.bin" sha256="eb2f420d4159821a9b4515c9f91969098880bca92458fe409d7dc843a79a8f70"/>
      <file-hash path="pos095.bin" sha256="0833893c4c1c099e5e79c8310c21902d82352491551ca1caf7df959d696ac989"/>
      <file-hash path="pos096.bin" sha256="ea90571d0b26293a673fbcc06ef745d704325fde579fe2e52b35d2a3c6f252e1"/>
      <file-hash path="pos097.bin" sha256="3d824d73ca66eaabd7fca550697945c34edd759a12adfff7734645da950ca812"/>
      <file-hash path="pos098.bin" sha256="52729bb5f4f81f4867faa1d04d9179742a3e03fc466ed81bfeba2230f9b5661a"/>
      <file-hash path="pos099.bin" sha256="451b14e404674804f0bc63583d85135f19045c4d05d9ec76a870a42e88d840bb"/>
      <file-hash path="pos100.bin" sha256="caeb26b11fd8724e5c4e8e6b37156348f022a4603ab8bb6cd73ca2e241be6c74"/>
      <file-hash path="pos101.bin" sha256="6cf86f408093cc29438dfb1a58fb130f4bf3d777d0f11efd527cc158e83c90c0"/>
      <file-hash path="pos102.bin" sha256="3ac752da29bd067675b9d5bf456733ec9c587517d4451290d9cf2f7dc4555810"/>
      <file-hash path="pos103.bin" sha256="b8fc576c3701adc60cfb913b17879465128e52fb01e575928fbc80eeed5ad97e"/>
      <file-hash path="pos104.bin" sha256="2e4869c98757a2596801ba4640ec572f22c5188d83370c5999df86183ac17f65"/>
      <file-hash path="pos105.bin" sha256="8277bee3fb534d99379d455aaf66756423da91e68a1f0794332c68b36ded9baf"/>
      <file-hash path="pos106.bin" sha256="5723874dc2c88fff3d609741f25cce6fd59ee4dcf5fd5bf81eb1bf7317177c62"/>
      <file-hash path="pos107.bin" sha256="e1f27dab15b010804aff96a619c28beb1ffc1c15561a12f5d8537c59b09305e7"/>
      <file-hash path="pos108.bin" sha256="e1141acf7137b8244501245060e0efce23997e9e2215417324c7b2310fd7dbb3"/>
      <file-hash path="pos109.bin" sha256="d3d613870ad95557f17fc6354b58a93ed1bbedf6ddafbc55a09c5b5af25e2e45"/>
      <file-hash path="pos110.bin" sha256="a1aeb8ef3b63f5f6ea3df600efd0467af5c8ca696fc01a9938e92dce02e8f870"/>
      <file-hash path="pos111.bin" sha256="0d312782805958785d8ec13136cc553f5c238711d768a702e1a1d4c86521f852"/>
      <file-hash path="pos112.bin" sha256="2d0ad2a342c4f1dc94d8a419f76bcca6332283e7cf801af95680aa681b073131"/>
      <file-hash path="pos113.bin" sha256="9cbd1a02e4a04b10ea6a2cfe5cc817052a8494a74a5c9a8ffc0e6c0451fa6226"/>
      <file-hash path="pos114.bin" sha256="fb8cb47cdaa06b2eb879dd0cfef8109660a07a3c5c9249db82922f38401b00be"/>
      <file-hash path="pos115.bin" sha256="5755969d35c87e11adb5eaaf31cfbb7f3e17338e771bde1753632df416c6f6ed"/>
      <file-hash path="pos116.bin" sha256="606b66cb7f4bc2c576533e7d01b8e464881ae79426d0475c703f2900a6455490"/>
      <file-hash path="pos117.bin" sha256="ee2f79671dfbefabd5332cba165b40226e606bd9f3e8bb52664bdc4a049cf8df"/>
      <file-hash path="pos118.bin" sha256="cfbf45b7d207d40446cb73bf29a27bfc461ace3a777b112a521ef5c667bc5fb8"/>
      <file-hash path="pos119.bin" sha256="ff0e60672cf8e43685f6d02d64b2c7b3423aac893aa9e96939bf8bad56ec1741"/>
      <file-hash path="pos120.bin" sha256="006e6e4138d56b12efffb0fe41186a2e53556968fb19172a875dd26e4d3ef1f8"/>
      <file-hash path="pos121.bin" sha256="76cb700755b426663afd539683ada78e2b49474c6d5512380bfdf26a451e8589"/>
      <file-hash path="pos122.bin" sha256="51e0e65e9d695b95ab6b5687330258158bebb73127ab318809930b61cf095dcb"/>
      <file-hash path="pos123.bin" sha256="c5ac16756bcd7698ec4d1d1ff8ca53e616a22aee5d07af703bf42f75460f69d7"/>
      <file-hash path="pos124.bin" sha256="98f420fdf8cb7a341668957d74a975ce22814414cccafc5d5c18f6ba900b4ea5"/>
      <file-hash path="pos125.bin" sha256="9284b5102af8a9ec19b7dd7ee08f41b59e5302f3f1904f1bb899533ac68770d6"/>
      <file-hash path="pos126.bin" sha256="100bb0a452c94ae6c171d8588b6cae691425a6ec256abd64e93f64fd8d314d6a"/>
      <file-hash path="pos127.bin" sha256="f6400a87f41798283b3c67f1417310d767e7da7fac8ca5f6619cab0474fb971c"/>
      <file-hash path="pos128.bin" sha256="e1ed7f06b0ca3eda0fd923c94cf1d49798635c2ac9d02713a7d65c3407a5bc3a"/>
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
    <channel-fit channel="G1" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="0.0" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.0270505320774905" noise-sigma="3.5611858893284016" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417">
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
      <coefficients>-0.22610920059727757 -0.0018185813189390268 0.005774821493520867 -0.0030461793973333142 288689.5722255533 -408210.13439477916 41.97356277984247 2.8804676383141072 -8.120279613405918 -0.04834740948362249 5.721660567461733 0.01576051737513179 0.017214197363881793 2.5307904459960477 -10.591058854881396 -0.5060966816204707 13.844865708852707 0.5642727950051639 0.2023452613704536 -6.498809060260885 0.00018421297896485157 -0.4834011876624777 0.053975314473873694</coefficients>
      <covariance>
        <row>0.00045328068259578553 2.381198321343265e-05 7.128602135727618e-06 1.1184612073563557e-05 -4.517431702190918e-09 -9.665194110916765e-10 -9.202862771158782e-10 -5.0085594024704574e-05 2.0129806613501527e-05 4.111086475722962e-05 -4.8698535583237306e-05 -1.929418951488602e-06 -5.3521437137176566e-05 9.540742106505851e-10 -5.618088177622812e-10 8.729228276105336e-10 2.042377269427481e-09 -1.9315542280132293e-09 4.210463817769266e-11 2.491513801549063e-10 -2.054765718865017e-10 2.0936454067362862e-09 3.345665683916065e-10</row>
        <row>2.381198321343265e-05 1.1945845562968917e-05 -1.4989695702236324e-07 -8.292169938216745e-07 1.3490657189470311e-08 -9.811997528491113e-10 -2.692014016536066e-09 1.533950333637622e-06 4.821513897667613e-06 1.0803122293424061e-05 1.3685708440579885e-06 -9.862645116730231e-06 -1.4108994377606859e-06 -1.0106352104887462e-09 -1.0482200300700542e-10 4.3409665112371474e-11 -1.2794585958335876e-09 1.7104791619531705e-10 -1.4100330432796022e-09 8.942009375630547e-11 2.112993286615255e-10 3.61347365020596e-10 2.3608037004555053e-10</row>
        <row>7.128602135727618e-06 -1.4989695702236332e-07 1.092716533416731e-05 -1.1515950845222893e-07 -1.0048436716927005e-09 1.390842002783968e-08 -5.397312706417042e-10 -5.760108193453238e-07 1.946108595512362e-05 -4.7105438204754025e-06 6.730694880254965e-08 9.787996286445129e-06 7.502668607890814e-07 9.165480257212243e-11 -1.8566896659899631e-09 -6.497177649804794e-11 6.667709820084866e-11 -1.617539154094073e-10 3.423698690155119e-10 -1.0726699103707647e-09 7.312765605144663e-11 -1.570067291698947e-09 4.8463586414409566e-11</row>
        <row>1.1184612073563557e-05 -8.292169938216745e-07 -1.1515950845222895e-07 1.2100258967387967e-05 -2.794101558917131e-09 -5.45102060746444e-10 1.5945819556401598e-08 -1.6984325574037634e-06 -3.123781377671499e-06 2.044188493133352e-05 -5.009247202662395e-07 1.0972159634788369e-05 -5.742458836815521e-08 2.4572919034903093e-10 1.7481754164706508e-10 -2.324138823669713e-09 2.6298975646915743e-10 -2.436654795849057e-10 5.064616055934493e-10 4.897120748526193e-11 -1.4607218535443507e-09 -2.2045435584588695e-10 -1.2392671413726463e-09</row>
        <row>-4.517431702190918e-09 1.3490657189470311e-08 -1.0048436716926998e-09 -2.7941015589171304e-09 0.0030262039587377353 -0.00020112329130114306 -0.0006220790157870113 1.0022749149246458e-08 7.985975703892512e-09 1.669560163568637e-08 9.271523001992128e-09 -2.4205761040127734e-08 3.4618738892095515e-09 -0.0002860221550419843 1.9009200248287967e-05 5.879590293482217e-05 -0.0002860221553937248 -2.582270433722472e-12 -0.0002860221600596007 1.9009200264240782e-05 5.8795896522136045e-05 1.9009203303793634e-05 5.879589842604474e-05</row>
        <row>-9.665194110916765e-10 -9.811997528491115e-10 1.3908420027839684e-08 -5.451020607464439e-10 -0.00020112329130114322 0.0029139491010309933 -7.951385990363969e-05 3.9756157337298734e-10 4.286723606895012e-08 -1.2883035427452839e-08 1.7808571631927246e-09 2.2317196715685113e-08 3.6031570874327406e-09 1.900920033051871e-05 -0.0002754123709126528 7.515261262752624e-06 1.9009199898043458e-05 2.1265836811162055e-12 1.900920409845481e-05 -0.0002754123689901137 7.515267066251842e-06 -0.00027541237236720093 7.515265314887267e-06</row>
        <row>-9.202862771158782e-10 -2.6920140165360677e-09 -5.397312706417043e-10 1.5945819556401604e-08 -0.0006220790157870118 -7.951385990363972e-05 0.0033910322553009913 -1.590620095742585e-09 -9.466739169385333e-09 4.4567398725737603e-08 1.1714056497675294e-09 2.7200634317837836e-08 2.855897500785787e-09 5.879589849050544e-05 7.5152653599501246e-06 -0.000320503966269021 5.8795898226886745e-05 1.8823541793583895e-12 5.8795902158675234e-05 7.515265317159613e-06 -0.00032050395956121253 7.515262854434225e-06 -0.0003205039602141647</row>
        <row>-5.0085594024704574e-05 1.5339503336376225e-06 -5.760108193453241e-07 -1.6984325574037623e-06 1.0022749149246458e-08 3.975615733729878e-10 -1.5906200957425856e-09 0.00020049411578655857 -4.5308774990289134e-05 -0.00012638578672709524 -3.980952468578497e-05 8.123740816462124e-05 -1.003920273173619e-05 -9.133458263937006e-10 1.7750073286903174e-09 -1.0617631554078467e-08 -7.067287602528593e-09 5.1525024276715035e-09 7.555387231759527e-09 -5.032632798608175e-11 7.918264509930381e-09 -8.80090740944421e-09 1.1274075283350385e-10</row>
        <row>2.0129806613501527e-05 4.821513897667612e-06 1.9461085955123623e-05 -3.123781377671499e-06 7.985975703892512e-09 4.2867236068950095e-08 -9.466739169385327e-09 -4.5308774990289134e-05 0.0006823538994532521 0.0001945633068498966 -4.038449170703625e-06 -0.0001500562471325201 -3.216631629416416e-05 -6.480654526263578e-10 -3.1110483450165576e-08 1.0435263445991679e-08 1.2115600722524134e-09 -8.977679704324485e-09 -1.510320937802168e-08 -3.620807930202017e-09 -2.0023914207233284e-09 6.582592922419577e-09 8.256015269363586e-10</row>
        <row>4.111086475722962e-05 1.0803122293424061e-05 -4.710543820475404e-06 2.0441884931333516e-05 1.669560163568636e-08 -1.2883035427452846e-08 4.4567398725737617e-08 -0.00012638578672709527 0.0001945633068498966 0.0011117726200619465 2.046281110039287e-05 -0.00023827911541271813 -0.00011166971511949348 -1.3388466695118762e-09 -6.7249135301174984e-09 -1.7552214284898188e-08 2.666186873702145e-09 -1.6161371353388317e-08 -2.3007693464642208e-08 1.1133683163946814e-09 -1.6904796611384817e-08 2.7269991424491226e-08 -3.7597878442856804e-09</row>
        <row>-4.8698535583237306e-05 1.3685708440579885e-06 6.730694880255e-08 -5.009247202662394e-07 9.271523001992128e-09 1.780857163192723e-09 1.1714056497675284e-09 -3.980952468578497e-05 -4.038449170703623e-06 2.046281110039287e-05 0.0001844549628637041 -4.905589929198804e-05 -2.0360329358278025e-05 -8.460044414308956e-10 -4.1329447189735416e-12 4.3802616192982766e-10 -6.3626320816675566e-09 3.8159341397955606e-09 5.044605797963356e-10 -1.6682807785050765e-10 -3.08676486996948e-09 -1.5257434717551525e-09 -1.218041972931274e-10</row>
        <row>-1.929418951488602e-06 -9.862645116730231e-06 9.787996286445129e-06 1.097215963478837e-05 -2.4205761040127754e-08 2.231719671568513e-08 2.7200634317837843e-08 8.123740816462125e-05 -0.00015005624713252012 -0.00023827911541271813 -4.905589929198804e-05 0.0009703521603308928 -1.4821250338545354e-05 2.069489235014967e-09 4.152602874474633e-09 -3.8978213548705473e-08 7.85315254358702e-10 -4.741804219874997e-09 4.5655784194988684e-08 -1.8926437561318396e-09 2.943020190136551e-09 -4.367008495829681e-08 -2.32798970201701e-09</row>
        <row>-5.3521437137176566e-05 -1.4108994377606859e-06 7.502668607890815e-07 -5.7424588368154745e-08 3.46187388920955e-09 3.603157087432742e-09 2.855897500785787e-09 -1.0039202731736194e-05 -3.2166316294164156e-05 -0.00011166971511949347 -2.0360329358278025e-05 -1.4821250338545354e-05 0.00020418082192778908 -3.5843161594283585e-10 9.719246201071724e-10 5.252806076378118e-10 1.2076605066304528e-09 6.467102183768416e-09 -4.136016145587899e-09 -3.239448652685696e-10 -1.2936198574583438e-09 -5.768515726587332e-09 -2.711967799774804e-10</row>
        <row>9.540742106505851e-10 -1.0106352104887462e-09 9.165480257212243e-11 2.457291903490309e-10 -0.0002860221550419843 1.90092003305187e-05 5.879589849050542e-05 -9.133458263937006e-10 -6.48065452626358e-10 -1.338846669511877e-09 -8.460044414308952e-10 2.0694892350149654e-09 -3.5843161594283605e-10 5.0086209931192345e-05 -1.7966575399622365e-06 -5.166266126262074e-05 3.980650519583281e-06 2.3052778397788536e-05 5.0086208121226085e-05 -1.7966576404048758e-06 1.7495675002562052e-05 -2.4849436296408055e-05 -5.557103838962095e-06</row>
        <row>-5.618088177622812e-10 -1.0482200300700536e-10 -1.8566896659899642e-09 1.7481754164706474e-10 1.900920024828796e-05 -0.00027541237091265275 7.515265359950112e-06 1.775007328690318e-09 -3.1110483450165596e-08 -6.7249135301175e-09 -4.132944718974111e-12 4.1526028744746415e-09 9.719246201071732e-10 -1.7966575399622363e-06 0.0002335056639001547 0.00020676470072887246 -1.7966586573493758e-06 -0.00020747501105659527 -0.00020927166622218194 2.9778648260308307e-06 -7.103017975984582e-07 4.908341842057787e-05 -7.1030644038279e-07</row>
        <row>8.729228276105336e-10 4.340966511236817e-11 -6.497177649804718e-11 -2.3241388236697147e-09 5.879590293482215e-05 7.515261262753179e-06 -0.00032050396626902045 -1.0617631554078434e-08 1.043526344599166e-08 -1.755221428489825e-08 4.380261619298262e-10 -3.8978213548705334e-08 5.252806076378341e-10 -5.166266126262074e-05 0.0002067647007288725 0.004871375955868475 0.0004093929068114249 -0.003019913969484788 -0.004016740545270528 -2.376308475722976e-05 -0.002055983959562556 0.0025235689268317354 -1.5813073529515995e-05</row>
        <row>2.042377269427481e-09 -1.279458595833588e-09 6.667709820084827e-11 2.629897564691574e-10 -0.00028602215539372467 1.9009199898043448e-05 5.879589822688682e-05 -7.067287602528589e-09 1.2115600722524089e-09 2.6661868737021397e-09 -6.362632081667555e-09 7.853152543587111e-10 1.2076605066304547e-09 3.980650519583284e-06 -1.7966586573493542e-06 0.0004093929068114249 0.00023450844681925626 -0.00020747500185610307 -0.00036486380453901337 -1.7966574858414062e-06 -0.0002130321105777268 0.0002056783467415524 -5.557103605054646e-06</row>
        <row>-1.9315542280132293e-09 1.710479161953169e-10 -1.617539154094044e-10 -2.436654795849053e-10 -2.582270701278199e-12 2.126583845359037e-12 1.8823534203458605e-12 5.1525024276714845e-09 -8.97767970432446e-09 -1.616137135338837e-08 3.815934139795567e-09 -4.74180421987508e-09 6.467102183768407e-09 2.3052778397788536e-05 -0.00020747501105659532 -0.0030199139694847875 -0.00020747500185610301 0.0024205417631694014 0.002604963960918846 2.3052778850195155e-05 0.001198744467750207 -0.0016136944868128768 2.3052778290120894e-05</row>
        <row>4.210463817769266e-11 -1.410033043279603e-09 3.423698690155139e-10 5.064616055934473e-10 -0.00028602216005960124 1.900920409845478e-05 5.87959021586739e-05 7.555387231759512e-09 -1.5103209378021636e-08 -2.3007693464642115e-08 5.044605797963452e-10 4.565578419498855e-08 -4.136016145587903e-09 5.008620812122607e-05 -0.00020927166622218194 -0.004016740545270528 -0.00036486380453901326 0.002604963960918846 0.003623266873164314 2.125612081491159e-05 0.0016888221025126097 -0.0021111258787094842 1.749567384837012e-05</row>
        <row>2.491513801549063e-10 8.942009375630545e-11 -1.072669910370765e-09 4.8971207485261854e-11 1.9009200264240782e-05 -0.0002754123689901137 7.5152653171596015e-06 -5.032632798608186e-11 -3.6208079302020183e-09 1.1133683163946806e-09 -1.6682807785050768e-10 -1.8926437561318404e-09 -3.2394486526856965e-10 -1.796657640404876e-06 2.9778648260308303e-06 -2.3763084757229754e-05 -1.7966574858414069e-06 2.3052778850195155e-05 2.1256120814911594e-05 4.908342430256539e-05 -7.103072044340373e-07 2.977865555910366e-06 -7.103065233017312e-07</row>
        <row>-2.054765718865017e-10 2.1129932866152592e-10 7.31276560514476e-11 -1.4607218535443538e-09 5.879589652213587e-05 7.515267066251683e-06 -0.00032050395956121296 7.918264509930386e-09 -2.002391420723347e-09 -1.6904796611384926e-08 -3.0867648699694735e-09 2.9430201901365264e-09 -1.293619857458357e-09 1.7495675002562055e-05 -7.103017975984421e-07 -0.002055983959562556 -0.00021303211057772687 0.001198744467750207 0.00168882210251261 -7.103072044340366e-07 0.0012290369763348747 -0.0011994547866248958 3.0292482431328617e-05</row>
        <row>2.0936454067362862e-09 3.6134736502059617e-10 -1.5700672916989476e-09 -2.2045435584588556e-10 1.9009203303793987e-05 -0.0002754123723672009 7.515262854434667e-06 -8.800907409444208e-09 6.582592922419569e-09 2.7269991424491252e-08 -1.525743471755158e-09 -4.36700849582967e-08 -5.768515726587324e-09 -2.4849436296408058e-05 4.9083418420577955e-05 0.0025235689268317354 0.00020567834674155237 -0.0016136944868128773 -0.0021111258787094842 2.9778655559103647e-06 -0.0011994547866248958 0.0016397251486035013 -2.3763084961873795e-05</row>
        <row>3.345665683916065e-10 2.3608037004555053e-10 4.846358641440957e-11 -1.2392671413726465e-09 5.879589842604475e-05 7.515265314887269e-06 -0.0003205039602141647 1.1274075283350366e-10 8.256015269363591e-10 -3.75978784428568e-09 -1.2180419729312732e-10 -2.327989702017011e-09 -2.7119677997748056e-10 -5.557103838962095e-06 -7.103064403827901e-07 -1.581307352951599e-05 -5.557103605054646e-06 2.3052778290120894e-05 1.749567384837012e-05 -7.103065233017312e-07 3.0292482431328614e-05 -2.37630849618738e-05 5.3345263307398154e-05</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="29.983341997221224" rms-held-out="31.88892738454901" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="27.95603197782929" rms-held-out="35.116447639501104" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.026113710302095" rms-held-out="4.392041643814777" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.2843206541322907" rms="3.40035854497231" flagged="false"/>
        <position-residual position="S02" samples="500" mean="0.19665224676486193" rms="3.687420793204604" flagged="false"/>
        <position-residual position="S03" samples="500" mean="-0.006234636195326715" rms="3.5832168327758898" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.26543375195890206" rms="3.717573815901842" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.09810227368993196" rms="3.562458147979164" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.23678456886205623" rms="3.5567494896395515" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.11245301615932846" rms="3.530668729977839" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.14756615439968523" rms="3.528494263836108" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.08612019174834273" rms="3.494242791711355" flagged="false"/>
        <position-residual position="S10" samples="500" mean="-0.32056674521175665" rms="3.362412681116888" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.17645801830516028" rms="3.5730571549058903" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.40201145520143555" rms="3.258759458768501" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.1453235916102109" rms="3.727224563435706" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.19078510484491673" rms="3.8133317395986794" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.0683385014893716" rms="3.4992522273745608" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.003770185321346986" rms="3.4382248638356034" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.15984812653679903" rms="3.484128502733118" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.03971158421338217" rms="3.7117813795966916" flagged="false"/>
        <position-residual position="S19" samples="500" mean="0.0015102600514325104" rms="3.5307628468767858" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.1310699612334396" rms="3.59997712975204" flagged="false"/>
        <position-residual position="S21" samples="500" mean="0.3387081315568743" rms="3.456872459085344" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.1540700340635368" rms="3.4836035330382162" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.0383702645931443" rms="3.6110381162769434" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.046851579354431294" rms="3.459343734075585" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.50955175596755" rms="3.486923560037995" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.9506408849847503" rms="3.616470310542088" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.9036565608694218" rms="3.929111458031975" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.716813459934201" rms="3.9236447555932927" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.1848297006217763" rms="3.9907900081192627" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.060381991090253" rms="4.059457858999176" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.4275873103179038" rms="3.9704965821670384" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.255492859520018" rms="3.7975722016392703" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.6584172098228009" rms="3.727047426092339" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.644482532836264" rms="3.630453738787369" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.9797379716765136" rms="4.06865346994615" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.6821866874815896" rms="4.00145446693145" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.9243558174930513" rms="4.135636233775393" flagged="false"/>
        <position-residual position="D014" samples="150" mean="2.5970984844025224" rms="4.600330387443436" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.3710205915849656" rms="3.9237260171695163" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.7849885612959042" rms="3.550865436751426" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.27899391288519837" rms="3.616789436828706" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.2454792348726187" rms="3.5705188509749712" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-1.0346739597152919" rms="3.558696410964466" flagged="false"/>
        <position-residual position="D020" samples="300" mean="0.7176675063092262" rms="3.518125681354791" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-3.2735155491391197" rms="4.899103131324054" flagged="false"/>
        <position-residual position="D022" samples="150" mean="3.5272243547951803" rms="5.009744667292314" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.81557844649069" rms="11.42017519607714" flagged="true"/>
        <position-residual position="D024" samples="90" mean="10.956908604130149" rms="11.496600791622626" flagged="true"/>
        <position-residual position="D025" samples="900" mean="-1.7691588449815754" rms="4.055970623861133" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.6806644883472472" rms="3.848043774980683" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-5.026891588990111" rms="6.013523848754123" flagged="false"/>
        <position-residual position="D028" samples="300" mean="4.863656388188247" rms="6.046257472679147" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-8.113178933272138" rms="8.837261478570731" flagged="true"/>
        <position-residual position="D030" samples="150" mean="8.645193382515572" rms="9.364695647042865" flagged="true"/>
        <position-residual position="D031" samples="90" mean="-9.17041725362651" rms="9.97067712157521" flagged="true"/>
        <position-residual position="D032" samples="90" mean="8.255616061855108" rms="8.918477486151192" flagged="true"/>
        <position-residual position="D033" samples="900" mean="-0.8566977624386993" rms="3.577217065040423" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.8898587700628902" rms="3.6466203872376353" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.5584741960877437" rms="4.443856615725476" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.5613895436049745" rms="4.590981846683331" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-5.013642513916395" rms="6.235536528550394" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.183228758572611" rms="6.346410236096177" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-9.760615252127423" rms="10.467057250928205" flagged="true"/>
        <position-residual position="D040" samples="90" mean="10.161569549261515" rms="10.723959917619236" flagged="true"/>
        <position-residual position="D041" samples="900" mean="-1.047502517564963" rms="3.6112419314119357" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.232610514317665" rms="3.757411650390796" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.653733390139898" rms="5.076063859442323" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.3764115633200262" rms="4.972928726954193" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.4718342975967715" rms="7.389114629002896" flagged="true"/>
        <position-residual position="D046" samples="150" mean="6.657978482886207" rms="7.564899867584074" flagged="true"/>
        <position-residual position="D047" samples="90" mean="-9.728902622872283" rms="10.427264997644642" flagged="true"/>
        <position-residual position="D048" samples="90" mean="8.960052664025397" rms="9.722373749791052" flagged="true"/>
        <position-residual position="D049" samples="900" mean="-0.7002014716126723" rms="3.5974183622906777" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.8676253936864669" rms="3.69991687210109" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.8650710960209835" rms="4.033657177704485" flagged="false"/>
        <position-residual position="D052" samples="300" mean="2.0428897230885923" rms="4.16814323289093" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-2.6466311938420404" rms="4.52959711960744" flagged="false"/>
        <position-residual position="D054" samples="150" mean="2.7161986177088693" rms="4.757181864275372" flagged="false"/>
        <position-residual position="D055" samples="90" mean="1.5898236021748744" rms="3.8081028852768695" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.708209648844786" rms="3.5469755161462864" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.10825879726326093" rms="3.511186374345666" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.17165269394172356" rms="3.6724617250799376" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.5158154831733555" rms="3.535408811397302" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.5684227382880636" rms="3.781413642221414" flagged="false"/>
        <position-residual position="D061" samples="150" mean="0.7155038673663512" rms="3.46743396590226" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.4367062075762078" rms="3.412333323783268" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.4438962354324758" rms="4.037762595896376" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.07120924931950867" rms="3.5469435961127704" flagged="false"/>
        <position-residual position="D065" samples="900" mean="0.04744463828683365" rms="3.5079990052629713" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.378220861821319" rms="3.7052787785645744" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.31987006808049046" rms="3.542478592265023" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.5089002726890612" rms="3.61407144757301" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.7067762700608" rms="3.766110727073061" flagged="false"/>
        <position-residual position="D070" samples="150" mean="0.1842456859885715" rms="3.6653725400347352" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.4460085150785744" rms="3.6397998335393953" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.04726742650382221" rms="3.246643956180222" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.4947419965901645" rms="3.631889806126718" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.5351761080964934" rms="3.5749241190754395" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.1864036513725296" rms="3.573508913337289" flagged="false"/>
        <position-residual position="D076" samples="300" mean="0.7926668883883394" rms="3.5711831634984024" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-0.9615028674015775" rms="3.3693328569525174" flagged="false"/>
        <position-residual position="D078" samples="150" mean="1.1420227368362248" rms="3.767798187094438" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.8897554234135896" rms="3.622830538832673" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.055935882264748216" rms="2.9923148241215105" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.6636062857214711" rms="3.7304288855994505" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.4623849337840511" rms="3.601448678279029" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-1.0299078035750426" rms="3.733693258525666" flagged="false"/>
        <position-residual position="D084" samples="300" mean="1.6944956538936822" rms="4.155562711720011" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-1.6927570745756384" rms="4.051876978674344" flagged="false"/>
        <position-residual position="D086" samples="150" mean="1.2211176492273808" rms="3.3255245097228388" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.14234639759524725" rms="3.2134875882984812" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-1.1630677600333001" rms="3.4011153756586263" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.4758970958646387" rms="3.598565971100468" flagged="false"/>
        <position-residual position="D090" samples="900" mean="-0.09822038418496959" rms="3.535267590499611" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-0.67570068850182" rms="3.492039267569882" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.4794105787295848" rms="3.5297996921639876" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.5537381229223683" rms="3.8084903582880494" flagged="false"/>
        <position-residual position="D094" samples="150" mean="1.1530320539604872" rms="3.762947393892874" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.4453439791686833" rms="3.553941728385191" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.27676442032679915" rms="3.225613302299691" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6788292487108265" rms="3.569388638313066" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.7849873103768914" rms="3.5739031982933747" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-1.9522107004013378" rms="4.056257024163858" flagged="false"/>
        <position-residual position="D100" samples="300" mean="1.8673955478006974" rms="4.2186125215900265" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-2.2645178839738946" rms="4.716010891921233" flagged="false"/>
        <position-residual position="D102" samples="150" mean="2.423918133135885" rms="4.630327644604324" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.8355785297462717" rms="3.6366195720465657" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-1.2106306613131892" rms="3.9549435758403084" flagged="false"/>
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
        <physical-parameter name="mu" value="4.522390376074977e-07" sigma="4.258272200394539e-08" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.000091267462306e-06" sigma="2.2419735722450604e-13" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="0.0001028234213102941" sigma="1.4265307188823908e-07" unit="rad" nominal="0.0" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552489821440966" sigma="1.058200328141169e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="1.1530948248351854e-08" sigma="6.7554712484552605e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-6.923436732881811e-09" sigma="7.078798271300258e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.6911732717096627e-09" sigma="6.645304408795279e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G2" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="1.5707963267948966" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.101831944211105" noise-sigma="3.5523085464363886" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417">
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
      <coefficients>0.22293362637821712 0.0016201634619905537 -0.002145241862707345 0.011429040407629125 288652.5862463268 -47.56270984393039 408290.84462884144 -2.3915707587569575 0.023231732540071465 -6.717612706932652 0.02947832866560545 0.005873871321295991 -4.817511634157345 2.2826765184607507 0.0925395284025062 7.658788250840187 -0.9768478370410546 1.1718222109360195 12.355411624127175 0.0958711713243239 0.40048474958575725 -1.0559052114197376 5.586890525763706</coefficients>
      <covariance>
        <row>0.00047027162858509985 2.470456067418159e-05 7.3958133770579024e-06 1.1603860338380563e-05 -4.686764835080653e-09 -1.0027487933310407e-09 -9.547826389278088e-10 -5.1963021533953545e-05 2.088435996218316e-05 4.2651880091622317e-05 -5.0523970064837205e-05 -2.0017420273535765e-06 -5.552765510009645e-05 9.898370922499706e-10 -5.828678737632002e-10 9.056437998166145e-10 2.118934517964788e-09 -2.003957343397855e-09 4.368290449400677e-11 2.5849066551587147e-10 -2.1317873407660397e-10 2.172124409686329e-09 3.471075892460983e-10</row>
        <row>2.470456067418159e-05 1.2393628194240002e-05 -1.5551575173063177e-07 -8.602996798844506e-07 1.3996346128945924e-08 -1.0179794186180467e-09 -2.792922496675799e-09 1.591449512997907e-06 5.002245363550647e-06 1.1208070649820734e-05 1.4198708755545343e-06 -1.0232340267934312e-05 -1.4637861304078626e-06 -1.0485182461786355e-09 -1.0875119094721158e-10 4.5036849556047084e-11 -1.3274183098299557e-09 1.7745954152427699e-10 -1.4628872596656039e-09 9.277195065581441e-11 2.1921975328740328e-10 3.7489224747022167e-10 2.4492969667824605e-10</row>
        <row>7.3958133770579024e-06 -1.5551575173063185e-07 1.1336763367213669e-05 -1.1947619138930585e-07 -1.042509615133445e-09 1.442976854888499e-08 -5.599627634458992e-10 -5.976022285902764e-07 2.0190572723594134e-05 -4.887115641660574e-06 6.982990814257846e-08 1.015489327242347e-05 7.783901499533971e-07 9.509042614920949e-11 -1.9262865295780932e-09 -6.740720334877163e-11 6.917644798069599e-11 -1.6781716086814266e-10 3.552033917667973e-10 -1.1128782784112908e-09 7.58688010020319e-11 -1.6289202928903412e-09 5.028021397175466e-11</row>
        <row>1.1603860338380563e-05 -8.602996798844506e-07 -1.1947619138930588e-07 1.2553829689604128e-05 -2.898836727432034e-09 -5.655348742953637e-10 1.654353873844708e-08 -1.7620972511738145e-06 -3.2408743902536675e-06 2.1208136342708568e-05 -5.197015735352016e-07 1.1383444251360196e-05 -5.9577113540493104e-08 2.549401970420771e-10 1.8137046905420716e-10 -2.4112577297711127e-09 2.7284776480589283e-10 -2.5279912935656267e-10 5.254460055838046e-10 5.0806862904435373e-11 -1.515476108627212e-09 -2.2871795100250385e-10 -1.2857203035608344e-09</row>
        <row>-4.686764835080653e-09 1.3996346128945924e-08 -1.0425096151334445e-09 -2.8988367274320335e-09 0.0031396393421322098 -0.00020866227346142676 -0.0006453972628779612 1.0398445701069635e-08 8.285325063057272e-09 1.7321425935161365e-08 9.61906030639125e-09 -2.5113099019120806e-08 3.591640090443921e-09 -0.00029674351859146375 1.972174836057261e-05 6.099983098540135e-05 -0.00029674351895638907 -2.6790652435474204e-12 -0.00029674352379716246 1.9721748377123404e-05 6.099982433233965e-05 1.9721751530612017e-05 6.099982630761518e-05</row>
        <row>-1.0027487933310407e-09 -1.0179794186180469e-09 1.4429768548884994e-08 -5.655348742953636e-10 -0.00020866227346142693 0.003023176680524779 -8.249438775514184e-05 4.1246392302072425e-10 4.447408789547773e-08 -1.336594804105185e-08 1.847611492323212e-09 2.3153743029235502e-08 3.738219201955231e-09 1.9721748445885722e-05 -0.00028573603326721833 7.796966182273505e-06 1.9721747997199403e-05 2.2062973549058827e-12 1.9721752355060575e-05 -0.00028573603127261403 7.796972203313302e-06 -0.0002857360347762893 7.796970386299909e-06</row>
        <row>-9.547826389278088e-10 -2.7929224966758005e-09 -5.599627634458993e-10 1.6543538738447086e-08 -0.0006453972628779616 -8.249438775514188e-05 0.0035181430017106764 -1.650243506079665e-09 -9.821594031059176e-09 4.623798009774042e-08 1.2153150659217726e-09 2.8220233269028105e-08 2.9629490519548905e-09 6.099982637449216e-05 7.79697043305192e-06 -0.0003325178591820224 6.0999826100991883e-05 1.9529130613541603e-12 6.099983018016103e-05 7.796970388657432e-06 -0.0003325178522227759 7.796967833618307e-06 -0.0003325178529002036</row>
        <row>-5.1963021533953545e-05 1.5914495129979075e-06 -5.976022285902768e-07 -1.7620972511738134e-06 1.0398445701069635e-08 4.124639230207247e-10 -1.6502435060796656e-09 0.00020800951369188376 -4.7007146392956e-05 -0.00013112327976077043 -4.130176009260382e-05 8.428254215650558e-05 -1.0415516035920869e-05 -9.475820297036478e-10 1.8415423803931688e-09 -1.1015626904854671e-08 -7.332200506510861e-09 5.345640793853428e-09 7.838596248406853e-09 -5.221277925895579e-11 8.215075756875371e-09 -9.130803979477776e-09 1.1696677021244632e-10</row>
        <row>2.088435996218316e-05 5.0022453635506464e-06 2.0190572723594137e-05 -3.2408743902536675e-06 8.285325063057272e-09 4.44740878954777e-08 -9.82159403105917e-09 -4.7007146392956e-05 0.0007079315132726062 0.00020185639205100796 -4.189827939697419e-06 -0.00015568101273203156 -3.337205076248414e-05 -6.723577852271148e-10 -3.227664067746264e-08 1.08264228410485e-08 1.2569746520941222e-09 -9.314202474480935e-09 -1.5669343838766197e-08 -3.756531675646967e-09 -2.077449824457061e-09 6.829337346148331e-09 8.565486894594534e-10</row>
        <row>4.2651880091622317e-05 1.1208070649820734e-05 -4.887115641660576e-06 2.1208136342708564e-05 1.7321425935161352e-08 -1.3365948041051856e-08 4.6237980097740436e-08 -0.00013112327976077046 0.00020185639205100796 0.001153446728986452 2.1229846916270254e-05 -0.000247210860655366 -0.00011585558531226633 -1.3890325087128277e-09 -6.976992753786797e-09 -1.8210148179631402e-08 2.7661272393693256e-09 -1.6767170361204288e-08 -2.3870122621688465e-08 1.1551022390091275e-09 -1.7538462455116612e-08 2.829219018392034e-08 -3.900721165837585e-09</row>
        <row>-5.0523970064837205e-05 1.4198708755545343e-06 6.982990814257881e-08 -5.197015735352015e-07 9.61906030639125e-09 1.8476114923232102e-09 1.2153150659217715e-09 -4.130176009260382e-05 -4.189827939697417e-06 2.1229846916270254e-05 0.000191369143043478 -5.089472933114657e-05 -2.112352370944707e-05 -8.77716394582649e-10 -4.287865595139628e-12 4.544453016483698e-10 -6.601131409347701e-09 3.958972070502758e-09 5.233699725725135e-10 -1.7308152514948915e-10 -3.202470341658716e-09 -1.5829350219745083e-09 -1.2636995228102494e-10</row>
        <row>-2.0017420273535765e-06 -1.0232340267934312e-05 1.015489327242347e-05 1.1383444251360197e-05 -2.5113099019120822e-08 2.3153743029235522e-08 2.8220233269028112e-08 8.428254215650559e-05 -0.0001556810127320316 -0.000247210860655366 -5.089472933114657e-05 0.001006725210804564 -1.5376815739113942e-05 2.147062758810957e-09 4.308260624439215e-09 -4.043928777179696e-08 8.147523108751655e-10 -4.919547817794094e-09 4.736716302303507e-08 -1.9635883365478683e-09 3.053337481422188e-09 -4.5307031078802165e-08 -2.4152529559111183e-09</row>
        <row>-5.552765510009645e-05 -1.4637861304078626e-06 7.783901499533972e-07 -5.957711354049262e-08 3.591640090443919e-09 3.738219201955233e-09 2.9629490519548905e-09 -1.0415516035920873e-05 -3.337205076248413e-05 -0.00011585558531226631 -2.112352370944707e-05 -1.5376815739113942e-05 0.00021183441373223526 -3.7186720334195347e-10 1.0083566132628396e-09 5.449704262784337e-10 1.2529289136670795e-09 6.7095175086009845e-09 -4.291052152280652e-09 -3.3608773815204143e-10 -1.3421103975866108e-09 -5.98474497021552e-09 -2.813624235135903e-10</row>
        <row>9.898370922499706e-10 -1.0485182461786355e-09 9.509042614920949e-11 2.5494019704207705e-10 -0.00029674351859146375 1.9721748445885712e-05 6.099982637449214e-05 -9.475820297036478e-10 -6.723577852271149e-10 -1.3890325087128285e-09 -8.777163945826485e-10 2.147062758810955e-09 -3.7186720334195367e-10 5.196366052731501e-05 -1.8640041364418734e-06 -5.359920416171492e-05 4.129862741893864e-06 2.3916897535664408e-05 5.196365864950329e-05 -1.8640042406495428e-06 1.8151489557271894e-05 -2.578090204420761e-05 -5.7654084387612795e-06</row>
        <row>-5.828678737632002e-10 -1.087511909472115e-10 -1.9262865295780945e-09 1.813704690542068e-10 1.97217483605726e-05 -0.0002857360332672183 7.796970433051906e-06 1.8415423803931694e-09 -3.227664067746265e-08 -6.9769927537867985e-09 -4.28786559514022e-12 4.308260624439224e-09 1.0083566132628404e-09 -1.8640041364418732e-06 0.00024225847926569394 0.00021451514763179918 -1.8640052957135784e-06 -0.00021525208350276127 -0.0002171160851758256 3.0894882469381993e-06 -7.369270210913168e-07 5.0923279997248355e-05 -7.369318379075473e-07</row>
        <row>9.056437998166145e-10 4.503684955604366e-11 -6.740720334877083e-11 -2.4112577297711144e-09 6.099983098540133e-05 7.79696618227408e-06 -0.00033251785918202186 -1.1015626904854636e-08 1.082642284104848e-08 -1.8210148179631468e-08 4.5444530164836827e-10 -4.043928777179681e-08 5.449704262784567e-10 -5.359920416171492e-05 0.00021451514763179923 0.00505397647015868 0.0004247387466742816 -0.0031331135765230804 -0.004167305579868839 -2.4653829289596347e-05 -0.0021330512464625266 0.002618163346983424 -1.6405816808859885e-05</row>
        <row>2.118934517964788e-09 -1.3274183098299563e-09 6.917644798069559e-11 2.728477648058928e-10 -0.0002967435189563889 1.9721747997199393e-05 6.099982610099196e-05 -7.332200506510856e-09 1.2569746520941174e-09 2.76612723936932e-09 -6.601131409347699e-09 8.14752310875175e-10 1.2529289136670815e-09 4.129862741893867e-06 -1.864005295713556e-06 0.0004247387466742816 0.00024329885088220015 -0.0002152520739573943 -0.00037854049854873015 -1.8640040802923573e-06 -0.00022101748746184075 0.00021338807233727905 -5.765408196085954e-06</row>
        <row>-2.003957343397855e-09 1.7745954152427683e-10 -1.6781716086813966e-10 -2.527991293565622e-10 -2.6790655211323083e-12 2.2062975253052553e-12 1.9529122738905162e-12 5.345640793853408e-09 -9.31420247448091e-09 -1.676717036120434e-08 3.9589720705027645e-09 -4.919547817794179e-09 6.7095175086009755e-09 2.3916897535664408e-05 -0.00021525208350276135 -0.00313311357652308 -0.00021525207395739425 0.002511274273823438 0.0027026094235726166 2.391689800502921e-05 0.0012436786625848368 -0.0016741828264254918 2.391689742396091e-05</row>
        <row>4.368290449400677e-11 -1.4628872596656047e-09 3.5520339176679935e-10 5.254460055838026e-10 -0.000296743523797163 1.9721752355060545e-05 6.0999830180159646e-05 7.838596248406836e-09 -1.5669343838766154e-08 -2.387012262168837e-08 5.233699725725233e-10 4.736716302303494e-08 -4.291052152280656e-09 5.1963658649503275e-05 -0.0002171160851758256 -0.004167305579868839 -0.00037854049854873004 0.0027026094235726166 0.003759082790565112 2.205289335469919e-05 0.0017521265543260583 -0.002190260126338086 1.8151488359815792e-05</row>
        <row>2.5849066551587147e-10 9.277195065581439e-11 -1.1128782784112912e-09 5.0806862904435296e-11 1.9721748377123404e-05 -0.00028573603127261403 7.79697038865742e-06 -5.2212779258955904e-11 -3.756531675646968e-09 1.1551022390091267e-09 -1.7308152514948917e-10 -1.963588336547869e-09 -3.360877381520415e-10 -1.864004240649543e-06 3.089488246938199e-06 -2.465382928959634e-05 -1.864004080292358e-06 2.391689800502921e-05 2.2052893354699198e-05 5.0923286099718535e-05 -7.369326305987829e-07 3.0894890041768174e-06 -7.369319239346537e-07</row>
        <row>-2.1317873407660397e-10 2.1921975328740372e-10 7.58688010020329e-11 -1.5154761086272153e-09 6.099982433233947e-05 7.796972203313136e-06 -0.00033251785222277635 8.215075756875376e-09 -2.07744982445708e-09 -1.7538462455116728e-08 -3.202470341658709e-09 3.0533374814221626e-09 -1.3421103975866244e-09 1.8151489557271897e-05 -7.369270210913001e-07 -0.0021330512464625266 -0.00022101748746184083 0.0012436786625848368 0.0017521265543260585 -7.369326305987822e-07 0.0012751066671149649 -0.0012444156073231427 3.1427977396447044e-05</row>
        <row>2.172124409686329e-09 3.7489224747022183e-10 -1.6289202928903418e-09 -2.2871795100250243e-10 1.9721751530612383e-05 -0.00028573603477628925 7.796967833618766e-06 -9.130803979477774e-09 6.829337346148323e-09 2.8292190183920367e-08 -1.5829350219745139e-09 -4.530703107880205e-08 -5.9847449702155126e-09 -2.5780902044207613e-05 5.0923279997248443e-05 0.002618163346983424 0.00021338807233727903 -0.0016741828264254925 -0.002190260126338086 3.089489004176816e-06 -0.0012444156073231427 0.0017011892314708647 -2.4653829501911335e-05</row>
        <row>3.471075892460983e-10 2.4492969667824605e-10 5.0280213971754665e-11 -1.2857203035608346e-09 6.0999826307615196e-05 7.79697038629991e-06 -0.0003325178529002036 1.169667702124461e-10 8.565486894594539e-10 -3.900721165837584e-09 -1.2636995228102486e-10 -2.4152529559111195e-09 -2.8136242351359045e-10 -5.7654084387612795e-06 -7.369318379075474e-07 -1.640581680885988e-05 -5.765408196085954e-06 2.391689742396091e-05 1.8151488359815792e-05 -7.369319239346537e-07 3.142797739644704e-05 -2.465382950191134e-05 5.534487750328928e-05</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="26.639846057259803" rms-held-out="28.182834887926692" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="24.808207197165633" rms-held-out="30.556592091667156" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.100877725868557" rms-held-out="4.502191796763932" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="-0.1689383037262857" rms="3.4853516537741136" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.06306551326091281" rms="3.3864750492160507" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.22890389046918924" rms="3.814665514966145" flagged="false"/>
        <position-residual position="S04" samples="500" mean="-0.10296891631631766" rms="3.6546636777858743" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.1050711178064958" rms="3.6410080938933786" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.054898319044049515" rms="3.400807231442834" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.10522885714568603" rms="3.497694828365703" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.08919827767068611" rms="3.5503600286082833" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.0615280350413574" rms="3.7325623503293364" flagged="false"/>
        <position-residual position="S10" samples="500" mean="0.02479791248673635" rms="3.3950656748380723" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.17177444569282407" rms="3.719154535669776" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.08704431496831333" rms="3.524643629186971" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.056092799338856025" rms="3.5590350380598488" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.16733485079523192" rms="3.6389730628696144" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.22860472015681843" rms="3.4889792372666797" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.1428229218078414" rms="3.62788290701254" flagged="false"/>
        <position-residual position="S17" samples="500" mean="-0.01788446586961534" rms="3.5822785841025055" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.059416007930060744" rms="3.4938703842584578" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.4211869132601649" rms="3.409117542106993" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.06151260478844378" rms="3.462367369380074" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.07868026319907528" rms="3.588062232433696" flagged="false"/>
        <position-residual position="S22" samples="500" mean="-0.485283225804217" rms="3.554419757041503" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.1679827770549629" rms="3.6840491600122687" flagged="false"/>
        <position-residual position="S24" samples="500" mean="-0.03337982260448413" rms="3.4011424863650026" flagged="false"/>
        <position-residual position="D001" samples="900" mean="1.166862661135383" rms="3.7987952269391783" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-1.0581863877159776" rms="3.653348930027385" flagged="false"/>
        <position-residual position="D003" samples="300" mean="3.0126376254484057" rms="4.397557711307839" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-3.3522757975151762" rms="4.808412411998023" flagged="false"/>
        <position-residual position="D005" samples="150" mean="4.321733220363967" rms="5.474507755811073" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-4.471515980316326" rms="5.846632946383257" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-1.8302244992228225" rms="3.615313114992548" flagged="false"/>
        <position-residual position="D008" samples="90" mean="1.787259508157149" rms="3.7979080662987927" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.8874950843892293" rms="3.5955760854941414" flagged="false"/>
        <position-residual position="D010" samples="900" mean="1.183818049437832" rms="3.82500641368243" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-3.115932694345247" rms="4.732973591752295" flagged="false"/>
        <position-residual position="D012" samples="300" mean="2.921106316789519" rms="4.642608927044764" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-3.878519559279084" rms="5.375609568782123" flagged="false"/>
        <position-residual position="D014" samples="150" mean="3.938980817911215" rms="5.3652849157710625" flagged="false"/>
        <position-residual position="D015" samples="90" mean="1.8563881708541885" rms="4.084245253229353" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.6651216533500701" rms="3.504415212274625" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-0.7207227385621948" rms="3.585340317165192" flagged="false"/>
        <position-residual position="D018" samples="900" mean="0.5979550837207412" rms="3.5535483303761395" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.432682527236679" rms="4.186104874882016" flagged="false"/>
        <position-residual position="D020" samples="300" mean="1.8524115528631881" rms="4.101513790452848" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-4.829512655384974" rms="6.030363637856871" flagged="false"/>
        <position-residual position="D022" samples="150" mean="5.188501310924337" rms="6.263583497182357" flagged="false"/>
        <position-residual position="D023" samples="90" mean="-10.097449876737898" rms="10.704934192491175" flagged="true"/>
        <position-residual position="D024" samples="90" mean="9.840856420465371" rms="10.432318098153727" flagged="true"/>
        <position-residual position="D025" samples="900" mean="-1.391219562219165" rms="3.764570406412154" flagged="false"/>
        <position-residual position="D026" samples="900" mean="1.3456631333061537" rms="3.832426857500932" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.87784536638204" rms="5.023283529969901" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.833742106942857" rms="5.2162751992905" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-7.074982309835974" rms="7.74287097164059" flagged="false"/>
        <position-residual position="D030" samples="150" mean="6.920366830704211" rms="7.702605567864233" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-9.100144502110169" rms="9.763587227106553" flagged="false"/>
        <position-residual position="D032" samples="90" mean="9.08382104543574" rms="9.954126186846862" flagged="false"/>
        <position-residual position="D033" samples="900" mean="-1.0706390694831498" rms="3.562895670483898" flagged="false"/>
        <position-residual position="D034" samples="900" mean="1.12376429035794" rms="3.694755135635948" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.555257609288674" rms="4.324382603476013" flagged="false"/>
        <position-residual position="D036" samples="300" mean="2.5672889896086417" rms="4.281733057527895" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-5.992804192472249" rms="6.835539431012354" flagged="false"/>
        <position-residual position="D038" samples="150" mean="5.582810526597314" rms="6.743256173368068" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.022426973329857" rms="10.59986298863827" flagged="true"/>
        <position-residual position="D040" samples="90" mean="9.474793694447726" rms="10.100954314481767" flagged="true"/>
        <position-residual position="D041" samples="900" mean="-1.2874909654492512" rms="3.7770760161460286" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.2061836145876441" rms="3.6050864213814715" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-2.6800745083019137" rms="4.475781324575585" flagged="false"/>
        <position-residual position="D044" samples="300" mean="3.151612712419592" rms="4.768187461641068" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-6.053355483803898" rms="6.976584752860767" flagged="false"/>
        <position-residual position="D046" samples="150" mean="5.89949743647594" rms="7.136522203429199" flagged="false"/>
        <position-residual position="D047" samples="90" mean="-9.397326169535518" rms="10.083188011205316" flagged="true"/>
        <position-residual position="D048" samples="90" mean="9.897343672113493" rms="10.476659819332305" flagged="true"/>
        <position-residual position="D049" samples="900" mean="-0.3200805272208527" rms="3.5892804805901526" flagged="false"/>
        <position-residual position="D050" samples="900" mean="0.7675312374776695" rms="3.7083868612722197" flagged="false"/>
        <position-residual position="D051" samples="300" mean="-1.7882369928702246" rms="3.881465609938755" flagged="false"/>
        <position-residual position="D052" samples="300" mean="1.9031439022219274" rms="4.2504118757553115" flagged="false"/>
        <position-residual position="D053" samples="150" mean="-1.6037281743483618" rms="3.959562996487744" flagged="false"/>
        <position-residual position="D054" samples="150" mean="1.7658830893342383" rms="3.9988784670424913" flagged="false"/>
        <position-residual position="D055" samples="90" mean="0.8533959655323997" rms="3.7305446336416233" flagged="false"/>
        <position-residual position="D056" samples="90" mean="-0.7027025681454688" rms="3.587921099051615" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.0575834784685867" rms="3.7179574546453265" flagged="false"/>
        <position-residual position="D058" samples="900" mean="1.0654827353428118" rms="3.6958943409245353" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.7225298800040036" rms="4.509053011380872" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.143223764607683" rms="4.83707771653455" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-3.7157305697910488" rms="5.056046830690853" flagged="false"/>
        <position-residual position="D062" samples="150" mean="3.9533563233562745" rms="5.336574361784148" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.4005744918249547" rms="4.217424989102509" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.9094806043431163" rms="4.091734371387943" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.0953754705551546" rms="3.421676747521761" flagged="false"/>
        <position-residual position="D066" samples="900" mean="-0.07092139410087839" rms="3.571220451091621" flagged="false"/>
        <position-residual position="D067" samples="300" mean="0.6784052513539791" rms="3.7653895096665293" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.09833791450364515" rms="3.458506365614369" flagged="false"/>
        <position-residual position="D069" samples="150" mean="0.4238937555346638" rms="3.756853535908178" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.84855715429876" rms="3.730108556309004" flagged="false"/>
        <position-residual position="D071" samples="90" mean="-0.30295716295950115" rms="3.688763063817932" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.20705845206975937" rms="3.4451695294177673" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.8767028677248163" rms="3.6455602359890276" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.714499885449186" rms="3.5821765696810504" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.8340481921331957" rms="4.039691177632222" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.8183071358362213" rms="4.0669544065729095" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.2053010461386293" rms="3.984969887565537" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.5534523227252066" rms="4.152297684128268" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.1998901766492054" rms="3.810422001058678" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8578212701249868" rms="3.382437317104759" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.1924010163929779" rms="3.6370330032327036" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.44648433569818735" rms="3.641788213910399" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.5093298914143816" rms="3.4990147438343113" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.2426275679608807" rms="3.4224329646414846" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.4211932953912765" rms="3.536306158796006" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.2510060945060104" rms="3.2604448287642884" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.07424562866799533" rms="3.6637201909185335" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.24182908283546567" rms="3.541626087814233" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.6883172476955224" rms="3.7819394166998306" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.4380302331992425" rms="3.643164164131272" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.651980897586327" rms="3.924111774139616" flagged="false"/>
        <position-residual position="D092" samples="300" mean="1.7998892305768095" rms="4.0088625134071085" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.1711297500878572" rms="4.215625584892054" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.2600307145621628" rms="4.1415942535769865" flagged="false"/>
        <position-residual position="D095" samples="90" mean="1.1713401281740516" rms="3.4557925091758537" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.7457652713637799" rms="4.032535814252996" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-1.2766229396729614" rms="3.8462061485940358" flagged="false"/>
        <position-residual position="D098" samples="900" mean="1.1855138708378945" rms="3.6656051210246905" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-3.3798903604474617" rms="4.664575200769771" flagged="false"/>
        <position-residual position="D100" samples="300" mean="3.644530599922291" rms="5.232684844695224" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-4.49172608362278" rms="5.691198273632" flagged="false"/>
        <position-residual position="D102" samples="150" mean="5.0020202387240715" rms="6.228193937416862" flagged="false"/>
        <position-residual position="D103" samples="90" mean="1.835437549452763" rms="3.910795392484366" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-2.239148927095812" rms="3.8504930818839314" flagged="false"/>
      </residuals>
      <flagged-positions>
        <item>D023</item>
        <item>D024</item>
        <item>D039</item>
        <item>D040</item>
        <item>D047</item>
        <item>D048</item>
      </flagged-positions>
      <parameters>
        <physical-parameter name="mu" value="-4.458478751873268e-07" sigma="4.3369609317628496e-08" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.9999130792001986e-06" sigma="2.110206915248997e-13" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="1.570679834568205" sigma="1.346668618751225e-07" unit="rad" nominal="1.5707963267948966" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554025762036964" sigma="1.2448088490493937e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-2.0534770858086675e-08" sigma="6.837664153620955e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="4.427784933110931e-09" sigma="7.029793892204497e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.0491415874353824e-08" sigma="6.996614653632537e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G3" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="3.141592653589793" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="4.003169553794506" noise-sigma="3.5243054967274707" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417">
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
      <coefficients>-0.2716365943188652 0.002912488680197751 -0.008352062000576158 -0.0003187715777351756 288622.3276572578 408268.84631724714 -33.77716123541274 1.9027009866306317 5.3977606328275725 -0.015830459295332604 3.8325281023462208 -0.04724873103461939 -0.014241511382377295 -2.6175192307909336 -11.056639824972352 -0.6186213697092937 -16.98064963735015 0.7279394435622911 0.31254776185624095 -7.904660768801016 0.07019179689479539 -0.8133817506583008 0.11018904859553823</coefficients>
      <covariance>
        <row>0.00044792058602085585 2.3530403753805817e-05 7.044305589770851e-06 1.1052352740286638e-05 -4.464012549061057e-09 -9.550902071041434e-10 -9.094037852927654e-10 -4.949332607397758e-05 1.9891769318673226e-05 4.062472401962813e-05 -4.812266975924283e-05 -1.9066033489037886e-06 -5.288853994367291e-05 9.427921725997879e-10 -5.551653634182577e-10 8.626004140639019e-10 2.018225921649145e-09 -1.908713375536184e-09 4.1606745954286e-11 2.462051362255169e-10 -2.030467876237135e-10 2.068887807295915e-09 3.3061027996772715e-10</row>
        <row>2.3530403753805817e-05 1.1804584555506552e-05 -1.4812440814309754e-07 -8.194114068220171e-07 1.3331128605589948e-08 -9.695969521198812e-10 -2.660180638976129e-09 1.5158111932657932e-06 4.764498937354578e-06 1.0675374120985028e-05 1.3523873353062478e-06 -9.74601819584052e-06 -1.3942153884855147e-06 -9.986843320634355e-10 -1.035824706799767e-10 4.289634079430173e-11 -1.2643288497389198e-09 1.6902525477392801e-10 -1.3933592392195238e-09 8.836269079016036e-11 2.0880068962542616e-10 3.5707439057457496e-10 2.332886923247117e-10</row>
        <row>7.044305589770851e-06 -1.4812440814309762e-07 1.0797950338403656e-05 -1.1379773392592328e-07 -9.929612788844834e-10 1.3743951350006373e-08 -5.333488858496109e-10 -5.691994246875714e-07 1.9230956359538156e-05 -4.654841094178764e-06 6.651103633683527e-08 9.672252096620068e-06 7.413948682572818e-07 9.057097391538528e-11 -1.8347340956303611e-09 -6.420347771531592e-11 6.58886337914546e-11 -1.598411566238303e-10 3.3832130565790317e-10 -1.0599854644339063e-09 7.226291304830493e-11 -1.5515010641146371e-09 4.7890498891550495e-11</row>
        <row>1.1052352740286638e-05 -8.194114068220171e-07 -1.137977339259233e-07 1.1957172003532734e-05 -2.7610609843437977e-09 -5.386561657392667e-10 1.5757258393152258e-08 -1.678348395684021e-06 -3.086842301054776e-06 2.020015727424901e-05 -4.95001227427276e-07 1.0842412576208207e-05 -5.6745535959245514e-08 2.4282341421048625e-10 1.7275030396807563e-10 -2.296655612876187e-09 2.59879872136961e-10 -2.407841070651852e-10 5.004726384441572e-10 4.8392117284442585e-11 -1.4434486484316366e-09 -2.1784745755291112e-10 -1.2246126638823317e-09</row>
        <row>-4.464012549061057e-09 1.3331128605589948e-08 -9.92961278884483e-10 -2.7610609843437973e-09 0.0029904187464022394 -0.00019874498508551464 -0.0006147228593702839 9.904228979627487e-09 7.89154061618312e-09 1.6498174212502672e-08 9.161886168578522e-09 -2.391952511208918e-08 3.420936829482835e-09 -0.00028263990992883503 1.8784414253527492e-05 5.810063457232308e-05 -0.00028263991027641615 -2.55173478674084e-12 -0.00028263991488711756 1.8784414269291663e-05 5.810062823546771e-05 1.878441727290145e-05 5.8100630116862465e-05</row>
        <row>-9.550902071041434e-10 -9.695969521198814e-10 1.3743951350006378e-08 -5.386561657392666e-10 -0.0001987449850855148 0.0028794913153902934 -7.857359930023559e-05 3.9286036171852886e-10 4.236032603714808e-08 -1.2730692041288802e-08 1.759798320962334e-09 2.2053293279534385e-08 3.560549337522285e-09 1.878441433478585e-05 -0.0002721555877257579 7.426392427832287e-06 1.8784413907424667e-05 2.101436582766071e-12 1.8784418058165666e-05 -0.00027215558582595307 7.426398162704455e-06 -0.0002721555891631059 7.426396432049969e-06</row>
        <row>-9.094037852927654e-10 -2.6601806389761305e-09 -5.33348885849611e-10 1.5757258393152264e-08 -0.0006147228593702843 -7.857359930023561e-05 0.003350932906100788 -1.57181082886984e-09 -9.354793882180528e-09 4.404038407359021e-08 1.1575536422758018e-09 2.6878983666395948e-08 2.8221261820420695e-09 5.8100630180560915e-05 7.426396476579953e-06 -0.0003167139697441042 5.8100629920059544e-05 1.8600951231555005e-12 5.810063380535418e-05 7.426396434295445e-06 -0.0003167139631156163 7.426394000692069e-06 -0.00031671396376084727</row>
        <row>-4.949332607397758e-05 1.5158111932657937e-06 -5.691994246875717e-07 -1.67834839568402e-06 9.904228979627487e-09 3.928603617185293e-10 -1.5718108288698407e-09 0.00019812324964426715 -4.477299347794024e-05 -0.00012489126015985608 -3.933877244526176e-05 8.027676640339344e-05 -9.92048799659847e-06 -9.025454062042858e-10 1.754017661430501e-09 -1.049207683111748e-08 -6.983716108028931e-09 5.091573489652966e-09 7.466043902607916e-09 -4.97312133283774e-11 7.82463011493254e-09 -8.69683565992361e-09 1.1140758037255265e-10</row>
        <row>1.9891769318673226e-05 4.764498937354577e-06 1.923095635953816e-05 -3.086842301054776e-06 7.89154061618312e-09 4.2360326037148054e-08 -9.354793882180522e-09 -4.477299347794024e-05 0.0006742849855555671 0.00019226257321024333 -3.9906940414888655e-06 -0.00014828181462925132 -3.17859458781802e-05 -6.404020035840115e-10 -3.0742598379858394e-08 1.0311865247032408e-08 1.1972332340637391e-09 -8.871517601941494e-09 -1.4924612177730725e-08 -3.577991457031328e-09 -1.978712910237456e-09 6.5047529986541036e-09 8.158386932513975e-10</row>
        <row>4.062472401962813e-05 1.0675374120985028e-05 -4.6548410941787655e-06 2.0200157274249006e-05 1.6498174212502662e-08 -1.2730692041288807e-08 4.404038407359022e-08 -0.0001248912601598561 0.00019226257321024333 0.001098625780053746 2.0220835988935364e-05 -0.00023546143727323313 -0.00011034920780356812 -1.3230146525670769e-09 -6.645390648681085e-09 -1.7344657317916622e-08 2.6346589050977616e-09 -1.5970261265172373e-08 -2.273562482445523e-08 1.1002026070925179e-09 -1.6704895433382554e-08 2.6947520617229567e-08 -3.71532791753299e-09</row>
        <row>-4.812266975924283e-05 1.3523873353062478e-06 6.651103633683561e-08 -4.950012274272758e-07 9.161886168578522e-09 1.7597983209623324e-09 1.1575536422758008e-09 -3.933877244526176e-05 -3.990694041488864e-06 2.0220835988935364e-05 0.00018227376156253105 -4.8475807600744355e-05 -2.011956610529143e-05 -8.360003409187789e-10 -4.084072168955126e-12 4.328464518286951e-10 -6.28739322032191e-09 3.770810276595074e-09 4.984952750088721e-10 -1.6485531650632738e-10 -3.0502635178439336e-09 -1.50770137847568e-09 -1.203638485516277e-10</row>
        <row>-1.9066033489037886e-06 -9.74601819584052e-06 9.672252096620068e-06 1.0842412576208209e-05 -2.3919525112089196e-08 2.2053293279534402e-08 2.6878983666395955e-08 8.027676640339345e-05 -0.00014828181462925134 -0.00023546143727323313 -4.8475807600744355e-05 0.0009588776336396607 -1.4645987336555356e-05 2.0450172851031956e-09 4.1034978644904245e-09 -3.851729165866851e-08 7.760288105133069e-10 -4.685731835734585e-09 4.5115899258600346e-08 -1.870263024491769e-09 2.9082186354998904e-09 -4.3153681145384727e-08 -2.3004609541409824e-09</row>
        <row>-5.288853994367291e-05 -1.3942153884855147e-06 7.413948682572819e-07 -5.674553595924506e-08 3.420936829482833e-09 3.5605493375222864e-09 2.8221261820420695e-09 -9.920487996598473e-06 -3.178594587818019e-05 -0.0001103492078035681 -2.011956610529143e-05 -1.4645987336555356e-05 0.00020176636005834862 -3.541931205673888e-10 9.604314988969487e-10 5.190691036095513e-10 1.1933797812569424e-09 6.390627951364717e-09 -4.087107275594007e-09 -3.201141797144258e-10 -1.2783226528046725e-09 -5.7003023599566566e-09 -2.6798984664168334e-10</row>
        <row>9.427921725997879e-10 -9.986843320634355e-10 9.057097391538528e-11 2.428234142104862e-10 -0.00028263990992883503 1.878441433478584e-05 5.8100630180560895e-05 -9.025454062042858e-10 -6.404020035840116e-10 -1.3230146525670777e-09 -8.360003409187785e-10 2.045017285103194e-09 -3.54193120567389e-10 4.949393469729979e-05 -1.7754118564463982e-06 -5.105174430913462e-05 3.933578866112803e-06 2.278017662304494e-05 4.949393290873659e-05 -1.7754119557012916e-06 1.7288786619143023e-05 -2.4555588833907457e-05 -5.491390442390303e-06</row>
        <row>-5.551653634182577e-10 -1.0358247067997663e-10 -1.8347340956303622e-09 1.727503039680753e-10 1.8784414253527486e-05 -0.00027215558772575787 7.426396476579941e-06 1.7540176614305016e-09 -3.074259837985841e-08 -6.645390648681087e-09 -4.084072168955689e-12 4.103497864490433e-09 9.604314988969495e-10 -1.775411856446398e-06 0.00023074443237771183 0.00020431968419332003 -1.7754129606203053e-06 -0.00020502159501914268 -0.00020679700452929078 2.942651229538687e-06 -7.019023965680176e-07 4.850300131245109e-05 -7.019069844508869e-07</row>
        <row>8.626004140639019e-10 4.2896340794298466e-11 -6.420347771531516e-11 -2.2966556128761888e-09 5.810063457232306e-05 7.426392427832836e-06 -0.00031671396974410364 -1.0492076831117446e-08 1.031186524703239e-08 -1.7344657317916685e-08 4.3284645182869364e-10 -3.8517291658668374e-08 5.190691036095733e-10 -5.105174430913462e-05 0.0002043196841933201 0.004813771370941722 0.0004045517882686405 -0.002984203137000774 -0.003969242123066012 -2.3482083527511405e-05 -0.0020316717110973174 0.0024937274319684474 -1.5626082103410475e-05</row>
        <row>2.018225921649145e-09 -1.2643288497389203e-09 6.588863379145421e-11 2.5987987213696096e-10 -0.00028263991027641604 1.8784413907424656e-05 5.810062992005962e-05 -6.983716108028927e-09 1.1972332340637346e-09 2.6346589050977563e-09 -6.2873932203219085e-09 7.760288105133159e-10 1.1933797812569443e-09 3.933578866112806e-06 -1.775412960620284e-06 0.0004045517882686405 0.00023173535727264325 -0.00020502158592744738 -0.0003605492477883799 -1.7754118029655532e-06 -0.00021051298119476123 0.00020324617646773176 -5.491390211248837e-06</row>
        <row>-1.908713375536184e-09 1.6902525477392786e-10 -1.5984115662382744e-10 -2.4078410706518477e-10 -2.5517350511326895e-12 2.101436745066712e-12 1.8600943731183827e-12 5.091573489652947e-09 -8.87151760194147e-09 -1.5970261265172423e-08 3.77081027659508e-09 -4.685731835734666e-09 6.390627951364709e-09 2.278017662304494e-05 -0.00020502159501914274 -0.0029842031370007735 -0.00020502158592744732 0.0023919185764499965 0.002574159960349539 2.2780177070101798e-05 0.001184569175569195 -0.0015946123625930324 2.278017651665048e-05</row>
        <row>4.1606745954286e-11 -1.3933592392195247e-09 3.3832130565790513e-10 5.004726384441553e-10 -0.0002826399148871181 1.878441805816564e-05 5.810063380535286e-05 7.466043902607902e-09 -1.4924612177730682e-08 -2.2735624824455137e-08 4.984952750088815e-10 4.511589925860022e-08 -4.087107275594011e-09 4.949393290873658e-05 -0.00020679700452929078 -0.003969242123066012 -0.0003605492477883798 0.002574159960349539 0.0035804213227082775 2.1004764724191304e-05 0.0016688515855351285 -0.0020861615706632775 1.7288785478599543e-05</row>
        <row>2.462051362255169e-10 8.836269079016033e-11 -1.0599854644339067e-09 4.839211728444251e-11 1.8784414269291663e-05 -0.00027215558582595307 7.426396434295433e-06 -4.973121332837751e-11 -3.5779914570313293e-09 1.100202607092517e-09 -1.648553165063274e-10 -1.8702630244917697e-09 -3.2011417971442587e-10 -1.7754119557012919e-06 2.9426512295386865e-06 -2.3482083527511398e-05 -1.7754118029655538e-06 2.2780177070101798e-05 2.1004764724191307e-05 4.850300712488342e-05 -7.019077394671396e-07 2.9426519507873122e-06 -7.01907066389302e-07</row>
        <row>-2.030467876237135e-10 2.0880068962542658e-10 7.226291304830589e-11 -1.4434486484316397e-09 5.8100628235467543e-05 7.426398162704298e-06 -0.00031671396311561676 7.824630114932544e-09 -1.978712910237474e-09 -1.6704895433382663e-08 -3.050263517843927e-09 2.9082186354998664e-09 -1.2783226528046855e-09 1.7288786619143027e-05 -7.019023965680016e-07 -0.0020316717110973174 -0.0002105129811947613 0.001184569175569195 0.0016688515855351287 -7.019077394671389e-07 0.0012145034717310856 -0.0011852710948409147 2.9934270317817757e-05</row>
        <row>2.068887807295915e-09 3.570743905745751e-10 -1.5515010641146377e-09 -2.1784745755290975e-10 1.87844172729018e-05 -0.00027215558916310583 7.426394000692506e-06 -8.696835659923608e-09 6.504752998654096e-09 2.6947520617229593e-08 -1.5077013784756854e-09 -4.315368114538462e-08 -5.700302359956649e-09 -2.455558883390746e-05 4.850300131245117e-05 0.0024937274319684474 0.00020324617646773173 -0.0015946123625930329 -0.0020861615706632775 2.942651950787311e-06 -0.0011852710948409147 0.0016203352087928666 -2.34820837297355e-05</row>
        <row>3.3061027996772715e-10 2.332886923247117e-10 4.78904988915505e-11 -1.224612663882332e-09 5.810063011686248e-05 7.42639643204997e-06 -0.00031671396376084727 1.1140758037255246e-10 8.15838693251398e-10 -3.7153279175329893e-09 -1.2036384855162763e-10 -2.3004609541409836e-09 -2.679898466416835e-10 -5.491390442390303e-06 -7.01906984450887e-07 -1.562608210341047e-05 -5.491390211248837e-06 2.278017651665048e-05 1.7288785478599543e-05 -7.01907066389302e-07 2.9934270317817753e-05 -2.3482083729735503e-05 5.271444938983774e-05</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="35.19476935218137" rms-held-out="37.27294267340909" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="34.34005596856863" rms-held-out="41.72296275451313" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="4.002238287503502" rms-held-out="4.373365168475833" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.21544784459280208" rms="3.586791570992059" flagged="false"/>
        <position-residual position="S02" samples="500" mean="-0.10295662560604768" rms="3.5652624120471383" flagged="false"/>
        <position-residual position="S03" samples="500" mean="0.1386758014855367" rms="3.5632270455189383" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.07108025873341112" rms="3.3639257428162135" flagged="false"/>
        <position-residual position="S05" samples="500" mean="0.03782533034359048" rms="3.661833796831255" flagged="false"/>
        <position-residual position="S06" samples="500" mean="-0.03780707012658224" rms="3.473608120463727" flagged="false"/>
        <position-residual position="S07" samples="500" mean="0.2085973732942179" rms="3.3509934145183338" flagged="false"/>
        <position-residual position="S08" samples="500" mean="0.19622976080640342" rms="3.328858981547001" flagged="false"/>
        <position-residual position="S09" samples="500" mean="0.1126083592534819" rms="3.4413050783930474" flagged="false"/>
        <position-residual position="S10" samples="500" mean="0.037812726626999194" rms="3.6130084143681374" flagged="false"/>
        <position-residual position="S11" samples="500" mean="-0.022210869190459448" rms="3.709976997598529" flagged="false"/>
        <position-residual position="S12" samples="500" mean="-0.021415230110516603" rms="3.395298898783534" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.19251600313501172" rms="3.586789987086375" flagged="false"/>
        <position-residual position="S14" samples="500" mean="-0.0665395660274335" rms="3.4795694437454627" flagged="false"/>
        <position-residual position="S15" samples="500" mean="0.020664821827526936" rms="3.3642870024510647" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.021311608822429662" rms="3.4374697358188606" flagged="false"/>
        <position-residual position="S17" samples="500" mean="-0.09804662852858392" rms="3.653583055216594" flagged="false"/>
        <position-residual position="S18" samples="500" mean="0.2515253386853402" rms="3.5814115926546015" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.00686583019612641" rms="3.575149107327452" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.15756219609087196" rms="3.3215764097243055" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.18186098739191614" rms="3.5785848346427596" flagged="false"/>
        <position-residual position="S22" samples="500" mean="0.01974783738311814" rms="3.8249645720034207" flagged="false"/>
        <position-residual position="S23" samples="500" mean="-0.014680189216086603" rms="3.7559392311318653" flagged="false"/>
        <position-residual position="S24" samples="500" mean="0.0617109795100923" rms="3.481385391620996" flagged="false"/>
        <position-residual position="D001" samples="900" mean="0.5566165844502393" rms="3.6446819590514394" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.529387616639724" rms="3.528473908716611" flagged="false"/>
        <position-residual position="D003" samples="300" mean="1.7336272980901413" rms="4.213336771828108" flagged="false"/>
        <position-residual position="D004" samples="300" mean="-1.3815557091729715" rms="3.807224545396126" flagged="false"/>
        <position-residual position="D005" samples="150" mean="2.0952574993716553" rms="4.242046326039646" flagged="false"/>
        <position-residual position="D006" samples="150" mean="-2.3593420650577173" rms="3.9345677002114576" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.662677907384932" rms="3.5584706396310457" flagged="false"/>
        <position-residual position="D008" samples="90" mean="0.8106676444876939" rms="3.565775662826496" flagged="false"/>
        <position-residual position="D009" samples="900" mean="-0.4860691413632594" rms="3.7096110637751623" flagged="false"/>
        <position-residual position="D010" samples="900" mean="0.45025534824526403" rms="3.488630778839491" flagged="false"/>
        <position-residual position="D011" samples="300" mean="-1.3772581250523217" rms="3.7619557523898126" flagged="false"/>
        <position-residual position="D012" samples="300" mean="1.3522190810763277" rms="4.00927884088388" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-1.5786394468741491" rms="3.726188728535677" flagged="false"/>
        <position-residual position="D014" samples="150" mean="1.8912151817930862" rms="3.623968180861571" flagged="false"/>
        <position-residual position="D015" samples="90" mean="0.7033470860915259" rms="3.626819150299327" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-1.2223511363845319" rms="3.871636343005267" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.3080398979072925" rms="3.723527259887021" flagged="false"/>
        <position-residual position="D018" samples="900" mean="1.2805996678653173" rms="3.722051006908988" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-4.007755499565974" rms="5.394156320166584" flagged="false"/>
        <position-residual position="D020" samples="300" mean="3.79028014279902" rms="5.284264509485062" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-6.785227294429205" rms="7.646959692730954" flagged="true"/>
        <position-residual position="D022" samples="150" mean="6.82680005102884" rms="7.686485018954006" flagged="true"/>
        <position-residual position="D023" samples="90" mean="-9.284269548254088" rms="9.756949019065734" flagged="true"/>
        <position-residual position="D024" samples="90" mean="8.9477835141588" rms="9.548398131348348" flagged="true"/>
        <position-residual position="D025" samples="900" mean="-0.6851955957827158" rms="3.5191437297513306" flagged="false"/>
        <position-residual position="D026" samples="900" mean="0.5068099817144684" rms="3.7374630506792093" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-2.2889471080852672" rms="4.321930928794849" flagged="false"/>
        <position-residual position="D028" samples="300" mean="2.2249526793602854" rms="4.040442608574856" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-4.2894671788671985" rms="5.481154282374281" flagged="false"/>
        <position-residual position="D030" samples="150" mean="5.095709668588825" rms="6.150597707249301" flagged="false"/>
        <position-residual position="D031" samples="90" mean="-10.216513198800385" rms="10.855238625803109" flagged="true"/>
        <position-residual position="D032" samples="90" mean="9.846774060511962" rms="10.689858124018972" flagged="true"/>
        <position-residual position="D033" samples="900" mean="-0.6430670037806578" rms="3.5492853990534723" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.5065091446652552" rms="3.608824676186899" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-2.0423704898574258" rms="4.049557757729307" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.5813161202800146" rms="3.8717527080447374" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-4.5566604625290665" rms="6.048102987799701" flagged="false"/>
        <position-residual position="D038" samples="150" mean="4.6158470368091" rms="5.898947029856501" flagged="false"/>
        <position-residual position="D039" samples="90" mean="-10.36048009037195" rms="11.076100348933407" flagged="true"/>
        <position-residual position="D040" samples="90" mean="9.881472358733589" rms="10.534534998367484" flagged="true"/>
        <position-residual position="D041" samples="900" mean="-1.2501880485416024" rms="3.624994396880678" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.436900072413879" rms="3.7304500947945476" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-3.953117605512137" rms="5.045815183063204" flagged="false"/>
        <position-residual position="D044" samples="300" mean="4.209855259221296" rms="5.373818551183747" flagged="false"/>
        <position-residual position="D045" samples="150" mean="-7.381785314664157" rms="8.099072744805405" flagged="true"/>
        <position-residual position="D046" samples="150" mean="7.605692802406104" rms="8.301314111555167" flagged="true"/>
        <position-residual position="D047" samples="90" mean="-8.96028885923566" rms="9.79950951037014" flagged="true"/>
        <position-residual position="D048" samples="90" mean="8.764401385672826" rms="9.459297990055923" flagged="true"/>
        <position-residual position="D049" samples="900" mean="0.40058095843414776" rms="3.519920044186137" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.44234117720043287" rms="3.5293348612213946" flagged="false"/>
        <position-residual position="D051" samples="300" mean="1.1882035070448183" rms="3.508127871017917" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-1.0795479285297915" rms="4.077425051499053" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.071230354369618" rms="3.6223886310304296" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-0.8657547932816669" rms="3.989448265842581" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.6660888036713004" rms="3.425125656142408" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.24377963179722428" rms="3.6379311271716976" flagged="false"/>
        <position-residual position="D057" samples="900" mean="-1.3303930947695335" rms="3.7575538612946033" flagged="false"/>
        <position-residual position="D058" samples="900" mean="0.926426731301035" rms="3.651000463261654" flagged="false"/>
        <position-residual position="D059" samples="300" mean="-2.7306936196546303" rms="4.4188299938686315" flagged="false"/>
        <position-residual position="D060" samples="300" mean="3.1400727972213645" rms="4.564291762106095" flagged="false"/>
        <position-residual position="D061" samples="150" mean="-3.862925477704266" rms="5.077860700889316" flagged="false"/>
        <position-residual position="D062" samples="150" mean="3.9423458573874086" rms="5.096748837890878" flagged="false"/>
        <position-residual position="D063" samples="90" mean="1.6357181734056212" rms="3.99845565577404" flagged="false"/>
        <position-residual position="D064" samples="90" mean="-1.7250890197465196" rms="4.181843885477457" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.13014181786275003" rms="3.6014275955716695" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.24278430687263608" rms="3.6102410561866978" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.1735617725062184" rms="3.697904754702276" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.42782827155315317" rms="3.4020934342109324" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.4153306636144407" rms="3.8239302932540835" flagged="false"/>
        <position-residual position="D070" samples="150" mean="-0.09992180328117684" rms="3.9480795944125915" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.34009571315255016" rms="3.6679704730979465" flagged="false"/>
        <position-residual position="D072" samples="90" mean="0.1687550120986998" rms="2.664503347699569" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-1.0575601889722748" rms="3.614440871393572" flagged="false"/>
        <position-residual position="D074" samples="900" mean="1.0617731237143744" rms="3.758173319809276" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-2.5608448683051392" rms="4.290437642466014" flagged="false"/>
        <position-residual position="D076" samples="300" mean="2.1346502146334387" rms="4.130311995263761" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-3.3614513280335814" rms="4.718993758164868" flagged="false"/>
        <position-residual position="D078" samples="150" mean="3.612631064141169" rms="4.883067723369165" flagged="false"/>
        <position-residual position="D079" samples="90" mean="1.670066702994518" rms="3.692483368703308" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-1.2843698951182887" rms="3.7154760036384467" flagged="false"/>
        <position-residual position="D081" samples="900" mean="0.15445370736415498" rms="3.492623779571638" flagged="false"/>
        <position-residual position="D082" samples="900" mean="-0.2658753640134819" rms="3.5251225519946257" flagged="false"/>
        <position-residual position="D083" samples="300" mean="0.49697375821415335" rms="3.365278750335177" flagged="false"/>
        <position-residual position="D084" samples="300" mean="-0.17696350143523887" rms="3.542354273503593" flagged="false"/>
        <position-residual position="D085" samples="150" mean="0.5856901443330571" rms="3.4112832652099647" flagged="false"/>
        <position-residual position="D086" samples="150" mean="-0.511263846186921" rms="3.500113725619794" flagged="false"/>
        <position-residual position="D087" samples="90" mean="-0.2858191574923694" rms="3.5008802545165163" flagged="false"/>
        <position-residual position="D088" samples="90" mean="0.17392298602499068" rms="3.7772428493448458" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.5150598268737667" rms="3.602944395545929" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.6350936093404016" rms="3.5953539872212605" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.699625903449487" rms="3.719937499886015" flagged="false"/>
        <position-residual position="D092" samples="300" mean="1.9647948139318032" rms="3.9096648006030907" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-2.1261204464535695" rms="3.7589904935588048" flagged="false"/>
        <position-residual position="D094" samples="150" mean="2.4669537474692333" rms="4.126497766990593" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.8950343296746723" rms="3.3514338587525634" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-1.0997866700927261" rms="3.6022163757267887" flagged="false"/>
        <position-residual position="D097" samples="900" mean="-0.6191081403812859" rms="3.617529199004358" flagged="false"/>
        <position-residual position="D098" samples="900" mean="0.28330048092175275" rms="3.620492048890248" flagged="false"/>
        <position-residual position="D099" samples="300" mean="-0.9931422835215926" rms="3.9253581064268723" flagged="false"/>
        <position-residual position="D100" samples="300" mean="0.9034884301945567" rms="3.551674249862245" flagged="false"/>
        <position-residual position="D101" samples="150" mean="-1.106356128351763" rms="3.8351838150952156" flagged="false"/>
        <position-residual position="D102" samples="150" mean="1.1812213696539402" rms="3.73107940376873" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.7792241517454386" rms="3.3311308224452487" flagged="false"/>
        <position-residual position="D104" samples="90" mean="-0.22401735186576843" rms="3.4681194926883268" flagged="false"/>
      </residuals>
      <flagged-positions>
        <item>D021</item>
        <item>D022</item>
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
        <physical-parameter name="mu" value="5.432880748953687e-07" sigma="4.232942869192022e-08" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="2.0000548021067468e-06" sigma="2.089764536746132e-13" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="3.1416753862338904" sigma="1.4178679326777688e-07" unit="rad" nominal="3.141592653589793" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9554265919743334" sigma="1.1208830342544272e-07" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="1.0277629964594502e-08" sigma="6.631569197503959e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-9.730139936017973e-09" sigma="6.687358603073477e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="-1.0633741278635898e-08" sigma="7.039028936577427e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
      </parameters>
    </channel-fit>
    <channel-fit channel="G4" kind="gyro" reading="lsb" nominal-scale="2e-06" nominal-alpha-x="4.71238898038469" nominal-alpha-z="0.9553164380546082" degree="3" degree-selection="cross-validation" residual-sigma="3.953614249188479" noise-sigma="3.5554897184806955" condition-number="13.982117481119106" rank="23" n-samples="49440" dof="49417">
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
      <coefficients>0.15710357366555594 0.006451340788239724 0.006757373686222496 0.0004533046148593235 288729.0422541313 32.510723841760836 -408247.4295625476 -3.3401677380197947 -0.007692142845419852 9.488099358178587 -0.01547330230768497 0.0027887014481113937 -6.691342299713182 2.204720429018031 -0.0029899705206712047 -9.791102858954623 0.21212096398806232 0.2817188500498626 13.298884610685437 0.017602321272497667 -0.38553659107237503 -0.21163401057784556 -6.108049999808938</coefficients>
      <covariance>
        <row>0.00043689959215846065 2.2951443010665737e-05 6.870981900053036e-06 1.0780411875059126e-05 -4.354176438731967e-09 -9.315904090617322e-10 -8.870280922593493e-10 -4.8275552968846325e-05 1.940233642718502e-05 3.962516104338891e-05 -4.6938621370732296e-05 -1.8596917657748264e-06 -5.158722829982022e-05 9.195949651661186e-10 -5.415056338728911e-10 8.413763083500932e-10 1.968567888083377e-09 -1.8617498756360556e-09 4.0583020530388935e-11 2.401473095037389e-10 -1.9805086318974292e-10 2.0179832484571505e-09 3.2247568204996273e-10</row>
        <row>2.2951443010665737e-05 1.151413518123219e-05 -1.4447983755633735e-07 -7.992499577455471e-07 1.3003118929039455e-08 -9.45740218601023e-10 -2.5947274416683955e-09 1.4785149707234464e-06 4.64726942126458e-06 1.0412708737124616e-05 1.3191121231656358e-06 -9.506219423309558e-06 -1.3599110057022677e-06 -9.74111909545599e-10 -1.0103384530029254e-10 4.1840885154691545e-11 -1.2332202985182508e-09 1.6486642315602485e-10 -1.3590759218128195e-09 8.618854496329778e-11 2.0366319161653008e-10 3.482886486601418e-10 2.2754867204764153e-10</row>
        <row>6.870981900053036e-06 -1.4447983755633743e-07 1.0532268991932891e-05 -1.1099776409579431e-07 -9.685296709126353e-10 1.3405784254765018e-08 -5.202259462462273e-10 -5.55194389952087e-07 1.8757782634951648e-05 -4.540309686758743e-06 6.487454597196581e-08 9.434268323783548e-06 7.231530000608191e-07 8.834249373656594e-11 -1.7895908406915762e-09 -6.26237643555643e-11 6.426745751315911e-11 -1.5590829785134388e-10 3.299969795395236e-10 -1.0339047401663902e-09 7.048489894035972e-11 -1.5133266996430052e-09 4.671216301947194e-11</row>
        <row>1.0780411875059126e-05 -7.992499577455471e-07 -1.1099776409579433e-07 1.1662968246493529e-05 -2.6931256468937458e-09 -5.254026416061352e-10 1.5369554292338683e-08 -1.63705297871711e-06 -3.0108911813343653e-06 1.970313656056261e-05 -4.82821824069601e-07 1.0575637245524067e-05 -5.5349323721980644e-08 2.368487940631215e-10 1.684998182811543e-10 -2.240146874042814e-09 2.534855813515669e-10 -2.3485966365055684e-10 4.88158612144118e-10 4.720143919501153e-11 -1.4079328914168274e-09 -2.1248736568047093e-10 -1.194481321243326e-09</row>
        <row>-4.354176438731967e-09 1.3003118929039455e-08 -9.68529670912635e-10 -2.6931256468937454e-09 0.002916840108405556 -0.00019385490561792953 -0.0005995977298905719 9.660537463312251e-09 7.697370882953338e-09 1.6092240030392425e-08 8.936459844397105e-09 -2.333099011798764e-08 3.3367653826281538e-09 -0.0002756856130962965 1.832222760558634e-05 5.667108041248587e-05 -0.0002756856134353255 -2.4889498773153518e-12 -0.0002756856179325816 1.8322227620962635e-05 5.667107423154752e-05 1.8322230550669225e-05 5.667107606665094e-05</row>
        <row>-9.315904090617322e-10 -9.457402186010232e-10 1.3405784254765023e-08 -5.254026416061351e-10 -0.0001938549056179297 0.0028086420240110866 -7.664031205544287e-05 3.8319411334682157e-10 4.1318058930356225e-08 -1.2417455982867155e-08 1.7164988453417244e-09 2.1510676535708207e-08 3.472942753631628e-09 1.832222768484535e-05 -0.0002654592554839474 7.243667570075768e-06 1.8322227267999303e-05 2.0497311680035548e-12 1.8322231316612175e-05 -0.0002654592536308868 7.243673163842585e-06 -0.00026545925688592964 7.243671475770498e-06</row>
        <row>-8.870280922593493e-10 -2.594727441668397e-09 -5.202259462462273e-10 1.536955429233869e-08 -0.0005995977298905722 -7.66403120554429e-05 0.003268483891378086 -1.5331367468150039e-09 -9.1246211033954e-09 4.295677948447234e-08 1.1290722730664823e-09 2.6217631803454384e-08 2.7526883479664052e-09 5.6671076128782105e-05 7.243671519204831e-06 -0.0003089212876803196 5.667107587469031e-05 1.8143278653523205e-12 5.667107966438807e-05 7.243671477960724e-06 -0.0003089212812149243 7.2436691042356585e-06 -0.0003089212818442795</row>
        <row>-4.8275552968846325e-05 1.4785149707234468e-06 -5.551943899520873e-07 -1.637052978717109e-06 9.660537463312251e-09 3.8319411334682203e-10 -1.5331367468150045e-09 0.00019324846784929604 -4.367136318515779e-05 -0.0001218183363991596 -3.8370850042933944e-05 7.830157308244271e-05 -9.676396430515846e-06 -8.803384621772763e-10 1.7108604177483402e-09 -1.0233921439362073e-08 -6.811883210043498e-09 4.966296371497056e-09 7.282343428472566e-09 -4.850758705629533e-11 7.632106700819643e-09 -8.482851807826634e-09 1.0866641977884636e-10</row>
        <row>1.940233642718502e-05 4.6472694212645795e-06 1.875778263495165e-05 -3.0108911813343653e-06 7.697370882953338e-09 4.13180589303562e-08 -9.124621103395393e-09 -4.367136318515779e-05 0.000657694342215573 0.00018753199215313662 -3.89250383565649e-06 -0.00014463337108828464 -3.100385921959216e-05 -6.246450440442318e-10 -2.9986183071804826e-08 1.0058143924226095e-08 1.1677755566622863e-09 -8.653235736600802e-09 -1.4557395165736235e-08 -3.4899557133787494e-09 -1.9300270861879364e-09 6.344704889431399e-09 7.957651500572708e-10</row>
        <row>3.962516104338891e-05 1.0412708737124616e-05 -4.540309686758744e-06 1.9703136560562606e-05 1.6092240030392415e-08 -1.241745598286716e-08 4.295677948447235e-08 -0.00012181833639915963 0.00018753199215313662 0.0010715943187703887 1.9723306479728614e-05 -0.00022966795705373227 -0.00010763408824916865 -1.2904621492420304e-09 -6.481882179014717e-09 -1.691789559315587e-08 2.569833664801181e-09 -1.557731627251665e-08 -2.21762194533514e-08 1.073132348304293e-09 -1.6293874918164057e-08 2.6284482416713757e-08 -3.6239130385258215e-09</row>
        <row>-4.6938621370732296e-05 1.3191121231656358e-06 6.487454597196616e-08 -4.828218240696009e-07 8.936459844397105e-09 1.7164988453417227e-09 1.1290722730664813e-09 -3.8370850042933944e-05 -3.892503835656489e-06 1.9723306479728614e-05 0.0001777889531608855 -4.728307032829942e-05 -1.962452832073614e-05 -8.154307245319198e-10 -3.983584413508365e-12 4.221963539366963e-10 -6.132693203724757e-09 3.6780302655583045e-09 4.862299013293288e-10 -1.607990853615618e-10 -2.9752124115585872e-09 -1.470604696257704e-09 -1.174023208220672e-10</row>
        <row>-1.8596917657748264e-06 -9.506219423309558e-06 9.434268323783548e-06 1.0575637245524069e-05 -2.3330990117987655e-08 2.1510676535708223e-08 2.6217631803454388e-08 7.830157308244273e-05 -0.00014463337108828466 -0.00022966795705373227 -4.728307032829942e-05 0.0009352846467465808 -1.42856258314528e-05 1.9947000555517833e-09 4.002532143801724e-09 -3.756958162208067e-08 7.569347812933353e-10 -4.570440367974145e-09 4.400583183963531e-08 -1.824245587568187e-09 2.8366625143198397e-09 -4.209189369938219e-08 -2.243858585668712e-09</row>
        <row>-5.158722829982022e-05 -1.3599110057022677e-06 7.231530000608192e-07 -5.53493237219802e-08 3.336765382628152e-09 3.472942753631629e-09 2.7526883479664052e-09 -9.67639643051585e-06 -3.100385921959215e-05 -0.00010763408824916864 -1.962452832073614e-05 -1.42856258314528e-05 0.00019680194028118449 -3.454782717086805e-10 9.368002794689105e-10 5.062975151102152e-10 1.164016917268979e-09 6.233387865450107e-09 -3.98654484197285e-09 -3.1223783618389183e-10 -1.2468697869387017e-09 -5.560047593188795e-09 -2.6139601160217327e-10</row>
        <row>9.195949651661186e-10 -9.74111909545599e-10 8.834249373656594e-11 2.3684879406312146e-10 -0.0002756856130962965 1.832222768484534e-05 5.6671076128782084e-05 -8.803384621772763e-10 -6.24645044044232e-10 -1.2904621492420312e-09 -8.154307245319193e-10 1.9947000555517817e-09 -3.454782717086807e-10 4.827614661711691e-05 -1.731728212997583e-06 -4.979562664396139e-05 3.836793967419492e-06 2.2219675064103045e-05 4.827614487256094e-05 -1.7317283098103301e-06 1.6863399581430573e-05 -2.395140362279641e-05 -5.356275910371939e-06</row>
        <row>-5.415056338728911e-10 -1.0103384530029248e-10 -1.7895908406915772e-09 1.6849981828115396e-10 1.8322227605586334e-05 -0.0002654592554839473 7.243671519204818e-06 1.7108604177483408e-09 -2.998618307180484e-08 -6.4818821790147184e-09 -3.983584413508914e-12 4.002532143801732e-09 9.368002794689113e-10 -1.7317282129975828e-06 0.00022506701309317324 0.0001992924404011442 -1.7317292900035184e-06 -0.00019997708085551093 -0.0002017088067799404 2.8702479014665865e-06 -6.846322325121587e-07 4.730959494432453e-05 -6.846367075111139e-07</row>
        <row>8.413763083500932e-10 4.184088515468836e-11 -6.262376435556355e-11 -2.2401468740428158e-09 5.667108041248585e-05 7.243667570076303e-06 -0.00030892128768031905 -1.0233921439362042e-08 1.0058143924226076e-08 -1.691789559315593e-08 4.2219635393669484e-10 -3.756958162208054e-08 5.062975151102366e-10 -4.979562664396139e-05 0.00019929244040114424 0.004695329516760784 0.0003945978747521001 -0.002910777432794594 -0.0038715797372728435 -2.2904311693597737e-05 -0.001981682846648558 0.002432369781572511 -1.5241605568217354e-05</row>
        <row>1.968567888083377e-09 -1.2332202985182512e-09 6.426745751315873e-11 2.5348558135156683e-10 -0.0002756856134353254 1.8322227267999293e-05 5.667107587469039e-05 -6.811883210043494e-09 1.167775556662282e-09 2.5698336648011757e-09 -6.1326932037247555e-09 7.569347812933441e-10 1.1640169172689807e-09 3.836793967419496e-06 -1.7317292900034974e-06 0.0003945978747521001 0.00022603355648494102 -0.0001999770719875149 -0.0003516780077271296 -1.7317281608326232e-06 -0.00020533335260409415 0.00019824534611227705 -5.356275684917661e-06</row>
        <row>-1.8617498756360556e-09 1.648664231560247e-10 -1.5590829785134109e-10 -2.348596636505565e-10 -2.4889501352018942e-12 2.0497313263108223e-12 1.8143271337697115e-12 4.966296371497037e-09 -8.653235736600779e-09 -1.55773162725167e-08 3.678030265558311e-09 -4.570440367974225e-09 6.233387865450098e-09 2.2219675064103045e-05 -0.00019997708085551098 -0.002910777432794594 -0.00019997707198751485 0.002333065911997604 0.002510823284141237 2.2219675500160163e-05 0.0011554230947214555 -0.0015553772534921994 2.22196749603264e-05</row>
        <row>4.0583020530388935e-11 -1.3590759218128203e-09 3.2999697953952555e-10 4.881586121441162e-10 -0.00027568561793258207 1.8322231316612148e-05 5.667107966438678e-05 7.282343428472552e-09 -1.4557395165736195e-08 -2.217621945335131e-08 4.86229901329338e-10 4.400583183963519e-08 -3.986544841972854e-09 4.8276144872560925e-05 -0.0002017088067799404 -0.0038715797372728435 -0.0003516780077271295 0.002510823284141237 0.0034923257927106464 2.0487946809741644e-05 0.0016277898356280261 -0.0020348319944308198 1.6863398468949935e-05</row>
        <row>2.401473095037389e-10 8.618854496329776e-11 -1.0339047401663904e-09 4.7201439195011454e-11 1.8322227620962635e-05 -0.0002654592536308868 7.243671477960712e-06 -4.850758705629544e-11 -3.4899557133787507e-09 1.0731323483042923e-09 -1.6079908536156182e-10 -1.8242455875681878e-09 -3.122378361838919e-10 -1.7317283098103303e-06 2.870247901466586e-06 -2.2904311693597734e-05 -1.7317281608326238e-06 2.2219675500160163e-05 2.0487946809741647e-05 4.730960061374316e-05 -6.846374439503472e-07 2.8702486049690376e-06 -6.846367874334512e-07</row>
        <row>-1.9805086318974292e-10 2.036631916165305e-10 7.048489894036066e-11 -1.4079328914168303e-09 5.6671074231547355e-05 7.243673163842433e-06 -0.00030892128121492475 7.632106700819648e-09 -1.930027086187954e-09 -1.6293874918164167e-08 -2.9752124115585806e-09 2.8366625143198166e-09 -1.2468697869387143e-09 1.6863399581430577e-05 -6.846322325121431e-07 -0.001981682846648558 -0.00020533335260409423 0.0011554230947214555 0.0016277898356280263 -6.846374439503465e-07 0.001184620863685063 -0.00115610774341391 2.919774375542264e-05</row>
        <row>2.0179832484571505e-09 3.482886486601419e-10 -1.5133266996430058e-09 -2.124873656804696e-10 1.8322230550669564e-05 -0.0002654592568859296 7.2436691042360845e-06 -8.482851807826632e-09 6.344704889431391e-09 2.6284482416713784e-08 -1.4706046962577093e-09 -4.209189369938209e-08 -5.560047593188787e-09 -2.3951403622796415e-05 4.730959494432461e-05 0.002432369781572511 0.00019824534611227702 -0.0015553772534921998 -0.0020348319944308198 2.8702486049690364e-06 -0.00115610774341391 0.001580467194353589 -2.290431189084615e-05</row>
        <row>3.2247568204996273e-10 2.2754867204764153e-10 4.671216301947195e-11 -1.1944813212433262e-09 5.667107606665095e-05 7.243671475770498e-06 -0.0003089212818442795 1.0866641977884617e-10 7.957651500572713e-10 -3.6239130385258207e-09 -1.1740232082206714e-10 -2.2438585856687134e-09 -2.6139601160217337e-10 -5.356275910371939e-06 -6.84636707511114e-07 -1.524160556821735e-05 -5.356275684917661e-06 2.22196749603264e-05 1.6863398468949935e-05 -6.846367874334512e-07 2.9197743755422635e-05 -2.2904311890846154e-05 5.141742120824419e-05</row>
      </covariance>
      <degree-table>
        <degree-score degree="1" n-features="7" rms-in-sample="21.171871963946685" rms-held-out="22.62511261653671" identifiable="true"/>
        <degree-score degree="2" n-features="13" rms-in-sample="18.522721564618493" rms-held-out="23.0710122511748" identifiable="true"/>
        <degree-score degree="3" n-features="23" rms-in-sample="3.952694511065222" rms-held-out="4.308468222150025" identifiable="true"/>
      </degree-table>
      <residuals>
        <position-residual position="S01" samples="500" mean="0.23176418419769207" rms="3.377459198432578" flagged="false"/>
        <position-residual position="S02" samples="500" mean="0.004290534580686511" rms="3.6091553594555874" flagged="false"/>
        <position-residual position="S03" samples="500" mean="-0.01051498426136277" rms="3.6849030604473243" flagged="false"/>
        <position-residual position="S04" samples="500" mean="0.06695864287647524" rms="3.6816283706881454" flagged="false"/>
        <position-residual position="S05" samples="500" mean="-0.05797133165919488" rms="3.3813104967296814" flagged="false"/>
        <position-residual position="S06" samples="500" mean="0.10083423408067915" rms="3.421906419346188" flagged="false"/>
        <position-residual position="S07" samples="500" mean="-0.05169206932307446" rms="3.6042375157626503" flagged="false"/>
        <position-residual position="S08" samples="500" mean="-0.026497657547409403" rms="3.477320538267288" flagged="false"/>
        <position-residual position="S09" samples="500" mean="-0.1349476212308911" rms="3.5491000071110794" flagged="false"/>
        <position-residual position="S10" samples="500" mean="0.05912421914741017" rms="3.724819414856208" flagged="false"/>
        <position-residual position="S11" samples="500" mean="0.03747526362116815" rms="3.4425165788102574" flagged="false"/>
        <position-residual position="S12" samples="500" mean="0.11940343452840096" rms="3.6186540564382734" flagged="false"/>
        <position-residual position="S13" samples="500" mean="-0.16168239955334407" rms="3.4602308013086827" flagged="false"/>
        <position-residual position="S14" samples="500" mean="0.018668656181649368" rms="3.382041472058498" flagged="false"/>
        <position-residual position="S15" samples="500" mean="-0.011259514777389512" rms="3.3200546345915822" flagged="false"/>
        <position-residual position="S16" samples="500" mean="-0.11761055922693586" rms="3.573387222740022" flagged="false"/>
        <position-residual position="S17" samples="500" mean="0.19230145580511504" rms="3.5536510591087542" flagged="false"/>
        <position-residual position="S18" samples="500" mean="-0.16882118503199806" rms="3.480678754570091" flagged="false"/>
        <position-residual position="S19" samples="500" mean="-0.049275706323307134" rms="3.6071407090982275" flagged="false"/>
        <position-residual position="S20" samples="500" mean="0.05184692331557983" rms="3.350201800408043" flagged="false"/>
        <position-residual position="S21" samples="500" mean="-0.006931428069485435" rms="3.5587908121572807" flagged="false"/>
        <position-residual position="S22" samples="500" mean="0.1706140863676211" rms="3.4166517479056995" flagged="false"/>
        <position-residual position="S23" samples="500" mean="0.14149150367914842" rms="3.496629783893831" flagged="false"/>
        <position-residual position="S24" samples="500" mean="0.17194597804762424" rms="3.483450791868138" flagged="false"/>
        <position-residual position="D001" samples="900" mean="-0.049291492061456665" rms="3.551700351047994" flagged="false"/>
        <position-residual position="D002" samples="900" mean="-0.05468896860838868" rms="3.625112642560995" flagged="false"/>
        <position-residual position="D003" samples="300" mean="-0.06668657733825967" rms="3.4334152678006866" flagged="false"/>
        <position-residual position="D004" samples="300" mean="0.20820225059287623" rms="3.546921766608951" flagged="false"/>
        <position-residual position="D005" samples="150" mean="0.10545281798113137" rms="3.4381837817351397" flagged="false"/>
        <position-residual position="D006" samples="150" mean="0.1841956397984177" rms="3.484304173052932" flagged="false"/>
        <position-residual position="D007" samples="90" mean="-0.20656037679873407" rms="3.6944177237589773" flagged="false"/>
        <position-residual position="D008" samples="90" mean="-0.324266537791118" rms="3.5739067134805516" flagged="false"/>
        <position-residual position="D009" samples="900" mean="0.1304552450455958" rms="3.518671665979562" flagged="false"/>
        <position-residual position="D010" samples="900" mean="-0.07804287422914058" rms="3.5588574631806846" flagged="false"/>
        <position-residual position="D011" samples="300" mean="0.45913046097848564" rms="3.484429610397755" flagged="false"/>
        <position-residual position="D012" samples="300" mean="-0.08077848772518337" rms="3.826517502986858" flagged="false"/>
        <position-residual position="D013" samples="150" mean="-0.014742735773324966" rms="3.6281355355661273" flagged="false"/>
        <position-residual position="D014" samples="150" mean="0.2831408674828708" rms="3.344149460785275" flagged="false"/>
        <position-residual position="D015" samples="90" mean="-0.19586207065731287" rms="3.376648198937709" flagged="false"/>
        <position-residual position="D016" samples="90" mean="-0.3171118679456413" rms="3.866437848682063" flagged="false"/>
        <position-residual position="D017" samples="900" mean="-1.1622048976010486" rms="3.6609612054107807" flagged="false"/>
        <position-residual position="D018" samples="900" mean="1.00828029762374" rms="3.6411106205483743" flagged="false"/>
        <position-residual position="D019" samples="300" mean="-2.4544672311584748" rms="4.1881847535398276" flagged="false"/>
        <position-residual position="D020" samples="300" mean="2.502924647097803" rms="4.355513663438193" flagged="false"/>
        <position-residual position="D021" samples="150" mean="-5.903553505891878" rms="7.033029466120377" flagged="true"/>
        <position-residual position="D022" samples="150" mean="5.907133558883139" rms="6.724779913612736" flagged="true"/>
        <position-residual position="D023" samples="90" mean="-10.303405031578208" rms="10.93721601264292" flagged="true"/>
        <position-residual position="D024" samples="90" mean="9.539374545236072" rms="10.151440388650682" flagged="true"/>
        <position-residual position="D025" samples="900" mean="-1.1637857359989194" rms="3.654752526482352" flagged="false"/>
        <position-residual position="D026" samples="900" mean="0.9823931307560958" rms="3.5463472583124074" flagged="false"/>
        <position-residual position="D027" samples="300" mean="-3.169132576015315" rms="4.7409738769989875" flagged="false"/>
        <position-residual position="D028" samples="300" mean="3.3034677316678227" rms="4.699572479211461" flagged="false"/>
        <position-residual position="D029" samples="150" mean="-5.974898812548091" rms="6.9801091011672005" flagged="true"/>
        <position-residual position="D030" samples="150" mean="6.127731827889065" rms="7.153298325560159" flagged="true"/>
        <position-residual position="D031" samples="90" mean="-9.555936303573475" rms="10.151698530123278" flagged="true"/>
        <position-residual position="D032" samples="90" mean="10.045702517188104" rms="10.827549246415916" flagged="true"/>
        <position-residual position="D033" samples="900" mean="-0.4317864034092054" rms="3.5902906309486613" flagged="false"/>
        <position-residual position="D034" samples="900" mean="0.40349864470772445" rms="3.7142881512654213" flagged="false"/>
        <position-residual position="D035" samples="300" mean="-1.830666586291045" rms="3.8803018424451836" flagged="false"/>
        <position-residual position="D036" samples="300" mean="1.2818708140403032" rms="3.745460772719208" flagged="false"/>
        <position-residual position="D037" samples="150" mean="-3.7268034991575405" rms="5.146008901568072" flagged="true"/>
        <position-residual position="D038" samples="150" mean="4.219209848553874" rms="5.69816283311039" flagged="true"/>
        <position-residual position="D039" samples="90" mean="-10.597714497242123" rms="11.208958883060932" flagged="true"/>
        <position-residual position="D040" samples="90" mean="10.423834515037015" rms="11.026218492134895" flagged="true"/>
        <position-residual position="D041" samples="900" mean="-1.5378846265084576" rms="4.0819603925182815" flagged="false"/>
        <position-residual position="D042" samples="900" mean="1.4857039476628415" rms="3.7762176752833807" flagged="false"/>
        <position-residual position="D043" samples="300" mean="-4.129428404499777" rms="5.417139270943143" flagged="true"/>
        <position-residual position="D044" samples="300" mean="4.097988395253196" rms="5.406725222596942" flagged="true"/>
        <position-residual position="D045" samples="150" mean="-7.734334318083711" rms="8.648001490619654" flagged="true"/>
        <position-residual position="D046" samples="150" mean="8.066227401024662" rms="8.68101856653425" flagged="true"/>
        <position-residual position="D047" samples="90" mean="-9.235795496031642" rms="9.921478208964524" flagged="true"/>
        <position-residual position="D048" samples="90" mean="8.47583615896292" rms="9.277435235670032" flagged="true"/>
        <position-residual position="D049" samples="900" mean="0.4537347175501054" rms="3.544500630478433" flagged="false"/>
        <position-residual position="D050" samples="900" mean="-0.41584482096368447" rms="3.5933021647177403" flagged="false"/>
        <position-residual position="D051" samples="300" mean="0.5704514779499732" rms="3.633619426018702" flagged="false"/>
        <position-residual position="D052" samples="300" mean="-0.7565912752179429" rms="3.5582907859480577" flagged="false"/>
        <position-residual position="D053" samples="150" mean="1.4993658773018979" rms="3.6791422774052425" flagged="false"/>
        <position-residual position="D054" samples="150" mean="-1.3216058910475112" rms="4.067126207263436" flagged="false"/>
        <position-residual position="D055" samples="90" mean="-0.8345960299484432" rms="3.465191937179716" flagged="false"/>
        <position-residual position="D056" samples="90" mean="0.3090073545463383" rms="4.04243606945801" flagged="false"/>
        <position-residual position="D057" samples="900" mean="0.15124539741373155" rms="3.584750873150187" flagged="false"/>
        <position-residual position="D058" samples="900" mean="-0.3472880436165724" rms="3.6643125019312452" flagged="false"/>
        <position-residual position="D059" samples="300" mean="0.7433003309706692" rms="3.6444022538888436" flagged="false"/>
        <position-residual position="D060" samples="300" mean="-0.2216985900013242" rms="3.5290351537618854" flagged="false"/>
        <position-residual position="D061" samples="150" mean="1.2904199624317698" rms="3.7728321113757852" flagged="false"/>
        <position-residual position="D062" samples="150" mean="-0.7555184147786349" rms="3.705207522486808" flagged="false"/>
        <position-residual position="D063" samples="90" mean="-0.40059728105552495" rms="4.098522156555611" flagged="false"/>
        <position-residual position="D064" samples="90" mean="0.42776503681670874" rms="3.344351133028651" flagged="false"/>
        <position-residual position="D065" samples="900" mean="-0.26105652445039595" rms="3.6864719781154793" flagged="false"/>
        <position-residual position="D066" samples="900" mean="0.439939043688355" rms="3.4524107667730157" flagged="false"/>
        <position-residual position="D067" samples="300" mean="-0.688866424083244" rms="3.6470352565298274" flagged="false"/>
        <position-residual position="D068" samples="300" mean="0.9052795741445152" rms="3.7248118337598846" flagged="false"/>
        <position-residual position="D069" samples="150" mean="-0.6367274328949861" rms="3.5418373690437854" flagged="false"/>
        <position-residual position="D070" samples="150" mean="1.7243897961452603" rms="4.243365841193822" flagged="false"/>
        <position-residual position="D071" samples="90" mean="0.6020098760491237" rms="3.5859067940057154" flagged="false"/>
        <position-residual position="D072" samples="90" mean="-0.3985469091567211" rms="3.849191729024186" flagged="false"/>
        <position-residual position="D073" samples="900" mean="-0.5280531554453773" rms="3.4759072338035453" flagged="false"/>
        <position-residual position="D074" samples="900" mean="0.5885327645373764" rms="3.6463560591375725" flagged="false"/>
        <position-residual position="D075" samples="300" mean="-1.2954135682084598" rms="3.8000961198900556" flagged="false"/>
        <position-residual position="D076" samples="300" mean="1.4138718014582992" rms="3.5474482350040906" flagged="false"/>
        <position-residual position="D077" samples="150" mean="-2.1927063409239054" rms="4.1242679013664105" flagged="false"/>
        <position-residual position="D078" samples="150" mean="2.0626757632708177" rms="4.1361520305048085" flagged="false"/>
        <position-residual position="D079" samples="90" mean="0.9848237694241107" rms="3.6473608159963526" flagged="false"/>
        <position-residual position="D080" samples="90" mean="-0.8021364663727582" rms="3.224938217919919" flagged="false"/>
        <position-residual position="D081" samples="900" mean="-0.1902691239483829" rms="3.634654130135925" flagged="false"/>
        <position-residual position="D082" samples="900" mean="0.14134631929118768" rms="3.546152238019948" flagged="false"/>
        <position-residual position="D083" samples="300" mean="-0.6857676144863945" rms="3.763277150569083" flagged="false"/>
        <position-residual position="D084" samples="300" mean="0.635477425676072" rms="3.4239680434585265" flagged="false"/>
        <position-residual position="D085" samples="150" mean="-0.7959182433260139" rms="3.9446755538291023" flagged="false"/>
        <position-residual position="D086" samples="150" mean="0.5289297996496316" rms="3.4594284034742566" flagged="false"/>
        <position-residual position="D087" samples="90" mean="0.396124511200469" rms="3.5203964865602355" flagged="false"/>
        <position-residual position="D088" samples="90" mean="-0.20294091614778154" rms="3.3044971982918216" flagged="false"/>
        <position-residual position="D089" samples="900" mean="-0.36628752333126613" rms="3.5903375188262756" flagged="false"/>
        <position-residual position="D090" samples="900" mean="0.4345860781868396" rms="3.571485547478756" flagged="false"/>
        <position-residual position="D091" samples="300" mean="-1.0109474480268545" rms="3.434471371627474" flagged="false"/>
        <position-residual position="D092" samples="300" mean="0.2315171044319868" rms="3.5325815686051265" flagged="false"/>
        <position-residual position="D093" samples="150" mean="-0.7011532228498254" rms="3.6613476944704204" flagged="false"/>
        <position-residual position="D094" samples="150" mean="0.7768878468486946" rms="3.415141094631058" flagged="false"/>
        <position-residual position="D095" samples="90" mean="0.11955641108215787" rms="4.179031312699148" flagged="false"/>
        <position-residual position="D096" samples="90" mean="-0.5323196410899982" rms="3.659560304552259" flagged="false"/>
        <position-residual position="D097" samples="900" mean="0.21343855990562588" rms="3.5095489642375304" flagged="false"/>
        <position-residual position="D098" samples="900" mean="-0.4745415718352888" rms="3.5701963781502624" flagged="false"/>
        <position-residual position="D099" samples="300" mean="0.7954383490141481" rms="3.6708594666990475" flagged="false"/>
        <position-residual position="D100" samples="300" mean="-0.8069859413080849" rms="3.5993708351988873" flagged="false"/>
        <position-residual position="D101" samples="150" mean="0.7282834098441526" rms="3.2406724200789676" flagged="false"/>
        <position-residual position="D102" samples="150" mean="-0.7521647945977747" rms="3.5062578900195196" flagged="false"/>
        <position-residual position="D103" samples="90" mean="0.0931064214091748" rms="2.956138726093149" flagged="false"/>
        <position-residual position="D104" samples="90" mean="0.7772333279717714" rms="3.719485941586175" flagged="false"/>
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
        <item>D037</item>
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
        <physical-parameter name="mu" value="-3.1418802979585626e-07" sigma="4.180174295765792e-08" unit="rad/s" nominal="0.0" tolerance="9.69627362219072e-05" passed="true"/>
        <physical-parameter name="beta" value="1.999878312537331e-06" sigma="2.438252048585744e-13" unit="rad/s per reading unit" nominal="2e-06" tolerance="2e-08" passed="true"/>
        <physical-parameter name="alpha_x" value="4.712309345532345" sigma="1.2981467516831838e-07" unit="rad" nominal="4.71238898038469" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="alpha_z" value="0.9552276001134101" sigma="9.936721187198201e-08" unit="rad" nominal="0.9553164380546082" tolerance="0.008726646259971648" passed="true"/>
        <physical-parameter name="tau" value="-6.710578093558301e-09" sigma="7.032902192779822e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="rho" value="-1.737398995117062e-08" sigma="6.477002630607758e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
        <physical-parameter name="epsilon" value="1.7376882207718008e-09" sigma="6.58846004878204e-09" unit="rad/s/(m/s^2)" nominal="0.0" tolerance="4.94372370900905e-06" passed="true"/>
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
        <coefficients>-0.22610920059727757 -0.0018185813189390268 0.005774821493520867 -0.0030461793973333142 288689.5722255533 -408210.13439477916 41.97356277984247 2.8804676383141072 -8.120279613405918 -0.04834740948362249 5.721660567461733 0.01576051737513179 0.017214197363881793 2.5307904459960477 -10.591058854881396 -0.5060966816204707 13.844865708852707 0.5642727950051639 0.2023452613704536 -6.498809060260885 0.00018421297896485157 -0.4834011876624777 0.053975314473873694</coefficients>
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
        <coefficients>0.22293362637821712 0.0016201634619905537 -0.002145241862707345 0.011429040407629125 288652.5862463268 -47.56270984393039 408290.84462884144 -2.3915707587569575 0.023231732540071465 -6.717612706932652 0.02947832866560545 0.005873871321295991 -4.817511634157345 2.2826765184607507 0.0925395284025062 7.658788250840187 -0.9768478370410546 1.1718222109360195 12.355411624127175 0.0958711713243239 0.40048474958575725 -1.0559052114197376 5.586890525763706</coefficients>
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
        <coefficients>-0.2716365943188652 0.002912488680197751 -0.008352062000576158 -0.0003187715777351756 288622.3276572578 408268.84631724714 -33.77716123541274 1.9027009866306317 5.3977606328275725 -0.015830459295332604 3.8325281023462208 -0.04724873103461939 -0.014241511382377295 -2.6175192307909336 -11.056639824972352 -0.6186213697092937 -16.98064963735015 0.7279394435622911 0.31254776185624095 -7.904660768801016 0.07019179689479539 -0.8133817506583008 0.11018904859553823</coefficients>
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
        <coefficients>0.15710357366555594 0.006451340788239724 0.006757373686222496 0.0004533046148593235 288729.0422541313 32.510723841760836 -408247.4295625476 -3.3401677380197947 -0.007692142845419852 9.488099358178587 -0.01547330230768497 0.0027887014481113937 -6.691342299713182 2.204720429018031 -0.0029899705206712047 -9.791102858954623 0.21212096398806232 0.2817188500498626 13.298884610685437 0.017602321272497667 -0.38553659107237503 -0.21163401057784556 -6.108049999808938</coefficients>
      </apply-row>
    </rows>
    <masks>
      <mask-table mask="15">
        <pinv>
          <row>8.660246661870611e-07 8.660282014422347e-07 8.659320456290228e-07 8.661376940756527e-07</row>
          <row>-1.2246446201982387e-06 1.2963913314583237e-10 1.2248979290316495e-06 -9.760208795042604e-11</row>
          <row>-6.541236536221175e-11 1.2247898384647827e-06 1.7479694657922274e-10 -1.2245748406691004e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="7">
        <pinv>
          <row>1.7323078677294218e-06 -3.479653219175041e-11 1.7320587456591103e-06 0.0</row>
          <row>-1.2247422386829269e-06 2.2723280384821847e-10 1.22480032818258e-06 0.0</row>
          <row>-1.2248459764247265e-06 2.449259071253193e-06 -1.2243844999681193e-06 0.0</row>
        </pinv>
      </mask-table>
      <mask-table mask="11">
        <pinv>
          <row>-6.384578188657865e-11 1.7318965593320748e-06 0.0 1.7320807312794232e-06</row>
          <row>-2.4497638775624125e-06 1.2249374791327254e-06 0.0 1.224815874996476e-06</row>
          <row>-2.4024089621896333e-10 1.2249646225553621e-06 0.0 -1.224400041503763e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="13">
        <pinv>
          <row>1.732273062349927e-06 0.0 1.7320239465675076e-06 3.4799533318738876e-11</row>
          <row>-1.2245149481032867e-06 0.0 1.2250275777002213e-06 -2.272524021973558e-10</row>
          <row>1.2250358388869774e-06 0.0 1.2250547231193534e-06 -2.449470314666135e-06</row>
        </pinv>
      </mask-table>
      <mask-table mask="14">
        <pinv>
          <row>0.0 1.731832729779371e-06 6.383424759790443e-11 1.7320168962215556e-06</row>
          <row>0.0 -1.2242036843501862e-06 2.44932130664465e-06 -1.2245365217300828e-06</row>
          <row>0.0 1.224724442726819e-06 2.4019749463477935e-10 -1.2246402420473076e-06</row>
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
        <coefficients>-0.1972500000000008 -0.005979496180279699 0.01923372940924243 -0.004017669162323587 288720.13418530073 -408289.63170458295 42.54291206317909</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="3.9445287275661835e-07" sigma-noise="6.299320871466404e-08" sigma-stand="1.5852067242161242e-10" sigma-total="6.29934081707984e-08" unit="rad/s">
            <stand-contributions>1.972620156187936e-30 8.435006508877782e-28 3.944528727566186e-12 9.547518263480263e-29 7.033584316001257e-11 9.819023852650022e-11 1.0258964328882247e-10 3.9445287275661847e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9997610786140264e-06" sigma-noise="2.0835496387620541e-13" sigma-stand="2.123447256746315e-11" sigma-total="2.1235494743690736e-11" unit="rad/s per reading unit">
            <stand-contributions>1.8961224107312155e-36 5.916946676943305e-34 1.999761078614027e-11 9.747487493639632e-35 0.0 6.855606585266557e-12 1.428601271099257e-15 1.9997610786140266e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="3.830886219191553e-08" sigma-noise="1.1115808251482717e-08" sigma-stand="7.344676271476273e-11" sigma-total="1.1116050895470231e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>7.80577334505264e-14 8.421833149199675e-12 6.179606445669536e-11 2.026788256105365e-11 1.0134125835975956e-11 2.826697841368007e-11 1.2411399192235689e-11 6.179606445669535e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.4478064133373923e-08" sigma-noise="1.1115808251492129e-08" sigma-stand="4.4642586723026883e-11" sigma-total="1.111589789645847e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>2.950035073714674e-14 8.630342783823087e-28 1.4478064133374546e-13 2.2651120500713807e-27 1.3406220091624306e-11 2.692030689622093e-11 3.299255745576637e-11 1.4478064133374543e-14</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-3.1214050841585267e-09" sigma-noise="1.1115808251526351e-08" sigma-stand="4.4672182677395754e-11" sigma-total="1.111589801539248e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>6.360142069209827e-15 9.524590324517687e-28 3.121405084158338e-14 2.415127902543663e-27 1.3405528816230217e-11 2.6928299921435334e-11 3.302667620499401e-11 3.1214050841583375e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="0.0001041978747577943" sigma-noise="1.2760840341031924e-07" sigma-stand="8.90675810419194e-06" sigma-total="8.907672189254033e-06" unit="rad">
            <stand-contributions>7.254513984925973e-31 1.9964887056800567e-32 6.1235738659699015e-22 3.069120287110408e-32 0.0 5.142506426439298e-06 7.272205138788325e-06 6.1235738659699e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552908764886758" sigma-noise="1.0418992853916829e-07" sigma-stand="2.4242450051817027e-06" sigma-total="2.426482925214482e-06" unit="rad">
            <stand-contributions>2.896940922466644e-32 7.396072794333196e-30 1.4714540104331924e-21 1.468496603545969e-28 0.0 2.424244952546442e-06 5.051747531313903e-10 1.4714540104331922e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G2">
        <coefficients>0.18458333333333363 0.006253579545921155 0.002566930874693268 0.006152167369302989 288679.88867484103 -46.52019409104555 408358.9046893384</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.6909796523173844e-07" sigma-noise="6.256404872748541e-08" sigma-stand="1.787969467338015e-10" sigma-total="6.256430421193326e-08" unit="rad/s">
            <stand-contributions>2.9520696572088605e-29 3.43930860164021e-27 3.690979652317386e-12 3.4572794317438195e-27 7.033584316001257e-11 1.2893865050089018e-10 1.0189348443942577e-10 3.690979652317386e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.9996278026098664e-06" sigma-noise="2.0692169224369641e-13" sigma-stand="2.2311800324581708e-11" sigma-total="2.2312759809371978e-11" unit="rad/s per reading unit">
            <stand-contributions>8.024841706010994e-38 6.661496058737584e-34 1.9996278026098675e-11 1.387435709730655e-33 0.0 9.693646632604443e-12 1.5621120221574873e-15 1.999627802609867e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="-1.7263395060962418e-08" sigma-noise="1.104007849830932e-08" sigma-stand="7.73106203183237e-11" sigma-total="1.1040349187450812e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>3.517571165045238e-14 8.421833149199674e-12 6.124034188416658e-11 2.026788256105365e-11 1.0133081630810844e-11 3.808649664475061e-11 1.2412598468246441e-11 6.124034188416657e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="1.4314218646438478e-09" sigma-noise="1.1040078498326617e-08" sigma-stand="5.122614376080347e-11" sigma-total="1.104019734275698e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>2.9166500901507933e-15 9.690953025349154e-28 1.431421864643612e-14 1.513720798370747e-28 1.3405891232947801e-11 3.706920630006174e-11 3.271503650744821e-11 1.4314218646438235e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-5.829585800794589e-09" sigma-noise="1.1040078498305062e-08" sigma-stand="5.1200469187385975e-11" sigma-total="1.1040197223636123e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.18783025265999e-14 2.1420792263302413e-28 5.829585800795387e-14 8.306923948847663e-28 1.3406646984273964e-11 3.7051315254354556e-11 3.269474462485905e-11 5.829585800795174e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="1.5706824069235394" sigma-noise="1.2672597912118577e-07" sigma-stand="8.905840700255756e-06" sigma-total="8.906742280548829e-06" unit="rad">
            <stand-contributions>9.955454256312557e-32 1.6673349615003876e-32 1.4141720472113845e-25 6.970020903235221e-32 0.0 5.140917352216638e-06 7.272205123345313e-06 1.4141720472113845e-26</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.955436561784526" sigma-noise="1.0348010363409989e-07" sigma-stand="5.420749609340749e-06" sigma-total="5.421737217812756e-06" unit="rad">
            <stand-contributions>3.5361095235704626e-31 2.434827855170377e-28 5.213137906880666e-22 5.953986827481249e-29 0.0 5.420749581209717e-06 5.522522631874316e-10 2.4375803453177738e-23</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G3">
        <coefficients>-0.23983333333333304 0.0037670066323608987 -0.013610080620129568 -0.0056508491357019665 288590.1905404639 408172.6615749323 -32.61482671310665</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="4.797729761806293e-07" sigma-noise="6.204575696084368e-08" sigma-stand="1.5819738795157354e-10" sigma-total="6.204595863759087e-08" unit="rad/s">
            <stand-contributions>2.8539516981752483e-29 4.4239073347274205e-27 4.797729761806293e-12 4.4480503417438634e-27 7.033584316001257e-11 9.778728320815051e-11 1.0243867224570877e-10 4.797729761806293e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="2.000443264130493e-06" sigma-noise="2.052912009359334e-13" sigma-stand="2.1241595559921234e-11" sigma-total="2.1242587563864418e-11" unit="rad/s per reading unit">
            <stand-contributions>8.02960844541645e-37 1.2880424288265336e-34 2.0004432641304933e-11 2.212279935797025e-33 0.0 6.85757115723142e-12 1.0960209414884068e-15 2.000443264130493e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="1.7879752289637254e-08" sigma-noise="1.094862051417601e-08" sigma-stand="7.32294555385067e-11" sigma-total="1.0948865407730348e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>3.6431594637140467e-14 8.421833149199672e-12 6.159177335767257e-11 2.0267882561053652e-11 1.0133572990497332e-11 2.8153204087283173e-11 1.2412223063300665e-11 6.159177335767256e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-7.46994031076345e-09" sigma-noise="1.094862051424536e-08" sigma-stand="4.4582866272795574e-11" sigma-total="1.0948711284754906e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.5220671570662486e-14 7.216776721831778e-29 7.469940310763816e-14 1.5433136647452402e-27 1.3406348458561923e-11 2.6848003762450635e-11 3.2970905547275284e-11 7.469940310763816e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-2.3459574196201275e-08" sigma-noise="1.0948620514198118e-08" sigma-stand="4.453598605445305e-11" sigma-total="1.0948711093913004e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>4.7800980887821034e-14 3.7272326589346462e-28 2.3459574196201093e-13 1.3151718083117552e-27 1.3405818359992896e-11 2.6837520525301456e-11 3.2915463076611813e-11 2.3459574196201088e-14</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="3.1416725580755998" sigma-noise="1.256822489695076e-07" sigma-stand="8.906272334355105e-06" sigma-total="8.907159082524864e-06" unit="rad">
            <stand-contributions>1.0621764346248982e-30 2.755750098410494e-32 6.124551583097722e-22 1.5514307806030056e-31 0.0 5.141664987151343e-06 7.272205171308157e-06 6.123873956739918e-23</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9553680153590258" sigma-noise="1.0262285595246047e-07" sigma-stand="2.423716079329385e-06" sigma-total="2.4258876898495622e-06" unit="rad">
            <stand-contributions>1.287261972764359e-31 4.352439260884043e-29 1.0654807938384321e-21 7.963114157801857e-29 0.0 2.423716048373103e-06 3.8737381776656963e-10 1.065480793838432e-22</stand-contributions>
          </canonical-parameter>
        </parameters>
      </canonical-channel>
      <canonical-channel channel="G4">
        <coefficients>0.18083333333333287 0.0024414857965611154 0.002263928464235379 0.0057391138727806 288755.90585031 32.70793235481541 -408322.0913552265</coefficients>
        <parameters>
          <canonical-parameter name="mu" value="-3.6158936385363437e-07" sigma-noise="6.16120147868929e-08" sigma-stand="1.7925511184620955e-10" sigma-total="6.161227555037578e-08" unit="rad/s">
            <stand-contributions>1.5640748775464333e-29 7.708342207191794e-28 3.615893638536345e-12 1.7045671063959755e-27 7.033584316001257e-11 1.2932416217026477e-10 1.022121320355515e-10 3.615893638536344e-13</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="beta" value="1.999572519006278e-06" sigma-noise="2.037673416990164e-13" sigma-stand="2.2311679779647727e-11" sigma-total="2.231261023993124e-11" unit="rad/s per reading unit">
            <stand-contributions>5.838547514235179e-37 4.704361563021031e-34 1.999572519006279e-11 5.370193688380138e-34 0.0 9.694520991178663e-12 1.0981168950274726e-15 1.9995725190062787e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="tau" value="6.550556814756239e-09" sigma-noise="1.0872082186653764e-08" sigma-stand="7.757199808027409e-11" sigma-total="1.0872358920135053e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>1.3347345458531469e-14 8.421833149199674e-12 6.147848140292377e-11 2.0267882561053646e-11 1.0134275724621418e-11 3.8230367100939963e-11 1.2411129900688743e-11 6.147848140292377e-12</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="rho" value="-1.0705259794226353e-08" sigma-noise="1.0872082186666387e-08" sigma-stand="5.1389223277669365e-11" sigma-total="1.0872203637069059e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>2.181292441811814e-14 9.639423564644209e-28 1.0705259794224777e-13 4.953516905560716e-27 1.3405552087389737e-11 3.71900219468953e-11 3.283342289860893e-11 1.0705259794224987e-14</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="epsilon" value="-4.3019717831227795e-09" sigma-noise="1.0872082186685166e-08" sigma-stand="5.141554550375665e-11" sigma-total="1.0872203761535944e-08" unit="rad/s/(m/s^2)">
            <stand-contributions>8.765652320249519e-15 9.942718164680395e-29 4.301971783121332e-14 1.709297876708057e-27 1.3406083515213342e-11 3.720535893008893e-11 3.285718437534634e-11 4.3019717831215436e-15</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_x" value="4.71230887712068" sigma-noise="1.2481229889461337e-07" sigma-stand="8.90688994587245e-06" sigma-total="8.907764400669738e-06" unit="rad">
            <stand-contributions>6.755192860794758e-32 4.646145748602701e-32 1.3420500776507992e-25 6.400431157708688e-32 0.0 5.1427347255858186e-06 7.272205171070017e-06 1.342050077650799e-26</stand-contributions>
          </canonical-parameter>
          <canonical-parameter name="alpha_z" value="0.9552699486355383" sigma-noise="1.0190545217148818e-07" sigma-stand="5.42023865293672e-06" sigma-total="5.421196526226617e-06" unit="rad">
            <stand-contributions>7.066027925119619e-31 1.8829813194629993e-28 6.151035089573081e-22 6.48590219393587e-28 0.0 5.420238639023411e-06 3.883643983884202e-10 3.37547752801019e-23</stand-contributions>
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
      <canonical-check name="D± +x" channel="G1" value="34.832111111100765" unit="reading units"/>
      <canonical-check name="D± +y" channel="G1" value="70.01933333330228" unit="reading units"/>
      <canonical-check name="D± +z" channel="G1" value="0.34716666666666995" unit="reading units"/>
      <canonical-check name="D± -x" channel="G1" value="34.78538888891087" unit="reading units"/>
      <canonical-check name="D± -y" channel="G1" value="69.24611111110076" unit="reading units"/>
      <canonical-check name="D± -z" channel="G1" value="-0.218833333333337" unit="reading units"/>
      <canonical-check name="D± +x" channel="G2" value="-29.13049999998836" unit="reading units"/>
      <canonical-check name="D± +y" channel="G2" value="0.27422222222221393" unit="reading units"/>
      <canonical-check name="D± +z" channel="G2" value="-58.88188888896909" unit="reading units"/>
      <canonical-check name="D± -x" channel="G2" value="-29.11111111110076" unit="reading units"/>
      <canonical-check name="D± -y" channel="G2" value="0.3015555555555425" unit="reading units"/>
      <canonical-check name="D± -z" channel="G2" value="-58.27088888885267" unit="reading units"/>
      <canonical-check name="D± +x" channel="G3" value="23.171500000034925" unit="reading units"/>
      <canonical-check name="D± +y" channel="G3" value="46.48583333334886" unit="reading units"/>
      <canonical-check name="D± +z" channel="G3" value="-0.48883333333333745" unit="reading units"/>
      <canonical-check name="D± -x" channel="G3" value="22.828888888899236" unit="reading units"/>
      <canonical-check name="D± -y" channel="G3" value="46.59566666665114" unit="reading units"/>
      <canonical-check name="D± -z" channel="G3" value="-0.24294444444444352" unit="reading units"/>
      <canonical-check name="D± +x" channel="G4" value="-41.03261111110076" unit="reading units"/>
      <canonical-check name="D± +y" channel="G4" value="-0.590777777777781" unit="reading units"/>
      <canonical-check name="D± +z" channel="G4" value="-81.63888888882938" unit="reading units"/>
      <canonical-check name="D± -x" channel="G4" value="-40.95144444444962" unit="reading units"/>
      <canonical-check name="D± -y" channel="G4" value="0.12427777777777838" unit="reading units"/>
      <canonical-check name="D± -z" channel="G4" value="-82.01777777772863" unit="reading units"/>
    </checks>
    <table>
      <normalised-error channel="G1" parameter="mu" value="0.005645233188874193"/>
      <normalised-error channel="G1" parameter="beta" value="0.9516364153671664"/>
      <normalised-error channel="G1" parameter="tau" value="0.0009961788267460858"/>
      <normalised-error channel="G1" parameter="rho" value="0.0009961651155479757"/>
      <normalised-error channel="G1" parameter="epsilon" value="0.000996165126206396"/>
      <normalised-error channel="G1" parameter="alpha_x" value="0.7982722024190991"/>
      <normalised-error channel="G1" parameter="alpha_z" value="0.2174523071448496"/>
      <normalised-error channel="G2" parameter="mu" value="0.005606778500036041"/>
      <normalised-error channel="G2" parameter="beta" value="0.9999790562270001"/>
      <normalised-error channel="G2" parameter="tau" value="0.0009893947233458225"/>
      <normalised-error channel="G2" parameter="rho" value="0.0009893811155933599"/>
      <normalised-error channel="G2" parameter="epsilon" value="0.000989381104918195"/>
      <normalised-error channel="G2" parameter="alpha_x" value="0.7981888674855294"/>
      <normalised-error channel="G2" parameter="alpha_z" value="0.4858757729120513"/>
      <normalised-error channel="G3" parameter="mu" value="0.0055603263120285315"/>
      <normalised-error channel="G3" parameter="beta" value="0.9516296365625485"/>
      <normalised-error channel="G3" parameter="tau" value="0.0009811962898189153"/>
      <normalised-error channel="G3" parameter="rho" value="0.000981182477895392"/>
      <normalised-error channel="G3" parameter="epsilon" value="0.0009811824607928558"/>
      <normalised-error channel="G3" parameter="alpha_x" value="0.7982262197167649"/>
      <normalised-error channel="G3" parameter="alpha_z" value="0.21739896438193498"/>
      <normalised-error channel="G4" parameter="mu" value="0.005521461258866747"/>
      <normalised-error channel="G4" parameter="beta" value="1.0"/>
      <normalised-error channel="G4" parameter="tau" value="0.000974340065088764"/>
      <normalised-error channel="G4" parameter="rho" value="0.0009743261492022724"/>
      <normalised-error channel="G4" parameter="epsilon" value="0.0009743261603565283"/>
      <normalised-error channel="G4" parameter="alpha_x" value="0.7982804660606363"/>
      <normalised-error channel="G4" parameter="alpha_z" value="0.48582731815820246"/>
    </table>
  </canonical>
  <noise>
    <channels>
      <noise-channel channel="G1" averaging-time="10.0" budget-value="0.15431965374431444">
        <taus>0.02 0.04 0.08 0.16 0.32 0.64 1.28</taus>
        <sigma-of-mean>3.533355106443868 2.5062622089508912 1.7673359353428104 1.272702235080569 0.8728483119442306 0.5884843487063345 0.39940285972268186</sigma-of-mean>
        <allan-deviation>3.582480095967799 2.4836230336011704 1.774198109689384 1.2291439037514587 0.8639430579978183 0.6352827618311438 0.4313365450456463</allan-deviation>
      </noise-channel>
      <noise-channel channel="G2" averaging-time="10.0" budget-value="0.15327852055759145">
        <taus>0.02 0.04 0.08 0.16 0.32 0.64 1.28</taus>
        <sigma-of-mean>3.5399457178094798 2.5062930764807816 1.8137163333057962 1.2528352676493317 0.886585314552987 0.618126384781795 0.4030687062942485</sigma-of-mean>
        <allan-deviation>3.536838656631728 2.5184169535107968 1.7555664211310391 1.2390177532540432 0.8824235509183658 0.6390776619362608 0.4284264893217168</allan-deviation>
      </noise-channel>
      <noise-channel channel="G3" averaging-time="10.0" budget-value="0.15194676898253962">
        <taus>0.02 0.04 0.08 0.16 0.32 0.64 1.28</taus>
        <sigma-of-mean>3.565719011180951 2.498086647314131 1.7485587545354058 1.2517054714466647 0.8918896155004729 0.6264315058216896 0.4718444171815742</sigma-of-mean>
        <allan-deviation>3.5147042635835213 2.508549529789076 1.7551414942571784 1.212820113001617 0.8888018692943598 0.6523289549683118 0.4247041305080189</allan-deviation>
      </noise-channel>
      <noise-channel channel="G4" averaging-time="10.0" budget-value="0.1509502624367672">
        <taus>0.02 0.04 0.08 0.16 0.32 0.64 1.28</taus>
        <sigma-of-mean>3.4899769153056717 2.444013946713044 1.7358070532117738 1.2241246083949762 0.8682509869799832 0.6306665256400841 0.4332940437766153</sigma-of-mean>
        <allan-deviation>3.528119110085823 2.4613029319157516 1.7332455910742657 1.2065871712143676 0.8808260672885561 0.6035965172545623 0.4219188100375557</allan-deviation>
      </noise-channel>
    </channels>
  </noise>
  <budget monte-carlo-runs="0">
    <entries>
      <budget-entry position="S01" channel="G1" sigma-stand="0.00038999874610072473" sigma-channel="0.03970689770560795" sigma-noise="0.15431965374431444" total="0.15934662015929513">
        <stand>3.63716263787805e-08 2.3866790656456568e-05 0.0 5.7419581077643956e-05 0.00024362773560965883 0.00017182386776374065 0.00024362773560965883 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00017632028227439547 0.019143327478409047 0.0200559735693701 0.018827972512073805 0.00024545903362822315 0.000196368269120065</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G2" sigma-stand="0.00019975620486338482" sigma-channel="0.040444315902424484" sigma-noise="0.15327852055759145" total="0.15852472190696462">
        <stand>3.2403269239811087e-08 4.6836764721383985e-05 0.0 6.189680659246688e-05 2.838634889817991e-08 0.00018405879909411983 2.838634889817991e-08 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00034699392684607025 0.0193740053519807 0.019920996868127604 0.01982705778806457 2.925832327108642e-08 2.2971701886831026e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G3" sigma-stand="0.0003902264988172249" sigma-channel="0.03947121775420445" sigma-noise="0.15194676898253962" total="0.15699028604328827">
        <stand>5.824977360395506e-08 2.3856969252084256e-05 0.0 5.742834128935298e-05 0.0002436627760251677 0.00017223951573431157 0.0002436627760251677 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00017189381116190208 0.01878792604121057 0.01894972377158403 0.019946085851549895 0.0002535996807241484 0.0001277888551371375</channel-parameters>
      </budget-entry>
      <budget-entry position="S01" channel="G4" sigma-stand="0.0005589893519474346" sigma-channel="0.03898384598055864" sigma-noise="0.1509502624367672" total="0.1559039269751099">
        <stand>1.290268157647945e-07 8.947411095483077e-07 0.0 0.0001767483082493062 1.9403031344139092e-08 0.0005303096389460535 1.9403031344139092e-08 0.0</stand>
        <channel-parameters>0.020902408892138093 7.828340910255993e-06 0.01993246392027289 0.018352583180109412 0.018668386204874193 1.9423463328214524e-08 0.0004476805203861175</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G1" sigma-stand="0.0001767324524759602" sigma-channel="0.03970632636252217" sigma-noise="0.15431965374431444" total="0.15934609853815682">
        <stand>3.63716263787805e-08 8.935770109355019e-07 0.0 0.00017672955673223782 2.505063738976373e-08 4.7167526511972533e-07 2.505063738976373e-08 0.0</stand>
        <channel-parameters>0.021290989038818188 4.545979223522762e-06 0.019143327478409047 0.0200559735693701 0.018827972512073805 2.5238937718135e-08 0.0002907002118897113</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G2" sigma-stand="0.0004995968231676957" sigma-channel="0.0404440159196022" sigma-noise="0.15327852055759145" total="0.15852530676524407">
        <stand>3.2403269239811087e-08 2.385869482630183e-05 0.0 5.7438389696290145e-05 0.00024367590504473235 0.0003563322681723136 0.00024367590504473235 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00017778474958594798 0.0193740053519807 0.019920996868127604 0.01982705778806457 0.0002511611630205276 4.447502835055831e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G3" sigma-stand="7.761765738413007e-05" sigma-channel="0.03947134528539881" sigma-noise="0.15194676898253962" total="0.1569898523069984">
        <stand>5.824977360395506e-08 4.683302551331255e-05 0.0 6.189639731552101e-05 2.0158865774630426e-08 1.5894430306847603e-08 2.0158865774630426e-08 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00034034756778434587 0.01878792604121057 0.01894972377158403 0.019946085851549895 2.0980972176395116e-08 6.649393874047784e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S02" channel="G4" sigma-stand="0.0005007552935007143" sigma-channel="0.03898364124414997" sigma-noise="0.1509502624367672" total="0.15590367785990633">
        <stand>1.290268157647945e-07 2.3869520939356012e-05 0.0 5.743019871270555e-05 0.00024364999409005157 0.0003579905394376334 0.00024364999409005157 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00018357962554473603 0.01993246392027289 0.018352583180109412 0.018668386204874193 0.00024390656496863907 0.0003021993662377358</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G1" sigma-stand="0.00039041860182634734" sigma-channel="0.0397068976447101" sigma-noise="0.15431965374431444" total="0.1593466211722647">
        <stand>3.63716263787805e-08 2.3862066773314694e-05 0.0 5.744411427492966e-05 0.00024362773560965883 0.00017276721829398016 0.00024362773560965883 0.0</stand>
        <channel-parameters>0.021290989038818188 0.000176284961063053 0.019143327478409047 0.0200559735693701 0.018827972512073805 0.00024545903362822315 0.00019638766619184893</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G2" sigma-stand="0.0005573723045984474" sigma-channel="0.04044287555344116" sigma-noise="0.15327852055759145" total="0.15852520844093235">
        <stand>3.2403269239811087e-08 8.859778407258437e-07 0.0 0.00017674578597792943 2.8386348898150064e-08 0.0005286057372505075 2.8386348898150064e-08 0.0</stand>
        <channel-parameters>0.021686662633981182 8.61499084172477e-06 0.0193740053519807 0.019920996868127604 0.01982705778806457 2.925832327105566e-08 6.597334545705204e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G3" sigma-stand="0.00039023785851233624" sigma-channel="0.0394712178427584" sigma-noise="0.15194676898253962" total="0.1569902860937898">
        <stand>5.824977360395506e-08 2.3860770677361804e-05 0.0 5.740859882039261e-05 0.0002436627760251677 0.00017227130459492528 0.0002436627760251677 0.0</stand>
        <channel-parameters>0.021164647504298636 0.0001719216821055158 0.01878792604121057 0.01894972377158403 0.019946085851549895 0.0002535996807241484 0.00012777871379512798</channel-parameters>
      </budget-entry>
      <budget-entry position="S03" channel="G4" sigma-stand="0.00020123545558860901" sigma-channel="0.03898324556465116" sigma-noise="0.1509502624367672" total="0.15590290459190095">
        <stand>1.290268157647945e-07 4.6840641874132756e-05 0.0 6.18689085770261e-05 1.9403031344109254e-08 0.0001856714399292132 1.9403031344109254e-08 0.0</stand>
        <channel-parameters>0.020902408892138093 0.0003593029205529042 0.01993246392027289 0.018352583180109412 0.018668386204874193 1.9423463328184652e-08 0.0001567413809848105</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G1" sigma-stand="7.759609108504504e-05" sigma-channel="0.03970691862320749" sigma-noise="0.15431965374431444" total="0.15934616700588838">
        <stand>3.63716263787805e-08 4.6835280418835763e-05 0.0 6.18658613796642e-05 2.5050637389793565e-08 4.7167526511976747e-07 2.5050637389793565e-08 0.0</stand>
        <channel-parameters>0.021290989038818188 0.0003480592641139257 0.019143327478409047 0.0200559735693701 0.018827972512073805 2.523893771816506e-08 0.00010205572342220259</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G2" sigma-stand="0.0004995938834416729" sigma-channel="0.040444016087389914" sigma-noise="0.15327852055759145" total="0.15852530679878657">
        <stand>3.2403269239811087e-08 2.3864047735807996e-05 0.0 5.7410589689172425e-05 0.00024367590504473235 0.0003563322681723137 0.00024367590504473235 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00017782416810184696 0.0193740053519807 0.019920996868127604 0.01982705778806457 0.0002511611630205276 4.4470018993324755e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G3" sigma-stand="0.0001767355644331385" sigma-channel="0.039470274911539815" sigma-noise="0.15194676898253962" total="0.15698966348548407">
        <stand>5.824977360395506e-08 8.847144161335131e-07 0.0 0.00017673333742526662 2.0158865774660264e-08 1.589443030688979e-08 2.0158865774660264e-08 0.0</stand>
        <channel-parameters>0.021164647504298636 3.4679254830719674e-06 0.01878792604121057 0.01894972377158403 0.019946085851549895 2.0980972176426172e-08 0.0001890736301917876</channel-parameters>
      </budget-entry>
      <budget-entry position="S04" channel="G4" sigma-stand="0.0005007572987755081" sigma-channel="0.03898364129196388" sigma-noise="0.1509502624367672" total="0.15590367787830306">
        <stand>1.290268157647945e-07 2.386586204432506e-05 0.0 5.744920095957453e-05 0.00024364999409005157 0.0003579905394376333 0.00024364999409005157 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00018355163591842415 0.01993246392027289 0.018352583180109412 0.018668386204874193 0.00024390656496863907 0.00030222253513319215</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G1" sigma-stand="0.0003899987461007246" sigma-channel="0.03970691856687903" sigma-noise="0.15431965374431444" total="0.15934662535762664">
        <stand>3.6371626378780484e-08 2.386679065645657e-05 0.0 5.741958107764394e-05 0.00024362773560965883 0.00017182386776374062 0.00024362773560965877 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00018095721894858263 0.019143327478409047 0.020055973569370104 0.018827972512073802 0.0002454590336282231 0.000196368269120065</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G2" sigma-stand="0.00019975620486338484" sigma-channel="0.040444277522851395" sigma-noise="0.15327852055759145" total="0.15852471211521182">
        <stand>3.240326923981106e-08 4.6836764721383985e-05 0.0 6.18968065924669e-05 2.838634889817991e-08 0.00018405879909411986 2.8386348898179942e-08 0.0</stand>
        <channel-parameters>0.021686662633981182 0.0003424913365102646 0.019374005351980698 0.019920996868127608 0.019827057788064574 2.9258323271086456e-08 2.2971701886831026e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G3" sigma-stand="0.0003902264988172249" sigma-channel="0.03947124191969163" sigma-noise="0.15194676898253962" total="0.1569902921190876">
        <stand>5.824977360395506e-08 2.385696925208426e-05 0.0 5.742834128935297e-05 0.0002436627760251677 0.00017223951573431154 0.00024366277602516764 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00017735604109490644 0.01878792604121057 0.018949723771584027 0.0199460858515499 0.00025359968072414835 0.0001277888551371375</channel-parameters>
      </budget-entry>
      <budget-entry position="S05" channel="G4" sigma-stand="0.0005589893519474346" sigma-channel="0.038983845458004304" sigma-noise="0.1509502624367672" total="0.15590392684444496">
        <stand>1.290268157647945e-07 8.947411095483133e-07 0.0 0.0001767483082493062 1.9403031344139092e-08 0.0005303096389460535 1.9403031344139205e-08 0.0</stand>
        <channel-parameters>0.020902408892138093 4.532170163858393e-06 0.019932463920272894 0.01835258318010941 0.01866838620487419 1.9423463328214636e-08 0.0004476805203861175</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G1" sigma-stand="7.759609108504504e-05" sigma-channel="0.03970695953996902" sigma-noise="0.15431965374431444" total="0.1593461772017992">
        <stand>3.6371626378780484e-08 4.6835280418835763e-05 0.0 6.18658613796642e-05 2.5050637389754998e-08 4.716752651197563e-07 2.505063738977783e-08 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00035269620078811286 0.019143327478409047 0.020055973569370104 0.018827972512073802 2.5238937718149203e-08 0.00010205572342220259</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G2" sigma-stand="0.0004995938834416729" sigma-channel="0.04044399654103947" sigma-noise="0.15327852055759145" total="0.15852530181199456">
        <stand>3.240326923981106e-08 2.3864047735808e-05 0.0 5.7410589689172385e-05 0.00024367590504473235 0.0003563322681723137 0.00024367590504473235 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00017332157776604133 0.019374005351980698 0.019920996868127608 0.019827057788064574 0.0002511611630205276 4.447001899332475e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G3" sigma-stand="0.0001767355644331385" sigma-channel="0.03947027576941537" sigma-noise="0.15194676898253962" total="0.15698966370117076">
        <stand>5.824977360395506e-08 8.847144161335131e-07 0.0 0.00017673333742526662 2.0158865774579488e-08 1.589443030687854e-08 2.0158865774644567e-08 0.0</stand>
        <channel-parameters>0.021164647504298636 8.930155416076333e-06 0.01878792604121057 0.018949723771584027 0.0199460858515499 2.0980972176409837e-08 0.0001890736301917876</channel-parameters>
      </budget-entry>
      <budget-entry position="S06" channel="G4" sigma-stand="0.0005007572987755082" sigma-channel="0.03898362591153095" sigma-noise="0.1509502624367672" total="0.15590367403243374">
        <stand>1.290268157647945e-07 2.3865862044325055e-05 0.0 5.744920095957457e-05 0.00024364999409005157 0.0003579905394376334 0.00024364999409005157 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00018025546517202654 0.019932463920272894 0.01835258318010941 0.01866838620487419 0.00024390656496863907 0.0003022225351331922</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G1" sigma-stand="0.0003904186018263474" sigma-channel="0.03970691850185643" sigma-noise="0.15431965374431444" total="0.15934662636956837">
        <stand>3.6371626378780484e-08 2.3862066773314698e-05 0.0 5.744411427492964e-05 0.00024362773560965883 0.0001727672182939802 0.00024362773560965888 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00018092189773724022 0.019143327478409047 0.020055973569370104 0.018827972512073802 0.0002454590336282232 0.0001963876661918489</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G2" sigma-stand="0.0005573723045984473" sigma-channel="0.04044287484495754" sigma-noise="0.15327852055759145" total="0.15852520826018435">
        <stand>3.240326923981106e-08 8.859778407258353e-07 0.0 0.00017674578597792943 2.838634889820975e-08 0.0005286057372505074 2.8386348898209714e-08 0.0</stand>
        <channel-parameters>0.021686662633981182 4.112400505919139e-06 0.019374005351980698 0.019920996868127608 0.019827057788064574 2.9258323271117148e-08 6.597334545705204e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G3" sigma-stand="0.0003902378585123363" sigma-channel="0.03947124201210245" sigma-noise="0.15194676898253962" total="0.15699029217055888">
        <stand>5.824977360395506e-08 2.3860770677361794e-05 0.0 5.740859882039265e-05 0.0002436627760251677 0.0001722713045949253 0.00024366277602516775 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00017738391203852004 0.01878792604121057 0.018949723771584027 0.0199460858515499 0.00025359968072414846 0.00012777871379512795</channel-parameters>
      </budget-entry>
      <budget-entry position="S07" channel="G4" sigma-stand="0.00020123545558860896" sigma-channel="0.03898321532366313" sigma-noise="0.1509502624367672" total="0.15590289703019813">
        <stand>1.290268157647945e-07 4.684064187413276e-05 0.0 6.186890857702607e-05 1.940303134416893e-08 0.00018567143992921314 1.9403031344168818e-08 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00035600674980650656 0.019932463920272894 0.01835258318010941 0.01866838620487419 1.942346332824428e-08 0.00015674138098481041</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G1" sigma-stand="0.0001767324524759602" sigma-channel="0.03970632716415786" sigma-noise="0.15431965374431444" total="0.15934609873791075">
        <stand>3.6371626378780484e-08 8.935770109355019e-07 0.0 0.00017672955673223782 2.5050637389725163e-08 4.716752651197985e-07 2.5050637389660127e-08 0.0</stand>
        <channel-parameters>0.021290989038818188 9.182915897709879e-06 0.019143327478409047 0.020055973569370104 0.018827972512073802 2.523893771803062e-08 0.0002907002118897113</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G2" sigma-stand="0.0004995968231676958" sigma-channel="0.040443996377640096" sigma-noise="0.15327852055759145" total="0.15852530177957166">
        <stand>3.240326923981106e-08 2.3858694826301815e-05 0.0 5.7438389696290165e-05 0.00024367590504473235 0.00035633226817231373 0.00024367590504473235 0.0</stand>
        <channel-parameters>0.021686662633981182 0.0001732821592501423 0.019374005351980698 0.019920996868127608 0.019827057788064574 0.0002511611630205276 4.4475028350558314e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G3" sigma-stand="7.761765738413007e-05" sigma-channel="0.03947139276220786" sigma-noise="0.15194676898253962" total="0.15698986424391378">
        <stand>5.824977360395506e-08 4.683302551331255e-05 0.0 6.189639731552101e-05 2.015886577454965e-08 1.589443030692073e-08 2.0158865774526764e-08 0.0</stand>
        <channel-parameters>0.021164647504298636 0.0003458097977173502 0.01878792604121057 0.018949723771584027 0.0199460858515499 2.0980972176287225e-08 6.649393874047784e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S08" channel="G4" sigma-stand="0.0005007552935007142" sigma-channel="0.038983625861350416" sigma-noise="0.1509502624367672" total="0.15590367401344526">
        <stand>1.290268157647945e-07 2.386952093935602e-05 0.0 5.743019871270553e-05 0.00024364999409005157 0.0003579905394376333 0.00024364999409005157 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00018028345479833844 0.019932463920272894 0.01835258318010941 0.01866838620487419 0.00024390656496863907 0.00030219936623773573</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G1" sigma-stand="5.10293635753456e-05" sigma-channel="0.03955552067170244" sigma-noise="0.15431965374431444" total="0.15930849742361683">
        <stand>1.1549642987041733e-07 4.998973244046516e-05 0.0 3.159078101424626e-06 2.505063738976373e-08 9.736856703738686e-06 4.716752651197579e-07 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00037668071025737863 0.0270688692441553 0.014181223875846742 0.013317668399085455 4.7522074805197866e-07 5.330387060394062e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G2" sigma-stand="0.000507585988852439" sigma-channel="0.0406848081408342" sigma-noise="0.15327852055759145" total="0.15858693553164002">
        <stand>4.290483725414683e-08 1.6247026167100356e-05 0.0 8.434805219019136e-05 0.00024367590504473235 0.0002528128604931611 0.0003563322681723137 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00011717822479880337 3.1923503858067286e-06 0.024395015163519978 0.024283244297312507 0.0003672781142619399 3.0408623108116588e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G3" sigma-stand="0.0005234754940966896" sigma-channel="0.0391483010564071" sigma-noise="0.15194676898253962" total="0.15690979608179112">
        <stand>1.6704124001152313e-07 1.7508018455111085e-05 0.0 0.0001655695967017721 2.0158865774630426e-08 0.0004962930004501098 1.5894430306836158e-08 0.0</stand>
        <channel-parameters>0.021164647504298636 0.0001264568296676574 0.026576339231272634 0.013394432458942555 0.01410274335712347 1.6542627137636926e-08 0.0001765849995971646</channel-parameters>
      </budget-entry>
      <budget-entry position="S09" channel="G4" sigma-stand="0.0005084599339837602" sigma-channel="0.03827814810971998" sigma-noise="0.1509502624367672" total="0.15572879272614623">
        <stand>1.3514747372444998e-07 1.624470926501907e-05 0.0 8.438632593297401e-05 0.00024364999409005157 0.00025223797824956717 0.0003579905394376334 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00012331565364990672 2.244383955778456e-06 0.02247761343279827 0.02286650097263674 0.00035836751439949436 0.0002057031515173895</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G1" sigma-stand="0.0004009190163400848" sigma-channel="0.039555552070426395" sigma-noise="0.15431965374431444" total="0.15930900152665253">
        <stand>1.1549642987041733e-07 3.374691869108491e-05 0.0 8.119697860457674e-05 0.00017229554302886042 0.00025336459231339745 0.00024315606034453903 0.0</stand>
        <channel-parameters>0.021290989038818188 0.0002552306574072895 0.0270688692441553 0.014181223875846742 0.013317668399085455 0.0002449838128801712 0.00013871274642823854</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G2" sigma-stand="0.00048510067558740636" sigma-channel="0.04068497518797992" sigma-noise="0.15327852055759145" total="0.15858690801272338">
        <stand>4.290483725414683e-08 2.2979325196124066e-05 0.0 0.00011931183416889879 0.00017227346907819382 0.00025284124684205923 0.00035630388182341554 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00016675448533642277 3.1923503858067286e-06 0.024395015163519978 0.024283244297312507 0.0003672488559386688 2.1504497836146066e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G3" sigma-stand="0.00040075886173102337" sigma-channel="0.039149393325026295" sigma-noise="0.15194676898253962" total="0.15690970718733793">
        <stand>1.6704124001152313e-07 3.375131086394917e-05 0.0 8.121105410724239e-05 0.0001722554101646184 0.000252630224424942 0.00024367867045547455 0.0</stand>
        <channel-parameters>0.021164647504298636 0.0002455479215015055 0.026576339231272634 0.013394432458942555 0.01410274335712347 0.00025361622335128605 8.98929149241697e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S10" channel="G4" sigma-stand="0.0004860167849211782" sigma-channel="0.038278080947871676" sigma-noise="0.1509502624367672" total="0.15572870455730356">
        <stand>1.3514747372444998e-07 2.297563787060576e-05 0.0 0.0001193021407360514 0.00017231909950842015 0.00025221857521822295 0.0003579711364062892 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00017671013305875342 2.244383955778456e-06 0.02247761343279827 0.02286650097263674 0.00035834809093616613 0.00014548652552800537</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G1" sigma-stand="0.0005241409829323628" sigma-channel="0.039554888595862175" sigma-noise="0.15431965374431444" total="0.15930919454747788">
        <stand>1.1549642987041733e-07 1.7499381058562786e-05 0.0 0.00016557756850786384 2.5050637389784833e-08 0.0004969923279230564 4.7167526511972803e-07 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00013374528334585776 0.0270688692441553 0.014181223875846742 0.013317668399085455 4.752207480519486e-07 0.0002720757087242991</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G2" sigma-stand="0.0005076171612402651" sigma-channel="0.040684822464010145" sigma-noise="0.15327852055759145" total="0.1585869393059668">
        <stand>4.290483725414683e-08 1.623916265551036e-05 0.0 8.436697642279011e-05 0.00024367590504473235 0.0002528696331909574 0.0003563322681723137 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00012204819013030326 3.1923503858067286e-06 0.024395015163519978 0.024283244297312507 0.0003672781142619399 3.041597521018773e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G3" sigma-stand="5.088523122776786e-05" sigma-channel="0.03914939659147871" sigma-noise="0.15194676898253962" total="0.1569092044687529">
        <stand>1.6704124001152313e-07 4.99908018475097e-05 0.0 3.127746018326976e-06 2.015886577460933e-08 8.967448399774206e-06 1.5894430306865996e-08 0.0</stand>
        <channel-parameters>0.021164647504298636 0.0003646111423917399 0.026576339231272634 0.013394432458942555 0.01410274335712347 1.654262713766799e-08 3.190688909165231e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S11" channel="G4" sigma-stand="0.0005084387091273938" sigma-channel="0.03827815424510742" sigma-noise="0.1509502624367672" total="0.15572879416492658">
        <stand>1.3514747372444998e-07 1.625008424164614e-05 0.0 8.43733905787446e-05 0.00024364999409005157 0.00025219917218687884 0.0003579905394376334 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00012526134012476534 2.244383955778456e-06 0.02247761343279827 0.02286650097263674 0.00035836751439949436 0.0002056692398626857</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G1" sigma-stand="0.00040149642116016495" sigma-channel="0.0395555576724104" sigma-noise="0.15431965374431444" total="0.15930900437174508">
        <stand>1.1549642987041733e-07 3.374219480794303e-05 0.0 8.122151180186246e-05 0.00017229554302886042 0.0002533645923133975 0.00024409941087477857 0.0</stand>
        <channel-parameters>0.021290989038818188 0.000255195336195947 0.0270688692441553 0.014181223875846742 0.013317668399085455 0.0002459342543762751 0.00013869334935645464</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G2" sigma-stand="0.00048514665837980856" sigma-channel="0.04068499596421074" sigma-noise="0.15327852055759145" total="0.15858691348346485">
        <stand>4.290483725414683e-08 2.2971461684534073e-05 0.0 0.00011933075840149757 0.0001722734690781938 0.00025284124684205923 0.00035636065452121187 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00017162445066792265 3.1923503858067286e-06 0.024395015163519978 0.024283244297312507 0.000367307372585211 2.149714573407494e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G3" sigma-stand="0.00040074321471906567" sigma-channel="0.039149392912625085" sigma-noise="0.15194676898253962" total="0.1569097070444799">
        <stand>1.6704124001152313e-07 3.374750943867163e-05 0.0 8.123079657620274e-05 0.0001722554101646184 0.00025263022442494195 0.00024364688159486092 0.0</stand>
        <channel-parameters>0.021164647504298636 0.0002455200505578918 0.026576339231272634 0.013394432458942555 0.01410274335712347 0.0002535831380970108 8.988277358216014e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S12" channel="G4" sigma-stand="0.0004860482890329226" sigma-channel="0.03827807224990838" sigma-noise="0.1509502624367672" total="0.15572870251767132">
        <stand>1.3514747372444998e-07 2.2970262893978683e-05 0.0 0.00011931507609028085 0.00017231909950842018 0.00025221857521822295 0.00035800994246897754 0.0</stand>
        <channel-parameters>0.020902408892138093 0.0001747644465838948 2.244383955778456e-06 0.02247761343279827 0.02286650097263674 0.0003583869378628226 0.00014545261387330168</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G1" sigma-stand="0.0005241409829323627" sigma-channel="0.03955487318896915" sigma-noise="0.15431965374431444" total="0.15930919072210029">
        <stand>1.1549642987041733e-07 1.7499381058562786e-05 0.0 0.00016557756850786378 2.5050637389733895e-08 0.0004969923279230563 4.716752651197138e-07 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00012910834667167074 0.0270688692441553 0.014181223875846742 0.013317668399085455 4.7522074805193435e-07 0.0002720757087242991</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G2" sigma-stand="0.0005076171612402651" sigma-channel="0.04068480920608258" sigma-noise="0.15327852055759145" total="0.1585869359047009">
        <stand>4.2904837254146866e-08 1.623916265551036e-05 0.0 8.436697642279013e-05 0.00024367590504473235 0.0002528696331909574 0.0003563322681723137 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00011754559979449761 3.192350385812457e-06 0.024395015163519978 0.024283244297312507 0.0003672781142619399 3.0415975210187716e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G3" sigma-stand="5.088523122776788e-05" sigma-channel="0.039149447844032646" sigma-noise="0.15194676898253962" total="0.15690921725645263">
        <stand>1.6704124001152313e-07 4.99908018475097e-05 0.0 3.127746018327009e-06 2.0158865774600584e-08 8.967448399774304e-06 1.5894430306880134e-08 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00037007337232474423 0.026576339231272634 0.013394432458942555 0.01410274335712347 1.6542627137682706e-08 3.1906889091652656e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S13" channel="G4" sigma-stand="0.0005084387091273938" sigma-channel="0.03827814360064301" sigma-noise="0.1509502624367672" total="0.15572879154851643">
        <stand>1.3514747372444998e-07 1.6250084241646145e-05 0.0 8.437339057874457e-05 0.00024364999409005157 0.00025219917218687884 0.0003579905394376334 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00012196516937836774 2.2443839557794664e-06 0.02247761343279827 0.02286650097263674 0.00035836751439949436 0.00020566923986268563</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G1" sigma-stand="0.00040091901634008484" sigma-channel="0.03955552242254682" sigma-noise="0.15431965374431444" total="0.15930899416524907">
        <stand>1.1549642987041733e-07 3.374691869108491e-05 0.0 8.119697860457678e-05 0.00017229554302886037 0.00025336459231339745 0.00024315606034453914 0.0</stand>
        <channel-parameters>0.021290989038818188 0.0002505937207331024 0.0270688692441553 0.014181223875846742 0.013317668399085455 0.0002449838128801713 0.00013871274642823854</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G2" sigma-stand="0.00048510067558740636" sigma-channel="0.04068499389177943" sigma-noise="0.15327852055759145" total="0.15858691281112566">
        <stand>4.2904837254146866e-08 2.2979325196124066e-05 0.0 0.00011931183416889876 0.00017227346907819387 0.00025284124684205923 0.00035630388182341554 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00017125707567222843 3.192350385812457e-06 0.024395015163519978 0.024283244297312507 0.0003672488559386688 2.150449783614607e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G3" sigma-stand="0.0004007588617310234" sigma-channel="0.03914942796557803" sigma-noise="0.15194676898253962" total="0.1569097158302522">
        <stand>1.6704124001152313e-07 3.375131086394916e-05 0.0 8.12110541072424e-05 0.00017225541016461845 0.000252630224424942 0.0002436786704554746 0.0</stand>
        <channel-parameters>0.021164647504298636 0.0002510101514345098 0.026576339231272634 0.013394432458942555 0.01410274335712347 0.0002536162233512861 8.989291492416971e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S14" channel="G4" sigma-stand="0.0004860167849211782" sigma-channel="0.03827806587306908" sigma-noise="0.1509502624367672" total="0.15572870085192111">
        <stand>1.3514747372444998e-07 2.297563787060576e-05 0.0 0.00011930214073605144 0.00017231909950842013 0.00025221857521822295 0.0003579711364062892 0.0</stand>
        <channel-parameters>0.020902408892138093 0.0001734139623123558 2.2443839557794664e-06 0.02247761343279827 0.02286650097263674 0.00035834809093616613 0.00014548652552800545</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G1" sigma-stand="5.102936357534558e-05" sigma-channel="0.03955547678667849" sigma-noise="0.15431965374431444" total="0.1593084865271857">
        <stand>1.1549642987041733e-07 4.998973244046516e-05 0.0 3.1590781014245935e-06 2.5050637389712792e-08 9.736856703738587e-06 4.7167526511968393e-07 0.0</stand>
        <channel-parameters>0.021290989038818188 0.0003720437735831916 0.0270688692441553 0.014181223875846742 0.013317668399085455 4.752207480519042e-07 5.330387060394008e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G2" sigma-stand="0.000507585988852439" sigma-channel="0.040684821358104716" sigma-noise="0.15327852055759145" total="0.15858693892247544">
        <stand>4.2904837254146866e-08 1.6247026167100366e-05 0.0 8.434805219019136e-05 0.00024367590504473235 0.0002528128604931611 0.0003563322681723137 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00012168081513460905 3.192350385812457e-06 0.024395015163519978 0.024283244297312507 0.0003672781142619399 3.0408623108116595e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G3" sigma-stand="0.0005234754940966896" sigma-channel="0.03914831908155958" sigma-noise="0.15194676898253962" total="0.156909800578988">
        <stand>1.6704124001152313e-07 1.7508018455111085e-05 0.0 0.00016556959670177218 2.015886577462168e-08 0.0004962930004501098 1.5894430306909975e-08 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00013191905960066168 0.026576339231272634 0.013394432458942555 0.01410274335712347 1.6542627137713758e-08 0.00017658499959716465</channel-parameters>
      </budget-entry>
      <budget-entry position="S15" channel="G4" sigma-stand="0.0005084599339837602" sigma-channel="0.038278158870474706" sigma-noise="0.1509502624367672" total="0.15572879537114084">
        <stand>1.3514747372444998e-07 1.624470926501906e-05 0.0 8.4386325932974e-05 0.00024364999409005157 0.00025223797824956717 0.0003579905394376334 0.0</stand>
        <channel-parameters>0.020902408892138093 0.0001266118243963043 2.2443839557794664e-06 0.02247761343279827 0.02286650097263674 0.00035836751439949436 0.00020570315151738962</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G1" sigma-stand="0.00040149642116016484" sigma-channel="0.03955552802867559" sigma-noise="0.15431965374431444" total="0.15930899701136983">
        <stand>1.1549642987041733e-07 3.374219480794304e-05 0.0 8.122151180186242e-05 0.00017229554302886037 0.0002533645923133974 0.00024409941087477854 0.0</stand>
        <channel-parameters>0.021290989038818188 0.0002505583995217599 0.0270688692441553 0.014181223875846742 0.013317668399085455 0.00024593425437627504 0.00013869334935645458</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G2" sigma-stand="0.0004851466583798086" sigma-channel="0.040684977219754934" sigma-noise="0.15327852055759145" total="0.1585869086746321">
        <stand>4.2904837254146866e-08 2.2971461684534066e-05 0.0 0.00011933075840149754 0.0001722734690781939 0.00025284124684205923 0.00035636065452121187 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00016712186033211696 3.192350385812457e-06 0.024395015163519978 0.024283244297312507 0.000367307372585211 2.149714573407495e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G3" sigma-stand="0.0004007432147190656" sigma-channel="0.03914942754928855" sigma-noise="0.15194676898253962" total="0.15690971568642395">
        <stand>1.6704124001152313e-07 3.374750943867162e-05 0.0 8.123079657620274e-05 0.00017225541016461845 0.000252630224424942 0.0002436468815948608 0.0</stand>
        <channel-parameters>0.021164647504298636 0.0002509822804908961 0.026576339231272634 0.013394432458942555 0.01410274335712347 0.0002535831380970107 8.98827735821602e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S16" channel="G4" sigma-stand="0.0004860482890329226" sigma-channel="0.038278087441000246" sigma-noise="0.1509502624367672" total="0.1557287062516382">
        <stand>1.3514747372444998e-07 2.297026289397869e-05 0.0 0.00011931507609028089 0.0001723190995084201 0.00025221857521822295 0.00035800994246897754 0.0</stand>
        <channel-parameters>0.020902408892138093 0.0001780606173302924 2.2443839557794664e-06 0.02247761343279827 0.02286650097263674 0.0003583869378628226 0.00014545261387330146</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G1" sigma-stand="0.0005095314341703409" sigma-channel="0.03985836044101455" sigma-noise="0.15431965374431444" total="0.1593847673119779">
        <stand>6.092358794666633e-08 1.624170596016337e-05 0.0 8.437667351710746e-05 0.00024362773560965883 0.0002533896429507872 0.0003587175461789883 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00012345365249499433 2.7833137564952212e-06 0.02456608394221366 0.02305919647067909 0.00036141394989467343 0.00013338692275393325</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G2" sigma-stand="0.0005236922845312283" sigma-channel="0.04020131822165702" sigma-noise="0.15327852055759145" total="0.1584636396928071">
        <stand>2.2858080815258252e-07 1.7508134223211202e-05 0.0 0.00016558281598806816 2.838634889817991e-08 0.0004965171518867916 2.6455675883279086e-07 0.0</stand>
        <channel-parameters>0.021686662633981182 0.0001300473129733412 0.027403977604598905 0.014086545498825011 0.014014462010479869 2.7268343671971675e-07 6.196849070370595e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G3" sigma-stand="0.000509450862379447" sigma-channel="0.039791077159461855" sigma-noise="0.15194676898253962" total="0.1570713531040103">
        <stand>6.375431554703528e-09 1.6244183874144222e-05 0.0 8.434195173812468e-05 0.0002436627760251677 0.00025261006555916737 0.00035913695042933834 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00012179728378649102 2.1987308200422693e-06 0.02320788074594275 0.02442580030462556 0.0003737830515224749 8.668971868495544e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S17" channel="G4" sigma-stand="5.083116123629814e-05" sigma-channel="0.03967559444970899" sigma-noise="0.1509502624367672" total="0.1560773433541">
        <stand>9.066092297186623e-09 4.9995036495646604e-05 0.0 3.1631935591754435e-06 1.9403031344139092e-08 8.568581128171422e-06 9.361857267565043e-07 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00038084804011433133 0.028183438343335518 0.01298147678148027 0.013201214441546181 9.371715588938375e-07 7.233484787482539e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G1" sigma-stand="0.0004871725173702284" sigma-channel="0.03985843653349377" sigma-noise="0.15431965374431444" total="0.1593847164307837">
        <stand>6.092358794666633e-08 2.2967381973162317e-05 0.0 0.00011930605926841427 0.00017229554302886037 0.00025336459231339745 0.0003587425968163781 0.0</stand>
        <channel-parameters>0.021290989038818188 0.0001737425814844354 2.7833137564952212e-06 0.02456608394221366 0.02305919647067909 0.0003614391888323916 9.430798231177366e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G2" sigma-stand="0.0004007427524498682" sigma-channel="0.04020263045481071" sigma-noise="0.15327852055759145" total="0.15846361397672243">
        <stand>2.2858080815258252e-07 3.374855217976347e-05 0.0 8.123920168513634e-05 0.00017227346907819382 0.00025284124684205923 0.0002434113482858996 0.0</stand>
        <channel-parameters>0.021686662633981182 0.000249640811179945 0.027403977604598905 0.014086545498825011 0.014014462010479869 0.0002508884795838079 3.155368686593701e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G3" sigma-stand="0.0004870863480732313" sigma-channel="0.03979118879928365" sigma-noise="0.15194676898253962" total="0.1570713104402073">
        <stand>6.375431554703528e-09 2.2971363370644606e-05 0.0 0.00011932158699231869 0.00017225541016461845 0.000252630224424942 0.000359157109295113 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00016571969372618714 2.1987308200422693e-06 0.02320788074594275 0.02442580030462556 0.0003738040324946514 6.128240906661068e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S18" channel="G4" sigma-stand="0.0003999431763628446" sigma-channel="0.03967591052652008" sigma-noise="0.1509502624367672" total="0.15607792784497634">
        <stand>9.066092297186623e-09 3.374581029479852e-05 0.0 8.122616582011834e-05 0.00017231909950842015 0.00025221857521822295 0.0002427138083632951 0.0</stand>
        <channel-parameters>0.020902408892138093 0.0002565455484138393 0.028183438343335518 0.01298147678148027 0.013201214441546181 0.00024296939340974526 0.00021290809602979185</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G1" sigma-stand="0.0005095039765511282" sigma-channel="0.03985834824133251" sigma-noise="0.15431965374431444" total="0.1593847641733505">
        <stand>6.092358794666633e-08 1.6248645421738994e-05 0.0 8.435997309218094e-05 0.00024362773560965883 0.0002533395416760077 0.0003587175461789883 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00011948177441652657 2.7833137564952212e-06 0.02456608394221366 0.02305919647067909 0.00036141394989467343 0.00013335839890997182</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G2" sigma-stand="5.092513748875695e-05" sigma-channel="0.04020275610895464" sigma-noise="0.15327852055759145" total="0.1584631473133413">
        <stand>2.2858080815258252e-07 4.999432304582192e-05 0.0 3.132212624913299e-06 2.8386348898201005e-08 9.165341797326883e-06 2.64556758832761e-07 0.0</stand>
        <channel-parameters>0.021686662633981182 0.0003692737279024479 0.027403977604598905 0.014086545498825011 0.014014462010479869 2.7268343671968594e-07 1.1438923854016287e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G3" sigma-stand="0.0005094729020307206" sigma-channel="0.039791060911579634" sigma-noise="0.15194676898253962" total="0.15707134905940104">
        <stand>6.375431554703528e-09 1.6238599518254406e-05 0.0 8.435539098197446e-05 0.0002436627760251677 0.0002526503832907166 0.00035913695042933834 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00011635702893759152 2.1987308200422693e-06 0.02320788074594275 0.02442580030462556 0.0003737830515224749 8.670459200304393e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S19" channel="G4" sigma-stand="0.0005230821941615557" sigma-channel="0.03967619467507033" sigma-noise="0.1509502624367672" total="0.15607836419121268">
        <stand>9.066092297186623e-09 1.7500242988981396e-05 0.0 0.00016559652295254314 1.940303134411799e-08 0.0004958685693082747 9.361857267564747e-07 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00013227104633965924 0.028183438343335518 0.01298147678148027 0.013201214441546181 9.371715588938078e-07 0.0004186058761675578</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G1" sigma-stand="0.00048713186247048584" sigma-channel="0.03985841902780032" sigma-noise="0.15431965374431444" total="0.1593847119287551">
        <stand>6.092358794666633e-08 2.2974321434737948e-05 0.0 0.00011928935884348776 0.00017229554302886037 0.00025336459231339745 0.0003586924955415986 0.0</stand>
        <channel-parameters>0.021290989038818188 0.0001697707034059676 2.7833137564952212e-06 0.02456608394221366 0.02305919647067909 0.0003613887109569554 9.433650615573505e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G2" sigma-stand="0.0004010591767785508" sigma-channel="0.040202634110648484" sigma-noise="0.15327852055759145" total="0.15846361570474762">
        <stand>2.2858080815258252e-07 3.375390508926966e-05 0.0 8.121140167801856e-05 0.00017227346907819382 0.0002528412468420592 0.00024394046180356511 0.0</stand>
        <channel-parameters>0.021686662633981182 0.000249680229695844 0.027403977604598905 0.014086545498825011 0.014014462010479869 0.00025143384645724725 3.1558696223170565e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G3" sigma-stand="0.0004870535913978359" sigma-channel="0.03979121145711932" sigma-noise="0.15194676898253962" total="0.15707131607858685">
        <stand>6.375431554703528e-09 2.2976947726534422e-05 0.0 0.00011930814774846893 0.00017225541016461848 0.000252630224424942 0.00035911679156356375 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00017115994857508674 2.1987308200422693e-06 0.02320788074594275 0.02442580030462556 0.00037376207055029854 6.129728238469915e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S20" channel="G4" sigma-stand="0.0004010786846321866" sigma-channel="0.03967592235431773" sigma-noise="0.1509502624367672" total="0.15607793376549425">
        <stand>9.066092297186623e-09 3.374946918982948e-05 0.0 8.120716357324936e-05 0.00017231909950842015 0.000252218575218223 0.00024458617981680807 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00025657353804015124 0.028183438343335518 0.01298147678148027 0.013201214441546181 0.0002448437365275329 0.00021293126492524838</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G1" sigma-stand="0.0005095039765511281" sigma-channel="0.039858362411009304" sigma-noise="0.15431965374431444" total="0.15938476771685112">
        <stand>6.092358794666634e-08 1.6248645421738997e-05 0.0 8.435997309218094e-05 0.00024362773560965883 0.00025333954167600765 0.0003587175461789883 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00012411871109071368 2.7833137564961915e-06 0.024566083942213664 0.023059196470679087 0.00036141394989467343 0.00013335839890997174</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G2" sigma-stand="5.0925137488756956e-05" sigma-channel="0.040202715003501595" sigma-noise="0.15327852055759145" total="0.15846313688472277">
        <stand>2.2858080815258252e-07 4.999432304582192e-05 0.0 3.1322126249133157e-06 2.8386348898150064e-08 9.16534179732693e-06 2.645567588328345e-07 0.0</stand>
        <channel-parameters>0.021686662633981182 0.0003647711375666422 0.027403977604598905 0.014086545498825008 0.014014462010479872 2.7268343671976175e-07 1.143892385401641e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G3" sigma-stand="0.0005094729020307207" sigma-channel="0.039791077259138004" sigma-noise="0.15194676898253962" total="0.15707135320074714">
        <stand>6.375431554703514e-09 1.62385995182544e-05 0.0 8.435539098197446e-05 0.0002436627760251677 0.00025265038329071665 0.00035913695042933834 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00012181925887059577 2.198730820047825e-06 0.023207880745942752 0.024425800304625555 0.0003737830515224749 8.670459200304392e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S21" channel="G4" sigma-stand="0.0005230821941615556" sigma-channel="0.03967620580063986" sigma-noise="0.1509502624367672" total="0.15607836701940941">
        <stand>9.06609229718659e-09 1.7500242988981396e-05 0.0 0.00016559652295254314 1.9403031344109254e-08 0.0004958685693082746 9.361857267565484e-07 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00013556721708605688 0.028183438343335518 0.012981476781480268 0.013201214441546183 9.371715588938816e-07 0.00041860587616755773</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G1" sigma-stand="0.00048717251737022844" sigma-channel="0.03985841659084109" sigma-noise="0.15431965374431444" total="0.159384711443588">
        <stand>6.092358794666634e-08 2.296738197316231e-05 0.0 0.00011930605926841427 0.00017229554302886042 0.00025336459231339745 0.00035874259681637817 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00016910564481024826 2.7833137564961915e-06 0.024566083942213664 0.023059196470679087 0.00036143918883239164 9.430798231177363e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G2" sigma-stand="0.0004007427524498682" sigma-channel="0.040202602747817034" sigma-noise="0.15327852055759145" total="0.15846360694738842">
        <stand>2.2858080815258252e-07 3.374855217976348e-05 0.0 8.123920168513631e-05 0.00017227346907819387 0.00025284124684205923 0.00024341134828589954 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00024513822084413936 0.027403977604598905 0.014086545498825008 0.014014462010479872 0.00025088847958380783 3.155368686593702e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G3" sigma-stand="0.0004870863480732313" sigma-channel="0.039791211922915036" sigma-noise="0.15194676898253962" total="0.15707131629816462">
        <stand>6.375431554703514e-09 2.2971363370644603e-05 0.0 0.0001193215869923187 0.0001722554101646184 0.000252630224424942 0.00035915710929511303 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00017118192365919146 2.198730820047825e-06 0.023207880745942752 0.024425800304625555 0.0003738040324946514 6.128240906661066e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S22" channel="G4" sigma-stand="0.0003999431763628446" sigma-channel="0.03967593197656524" sigma-noise="0.1509502624367672" total="0.15607793329770306">
        <stand>9.06609229718659e-09 3.374581029479853e-05 0.0 8.122616582011838e-05 0.00017231909950842013 0.00025221857521822295 0.0002427138083632951 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00025984171916023697 0.028183438343335518 0.012981476781480268 0.013201214441546183 0.00024296939340974526 0.0002129080960297919</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G1" sigma-stand="0.0005095314341703409" sigma-channel="0.039858346348706906" sigma-noise="0.15431965374431444" total="0.15938476378782568">
        <stand>6.092358794666634e-08 1.624170596016337e-05 0.0 8.437667351710748e-05 0.00024362773560965883 0.00025338964295078725 0.0003587175461789883 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00011881671582080725 2.7833137564961915e-06 0.024566083942213664 0.023059196470679087 0.00036141394989467343 0.0001333869227539333</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G2" sigma-stand="0.0005236922845312284" sigma-channel="0.04020130390836475" sigma-noise="0.15327852055759145" total="0.1584636360616074">
        <stand>2.2858080815258252e-07 1.7508134223211202e-05 0.0 0.00016558281598806816 2.8386348898128964e-08 0.0004965171518867917 2.645567588328046e-07 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00012554472263753556 0.027403977604598905 0.014086545498825008 0.014014462010479872 2.7268343671973094e-07 6.196849070370597e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G3" sigma-stand="0.0005094508623794469" sigma-channel="0.03979106081492003" sigma-noise="0.15194676898253962" total="0.15707134896342842">
        <stand>6.375431554703514e-09 1.6244183874144222e-05 0.0 8.434195173812467e-05 0.0002436627760251677 0.0002526100655591673 0.00035913695042933834 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00011633505385348674 2.198730820047825e-06 0.023207880745942752 0.024425800304625555 0.0003737830515224749 8.668971868495548e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S23" channel="G4" sigma-stand="5.0831161236298125e-05" sigma-channel="0.039675626226725866" sigma-noise="0.1509502624367672" total="0.1560773514319701">
        <stand>9.06609229718659e-09 4.9995036495646604e-05 0.0 3.163193559175427e-06 1.9403031344130357e-08 8.568581128171373e-06 9.361857267565185e-07 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00038414421086072894 0.028183438343335518 0.012981476781480268 0.013201214441546183 9.371715588938516e-07 7.233484787482456e-06</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G1" sigma-stand="0.00048713186247048584" sigma-channel="0.03985843904782145" sigma-noise="0.15431965374431444" total="0.15938471693529915">
        <stand>6.092358794666634e-08 2.297432143473794e-05 0.0 0.00011928935884348772 0.00017229554302886045 0.00025336459231339745 0.00035869249554159856 0.0</stand>
        <channel-parameters>0.021290989038818188 0.00017440764008015466 2.7833137564961915e-06 0.024566083942213664 0.023059196470679087 0.00036138871095695534 9.433650615573514e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G2" sigma-stand="0.0004010591767785509" sigma-channel="0.04020260639924255" sigma-noise="0.15327852055759145" total="0.15846360867429368">
        <stand>2.2858080815258252e-07 3.3753905089269645e-05 0.0 8.121140167801858e-05 0.00017227346907819387 0.0002528412468420593 0.00024394046180356511 0.0</stand>
        <channel-parameters>0.021686662633981182 0.00024517763936003834 0.027403977604598905 0.014086545498825008 0.014014462010479872 0.00025143384645724725 3.155869622317058e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G3" sigma-stand="0.00048705359139783585" sigma-channel="0.03979118833650424" sigma-noise="0.15194676898253962" total="0.15707131022139373">
        <stand>6.375431554703514e-09 2.2976947726534435e-05 0.0 0.00011930814774846894 0.00017225541016461837 0.000252630224424942 0.0003591167915635637 0.0</stand>
        <channel-parameters>0.021164647504298636 0.00016569771864208244 2.198730820047825e-06 0.023207880745942752 0.024425800304625555 0.00037376207055029844 6.12972823846991e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="S24" channel="G4" sigma-stand="0.00040107868463218647" sigma-channel="0.039675943806681796" sigma-noise="0.1509502624367672" total="0.15607793921881186">
        <stand>9.06609229718659e-09 3.374946918982948e-05 0.0 8.120716357324933e-05 0.00017231909950842013 0.0002522185752182229 0.0002445861798168081 0.0</stand>
        <channel-parameters>0.020902408892138093 0.00025986970878654885 0.028183438343335518 0.012981476781480268 0.013201214441546183 0.00024484373652753293 0.00021293126492524824</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G1" sigma-stand="1.0127433893468638" sigma-channel="1.535348943950963" sigma-noise="0.15431965374431444" total="1.8457410728184158">
        <stand>3.63716263787805e-08 2.386442871488563e-05 1.0077173122320207 5.7431847676286795e-05 1.710921501903823e-20 0.00021356964848641568 1.710921501903823e-20 0.10077173122320204</stand>
        <channel-parameters>0.021290989038818188 1.033464324260596 0.01914332747840905 0.02005597356937011 0.018827972512073812 1.723782135971266e-20 1.1347560805503532</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G2" sigma-stand="2.3073826176374626" sigma-channel="1.050848050765886" sigma-noise="0.15327852055759145" total="2.540037494770165">
        <stand>3.2403269239811087e-08 2.386137128105491e-05 1.007755143477853 5.742448969273129e-05 2.1121177697620672e-21 2.0732313924910653 1.2585731374109699e-20 0.10077551434778528</stand>
        <channel-parameters>0.02168666263398119 1.0176901209967621 0.019374005351980698 0.019920996868127604 0.01982705778806457 1.2972340982195394e-20 0.2587524331629135</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G3" sigma-stand="1.012506276234064" sigma-channel="1.2538268182176167" sigma-noise="0.15194676898253962" total="1.6187459560101813">
        <stand>5.824977360395506e-08 2.385886996472303e-05 1.007481383826987 5.7418470054872804e-05 1.4468195250998772e-20 0.0001714693006237975 1.4468195250998772e-20 0.10074813838269867</stand>
        <channel-parameters>0.02116464750429864 1.0131242044450923 0.01878792604121057 0.01894972377158403 0.019946085851549895 1.5058228245454067e-20 0.7376334927377436</channel-parameters>
      </budget-entry>
      <budget-entry position="D001" channel="G4" sigma-stand="2.30715598465135" sigma-channel="2.0450656420502074" sigma-noise="0.1509502624367672" total="3.086753666805386">
        <stand>1.290268157647945e-07 2.3867691491840534e-05 1.00768696593064 5.7439699836140045e-05 9.232103313847936e-21 2.0730126343377586 5.4657458300238315e-21 0.10076869659306398</stand>
        <channel-parameters>0.020902408892138086 1.057467113723247 0.01993246392027289 0.018352583180109416 0.018668386204874193 5.471501427166292e-21 1.7500106410875758</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G1" sigma-stand="1.0127433545296025" sigma-channel="1.534821319902878" sigma-noise="0.15431965374431444" total="1.8453021816775836">
        <stand>3.63716263787805e-08 2.386442871488563e-05 1.0077172777850616 5.7431847676286795e-05 9.760290447102345e-21 0.0002126262979561762 2.445813959097411e-20 0.10077172777850611</stand>
        <channel-parameters>0.021290989038818188 1.0331117190172587 0.01914332747840905 0.02005597356937011 0.018827972512073812 1.723782135971266e-20 1.1343633246150413</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G2" sigma-stand="2.3065944645105803" sigma-channel="1.0504817615302096" sigma-noise="0.15327852055759145" total="2.539169994286083">
        <stand>3.2403269239811087e-08 2.3861371281054913e-05 1.007420066416523 5.742448969273127e-05 2.1121177697620672e-21 2.072518727954721 1.2585731374109699e-20 0.10074200664165224</stand>
        <channel-parameters>0.02168666263398119 1.0173345120790747 0.019374005351980698 0.019920996868127604 0.01982705778806457 1.2972340982195394e-20 0.2586634881155696</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G3" sigma-stand="1.0125063040980218" sigma-channel="1.2533986547034424" sigma-noise="0.15194676898253962" total="1.618414354871727">
        <stand>5.824977360395506e-08 2.385886996472303e-05 1.0074814115473043 5.741847005487281e-05 7.119270679062887e-21 0.00017150108948441118 7.119270679062887e-21 0.10074814115473042</stand>
        <channel-parameters>0.02116464750429864 1.012780388951825 0.01878792604121057 0.01894972377158403 0.019946085851549895 7.40960437474724e-21 0.7373779251688114</channel-parameters>
      </budget-entry>
      <budget-entry position="D002" channel="G4" sigma-stand="2.3066605458923384" sigma-channel="2.0443585870429826" sigma-noise="0.1509502624367672" total="3.085914919132161">
        <stand>1.290268157647945e-07 2.386769149184053e-05 1.0080220073619943 5.743969983614003e-05 5.4657458300238315e-21 2.072296653258884 9.232103313847936e-21 0.10080220073619943</stand>
        <channel-parameters>0.020902408892138086 1.0570999824617842 0.01993246392027289 0.018352583180109416 0.018668386204874193 9.24182500034865e-21 1.7494062191862045</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G1" sigma-stand="3.0382301281301287" sigma-channel="4.60414977063632" sigma-noise="0.15431965374431444" total="5.518410276289709">
        <stand>3.637162637878049e-08 2.3864428714885628e-05 3.023151902248543 5.7431847676286795e-05 1.825748448340321e-20 0.0006397655949290077 2.928087134130703e-20 0.30231519022485426</stand>
        <channel-parameters>0.021290989038818188 3.1000403675384507 0.01914332747840905 0.020055973569370104 0.018827972512073805 2.950096944111898e-20 3.403875485715748</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G2" sigma-stand="6.921359695134197" sigma-channel="3.1501016342215253" sigma-noise="0.15327852055759145" total="7.60604066779935">
        <stand>3.2403269239811087e-08 2.3861371281054913e-05 3.022930347928413 5.7424489692731275e-05 4.687033548617624e-21 6.218981512936852 4.687033548617624e-21 0.3022930347928412</stand>
        <channel-parameters>0.021686662633981182 3.052714754072599 0.0193740053519807 0.019920996868127604 0.01982705778806457 4.8310102591839366e-21 0.7761683544413965</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G3" sigma-stand="3.037518851475433" sigma-channel="3.759395084525421" sigma-noise="0.15194676898253962" total="4.835562014412261">
        <stand>5.8249773603955064e-08 2.385886996472303e-05 3.022444179201728 5.74184700548728e-05 3.238119889509249e-20 0.0005144396907320062 3.7892892324044393e-20 0.3022444179201727</stand>
        <channel-parameters>0.02116464750429864 3.03902879784201 0.018787926041210566 0.018949723771584027 0.019946085851549892 3.3701748930301964e-20 2.2126449106442987</channel-parameters>
      </budget-entry>
      <budget-entry position="D003" channel="G4" sigma-stand="6.920972460376296" sigma-channel="6.133498973721743" sigma-noise="0.1509502624367672" total="9.248916446787835">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 3.0233959446665115 5.743969983614003e-05 5.6495362257361555e-21 6.218321921934401 5.373850632167669e-21 0.30233959446665115</stand>
        <channel-parameters>0.02090240889213809 3.1720342099082783 0.019932463920272887 0.018352583180109412 0.018668386204874193 5.379509460862668e-21 5.249427501361356</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G1" sigma-stand="3.038230093313993" sigma-channel="4.603621989636171" sigma-noise="0.15431965374431444" total="5.517969923704932">
        <stand>3.637162637878049e-08 2.3864428714885634e-05 3.0231518678027034 5.743184767628681e-05 1.825748448340321e-20 0.0006388222443987681 1.825748448340321e-20 0.3023151867802703</stand>
        <channel-parameters>0.021290989038818188 3.099687762295113 0.01914332747840905 0.020055973569370104 0.018827972512073805 1.839472212210948e-20 3.4034827297804355</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G2" sigma-stand="6.920571546809833" sigma-channel="3.1497351035368935" sigma-noise="0.15327852055759145" total="7.605171665507013">
        <stand>3.2403269239811087e-08 2.3861371281054913e-05 3.022595281754715 5.742448969273129e-05 6.336353309286201e-21 6.218268848400508 1.7359740167190024e-20 0.3022595281754714</stand>
        <channel-parameters>0.021686662633981182 3.0523591451549104 0.0193740053519807 0.019920996868127604 0.01982705778806457 1.7892998199084224e-20 0.7760794093940526</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G3" sigma-stand="3.037518879338487" sigma-channel="3.758966732247834" sigma-noise="0.15194676898253962" total="4.835229018059841">
        <stand>5.8249773603955064e-08 2.385886996472303e-05 3.0224442069211457 5.7418470054872804e-05 2.6869505466140573e-20 0.0005144714795926198 2.135781203718866e-20 0.30224442069211443</stand>
        <channel-parameters>0.02116464750429864 3.0386849823487423 0.018787926041210566 0.018949723771584027 0.019946085851549892 2.796528102727184e-20 2.2123893430753667</channel-parameters>
      </budget-entry>
      <budget-entry position="D004" channel="G4" sigma-stand="6.920477016809485" sigma-channel="6.132791804473076" sigma-noise="0.1509502624367672" total="9.248076742703326">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 3.023730975211392 5.743969983614003e-05 5.6495362257361555e-21 6.217605940855527 5.373850632167669e-21 0.3023730975211391</stand>
        <channel-parameters>0.02090240889213809 3.171667078646815 0.019932463920272887 0.018352583180109412 0.018668386204874193 5.379509460862668e-21 5.248823079459984</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G1" sigma-stand="6.0764602378954224" sigma-channel="9.207778832182854" sigma-noise="0.15431965374431444" total="11.033148897783011">
        <stand>3.63716263787805e-08 2.3864428714885628e-05 6.046303787272278 5.7431847676286795e-05 2.6180543787521586e-20 0.0012790595145928958 2.6869505466140573e-20 0.6046303787272278</stand>
        <channel-parameters>0.02129098903881819 6.1999044324552335 0.01914332747840905 0.020055973569370104 0.018827972512073805 2.5683196925209463e-20 6.80755459346384</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G2" sigma-stand="13.842325307579424" sigma-channel="6.299630558547244" sigma-noise="0.15327852055759145" total="15.209168596603181">
        <stand>3.2403269239811087e-08 2.386137128105491e-05 6.045693144396574 5.742448969273129e-05 2.0397453955139074e-20 12.43760669360553 9.374067097235247e-21 0.6045693144396573</stand>
        <channel-parameters>0.021686662633981182 6.105251703686354 0.0193740053519807 0.0199209968681276 0.019827057788064567 9.662020518367873e-21 1.5522922363591212</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G3" sigma-stand="6.075037715929327" sigma-channel="7.518265182915706" sigma-noise="0.15194676898253962" total="9.667134137437557">
        <stand>5.824977360395508e-08 2.385886996472303e-05 6.044888372264685 5.7418470054872804e-05 2.4802620430283605e-20 0.0010288952758943195 2.6180543787521586e-20 0.6044888372264685</stand>
        <channel-parameters>0.021164647504298636 6.077885687937385 0.01878792604121057 0.018949723771584027 0.019946085851549892 2.724822253939308e-20 4.425162037504132</channel-parameters>
      </budget-entry>
      <budget-entry position="D005" channel="G4" sigma-stand="13.841697196346612" sigma-channel="12.266458547786351" sigma-noise="0.1509502624367672" total="18.495441940154883">
        <stand>1.290268157647945e-07 2.3867691491840534e-05 6.0469594229769115 5.7439699836140025e-05 1.0747701264335338e-20 12.436285853329364 2.7568559356848705e-22 0.6046959422976911</stand>
        <channel-parameters>0.02090240889213809 6.343884854185826 0.019932463920272883 0.01835258318010941 0.01866838620487419 2.7597589891086946e-22 10.498552791772026</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G1" sigma-stand="6.076460203083082" sigma-channel="9.207251036461264" sigma-noise="0.15431965374431444" total="11.032708407440182">
        <stand>3.63716263787805e-08 2.3864428714885634e-05 6.046303752830215 5.743184767628681e-05 2.7558467144759564e-20 0.0012781161640626558 2.5491582108902595e-20 0.6046303752830214</stand>
        <channel-parameters>0.02129098903881819 6.199551827211895 0.01914332747840905 0.020055973569370104 0.018827972512073805 2.4989056467771367e-20 6.807161837528527</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G2" sigma-stand="13.841537175464861" sigma-channel="6.299264005202284" sigma-noise="0.15327852055759145" total="15.2082994674578">
        <stand>3.2403269239811087e-08 2.386137128105491e-05 6.04535811496968 5.742448969273129e-05 2.0397453955139074e-20 12.436894029069187 9.374067097235247e-21 0.6045358114969679</stand>
        <channel-parameters>0.021686662633981182 6.104896094768664 0.0193740053519807 0.0199209968681276 0.019827057788064567 9.662020518367873e-21 1.5522032913117774</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G3" sigma-stand="6.075037743789326" sigma-channel="7.517836812928747" sigma-noise="0.15194676898253962" total="9.666801009377187">
        <stand>5.824977360395508e-08 2.385886996472303e-05 6.044888399981063 5.74184700548728e-05 2.824742882337855e-20 0.0010289270647549328 2.6180543787521586e-20 0.6044888399981061</stand>
        <channel-parameters>0.021164647504298636 6.077541872444118 0.01878792604121057 0.018949723771584027 0.019946085851549892 2.8682339515150606e-20 4.424906469935199</channel-parameters>
      </budget-entry>
      <budget-entry position="D006" channel="G4" sigma-stand="13.841201736566457" sigma-channel="12.265751367824707" sigma-noise="0.1509502624367672" total="18.494602134443273">
        <stand>1.290268157647945e-07 2.3867691491840534e-05 6.047294416778895 5.7439699836140025e-05 2.7568559356848705e-22 12.43556987225049 1.1299072451472311e-20 0.6047294416778894</stand>
        <channel-parameters>0.02090240889213809 6.343517722924361 0.019932463920272883 0.01835258318010941 0.01866838620487419 1.1310970719547075e-20 10.497948369870654</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G1" sigma-stand="10.12743371787758" sigma-channel="15.346030805862803" sigma-noise="0.15431965374431444" total="18.387207231116573">
        <stand>3.63716263787805e-08 2.386442871488563e-05 10.077172967301964 5.743184767628678e-05 5.7413473218249085e-22 0.002131451407478079 1.7224041965474727e-21 1.0077172967301962</stand>
        <channel-parameters>0.02129098903881819 10.333056519010944 0.01914332747840905 0.020055973569370108 0.01882797251207381 5.784503811984113e-22 11.345793403794627</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G2" sigma-stand="23.070279449231123" sigma-channel="10.499123603818104" sigma-noise="0.15327852055759145" total="25.347443354680383">
        <stand>3.2403269239811087e-08 2.386137128105491e-05 10.07604352063034 5.742448969273127e-05 3.2795484201351897e-21 20.729106934497104 5.68373761114937e-21 1.0076043520630336</stand>
        <channel-parameters>0.021686662633981182 10.175300969838027 0.0193740053519807 0.0199209968681276 0.019827057788064567 5.858331165150424e-21 2.587124078916088</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G3" sigma-stand="10.125062868833089" sigma-channel="12.530188667278884" sigma-noise="0.15194676898253962" total="16.11041942210168">
        <stand>5.8249773603955084e-08 2.3858869964723034e-05 10.074813963016872 5.74184700548728e-05 1.7224041965474727e-21 0.0017148360561107371 1.7224041965474727e-21 1.007481396301687</stand>
        <channel-parameters>0.02116464750429864 10.129694874731221 0.018787926041210566 0.01894972377158403 0.019946085851549895 1.792646219696913e-21 7.3751848733172425</channel-parameters>
      </budget-entry>
      <budget-entry position="D007" channel="G4" sigma-stand="23.06933018938628" sigma-channel="20.44379578405403" sigma-noise="0.1509502624367672" total="30.82475575618993">
        <stand>1.290268157647945e-07 2.3867691491840534e-05 10.078377413112536 5.7439699836140045e-05 4.4066522730354364e-21 20.726904428522655 7.824267761334629e-22 1.0078377413112538</stand>
        <channel-parameters>0.02090240889213809 10.573019046555888 0.019932463920272883 0.01835258318010941 0.01866838620487419 7.832506954039422e-22 17.497386512319586</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G1" sigma-stand="10.127433683074239" sigma-channel="15.345503007000486" sigma-noise="0.15431965374431444" total="18.386766711373138">
        <stand>3.63716263787805e-08 2.3864428714885634e-05 10.077172932868857 5.743184767628678e-05 5.7413473218249085e-22 0.0021305080569478394 5.7413473218249085e-22 1.0077172932868856</stand>
        <channel-parameters>0.02129098903881819 10.332703913767608 0.01914332747840905 0.020055973569370108 0.01882797251207381 5.784503811984113e-22 11.345400647859318</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G2" sigma-stand="23.069491355542688" sigma-channel="10.4987570456384" sigma-noise="0.15327852055759145" total="25.346574230291264">
        <stand>3.2403269239811087e-08 2.386137128105491e-05 10.07570857831342 5.742448969273127e-05 4.184203098237192e-21 20.728394269960763 1.4211796996089538e-21 1.0075708578313418</stand>
        <channel-parameters>0.021686662633981182 10.174945360920338 0.0193740053519807 0.0199209968681276 0.019827057788064567 1.4648356231586512e-21 2.5870351338687434</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G3" sigma-stand="10.125062896685844" sigma-channel="12.529760293513641" sigma-noise="0.15194676898253962" total="16.110086265919236">
        <stand>5.8249773603955084e-08 2.3858869964723027e-05 10.07481399072604 5.74184700548728e-05 0.0 0.0017148678449713502 0.0 1.0074813990726041</stand>
        <channel-parameters>0.02116464750429864 10.129351059237955 0.018787926041210566 0.01894972377158403 0.019946085851549895 0.0 7.374929305748309</channel-parameters>
      </budget-entry>
      <budget-entry position="D008" channel="G4" sigma-stand="23.068834691172484" sigma-channel="20.44308860180689" sigma-noise="0.1509502624367672" total="30.82391590261853">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 10.078712319813809 5.7439699836140045e-05 1.1193945242210381e-21 20.72618844744377 2.361297289635313e-21 1.007871231981381</stand>
        <channel-parameters>0.02090240889213809 10.572651915294422 0.019932463920272883 0.01835258318010941 0.01866838620487419 2.3637838077346487e-21 17.496782090418215</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G1" sigma-stand="1.0127422141012405" sigma-channel="1.53535206514014" sigma-noise="0.15431965374431444" total="1.845743024281696">
        <stand>3.6371626378780484e-08 2.386442871488563e-05 1.0077161428188897 5.7431847676286795e-05 9.760290447102345e-21 0.00021356964848659522 2.538591835279173e-16 0.10077161428188894</stand>
        <channel-parameters>0.021290989038818188 1.0334689611972705 0.01914332747840905 0.02005597356937011 0.018827972512073805 2.557747933354164e-16 1.1347560805503534</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G2" sigma-stand="2.307382617577358" sigma-channel="1.0508436902486153" sigma-noise="0.15327852055759145" total="2.540035690713379">
        <stand>3.2403269239811073e-08 2.386137128105491e-05 1.0077551433415985 5.742448969273127e-05 2.1121177697620672e-21 2.0732313924910657 3.154064378071779e-20 0.1007755143341598</stand>
        <channel-parameters>0.02168666263398119 1.017685618406426 0.019374005351980694 0.019920996868127604 0.01982705778806457 3.2509512062454526e-20 0.2587524331629136</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G3" sigma-stand="1.0125074516487294" sigma-channel="1.253831231843528" sigma-noise="0.15194676898253962" total="1.6187501098670838">
        <stand>5.824977360395506e-08 2.385886996472303e-05 1.0074825534083118 5.7418470054872804e-05 1.4468195250998772e-20 0.00017146930062361798 2.5390063605558087e-16 0.10074825534083115</stand>
        <channel-parameters>0.02116464750429864 1.0131296666750254 0.01878792604121057 0.018949723771584027 0.0199460858515499 2.642550548332537e-16 0.7376334927377437</channel-parameters>
      </budget-entry>
      <budget-entry position="D009" channel="G4" sigma-stand="2.3071559846924345" sigma-channel="2.0450639376608155" sigma-noise="0.1509502624367672" total="3.086752537627953">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 1.0076869660237746 5.743969983614005e-05 5.4657458300238315e-21 2.0730126343377586 2.018593100162345e-20 0.10076869660237746</stand>
        <channel-parameters>0.020902408892138086 1.0574638175525009 0.01993246392027289 0.018352583180109416 0.018668386204874193 2.0207187402927852e-20 1.7500106410875753</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G1" sigma-stand="1.012742179283979" sigma-channel="1.5348181987136706" sigma-noise="0.15431965374431444" total="1.8452989406422216">
        <stand>3.6371626378780484e-08 2.386442871488563e-05 1.0077161083719304 5.743184767628679e-05 1.710921501903823e-20 0.00021262629795635565 2.5376600146088403e-16 0.10077161083719302</stand>
        <channel-parameters>0.021290989038818188 1.0331070820805848 0.01914332747840905 0.02005597356937011 0.018827972512073805 2.556364280042338e-16 1.1343633246150413</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G2" sigma-stand="2.306594464450475" sigma-channel="1.0504861220449175" sigma-noise="0.15327852055759145" total="2.53917179822612">
        <stand>3.2403269239811073e-08 2.386137128105491e-05 1.0074200662802681 5.742448969273127e-05 2.1121177697620672e-21 2.072518727954721 2.731647832599983e-20 0.10074200662802679</stand>
        <channel-parameters>0.02168666263398119 1.0173390146694101 0.019374005351980694 0.019920996868127604 0.01982705778806457 2.8155581096397463e-20 0.2586634881155696</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G3" sigma-stand="1.0125074795126874" sigma-channel="1.2533942410764154" sigma-noise="0.15194676898253962" total="1.618411672052847">
        <stand>5.824977360395506e-08 2.3858869964723027e-05 1.0074825811286294 5.7418470054872804e-05 1.4468195250998772e-20 0.0001715010894842318 2.5379080408131436e-16 0.10074825811286292</stand>
        <channel-parameters>0.02116464750429864 1.0127749267218922 0.01878792604121057 0.018949723771584027 0.0199460858515499 2.6412538675669567e-16 0.7373779251688114</channel-parameters>
      </budget-entry>
      <budget-entry position="D010" channel="G4" sigma-stand="2.3066605459334455" sigma-channel="2.0443602914338066" sigma-noise="0.1509502624367672" total="3.0859160482889076">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 1.0080220074551292 5.743969983614005e-05 9.232103313847936e-21 2.072296653258884 2.3952537286509474e-20 0.1008022007455129</stand>
        <channel-parameters>0.020902408892138086 1.0571032786325305 0.01993246392027289 0.018352583180109416 0.018668386204874193 2.3977756531236857e-20 1.749406219186204</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G1" sigma-stand="3.0382266023932534" sigma-channel="4.604152892753858" sigma-noise="0.15431965374431444" total="5.518410940014846">
        <stand>3.637162637878049e-08 2.3864428714885634e-05 3.02314839400915 5.743184767628681e-05 2.928087134130703e-20 0.0006397655949295461 7.6148367955504e-16 0.30231483940091497</stand>
        <channel-parameters>0.021290989038818188 3.1000450044751253 0.01914332747840905 0.02005597356937011 0.018827972512073802 7.672075908742853e-16 3.4038754857157474</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G2" sigma-stand="6.921359694953883" sigma-channel="3.1500972708310915" sigma-noise="0.15327852055759145" total="7.606038860503799">
        <stand>3.240326923981106e-08 2.3861371281054906e-05 3.0229303475196483 5.7424489692731275e-05 6.336353309286201e-21 6.218981512936852 9.481906588496134e-20 0.3022930347519648</stand>
        <channel-parameters>0.021686662633981182 3.0527102514822624 0.019374005351980698 0.019920996868127604 0.01982705778806457 9.773172632647101e-20 0.7761683544413966</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G3" sigma-stand="3.0375223777194353" sigma-channel="3.759399500097304" sigma-noise="0.15194676898253962" total="4.835567662341457">
        <stand>5.8249773603955064e-08 2.385886996472303e-05 3.0224476879457027 5.7418470054872804e-05 2.6869505466140573e-20 0.0005144396907314679 7.615861626047346e-16 0.3022447687945703</stand>
        <channel-parameters>0.02116464750429864 3.039034260071942 0.018787926041210566 0.018949723771584027 0.0199460858515499 7.926561716096036e-16 2.2126449106442987</channel-parameters>
      </budget-entry>
      <budget-entry position="D011" channel="G4" sigma-stand="6.920972460499573" sigma-channel="6.133497269056521" sigma-noise="0.1509502624367672" total="9.24891531641668">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 3.023395944945916 5.7439699836140045e-05 5.6495362257361555e-21 6.218321921934401 6.069254506170229e-20 0.3023395944945916</stand>
        <channel-parameters>0.02090240889213809 3.172030913737532 0.01993246392027289 0.018352583180109412 0.018668386204874193 6.07564561636432e-20 5.249427501361356</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G1" sigma-stand="3.0382265675771167" sigma-channel="4.603618867518408" sigma-noise="0.15431965374431444" total="5.517965377640083">
        <stand>3.637162637878049e-08 2.3864428714885628e-05 3.0231483595633106 5.743184767628681e-05 2.3769177912355124e-20 0.0006388222443993066 7.6136397246338e-16 0.30231483595633096</stand>
        <channel-parameters>0.021290989038818188 3.099683125358439 0.01914332747840905 0.02005597356937011 0.018827972512073802 7.670647714751674e-16 3.4034827297804355</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G2" sigma-stand="6.920571546629518" sigma-channel="3.149739466927132" sigma-noise="0.15327852055759145" total="7.6051734724725915">
        <stand>3.240326923981106e-08 2.3861371281054906e-05 3.022595281345951 5.7424489692731275e-05 1.5710420406521445e-20 6.218268848400508 8.214656952080747e-20 0.302259528134595</stand>
        <channel-parameters>0.021686662633981182 3.0523636477452456 0.019374005351980698 0.019920996868127604 0.01982705778806457 8.466995509960306e-20 0.7760794093940528</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G3" sigma-stand="3.0375224055824885" sigma-channel="3.7589623166751296" sigma-noise="0.15194676898253962" total="4.835227800549165">
        <stand>5.8249773603955064e-08 2.385886996472303e-05 3.02244771566512 5.74184700548728e-05 3.238119889509249e-20 0.0005144714795920816 7.614550876453774e-16 0.30224477156651197</stand>
        <channel-parameters>0.02116464750429864 3.038679520118809 0.018787926041210566 0.018949723771584027 0.0199460858515499 7.924968053606726e-16 2.2123893430753667</channel-parameters>
      </budget-entry>
      <budget-entry position="D012" channel="G4" sigma-stand="6.920477016932781" sigma-channel="6.132793509138839" sigma-noise="0.1509502624367672" total="9.248077873231823">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 3.023730975490796 5.7439699836140045e-05 5.6495362257361555e-21 6.217605940855524 7.199237442908129e-20 0.30237309754907954</stand>
        <channel-parameters>0.02090240889213809 3.1716703748175625 0.01993246392027289 0.018352583180109412 0.018668386204874193 7.206817407236136e-20 5.248823079459984</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G1" sigma-stand="6.07645318642167" sigma-channel="9.207781954387526" sigma-noise="0.15431965374431444" total="11.033147619870334">
        <stand>3.637162637878049e-08 2.3864428714885628e-05 6.046296770793493 5.7431847676286795e-05 2.6180543787521586e-20 0.0012790595145939722 1.5228822723427707e-15 0.6046296770793491</stand>
        <channel-parameters>0.02129098903881819 6.199909069391907 0.01914332747840905 0.02005597356937011 0.018827972512073802 1.5343259846997897e-15 6.80755459346384</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G2" sigma-stand="13.842325307218797" sigma-channel="6.299626194887111" sigma-noise="0.15327852055759145" total="15.209166788849485">
        <stand>3.240326923981106e-08 2.3861371281054906e-05 6.045693143579046 5.7424489692731275e-05 2.0397453955139074e-20 12.437606693605533 1.7920616956588465e-19 0.6045693143579047</stand>
        <channel-parameters>0.021686662633981182 6.105247201096016 0.019374005351980698 0.019920996868127608 0.019827057788064574 1.847110405124335e-19 1.5522922363591212</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G3" sigma-stand="6.0750447684173325" sigma-channel="7.518269598670339" sigma-noise="0.15194676898253962" total="9.667142003569085">
        <stand>5.824977360395508e-08 2.385886996472303e-05 6.044895389752635 5.7418470054872804e-05 2.6180543787521586e-20 0.0010288952758932424 1.523101017675732e-15 0.6044895389752635</stand>
        <channel-parameters>0.021164647504298636 6.07789115016732 0.01878792604121057 0.018949723771584027 0.019946085851549895 1.5852166159110753e-15 4.425162037504132</channel-parameters>
      </budget-entry>
      <budget-entry position="D013" channel="G4" sigma-stand="13.841697196593175" sigma-channel="12.26645684309517" sigma-noise="0.1509502624367672" total="18.495440809762318">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 6.0469594235357205 5.743969983614005e-05 1.1299072451472311e-20 12.436285853329363 1.3281273315180424e-19 0.6046959423535719</stand>
        <channel-parameters>0.02090240889213809 6.34388155801508 0.019932463920272887 0.01835258318010941 0.018668386204874186 1.3295258901250158e-19 10.498552791772026</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G1" sigma-stand="6.076453151609329" sigma-channel="9.207247914256468" sigma-noise="0.15431965374431444" total="11.032701918107586">
        <stand>3.637162637878049e-08 2.3864428714885634e-05 6.0462967363514295 5.7431847676286795e-05 2.824742882337855e-20 0.0012781161640637328 1.5227493027387971e-15 0.6046296736351429</stand>
        <channel-parameters>0.02129098903881819 6.199547190275221 0.01914332747840905 0.02005597356937011 0.018827972512073802 1.5341940980128766e-15 6.807161837528527</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G2" sigma-stand="13.841537175104232" sigma-channel="6.299268368862347" sigma-noise="0.15327852055759145" total="15.208301274554186">
        <stand>3.240326923981106e-08 2.386137128105491e-05 6.045358114152152 5.7424489692731275e-05 9.374067097235247e-21 12.436894029069187 1.8693133741128837e-19 0.6045358114152152</stand>
        <channel-parameters>0.021686662633981182 6.104900597358999 0.019374005351980698 0.019920996868127608 0.019827057788064574 1.9267351074609983e-19 1.5522032913117774</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G3" sigma-stand="6.075044796277331" sigma-channel="7.517832397173685" sigma-noise="0.15194676898253962" total="9.666802007353557">
        <stand>5.824977360395508e-08 2.385886996472303e-05 6.044895417469013 5.7418470054872804e-05 3.031431385923552e-20 0.001028927064753856 1.5229714928801518e-15 0.6044895417469011</stand>
        <channel-parameters>0.021164647504298636 6.077536410214185 0.01878792604121057 0.018949723771584027 0.019946085851549895 1.5850803747983784e-15 4.4249064699352</channel-parameters>
      </budget-entry>
      <budget-entry position="D014" channel="G4" sigma-stand="13.84120173681304" sigma-channel="12.265753072516162" sigma-noise="0.1509502624367672" total="18.494603265191326">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 6.047294417337703 5.7439699836140045e-05 2.7568559356848705e-22 12.435569872250486 1.2234223131285074e-19 0.6047294417337703</stand>
        <channel-parameters>0.02090240889213809 6.3435210190951095 0.019932463920272887 0.01835258318010941 0.018668386204874186 1.2247106141561157e-19 10.497948369870652</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G1" sigma-stand="10.127421965421323" sigma-channel="15.346033928086081" sigma-noise="0.15431965374431444" total="18.38720336383973">
        <stand>3.6371626378780484e-08 2.3864428714885634e-05 10.077161273170653 5.743184767628678e-05 5.7413473218249085e-22 0.0021314514074798744 2.5380802812327983e-15 1.0077161273170654</stand>
        <channel-parameters>0.02129098903881819 10.333061155947618 0.01914332747840905 0.02005597356937011 0.018827972512073805 2.5571608062172477e-15 11.345793403794627</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G2" sigma-stand="23.070279448630075" sigma-channel="10.499119240100432" sigma-noise="0.15327852055759145" total="25.347441546645186">
        <stand>3.240326923981107e-08 2.386137128105491e-05 10.076043519267792 5.742448969273126e-05 2.6770994262581527e-21 20.729106934497104 2.9098451103555426e-19 1.0076043519267792</stand>
        <channel-parameters>0.021686662633981182 10.17529646724769 0.019374005351980698 0.019920996868127604 0.01982705778806457 2.9992299894908804e-19 2.587124078916088</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G3" sigma-stand="10.125074622979765" sigma-channel="12.530193083072552" sigma-noise="0.15194676898253962" total="16.110430243807652">
        <stand>5.8249773603955084e-08 2.3858869964723027e-05 10.074825658830122 5.74184700548728e-05 2.2965389287299634e-21 0.0017148360561089423 2.538441411979341e-15 1.0074825658830118</stand>
        <channel-parameters>0.02116464750429864 10.12970033696116 0.018787926041210566 0.018949723771584027 0.019946085851549895 2.641962560372477e-15 7.3751848733172425</channel-parameters>
      </budget-entry>
      <budget-entry position="D015" channel="G4" sigma-stand="23.069330189797228" sigma-channel="20.44379407935728" sigma-noise="0.1509502624367672" total="30.824754625897402">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 10.078377414043885 5.743969983614006e-05 2.6264981962000766e-21 20.72690442852265 2.0194292119000081e-19 1.0078377414043884</stand>
        <channel-parameters>0.02090240889213809 10.573015750385144 0.019932463920272887 0.01835258318010941 0.018668386204874186 2.0215557324816214e-19 17.49738651231958</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G1" sigma-stand="10.127421930617986" sigma-channel="15.34549988477713" sigma-noise="0.15431965374431444" total="18.386757632328457">
        <stand>3.6371626378780484e-08 2.386442871488563e-05 10.077161238737549 5.7431847676286795e-05 5.7413473218249085e-22 0.0021305080569496344 2.537994735157703e-15 1.0077161238737546</stand>
        <channel-parameters>0.02129098903881819 10.332699276830928 0.01914332747840905 0.02005597356937011 0.018827972512073805 2.55706536190435e-15 11.345400647859316</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G2" sigma-stand="23.069491354941636" sigma-channel="10.49876140935603" sigma-noise="0.15327852055759145" total="25.346576037231827">
        <stand>3.240326923981107e-08 2.386137128105491e-05 10.075708576950873 5.742448969273127e-05 2.9207142125211334e-21 20.728394269960763 2.9628842403964026e-19 1.0075708576950873</stand>
        <channel-parameters>0.021686662633981182 10.17494986351067 0.019374005351980698 0.019920996868127604 0.01982705778806457 3.053898380213443e-19 2.5870351338687434</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G3" sigma-stand="10.125074650832518" sigma-channel="12.529755877719712" sigma-noise="0.15194676898253962" total="16.110090218890367">
        <stand>5.8249773603955084e-08 2.3858869964723034e-05 10.07482568653929 5.74184700548728e-05 5.7413473218249085e-22 0.001714867844969556 2.5383552917695138e-15 1.007482568653929</stand>
        <channel-parameters>0.02116464750429864 10.129345597008017 0.018787926041210566 0.018949723771584027 0.019946085851549895 2.641865757476613e-15 7.374929305748309</channel-parameters>
      </budget-entry>
      <budget-entry position="D016" channel="G4" sigma-stand="23.068834691583454" sigma-channel="20.443090306503795" sigma-noise="0.1509502624367672" total="30.823917033518036">
        <stand>1.290268157647945e-07 2.3867691491840537e-05 10.078712320745156 5.743969983614006e-05 2.4689475519195297e-21 20.72618844744377 1.9687186495442998e-19 1.0078712320745158</stand>
        <channel-parameters>0.02090240889213809 10.572655211465174 0.019932463920272887 0.01835258318010941 0.018668386204874186 1.9707917703563548e-19 17.49678209041821</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G1" sigma-stand="2.0493812713439454" sigma-channel="1.6676588807904034" sigma-noise="0.15431965374431444" total="2.6466704164943153">
        <stand>1.1549642987041732e-07 3.3744556749513964e-05 1.425040638187561 8.12092452032196e-05 1.7713163827767404e-21 1.4659179081035916 0.00021356964848654264 0.1425040638187561</stand>
        <channel-parameters>0.021290989038818188 1.4613354970196368 0.027068869244155302 0.014181223875846746 0.013317668399085459 0.0002151750062390997 0.8025086692557133</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G2" sigma-stand="2.5390257528303155" sigma-channel="2.137304333402005" sigma-noise="0.15327852055759145" total="3.3223810576119748">
        <stand>4.290483725414684e-08 3.931755794995843e-09 0.0002838863867411587 9.462116299383811e-09 3.674462285967941e-21 1.4657296085321163 2.0732313924910657 2.8388638674115866e-05</stand>
        <channel-parameters>0.02168666263398119 0.0001652255385971306 3.192350385806729e-06 0.024395015163519974 0.024283244297312503 2.136917097540418 2.131019725854744e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G3" sigma-stand="2.0491141126820365" sigma-channel="1.5255369289319056" sigma-noise="0.15194676898253962" total="2.559144268878156">
        <stand>1.6704124001152313e-07 3.374941015131041e-05 1.4250086866475757 8.122092534172258e-05 1.2080553082722417e-21 1.465575775954222 0.00017146930062392443 0.14250086866475759</stand>
        <channel-parameters>0.02116464750429864 1.433110651887057 0.02657633923127264 0.013394432458942557 0.014102743357123472 0.00017846205563926094 0.5214635239708798</channel-parameters>
      </budget-entry>
      <budget-entry position="D017" channel="G4" sigma-stand="2.539070869210022" sigma-channel="2.0755485418616586" sigma-noise="0.1509502624367672" total="3.2829207438232078">
        <stand>1.3514747372444995e-07 2.687488313539911e-09 5.5783297057745355e-06 6.467677114708241e-09 2.0496609938914924e-20 1.4661171497242356 2.0730126343377586 5.578329705774551e-07</stand>
        <channel-parameters>0.020902408892138086 0.00012002236172841144 2.244383955778456e-06 0.02247761343279827 0.02286650097263675 2.07519557989826 9.85622460473876e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G1" sigma-stand="2.048852425384601" sigma-channel="1.6670781118232487" sigma-noise="0.15431965374431444" total="2.6458949804284178">
        <stand>1.1549642987041732e-07 3.3744556749513964e-05 1.4248037157711748 8.12092452032196e-05 1.7713163827767404e-21 1.4654111789189648 0.00021262629795630312 0.14248037157711743</stand>
        <channel-parameters>0.021290989038818188 1.4608250710260335 0.027068869244155302 0.014181223875846746 0.013317668399085459 0.00021422456474299575 0.8022312631599285</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G2" sigma-stand="2.538151893285562" sigma-channel="2.1365699106878893" sigma-noise="0.15327852055759145" total="3.3212407804178037">
        <stand>4.290483725414684e-08 3.9317557949950155e-09 4.699432409230799e-05 9.462116299398509e-09 3.674462285967941e-21 1.465223926038432 2.0725187279547206 4.699432409230799e-06</stand>
        <channel-parameters>0.02168666263398119 0.00017009550392863048 3.192350385806729e-06 0.024395015163519974 0.024283244297312503 2.136182541311894 2.1302845156476305e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G3" sigma-stand="2.0489191761238055" sigma-channel="1.5250141614433055" sigma-noise="0.15194676898253962" total="2.5586765726630465">
        <stand>1.6704124001152313e-07 3.374941015131041e-05 1.4252455538775368 8.122092534172257e-05 6.140869263663641e-21 1.4650705155053723 0.0001715010894845381 0.14252455538775366</stand>
        <channel-parameters>0.02116464750429864 1.4326195839149978 0.02657633923127264 0.013394432458942557 0.014102743357123472 0.00017849514089353624 0.5212837482823734</channel-parameters>
      </budget-entry>
      <budget-entry position="D018" channel="G4" sigma-stand="2.5381950469647414" sigma-channel="2.0748319286476593" sigma-noise="0.1509502624367672" total="3.2817903056566307">
        <stand>1.3514747372444995e-07 2.687488313539083e-09 0.00023137647903389154 6.4676771147180396e-09 1.5501637768927253e-21 1.4656127125737997 2.072296653258884 2.313764790338915e-05</stand>
        <channel-parameters>0.020902408892138086 0.00011807667525355283 2.244383955778456e-06 0.02247761343279827 0.02286650097263675 2.074478844869461 9.852833439268385e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G1" sigma-stand="6.147614954840582" sigma-channel="5.001144718508626" sigma-noise="0.15431965374431444" total="7.926438839982181">
        <stand>1.1549642987041733e-07 3.3744556749513964e-05 4.2748849882971465 8.120924520321963e-05 5.313949148330221e-21 4.397246995126148 0.0006397655949293883 0.4274884988297146</stand>
        <channel-parameters>0.021290989038818188 4.383496065065307 0.0270688692441553 0.014181223875846746 0.013317668399085459 0.0006445745772211951 2.4072486016713555</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G2" sigma-stand="7.616203391507258" sigma-channel="6.41014585789846" sigma-noise="0.15327852055759145" total="9.95590369204141">
        <stand>4.2904837254146846e-08 3.9317557949947375e-09 0.000614763248917123 9.46211629938362e-09 2.2046773715807652e-20 4.396683143102665 6.218981512936852 6.14763248917123e-05</stand>
        <channel-parameters>0.021686662633981182 0.0005005465811228916 3.1923503858067286e-06 0.02439501516351998 0.024283244297312507 6.41001673639273 6.39232396735712e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G3" sigma-stand="6.147147354591045" sigma-channel="4.574748214018737" sigma-noise="0.15194676898253962" total="7.664126149883465">
        <stand>1.6704124001152313e-07 3.37494101513104e-05 4.275262931020943 8.122092534172257e-05 3.6241659248167254e-21 4.396222067413816 0.0005144396907323871 0.4275262931020942</stand>
        <channel-parameters>0.02116464750429864 4.298840887689112 0.026576339231272637 0.013394432458942555 0.014102743357123474 0.0005354192521720582 1.564210796224133</channel-parameters>
      </budget-entry>
      <budget-entry position="D019" channel="G4" sigma-stand="7.616336777936402" sigma-channel="6.224987696479944" sigma-noise="0.1509502624367672" total="9.837776360438525">
        <stand>1.3514747372444995e-07 2.6874883135405836e-09 0.00022022366929924666 6.467677114711532e-09 2.84196692430333e-20 4.397847012022272 6.218321921934402 2.2022366929924664e-05</stand>
        <channel-parameters>0.02090240889213809 0.00035812139871037573 2.2443839557784555e-06 0.022477613432798277 0.022866500972636736 6.2248700046659815 0.00029565282648745907</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G1" sigma-stand="6.147086114287137" sigma-channel="5.000563804231471" sigma-noise="0.15431965374431444" total="7.925662156071467">
        <stand>1.1549642987041733e-07 3.374455674951397e-05 4.274648073579061 8.120924520321963e-05 5.313949148330221e-21 4.39674026594152 0.0006388222443991486 0.4274648073579061</stand>
        <channel-parameters>0.021290989038818188 4.382985639071704 0.0270688692441553 0.014181223875846746 0.013317668399085459 0.000643624135725091 2.40697119557557</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G2" sigma-stand="7.615329531962157" sigma-channel="6.409411316850118" sigma-noise="0.15327852055759145" total="9.954762258025335">
        <stand>4.2904837254146846e-08 3.931755794995978e-09 0.0003778788835832769 9.462116299405667e-09 2.2046773715807652e-20 4.39617746060898 6.218268848400506 3.778788835832768e-05</stand>
        <channel-parameters>0.021686662633981182 0.0005054165464543915 3.1923503858067286e-06 0.02439501516351998 0.024283244297312507 6.409282180164205 6.391588757150005e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G3" sigma-stand="6.146952412624654" sigma-channel="4.574225293409863" sigma-noise="0.15194676898253962" total="7.663657665798155">
        <stand>1.6704124001152313e-07 3.3749410151310394e-05 4.275499790554395 8.122092534172257e-05 3.6241659248167254e-21 4.395716806964966 0.0005144714795930006 0.4275499790554395</stand>
        <channel-parameters>0.02116464750429864 4.298349819717052 0.026576339231272637 0.013394432458942555 0.014102743357123474 0.0005354523374263332 1.5640310205356267</channel-parameters>
      </budget-entry>
      <budget-entry position="D020" channel="G4" sigma-stand="7.615460955689917" sigma-channel="6.224270974890297" sigma-noise="0.1509502624367672" total="9.83664478967443">
        <stand>1.3514747372444995e-07 2.687488313539342e-09 0.0004571707786851045 6.467677114711532e-09 2.84196692430333e-20 4.397342574871835 6.217605940855526 4.5717077868510444e-05</stand>
        <channel-parameters>0.02090240889213809 0.0003561757122355171 2.2443839557784555e-06 0.022477613432798277 0.022866500972636736 6.224153269637182 0.0002956189148327553</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G1" sigma-stand="12.29496547830606" sigma-channel="10.0017643494324" sigma-noise="0.15431965374431444" total="15.850087721203513">
        <stand>1.1549642987041733e-07 3.3744556749513964e-05 8.549651506243997 8.12092452032196e-05 1.0627898296660442e-20 8.79424062565998 0.0012790595145936569 0.8549651506243997</stand>
        <channel-parameters>0.02129098903881819 8.76673691713381 0.0270688692441553 0.014181223875846742 0.013317668399085459 0.0012886739336943382 4.8143585002948175</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G2" sigma-stand="15.23196985184632" sigma-channel="12.819730787745616" sigma-noise="0.15327852055759145" total="19.909341961569005">
        <stand>4.290483725414683e-08 3.931755794996183e-09 0.0011110713255789403 9.462116299394356e-09 3.3070160573711475e-20 8.79311344495849 12.437606693605531 0.00011110713255789402</stand>
        <channel-parameters>0.021686662633981182 0.0010035281449115334 3.1923503858067278e-06 0.024395015163519978 0.024283244297312503 12.819666194671196 0.00012784280329610682</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G3" sigma-stand="12.294197238022674" sigma-channel="9.148983706831437" sigma-noise="0.15194676898253962" total="15.325608516984756">
        <stand>1.6704124001152313e-07 3.3749410151310394e-05 8.550644304796839 8.122092534172254e-05 7.248331849633451e-21 8.79219150460321 0.0010288952758950808 0.8550644304796837</stand>
        <channel-parameters>0.021164647504298636 8.597436241392193 0.026576339231272637 0.013394432458942555 0.01410274335712347 0.001070855046971254 3.1283317046040136</channel-parameters>
      </budget-entry>
      <budget-entry position="D021" channel="G4" sigma-stand="15.232235643353498" sigma-channel="12.44944051576345" sigma-noise="0.1509502624367672" total="19.673137976233253">
        <stand>1.3514747372445003e-07 2.6874883135428343e-09 0.0005589338863203842 6.467677114709121e-09 3.479256477025895e-20 8.795441805469324 12.436285853329366 5.589338863203841e-05</stand>
        <channel-parameters>0.02090240889213809 0.0007152699541833221 2.244383955778456e-06 0.022477613432798277 0.022866500972636736 12.449381641817565 0.0005912886971475663</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G1" sigma-stand="12.294436656001016" sigma-channel="10.001183421526841" sigma-noise="0.15431965374431444" total="15.849310933759126">
        <stand>1.1549642987041733e-07 3.3744556749513964e-05 8.549414617508418 8.120924520321959e-05 1.0627898296660442e-20 8.793733896475352 0.0012781161640634175 0.8549414617508416</stand>
        <channel-parameters>0.02129098903881819 8.766226491140209 0.0270688692441553 0.014181223875846742 0.013317668399085459 0.0012877234921982342 4.814081094199032</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G2" sigma-stand="15.231095992302844" sigma-channel="12.818996235600506" sigma-noise="0.15327852055759145" total="19.908200418921545">
        <stand>4.290483725414683e-08 3.9317557949936994e-09 0.0008742129394218598 9.462116299394356e-09 1.1023386857903826e-20 8.792607762464801 12.436894029069185 8.742129394218596e-05</stand>
        <channel-parameters>0.021686662633981182 0.001008398110243033 3.1923503858067278e-06 0.024395015163519978 0.024283244297312503 12.81893163844267 0.00012783545119403566</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G3" sigma-stand="12.294002277808383" sigma-channel="9.14846077186064" sigma-noise="0.15194676898253962" total="15.325139944601972">
        <stand>1.6704124001152313e-07 3.37494101513104e-05 8.550881138353837 8.122092534172254e-05 1.8271718707537274e-20 8.791686244154358 0.0010289270647556945 0.8550881138353837</stand>
        <channel-parameters>0.021164647504298636 8.596945173420135 0.026576339231272637 0.013394432458942555 0.01410274335712347 0.0010708881322255292 3.128151928915507</channel-parameters>
      </budget-entry>
      <budget-entry position="D022" channel="G4" sigma-stand="15.231359821105764" sigma-channel="12.448723784011062" sigma-noise="0.1509502624367672" total="19.672006299112642">
        <stand>1.3514747372445003e-07 2.6874883135403507e-09 0.000795855009648318 6.467677114709121e-09 2.3769177912355124e-20 8.794937368318887 12.435569872250488 7.958550096483181e-05</stand>
        <channel-parameters>0.02090240889213809 0.0007133242677084635 2.244383955778456e-06 0.022477613432798277 0.022866500972636736 12.448664906788762 0.0005912547854928624</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G1" sigma-stand="20.491432834077067" sigma-channel="16.669330180103948" sigma-noise="0.15431965374431444" total="26.41569993019961">
        <stand>1.1549642987041729e-07 3.3744556749513964e-05 14.249340183365115 8.120924520321959e-05 1.0991400152365728e-21 14.656898799705091 0.002131451407479349 1.4249340183365111</stand>
        <channel-parameters>0.02129098903881819 14.611058053225156 0.0270688692441553 0.014181223875846744 0.013317668399085459 0.002147473075658529 8.0238383651261</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G2" sigma-stand="25.386325132731418" sigma-channel="21.365904271431397" sigma-noise="0.15327852055759145" total="33.18118236870991">
        <stand>4.290483725414684e-08 3.931755794997121e-09 0.0017728019548341261 9.462116299392328e-09 1.1482694643649817e-21 14.655020514099585 20.729106934497107 0.00017728019548341262</stand>
        <channel-parameters>0.021686662633981182 0.0016741702299630553 3.1923503858067286e-06 0.02439501516351998 0.024283244297312503 21.365865472375823 0.0002130688881261543</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G3" sigma-stand="20.490263761621552" sigma-channel="15.248042526676468" sigma-noise="0.15194676898253962" total="25.54166787304149">
        <stand>1.6704124001152313e-07 3.37494101513104e-05 14.25115281663625 8.122092534172257e-05 6.158001494533027e-22 14.653484087522404 0.001714836056112006 1.4251152816636248</stand>
        <channel-parameters>0.02116464750429864 14.328896712996302 0.026576339231272637 0.013394432458942555 0.01410274335712347 0.0017847694400368486 5.21382624911052</channel-parameters>
      </budget-entry>
      <budget-entry position="D023" channel="G4" sigma-stand="25.386767464344715" sigma-channel="20.748765853038677" sigma-noise="0.1509502624367672" total="32.78752861523212">
        <stand>1.3514747372444998e-07 2.6874883135389085e-09 0.001010560985544416 6.4676771147162785e-09 1.1482694643649817e-21 14.658901530065396 20.72690442852265 0.00010105609855444162</stand>
        <channel-parameters>0.02090240889213809 0.0011914680281472504 2.244383955778456e-06 0.022477613432798277 0.02286650097263674 20.748730491353008 0.0009854698580277093</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G1" sigma-stand="20.490904055030875" sigma-channel="16.668749249290872" sigma-noise="0.15431965374431444" total="26.414923151198973">
        <stand>1.1549642987041729e-07 3.3744556749513964e-05 14.249103356222248 8.120924520321959e-05 2.606243687215611e-21 14.65639207052047 0.0021305080569491083 1.4249103356222244</stand>
        <channel-parameters>0.02129098903881819 14.61054762723155 0.0270688692441553 0.014181223875846744 0.013317668399085459 0.0021465226341624245 8.023560959030318</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G2" sigma-stand="25.38545127319198" sigma-channel="21.365169716918913" sigma-noise="0.15327852055759145" total="33.180040802886566">
        <stand>4.290483725414684e-08 3.931755794996926e-09 0.0015360051535005413 9.462116299393092e-09 5.167212589642418e-21 14.654514831605896 20.72839426996076 0.00015360051535005413</stand>
        <channel-parameters>0.021686662633981182 0.001679040195294555 3.1923503858067286e-06 0.02439501516351998 0.024283244297312503 21.365130916147294 0.00021306153602408315</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G3" sigma-stand="20.490068758150098" sigma-channel="15.247519588641643" sigma-noise="0.15194676898253962" total="25.54119925023752">
        <stand>1.6704124001152313e-07 3.37494101513104e-05 14.25138958861488 8.122092534172257e-05 2.9841059197060775e-21 14.65297882707355 0.0017148678449726196 1.4251389588614878</stand>
        <channel-parameters>0.02116464750429864 14.328405645024247 0.026576339231272637 0.013394432458942555 0.01410274335712347 0.0017848025252911236 5.213646473422013</channel-parameters>
      </budget-entry>
      <budget-entry position="D024" channel="G4" sigma-stand="25.385891642094197" sigma-channel="20.748049119118186" sigma-noise="0.1509502624367672" total="32.78639691541629">
        <stand>1.3514747372444998e-07 2.6874883135386174e-09 0.0012474205077367547 6.46767711471781e-09 7.46375151837238e-21 14.658397092914958 20.72618844744378 0.00012474205077367547</stand>
        <channel-parameters>0.02090240889213809 0.0011895223416723921 2.244383955778456e-06 0.022477613432798277 0.02286650097263674 20.74801375632421 0.0009854359463730051</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G1" sigma-stand="2.0492148865857267" sigma-channel="1.6676548175387744" sigma-noise="0.15431965374431444" total="2.6465390224586907">
        <stand>1.1549642987041732e-07 3.374455674951397e-05 1.4248037157711748 8.12092452032196e-05 1.7381662694561445e-21 1.4659179081035911 0.00021356964848628874 0.14248037157711743</stand>
        <channel-parameters>0.021290989038818188 1.4613308600829626 0.027068869244155302 0.014181223875846746 0.013317668399085459 0.00021517500623884387 0.8025086692557132</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G2" sigma-stand="2.5390257372403116" sigma-channel="2.137304333754823" sigma-noise="0.15327852055759145" total="3.3223810459247716">
        <stand>4.2904837254146846e-08 3.931755795003252e-09 4.69943240926059e-05 9.462116299385017e-09 3.674462285967941e-21 1.4657296085321163 2.0732313924910657 4.6994324092605876e-06</stand>
        <channel-parameters>0.02168666263398119 0.00016972812893323712 3.192350385812457e-06 0.024395015163519974 0.024283244297312503 2.136917097540418 2.1310197258538155e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G3" sigma-stand="2.0492804907912423" sigma-channel="1.5255420602279788" sigma-noise="0.15194676898253962" total="2.5592805489173034">
        <stand>1.6704124001152313e-07 3.37494101513104e-05 1.4252455538775368 8.122092534172258e-05 6.107712141862428e-21 1.4655757759542223 0.00017146930062367056 0.14252455538775366</stand>
        <channel-parameters>0.02116464750429864 1.43311611411699 0.02657633923127264 0.013394432458942557 0.014102743357123472 0.00017846205563899675 0.5214635239708799</channel-parameters>
      </budget-entry>
      <budget-entry position="D025" channel="G4" sigma-stand="2.5390708798515127" sigma-channel="2.0755485416736685" sigma-noise="0.1509502624367672" total="3.282920751934679">
        <stand>1.3514747372444995e-07 2.687488313539562e-09 0.00023137647903394266 6.46767711472091e-09 1.5501637768927253e-21 1.466117149724236 2.0730126343377586 2.3137647903394264e-05</stand>
        <channel-parameters>0.020902408892138086 0.00011672619098206742 2.244383955779467e-06 0.02247761343279827 0.02286650097263675 2.07519557989826 9.856224604775352e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G1" sigma-stand="2.049018839575452" sigma-channel="1.6670821750736713" sigma-noise="0.15431965374431444" total="2.646026405558958">
        <stand>1.1549642987041732e-07 3.374455674951397e-05 1.425040638187561 8.120924520321959e-05 5.610758302479739e-21 1.4654111789189643 0.00021262629795604934 0.1425040638187561</stand>
        <channel-parameters>0.021290989038818188 1.4608297079627082 0.027068869244155302 0.014181223875846746 0.013317668399085459 0.00021422456474274004 0.8022312631599285</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G2" sigma-stand="2.5381519088809337" sigma-channel="2.1365699103341758" sigma-noise="0.15327852055759145" total="3.3212407921085214">
        <stand>4.2904837254146846e-08 3.931755795002424e-09 0.00028388638674145663 9.462116299389916e-09 3.674462285967941e-21 1.4652239260384323 2.0725187279547206 2.838863867414566e-05</stand>
        <channel-parameters>0.02168666263398119 0.00016559291359312568 3.192350385812457e-06 0.024395015163519974 0.024283244297312503 2.136182541311894 2.1302845156467025e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G3" sigma-stand="2.0487527686724305" sigma-channel="1.5250090301494337" sigma-noise="0.15194676898253962" total="2.558540261513291">
        <stand>1.6704124001152313e-07 3.37494101513104e-05 1.4250086866475757 8.122092534172258e-05 1.2412124300734547e-21 1.4650705155053727 0.0001715010894842843 0.14250086866475759</stand>
        <channel-parameters>0.02116464750429864 1.4326141216850647 0.02657633923127264 0.013394432458942557 0.014102743357123472 0.0001784951408932721 0.5212837482823737</channel-parameters>
      </budget-entry>
      <budget-entry position="D026" channel="G4" sigma-stand="2.538195036319579" sigma-channel="2.074831928837859" sigma-noise="0.1509502624367672" total="3.2817902975437216">
        <stand>1.3514747372444995e-07 2.6874883135403896e-09 5.578329705723429e-06 6.4676771147160105e-09 2.0496609938914924e-20 1.4656127125737997 2.072296653258884 5.578329705723453e-07</stand>
        <channel-parameters>0.020902408892138086 0.00012137284600000402 2.244383955779467e-06 0.02247761343279827 0.02286650097263675 2.074478844869461 9.852833439304959e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G1" sigma-stand="6.147448565678472" sigma-channel="5.00114065424088" sigma-noise="0.15431965374431444" total="7.926307227624663">
        <stand>1.1549642987041733e-07 3.3744556749513964e-05 4.274648073579061 8.120924520321959e-05 5.80888804953539e-21 4.397246995126147 0.0006397655949286269 0.4274648073579061</stand>
        <channel-parameters>0.021290989038818188 4.383491428128633 0.0270688692441553 0.014181223875846746 0.013317668399085459 0.0006445745772204279 2.4072486016713546</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G2" sigma-stand="7.616203375915972" sigma-channel="6.410145858251633" sigma-noise="0.15327852055759145" total="9.955903680341567">
        <stand>4.2904837254146866e-08 3.931755795004545e-09 0.0003778788835841707 9.462116299387236e-09 2.2046773715807652e-20 4.396683143102664 6.218981512936852 3.778788835841707e-05</stand>
        <channel-parameters>0.021686662633981182 0.0005050491714595998 3.1923503858124575e-06 0.02439501516351998 0.024283244297312507 6.41001673639273 6.392323967354333e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G3" sigma-stand="6.147313737074209" sigma-channel="4.574753346816877" sigma-noise="0.15194676898253962" total="7.664262664264432">
        <stand>1.6704124001152313e-07 3.374941015131039e-05 4.275499790554395 8.122092534172258e-05 3.723637290220364e-21 4.396222067413817 0.0005144396907316254 0.4275499790554395</stand>
        <channel-parameters>0.02116464750429864 4.298846349919044 0.026576339231272637 0.013394432458942555 0.014102743357123474 0.0005354192521712655 1.5642107962241336</channel-parameters>
      </budget-entry>
      <budget-entry position="D027" channel="G4" sigma-stand="7.61633678857877" sigma-channel="6.224987696291189" sigma-noise="0.1509502624367672" total="9.837776368558332">
        <stand>1.3514747372444995e-07 2.6874883135382943e-09 0.00045717077868525773 6.467677114720145e-09 2.84196692430333e-20 4.397847012022271 6.218321921934402 4.571707786852578e-05</stand>
        <channel-parameters>0.02090240889213809 0.00035482522796413885 2.2443839557794664e-06 0.022477613432798277 0.022866500972636736 6.2248700046659815 0.0002956528264885567</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G1" sigma-stand="6.147252513259804" sigma-channel="5.00056786849905" sigma-noise="0.15431965374431444" total="7.925793778844859">
        <stand>1.1549642987041733e-07 3.374455674951397e-05 4.2748849882971465 8.120924520321959e-05 5.214498808368434e-21 4.396740265941519 0.0006388222443983873 0.4274884988297146</stand>
        <channel-parameters>0.021290989038818188 4.382990276008378 0.0270688692441553 0.014181223875846746 0.013317668399085459 0.0006436241357243239 2.4069711955755695</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G2" sigma-stand="7.615329547555232" sigma-channel="6.409411316496647" sigma-noise="0.15327852055759145" total="9.954762269726354">
        <stand>4.2904837254146866e-08 3.931755795003303e-09 0.0006147632489180168 9.462116299387236e-09 2.2046773715807652e-20 4.39617746060898 6.218268848400506 6.147632489180166e-05</stand>
        <channel-parameters>0.021686662633981182 0.0005009139561194883 3.1923503858124575e-06 0.02439501516351998 0.024283244297312507 6.409282180164205 6.39158875714722e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G3" sigma-stand="6.146786020361086" sigma-channel="4.574220160612111" sigma-noise="0.15194676898253962" total="7.663521140993935">
        <stand>1.6704124001152313e-07 3.374941015131039e-05 4.275262931020943 8.122092534172258e-05 7.299749567683462e-21 4.395716806964967 0.000514471479592239 0.4275262931020942</stand>
        <channel-parameters>0.02116464750429864 4.298344357487118 0.026576339231272637 0.013394432458942555 0.014102743357123474 0.0005354523374255408 1.564031020535627</channel-parameters>
      </budget-entry>
      <budget-entry position="D028" channel="G4" sigma-stand="7.615460945046324" sigma-channel="6.224270975079789" sigma-noise="0.1509502624367672" total="9.83664478155414">
        <stand>1.3514747372444995e-07 2.6874883135382943e-09 0.00022022366929939994 6.467677114727494e-09 2.84196692430333e-20 4.397342574871835 6.217605940855526 2.2022366929939998e-05</stand>
        <channel-parameters>0.02090240889213809 0.0003594718829820755 2.2443839557794664e-06 0.022477613432798277 0.022866500972636736 6.224153269637182 0.0002956189148338526</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G1" sigma-stand="12.29479910493956" sigma-channel="10.001760285069356" sigma-noise="0.15431965374431444" total="15.849956100454822">
        <stand>1.1549642987041733e-07 3.3744556749513964e-05 8.549414617508418 8.120924520321957e-05 1.161777609907078e-20 8.794240625659977 0.001279059514592134 0.8549414617508416</stand>
        <channel-parameters>0.02129098903881819 8.766732280197141 0.0270688692441553 0.014181223875846742 0.013317668399085459 0.001288673933692804 4.814358500294817</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G2" sigma-stand="15.231969836256296" sigma-channel="12.81973078809887" sigma-noise="0.15327852055759145" total="19.909341949869063">
        <stand>4.290483725414685e-08 3.931755795003381e-09 0.0008742129394236474 9.462116299372194e-09 1.1023386857903826e-20 8.79311344495849 12.437606693605531 8.742129394236471e-05</stand>
        <channel-parameters>0.021686662633981182 0.001008030735249144 3.1923503858124584e-06 0.024395015163519978 0.024283244297312503 12.819666194671196 0.00012784280329605107</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G3" sigma-stand="12.294363604703426" sigma-channel="9.148988839770443" sigma-noise="0.15194676898253962" total="15.325745040796697">
        <stand>1.6704124001152313e-07 3.3749410151310394e-05 8.550881138353837 8.122092534172258e-05 7.447274580440729e-21 8.79219150460321 0.0010288952758935573 0.8550881138353837</stand>
        <channel-parameters>0.021164647504298636 8.597441703622126 0.026576339231272637 0.013394432458942555 0.01410274335712347 0.0010708550469696683 3.128331704604014</channel-parameters>
      </budget-entry>
      <budget-entry position="D029" channel="G4" sigma-stand="15.232235653995007" sigma-channel="12.44944051557451" sigma-noise="0.1509502624367672" total="19.673137984353044">
        <stand>1.3514747372445003e-07 2.6874883135370135e-09 0.0007958550096486246 6.467677114718997e-09 2.3769177912355124e-20 8.795441805469324 12.436285853329366 7.958550096486247e-05</stand>
        <channel-parameters>0.02090240889213809 0.0007119737834372463 2.2443839557794664e-06 0.022477613432798277 0.022866500972636736 12.449381641817565 0.0005912886971497612</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G1" sigma-stand="12.294603034272258" sigma-channel="10.001187485889817" sigma-noise="0.15431965374431444" total="15.849442559717597">
        <stand>1.1549642987041733e-07 3.3744556749513964e-05 8.549651506243997 8.120924520321959e-05 5.943892411669562e-22 8.793733896475352 0.0012781161640618946 0.8549651506243997</stand>
        <channel-parameters>0.02129098903881819 8.766231128076884 0.0270688692441553 0.014181223875846742 0.013317668399085459 0.0012877234921966998 4.8140810941990315</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G2" sigma-stand="15.231096007893763" sigma-channel="12.818996235247104" sigma-noise="0.15327852055759145" total="19.908200430622077">
        <stand>4.290483725414685e-08 3.931755795004622e-09 0.001111071325580728 9.462116299379543e-09 3.3070160573711475e-20 8.792607762464801 12.436894029069185 0.00011110713255807277</stand>
        <channel-parameters>0.021686662633981182 0.0010038955199090326 3.1923503858124584e-06 0.024395015163519978 0.024283244297312503 12.81893163844267 0.00012783545119398</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G3" sigma-stand="12.293835906237968" sigma-channel="9.148455638921808" sigma-noise="0.15194676898253962" total="15.325003415576466">
        <stand>1.6704124001152313e-07 3.3749410151310394e-05 8.550644304796839 8.122092534172258e-05 3.576112277463097e-21 8.79168624415436 0.0010289270647541714 0.8550644304796837</stand>
        <channel-parameters>0.021164647504298636 8.596939711190199 0.026576339231272637 0.013394432458942555 0.01410274335712347 0.0010708881322239441 3.1281519289155075</channel-parameters>
      </budget-entry>
      <budget-entry position="D030" channel="G4" sigma-stand="15.231359810463644" sigma-channel="12.448723784200372" sigma-noise="0.1509502624367672" total="19.67200629099261">
        <stand>1.3514747372445003e-07 2.687488313539497e-09 0.0005589338863206908 6.4676771147263445e-09 3.479256477025895e-20 8.794937368318886 12.435569872250488 5.5893388632069094e-05</stand>
        <channel-parameters>0.02090240889213809 0.0007166204384551828 2.2443839557794664e-06 0.022477613432798277 0.022866500972636736 12.448664906788762 0.0005912547854950573</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G1" sigma-stand="20.491266502988108" sigma-channel="16.669326115720573" sigma-noise="0.15431965374431444" total="26.415568337710592">
        <stand>1.1549642987041729e-07 3.374455674951397e-05 14.249103356222248 8.120924520321959e-05 4.919883308652182e-21 14.656898799705091 0.0021314514074768105 1.4249103356222244</stand>
        <channel-parameters>0.02129098903881819 14.61105341628848 0.0270688692441553 0.014181223875846744 0.013317668399085459 0.002147473075655972 8.023838365126098</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G2" sigma-stand="25.38632511714527" sigma-channel="21.365904271784682" sigma-noise="0.15327852055759145" total="33.181182357012716">
        <stand>4.290483725414685e-08 3.931755795002327e-09 0.0015360051535035207 9.46211629938984e-09 5.167212589642418e-21 14.655020514099585 20.729106934497107 0.00015360051535035207</stand>
        <channel-parameters>0.021686662633981182 0.0016786728203018698 3.1923503858124575e-06 0.02439501516351998 0.024283244297312503 21.365865472375823 0.00021306888812606148</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G3" sigma-stand="20.490430086023483" sigma-channel="15.248047659645515" sigma-noise="0.15194676898253962" total="25.541804367774052">
        <stand>1.6704124001152313e-07 3.374941015131039e-05 14.25138958861488 8.122092534172257e-05 4.341403318486865e-22 14.653484087522404 0.0017148360561094677 1.4251389588614878</stand>
        <channel-parameters>0.02116464750429864 14.328902175226238 0.026576339231272637 0.013394432458942555 0.01410274335712347 0.0017847694400342066 5.213826249110522</channel-parameters>
      </budget-entry>
      <budget-entry position="D031" channel="G4" sigma-stand="25.386767474983575" sigma-channel="20.74876585284966" sigma-noise="0.1509502624367672" total="32.78752862334998">
        <stand>1.3514747372444998e-07 2.687488313539523e-09 0.0012474205077372658 6.4676771147172356e-09 7.46375151837238e-21 14.658901530065396 20.72690442852265 0.0001247420507737266</stand>
        <channel-parameters>0.02090240889213809 0.0011881718574013888 2.244383955779466e-06 0.022477613432798277 0.02286650097263674 20.748730491353008 0.0009854698580313676</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G1" sigma-stand="20.49107038906191" sigma-channel="16.668753313674205" sigma-noise="0.15431965374431444" total="26.415054746813347">
        <stand>1.1549642987041729e-07 3.3744556749513964e-05 14.249340183365115 8.12092452032196e-05 1.0008811169797549e-21 14.656392070520464 0.002130508056946571 1.4249340183365111</stand>
        <channel-parameters>0.02129098903881819 14.610552264168225 0.0270688692441553 0.014181223875846744 0.013317668399085459 0.002146522634159868 8.023560959030318</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G2" sigma-stand="25.38545128877866" sigma-channel="21.365169716565536" sigma-noise="0.15327852055759145" total="33.18004081458411">
        <stand>4.290483725414685e-08 3.931755795001906e-09 0.0017728019548371055 9.462116299392136e-09 1.1482694643649817e-21 14.654514831605896 20.72839426996076 0.00017728019548371056</stand>
        <channel-parameters>0.021686662633981182 0.001674537604961758 3.1923503858124575e-06 0.02439501516351998 0.024283244297312503 21.365130916147294 0.00021306153602399037</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G3" sigma-stand="20.489902430815132" sigma-channel="15.247514455672698" sigma-noise="0.15194676898253962" total="25.541062752377318">
        <stand>1.6704124001152313e-07 3.3749410151310394e-05 14.25115281663625 8.122092534172257e-05 1.9162237280233855e-21 14.65297882707355 0.001714867844970081 1.4251152816636248</stand>
        <channel-parameters>0.02116464750429864 14.32840018279431 0.026576339231272637 0.013394432458942555 0.01410274335712347 0.0017848025252884816 5.213646473422015</channel-parameters>
      </budget-entry>
      <budget-entry position="D032" channel="G4" sigma-stand="25.38589163145497" sigma-channel="20.74804911930742" sigma-noise="0.1509502624367672" total="32.78639690729829">
        <stand>1.3514747372444998e-07 2.687488313539523e-09 0.0010105609855449271 6.467677114721446e-09 1.1482694643649817e-21 14.658397092914953 20.72618844744378 0.00010105609855449271</stand>
        <channel-parameters>0.02090240889213809 0.0011928185124193257 2.244383955779466e-06 0.022477613432798277 0.02286650097263674 20.74801375632421 0.0009854359463766637</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G1" sigma-stand="2.5388018262301912" sigma-channel="2.0887852863634344" sigma-noise="0.15431965374431444" total="3.291254052930265">
        <stand>6.092358794666632e-08 3.469730787814608e-09 2.8638872232682425e-05 8.350212463249529e-09 9.760290447102345e-21 1.4659179081035911 2.072824015381565 2.8638872232682394e-06</stand>
        <channel-parameters>0.021290989038818188 0.00014824733510252847 2.7833137564952217e-06 0.02456608394221366 0.02305919647067908 2.0884049938883913 8.2516687294781e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G2" sigma-stand="2.0492780713459835" sigma-channel="1.4516256572141015" sigma-noise="0.15327852055759145" total="2.5159991985781933">
        <stand>2.2858080815258247e-07 3.375122863451657e-05 1.4250854629411804 8.122530168157745e-05 1.2585731374109699e-20 1.465729608532116 0.00024120927575251486 0.14250854629411802</stand>
        <channel-parameters>0.02168666263398119 1.4394917907987779 0.027403977604598916 0.014086545498825015 0.014014462010479872 0.0002486187635918269 0.18293235323371024</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G3" sigma-stand="2.5388480388525383" sigma-channel="2.1580341562675396" sigma-noise="0.15194676898253962" total="3.3355582148430516">
        <stand>6.375431554703528e-09 2.7921779449058524e-09 0.00023692294074982315 6.719621924880046e-09 2.9166044394870534e-20 1.4655757759542223 2.0731225126913637 2.369229407498231e-05</stand>
        <channel-parameters>0.02116464750429864 0.00012126484753342863 2.1987308200422693e-06 0.02320788074594275 0.024425800304625562 2.15766731339493 4.314205623682208e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D033" channel="G4" sigma-stand="2.0496152252209465" sigma-channel="1.9414012976762218" sigma-noise="0.1509502624367672" total="2.82714477022422">
        <stand>9.06609229718662e-09 3.374763974231399e-05 1.4251708391849547 8.121666469668386e-05 5.4657458300238315e-21 1.466117149724236 0.0001641193611423756 0.14251708391849546</stand>
        <channel-parameters>0.020902408892138086 1.4951989714936944 0.02818343834333551 0.012981476781480272 0.01320121444154618 0.00016429218383764706 1.2376772598600525</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G1" sigma-stand="2.5379234966023962" sigma-channel="2.088062590394736" sigma-noise="0.15431965374431444" total="3.2901178719833535">
        <stand>6.092358794666632e-08 3.469730787814608e-09 0.00026556128861929783 8.350212463244628e-09 2.4113658751664617e-21 1.4654111789189643 2.0721065802892076 2.655612886192977e-05</stand>
        <channel-parameters>0.021290989038818188 0.00015221921318099623 2.7833137564952217e-06 0.02456608394221366 0.02305919647067908 2.0876821659886025 8.248816345081961e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G2" sigma-stand="2.0490828371347196" sigma-channel="1.4511225567078336" sigma-noise="0.15327852055759145" total="2.51554993051036">
        <stand>2.2858080815258247e-07 3.375122863451656e-05 1.4253223550038294 8.122530168157745e-05 5.236806802173816e-21 1.465223926038432 0.00024173838927018035 0.14253223550038288</stand>
        <channel-parameters>0.02168666263398119 1.4389924697579022 0.027403977604598916 0.014086545498825015 0.014014462010479872 0.00024916413046526626 0.18286924085062115</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G3" sigma-stand="2.5379698470155305" sigma-channel="2.1572867169875765" sigma-noise="0.15194676898253962" total="3.334406205646712">
        <stand>6.375431554703528e-09 2.792177944907508e-09 5.5710788843498074e-08 6.719621924875147e-09 2.2965389287299633e-22 1.4650705155053725 2.0724042387905053 5.571078884348864e-09</stand>
        <channel-parameters>0.02116464750429864 0.00011582459268452911 2.1987308200422693e-06 0.02320788074594275 0.024425800304625562 2.1569197472918855 4.312718291873361e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D034" channel="G4" sigma-stand="2.0490879920438165" sigma-channel="1.9407346315818697" sigma-noise="0.1509502624367672" total="2.8263047413697455">
        <stand>9.06609229718662e-09 3.3747639742313995e-05 1.424933884376215 8.121666469668386e-05 5.4657458300238315e-21 1.4656127125738 0.0001659917325958886 0.1424933884376215</stand>
        <channel-parameters>0.020902408892138086 1.4946858524072406 0.02818343834333551 0.012981476781480272 0.01320121444154618 0.00016616652695543473 1.2372514204990974</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G1" sigma-stand="7.615527141615238" sigma-channel="6.264618961472698" sigma-noise="0.15431965374431444" total="9.862328271389742">
        <stand>6.092358794666633e-08 3.4697307878152545e-09 0.0003228428822353056 8.35021246323663e-09 1.825748448340321e-20 4.397246995126147 6.21775461105234 3.228428822353055e-05</stand>
        <channel-parameters>0.021290989038818188 0.0004487138833860531 2.7833137564952217e-06 0.02456608394221366 0.02305919647067908 6.264492153765386 0.0002475215380403816</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G2" sigma-stand="6.147638932880984" sigma-channel="4.352889018498889" sigma-noise="0.15327852055759145" total="7.534228663991198">
        <stand>2.2858080815258252e-07 3.375122863451657e-05 4.275493284734847 8.122530168157743e-05 6.336353309286201e-21 4.396683143102664 0.00072415694077521 0.4275493284734847</stand>
        <channel-parameters>0.021686662633981182 4.317976051355457 0.02740397760459891 0.01408654549882501 0.01401446201047987 0.00074640165764892 0.5487339473180415</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G3" sigma-stand="7.615665917281519" sigma-channel="6.472376688338175" sigma-noise="0.15194676898253962" total="9.995654814967903">
        <stand>6.375431554703528e-09 2.792177944907928e-09 0.0004738977440344306 6.719621924874535e-09 1.0334425179284836e-20 4.396222067413816 6.218649264173234 4.738977440344307e-05</stand>
        <channel-parameters>0.02116464750429864 0.00035835428775138643 2.1987308200422693e-06 0.02320788074594275 0.02442580030462556 6.472254374081746 0.00012941129539237775</channel-parameters>
      </budget-entry>
      <budget-entry position="D035" channel="G4" sigma-stand="6.148318429350771" sigma-channel="5.822455991378325" sigma-noise="0.1509502624367672" total="8.469096720545906">
        <stand>9.066092297186623e-09 3.3747639742313995e-05 4.275275558896448 8.121666469668386e-05 5.6495362257361555e-21 4.397847012022271 0.00049423045488064 0.4275275558896447</stand>
        <channel-parameters>0.02090240889213809 4.485083795394628 0.028183438343335514 0.012981476781480273 0.013201214441546181 0.000494750894630729 3.712605940219203</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G1" sigma-stand="7.614648811986133" sigma-channel="6.263896148490656" sigma-noise="0.15431965374431444" total="9.861190903967415">
        <stand>6.092358794666633e-08 3.4697307878164965e-09 0.0005597576003206347 8.350212463229281e-09 1.825748448340321e-20 4.39674026594152 6.217037175959981 5.597576003206348e-05</stand>
        <channel-parameters>0.021290989038818188 0.00045268576146452087 2.7833137564952217e-06 0.02456608394221366 0.02305919647067908 6.2637693258655975 0.00024749301419642024</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G2" sigma-stand="6.14744369326113" sigma-channel="4.352385746355698" sigma-noise="0.15327852055759145" total="7.533778597208748">
        <stand>2.2858080815258252e-07 3.375122863451656e-05 4.275730169100181 8.122530168157745e-05 6.336353309286201e-21 4.39617746060898 0.0007246860542928755 0.4275730169100181</stand>
        <channel-parameters>0.021686662633981182 4.317476730314581 0.02740397760459891 0.01408654549882501 0.01401446201047987 0.0007469470245223593 0.5486708349349524</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G3" sigma-stand="7.614787725444017" sigma-channel="6.471629136064927" sigma-noise="0.15194676898253962" total="9.99450166836454">
        <stand>6.375431554703528e-09 2.792177944905445e-09 0.00023703821058156902 6.719621924881883e-09 3.238119889509249e-20 4.395716806964967 6.217930990272374 2.3703821058156895e-05</stand>
        <channel-parameters>0.02116464750429864 0.0003529140329024868 2.1987308200422693e-06 0.02320788074594275 0.02442580030462556 6.471506807978701 0.0001293964220742893</channel-parameters>
      </budget-entry>
      <budget-entry position="D036" channel="G4" sigma-stand="6.147791201580163" sigma-channel="5.821789201469273" sigma-noise="0.1509502624367672" total="8.468255555089279">
        <stand>9.066092297186623e-09 3.374763974231399e-05 4.275038611787061 8.121666469668387e-05 5.6495362257361555e-21 4.397342574871835 0.0004961028263341528 0.4275038611787061</stand>
        <channel-parameters>0.02090240889213809 4.484570676308175 0.028183438343335514 0.012981476781480273 0.013201214441546181 0.0004966252377485165 3.7121801008582462</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G1" sigma-stand="15.230615117020186" sigma-channel="12.52868633132786" sigma-noise="0.15431965374431444" total="19.722155880814277">
        <stand>6.092358794666633e-08 3.469730787814362e-09 0.0007641561147660561 8.350212463250353e-09 2.5491582108902595e-20 8.79424062565998 12.435150504558498 7.641561147660559e-05</stand>
        <channel-parameters>0.02129098903881819 0.0008994137058113402 2.7833137564952217e-06 0.024566083942213664 0.023059196470679087 12.528622893580879 0.0004950288141587826</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G2" sigma-stand="12.295180245767337" sigma-channel="8.70524793107602" sigma-noise="0.15327852055759145" total="15.065732412407801">
        <stand>2.2858080815258255e-07 3.375122863451657e-05 8.55110502464195 8.122530168157745e-05 1.6493197606685785e-21 8.793113444958488 0.0014485784383092529 0.855110502464195</stand>
        <channel-parameters>0.021686662633981182 8.635702442190476 0.02740397760459891 0.014086545498825011 0.014014462010479869 0.0014930759987345596 1.0974363384445385</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G3" sigma-stand="15.230892737248842" sigma-channel="12.94419614111116" sigma-noise="0.15194676898253962" total="19.988881787977558">
        <stand>6.375431554703526e-09 2.7921779449060753e-09 0.0008293527331157074 6.719621924877291e-09 2.066885035856967e-20 8.79219150460321 12.436939391396038 8.293527331157074e-05</stand>
        <channel-parameters>0.021164647504298636 0.0007139884480783232 2.1987308200422697e-06 0.023207880745942752 0.02442580030462556 12.944134965111969 0.0002588151541257113</channel-parameters>
      </budget-entry>
      <budget-entry position="D037" channel="G4" sigma-stand="12.296373233735059" sigma-channel="11.644375829746796" sigma-noise="0.1509502624367672" total="16.93561540509931">
        <stand>9.066092297186624e-09 3.3747639742313995e-05 8.550432631245172 8.121666469668386e-05 2.7568559356848705e-22 8.795441805469324 0.000989397095488036 0.8550432631245172</stand>
        <channel-parameters>0.02090240889213809 8.969911031246031 0.028183438343335514 0.012981476781480273 0.013201214441546177 0.0009904389608203516 7.424998960757927</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G1" sigma-stand="15.229736787389479" sigma-channel="12.527963507372899" sigma-noise="0.15431965374431444" total="19.72101840196807">
        <stand>6.092358794666633e-08 3.469730787815604e-09 0.0010010448503458245 8.350212463228305e-09 3.651496896680642e-20 8.793733896475354 12.434433069466138 0.00010010448503458243</stand>
        <channel-parameters>0.02129098903881819 0.000903385583889808 2.7833137564952217e-06 0.024566083942213664 0.023059196470679087 12.527900065681086 0.0004950002903148211</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G2" sigma-stand="12.294984987898143" sigma-channel="8.70474464283286" sigma-noise="0.15327852055759145" total="15.065282256049251">
        <stand>2.2858080815258255e-07 3.375122863451656e-05 8.551341883028108 8.122530168157743e-05 1.2672706618572402e-20 8.7926077624648 0.001449107551826918 0.8551341883028106</stand>
        <channel-parameters>0.021686662633981182 8.6352031211496 0.02740397760459891 0.014086545498825011 0.014014462010479869 0.0014936213656079986 1.0973732260614497</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G3" sigma-stand="15.230014545412484" sigma-channel="12.943448578242169" sigma-noise="0.15194676898253962" total="19.987728534570387">
        <stand>6.375431554703526e-09 2.7921779449060753e-09 0.0005925191761162916 6.719621924899337e-09 2.066885035856967e-20 8.791686244154361 12.43622111749518 5.925191761162916e-05</stand>
        <channel-parameters>0.021164647504298636 0.0007085481932294234 2.1987308200422697e-06 0.023207880745942752 0.02442580030462556 12.943387399008925 0.00025880028080762276</channel-parameters>
      </budget-entry>
      <budget-entry position="D038" channel="G4" sigma-stand="12.295846024214926" sigma-channel="11.64370902822658" sigma-noise="0.1509502624367672" total="16.934774145731524">
        <stand>9.066092297186624e-09 3.3747639742314e-05 8.550195710121844 8.121666469668386e-05 2.177108812223916e-20 8.794937368318887 0.0009912694669415491 0.8550195710121843</stand>
        <channel-parameters>0.02090240889213809 8.969397912159577 0.028183438343335514 0.012981476781480273 0.013201214441546177 0.0009923133039381393 7.424573121396973</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G1" sigma-stand="25.38406575132868" sigma-channel="20.880835321446952" sigma-noise="0.15431965374431444" total="32.86919366739464">
        <stand>6.092358794666632e-08 3.469730787813767e-09 0.0013525872328272943 8.350212463250429e-09 6.315482054007399e-21 14.656898799705093 20.72501169590005 0.0001352587232827294</stand>
        <channel-parameters>0.02129098903881819 0.0015003468023783897 2.7833137564952212e-06 0.024566083942213664 0.023059196470679083 20.880797213334873 0.0008250385156499839</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G2" sigma-stand="20.49190200864278" sigma-channel="14.508479774477236" sigma-noise="0.15327852055759145" total="25.108515041776112">
        <stand>2.2858080815258252e-07 3.375122863451656e-05 14.251920691324381 8.122530168157745e-05 5.099230327653036e-21 14.655020514099583 0.0024144737683546432 1.425192069132438</stand>
        <channel-parameters>0.021686662633981182 14.392670963303836 0.027403977604598912 0.014086545498825011 0.014014462010479869 0.002488641786848746 1.8290395266132013</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G3" sigma-stand="25.384528497638552" sigma-channel="21.573345816229057" sigma-noise="0.15194676898253962" total="33.31376028872507">
        <stand>6.375431554703526e-09 2.7921779449076474e-09 0.0013032792470091693 6.719621924875989e-09 5.741347321824908e-21 14.6534840875224 20.727992894359776 0.00013032792470091693</stand>
        <channel-parameters>0.02116464750429864 0.0011881673285142386 2.1987308200422693e-06 0.02320788074594275 0.02442580030462556 21.5733090864856 0.00043135363243682273</channel-parameters>
      </budget-entry>
      <budget-entry position="D039" channel="G4" sigma-stand="20.493779630724397" sigma-channel="19.40699868906454" sigma-noise="0.1509502624367672" total="28.224978080625267">
        <stand>9.066092297186623e-09 3.3747639742314e-05 14.250642047566943 8.121666469668386e-05 4.376095297543302e-22 14.658901530065396 0.0016496192829645645 1.4250642047566944</stand>
        <channel-parameters>0.02090240889213809 14.949680679047901 0.02818343834333551 0.012981476781480272 0.01320121444154618 0.0016513563824065152 12.374856321476228</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G1" sigma-stand="25.383187421694345" sigma-channel="20.880112495151035" sigma-noise="0.15431965374431444" total="32.86805616477123">
        <stand>6.092358794666632e-08 3.46973078781367e-09 0.001589414375692507 8.350212463248706e-09 2.870673660912454e-21 14.656392070520466 20.724294260807685 0.00015894143756925067</stand>
        <channel-parameters>0.02129098903881819 0.0015043186804568572 2.7833137564952212e-06 0.024566083942213664 0.023059196470679083 20.880074385435076 0.0008250099918060223</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G2" sigma-stand="20.49170670751302" sigma-channel="14.507976482799217" sigma-noise="0.15327852055759145" total="25.108064834173373">
        <stand>2.2858080815258252e-07 3.375122863451656e-05 14.252157488125713 8.122530168157745e-05 3.243664999373784e-21 14.6545148316059 0.0024150028818723085 1.4252157488125714</stand>
        <channel-parameters>0.021686662633981182 14.392171642262962 0.027403977604598912 0.014086545498825011 0.014014462010479869 0.002489187153722185 1.8289764142301124</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G3" sigma-stand="25.383650305805084" sigma-channel="21.572598251099585" sigma-noise="0.15194676898253962" total="33.31260701253127">
        <stand>6.375431554703526e-09 2.792177944907906e-09 0.0010665072683774962 6.719621924872927e-09 1.7224041965474727e-21 14.65297882707355 20.727274620458925 0.00010665072683774956</stand>
        <channel-parameters>0.02116464750429864 0.001182727073665339 2.1987308200422693e-06 0.02320788074594275 0.02442580030462556 21.57256152038256 0.00043133875911873415</channel-parameters>
      </budget-entry>
      <budget-entry position="D040" channel="G4" sigma-stand="20.49325246446802" sigma-channel="19.406331885067196" sigma-noise="0.1509502624367672" total="28.224136829804557">
        <stand>9.066092297186623e-09 3.374763974231399e-05 14.25040518804475 8.121666469668386e-05 6.035423168533616e-21 14.658397092914958 0.0016514916544180776 1.4250405188044752</stand>
        <channel-parameters>0.02090240889213809 14.949167559961447 0.02818343834333551 0.012981476781480272 0.01320121444154618 0.001653230725524303 12.374430482115274</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G1" sigma-stand="2.538801840094928" sigma-channel="2.0887852866976786" sigma-noise="0.15431965374431444" total="3.291254063837348">
        <stand>6.092358794666633e-08 3.4697307878145758e-09 0.00026556128861934895 8.350212463261164e-09 2.4113658751664617e-21 1.4659179081035911 2.072824015381565 2.6556128861934884e-05</stand>
        <channel-parameters>0.021290989038818188 0.00015288427177676792 2.783313756496192e-06 0.02456608394221366 0.02305919647067908 2.0884049938883913 8.25166872950183e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G2" sigma-stand="2.0494444625499786" sigma-channel="1.4516211922601892" sigma-noise="0.15327852055759145" total="2.516132149899919">
        <stand>2.2858080815258247e-07 3.375122863451656e-05 1.4253223550038294 8.122530168157745e-05 5.2036461761322944e-21 1.465729608532116 0.00024120927575226094 0.14253223550038288</stand>
        <channel-parameters>0.02168666263398119 1.439487288208442 0.027403977604598916 0.014086545498825011 0.014014462010479876 0.0002486187635915652 0.1829323532337103</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G3" sigma-stand="2.538848027687277" sigma-channel="2.158034155967517" sigma-noise="0.15194676898253962" total="3.3355582061505453">
        <stand>6.375431554703512e-09 2.7921779449151623e-09 5.5710789141379385e-08 6.719621924877424e-09 2.2965389287299633e-22 1.465575775954222 2.0731225126913637 5.571078914138611e-09</stand>
        <channel-parameters>0.02116464750429864 0.0001158026176007239 2.198730820047825e-06 0.023207880745942752 0.02442580030462555 2.15766731339493 4.3142056236795604e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D041" channel="G4" sigma-stand="2.049448821507298" sigma-channel="1.941403836272094" sigma-noise="0.1509502624367672" total="2.8270258769950063">
        <stand>9.066092297186588e-09 3.3747639742313995e-05 1.424933884376215 8.121666469668386e-05 9.19894969628703e-21 1.4661171497242353 0.0001641193611421217 0.1424933884376215</stand>
        <channel-parameters>0.020902408892138086 1.495202267664441 0.02818343834333551 0.012981476781480272 0.013201214441546183 0.0001642921838373929 1.2376772598600525</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G1" sigma-stand="2.537923482732861" sigma-channel="2.088062590061853" sigma-noise="0.15431965374431444" total="3.290117861073441">
        <stand>6.092358794666633e-08 3.4697307878145758e-09 2.8638872232733505e-05 8.350212463266064e-09 9.760290447102345e-21 1.4654111789189643 2.0721065802892076 2.8638872232733466e-06</stand>
        <channel-parameters>0.021290989038818188 0.00014758227650686149 2.783313756496192e-06 0.02456608394221366 0.02305919647067908 2.0876821659886025 8.248816345105677e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G2" sigma-stand="2.0489164165633538" sigma-channel="1.4511270216606567" sigma-noise="0.15327852055759145" total="2.5154169475299453">
        <stand>2.2858080815258247e-07 3.375122863451656e-05 1.4250854629411804 8.122530168157745e-05 2.145278395803589e-21 1.4652239260384325 0.00024173838926992654 0.14250854629411802</stand>
        <channel-parameters>0.02168666263398119 1.4389969723482376 0.027403977604598916 0.014086545498825011 0.014014462010479876 0.00024916413046500465 0.18286924085062117</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G3" sigma-stand="2.537969858184655" sigma-channel="2.1572867172877586" sigma-noise="0.15194676898253962" total="3.3344062143422573">
        <stand>6.375431554703512e-09 2.7921779449151623e-09 0.00023692294075012104 6.719621924892122e-09 2.9166044394870534e-20 1.4650705155053725 2.0724042387905053 2.36922940750121e-05</stand>
        <channel-parameters>0.02116464750429864 0.00012128682261783288 2.198730820047825e-06 0.023207880745942752 0.02442580030462555 2.1569197472918855 4.312718291870714e-05</channel-parameters>
      </budget-entry>
      <budget-entry position="D042" channel="G4" sigma-stand="2.049254425057566" sigma-channel="1.9407320929877252" sigma-noise="0.1509502624367672" total="2.8264236655356996">
        <stand>9.066092297186588e-09 3.3747639742314e-05 1.4251708391849547 8.121666469668386e-05 1.8500251243511475e-21 1.4656127125737992 0.0001659917325956348 0.14251708391849546</stand>
        <channel-parameters>0.020902408892138086 1.4946825562364943 0.02818343834333551 0.012981476781480272 0.013201214441546183 0.0001661665269551807 1.2372514204990972</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G1" sigma-stand="7.615527155481124" sigma-channel="6.264618961806543" sigma-noise="0.15431965374431444" total="9.862328282308813">
        <stand>6.092358794666633e-08 3.4697307878126737e-09 0.0005597576003207881 8.350212463264188e-09 1.825748448340321e-20 4.397246995126147 6.21775461105234 5.5975760032078795e-05</stand>
        <channel-parameters>0.021290989038818188 0.0004533508200603975 2.783313756496192e-06 0.02456608394221366 0.02305919647067908 6.264492153765386 0.0002475215380410933</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G2" sigma-stand="6.147805328466912" sigma-channel="4.3528845520222585" sigma-noise="0.15327852055759145" total="7.534361856509449">
        <stand>2.2858080815258252e-07 3.375122863451656e-05 4.275730169100181 8.122530168157745e-05 1.5610938528396882e-20 4.396683143102665 0.0007241569407744484 0.4275730169100181</stand>
        <channel-parameters>0.021686662633981182 4.317971548765121 0.02740397760459891 0.014086545498825006 0.014014462010479876 0.0007464016576481349 0.5487339473180417</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G3" sigma-stand="7.615665906115334" sigma-channel="6.472376688038054" sigma-noise="0.15194676898253962" total="9.99565480626608">
        <stand>6.375431554703512e-09 2.79217794491599e-09 0.00023703821058246278 6.719621924874018e-09 3.238119889509249e-20 4.396222067413817 6.218649264173234 2.3703821058246267e-05</stand>
        <channel-parameters>0.02116464750429864 0.0003528920578192807 2.1987308200478245e-06 0.023207880745942752 0.024425800304625555 6.472254374081746 0.00012941129539229836</channel-parameters>
      </budget-entry>
      <budget-entry position="D043" channel="G4" sigma-stand="6.148152021278017" sigma-channel="5.822458530445041" sigma-noise="0.1509502624367672" total="8.468977659506896">
        <stand>9.066092297186591e-09 3.3747639742314e-05 4.275038611787061 8.121666469668383e-05 1.6496698342754206e-20 4.397847012022272 0.0004942304548798784 0.4275038611787061</stand>
        <channel-parameters>0.02090240889213809 4.485087091565376 0.028183438343335514 0.012981476781480273 0.013201214441546183 0.0004947508946299665 3.712605940219202</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G1" sigma-stand="7.6146487981186475" sigma-channel="6.263896148157266" sigma-noise="0.15431965374431444" total="9.861190893047398">
        <stand>6.092358794666633e-08 3.4697307878139157e-09 0.0003228428822354589 8.350212463264188e-09 1.825748448340321e-20 4.39674026594152 6.217037175959981 3.228428822354588e-05</stand>
        <channel-parameters>0.021290989038818188 0.0004480488247904909 2.783313756496192e-06 0.02456608394221366 0.02305919647067908 6.2637693258655975 0.00024749301419713175</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G2" sigma-stand="6.147277287886398" sigma-channel="4.352390212832314" sigma-noise="0.15327852055759145" total="7.53364539408292">
        <stand>2.2858080815258252e-07 3.375122863451656e-05 4.275493284734847 8.122530168157745e-05 1.7459222045314593e-20 4.396177460608981 0.000724686054292114 0.4275493284734847</stand>
        <channel-parameters>0.021686662633981182 4.317481232904917 0.02740397760459891 0.014086545498825006 0.014014462010479876 0.0007469470245215744 0.5486708349349526</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G3" sigma-stand="7.61478773661149" sigma-channel="6.471629136365101" sigma-noise="0.15194676898253962" total="9.99450167706738">
        <stand>6.375431554703512e-09 2.792177944917232e-09 0.00047389774403532443 6.719621924881366e-09 1.0334425179284836e-20 4.395716806964967 6.217930990272374 4.738977440353243e-05</stand>
        <channel-parameters>0.02116464750429864 0.0003583762628363897 2.1987308200478245e-06 0.023207880745942752 0.024425800304625555 6.471506807978701 0.0001293964220742099</channel-parameters>
      </budget-entry>
      <budget-entry position="D044" channel="G4" sigma-stand="6.147957619419301" sigma-channel="5.821786662403025" sigma-noise="0.1509502624367672" total="8.468374626481715">
        <stand>9.066092297186591e-09 3.3747639742313995e-05 4.275275558896448 8.121666469668383e-05 5.473311484850382e-21 4.397342574871835 0.0004961028263333914 0.4275275558896447</stand>
        <channel-parameters>0.02090240889213809 4.484567380137428 0.028183438343335514 0.012981476781480273 0.013201214441546183 0.0004966252377477543 3.7121801008582462</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G1" sigma-stand="15.230615130884951" sigma-channel="12.528686331661598" sigma-noise="0.15431965374431444" total="19.72215589173348">
        <stand>6.092358794666633e-08 3.469730787814168e-09 0.0010010448503461312 8.350212463268724e-09 3.651496896680642e-20 8.794240625659981 12.435150504558498 0.0001001044850346131</stand>
        <channel-parameters>0.02129098903881819 0.0009040506424858414 2.7833137564961923e-06 0.024566083942213664 0.023059196470679087 12.528622893580879 0.0004950288141602057</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G2" sigma-stand="12.295346625551515" sigma-channel="8.705243464456517" sigma-noise="0.15327852055759145" total="15.065865614785904">
        <stand>2.2858080815258255e-07 3.375122863451656e-05 8.551341883028108 8.122530168157745e-05 1.8482835169177083e-21 8.79311344495849 0.0014485784383077298 0.8551341883028106</stand>
        <channel-parameters>0.021686662633981182 8.63569793960014 0.02740397760459891 0.014086545498825006 0.014014462010479874 0.0014930759987329897 1.0974363384445387</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G3" sigma-stand="15.230892726083558" sigma-channel="12.944196140811023" sigma-noise="0.15194676898253962" total="19.988881779275605">
        <stand>6.375431554703512e-09 2.792177944917232e-09 0.0005925191761180791 6.7196219248836056e-09 2.066885035856967e-20 8.792191504603208 12.436939391396038 5.925191761180791e-05</stand>
        <channel-parameters>0.021164647504298636 0.0007085262181471158 2.198730820047825e-06 0.023207880745942752 0.02442580030462555 12.944134965111969 0.0002588151541255525</channel-parameters>
      </budget-entry>
      <budget-entry position="D045" channel="G4" sigma-stand="12.29620684147103" sigma-channel="11.644378368857604" sigma-noise="0.1509502624367672" total="16.9354963395552">
        <stand>9.066092297186593e-09 3.3747639742314e-05 8.550195710121844 8.121666469668386e-05 2.1970009827604588e-20 8.795441805469322 0.0009893970954865132 0.8550195710121843</stand>
        <channel-parameters>0.02090240889213809 8.969914327416777 0.028183438343335514 0.012981476781480273 0.013201214441546181 0.000990438960818827 7.424998960757924</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G1" sigma-stand="15.229736773523916" sigma-channel="12.52796350703939" sigma-noise="0.15431965374431444" total="19.721018391048396">
        <stand>6.092358794666633e-08 3.469730787816651e-09 0.0007641561147663625 8.350212463268724e-09 2.5491582108902595e-20 8.793733896475354 12.434433069466138 7.641561147663623e-05</stand>
        <channel-parameters>0.02129098903881819 0.0008987486472159351 2.7833137564961923e-06 0.024566083942213664 0.023059196470679087 12.527900065681086 0.0004950002903162443</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G2" sigma-stand="12.294818603220103" sigma-channel="8.704749109452374" sigma-noise="0.15327852055759145" total="15.065149048365347">
        <stand>2.2858080815258255e-07 3.375122863451656e-05 8.55110502464195 8.122530168157745e-05 1.8482835169177083e-21 8.792607762464801 0.001449107551825395 0.855110502464195</stand>
        <channel-parameters>0.021686662633981182 8.635207623739936 0.02740397760459891 0.014086545498825006 0.014014462010479874 0.0014936213656064291 1.0973732260614497</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G3" sigma-stand="15.230014556578409" sigma-channel="12.943448578542332" sigma-noise="0.15194676898253962" total="19.987728543272844">
        <stand>6.375431554703512e-09 2.7921779449147483e-09 0.0008293527331174949 6.7196219248836056e-09 2.066885035856967e-20 8.79168624415436 12.43622111749518 8.293527331174947e-05</stand>
        <channel-parameters>0.021164647504298636 0.0007140104231642249 2.198730820047825e-06 0.023207880745942752 0.02442580030462555 12.943387399008925 0.00025880028080746404</channel-parameters>
      </budget-entry>
      <budget-entry position="D046" channel="G4" sigma-stand="12.29601242136161" sigma-channel="11.643706489116" sigma-noise="0.1509502624367672" total="16.934893216453734">
        <stand>9.066092297186593e-09 3.3747639742314e-05 8.550432631245172 8.121666469668386e-05 1.1100150746106886e-20 8.794937368318887 0.000991269466940026 0.8550432631245172</stand>
        <channel-parameters>0.02090240889213809 8.969394615988831 0.028183438343335514 0.012981476781480273 0.013201214441546181 0.0009923133039366147 7.424573121396973</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G1" sigma-stand="25.384065765189998" sigma-channel="20.880835321780644" sigma-noise="0.15431965374431444" total="32.86919367831138">
        <stand>6.092358794666633e-08 3.4697307878161602e-09 0.0015894143756930176 8.350212463258083e-09 2.870673660912454e-21 14.656898799705093 20.72501169590005 0.00015894143756930174</stand>
        <channel-parameters>0.02129098903881819 0.001504983739053101 2.7833137564961923e-06 0.024566083942213664 0.023059196470679083 20.880797213334873 0.0008250385156523559</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G2" sigma-stand="20.49206834614557" sigma-channel="14.508475307827247" sigma-noise="0.15327852055759145" total="25.108648214625145">
        <stand>2.2858080815258252e-07 3.375122863451656e-05 14.252157488125713 8.122530168157743e-05 1.9073229576392088e-21 14.655020514099583 0.002414473768352104 1.4252157488125714</stand>
        <channel-parameters>0.021686662633981182 14.3926664607135 0.027403977604598912 0.01408654549882501 0.014014462010479874 0.002488641786846129 1.8290395266132016</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G3" sigma-stand="25.384528486476043" sigma-channel="21.573345815928914" sigma-noise="0.15194676898253962" total="33.313760280025065">
        <stand>6.375431554703512e-09 2.7921779449142764e-09 0.0010665072683804751 6.719621924888045e-09 1.7224041965474727e-21 14.653484087522402 20.727992894359776 0.00010665072683804748</stand>
        <channel-parameters>0.02116464750429864 0.0011827050985842294 2.1987308200478245e-06 0.023207880745942756 0.02442580030462555 21.5733090864856 0.00043135363243655797</channel-parameters>
      </budget-entry>
      <budget-entry position="D047" channel="G4" sigma-stand="20.493613280747237" sigma-channel="19.407001228184736" sigma-noise="0.1509502624367672" total="28.224859042222214">
        <stand>9.066092297186591e-09 3.3747639742314e-05 14.25040518804475 8.121666469668386e-05 5.226574420472322e-22 14.65890153006539 0.0016496192829620266 1.4250405188044752</stand>
        <channel-parameters>0.02090240889213809 14.949683975218651 0.02818343834333551 0.012981476781480272 0.013201214441546181 0.001651356382403974 12.374856321476225</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G1" sigma-stand="25.383187407832548" sigma-channel="20.880112494817478" sigma-noise="0.15431965374431444" total="32.868056153854205">
        <stand>6.092358794666633e-08 3.4697307878156106e-09 0.001352587232827805 8.350212463261146e-09 6.315482054007399e-21 14.65639207052047 20.724294260807685 0.00013525872328278045</stand>
        <channel-parameters>0.02129098903881819 0.001499681743783194 2.7833137564961923e-06 0.024566083942213664 0.023059196470679083 20.880074385435076 0.0008250099918083942</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G2" sigma-stand="20.491540367074677" sigma-channel="14.507980949449214" sigma-noise="0.15327852055759145" total="25.10793165814135">
        <stand>2.2858080815258252e-07 3.375122863451656e-05 14.251920691324381 8.122530168157743e-05 2.5781046375365012e-21 14.654514831605901 0.0024150028818697698 1.425192069132438</stand>
        <channel-parameters>0.021686662633981182 14.392176144853297 0.027403977604598912 0.01408654549882501 0.014014462010479874 0.0024891871537195682 1.8289764142301126</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G3" sigma-stand="25.38365031696798" sigma-channel="21.572598251399747" sigma-noise="0.15194676898253962" total="33.312607021231585">
        <stand>6.375431554703512e-09 2.7921779449146966e-09 0.0013032792470121482 6.719621924886515e-09 5.741347321824908e-21 14.65297882707355 20.727274620458925 0.0001303279247012148</stand>
        <channel-parameters>0.02116464750429864 0.0011881893036013386 2.1987308200478245e-06 0.023207880745942756 0.02442580030462555 21.57256152038256 0.0004313387591184695</channel-parameters>
      </budget-entry>
      <budget-entry position="D048" channel="G4" sigma-stand="20.493418817374007" sigma-channel="19.40632934594713" sigma-noise="0.1509502624367672" total="28.224255871313908">
        <stand>9.066092297186591e-09 3.3747639742313995e-05 14.250642047566943 8.121666469668386e-05 9.353167808033975e-22 14.658397092914955 0.0016514916544155393 1.4250642047566944</stand>
        <channel-parameters>0.02090240889213809 14.949164263790701 0.02818343834333551 0.012981476781480272 0.013201214441546181 0.001653230725521762 12.374430482115269</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G1" sigma-stand="2.519795282868332" sigma-channel="1.403431916762212" sigma-noise="0.15431965374431444" total="2.8883912422115046">
        <stand>5.5949685108989394e-08 6.986305532277011e-06 0.2952110235543593 1.6813159030262422e-05 1.2926532761095027e-20 2.502268410965481 0.00015101654670046153 0.02952110235543593</stand>
        <channel-parameters>0.021290989038818188 0.3025496473911293 0.005604204327136375 0.024209354482335577 0.022730400673868428 0.00015215170605352503 1.36985304154153</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G2" sigma-stand="1.9328950684958166" sigma-channel="1.6840448847598075" sigma-noise="0.15327852055759145" total="2.5681870696204054">
        <stand>7.425729956028548e-09 1.686975727005925e-05 0.7122714475502345 4.05985553413076e-05 1.8372311429839707e-20 1.0365979062935327 1.4659959765992607 0.07122714475502342</stand>
        <channel-parameters>0.02168666263398119 0.7194978210876096 0.013697233230524285 0.0031636086758246233 0.03119069372475722 1.511028570504304 0.18298066872300495</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G3" sigma-stand="1.7813081232109211" sigma-channel="1.7369256020171457" sigma-noise="0.15194676898253962" total="2.4926004488012254">
        <stand>7.692718363201985e-08 4.0735205522541384e-05 1.7201491085456144 9.803285662453561e-05 2.4664069776957e-21 0.4296004174345913 0.00012124710523649163 0.1720149108545614</stand>
        <channel-parameters>0.02116464750429864 1.7297503865522226 0.03207737959771826 0.003928184158635507 0.0041318671026044414 0.00012619172972701238 0.1528552508039337</channel-parameters>
      </budget-entry>
      <budget-entry position="D049" channel="G4" sigma-stand="1.9329144088109673" sigma-channel="2.060348687720959" sigma-noise="0.1509502624367672" total="2.829130751399139">
        <stand>1.8679943151298285e-07 1.687890684635977e-05 0.7126566356759777 4.0620574601800786e-05 1.3147685366979039e-20 1.0365853286707118 1.465841291225618 0.07126566356759775</stand>
        <channel-parameters>0.020902408892138086 0.7478263529620328 0.014095967422895874 0.028871308902167016 0.0029685154204842894 1.4673848668344094 1.2373746974290927</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G1" sigma-stand="2.5188878528815493" sigma-channel="1.4029457350727321" sigma-noise="0.15431965374431444" total="2.8873633831723975">
        <stand>5.5949685108989394e-08 6.986305532277009e-06 0.294806605681787 1.6813159030262412e-05 1.2926532761095027e-20 2.501402796103939 0.0001503494971434933 0.0294806605681787</stand>
        <channel-parameters>0.021290989038818188 0.3024399719504627 0.005604204327136375 0.024209354482335577 0.022730400673868428 0.00015147964242650887 1.3693791654248477</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G2" sigma-stand="1.932383695165205" sigma-channel="1.683463897848052" sigma-noise="0.15327852055759145" total="2.5674212248017296">
        <stand>7.425729956028548e-09 1.6869757270059255e-05 0.7124389831352591 4.059855534130762e-05 1.8372311429839707e-20 1.0362407089128778 1.4654920466729005 0.0712438983135259</stand>
        <channel-parameters>0.02168666263398119 0.7192447890589354 0.013697233230524285 0.0031636086758246233 0.03119069372475722 1.5105091608139523 0.18291776987815395</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G3" sigma-stand="1.7812040832111022" sigma-channel="1.736330719503386" sigma-noise="0.15194676898253962" total="2.4921115894243746">
        <stand>7.692718363201985e-08 4.0735205522541384e-05 1.7200796764737143 9.803285662453561e-05 1.2080553082722417e-21 0.42944979417819185 0.00012126958335539778 0.17200796764737136</stand>
        <channel-parameters>0.02116464750429864 1.72915777226267 0.03207737959771826 0.003928184158635507 0.0041318671026044414 0.00012621512453466768 0.15280165785132555</channel-parameters>
      </budget-entry>
      <budget-entry position="D050" channel="G4" sigma-stand="1.932400899503944" sigma-channel="2.0596368471281035" sigma-noise="0.1509502624367672" total="2.8282615084502307">
        <stand>1.8679943151298285e-07 1.6878906846359764e-05 0.7128241691617739 4.0620574601800786e-05 1.3147685366979039e-20 1.0362273137744045 1.465335016149544 0.07128241691617739</stand>
        <channel-parameters>0.020902408892138086 0.7475667414679931 0.014095967422895874 0.028871308902167016 0.0029685154204842894 1.4668780586352317 1.2369473305830967</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G1" sigma-stand="7.5584784056195495" sigma-channel="4.208300938049094" sigma-noise="0.15431965374431444" total="8.652410481994812">
        <stand>5.5949685108989394e-08 6.986305532277007e-06 0.8852286462201466 1.6813159030262432e-05 5.709437709573604e-21 7.5059396180349 0.00045238259054441624 0.08852286462201465</stand>
        <channel-parameters>0.021290989038818188 0.9075392667327215 0.005604204327136374 0.024209354482335566 0.022730400673868417 0.0004557830545335588 4.109085248507907</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G2" sigma-stand="5.798173806245558" sigma-channel="5.050254261640442" sigma-noise="0.15327852055759145" total="7.690733508548704">
        <stand>7.425729956028548e-09 1.6869757270059255e-05 2.1369818809575887 4.05985553413076e-05 2.7558467144759564e-20 3.1094365214999424 4.397483999871422 0.2136981880957588</stand>
        <channel-parameters>0.021686662633981182 2.1582404312341548 0.01369723323052429 0.0031636086758246224 0.031190693724757235 4.53256630182256 0.5488791073241638</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G3" sigma-stand="5.343820316965877" sigma-channel="5.209022983982925" sigma-noise="0.15194676898253962" total="7.464142539386818">
        <stand>7.692718363201985e-08 4.0735205522541384e-05 5.160377892436917 9.803285662453561e-05 3.6241659248167254e-21 1.2886506290473745 0.0003637637938283811 0.5160377892436915</stand>
        <channel-parameters>0.02116464750429864 5.188658545367114 0.03207737959771826 0.003928184158635507 0.0041318671026044414 0.0003785985839886924 0.45851215945919277</channel-parameters>
      </budget-entry>
      <budget-entry position="D051" channel="G4" sigma-stand="5.798229691082159" sigma-channel="6.179377584341419" sigma-noise="0.1509502624367672" total="8.475078811559078">
        <stand>1.8679943151298285e-07 1.687890684635977e-05 2.1381374432355553 4.0620574601800786e-05 2.84196692430333e-20 3.109397971115829 4.39701759860078 0.21381374432355552</stand>
        <channel-parameters>0.02090240889213809 2.243219447392059 0.014095967422895872 0.028871308902167023 0.0029685154204842894 4.4016477923040505 3.711696725441282</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G1" sigma-stand="7.557570977185435" sigma-channel="4.207814582048575" sigma-noise="0.15431965374431444" total="8.651381230048067">
        <stand>5.5949685108989394e-08 6.986305532277007e-06 0.8848242414882924 1.6813159030262432e-05 5.313949148330221e-21 7.50507400317336 0.0004517155409874481 0.0884824241488292</stand>
        <channel-parameters>0.021290989038818188 0.9074295912920545 0.005604204327136374 0.024209354482335566 0.022730400673868417 0.00045511099090654274 4.108611372391225</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G2" sigma-stand="5.797662430885994" sigma-channel="5.049673125226395" sigma-noise="0.15327852055759145" total="7.68996636137018">
        <stand>7.425729956028548e-09 1.6869757270059255e-05 2.1371494110988927 4.05985553413076e-05 2.7558467144759564e-20 3.109079324119288 4.396980069945061 0.21371494110988923</stand>
        <channel-parameters>0.021686662633981182 2.1579873992054805 0.01369723323052429 0.0031636086758246224 0.031190693724757235 4.532046892132208 0.5488162084793129</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G3" sigma-stand="5.34371627916623" sigma-channel="5.20842796910046" sigma-noise="0.15194676898253962" total="7.463652818971308">
        <stand>7.692718363201985e-08 4.0735205522541384e-05 5.1603084626210665 9.803285662453561e-05 8.68319210340769e-22 1.2885000057909752 0.0003637862719472872 0.5160308462621066</stand>
        <channel-parameters>0.02116464750429864 5.188065931077562 0.03207737959771826 0.003928184158635507 0.0041318671026044414 0.00037862197879634773 0.45845856650658506</channel-parameters>
      </budget-entry>
      <budget-entry position="D052" channel="G4" sigma-stand="5.797716179745111" sigma-channel="6.178665633534814" sigma-noise="0.1509502624367672" total="8.474208393332802">
        <stand>1.8679943151298285e-07 1.6878906846359768e-05 2.1383049712776994 4.062057460180078e-05 2.84196692430333e-20 3.109039956219521 4.396511323524706 0.21383049712776991</stand>
        <channel-parameters>0.02090240889213809 2.242959835898019 0.014095967422895872 0.028871308902167023 0.0029685154204842894 4.401140984104873 3.711269358595287</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G1" sigma-stand="15.116503092107747" sigma-channel="8.416075766244953" sigma-noise="0.15431965374431444" total="17.30210425331007">
        <stand>5.594968510898939e-08 6.986305532277007e-06 1.7702550678987747 1.681315903026243e-05 1.1418875419147208e-20 15.01144642863903 0.0009044316563103484 0.17702550678987738</stand>
        <channel-parameters>0.02129098903881819 1.815023695745109 0.005604204327136373 0.02420935448233557 0.022730400673868417 0.0009112300772536096 8.217933558957474</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G2" sigma-stand="11.596091923182811" sigma-channel="10.099974275213397" sigma-noise="0.15327852055759145" total="15.378632011844953">
        <stand>7.425729956028548e-09 1.6869757270059255e-05 4.274047536172368 4.059855534130762e-05 2.7558467144759564e-20 6.218694444309556 8.794716034779665 0.4274047536172368</stand>
        <channel-parameters>0.021686662633981182 4.316354346453973 0.01369723323052429 0.0031636086758246224 0.031190693724757242 9.064872898799944 1.0977267652259024</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G3" sigma-stand="10.687588609149858" sigma-channel="10.417531126717119" sigma-noise="0.15194676898253962" total="14.925568427204174">
        <stand>7.692718363201985e-08 4.0735205522541384e-05 10.320721066158717 9.803285662453561e-05 3.7750550082703746e-21 2.57722594646655 0.0007275388267162151 1.0320721066158711</stand>
        <channel-parameters>0.021164647504298636 10.377020783589455 0.03207737959771826 0.003928184158635508 0.004131867102604441 0.0007572088653812123 0.9169975224420819</channel-parameters>
      </budget-entry>
      <budget-entry position="D053" channel="G4" sigma-stand="11.596202624844114" sigma-channel="12.358219803263198" sigma-noise="0.1509502624367672" total="16.947574988886696">
        <stand>1.8679943151298283e-07 1.687890684635977e-05 4.276358659678608 4.0620574601800786e-05 1.825748448340321e-20 6.218616934783505 8.793782059663524 0.4276358659678607</stand>
        <channel-parameters>0.02090240889213809 4.486309089037098 0.014095967422895872 0.02887130890216703 0.0029685154204842894 8.803042180508514 7.423179767459568</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G1" sigma-stand="15.115595668918845" sigma-channel="8.41558939389316" sigma-noise="0.15431965374431444" total="17.3010748749428">
        <stand>5.594968510898939e-08 6.986305532277009e-06 1.7698507075181036 1.681315903026243e-05 1.0627898296660442e-20 15.010580813777487 0.00090376460675338 0.17698507075181033</stand>
        <channel-parameters>0.02129098903881819 1.8149140203044425 0.005604204327136373 0.02420935448233557 0.022730400673868417 0.0009105580136265932 8.217459682840792</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G2" sigma-stand="11.595580540983136" sigma-channel="10.099393124777594" sigma-noise="0.15327852055759145" total="15.377864737215502">
        <stand>7.425729956028548e-09 1.686975727005925e-05 4.274215047940594 4.0598555341307614e-05 2.2046773715807652e-20 6.218337246928902 8.794212104853305 0.4274215047940593</stand>
        <channel-parameters>0.021686662633981182 4.316101314425299 0.01369723323052429 0.0031636086758246224 0.031190693724757242 9.064353489109594 1.097663866381051</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G3" sigma-stand="10.687484578776743" sigma-channel="10.416936099420555" sigma-noise="0.15194676898253962" total="14.925078631002455">
        <stand>7.692718363201985e-08 4.0735205522541384e-05 10.320651643957254 9.80328566245356e-05 7.248331849633451e-21 2.57707532321015 0.0007275613048351214 1.0320651643957248</stand>
        <channel-parameters>0.021164647504298636 10.376428169299901 0.03207737959771826 0.003928184158635508 0.004131867102604441 0.0007572322601888678 0.9169439294894739</channel-parameters>
      </budget-entry>
      <budget-entry position="D054" channel="G4" sigma-stand="11.595689106663402" sigma-channel="12.357507842121425" sigma-noise="0.1509502624367672" total="16.94670445568148">
        <stand>1.8679943151298283e-07 1.6878906846359768e-05 4.2765261693479015 4.062057460180078e-05 3.479256477025895e-20 6.218258919887196 8.79327578458745 0.4276526169347902</stand>
        <channel-parameters>0.02090240889213809 4.486049477543057 0.014095967422895872 0.02887130890216703 0.0029685154204842894 8.802535372309336 7.42275240061357</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G1" sigma-stand="25.193869338751306" sigma-channel="14.02653021841793" sigma-noise="0.15431965374431444" total="28.835714258221458">
        <stand>5.5949685108989394e-08 6.986305532277011e-06 2.950290273802815 1.6813159030262415e-05 2.2380181155741556e-21 25.018788842777873 0.0015071637439982581 0.2950290273802815</stand>
        <channel-parameters>0.02129098903881819 3.025002934428295 0.005604204327136373 0.024209354482335566 0.02273040067386842 0.0015184927742136773 13.69639797289023</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G2" sigma-stand="19.32664941755024" sigma-channel="16.833010097883836" sigma-noise="0.15327852055759145" total="25.62992588692403">
        <stand>7.425729956028551e-09 1.6869757270059255e-05 7.123468419320466 4.0598555341307614e-05 1.7224041965474727e-21 10.36437167472238 14.657692081323988 0.7123468419320467</stand>
        <channel-parameters>0.021686662633981182 7.193839566747062 0.013697233230524287 0.0031636086758246224 0.031190693724757235 15.107948361436458 1.8295236424282202</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G3" sigma-stand="17.81261299555177" sigma-channel="17.3622762593264" sigma-noise="0.15194676898253962" total="24.874905154695025">
        <stand>7.692718363201985e-08 4.073520552254139e-05 17.201178627172247 9.803285662453561e-05 1.1495660332792123e-21 4.295326369692114 0.0012125722038999942 1.7201178627172244</stand>
        <channel-parameters>0.02116464750429864 17.294837101219237 0.03207737959771826 0.003928184158635507 0.004131867102604441 0.0012620225739045727 1.5283113397525998</channel-parameters>
      </budget-entry>
      <budget-entry position="D055" channel="G4" sigma-stand="19.326833208320732" sigma-channel="20.59673190064468" sigma-noise="0.1509502624367672" total="28.244904546325042">
        <stand>1.8679943151298285e-07 1.687890684635977e-05 7.127320291130949 4.0620574601800786e-05 4.593077857459927e-21 10.364242219673738 14.656134674413845 0.7127320291130947</stand>
        <channel-parameters>0.02090240889213809 7.477095277897149 0.014095967422895872 0.028871308902167023 0.002968515420484289 14.671568031447793 12.371823823483947</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G1" sigma-stand="25.192961927996713" sigma-channel="14.026043842577653" sigma-noise="0.15431965374431444" total="28.834684862764394">
        <stand>5.5949685108989394e-08 6.986305532277009e-06 2.949886018558648 1.681315903026242e-05 4.185114200717461e-21 25.017923227916327 0.0015064966944412902 0.2949886018558649</stand>
        <channel-parameters>0.02129098903881819 3.024893258987628 0.005604204327136373 0.024209354482335566 0.02273040067386842 0.0015178207105866616 13.695924096773549</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G2" sigma-stand="19.32613801913625" sigma-channel="16.83242894445659" sigma-noise="0.15327852055759145" total="25.629158573970937">
        <stand>7.425729956028551e-09 1.6869757270059255e-05 7.12363588753447 4.0598555341307614e-05 1.1482694643649817e-21 10.364014477341726 14.65718815139763 0.7123635887534471</stand>
        <channel-parameters>0.021686662633981182 7.1935865347183885 0.013697233230524287 0.0031636086758246224 0.031190693724757235 15.107428951746108 1.8294607435833687</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G3" sigma-stand="17.812508982783637" sigma-channel="17.3616812293814" sigma-noise="0.15194676898253962" total="24.87441535379287">
        <stand>7.692718363201985e-08 4.073520552254139e-05 17.20110922302104 9.803285662453561e-05 1.3308754268529554e-21 4.295175746435715 0.0012125946820189006 1.7201109223021034</stand>
        <channel-parameters>0.02116464750429864 17.294244486929685 0.03207737959771826 0.003928184158635507 0.004131867102604441 0.001262045968712228 1.5282577467999916</channel-parameters>
      </budget-entry>
      <budget-entry position="D056" channel="G4" sigma-stand="19.326319673917297" sigma-channel="20.59601993729802" sigma-noise="0.1509502624367672" total="28.24403397848385">
        <stand>1.8679943151298285e-07 1.687890684635977e-05 7.127487757246568 4.0620574601800786e-05 6.315482054007399e-21 10.363884204777431 14.655628399337775 0.7127487757246567</stand>
        <channel-parameters>0.02090240889213809 7.476835666403109 0.014095967422895872 0.028871308902167023 0.002968515420484289 14.67106122324862 12.37139645663795</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G1" sigma-stand="1.781219437463309" sigma-channel="1.7800990467705256" sigma-noise="0.15431965374431444" total="2.522956570423321">
        <stand>1.0738693241942784e-07 4.0735704279154203e-05 1.7201701328461705 9.803405692621295e-05 1.9362960165117968e-21 0.42914742399978617 0.00015101654670028207 0.172017013284617</stand>
        <channel-parameters>0.021290989038818188 1.764087552861902 0.03267695767605199 0.004154075346063958 0.0038963734046941895 0.00015215170605334418 0.23493439755811596</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G2" sigma-stand="1.932799131578616" sigma-channel="1.684145529420874" sigma-noise="0.15327852055759145" total="2.5681808643792383">
        <stand>5.325087278019637e-08 1.6875317612428488e-05 0.7125051005648484 4.061193679450696e-05 1.8372311429839707e-20 1.036256784864393 1.4659959765992607 0.07125051005648482</stand>
        <channel-parameters>0.02168666263398119 0.7197346690973038 0.013701747895735751 0.031336152622722616 0.0031509996989212232 1.511028570504304 0.18295053155302513</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G3" sigma-stand="2.5198014482559867" sigma-channel="0.9393825634101882" sigma-noise="0.15194676898253962" total="2.6934971244974992">
        <stand>1.593048034678954e-07 6.993668035533981e-06 0.2955219155035112 1.6830877542221055e-05 6.107712141862428e-21 2.5022375564745247 0.00012124710523631214 0.029552191550351107</stand>
        <channel-parameters>0.02116464750429864 0.296977996107627 0.0055072397813756314 0.02287077220236247 0.024076158024915528 0.00012619172972682551 0.8903160386864195</channel-parameters>
      </budget-entry>
      <budget-entry position="D057" channel="G4" sigma-stand="1.9329795637142813" sigma-channel="2.0603785958682255" sigma-noise="0.1509502624367672" total="2.8291970475346364">
        <stand>4.3279587485957865e-09 1.687510616393804e-05 0.7124972959515791 4.0611427925108103e-05 1.3147685366979039e-20 1.0368174284970877 1.465841291225618 0.07124972959515789</stand>
        <channel-parameters>0.020902408892138086 0.747658946454975 0.014092793384666433 0.0029168368642759493 0.029369600379036166 1.4673848668344094 1.2375140854941913</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G1" sigma-stand="1.7811158940060998" sigma-channel="1.7794881110669432" sigma-noise="0.15431965374431444" total="2.522452441740282">
        <stand>1.0738693241942784e-07 4.0735704279154203e-05 1.7201007738680822 9.803405692621293e-05 9.906487352782603e-23 0.4289984324235933 0.0001503494971433138 0.1720100773868082</stand>
        <channel-parameters>0.021290989038818188 1.76348193455856 0.03267695767605199 0.004154075346063958 0.0038963734046941895 0.00015147964242632805 0.23485283290437747</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G2" sigma-stand="1.9322873946624022" sigma-channel="1.6835647659307142" sigma-noise="0.15327852055759145" total="2.5674148869084013">
        <stand>5.325087278019637e-08 1.6875317612428484e-05 0.7126725809476404 4.061193679450696e-05 3.674462285967941e-21 1.0358988392042257 1.4654920466729005 0.071267258094764</stand>
        <channel-parameters>0.02168666263398119 0.7194821566153307 0.013701747895735751 0.031336152622722616 0.0031509996989212232 1.5105091608139523 0.1828876431056165</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G3" sigma-stand="2.5188944236336535" sigma-channel="0.9390561638585706" sigma-noise="0.15194676898253962" total="2.692534756859737">
        <stand>1.593048034678954e-07 6.993668035533981e-06 0.29511750258251856 1.6830877542221045e-05 8.590137002009338e-21 2.501372387038831 0.00012126958335521833 0.02951175025825185</stand>
        <channel-parameters>0.02116464750429864 0.29686841065139374 0.0055072397813756314 0.02287077220236247 0.024076158024915528 0.0001262151245344809 0.8900082045169407</channel-parameters>
      </budget-entry>
      <budget-entry position="D058" channel="G4" sigma-stand="1.9324674490180906" sigma-channel="2.059666035943311" sigma-noise="0.1509502624367672" total="2.8283282346401464">
        <stand>4.3279587485957865e-09 1.687510616393804e-05 0.7126648671699719 4.0611427925108103e-05 2.0496609938914924e-20 1.0364620615338833 1.465335016149544 0.0712664867169972</stand>
        <channel-parameters>0.020902408892138086 0.7473974250877631 0.014092793384666433 0.0029168368642759493 0.029369600379036166 1.4668780586352317 1.237086670689873</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G1" sigma-stand="5.34355475633999" sigma-channel="5.338522318072018" sigma-noise="0.15431965374431444" total="7.5549462294637495">
        <stand>1.0738693241942782e-07 4.07357042791542e-05 5.160441038433586 9.803405692621293e-05 2.971946205834781e-22 1.2872932804231656 0.00045238259054387794 0.5160441038433584</stand>
        <channel-parameters>0.021290989038818188 5.291657040282365 0.03267695767605199 0.004154075346063959 0.0038963734046941895 0.00045578305453301636 0.7047216280206096</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G2" sigma-stand="5.797885631881267" sigma-channel="5.050549258636814" sigma-noise="0.15327852055759145" total="7.69070997497347">
        <stand>5.3250872780196354e-08 1.6875317612428484e-05 2.1376827847983004 4.061193679450696e-05 1.1023386857903826e-20 3.1084124089330114 4.397483999871422 0.21376827847983002</stand>
        <channel-parameters>0.021686662633981182 2.158951494809938 0.01370174789573575 0.03133615262272262 0.0031509996989212237 4.53256630182256 0.5487887062116665</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G3" sigma-stand="7.558497307151086" sigma-channel="2.8155761010727964" sigma-noise="0.15194676898253962" total="8.067306746600549">
        <stand>1.5930480346789542e-07 6.9936680355339796e-06 0.8861613270192624 1.6830877542221055e-05 3.723637290220364e-21 7.505847499987881 0.00036376379382784256 0.0886161327019262</stand>
        <channel-parameters>0.02116464750429864 0.890824402866648 0.0055072397813756314 0.02287077220236247 0.024076158024915528 0.0003785985839881319 2.670640281889779</channel-parameters>
      </budget-entry>
      <budget-entry position="D059" channel="G4" sigma-stand="5.798426550481338" sigma-channel="6.179448072584742" sigma-noise="0.1509502624367672" total="8.475264888180659">
        <stand>4.3279587485957865e-09 1.687510616393804e-05 2.1376594617955686 4.0611427925108103e-05 2.2907975814081387e-20 3.1100969185280585 4.39701759860078 0.21376594617955688</stand>
        <channel-parameters>0.02090240889213809 2.242715317997713 0.014092793384666437 0.0029168368642759476 0.029369600379036166 4.4016477923040505 3.7121148416782552</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G1" sigma-stand="5.3434512150807745" sigma-channel="5.337911249159059" sigma-noise="0.15431965374431444" total="7.554441206825214">
        <stand>1.0738693241942782e-07 4.0735704279154203e-05 5.160371681709172 9.803405692621293e-05 2.971946205834781e-22 1.2871442888469729 0.0004517155409869097 0.5160371681709173</stand>
        <channel-parameters>0.021290989038818188 5.291051421979023 0.03267695767605199 0.004154075346063959 0.0038963734046941895 0.0004551109909060003 0.7046400633668709</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G2" sigma-stand="5.797373892936001" sigma-channel="5.0499683448871195" sigma-noise="0.15327852055759145" total="7.6899426944368185">
        <stand>5.3250872780196354e-08 1.687531761242848e-05 2.1378502597391655 4.0611936794506965e-05 2.7558467144759564e-20 3.1080544632728446 4.396980069945061 0.21378502597391652</stand>
        <channel-parameters>0.021686662633981182 2.1586989823279654 0.01370174789573575 0.03133615262272262 0.0031509996989212237 4.532046892132208 0.5487258177642582</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G3" sigma-stand="7.5575902840830365" sigma-channel="2.8152494412142826" sigma-noise="0.15194676898253962" total="8.066342922224909">
        <stand>1.5930480346789542e-07 6.993668035533978e-06 0.8857569272388267 1.6830877542221062e-05 1.8323136425587286e-20 7.504982330552188 0.00036378627194674876 0.08857569272388263</stand>
        <channel-parameters>0.02116464750429864 0.8907148174104141 0.0055072397813756314 0.02287077220236247 0.024076158024915528 0.00037862197879578736 2.6703324477203014</channel-parameters>
      </budget-entry>
      <budget-entry position="D060" channel="G4" sigma-stand="5.797914433755203" sigma-channel="6.178735400200499" sigma-noise="0.1509502624367672" total="8.47439489925785">
        <stand>4.3279587485957865e-09 1.6875106163938043e-05 2.1378270275690836 4.061142792510809e-05 2.84196692430333e-20 3.1097415515648548 4.396511323524706 0.21378270275690833</stand>
        <channel-parameters>0.02090240889213809 2.2424537966305005 0.014092793384666437 0.0029168368642759476 0.029369600379036166 4.401140984104873 3.7116874268739375</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G1" sigma-stand="10.68705773618571" sigma-channel="10.676520840702421" sigma-noise="0.15431965374431444" total="15.107121329824944">
        <stand>1.0738693241942782e-07 4.073570427915421e-05 10.32084739470178 9.803405692621295e-05 5.943892411669562e-22 2.5745120650582347 0.0009044316563092719 1.0320847394701775</stand>
        <channel-parameters>0.02129098903881819 10.58301127141306 0.03267695767605199 0.004154075346063959 0.0038963734046941895 0.000911230077252525 1.4094024737143498</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G2" sigma-stand="11.595515392656456" sigma-channel="10.100563037549389" sigma-noise="0.15327852055759145" total="15.378583979082928">
        <stand>5.325087278019634e-08 1.6875317612428484e-05 4.275449316250547 4.061193679450696e-05 2.2046773715807652e-20 6.216645845035939 8.794716034779665 0.4275449316250545</stand>
        <channel-parameters>0.021686662633981182 4.31777673337889 0.013701747895735746 0.031336152622722616 0.003150999698921224 9.064872898799944 1.097545968199629</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G3" sigma-stand="15.116541097852048" sigma-channel="5.63056770336482" sigma-noise="0.15194676898253962" total="16.131837937625992">
        <stand>1.593048034678954e-07 6.9936680355339796e-06 1.7721204319729866 1.6830877542221062e-05 1.4599499135366924e-20 15.01126241525791 0.0007275388267151384 0.17721204319729858</stand>
        <channel-parameters>0.021164647504298636 1.7815940130051788 0.005507239781375631 0.02287077220236247 0.02407615802491553 0.0007572088653800915 5.34112664669482</channel-parameters>
      </budget-entry>
      <budget-entry position="D061" channel="G4" sigma-stand="11.596597040962527" sigma-channel="12.35835694634996" sigma-noise="0.1509502624367672" total="16.94794487026633">
        <stand>4.3279587485957865e-09 1.687510616393804e-05 4.275402715666389 4.0611427925108103e-05 2.928087134130703e-20 6.220016153574516 8.793782059663524 0.4275402715666388</stand>
        <channel-parameters>0.02090240889213809 4.48529987531182 0.01409279338466644 0.0029168368642759476 0.029369600379036166 8.803042180508514 7.424015975954351</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G1" sigma-stand="10.686954202345667" sigma-channel="10.675909759296614" sigma-noise="0.15431965374431444" total="15.106616228236229">
        <stand>1.0738693241942782e-07 4.0735704279154203e-05 10.320778045583737 9.803405692621293e-05 5.943892411669562e-22 2.574363073482042 0.0009037646067523036 1.0320778045583738</stand>
        <channel-parameters>0.02129098903881819 10.582405653109715 0.03267695767605199 0.004154075346063959 0.0038963734046941895 0.0009105580136255087 1.4093209090606111</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G2" sigma-stand="11.59500364687075" sigma-channel="10.099982109706884" sigma-noise="0.15327852055759145" total="15.377816571028848">
        <stand>5.325087278019634e-08 1.687531761242848e-05 4.275616772824387 4.061193679450695e-05 3.3070160573711475e-20 6.216287899375772 8.794212104853305 0.42756167728243855</stand>
        <channel-parameters>0.021686662633981182 4.3175242208969165 0.013701747895735746 0.031336152622722616 0.003150999698921224 9.064353489109594 1.0974830797522206</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G3" sigma-stand="15.115634080034663" sigma-channel="5.630241019070593" sigma-noise="0.15194676898253962" total="16.130873981124974">
        <stand>1.593048034678954e-07 6.9936680355339796e-06 1.7717160765431916 1.6830877542221055e-05 1.4599499135366924e-20 15.01039724582222 0.0007275613048340444 0.17717160765431908</stand>
        <channel-parameters>0.021164647504298636 1.7814844275489459 0.005507239781375631 0.02287077220236247 0.02407615802491553 0.0007572322601877469 5.340818812525343</channel-parameters>
      </budget-entry>
      <budget-entry position="D062" channel="G4" sigma-stand="11.596084917392954" sigma-channel="12.35764426341993" sigma-noise="0.1509502624367672" total="16.947074766293845">
        <stand>4.3279587485957865e-09 1.687510616393804e-05 4.275570263062917 4.0611427925108103e-05 2.3769177912355124e-20 6.219660786611311 8.79327578458745 0.42755702630629155</stand>
        <channel-parameters>0.02090240889213809 4.485038353944608 0.01409279338466644 0.0029168368642759476 0.029369600379036166 8.802535372309336 7.423588561150036</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G1" sigma-stand="17.81172837280282" sigma-channel="17.7939201016123" sigma-noise="0.15431965374431444" total="25.177471572113888">
        <stand>1.0738693241942782e-07 4.073570427915421e-05 17.201389199114658 9.803405692621293e-05 4.985132263200754e-22 4.290803777904992 0.0015071637439964633 1.7201389199114656</stand>
        <channel-parameters>0.02129098903881819 17.638150246253986 0.03267695767605199 0.004154075346063958 0.0038963734046941895 0.0015184927742118693 2.3489769346393348</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G2" sigma-stand="19.32568841214288" sigma-channel="16.83399096511542" sigma-noise="0.15327852055759145" total="25.629845468158514">
        <stand>5.325087278019634e-08 1.687531761242848e-05 7.125804701045459 4.0611936794506965e-05 5.7413473218249085e-22 10.360957093173177 14.657692081323988 0.7125804701045458</stand>
        <channel-parameters>0.021686662633981182 7.196210384804159 0.01370174789573575 0.03133615262272262 0.0031509996989212245 15.107948361436458 1.8292223175169122</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G3" sigma-stand="25.193932816776176" sigma-channel="9.384020853385325" sigma-noise="0.15194676898253962" total="26.885259641178965">
        <stand>1.593048034678954e-07 6.993668035533982e-06 2.953399215577438 1.683087754222105e-05 3.6206862141901555e-21 25.01848230228462 0.0012125722038981994 0.29533992155774375</stand>
        <channel-parameters>0.02116464750429864 2.9692868265232217 0.005507239781375632 0.02287077220236247 0.024076158024915525 0.0012620225739027047 8.901775133101541</channel-parameters>
      </budget-entry>
      <budget-entry position="D063" channel="G4" sigma-stand="19.327491033393436" sigma-channel="20.59695899711679" sigma-noise="0.1509502624367672" total="28.245520274134513">
        <stand>4.327958748595787e-09 1.687510616393804e-05 7.125727063691235 4.0611427925108103e-05 3.4448083930949455e-21 10.36657513363646 14.656134674413845 0.7125727063691233</stand>
        <channel-parameters>0.02090240889213809 7.475412618397297 0.014092793384666437 0.002916836864275948 0.029369600379036166 14.671568031447793 12.37321748832248</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G1" sigma-stand="17.81162485655031" sigma-channel="17.793309017541254" sigma-noise="0.15431965374431444" total="25.17696646499986">
        <stand>1.0738693241942782e-07 4.073570427915421e-05 17.201319868027866 9.803405692621293e-05 8.932308546955379e-22 4.290654786328799 0.0015064966944394955 1.7201319868027865</stand>
        <channel-parameters>0.02129098903881819 17.637544627950643 0.03267695767605199 0.004154075346063958 0.0038963734046941895 0.0015178207105848533 2.3488953699855974</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G2" sigma-stand="19.325176650142076" sigma-channel="16.833410034266315" sigma-noise="0.15327852055759145" total="25.629078021766578">
        <stand>5.325087278019634e-08 1.687531761242848e-05 7.125972114079429 4.0611936794506965e-05 3.4448083930949455e-21 10.36059914751301 14.65718815139763 0.7125972114079426</stand>
        <channel-parameters>0.021686662633981182 7.195957872322185 0.01370174789573575 0.03133615262272262 0.0031509996989212245 15.107428951746108 1.8291594290695037</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G3" sigma-stand="25.193025811406027" sigma-channel="9.383694163877434" sigma-noise="0.15194676898253962" total="26.88429566709833">
        <stand>1.593048034678954e-07 6.993668035533984e-06 2.9529949652828593 1.6830877542221052e-05 5.63723634225251e-21 25.017617132848933 0.0012125946820171055 0.29529949652828597</stand>
        <channel-parameters>0.02116464750429864 2.969177241066988 0.005507239781375632 0.02287077220236247 0.024076158024915525 0.00126204596871036 8.901467298932062</channel-parameters>
      </budget-entry>
      <budget-entry position="D064" channel="G4" sigma-stand="19.32697889360166" sigma-channel="20.59624631193693" sigma-noise="0.1509502624367672" total="28.244650135511137">
        <stand>4.327958748595787e-09 1.687510616393804e-05 7.125894567524277 4.0611427925108103e-05 1.7224041965474727e-21 10.366219766673256 14.655628399337775 0.7125894567524275</stand>
        <channel-parameters>0.02090240889213809 7.475151097030085 0.014092793384666437 0.002916836864275948 0.029369600379036166 14.67106122324862 12.372790073518164</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G1" sigma-stand="1.9326918189572646" sigma-channel="1.8330746483371914" sigma-noise="0.15431965374431444" total="2.6681969359424396">
        <stand>6.879810582652195e-08 1.6877152843607553e-05 0.712583753545715 4.0616353439832366e-05 2.4113658751664617e-21 1.0364094769361472 1.4657079174826333 0.0712583753545715</stand>
        <channel-parameters>0.021290989038818188 0.7308754188360135 0.013538344774489196 0.0031891296285374675 0.029618701232411383 1.4767253330423318 0.8023353714406756</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G2" sigma-stand="1.7814262612364686" sigma-channel="1.7387756960699763" sigma-noise="0.15327852055759145" total="2.494055883562134">
        <stand>1.8454361090587617e-07 4.073826008208811e-05 1.7202780903166717 9.80402076908738e-05 1.5623445162058743e-21 0.4295686310202981 0.00017056071456969903 0.17202780903166714</stand>
        <channel-parameters>0.02168666263398119 1.7374890599225596 0.03307702895882619 0.0041255801277370035 0.0041101258906264355 0.00017580001366599584 0.05361289266804566</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G3" sigma-stand="1.932736332053632" sigma-channel="1.7647831834781043" sigma-noise="0.15194676898253962" total="2.6216439946208316">
        <stand>3.668069903261622e-08 1.6868794375544577e-05 0.7122296308334699 4.0596238050927185e-05 1.4468195250998772e-20 1.0364398166252033 1.4659189869545577 0.07122296308334698</stand>
        <channel-parameters>0.02116464750429864 0.7163023792162001 0.013283515170698467 0.02980992803292383 0.0031676364675491844 1.5257011888461147 0.5216161507856959</channel-parameters>
      </budget-entry>
      <budget-entry position="D065" channel="G4" sigma-stand="2.5200669999309087" sigma-channel="2.1355126363120993" sigma-noise="0.1509502624367672" total="3.306650553916932">
        <stand>9.764643172439732e-08 6.98617840568195e-06 0.295205677794862 1.6812853088924776e-05 5.4657458300238315e-21 2.502542669809518 0.00011604991318777776 0.02952056777948619</stand>
        <channel-parameters>0.020902408892138086 0.309523847630182 0.005834319965944341 0.02215652628094596 0.022535210730791014 0.00011617211728754716 2.1126143748290698</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G1" sigma-stand="1.9321777199646601" sigma-channel="1.8324422860730831" sigma-noise="0.15431965374431444" total="2.6673901156089532">
        <stand>6.879810582652195e-08 1.6877152843607553e-05 0.7127512586352787 4.061635343983237e-05 2.445813959097411e-20 1.0360518323430292 1.465200614263766 0.07127512586352786</stand>
        <channel-parameters>0.021290989038818188 0.7306269771372326 0.013538344774489196 0.0031891296285374675 0.029618701232411383 1.47621421653276 0.8020576712248688</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G2" sigma-stand="1.7813232585758911" sigma-channel="1.7381729171544595" sigma-noise="0.15327852055759145" total="2.493562099956004">
        <stand>1.8454361090587617e-07 4.073826008208811e-05 1.7202086630382931 9.80402076908738e-05 1.5623445162058743e-21 0.429422272614349 0.00017093485432605784 0.17202086630382932</stand>
        <channel-parameters>0.02168666263398119 1.7368863981854028 0.03307702895882619 0.0041255801277370035 0.0041101258906264355 0.00017618564628043936 0.05359462621597501</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G3" sigma-stand="1.9322219161307497" sigma-channel="1.7641747368126872" sigma-noise="0.15194676898253962" total="2.620855176423973">
        <stand>3.668069903261622e-08 1.6868794375544573e-05 0.7123971408592408 4.059623805092719e-05 2.2965389287299633e-22 1.036082566013675 1.4654110906085114 0.07123971408592407</stand>
        <channel-parameters>0.02116464750429864 0.7160608492608096 0.013283515170698467 0.02980992803292383 0.0031676364675491844 1.5251725797852667 0.5214354267076285</channel-parameters>
      </budget-entry>
      <budget-entry position="D066" channel="G4" sigma-stand="2.519162199756831" sigma-channel="2.1347767831436264" sigma-noise="0.1509502624367672" total="3.30548575617298">
        <stand>9.764643172439732e-08 6.986178405681951e-06 0.29480121537467824 1.6812853088924783e-05 5.4657458300238315e-21 2.5016797038036884 0.00011737387973945692 0.02948012153746781</stand>
        <channel-parameters>0.020902408892138086 0.3094192533305333 0.005834319965944341 0.02215652628094596 0.022535210730791014 0.00011749747801640516 2.1118858701040852</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G1" sigma-stand="5.797561331804629" sigma-channel="5.497482800830946" sigma-noise="0.15431965374431444" total="7.991110629756047">
        <stand>6.879810582652197e-08 1.6877152843607546e-05 2.137918768448073 4.061635343983237e-05 1.825748448340321e-20 3.108870786215323 4.3966164492290325 0.21379187684480733</stand>
        <channel-parameters>0.021290989038818188 2.192377814809259 0.013538344774489196 0.003189129628537468 0.029618701232411383 4.429664882617424 2.4067284141062197</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G2" sigma-stand="5.344175768578226" sigma-channel="5.2144983989222" sigma-noise="0.15327852055759145" total="7.468246280264543">
        <stand>1.8454361090587625e-07 4.0738260082088104e-05 5.160764842543689 9.804020769087377e-05 8.246598803342893e-22 1.2885595346549457 0.0005120562834654561 0.5160764842543688</stand>
        <channel-parameters>0.021686662633981182 5.211864518030522 0.03307702895882618 0.004125580127737003 0.004110125890626436 0.000527785673612431 0.1608204115520663</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G3" sigma-stand="5.7976945541655605" sigma-channel="5.292590140453064" sigma-noise="0.15194676898253962" total="7.851615143320909">
        <stand>3.6680699032616224e-08 1.6868794375544573e-05 2.1368564052476255 4.0596238050927185e-05 2.135781203718866e-20 3.1089621992640812 4.397249064517627 0.21368564052476255</stand>
        <channel-parameters>0.02116464750429864 2.1486656076932094 0.013283515170698468 0.02980992803292382 0.003167636467549185 4.576574957477495 1.5646677282790202</channel-parameters>
      </budget-entry>
      <budget-entry position="D067" channel="G4" sigma-stand="7.559296186591588" sigma-channel="6.404884261123344" sigma-noise="0.1509502624367672" total="9.909000313691255">
        <stand>9.764643172439732e-08 6.98617840568195e-06 0.8852125643933195 1.6812853088924786e-05 5.373850632167669e-21 7.506765043422724 0.0003494737061150124 0.08852125643933195</stand>
        <channel-parameters>0.02090240889213809 0.9284669485908968 0.005834319965944341 0.022156526280945964 0.02253521073079102 0.00034984171259149936 6.337114619762225</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G1" sigma-stand="5.797047230782312" sigma-channel="5.496850311011639" sigma-noise="0.15431965374431444" total="7.990302528260203">
        <stand>6.879810582652197e-08 1.687715284360755e-05 2.1380862680949075 4.0616353439832366e-05 2.3769177912355124e-20 3.1085131416222063 4.396109146010164 0.21380862680949073</stand>
        <channel-parameters>0.021290989038818188 2.192129373110479 0.013538344774489196 0.003189129628537468 0.029618701232411383 4.429153766107851 2.406450713890413</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G2" sigma-stand="5.344072768117693" sigma-channel="5.2138954782790785" sigma-noise="0.15327852055759145" total="7.467751610372458">
        <stand>1.8454361090587625e-07 4.073826008208811e-05 5.160695417521206 9.804020769087377e-05 8.246598803342893e-22 1.288413176248996 0.0005124304232218148 0.5160695417521205</stand>
        <channel-parameters>0.021686662633981182 5.211261856293365 0.03307702895882618 0.004125580127737003 0.004110125890626436 0.0005281713062268747 0.16080214509999574</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G3" sigma-stand="5.797180136213958" sigma-channel="5.291981561455406" sigma-noise="0.15194676898253962" total="7.850825064864325">
        <stand>3.6680699032616224e-08 1.6868794375544573e-05 2.137023909830506 4.059623805092719e-05 3.238119889509249e-20 3.1086049486525535 4.396741168171581 0.21370239098305066</stand>
        <channel-parameters>0.02116464750429864 2.14842407773782 0.013283515170698468 0.02980992803292382 0.003167636467549185 4.576046348416648 1.5644870042009529</channel-parameters>
      </budget-entry>
      <budget-entry position="D068" channel="G4" sigma-stand="7.558391387970155" sigma-channel="6.404148302497898" sigma-noise="0.1509502624367672" total="9.907834366593834">
        <stand>9.764643172439732e-08 6.986178405681947e-06 0.884808115115301 1.6812853088924783e-05 1.6397237490071494e-20 7.505902077416896 0.00035079767266669163 0.08848081151153012</stand>
        <channel-parameters>0.02090240889213809 0.9283623542912486 0.005834319965944341 0.022156526280945964 0.02253521073079102 0.0003511670733203575 6.33638611503724</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G1" sigma-stand="11.594865611440131" sigma-channel="10.994441431236627" sigma-noise="0.15431965374431444" total="15.979438835196346">
        <stand>6.879810582652197e-08 1.687715284360755e-05 4.275921295904432 4.0616353439832366e-05 1.4468195250998772e-20 6.217562750134087 8.792979246848631 0.42759212959044307</stand>
        <channel-parameters>0.02129098903881819 4.3846314087691285 0.0135383447744892 0.003189129628537467 0.029618701232411383 8.859074206980061 4.8133179781045365</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G2" sigma-stand="10.688300031081159" sigma-channel="10.428465443135574" sigma-noise="0.15327852055759145" total="14.933725032889372">
        <stand>1.8454361090587617e-07 4.073826008208811e-05 10.321494968769205 9.804020769087377e-05 1.6493197606685785e-21 2.5770458901069158 0.0010242996368090914 1.0321494968769203</stand>
        <channel-parameters>0.021686662633981182 10.423427705192465 0.033077028958826186 0.004125580127737003 0.0041101258906264355 0.001055764163532084 0.3216316898780973</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G3" sigma-stand="11.59513189769616" sigma-channel="10.58466015392085" sigma-noise="0.15194676898253962" total="15.700484136470918">
        <stand>3.6680699032616224e-08 1.6868794375544577e-05 4.273796571971829 4.0596238050927185e-05 3.1692237216473494e-20 6.217745773222398 8.79424418086223 0.42737965719718296</stand>
        <channel-parameters>0.021164647504298636 4.297210450408725 0.013283515170698465 0.02980992803292382 0.003167636467549185 9.152885610424569 3.1292450945190065</channel-parameters>
      </budget-entry>
      <budget-entry position="D069" channel="G4" sigma-stand="15.118139968952878" sigma-channel="12.809228438012896" sigma-noise="0.1509502624367672" total="19.815581628601734">
        <stand>9.764643172439732e-08 6.986178405681948e-06 1.7702228819695958 1.6812853088924786e-05 1.0747701264335338e-20 15.013098603842531 0.0006996093955058643 0.17702228819695953</stand>
        <channel-parameters>0.02090240889213809 1.856881600031969 0.005834319965944341 0.022156526280945964 0.02253521073079102 0.0007003461055474277 12.673864987161961</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G1" sigma-stand="11.594351503575222" sigma-channel="10.993808929455064" sigma-noise="0.15431965374431444" total="15.97863060845186">
        <stand>6.879810582652197e-08 1.687715284360755e-05 4.276088777181531 4.061635343983237e-05 2.5491582108902595e-20 6.21720510554097 8.792471943629765 0.427608877718153</stand>
        <channel-parameters>0.02129098903881819 4.384382967070349 0.0135383447744892 0.003189129628537467 0.029618701232411383 8.858563090470492 4.813040277888731</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G2" sigma-stand="10.68819703804671" sigma-channel="10.427862509200367" sigma-noise="0.15327852055759145" total="14.933230284829916">
        <stand>1.8454361090587617e-07 4.0738260082088104e-05 10.321425551360583 9.804020769087377e-05 1.1065269538073778e-21 2.5768995317009677 0.0010246737765654502 1.0321425551360581</stand>
        <channel-parameters>0.021686662633981182 10.42282504345531 0.033077028958826186 0.004125580127737003 0.0041101258906264355 0.0010561497961465275 0.3216134234260267</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G3" sigma-stand="11.594617472905322" sigma-channel="10.584051562512613" sigma-noise="0.15194676898253962" total="15.699693934645074">
        <stand>3.6680699032616224e-08 1.6868794375544573e-05 4.2739640581844345 4.0596238050927185e-05 2.6180543787521586e-20 6.217388522610871 8.793736284516184 0.4273964058184435</stand>
        <channel-parameters>0.021164647504298636 4.296968920453334 0.013283515170698465 0.02980992803292382 0.003167636467549185 9.152357001363718 3.129064370440939</channel-parameters>
      </budget-entry>
      <budget-entry position="D070" channel="G4" sigma-stand="15.117235175576573" sigma-channel="12.808492469498532" sigma-noise="0.1509502624367672" total="19.81441557746834">
        <stand>9.764643172439732e-08 6.986178405681948e-06 1.7698184770476462 1.6812853088924796e-05 2.2322459309376137e-20 15.012235637836701 0.0007009333620575435 0.17698184770476463</stand>
        <channel-parameters>0.02090240889213809 1.8567770057323214 0.005834319965944341 0.022156526280945964 0.02253521073079102 0.0007016714662762858 12.673136482436973</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G1" sigma-stand="19.324604656082723" sigma-channel="18.323784287362976" sigma-noise="0.15431965374431444" total="26.631282925898184">
        <stand>6.879810582652197e-08 1.687715284360755e-05 7.126591342039567 4.061635343983237e-05 5.167212589642418e-21 10.362485368692443 14.654796310341432 0.7126591342039565</stand>
        <channel-parameters>0.02129098903881819 7.3076362007156215 0.013538344774489196 0.0031891296285374675 0.029618701232411383 14.764953306130247 8.022104063435625</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G2" sigma-stand="17.81379904456379" sigma-channel="17.38049301831611" sigma-noise="0.15327852055759145" total="24.888480633913776">
        <stand>1.8454361090587622e-07 4.0738260082088104e-05 17.202468466454633 9.804020769087377e-05 8.08077815193374e-22 4.29502769737621 0.0017072907746006054 1.7202468466454632</stand>
        <channel-parameters>0.021686662633981182 17.37217862140839 0.033077028958826186 0.0041255801277370035 0.0041101258906264355 0.0017597354834249547 0.5360467276461387</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G3" sigma-stand="19.325048360863658" sigma-channel="17.640820648682897" sigma-noise="0.15194676898253962" total="26.166374130347528">
        <stand>3.6680699032616224e-08 1.6868794375544573e-05 7.12305013713104 4.059623805092719e-05 2.2965389287299634e-21 10.362790538500157 14.656904335988372 0.712305013713104</stand>
        <channel-parameters>0.02116464750429864 7.161936907362742 0.013283515170698468 0.029809928032923826 0.0031676364675491844 15.254633147687333 5.215348249505656</channel-parameters>
      </budget-entry>
      <budget-entry position="D071" channel="G4" sigma-stand="25.196598343428928" sigma-channel="21.348407546454037" sigma-noise="0.1509502624367672" total="33.02492783991073">
        <stand>9.764643172439732e-08 6.98617840568195e-06 2.9502366157346342 1.681285308892477e-05 4.887153704168634e-21 25.021543351068942 0.0011664569813603339 0.2950236615734633</stand>
        <channel-parameters>0.02090240889213809 3.0947678019534015 0.005834319965944341 0.022156526280945967 0.022535210730791014 0.0011676852961553326 21.12286547702827</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G1" sigma-stand="19.32409053199762" sigma-channel="18.323151783029374" sigma-noise="0.15431965374431444" total="26.630474661716118">
        <stand>6.879810582652197e-08 1.687715284360755e-05 7.126758779770371 4.061635343983237e-05 4.0189431252774365e-21 10.362127724099325 14.654289007122562 0.712675877977037</stand>
        <channel-parameters>0.02129098903881819 7.30738775901684 0.013538344774489196 0.0031891296285374675 0.029618701232411383 14.764442189620675 8.021826363219818</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G2" sigma-stand="17.813696069133258" sigma-channel="17.37989008154515" sigma-noise="0.15327852055759145" total="24.887985880639466">
        <stand>1.8454361090587622e-07 4.073826008208812e-05 17.202399067095023 9.804020769087377e-05 1.0040349332576128e-21 4.294881338970262 0.001707664914356964 1.7202399067095013</stand>
        <channel-parameters>0.021686662633981182 17.37157595967124 0.033077028958826186 0.0041255801277370035 0.0041101258906264355 0.0017601211160393983 0.5360284611940678</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G3" sigma-stand="19.324533919860578" sigma-channel="17.64021205462698" sigma-noise="0.15194676898253962" total="26.16558389129991">
        <stand>3.6680699032616224e-08 1.6868794375544573e-05 7.123217579796066 4.059623805092719e-05 1.1482694643649817e-21 10.36243328788863 14.656396439642325 0.7123217579796067</stand>
        <channel-parameters>0.02116464750429864 7.161695377407354 0.013283515170698468 0.029809928032923826 0.0031676364675491844 15.254104538626489 5.215167525427588</channel-parameters>
      </budget-entry>
      <budget-entry position="D072" channel="G4" sigma-stand="25.195693562486728" sigma-channel="21.347671575829995" sigma-noise="0.1509502624367672" total="33.02376177521218">
        <stand>9.764643172439732e-08 6.98617840568195e-06 2.94983231596077 1.6812853088924772e-05 2.01648004325618e-21 25.020680385063113 0.0011677809479120132 0.2949832315960769</stand>
        <channel-parameters>0.02090240889213809 3.094663207653753 0.005834319965944341 0.022156526280945967 0.022535210730791014 0.0011690106568841905 21.12213697230329</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G1" sigma-stand="2.3071715919033156" sigma-channel="1.890020695254092" sigma-noise="0.15431965374431444" total="2.9864751026094636">
        <stand>3.8588826592905824e-08 2.385855143554665e-05 1.0075865797490198 5.741770348638056e-05 6.774789839753393e-21 1.4659179081035911 1.465858934029334 0.10075865797490197</stand>
        <channel-parameters>0.021290989038818188 1.0332144524942262 0.019138612901562792 0.007343204974601425 0.025722327827717203 1.4768774847483856 0.5674009738825597</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G2" sigma-stand="2.3072250687425666" sigma-channel="1.8270014529107532" sigma-noise="0.15327852055759145" total="2.9469842435337976">
        <stand>1.312927381256799e-07 2.3862942469659633e-05 1.0075359185795116 5.7428270896366794e-05 5.569106902170161e-21 1.4657296085321163 1.4661665373138306 0.10075359185795114</stand>
        <channel-parameters>0.02168666263398119 1.017756642120424 0.019375281063090447 0.02721057249498563 0.00726112558954766 1.5112043705179703 0.12933763888497943</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G3" sigma-stand="2.3070377816671783" sigma-channel="1.8687995606549246" sigma-noise="0.15194676898253962" total="2.972864434270101">
        <stand>1.226241044352792e-07 2.3862462411078564e-05 1.0075148325697798 5.742711559314823e-05 5.253332799469791e-21 1.4655757759542218 1.4660402340597947 0.10075148325697793</stand>
        <channel-parameters>0.02116464750429864 1.013277644208861 0.018790754952074093 0.006939155830561346 0.027243794492464713 1.525827380575842 0.36869988790072356</channel-parameters>
      </budget-entry>
      <budget-entry position="D073" channel="G4" sigma-stand="2.3074119872330594" sigma-channel="2.0096022427686964" sigma-noise="0.1509502624367672" total="3.063566097654418">
        <stand>1.0197439047299308e-07 2.3861284569619995e-05 1.0077028342640422 5.742428101403289e-05 7.406338045154133e-21 1.466117149724236 1.4659573411388058 0.10077028342640422</stand>
        <channel-parameters>0.020902408892138086 1.057181145999784 0.019927113350610776 0.025073363145221895 0.0068343896482451405 1.4675010389516971 0.8751002893348788</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G1" sigma-stand="2.3064223896786937" sigma-channel="1.8893641059296635" sigma-noise="0.15431965374431444" total="2.9854807853875625">
        <stand>3.8588826592905824e-08 2.385855143554665e-05 1.0073496573326333 5.741770348638056e-05 6.774789839753393e-21 1.4654111789189646 1.4653509637609095 0.10073496573326331</stand>
        <channel-parameters>0.021290989038818188 1.0328526389529902 0.019138612901562792 0.007343204974601425 0.025722327827717203 1.4763656961751868 0.5672048383204914</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G2" sigma-stand="2.3066883688462374" sigma-channel="1.8263714195349863" sigma-noise="0.15327852055759145" total="2.9461734670465485">
        <stand>1.312927381256799e-07 2.3862942469659633e-05 1.0077728106421606 5.7428270896366794e-05 5.569106902170161e-21 1.465223926038432 1.4656629815272264 0.10077728106421603</stand>
        <channel-parameters>0.02168666263398119 1.0174019902749045 0.019375281063090447 0.02721057249498563 0.00726112558954766 1.5106853464602326 0.12929301688964148</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G3" sigma-stand="2.3064986107461207" sigma-channel="1.8681554902468023" sigma-noise="0.15194676898253962" total="2.972041150071326">
        <stand>1.226241044352792e-07 2.386246241107856e-05 1.0077516997997407 5.742711559314823e-05 5.253332799469791e-21 1.4650705155053723 1.4655323601918668 0.10077516997997404</stand>
        <channel-parameters>0.02116464750429864 1.0129319910271697 0.018790754952074093 0.006939155830561346 0.027243794492464713 1.5252987949098014 0.3685727778093123</channel-parameters>
      </budget-entry>
      <budget-entry position="D074" channel="G4" sigma-stand="2.306666145721288" sigma-channel="2.00891113769401" sigma-noise="0.1509502624367672" total="3.0625510034442645">
        <stand>1.0197439047299308e-07 2.386128456962e-05 1.0074658794553022 5.74242810140329e-05 1.4755262617090017e-20 1.4656127125737997 1.4654523900292835 0.10074658794553024</stand>
        <channel-parameters>0.020902408892138086 1.0568183265036695 0.019927113350610776 0.025073363145221895 0.0068343896482451405 1.4669955561132484 0.8747991994142121</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G1" sigma-stand="6.920765568079505" sigma-channel="5.668322278632144" sigma-noise="0.15431965374431444" total="8.947105009905947">
        <stand>3.858882659290583e-08 2.3858551435546654e-05 3.022522812981523 5.741770348638057e-05 3.1347756377164e-20 4.397246995126148 4.397068831819578 0.30225228129815224</stand>
        <channel-parameters>0.021290989038818188 3.099281543941442 0.0191386129015628 0.007343204974601426 0.025722327827717214 4.430120665671958 1.7020067860856107</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G2" sigma-stand="6.921138465639353" sigma-channel="5.479178034083054" sigma-noise="0.15327852055759145" total="8.828762308194463">
        <stand>1.3129273812567996e-07 2.3862942469659633e-05 3.0228446516498413 5.7428270896366814e-05 3.8754094422318134e-20 4.396683143102664 4.397996056154888 0.302284465164984</stand>
        <channel-parameters>0.021686662633981182 3.0529152745157515 0.019375281063090447 0.027210572494985624 0.007261125589547661 4.533094087496173 0.3879682946596003</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G3" sigma-stand="6.920574133201454" sigma-channel="5.604618941247399" sigma-noise="0.15194676898253962" total="8.90669341733117">
        <stand>1.2262410443527923e-07 2.3862462411078564e-05 3.0227813687875544 5.742711559314823e-05 4.736611540505549e-21 4.396222067413817 4.3976128283114555 0.3022781368787554</stand>
        <channel-parameters>0.02116464750429864 3.039487279444891 0.018790754952074096 0.006939155830561345 0.027243794492464706 4.576953556061484 1.1059725536107592</channel-parameters>
      </budget-entry>
      <budget-entry position="D075" channel="G4" sigma-stand="6.921490114829731" sigma-channel="6.027113977930468" sigma-noise="0.1509502624367672" total="9.179102041832863">
        <stand>1.0197439047299307e-07 2.386128456962e-05 3.022871544133709 5.742428101403291e-05 1.1195627277558573e-20 4.397847012022271 4.397367072306894 0.30228715441337084</stand>
        <channel-parameters>0.02090240889213809 3.1711806185032367 0.01992711335061078 0.025073363145221902 0.00683438964824514 4.4019976340166425 2.6249997780839696</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G1" sigma-stand="6.920016369250249" sigma-channel="5.667665563818794" sigma-noise="0.15431965374431444" total="8.946109436482464">
        <stand>3.858882659290583e-08 2.3858551435546654e-05 3.022285898263437 5.741770348638058e-05 2.0324369519260175e-20 4.39674026594152 4.396560861551153 0.3022285898263437</stand>
        <channel-parameters>0.021290989038818188 3.098919730400206 0.0191386129015628 0.007343204974601426 0.025722327827717214 4.429608877098759 1.7018106505235426</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G2" sigma-stand="6.92060176234401" sigma-channel="5.478547863133711" sigma-noise="0.15327852055759145" total="8.827950483915862">
        <stand>1.3129273812567996e-07 2.3862942469659637e-05 3.0230815360151753 5.7428270896366794e-05 1.6707320706510482e-20 4.39617746060898 4.397492500368283 0.30230815360151736</stand>
        <channel-parameters>0.021686662633981182 3.0525606226702333 0.019375281063090447 0.027210572494985624 0.007261125589547661 4.532575063438435 0.3879236726642625</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G3" sigma-stand="6.9200349588815016" sigma-channel="5.603974740315558" sigma-noise="0.15194676898253962" total="8.905869106540987">
        <stand>1.2262410443527923e-07 2.3862462411078564e-05 3.0230182283210074 5.742711559314824e-05 2.6783385256313197e-20 4.395716806964966 4.397104954443528 0.30230182283210066</stand>
        <channel-parameters>0.02116464750429864 3.0391416262632003 0.018790754952074096 0.006939155830561345 0.027243794492464706 4.576424970395445 1.1058454435193483</channel-parameters>
      </budget-entry>
      <budget-entry position="D076" channel="G4" sigma-stand="6.920744276713836" sigma-channel="6.026422757987946" sigma-noise="0.1509502624367672" total="9.178085779910324">
        <stand>1.0197439047299307e-07 2.386128456962e-05 3.0226345970243234 5.742428101403289e-05 2.2219014135462396e-20 4.397342574871835 4.3968621211973735 0.3022634597024323</stand>
        <channel-parameters>0.02090240889213809 3.170817799007123 0.01992711335061078 0.025073363145221902 0.00683438964824514 4.401492151178194 2.624698688163303</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G1" sigma-stand="13.841156530318596" sigma-channel="11.336113069414573" sigma-noise="0.15431965374431444" total="17.891587078145548">
        <stand>3.8588826592905824e-08 2.3858551435546654e-05 6.044927155612749 5.741770348638056e-05 1.8601965322712703e-20 8.794240625659981 8.79388367850494 0.6044927155612749</stand>
        <channel-parameters>0.02129098903881819 6.198382181112267 0.0191386129015628 0.007343204974601427 0.025722327827717214 8.859985437057315 3.4039155043901874</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G2" sigma-stand="13.84200857741323" sigma-channel="10.957816644850238" sigma-noise="0.15327852055759145" total="17.654983471649093">
        <stand>1.3129273812567996e-07 2.3862942469659633e-05 6.045807758471938 5.74282708963668e-05 2.2391254555117146e-20 8.793113444958488 8.795740334416472 0.6045807758471935</stand>
        <channel-parameters>0.021686662633981182 6.105653223108745 0.019375281063090447 0.02721057249498563 0.007261125589547662 9.065928662963476 0.7759142783215318</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G3" sigma-stand="13.840878676989824" sigma-channel="11.208702814134753" sigma-noise="0.15194676898253962" total="17.81089636001928">
        <stand>1.2262410443527923e-07 2.3862462411078564e-05 6.04568118033006 5.7427115593148224e-05 1.5501637768927253e-21 8.79219150460321 8.794971719688947 0.6045681180330061</stand>
        <channel-parameters>0.021164647504298636 6.078801732298937 0.018790754952074096 0.006939155830561344 0.0272437944924647 9.15364281928995 2.211881552175813</channel-parameters>
      </budget-entry>
      <budget-entry position="D077" channel="G4" sigma-stand="13.842607304183966" sigma-channel="12.053694514945997" sigma-noise="0.1509502624367672" total="18.355710675950856">
        <stand>1.019743904729931e-07 2.3861284569619995e-05 6.045624601719697 5.74242810140329e-05 3.3414641413020963e-20 8.795441805469324 8.794481669059028 0.6045624601719697</stand>
        <channel-parameters>0.02090240889213809 6.342179827258416 0.01992711335061078 0.025073363145221905 0.00683438964824514 8.803742526614059 5.249849011207606</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G1" sigma-stand="13.840407342950353" sigma-channel="11.335456342832948" sigma-noise="0.15431965374431444" total="17.89059139532837">
        <stand>3.8588826592905824e-08 2.3858551435546654e-05 6.0446902668771685 5.741770348638057e-05 7.57857846480888e-21 8.793733896475354 8.793375708236518 0.6044690266877168</stand>
        <channel-parameters>0.02129098903881819 6.198020367571031 0.0191386129015628 0.007343204974601427 0.025722327827717214 8.859473648484117 3.403719368828119</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G2" sigma-stand="13.841471862656674" sigma-channel="10.957186460998752" sigma-noise="0.15327852055759145" total="17.654171540196245">
        <stand>1.3129273812567996e-07 2.3862942469659633e-05 6.046044616858095 5.74282708963668e-05 1.067890601859433e-20 8.792607762464801 8.79523677862987 0.6046044616858093</stand>
        <channel-parameters>0.021686662633981182 6.1052985712632255 0.019375281063090447 0.02721057249498563 0.007261125589547662 9.065409638905738 0.775869656326194</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G3" sigma-stand="13.840339491209159" sigma-channel="11.208058600962243" sigma-noise="0.15194676898253962" total="17.81007194413127">
        <stand>1.2262410443527923e-07 2.3862462411078564e-05 6.045918013887061 5.742711559314823e-05 3.151999679681875e-20 8.791686244154358 8.794463845821019 0.6045918013887059</stand>
        <channel-parameters>0.021164647504298636 6.078456079117246 0.018790754952074096 0.006939155830561344 0.0272437944924647 9.153114233623908 2.2117544420844015</channel-parameters>
      </budget-entry>
      <budget-entry position="D078" channel="G4" sigma-stand="13.841861477530767" sigma-channel="12.053003284231679" sigma-noise="0.1509502624367672" total="18.354694312752244">
        <stand>1.019743904729931e-07 2.386128456962e-05 6.0453876805963676 5.742428101403291e-05 2.2391254555117146e-20 8.794937368318887 8.793976717949507 0.6045387680596369</stand>
        <channel-parameters>0.02090240889213809 6.341817007762303 0.01992711335061078 0.025073363145221905 0.00683438964824514 8.80323704377561 5.249547921286941</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G1" sigma-stand="23.068344474243244" sigma-channel="18.893230647717758" sigma-noise="0.15431965374431444" total="29.81822422019363">
        <stand>3.8588826592905824e-08 2.3858551435546647e-05 10.0747995989797 5.741770348638056e-05 2.870673660912454e-21 14.656898799705093 14.65630347408543 1.0074799598979696</stand>
        <channel-parameters>0.02129098903881819 10.3305163640067 0.0191386129015628 0.007343204974601426 0.025722327827717207 14.766471798904462 5.673127128796291</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G2" sigma-stand="23.0698354015281" sigma-channel="18.262737913659507" sigma-noise="0.15327852055759145" total="29.423942561483496">
        <stand>1.3129273812567993e-07 2.3862942469659633e-05 10.076425247707693 5.742827089636682e-05 6.0284146879161544e-21 14.655020514099583 14.65939937209859 1.0076425247707694</stand>
        <channel-parameters>0.021686662633981182 10.175970487899404 0.019375281063090447 0.02721057249498563 0.007261125589547661 15.109708096919883 1.2931755898707737</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G3" sigma-stand="23.06795141046799" sigma-channel="18.68088089550609" sigma-noise="0.15194676898253962" total="29.68381345326777">
        <stand>1.2262410443527923e-07 2.3862462411078564e-05 10.076214275858286 5.742711559314825e-05 1.435336830456227e-21 14.653484087522402 14.658116908192271 1.0076214275858288</stand>
        <channel-parameters>0.02116464750429864 10.131221002771 0.018790754952074093 0.006939155830561345 0.027243794492464706 15.255895170261233 3.686426883595885</channel-parameters>
      </budget-entry>
      <budget-entry position="D079" channel="G4" sigma-stand="23.0707635509251" sigma-channel="20.08919366227252" sigma-noise="0.1509502624367672" total="30.591806399830563">
        <stand>1.0197439047299308e-07 2.3861284569620002e-05 10.075961998357817 5.742428101403289e-05 1.7224041965474727e-21 14.658901530065393 14.65730113139521 1.0075961998357816</stand>
        <channel-parameters>0.02090240889213809 10.570178772265324 0.01992711335061078 0.025073363145221902 0.00683438964824514 14.672735716743947 8.749647988705787</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G1" sigma-stand="23.06759531404393" sigma-channel="18.892573918625487" sigma-noise="0.15431965374431444" total="29.81722853316118">
        <stand>3.8588826592905824e-08 2.3858551435546654e-05 10.074562771836835 5.741770348638056e-05 2.2965389287299634e-21 14.656392070520466 14.655795503817005 1.0074562771836832</stand>
        <channel-parameters>0.02129098903881819 10.330154550465465 0.0191386129015628 0.007343204974601426 0.025722327827717207 14.765960010331263 5.672930993234223</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G2" sigma-stand="23.069298659602875" sigma-channel="18.26210772705546" sigma-noise="0.15327852055759145" total="29.423130587777333">
        <stand>1.3129273812567993e-07 2.3862942469659627e-05 10.07666204450903 5.7428270896366814e-05 2.8706736609124542e-22 14.654514831605896 14.658895816311986 1.0076662044509026</stand>
        <channel-parameters>0.021686662633981182 10.175615836053883 0.019375281063090447 0.02721057249498563 0.007261125589547661 15.10918907286215 1.293130967875436</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G3" sigma-stand="23.067412197519854" sigma-channel="18.68023667972215" sigma-noise="0.15194676898253962" total="29.6829889957418">
        <stand>1.2262410443527923e-07 2.3862462411078557e-05 10.076451047836917 5.742711559314825e-05 1.1482694643649817e-21 14.652978827073548 14.657609034324343 1.0076451047836918</stand>
        <channel-parameters>0.02116464750429864 10.130875349589308 0.018790754952074093 0.006939155830561345 0.027243794492464706 15.255366584595198 3.6862997735044734</channel-parameters>
      </budget-entry>
      <budget-entry position="D080" channel="G4" sigma-stand="23.070017751444833" sigma-channel="20.088502429260163" sigma-noise="0.1509502624367672" total="30.59079003367028">
        <stand>1.0197439047299308e-07 2.3861284569619995e-05 10.075725138835626 5.742428101403289e-05 2.870673660912454e-21 14.65839709291496 14.656796180285689 1.0075725138835623</stand>
        <channel-parameters>0.02090240889213809 10.56981595276921 0.01992711335061078 0.025073363145221902 0.00683438964824514 14.67223023390551 8.749346898785122</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G1" sigma-stand="2.3801711397992555" sigma-channel="1.6635822185535936" sigma-noise="0.15431965374431444" total="2.9080122090790383">
        <stand>1.050847669446712e-08 5.702291330416278e-06 0.24095378428333109 1.3723065865389945e-05 5.7413473218249085e-22 2.0430566311553813 1.1968688077573122 0.0240953784283331</stand>
        <channel-parameters>0.021290989038818188 0.2469442488954665 0.004574206724980671 0.005583619984322306 0.03187252772297389 1.2058654167461968 1.118432683760483</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G2" sigma-stand="1.8836470922447819" sigma-channel="1.8810453878869642" sigma-noise="0.15327852055759145" total="2.6664494040347675">
        <stand>1.259081079984858e-07 3.326038006970278e-05 1.4044490728354029 8.004403141765004e-05 1.2918031474106045e-20 0.35046851548498553 1.1971199647873858 0.14044490728354025</stand>
        <channel-parameters>0.02168666263398119 1.4185575971514028 0.027005437947774373 0.010715946502902633 0.01737584136872983 1.2338932016109594 0.043787047005228105</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G3" sigma-stand="1.8835021548578408" sigma-channel="1.8877772922623774" sigma-noise="0.15194676898253962" total="2.6710243902180744">
        <stand>6.649163954025165e-08 3.3258543967855134e-05 1.4043707219029453 8.003961267698412e-05 1.2602257371405674e-20 0.35035889047757096 1.1970168386123057 0.14043707219029453</stand>
        <channel-parameters>0.02116464750429864 1.4122663398269621 0.026189801328826947 0.016606425130771124 0.010728587018923338 1.2458328393260834 0.12483069773604356</channel-parameters>
      </budget-entry>
      <budget-entry position="D081" channel="G4" sigma-stand="2.3804361973095376" sigma-channel="2.1157087172267643" sigma-noise="0.1509502624367672" total="3.1883359056631">
        <stand>1.5775540797787203e-07 5.7026391598891674e-06 0.24096932005368019 1.3723902947624047e-05 7.406338045154133e-21 2.0433165026191022 1.196949156825735 0.024096932005368017</stand>
        <channel-parameters>0.020902408892138086 0.2526565174560186 0.0047624065085508935 0.03106818411979412 0.0051979420202000115 1.1982095808119464 1.7248855089274138</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G1" sigma-stand="2.379322611050851" sigma-channel="1.6630058407361406" sigma-noise="0.15431965374431444" total="2.906987971993025">
        <stand>1.050847669446712e-08 5.7022913304162795e-06 0.24062358440718615 1.3723065865389955e-05 1.4123714411689276e-20 2.0423503819799445 1.196454051769931 0.02406235844071861</stand>
        <channel-parameters>0.021290989038818188 0.2468542323511761 0.004574206724980671 0.005583619984322306 0.03187252772297389 1.205447543126022 1.1180457819996779</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G2" sigma-stand="1.883405832829868" sigma-channel="1.8803951864299642" sigma-noise="0.15327852055759145" total="2.665820303987287">
        <stand>1.259081079984858e-07 3.326038006970277e-05 1.4045057156926548 8.004403141765004e-05 1.6592493760073987e-20 0.3503467875461834 1.196708813209317 0.14045057156926546</stand>
        <channel-parameters>0.02168666263398119 1.4180644875587838 0.027005437947774373 0.010715946502902633 0.01737584136872983 1.2334694202423968 0.0437721282648286</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G3" sigma-stand="1.8832591029156884" sigma-channel="1.8871283266474257" sigma-noise="0.15194676898253962" total="2.670394351131336">
        <stand>6.649163954025165e-08 3.3258543967855134e-05 1.4044273472360143 8.003961267698411e-05 1.6276719657373617e-20 0.35023959411846517 1.1966021613356002 0.14044273472360141</stand>
        <channel-parameters>0.02116464750429864 1.4117834619362812 0.026189801328826947 0.016606425130771124 0.010728587018923338 1.2454012509370336 0.12478693068636298</channel-parameters>
      </budget-entry>
      <budget-entry position="D082" channel="G4" sigma-stand="2.379590034244442" sigma-channel="2.11497982782755" sigma-noise="0.1509502624367672" total="3.187220479496617">
        <stand>1.5775540797787203e-07 5.7026391598891674e-06 0.24063907806338722 1.3723902947624049e-05 7.406338045154133e-21 2.042611568966578 1.1965368659712743 0.024063907806338717</stand>
        <channel-parameters>0.020902408892138086 0.252570941724115 0.0047624065085508935 0.03106818411979412 0.0051979420202000115 1.1977968558026346 1.7242907068891766</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G1" sigma-stand="7.139664881443068" sigma-channel="4.9889507199539604" sigma-noise="0.15431965374431444" total="8.711386712858772">
        <stand>1.0508476694467117e-08 5.702291330416277e-06 0.7225311476092691 1.3723065865389954e-05 3.1347756377164e-20 6.128463644290707 3.590191667284556 0.0722531147609269</stand>
        <channel-parameters>0.021290989038818188 0.7407427301421089 0.00457420672498067 0.005583619984322304 0.03187252772297389 3.617178376618415 3.3549111495206434</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G2" sigma-stand="5.650699989883038" sigma-channel="5.6413399988078945" sigma-noise="0.15327852055759145" total="7.986151868245328">
        <stand>1.259081079984858e-07 3.326038006970278e-05 4.213403862283705 8.004403141765004e-05 1.946316742098644e-20 1.0512838185161544 3.590948742784089 0.42134038622837056</stand>
        <channel-parameters>0.021686662633981182 4.255179681861588 0.027005437947774373 0.010715946502902631 0.017375841368729827 3.701255823464315 0.13134622227528472</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G3" sigma-stand="5.650263384935618" sigma-channel="5.661605775804467" sigma-noise="0.15194676898253962" total="8.000146504931697">
        <stand>6.649163954025164e-08 3.325854396785514e-05 4.213168791961867 8.003961267698411e-05 1.5759998398409374e-20 1.0509573750736074 3.5906358385602113 0.4213168791961866</stand>
        <channel-parameters>0.02116464750429864 4.236316141590204 0.026189801328826933 0.01660642513077112 0.01072858701892334 3.7370669295892003 0.3744483261584499</channel-parameters>
      </budget-entry>
      <budget-entry position="D083" channel="G4" sigma-stand="7.140462419638233" sigma-channel="6.345482131036784" sigma-noise="0.1509502624367672" total="9.553749683935765">
        <stand>1.5775540797787205e-07 5.702639159889163e-06 0.7225777128054842 1.3723902947624054e-05 2.2219014135462396e-20 6.129244574204781 3.590435179622744 0.07225777128054842</stand>
        <channel-parameters>0.02090240889213809 0.7578839766361524 0.004762406508550893 0.031068184119794114 0.00519794202020001 3.594216017426527 5.1740617247440035</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G1" sigma-stand="7.138816353790092" sigma-channel="4.988374201223642" sigma-noise="0.15431965374431444" total="8.710361109627215">
        <stand>1.0508476694467117e-08 5.702291330416276e-06 0.7222009584622827 1.3723065865389954e-05 2.0324369519260175e-20 6.127757395115268 3.5897769112971747 0.07222009584622825</stand>
        <channel-parameters>0.021290989038818188 0.7406527135978187 0.00457420672498067 0.005583619984322304 0.03187252772297389 3.6167605029982415 3.354524247759838</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G2" sigma-stand="5.650458729080811" sigma-channel="5.640689665255868" sigma-noise="0.15327852055759145" total="7.985521777168616">
        <stand>1.259081079984858e-07 3.326038006970278e-05 4.213460503300466 8.004403141765004e-05 2.2219014135462396e-20 1.051162090577352 3.5905375912060205 0.4213460503300467</stand>
        <channel-parameters>0.021686662633981182 4.254686572268971 0.027005437947774373 0.010715946502902631 0.017375841368729827 3.7008320420957532 0.13133130353488529</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G3" sigma-stand="5.65002033160653" sigma-channel="5.66095668670795" sigma-noise="0.15194676898253962" total="7.999515496388193">
        <stand>6.649163954025164e-08 3.325854396785514e-05 4.213225415455012 8.003961267698412e-05 2.1271691827361288e-20 1.0508380787145015 3.5902211612835058 0.42132254154550125</stand>
        <channel-parameters>0.02116464750429864 4.235833263699525 0.026189801328826933 0.01660642513077112 0.01072858701892334 3.7366353412001514 0.37440455910876963</channel-parameters>
      </budget-entry>
      <budget-entry position="D084" channel="G4" sigma-stand="7.1396162576686555" sigma-channel="6.344753136506696" sigma-noise="0.1509502624367672" total="9.552633074273702">
        <stand>1.5775540797787205e-07 5.702639159889167e-06 0.7222474815457179 1.3723902947624049e-05 1.1195627277558573e-20 6.128539640552257 3.590022888768284 0.0722247481545718</stand>
        <channel-parameters>0.02090240889213809 0.7577984009042487 0.004762406508550893 0.031068184119794114 0.00519794202020001 3.593803292417217 5.173466922705768</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G1" sigma-stand="14.278905495585885" sigma-channel="9.977384476267282" sigma-noise="0.15431965374431444" total="17.420079152939113">
        <stand>1.0508476694467118e-08 5.702291330416276e-06 1.444897182539075 1.372306586538994e-05 2.962535218061653e-20 12.256574163993694 7.180175956575421 0.14448971825390758</stand>
        <channel-parameters>0.02129098903881819 1.481440452012073 0.004574206724980669 0.005583619984322303 0.031872527722973894 7.234147816426745 6.709628848160885</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G2" sigma-stand="11.301279346429766" sigma-channel="11.282139932645011" sigma-noise="0.15327852055759145" total="15.96963025967375">
        <stand>1.259081079984858e-07 3.326038006970278e-05 8.42683604818171 8.004403141765002e-05 1.9635407840641187e-20 2.102506773062908 7.1816919097791425 0.842683604818171</stand>
        <channel-parameters>0.021686662633981182 8.510112808926868 0.02700543794777438 0.010715946502902631 0.017375841368729827 7.402299756244348 0.26268498518036976</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G3" sigma-stand="11.300405240222227" sigma-channel="11.322685017381549" sigma-noise="0.15194676898253962" total="15.997669905854503">
        <stand>6.649163954025165e-08 3.325854396785515e-05 8.426365898775263 8.003961267698412e-05 1.2229069795487056e-20 2.1018551019676615 7.18106433848207 0.8426365898775263</stand>
        <channel-parameters>0.021164647504298636 8.472390844235068 0.026189801328826944 0.016606425130771124 0.01072858701892334 7.473918064983876 0.7488747687920597</channel-parameters>
      </budget-entry>
      <budget-entry position="D085" channel="G4" sigma-stand="14.280501754814214" sigma-channel="12.690428159242895" sigma-noise="0.1509502624367672" total="19.105038163162266">
        <stand>1.5775540797787205e-07 5.702639159889166e-06 1.4449902918728068 1.3723902947624054e-05 3.4448083930949457e-22 12.2581366815833 7.1806642138182575 0.1444990291872806</stand>
        <channel-parameters>0.02090240889213809 1.5157251654063522 0.0047624065085508935 0.03106818411979412 0.00519794202020001 7.188225672348401 10.34782604846889</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G1" sigma-stand="14.278056971633466" sigma-channel="9.976807944321079" sigma-noise="0.15431965374431444" total="17.41905342429981">
        <stand>1.0508476694467118e-08 5.702291330416276e-06 1.4445670296040278 1.3723065865389955e-05 1.8601965322712703e-20 12.255867914818257 7.179761200588038 0.14445670296040278</stand>
        <channel-parameters>0.02129098903881819 1.481350435467782 0.004574206724980669 0.005583619984322303 0.031872527722973894 7.233729942806568 6.709241946400078</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G2" sigma-stand="11.301038080949168" sigma-channel="11.281489586704945" sigma-noise="0.15327852055759145" total="15.969000072229308">
        <stand>1.259081079984858e-07 3.326038006970278e-05 8.426892682986635 8.004403141765002e-05 2.2391254555117146e-20 2.1023850451241057 7.181280758201076 0.8426892682986634</stand>
        <channel-parameters>0.021686662633981182 8.509619699334246 0.02700543794777438 0.010715946502902631 0.017375841368729827 7.401875974875786 0.26267006643997026</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G3" sigma-stand="11.30016218221611" sigma-channel="11.322035916705016" sigma-noise="0.15194676898253962" total="15.997038802983187">
        <stand>6.649163954025165e-08 3.325854396785515e-05 8.426422516058494 8.003961267698412e-05 1.9118686581676947e-20 2.1017358056085556 7.180649661205362 0.8426422516058495</stand>
        <channel-parameters>0.021164647504298636 8.471907966344387 0.026189801328826944 0.016606425130771124 0.01072858701892334 7.473486476594824 0.7488310017423793</channel-parameters>
      </budget-entry>
      <budget-entry position="D086" channel="G4" sigma-stand="14.279655596545492" sigma-channel="12.689699154854454" sigma-noise="0.1509502624367672" total="19.103921445043596">
        <stand>1.5775540797787205e-07 5.702639159889166e-06 1.444660096829598 1.3723902947624034e-05 2.2391254555117146e-20 12.257431747930777 7.180251922963798 0.14446600968295978</stand>
        <channel-parameters>0.02090240889213809 1.5156395896744492 0.0047624065085508935 0.03106818411979412 0.00519794202020001 7.187812947339087 10.347231246430654</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G1" sigma-stand="23.797892979695494" sigma-channel="16.628700630650602" sigma-noise="0.15431965374431444" total="29.032347640044055">
        <stand>1.0508476694467118e-08 5.7022913304162795e-06 2.4080518769990835 1.372306586538994e-05 4.0189431252774365e-21 20.42738819026435 11.966821675629907 0.24080518769990827</stand>
        <channel-parameters>0.02129098903881819 2.4690374145053577 0.00457420672498067 0.005583619984322303 0.031872527722973894 12.056773736171182 11.182585779681204</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G2" sigma-stand="18.83538515922577" sigma-channel="18.80327336241763" sigma-noise="0.15327852055759145" total="26.615001738550593">
        <stand>1.259081079984858e-07 3.326038006970277e-05 14.044745632600549 8.004403141765004e-05 5.7413473218249085e-22 3.5041373791252455 11.96934946577255 1.4044745632600546</stand>
        <channel-parameters>0.021686662633981182 14.183356978347238 0.027005437947774373 0.010715946502902631 0.017375841368729827 12.337024999951062 0.43780333572048313</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G3" sigma-stand="18.833927718019154" sigma-channel="18.870853508590617" sigma-noise="0.15194676898253962" total="26.66175225394725">
        <stand>6.649163954025165e-08 3.325854396785514e-05 14.043962044413625 8.003961267698412e-05 0.0 3.5030520711597326 11.968302338377882 1.4043962044413625</stand>
        <channel-parameters>0.02116464750429864 14.120490447761554 0.026189801328826944 0.01660642513077112 0.01072858701892334 12.45638624551011 1.2481100256368727</channel-parameters>
      </budget-entry>
      <budget-entry position="D087" channel="G4" sigma-stand="23.800554200302326" sigma-channel="21.1504095807617" sigma-noise="0.1509502624367672" total="31.84068139436144">
        <stand>1.5775540797787205e-07 5.7026391598891674e-06 2.4082070451804407 1.3723902947624039e-05 2.583606294821209e-21 20.429992824754663 11.967636259412277 0.24082070451804408</stand>
        <channel-parameters>0.02090240889213809 2.5261800837666186 0.0047624065085508935 0.03106818411979412 0.005197942020200009 11.980238545577564 17.24617848010207</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G1" sigma-stand="23.797044464515622" sigma-channel="16.628124095884903" sigma-noise="0.15431965374431444" total="29.03132189118872">
        <stand>1.0508476694467118e-08 5.7022913304162795e-06 2.407721809906089 1.3723065865389945e-05 2.583606294821209e-21 20.426681941088912 11.966406919642527 0.24077218099060888</stand>
        <channel-parameters>0.02129098903881819 2.468947397961068 0.00457420672498067 0.005583619984322303 0.031872527722973894 12.056355862551008 11.182198877920403</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G2" sigma-stand="18.835143882655114" sigma-channel="18.802623013834697" sigma-noise="0.15327852055759145" total="26.614371523400113">
        <stand>1.259081079984858e-07 3.326038006970277e-05 14.044802252680029 8.004403141765004e-05 5.7413473218249085e-22 3.504015651186444 11.96893831419448 1.404480225268003</stand>
        <channel-parameters>0.021686662633981182 14.182863868754625 0.027005437947774373 0.010715946502902631 0.017375841368729827 12.3366012185825 0.437788416980084</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G3" sigma-stand="18.833684648926177" sigma-channel="18.87020440544361" sigma-noise="0.15194676898253962" total="26.661121123820454">
        <stand>6.649163954025165e-08 3.325854396785515e-05 14.04401864697597 8.003961267698412e-05 0.0 3.502932774800629 11.967887661101178 1.4044018646975969</stand>
        <channel-parameters>0.02116464750429864 14.12000756987088 0.026189801328826944 0.01660642513077112 0.01072858701892334 12.455954657121062 1.2480662585871924</channel-parameters>
      </budget-entry>
      <budget-entry position="D088" channel="G4" sigma-stand="23.799708050806853" sigma-channel="21.149680574270096" sigma-noise="0.1509502624367672" total="31.839564659068884">
        <stand>1.5775540797787205e-07 5.7026391598891674e-06 2.407876935990234 1.3723902947624044e-05 1.435336830456227e-21 20.42928789110214 11.967223968557818 0.2407876935990234</stand>
        <channel-parameters>0.02090240889213809 2.526094508034716 0.0047624065085508935 0.03106818411979412 0.005197942020200009 11.979825820568253 17.245583678063838</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G1" sigma-stand="1.8834253292082002" sigma-channel="1.8885875637903335" sigma-noise="0.15431965374431444" total="2.6716789688018823">
        <stand>1.2285531305778524e-07 3.32625665156167e-05 1.4045413882038102 8.004929329214036e-05 4.966265433378546e-21 0.35060290973145297 1.1966221987692238 0.140454138820381</stand>
        <channel-parameters>0.021290989038818188 1.4404579591291824 0.02668223116456302 0.010791446859994624 0.016494608852593576 1.205616954050647 0.19177549131689434</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G2" sigma-stand="1.8835772337669427" sigma-channel="1.8810028435789878" sigma-noise="0.15327852055759145" total="2.6663700414574287">
        <stand>1.754503466749233e-07 3.3264920070236035e-05 1.404639971069414 8.005495732843514e-05 1.7051801545819978e-20 0.35027156893604555 1.1968414403068122 0.14046399710694138</stand>
        <channel-parameters>0.02168666263398119 1.4187509827415172 0.02700912415648356 0.01745299064018389 0.01066403389497181 1.2336061213907887 0.0437624401089807</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G3" sigma-stand="2.3801874438739072" sigma-channel="1.4630182733987125" sigma-noise="0.15194676898253962" total="2.7979997421153895">
        <stand>1.2639097023259187e-07 5.711918103845144e-06 0.2413611183776456 1.3746233542763926e-05 1.2171656322268807e-20 2.0430563339343655 1.19681884291856 0.02413611183776455</stand>
        <channel-parameters>0.02116464750429864 0.2425504550839849 0.00449791188967319 0.03207298350239662 0.005555858328171544 1.2456267690943568 0.7269649096103603</channel-parameters>
      </budget-entry>
      <budget-entry position="D089" channel="G4" sigma-stand="2.380469261299415" sigma-channel="2.115718107580465" sigma-noise="0.1509502624367672" total="3.188366822758162">
        <stand>1.7005473076539593e-09 5.705742404091696e-06 0.24109954381560755 1.3731371177870469e-05 8.181419933600494e-21 2.043450505516339 1.1967596481110654 0.02410995438156075</stand>
        <channel-parameters>0.020902408892138086 0.25279320429665625 0.004764998099912962 0.005113271787461251 0.03160190300415333 1.1980198725388178 1.7249993188059887</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G1" sigma-stand="1.8831827978819182" sigma-channel="1.8879379494722859" sigma-noise="0.15431965374431444" total="2.6710488027791173">
        <stand>1.2285531305778524e-07 3.32625665156167e-05 1.4045980528876907 8.004929329214036e-05 8.640727719346487e-21 0.3504824438559642 1.196208532069207 0.14045980528876903</stand>
        <channel-parameters>0.021290989038818188 1.43996394077713 0.02668223116456302 0.010791446859994624 0.016494608852593576 1.20520017790578 0.1917089105242414</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G2" sigma-stand="1.8833355522756967" sigma-channel="1.8803525487529342" sigma-noise="0.15327852055759145" total="2.665740575324535">
        <stand>1.754503466749233e-07 3.3264920070236035e-05 1.4046965820556419 8.005495732843514e-05 1.7051801545819978e-20 0.35014940897786523 1.1964296777610806 0.14046965820556417</stand>
        <channel-parameters>0.02168666263398119 1.4182582973570037 0.02700912415648356 0.01745299064018389 0.01066403389497181 1.2331817102868041 0.04374752985805741</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G3" sigma-stand="2.3793393097583895" sigma-channel="1.4625108882924855" sigma-noise="0.15194676898253962" total="2.7970129549109775">
        <stand>1.2639097023259187e-07 5.7119181038451445e-06 0.241030918510376 1.3746233542763923e-05 1.2171656322268807e-20 2.0423505693910395 1.1964041289352398 0.024103091851037588</stand>
        <channel-parameters>0.02116464750429864 0.24245998928310325 0.00449791188967319 0.03207298350239662 0.005555858328171544 1.245195142501746 0.7267135554763738</channel-parameters>
      </budget-entry>
      <budget-entry position="D090" channel="G4" sigma-stand="2.379623308057152" sigma-channel="2.1149881497672545" sigma-noise="0.1509502624367672" total="3.1872508441656273">
        <stand>1.7005473076539593e-09 5.705742404091697e-06 0.24076928004038972 1.3731371177870467e-05 8.181419933600494e-21 2.0427471006487044 1.1963451952282795 0.024076928004038975</stand>
        <channel-parameters>0.020902408892138086 0.252709187969668 0.004764998099912962 0.005113271787461251 0.03160190300415333 1.1976049832244993 1.7244044776099459</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G1" sigma-stand="5.6500334286537" sigma-channel="5.664015887552691" sigma-noise="0.15431965374431444" total="8.00173532896992">
        <stand>1.2285531305778524e-07 3.3262566515616706e-05 4.213680830215911 8.004929329214035e-05 2.041048972908755e-20 1.0516882633188704 3.5894529296076545 0.4213680830215911</stand>
        <channel-parameters>0.021290989038818188 4.320879859035494 0.026682231164563013 0.010791446859994624 0.016494608852593573 3.6164340860070734 0.57525989315803</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G2" sigma-stand="5.650489992299505" sigma-channel="5.641210987097151" sigma-noise="0.15327852055759145" total="7.9859121494596215">
        <stand>1.7545034667492327e-07 3.3264920070236035e-05 4.213976525114198 8.005495732843514e-05 1.8085244063748462e-20 1.0506925468499562 3.5901125583747047 0.4213976525114197</stand>
        <channel-parameters>0.021686662633981182 4.255760262840037 0.027009124156483565 0.01745299064018389 0.010664033894971814 3.7003939530683807 0.1312724100760187</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G3" sigma-stand="7.139714188305565" sigma-channel="4.387154755738817" sigma-noise="0.15194676898253962" total="8.381272776977118">
        <stand>1.2639097023259187e-07 5.711918103845142e-06 0.7237531499010883 1.3746233542763938e-05 3.4448083930949455e-21 6.12846323725977 3.59004181477236 0.07237531499010881</stand>
        <channel-parameters>0.02116464750429864 0.727560899451073 0.004497911889673191 0.03207298350239661 0.005555858328171545 3.7364486806904593 2.180643374697094</channel-parameters>
      </budget-entry>
      <budget-entry position="D091" channel="G4" sigma-stand="7.140561821429817" sigma-channel="6.345488687687111" sigma-noise="0.1509502624367672" total="9.553828331771298">
        <stand>1.7005473076539593e-09 5.705742404091698e-06 0.7229683623059873 1.3731371177870476e-05 2.4544259800801485e-20 6.129648111681383 3.58986449145041 0.07229683623059872</stand>
        <channel-parameters>0.02090240889213809 0.7582955965629806 0.004764998099912962 0.00511327178746125 0.03160190300415333 3.5936447283021327 5.1744031152219225</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G1" sigma-stand="5.649790895939301" sigma-channel="5.66336614738193" sigma-noise="0.15431965374431444" total="8.001104163968996">
        <stand>1.2285531305778524e-07 3.3262566515616706e-05 4.213737493058591 8.004929329214035e-05 2.041048972908755e-20 1.0515677974433817 3.589039262907638 0.42137374930585897</stand>
        <channel-parameters>0.021290989038818188 4.320385840683442 0.026682231164563013 0.010791446859994624 0.016494608852593573 3.6160173098622073 0.5751933123653772</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G2" sigma-stand="5.65024830942148" sigma-channel="5.6405605600058815" sigma-noise="0.15327852055759145" total="7.985281691592256">
        <stand>1.7545034667492327e-07 3.3264920070236035e-05 4.214033134260969 8.005495732843514e-05 2.3596937492700374e-20 1.0505703868917764 3.5897007958289717 0.4214033134260969</stand>
        <channel-parameters>0.021686662633981182 4.255267577455525 0.027009124156483565 0.01745299064018389 0.010664033894971814 3.6999695419643954 0.13125749982509552</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G3" sigma-stand="7.138866055287322" sigma-channel="4.386647209547206" sigma-noise="0.15194676898253962" total="8.380284608351085">
        <stand>1.2639097023259187e-07 5.711918103845144e-06 0.7234229607629766 1.3746233542763928e-05 3.4448083930949455e-21 6.127757472716442 3.589627100789039 0.07234229607629766</stand>
        <channel-parameters>0.02116464750429864 0.7274704336501913 0.004497911889673191 0.03207298350239661 0.005555858328171545 3.736017054097848 2.1803920205631084</channel-parameters>
      </budget-entry>
      <budget-entry position="D092" channel="G4" sigma-stand="7.139715869283722" sigma-channel="6.344758622225219" sigma-noise="0.1509502624367672" total="9.552711167523741">
        <stand>1.7005473076539593e-09 5.705742404091698e-06 0.7226381092620042 1.3731371177870474e-05 1.352087294289766e-20 6.128944706813748 3.5894500385676236 0.0722638109262004</stand>
        <channel-parameters>0.02090240889213809 0.7582115802359924 0.004764998099912962 0.00511327178746125 0.03160190300415333 3.5932298389878157 5.1738082740258795</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G1" sigma-stand="11.299945587977218" sigma-channel="11.327501154299448" sigma-noise="0.15431965374431444" total="16.000777082611734">
        <stand>1.2285531305778522e-07 3.32625665156167e-05 8.427389994960278 8.004929329214035e-05 1.8774205742367453e-20 2.1033162936999967 7.178699025865302 0.8427389994960275</stand>
        <channel-parameters>0.02129098903881819 8.641512708894963 0.026682231164563013 0.010791446859994624 0.01649460885259357 7.232659783941713 1.1504864959197338</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G2" sigma-stand="11.300859140210123" sigma-channel="11.281881621375971" sigma-noise="0.15327852055759145" total="15.969150401022464">
        <stand>1.7545034667492327e-07 3.3264920070236035e-05 8.427981357905953 8.005495732843516e-05 1.9635407840641187e-20 2.1013240137208222 7.180019235476543 0.8427981357905951</stand>
        <channel-parameters>0.021686662633981182 8.511274182987819 0.02700912415648356 0.017452990640183887 0.010664033894971814 7.400575700584769 0.26253736502657593</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G3" sigma-stand="14.279004306626366" sigma-channel="8.773794558122589" sigma-noise="0.15194676898253962" total="16.759848530264232">
        <stand>1.2639097023259187e-07 5.7119181038451445e-06 1.4473411871271515 1.3746233542763926e-05 6.889616786189891e-21 12.256573592247879 7.17987627255306 0.14473411871271516</stand>
        <channel-parameters>0.021164647504298636 1.4550765660017053 0.00449791188967319 0.0320729835023966 0.005555858328171543 7.472681548084615 4.361161072327195</channel-parameters>
      </budget-entry>
      <budget-entry position="D093" channel="G4" sigma-stand="14.280700663307924" sigma-channel="12.690436883970815" sigma-noise="0.1509502624367672" total="19.105192637677852">
        <stand>1.7005473076539591e-09 5.705742404091696e-06 1.4457715799805095 1.3731371177870483e-05 1.6018359027891494e-20 12.25894452092895 7.179521756459427 0.14457715799805096</stand>
        <channel-parameters>0.02090240889213809 1.5165491849624666 0.004764998099912962 0.00511327178746125 0.03160190300415333 7.187082011947108 10.348508809845825</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G1" sigma-stand="11.299703050581781" sigma-channel="11.326851402326243" sigma-noise="0.15431965374431444" total="16.00014582049923">
        <stand>1.2285531305778522e-07 3.326256651561669e-05 8.427446651588728 8.004929329214039e-05 1.8774205742367453e-20 2.103195827824508 7.178285359165286 0.8427446651588724</stand>
        <channel-parameters>0.02129098903881819 8.641018690542909 0.026682231164563013 0.010791446859994624 0.01649460885259357 7.232243007796846 1.1504199151270806</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G2" sigma-stand="11.300617452655546" sigma-channel="11.281231181880699" sigma-noise="0.15327852055759145" total="15.968519846722327">
        <stand>1.7545034667492327e-07 3.3264920070236035e-05 8.428037960844382 8.005495732843514e-05 2.1013331197879165e-20 2.101201853762642 7.179607472930809 0.8428037960844383</stand>
        <channel-parameters>0.021686662633981182 8.510781497603304 0.02700912415648356 0.017452990640183887 0.010664033894971814 7.4001512894807835 0.26252245477565256</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G3" sigma-stand="14.278156177314912" sigma-channel="8.773286996821355" sigma-noise="0.15194676898253962" total="16.758860234902457">
        <stand>1.2639097023259187e-07 5.711918103845142e-06 1.447011034200978 1.3746233542763931e-05 2.8936390501997545e-20 12.255867827704549 7.179461558569739 0.14470110342009782</stand>
        <channel-parameters>0.021164647504298636 1.4549861002008235 0.00449791188967319 0.0320729835023966 0.005555858328171543 7.472249921492002 4.360909718193209</channel-parameters>
      </budget-entry>
      <budget-entry position="D094" channel="G4" sigma-stand="14.279854714864875" sigma-channel="12.689706808414417" sigma-noise="0.1509502624367672" total="19.10407536477224">
        <stand>1.7005473076539591e-09 5.705742404091695e-06 1.4454413631554734 1.3731371177870472e-05 1.6018359027891494e-20 12.258241116061313 7.1791073035766395 0.14454413631554733</stand>
        <channel-parameters>0.02090240889213809 1.5164651686354793 0.004764998099912962 0.00511327178746125 0.03160190300415333 7.186667122632789 10.347913968649781</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G1" sigma-stand="18.833161804489155" sigma-channel="18.87887884905103" sigma-noise="0.15431965374431444" total="26.666905795512672">
        <stand>1.2285531305778527e-07 3.32625665156167e-05 14.045668884508837 8.004929329214036e-05 2.0094715626387183e-21 3.5054870008748322 11.964360487542166 1.4045668884508835</stand>
        <channel-parameters>0.02129098903881819 14.402356508707589 0.026682231164563017 0.010791446859994624 0.01649460885259357 12.054294047854567 1.9174552996020051</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G2" sigma-stand="18.83468467482799" sigma-channel="18.802842726731097" sigma-noise="0.15327852055759145" total="26.61420176731305">
        <stand>1.754503466749233e-07 3.326492007023604e-05 14.046654471514644 8.005495732843514e-05 2.8706736609124542e-22 3.5021659695486447 11.966561471612334 1.4046654471514646</stand>
        <channel-parameters>0.021686662633981182 14.185292743184862 0.027009124156483558 0.01745299064018389 0.010664033894971812 12.334151363939956 0.4375573049606522</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G3" sigma-stand="23.798057796302995" sigma-channel="14.62272887626041" sigma-noise="0.15194676898253962" total="27.931968109773468">
        <stand>1.263909702325919e-07 5.7119181038451445e-06 2.412125217982169 1.3746233542763926e-05 2.870673660912454e-21 20.42738739889869 11.966322216260659 0.24121252179821684</stand>
        <channel-parameters>0.02116464750429864 2.425097454735881 0.004497911889673191 0.0320729835023966 0.005555858328171543 12.45432537127682 7.268518002500664</channel-parameters>
      </budget-entry>
      <budget-entry position="D095" channel="G4" sigma-stand="23.80088578439776" sigma-channel="21.150422394885858" sigma-noise="0.1509502624367672" total="31.840937762348744">
        <stand>1.7005473076539591e-09 5.705742404091698e-06 2.409509184763172 1.3731371177870459e-05 6.315482054007399e-21 20.431339733259037 11.96573144313812 0.2409509184763172</stand>
        <channel-parameters>0.02090240889213809 2.5275539694951146 0.004764998099912962 0.00511327178746125 0.031601903004153324 11.97833172347374 17.247316402677694</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G1" sigma-stand="18.832919255997354" sigma-channel="18.87822909455989" sigma-noise="0.15431965374431444" total="26.666274505546053">
        <stand>1.2285531305778527e-07 3.3262566515616706e-05 14.04572552640617 8.004929329214035e-05 1.7224041965474727e-21 3.5053665349993417 11.96394682084215 1.4045725526406168</stand>
        <channel-parameters>0.02129098903881819 14.401862490355539 0.026682231164563017 0.010791446859994624 0.01649460885259357 12.0538772717097 1.9173887188093528</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G2" sigma-stand="18.834442976187674" sigma-channel="18.802192284589545" sigma-noise="0.15327852055759145" total="26.613571185295825">
        <stand>1.754503466749233e-07 3.3264920070236035e-05 14.046711059735918 8.005495732843516e-05 1.7224041965474727e-21 3.502043809590465 11.966149709066597 1.4046711059735915</stand>
        <channel-parameters>0.021686662633981182 14.184800057800347 0.027009124156483558 0.01745299064018389 0.010664033894971812 12.33372695283597 0.43754239470972917</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G3" sigma-stand="23.797209675778877" sigma-channel="14.62222131173562" sigma-noise="0.15194676898253962" total="27.930979794181287">
        <stand>1.263909702325919e-07 5.7119181038451445e-06 2.4117951508980466 1.3746233542763923e-05 8.612020982737364e-22 20.426681634355365 11.965907502277336 0.2411795150898045</stand>
        <channel-parameters>0.02116464750429864 2.4250069889350003 0.004497911889673191 0.0320729835023966 0.005555858328171543 12.45389374468421 7.268266648366679</channel-parameters>
      </budget-entry>
      <budget-entry position="D096" channel="G4" sigma-stand="23.80003984473316" sigma-channel="21.149692317175916" sigma-noise="0.1509502624367672" total="31.839820472229828">
        <stand>1.7005473076539591e-09 5.705742404091698e-06 2.409179053796801 1.3731371177870459e-05 3.1577410270036996e-21 20.430636328391397 11.965316990255332 0.24091790537968008</stand>
        <channel-parameters>0.02090240889213809 2.527469953168127 0.004764998099912962 0.00511327178746125 0.031601903004153324 11.977916834159426 17.246721561481653</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G1" sigma-stand="2.3802142223409413" sigma-channel="1.6635320249306158" sigma-noise="0.15431965374431444" total="2.908018758147136">
        <stand>8.085697649647841e-08 5.706297830425e-06 0.24112380662727595 1.3732707860216843e-05 4.99497216998767e-21 2.0432310100431605 1.1966221987692232 0.024112380662727594</stand>
        <channel-parameters>0.021290989038818188 0.24711810730975992 0.0045774206188737765 0.03395009033826631 0.005246061143687807 1.2056169540506463 1.1185279658237277</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G2" sigma-stand="2.38037027101255" sigma-channel="1.2836740874666204" sigma-noise="0.15327852055759145" total="2.7087776015793446">
        <stand>1.380342742384656e-07 5.712181805534714e-06 0.24137144281050385 1.3746868164084573e-05 2.325245665339088e-21 2.0432548589259687 1.1968414403068128 0.024137144281050384</stand>
        <channel-parameters>0.02168666263398119 0.24362174910471676 0.004637949745988938 0.005549795168494427 0.03355834819732651 1.233606121390789 0.25501913377117674</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G3" sigma-stand="1.8834534584254226" sigma-channel="1.8877453232476098" sigma-noise="0.15194676898253962" total="2.6709674569530306">
        <stand>5.9129925291635475e-08 3.326176809723138e-05 1.4045077046687693 8.00473718280385e-05 8.525900772909989e-21 0.35021888637987725 1.1968188429185593 0.14045077046687687</stand>
        <channel-parameters>0.02116464750429864 1.4124032107917734 0.026192340204488598 0.010191727261210431 0.017475897743171882 1.245626769094356 0.12478088158048005</channel-parameters>
      </budget-entry>
      <budget-entry position="D097" channel="G4" sigma-stand="1.883633896603264" sigma-channel="1.9226342000480727" sigma-noise="0.1509502624367672" total="2.695808766466386">
        <stand>1.4728678632131478e-07 3.326577861958984e-05 1.4046761894166546 8.005702350300396e-05 1.5501637768927253e-20 0.35070877446234394 1.1967596481110658 0.14046761894166548</stand>
        <channel-parameters>0.020902408892138086 1.473852442956921 0.027781024919877068 0.016078465891261096 0.010045507402713323 1.198019872538818 0.29573891062725405</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G1" sigma-stand="2.3793655599084045" sigma-channel="1.6629563197265402" sigma-noise="0.15431965374431444" total="2.9069947960958644">
        <stand>8.085697649647841e-08 5.706297830425002e-06 0.2407935786253066 1.373270786021685e-05 4.99497216998767e-21 2.042523990625241 1.196208532069207 0.024079357862530657</stand>
        <channel-parameters>0.021290989038818188 0.2470273228219509 0.0045774206188737765 0.03395009033826631 0.005246061143687807 1.2052001779057793 1.1181410311264246</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G2" sigma-stand="2.379525462677963" sigma-channel="1.2832339363552947" sigma-noise="0.15327852055759145" total="2.707826631786275">
        <stand>1.380342742384656e-07 5.712181805534716e-06 0.2410412106783285 1.3746868164084574e-05 2.325245665339088e-21 2.0425512428298926 1.1964296777610806 0.024104121067832846</stand>
        <channel-parameters>0.02168666263398119 0.24354349156609678 0.004637949745988938 0.005549795168494427 0.03355834819732651 1.2331817102868046 0.25493133912804583</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G3" sigma-stand="1.8832104116306865" sigma-channel="1.8870963548121444" sigma-noise="0.15194676898253962" total="2.6703374182720307">
        <stand>5.9129925291635475e-08 3.3261768097231386e-05 1.4045643073682936 8.00473718280385e-05 2.3223749916781756e-20 0.35009956406527565 1.1964041289352394 0.1404564307368293</stand>
        <channel-parameters>0.02116464750429864 1.4119203582757343 0.026192340204488598 0.010191727261210431 0.017475897743171882 1.2451951425017456 0.12473713170502793</channel-parameters>
      </budget-entry>
      <budget-entry position="D098" channel="G4" sigma-stand="1.8833908966675048" sigma-channel="1.921968305637518" sigma-noise="0.1509502624367672" total="2.6951640802101284">
        <stand>1.4728678632131478e-07 3.326577861958984e-05 1.4047328712237777 8.005702350300396e-05 8.15271319699137e-21 0.35058843691273006 1.19634519522828 0.14047328712237778</stand>
        <channel-parameters>0.020902408892138086 1.4733417137133082 0.027781024919877068 0.016078465891261096 0.010045507402713323 1.1976049832244993 0.29563582552837536</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G1" sigma-stand="7.139793995386623" sigma-channel="4.988694035332934" sigma-noise="0.15431965374431444" total="8.711345535005314">
        <stand>8.085697649647841e-08 5.706297830425002e-06 0.7230411865148223 1.3732707860216848e-05 3.961529652059187e-21 6.128986010711563 3.5894529296076527 0.07230411865148219</stand>
        <channel-parameters>0.021290989038818188 0.741263537441471 0.0045774206188737765 0.03395009033826631 0.005246061143687807 3.6164340860070716 3.3551969627738796</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G2" sigma-stand="7.140265995477189" sigma-channel="3.8488689658565787" sigma-noise="0.15327852055759145" total="8.11299482973865">
        <stand>1.3803427423846565e-07 5.712181805534712e-06 0.723784090934233 1.3746868164084573e-05 1.799912385392109e-20 6.129060960681829 3.5901125583747056 0.07237840909342327</stand>
        <channel-parameters>0.021686662633981182 0.7307869897755305 0.004637949745988938 0.005549795168494427 0.03355834819732652 3.7003939530683825 0.7649696066703993</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G3" sigma-stand="5.650117300777354" sigma-channel="5.6614967519732815" sigma-noise="0.15194676898253962" total="7.999966175287982">
        <stand>5.9129925291635455e-08 3.3261768097231386e-05 4.213579717625426 8.00473718280385e-05 2.0066008889778054e-20 1.0505373368250304 3.5900418147723587 0.4213579717625425</stand>
        <channel-parameters>0.02116464750429864 4.23672677985928 0.026192340204488605 0.010191727261210435 0.01747589774317188 3.7364486806904584 0.3742988948659878</channel-parameters>
      </budget-entry>
      <budget-entry position="D099" channel="G4" sigma-stand="5.650658662161887" sigma-channel="5.766148993649438" sigma-noise="0.1509502624367672" total="8.074726219195256">
        <stand>1.472867863213148e-07 3.326577861958983e-05 4.214085250977966 8.005702350300397e-05 1.3434752733070287e-20 1.0520059858374182 3.589864491450411 0.42140852509779664</stand>
        <channel-parameters>0.02090240889213809 4.42104659962715 0.027781024919877065 0.016078465891261093 0.010045507402713325 3.593644728302135 0.8871136467828835</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G1" sigma-stand="7.138945334050364" sigma-channel="4.988118177049582" sigma-noise="0.15431965374431444" total="8.710320199987121">
        <stand>8.085697649647841e-08 5.706297830425001e-06 0.7227109692429251 1.3732707860216851e-05 1.498491650996301e-20 6.128278991293643 3.589039262907637 0.07227109692429248</stand>
        <channel-parameters>0.021290989038818188 0.7411727529536619 0.0045774206188737765 0.03395009033826631 0.005246061143687807 3.6160173098622055 3.354810028076577</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G2" sigma-stand="7.139421188239951" sigma-channel="3.848428618809996" sigma-noise="0.15327852055759145" total="8.112042408791371">
        <stand>1.3803427423846565e-07 5.712181805534713e-06 0.7234538695322641 1.3746868164084576e-05 1.799912385392109e-20 6.128357344585753 3.5897007958289735 0.0723453869532264</stand>
        <channel-parameters>0.021686662633981182 0.7307087322369101 0.004637949745988938 0.005549795168494427 0.03355834819732652 3.699969541964397 0.7648818120272686</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G3" sigma-stand="5.649874252596067" sigma-channel="5.660847658549928" sigma-noise="0.15194676898253962" total="7.999335166378666">
        <stand>5.9129925291635455e-08 3.3261768097231386e-05 4.213636318485763 8.00473718280385e-05 2.0066008889778054e-20 1.0504180145104285 3.589627100789039 0.42136363184857617</stand>
        <channel-parameters>0.02116464750429864 4.236243927343242 0.026192340204488605 0.010191727261210435 0.01747589774317188 3.736017054097847 0.3742551449905359</channel-parameters>
      </budget-entry>
      <budget-entry position="D100" channel="G4" sigma-stand="5.650415660837606" sigma-channel="5.7654829736117" sigma-noise="0.1509502624367672" total="8.074080569388382">
        <stand>1.472867863213148e-07 3.326577861958983e-05 4.214141930943331 8.005702350300397e-05 2.7213986305450064e-20 1.0518856482878043 3.5894500385676262 0.4214141930943332</stand>
        <channel-parameters>0.02090240889213809 4.420535870383537 0.027781024919877065 0.016078465891261093 0.010045507402713325 3.5932298389878174 0.8870105616840045</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G1" sigma-stand="14.279163656630498" sigma-channel="9.976851410520696" sigma-noise="0.15431965374431444" total="17.41998545797263">
        <stand>8.085697649647842e-08 5.7062978304249995e-06 1.4459172462861842 1.3732707860216851e-05 1.8946446162022197e-20 12.257618511714167 7.178699025865299 0.14459172462861838</stand>
        <channel-parameters>0.02129098903881819 1.482481682639038 0.004577420618873777 0.03395009033826631 0.005246061143687807 7.2326597839417115 6.7102004581991075</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G2" sigma-stand="14.280109583855273" sigma-channel="7.697196456047305" sigma-noise="0.15327852055759145" total="16.22318887625878">
        <stand>1.3803427423846565e-07 5.712181805534714e-06 1.447403053059743 1.3746868164084578e-05 1.395147399203453e-20 12.257770113315622 7.1800192354765455 0.1447403053059743</stand>
        <channel-parameters>0.021686662633981182 1.4615348507817503 0.004637949745988938 0.005549795168494428 0.03355834819732652 7.400575700584771 1.529895316019233</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G3" sigma-stand="11.300113074477409" sigma-channel="11.322464508101278" sigma-noise="0.15194676898253962" total="15.997307456375045">
        <stand>5.912992529163546e-08 3.3261768097231386e-05 8.427187738784736 8.00473718280385e-05 1.8085244063748462e-20 2.101015012492759 7.179876272553057 0.8427187738784735</stand>
        <channel-parameters>0.021164647504298636 8.473212133460544 0.026192340204488598 0.010191727261210433 0.01747589774317188 7.472681548084611 0.7485759147942499</channel-parameters>
      </budget-entry>
      <budget-entry position="D101" channel="G4" sigma-stand="11.301195820676627" sigma-channel="11.531761004339895" sigma-noise="0.1509502624367672" total="16.14686733766717">
        <stand>1.472867863213148e-07 3.326577861958983e-05 8.428198845046671 8.005702350300396e-05 1.5846118608236747e-20 2.1039518029000304 7.1795217564594305 0.8428198845046668</stand>
        <channel-parameters>0.02090240889213809 8.841837834632496 0.02778102491987707 0.016078465891261093 0.010045507402713325 7.187082011947112 1.7741757510163272</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G1" sigma-stand="14.278314998997656" sigma-channel="9.976275537879902" sigma-noise="0.15431965374431444" total="17.41895999690665">
        <stand>8.085697649647842e-08 5.7062978304249995e-06 1.445587065229311 1.3732707860216848e-05 1.8946446162022197e-20 12.256911492296243 7.178285359165283 0.14455870652293104</stand>
        <channel-parameters>0.02129098903881819 1.482390898151228 0.004577420618873777 0.03395009033826631 0.005246061143687807 7.2322430077968445 6.709813523501804</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G2" sigma-stand="14.27926478032506" sigma-channel="7.696756090618375" sigma-noise="0.15327852055759145" total="16.222236322097118">
        <stand>1.3803427423846565e-07 5.712181805534712e-06 1.4470728678732507 1.3746868164084576e-05 2.9280871341307034e-21 12.257066497219544 7.179607472930812 0.14470728678732508</stand>
        <channel-parameters>0.021686662633981182 1.4614565932431305 0.004637949745988938 0.005549795168494428 0.03355834819732652 7.400151289480786 1.5298075213761022</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G3" sigma-stand="11.299870021620384" sigma-channel="11.321815402956604" sigma-noise="0.15194676898253962" total="15.996676353066118">
        <stand>5.912992529163546e-08 3.3261768097231386e-05 8.427244333437642 8.004737182803847e-05 1.8085244063748462e-20 2.100895690178158 7.179461558569736 0.8427244333437638</stand>
        <channel-parameters>0.021164647504298636 8.472729280944503 0.026192340204488598 0.010191727261210433 0.01747589774317188 7.472249921492 0.7485321649187976</channel-parameters>
      </budget-entry>
      <budget-entry position="D102" channel="G4" sigma-stand="11.300952814669959" sigma-channel="11.531094972520961" sigma-noise="0.1509502624367672" total="16.14622159411993">
        <stand>1.472867863213148e-07 3.326577861958983e-05 8.428255518795927 8.005702350300396e-05 2.135781203718866e-20 2.103831465350415 7.179107303576642 0.8428255518795926</stand>
        <channel-parameters>0.02090240889213809 8.841327105388881 0.02778102491987707 0.016078465891261093 0.010045507402713325 7.186667122632792 1.7740726659174488</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G1" sigma-stand="23.79832320353985" sigma-channel="16.627805286605746" sigma-noise="0.15431965374431444" total="29.03218749086863">
        <stand>8.085697649647841e-08 5.706297830425002e-06 2.409751973866667 1.373270786021684e-05 2.8706736609124542e-22 20.42912851305097 11.964360487542164 0.2409751973866667</stand>
        <channel-parameters>0.02129098903881819 2.4707725429024583 0.0045774206188737765 0.03395009033826631 0.005246061143687805 12.054294047854562 11.183538452099413</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G2" sigma-stand="23.799901033609633" sigma-channel="12.828399726640736" sigma-noise="0.15327852055759145" total="27.03750400944868">
        <stand>1.3803427423846565e-07 5.712181805534716e-06 2.412228317112188 1.374686816408456e-05 2.870673660912454e-21 20.429382316827343 11.966561471612334 0.24122283171121875</stand>
        <channel-parameters>0.021686662633981182 2.435865332123377 0.004637949745988938 0.005549795168494428 0.03355834819732651 12.33415136393996 2.5497962618176784</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G3" sigma-stand="18.833440776825412" sigma-channel="18.870485117132308" sigma-noise="0.15194676898253962" total="26.661147534768762">
        <stand>5.912992529163546e-08 3.3261768097231386e-05 14.045331770216363 8.004737182803847e-05 8.612020982737364e-22 3.5016519133830655 11.966322216260657 1.404533177021636</stand>
        <channel-parameters>0.02116464750429864 14.121859271595559 0.026192340204488598 0.010191727261210435 0.017475897743171882 12.454325371276818 1.247611941365266</channel-parameters>
      </budget-entry>
      <budget-entry position="D103" channel="G4" sigma-stand="18.835245369448174" sigma-channel="19.219307137965657" sigma-noise="0.1509502624367672" total="26.910425878690702">
        <stand>1.4728678632131478e-07 3.326577861958984e-05 14.047016973695321 8.005702350300396e-05 2.0094715626387183e-21 3.5065462256501774 11.965731443138123 1.4047016973695319</stand>
        <channel-parameters>0.02090240889213809 14.736226147972955 0.027781024919877068 0.016078465891261096 0.010045507402713325 11.978331723473746 2.956925223327586</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G1" sigma-stand="23.79747455468634" sigma-channel="16.627229410901894" sigma-noise="0.15431965374431444" total="29.031162009455226">
        <stand>8.085697649647841e-08 5.706297830425002e-06 2.4094218786591584 1.373270786021684e-05 8.612020982737364e-22 20.42842149363305 11.963946820842146 0.24094218786591587</stand>
        <channel-parameters>0.02129098903881819 2.470681758414649 0.0045774206188737765 0.03395009033826631 0.005246061143687805 12.0538772717097 11.18315151740211</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G2" sigma-stand="23.799056238867298" sigma-channel="12.82795935728994" sigma-noise="0.15327852055759145" total="27.03655143389991">
        <stand>1.3803427423846565e-07 5.712181805534716e-06 2.4118982177761352 1.374686816408456e-05 3.73187575918619e-21 20.428678700731265 11.9661497090666 0.24118982177761344</stand>
        <channel-parameters>0.021686662633981182 2.4357870745847583 0.004637949745988938 0.005549795168494428 0.03355834819732651 12.333726952835974 2.5497084671745482</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G3" sigma-stand="18.833197712884587" sigma-channel="18.869836009487006" sigma-noise="0.15194676898253962" total="26.66051640419101">
        <stand>5.912992529163546e-08 3.3261768097231386e-05 14.045388350154266 8.004737182803847e-05 3.1577410270036996e-21 3.501532591068464 11.965907502277336 1.4045388350154266</stand>
        <channel-parameters>0.02116464750429864 14.12137641907952 0.026192340204488598 0.010191727261210435 0.017475897743171882 12.453893744684205 1.2475681914898142</channel-parameters>
      </budget-entry>
      <budget-entry position="D104" channel="G4" sigma-stand="18.83500235234195" sigma-channel="19.218641103633328" sigma-noise="0.1509502624367672" total="26.909780108070763">
        <stand>1.4728678632131478e-07 3.326577861958984e-05 14.04707363270901 8.005702350300396e-05 2.2965389287299634e-21 3.5064258881005643 11.965316990255335 1.4047073632709008</stand>
        <channel-parameters>0.02090240889213809 14.735715418729344 0.027781024919877068 0.016078465891261096 0.010045507402713325 11.977916834159428 2.9568221382287074</channel-parameters>
      </budget-entry>
    </entries>
    <parameters>
      <parameter-errors channel="G1" parameter="mu" unit="rad/s" sigma-noise="4.258272200394539e-08" sigma-stand="3.1958714965658687e-10" bound="8.269279701868752e-12" sigma-canonical="6.29934081707984e-08"/>
      <parameter-errors channel="G1" parameter="beta" unit="1" sigma-noise="1.1209356336471845e-07" sigma-stand="1.0253142240788253e-05" bound="9.142598287861358e-06" sigma-canonical="1.0619015926846826e-05"/>
      <parameter-errors channel="G1" parameter="alpha_x" unit="rad" sigma-noise="1.4265307188823908e-07" sigma-stand="1.4653043306750427e-05" bound="1.8801464579910607e-09" sigma-canonical="8.907672189254033e-06"/>
      <parameter-errors channel="G1" parameter="alpha_z" unit="rad" sigma-noise="1.0582003281411689e-07" sigma-stand="7.961554055750485e-06" bound="8.620136496215574e-06" sigma-canonical="2.426482925214482e-06"/>
      <parameter-errors channel="G1" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.755471248455261e-09" sigma-stand="6.042000704358386e-11" bound="2.108550050150997e-13" sigma-canonical="1.1116050895470231e-08"/>
      <parameter-errors channel="G1" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="7.0787982713002576e-09" sigma-stand="2.2082783798634536e-11" bound="1.9307208156537664e-13" sigma-canonical="1.111589789645847e-08"/>
      <parameter-errors channel="G1" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.64530440879528e-09" sigma-stand="3.657081625959305e-11" bound="1.668595307486938e-13" sigma-canonical="1.111589801539248e-08"/>
      <parameter-errors channel="G2" parameter="mu" unit="rad/s" sigma-noise="4.3369609317628496e-08" sigma-stand="3.985180548610979e-10" bound="8.591342382487539e-12" sigma-canonical="6.256430421193326e-08"/>
      <parameter-errors channel="G2" parameter="beta" unit="1" sigma-noise="1.055149314835676e-07" sigma-stand="1.0097948484103397e-05" bound="9.634836073714394e-06" sigma-canonical="1.1158456478875667e-05"/>
      <parameter-errors channel="G2" parameter="alpha_x" unit="rad" sigma-noise="1.346668618751225e-07" sigma-stand="1.4990582044689264e-05" bound="2.2447669957709636e-09" sigma-canonical="8.906742280548829e-06"/>
      <parameter-errors channel="G2" parameter="alpha_z" unit="rad" sigma-noise="1.2448088490493937e-07" sigma-stand="1.8109614911340945e-06" bound="9.083258302223465e-06" sigma-canonical="5.421737217812756e-06"/>
      <parameter-errors channel="G2" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.837664153620955e-09" sigma-stand="7.019586242888774e-11" bound="3.957061588233442e-13" sigma-canonical="1.1040349187450812e-08"/>
      <parameter-errors channel="G2" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="7.029793892204497e-09" sigma-stand="1.0838234088988757e-11" bound="2.8332468302240276e-13" sigma-canonical="1.104019734275698e-08"/>
      <parameter-errors channel="G2" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.996614653632537e-09" sigma-stand="2.3056421485164653e-11" bound="3.027356246279446e-13" sigma-canonical="1.1040197223636123e-08"/>
      <parameter-errors channel="G3" parameter="mu" unit="rad/s" sigma-noise="4.232942869192023e-08" sigma-stand="2.9474839037212085e-10" bound="9.875289322547144e-12" sigma-canonical="6.204595863759087e-08"/>
      <parameter-errors channel="G3" parameter="beta" unit="1" sigma-noise="1.0448536382827559e-07" sigma-stand="1.0053753967418936e-05" bound="9.088446607675877e-06" sigma-canonical="1.0618940284266278e-05"/>
      <parameter-errors channel="G3" parameter="alpha_x" unit="rad" sigma-noise="1.4178679326777688e-07" sigma-stand="1.5136887546333256e-05" bound="1.5038224303167638e-09" sigma-canonical="8.907159082524864e-06"/>
      <parameter-errors channel="G3" parameter="alpha_z" unit="rad" sigma-noise="1.1208830342544272e-07" sigma-stand="5.173802961693846e-06" bound="8.568003100753222e-06" sigma-canonical="2.4258876898495622e-06"/>
      <parameter-errors channel="G3" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="6.6315691975039596e-09" sigma-stand="6.251979686428396e-11" bound="2.479381739263563e-13" sigma-canonical="1.0948865407730348e-08"/>
      <parameter-errors channel="G3" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.687358603073476e-09" sigma-stand="2.7655595070996726e-11" bound="1.8838939138422932e-13" sigma-canonical="1.0948711284754906e-08"/>
      <parameter-errors channel="G3" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="7.039028936577428e-09" sigma-stand="9.26154848527848e-12" bound="1.9330574916479987e-13" sigma-canonical="1.0948711093913004e-08"/>
      <parameter-errors channel="G4" parameter="mu" unit="rad/s" sigma-noise="4.180174295765792e-08" sigma-stand="2.1075087513343578e-10" bound="5.835247299466456e-12" sigma-canonical="6.161227555037578e-08"/>
      <parameter-errors channel="G4" parameter="beta" unit="1" sigma-noise="1.219200204982587e-07" sigma-stand="1.0489729969543215e-05" bound="9.286234270697563e-06" sigma-canonical="1.1158690183949855e-05"/>
      <parameter-errors channel="G4" parameter="alpha_x" unit="rad" sigma-noise="1.2981467516831838e-07" sigma-stand="1.4559147415261883e-05" bound="1.479015783704835e-09" sigma-canonical="8.907764400669738e-06"/>
      <parameter-errors channel="G4" parameter="alpha_z" unit="rad" sigma-noise="9.9367211871982e-08" sigma-stand="1.2277802352781662e-05" bound="8.755696588641729e-06" sigma-canonical="5.421196526226617e-06"/>
      <parameter-errors channel="G4" parameter="tau" unit="rad/s/(m/s^2)" sigma-noise="7.032902192779822e-09" sigma-stand="7.17920794893478e-11" bound="1.9364796735240141e-13" sigma-canonical="1.0872358920135053e-08"/>
      <parameter-errors channel="G4" parameter="rho" unit="rad/s/(m/s^2)" sigma-noise="6.477002630607759e-09" sigma-stand="1.6166709764600083e-11" bound="3.226778818066314e-13" sigma-canonical="1.0872203637069059e-08"/>
      <parameter-errors channel="G4" parameter="epsilon" unit="rad/s/(m/s^2)" sigma-noise="6.588460048782039e-09" sigma-stand="1.4728653849509686e-11" bound="2.082780268575679e-13" sigma-canonical="1.0872203761535944e-08"/>
    </parameters>
    <stand-requirements>
      <stand-requirement parameter="g" admissible="INF" current="2e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="earth_rate" admissible="1.956631079237302e-05" current="1e-10" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="rate" admissible="0.0033333318735517137" current="1e-05" limiting-channel="G4" limiting-parameter="beta"/>
      <stand-requirement parameter="latitude" admissible="0.394168587741632" current="4.84813681109536e-06" limiting-channel="G1" limiting-parameter="tau"/>
      <stand-requirement parameter="psi_i" admissible="INF" current="1.454441043328608e-05" limiting-channel="" limiting-parameter=""/>
      <stand-requirement parameter="psi_m" admissible="0.0034458915146248696" current="1.454441043328608e-05" limiting-channel="G4" limiting-parameter="alpha_z"/>
      <stand-requirement parameter="psi_o" admissible="0.0029088790601833783" current="1.454441043328608e-05" limiting-channel="G3" limiting-parameter="alpha_x"/>
      <stand-requirement parameter="chi" admissible="0.0033333170235121316" current="1e-06" limiting-channel="G4" limiting-parameter="beta"/>
    </stand-requirements>
  </budget>
</results>
