<?xml version="1.0"?>
<robot name="two_drives-refined-0">
  <link name="palm">
    <visual>
      <origin xyz="-0.016319919814095217 0.00874616312299928 -0.015157127057605226" rpy="0.0 2.256779078367561 2.6496240451440527" />
      <geometry>
        <cylinder radius="0.008334" length="0.04785702258824712" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.016319919814095217 0.00874616312299928 -0.015157127057605226" rpy="0.0 2.256779078367561 2.6496240451440527" />
      <geometry>
        <cylinder radius="0.008334" length="0.04785702258824712" />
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
      <origin xyz="0.02274117457431319 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04548234914862638" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.02274117457431319 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04548234914862638" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_l2">
    <visual>
      <origin xyz="0.015484131299081803 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.030968262598163605" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.015484131299081803 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.030968262598163605" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_l3">
    <visual>
      <origin xyz="0.00932637834315696 0.0 0.003241" rpy="0.0 1.236342421779056 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.019746940421210283" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.00932637834315696 0.0 0.003241" rpy="0.0 1.236342421779056 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.019746940421210283" />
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
      <origin xyz="0.019096810739492046 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03819362147898409" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.019096810739492046 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03819362147898409" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l2">
    <visual>
      <origin xyz="0.01328629631145076 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.02657259262290152" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01328629631145076 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.02657259262290152" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l3">
    <visual>
      <origin xyz="0.007988438916347927 0.0 0.003241" rpy="0.0 1.1853761254729276 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01724172118092878" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.007988438916347927 0.0 0.003241" rpy="0.0 1.1853761254729276 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01724172118092878" />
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
      <origin xyz="0.020434744966977024 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04086948993395405" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.020434744966977024 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04086948993395405" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l2">
    <visual>
      <origin xyz="0.015853843853948002 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.031707687707896004" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.015853843853948002 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.031707687707896004" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l3">
    <visual>
      <origin xyz="0.008597296341358163 0.0 0.003241" rpy="0.0 1.2102917907553337 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018375808595120974" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008597296341358163 0.0 0.003241" rpy="0.0 1.2102917907553337 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018375808595120974" />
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
      <origin xyz="0.020713494050949296 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04142698810189859" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.020713494050949296 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04142698810189859" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l2">
    <visual>
      <origin xyz="0.016332433404792738 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.032664866809585476" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.016332433404792738 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.032664866809585476" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l3">
    <visual>
      <origin xyz="0.008009317386447869 0.0 0.003241" rpy="0.0 1.1862845791614813 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017280421985224333" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008009317386447869 0.0 0.003241" rpy="0.0 1.1862845791614813 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017280421985224333" />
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
      <origin xyz="0.017351386893660017 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.034702773787320035" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.017351386893660017 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.034702773787320035" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l2">
    <visual>
      <origin xyz="0.013542749999999997 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027085499999999995" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.013542749999999997 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027085499999999995" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l3">
    <visual>
      <origin xyz="0.008065848318302043 0.0 0.003241" rpy="0.0 1.1887240159241697 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01738527999128641" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008065848318302043 0.0 0.003241" rpy="0.0 1.1887240159241697 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01738527999128641" />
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
    <axis xyz="-0.791894920984885 9.697915802451856e-17 0.6106573786652731" />
    <limit lower="-0.16583206168798725" upper="0.4198760912906697" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_l0" />
    <child link="thumb_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9990477422679953 0.043630364073901744" />
    <limit lower="-0.03134519737731893" upper="0.46288733930644077" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="0.8438204832394904" offset="0.10858729305283947" />
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_l1" />
    <child link="thumb_l2" />
    <origin xyz="0.04548234914862638 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9986612723086218 0.05172681307527811" />
    <limit lower="-0.024906920471311426" upper="0.48898257398613915" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="0.8773814942544883" offset="0.12059106160779731" />
  </joint>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_l2" />
    <child link="thumb_l3" />
    <origin xyz="0.030968262598163605 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.999575913072419 0.029120336629922524" />
    <limit lower="-0.024784607456820224" upper="0.6198266710573326" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.1005673648829029" offset="0.1577247476882269" />
  </joint>
  <joint name="index_j0" type="revolute">
    <parent link="index_base" />
    <child link="index_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.06134004906192458" upper="0.19810450258998197" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="index_j1" type="revolute">
    <parent link="index_l0" />
    <child link="index_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9927344633776084 -0.12032574629883688" />
    <limit lower="0.050050517794188336" upper="1.2488443365536228" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.620616664048667" offset="0.3334793706632798" />
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_l1" />
    <child link="index_l2" />
    <origin xyz="0.03819362147898409 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9988738371896179 -0.04744530933705524" />
    <limit lower="-0.00922941834432818" upper="1.1469735699585275" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.456455072735999" offset="0.26412975445956066" />
  </joint>
  <joint name="index_j3" type="revolute">
    <parent link="index_l2" />
    <child link="index_l3" />
    <origin xyz="0.02657259262290152 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9824528228421154 0.18651126209845584" />
    <limit lower="-0.050473414614302624" upper="1.0699172365695637" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.318420425675696" offset="0.21441870616666178" />
  </joint>
  <joint name="middle_j0" type="revolute">
    <parent link="middle_base" />
    <child link="middle_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.10128755635425674" upper="0.10650659482650282" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="0.800919309570063" offset="-0.05215912661058632" />
  </joint>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_l0" />
    <child link="middle_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9984811104504463 -0.05509511841936385" />
    <limit lower="0.0028025597515566256" upper="1.4208412591636097" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.465671529362535" offset="0.33806711951901885" />
  </joint>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_l1" />
    <child link="middle_l2" />
    <origin xyz="0.04086948993395405 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9995410356408676 0.030293861919238895" />
    <limit lower="-0.08551342559784142" upper="1.2736945839608194" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.238915216775462" offset="0.23584189083042867" />
  </joint>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_l2" />
    <child link="middle_l3" />
    <origin xyz="0.031707687707896004 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9999365779194074 0.011262332743480954" />
    <limit lower="-0.16758140400286864" upper="1.1013796584515665" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.891068455185692" offset="0.13243697500345336" />
  </joint>
  <joint name="ring_j0" type="revolute">
    <parent link="ring_base" />
    <child link="ring_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.11276396139434763" upper="0.15681614312399594" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="1.0390663546484327" offset="-0.049027580221617656" />
  </joint>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_l0" />
    <child link="ring_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9970283789294501 -0.07703513230541607" />
    <limit lower="0.14562230614251911" upper="1.5655598835339657" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.472990542104576" offset="0.481335814510663" />
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_l1" />
    <child link="ring_l2" />
    <origin xyz="0.04142698810189859 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9991539642163402 0.04112609622578469" />
    <limit lower="0.01274488345703644" upper="1.2834377769044942" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.897743604006494" offset="0.3131727164195221" />
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_l2" />
    <child link="ring_l3" />
    <origin xyz="0.032664866809585476 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9955794585998748 0.09392306220508399" />
    <limit lower="-0.0883856263325337" upper="1.1014021539417462" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.585903896222894" offset="0.1929139436550497" />
  </joint>
  <joint name="little_j0" type="revolute">
    <parent link="little_base" />
    <child link="little_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.14215908416611012" upper="0.13388717178268" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="1.063989411961743" offset="-0.07689392143500852" />
  </joint>
  <joint name="little_j1" type="revolute">
    <parent link="little_l0" />
    <child link="little_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9959831776922383 -0.08954054810012832" />
    <limit lower="0.17453292519943295" upper="1.7555287550989718" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="6.093771558636316" offset="0.5483251715783451" />
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_l1" />
    <child link="little_l2" />
    <origin xyz="0.034702773787320035 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9981795615319093 0.06031221219591683" />
    <limit lower="0.021410076235028642" upper="1.3146123966568" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.984503672125073" offset="0.3271597760325239" />
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_l2" />
    <child link="little_l3" />
    <origin xyz="0.027085499999999995 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9955011820174834 0.09474912454367791" />
    <limit lower="-0.04871570121611655" upper="1.2069574318609726" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.839851617935727" offset="0.248161034480496" />
  </joint>
  <joint name="thumb_base" type="fixed">
    <parent link="palm" />
    <child link="thumb_base" />
    <origin xyz="-0.032639839628190434 0.01749232624599856 -0.03031425411521045" rpy="-1.154273328550198 0.27049272574938266 0.4996981172590197" />
  </joint>
  <joint name="index_base" type="fixed">
    <parent link="palm" />
    <child link="index_base" />
    <origin xyz="0.033798999999999996 0.0203561 -0.011111999999999999" rpy="0.0 0.0 0.17052479409693627" />
  </joint>
  <joint name="middle_base" type="fixed">
    <parent link="palm" />
    <child link="middle_base" />
    <origin xyz="0.03361379999999999 0.0 -0.011111999999999999" rpy="0.0 0.0 0.04883024562973104" />
  </joint>
  <joint name="ring_base" type="fixed">
    <parent link="palm" />
    <child link="ring_base" />
    <origin xyz="0.02676139999999999 -0.0167066 -0.011111999999999999" rpy="0.0 0.0 -0.03676019155219274" />
  </joint>
  <joint name="little_base" type="fixed">
    <parent link="palm" />
    <child link="little_base" />
    <origin xyz="0.019168199999999993 -0.0326022 -0.011111999999999999" rpy="0.0 0.0 -0.1865238826900709" />
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_l3" />
    <child link="thumb_tip" />
    <origin xyz="0.01865275668631392 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_l3" />
    <child link="index_tip" />
    <origin xyz="0.015976877832695854 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_l3" />
    <child link="middle_tip" />
    <origin xyz="0.017194592682716326 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_l3" />
    <child link="ring_tip" />
    <origin xyz="0.016018634772895737 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_l3" />
    <child link="little_tip" />
    <origin xyz="0.016131696636604086 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
