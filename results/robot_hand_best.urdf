<?xml version="1.0"?>
<robot name="faithful_hand-refined-195">
  <link name="palm">
    <visual>
      <origin xyz="-0.014746903407664451 0.008623838858994419 -0.01852" rpy="0.0 2.3965233741400254 2.6124321955365795" />
      <geometry>
        <cylinder radius="0.008334" length="0.05039175157824493" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.014746903407664451 0.008623838858994419 -0.01852" rpy="0.0 2.3965233741400254 2.6124321955365795" />
      <geometry>
        <cylinder radius="0.008334" length="0.05039175157824493" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.016899499999999998 0.01017805 -0.005555999999999999" rpy="0.0 1.8453187884467475 0.5420864312621622" />
      <geometry>
        <cylinder radius="0.008334" length="0.040990483678653995" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.016899499999999998 0.01017805 -0.005555999999999999" rpy="0.0 1.8453187884467475 0.5420864312621622" />
      <geometry>
        <cylinder radius="0.008334" length="0.040990483678653995" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.016806899999999996 0.0 -0.005555999999999999" rpy="0.0 1.890065496706238 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03540288257246858" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.016806899999999996 0.0 -0.005555999999999999" rpy="0.0 1.890065496706238 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03540288257246858" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.013380699999999995 -0.0083533 -0.005555999999999999" rpy="0.0 1.909451056542629 -0.5580812123593205" />
      <geometry>
        <cylinder radius="0.008334" length="0.033447863272860937" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.013380699999999995 -0.0083533 -0.005555999999999999" rpy="0.0 1.909451056542629 -0.5580812123593205" />
      <geometry>
        <cylinder radius="0.008334" length="0.033447863272860937" />
      </geometry>
    </collision>
    <visual>
      <origin xyz="0.009584099999999996 -0.0163011 -0.005555999999999999" rpy="0.0 1.8565699151123678 -1.039290245550967" />
      <geometry>
        <cylinder radius="0.008334" length="0.03941826835466012" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.009584099999999996 -0.0163011 -0.005555999999999999" rpy="0.0 1.8565699151123678 -1.039290245550967" />
      <geometry>
        <cylinder radius="0.008334" length="0.03941826835466012" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_l0">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_l1">
    <visual>
      <origin xyz="0.023589004672234532 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.047178009344469064" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.023589004672234532 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.047178009344469064" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_l2">
    <visual>
      <origin xyz="0.013612199999999998 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027224399999999996" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.013612199999999998 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027224399999999996" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l0">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l1">
    <visual>
      <origin xyz="0.021547713413366077 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.043095426826732154" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.021547713413366077 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.043095426826732154" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l2">
    <visual>
      <origin xyz="0.011793664834952576 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.023587329669905153" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.011793664834952576 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.023587329669905153" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l3">
    <visual>
      <origin xyz="0.006566502334508149 0.0 0.003241" rpy="0.0 1.112309433576926 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01464555002846953" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.006566502334508149 0.0 0.003241" rpy="0.0 1.112309433576926 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01464555002846953" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l0">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l1">
    <visual>
      <origin xyz="0.022098165775853384 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04419633155170677" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.022098165775853384 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04419633155170677" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l2">
    <visual>
      <origin xyz="0.013540626573408314 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027081253146816628" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.013540626573408314 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027081253146816628" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l3">
    <visual>
      <origin xyz="0.008448398490395175 0.0 0.003241" rpy="0.0 1.2044872776285978 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018097460380120906" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008448398490395175 0.0 0.003241" rpy="0.0 1.2044872776285978 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018097460380120906" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l0">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l1">
    <visual>
      <origin xyz="0.019683159357727624 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03936631871545525" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.019683159357727624 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03936631871545525" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l2">
    <visual>
      <origin xyz="0.016901711479308613 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03380342295861723" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.016901711479308613 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03380342295861723" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l3">
    <visual>
      <origin xyz="0.008141174145986009 0.0 0.003241" rpy="0.0 1.1919291044378042 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017525158769639837" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008141174145986009 0.0 0.003241" rpy="0.0 1.1919291044378042 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017525158769639837" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l0">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l1">
    <visual>
      <origin xyz="0.017472088569900547 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.034944177139801094" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.017472088569900547 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.034944177139801094" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l2">
    <visual>
      <origin xyz="0.011295288059265938 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.022590576118531876" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.011295288059265938 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.022590576118531876" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l3">
    <visual>
      <origin xyz="0.006911125822111529 0.0 0.003241" rpy="0.0 1.132292541165795 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01526666186552342" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.006911125822111529 0.0 0.003241" rpy="0.0 1.132292541165795 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01526666186552342" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_base">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_l3">
    <visual>
      <origin xyz="0.008229824999999998 0.0 0.003241" rpy="0.0 1.1956361927921197 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01769000853935633" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008229824999999998 0.0 0.003241" rpy="0.0 1.1956361927921197 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01769000853935633" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_base">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_base">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_base">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_base">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_tip">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_tip">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_tip">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_tip">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_tip">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <joint name="thumb_j0" type="revolute">
    <parent link="thumb_base" />
    <child link="thumb_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="-0.3534611709418112 4.328650916167645e-17 0.9354491972504139" />
    <limit lower="-0.19198837062935176" upper="0.37139131419631927" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_l0" />
    <child link="thumb_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9986641973425706 0.0516703101027977" />
    <limit lower="-0.01516163578599084" upper="0.6361794355874532" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.1561316265335184" offset="0.2068021914252416" />
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_l1" />
    <child link="thumb_l2" />
    <origin xyz="0.047178009344469064 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9881464721634583 0.15351400441299062" />
    <limit lower="0.06431752559499769" upper="0.7586085454169557" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.2323678657969277" offset="0.3009178241653215" />
  </joint>
  <joint name="index_j0" type="revolute">
    <parent link="index_base" />
    <child link="index_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.06642175703323726" upper="0.214606661382292" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="index_j1" type="revolute">
    <parent link="index_l0" />
    <child link="index_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9925519387083866 -0.12182220227127377" />
    <limit lower="0.15192146654724428" upper="1.34726711333482" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.2534689321708905" offset="0.4344443465083223" />
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_l1" />
    <child link="index_l2" />
    <origin xyz="0.043095426826732154 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9999344691036895 -0.011448034692587471" />
    <limit lower="0.0582342125077338" upper="1.0404211745944427" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="3.4949738094972482" offset="0.29037651371968765" />
  </joint>
  <joint name="index_j3" type="revolute">
    <parent link="index_l2" />
    <child link="index_l3" />
    <origin xyz="0.023587329669905153 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9865076250059913 0.16371531939631845" />
    <limit lower="0.04687637330942798" upper="1.0360654395524171" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="3.5198898097927303" offset="0.2806736390392484" />
  </joint>
  <joint name="middle_j0" type="revolute">
    <parent link="middle_base" />
    <child link="middle_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.07142720520147629" upper="0.20901049984852504" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_l0" />
    <child link="middle_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9891884220282556 -0.14665014737547857" />
    <limit lower="-0.042570204476895454" upper="1.2642621549164077" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.659973804736058" offset="0.2902787007074912" />
  </joint>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_l1" />
    <child link="middle_l2" />
    <origin xyz="0.04419633155170677 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.998800207608364 0.04897086155551234" />
    <limit lower="-0.04158070463721222" upper="1.2163253786886692" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.485509832216035" offset="0.278806726581722" />
  </joint>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_l2" />
    <child link="middle_l3" />
    <origin xyz="0.027081253146816628 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9986178450577587 0.05255853434217983" />
    <limit lower="-0.08534974394975275" upper="1.066730808836357" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.099516195841236" offset="0.18694732476423492" />
  </joint>
  <joint name="ring_j0" type="revolute">
    <parent link="ring_base" />
    <child link="ring_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.10945552758684401" upper="0.13632336993177963" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="0.8764117416907327" offset="-0.04685588627211683" />
  </joint>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_l0" />
    <child link="ring_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9918268973150471 -0.12759077459756626" />
    <limit lower="0.055846554178911344" upper="1.2312008902707765" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.191142328319591" offset="0.35520813729238787" />
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_l1" />
    <child link="ring_l2" />
    <origin xyz="0.03936631871545525 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.99984786485515 0.01744268169169294" />
    <limit lower="0.06630742968186067" upper="1.281538871364307" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.333338277268293" offset="0.3758256720197148" />
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_l2" />
    <child link="ring_l3" />
    <origin xyz="0.03380342295861723 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9938700565236291 0.11055456004036349" />
    <limit lower="0.05946820336100405" upper="1.0254479909756737" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.444543191659759" offset="0.3055022967370337" />
  </joint>
  <joint name="little_j0" type="revolute">
    <parent link="little_base" />
    <child link="little_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.15014008663604803" upper="0.10641933868491063" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="0.9148535332480159" offset="-0.08479465558744638" />
  </joint>
  <joint name="little_j1" type="revolute">
    <parent link="little_l0" />
    <child link="little_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9977829858958173 -0.06655158192580676" />
    <limit lower="0.17453292519943295" upper="1.5177479794995083" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.789709194277508" offset="0.5166484666744902" />
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_l1" />
    <child link="little_l2" />
    <origin xyz="0.034944177139801094 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9990866109796338 0.04273106318862112" />
    <limit lower="0.14059533171380253" upper="1.2192515255624605" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.8463308407702756" offset="0.41532799395026787" />
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_l2" />
    <child link="little_l3" />
    <origin xyz="0.022590576118531876 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.997991828239177 0.06334280359934479" />
    <limit lower="-0.024341229645919334" upper="1.0734441757112472" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.914542822126697" offset="0.2552636237800903" />
  </joint>
  <joint name="thumb_base" type="fixed">
    <parent link="palm" />
    <child link="thumb_base" />
    <origin xyz="-0.029493806815328902 0.017247677717988838 -0.03704" rpy="-1.2809503635903519 0.28466567125551506 0.5565214894585918" />
  </joint>
  <joint name="thumb_f3" type="fixed">
    <parent link="thumb_l2" />
    <child link="thumb_l3" />
    <origin xyz="0.027224399999999996 0.0 0.0" rpy="0.0 0.31459825603366887 0.0" />
  </joint>
  <joint name="index_base" type="fixed">
    <parent link="palm" />
    <child link="index_base" />
    <origin xyz="0.033798999999999996 0.0203561 -0.011111999999999999" rpy="0.0 0.0 0.1926232081885568" />
  </joint>
  <joint name="middle_base" type="fixed">
    <parent link="palm" />
    <child link="middle_base" />
    <origin xyz="0.03361379999999999 0.0 -0.011111999999999999" rpy="0.0 0.0 0.02240427631388984" />
  </joint>
  <joint name="ring_base" type="fixed">
    <parent link="palm" />
    <child link="ring_base" />
    <origin xyz="0.02676139999999999 -0.0167066 -0.011111999999999999" rpy="0.0 0.0 -0.035544866603080226" />
  </joint>
  <joint name="little_base" type="fixed">
    <parent link="palm" />
    <child link="little_base" />
    <origin xyz="0.019168199999999993 -0.0326022 -0.011111999999999999" rpy="0.0 0.0 -0.21733155230108483" />
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_l3" />
    <child link="thumb_tip" />
    <origin xyz="0.016459649999999996 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_l3" />
    <child link="index_tip" />
    <origin xyz="0.013133004669016297 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_l3" />
    <child link="middle_tip" />
    <origin xyz="0.01689679698079035 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_l3" />
    <child link="ring_tip" />
    <origin xyz="0.016282348291972018 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_l3" />
    <child link="little_tip" />
    <origin xyz="0.013822251644223058 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
