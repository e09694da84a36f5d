<?xml version="1.0"?>
<robot name="two_drives-refined-0">
  <link name="wrist_mount" />
  <joint name="wrist_mount_joint" type="fixed">
    <parent link="wrist_mount" />
    <child link="palm" />
    <origin xyz="0.06357865434478119 -0.00040826205676974554 0.01223163799461481" rpy="0.0 0.0 0.0" />
  </joint>
  <link name="palm">
    <visual>
      <origin xyz="-0.01631991981409483 0.008746163122994541 -0.015157127057606959" rpy="0.0 2.2567790783676855 2.6496240451442685" />
      <geometry>
        <cylinder radius="0.008334" length="0.04785702258824531" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.01631991981409483 0.008746163122994541 -0.015157127057606959" rpy="0.0 2.2567790783676855 2.6496240451442685" />
      <geometry>
        <cylinder radius="0.008334" length="0.04785702258824531" />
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
      <origin xyz="0.022741174574311605 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04548234914862321" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.022741174574311605 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04548234914862321" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_l2">
    <visual>
      <origin xyz="0.01548413129908239 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03096826259816478" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01548413129908239 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03096826259816478" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="thumb_l3">
    <visual>
      <origin xyz="0.00932637834315877 0.0 0.003241" rpy="0.0 1.2363424217791161 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.019746940421213704" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.00932637834315877 0.0 0.003241" rpy="0.0 1.2363424217791161 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.019746940421213704" />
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
      <origin xyz="0.019096810739495075 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03819362147899015" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.019096810739495075 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03819362147899015" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l2">
    <visual>
      <origin xyz="0.01328629631145255 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.0265725926229051" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01328629631145255 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.0265725926229051" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l3">
    <visual>
      <origin xyz="0.007988438916347746 0.0 0.003241" rpy="0.0 1.1853761254729198 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017241721180928447" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.007988438916347746 0.0 0.003241" rpy="0.0 1.1853761254729198 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017241721180928447" />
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
      <origin xyz="0.020434744966977954 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04086948993395591" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.020434744966977954 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04086948993395591" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l2">
    <visual>
      <origin xyz="0.015853843853950604 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03170768770790121" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.015853843853950604 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03170768770790121" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l3">
    <visual>
      <origin xyz="0.008597296341358349 0.0 0.003241" rpy="0.0 1.2102917907553408 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01837580859512132" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008597296341358349 0.0 0.003241" rpy="0.0 1.2102917907553408 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01837580859512132" />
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
      <origin xyz="0.020713494050948328 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.041426988101896656" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.020713494050948328 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.041426988101896656" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l2">
    <visual>
      <origin xyz="0.016332433404795153 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.032664866809590305" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.016332433404795153 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.032664866809590305" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l3">
    <visual>
      <origin xyz="0.008009317386448986 0.0 0.003241" rpy="0.0 1.18628457916153 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017280421985226405" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008009317386448986 0.0 0.003241" rpy="0.0 1.18628457916153 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017280421985226405" />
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
      <origin xyz="0.01735138689366262 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03470277378732524" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01735138689366262 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03470277378732524" />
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
      <origin xyz="0.008065848318301835 0.0 0.003241" rpy="0.0 1.1887240159241605 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017385279991286022" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008065848318301835 0.0 0.003241" rpy="0.0 1.1887240159241605 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017385279991286022" />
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
    <axis xyz="-0.7918949209852354 9.697915802456147e-17 0.6106573786648187" />
    <limit lower="-0.16583206168784087" upper="0.4198760912911003" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_l0" />
    <child link="thumb_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.999047742267999 0.04363036407381867" />
    <limit lower="-0.031345197377422356" upper="0.46288733930649545" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="0.8438204832393509" offset="0.10858729305258938" />
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_l1" />
    <child link="thumb_l2" />
    <origin xyz="0.04548234914862321 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9986612723086227 0.05172681307526294" />
    <limit lower="-0.02490692047146043" upper="0.488982573986071" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="0.8773814942542008" offset="0.12059106160747218" />
  </joint>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_l2" />
    <child link="thumb_l3" />
    <origin xyz="0.03096826259816478 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.999575913072415 0.029120336630058506" />
    <limit lower="-0.024784607456957198" upper="0.619826671057359" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.1005673648826482" offset="0.15772474768788658" />
  </joint>
  <joint name="index_j0" type="revolute">
    <parent link="index_base" />
    <child link="index_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.06134004906189044" upper="0.19810450258989354" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="index_j1" type="revolute">
    <parent link="index_l0" />
    <child link="index_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.992734463377597 -0.12032574629893056" />
    <limit lower="0.05005051779400207" upper="1.248844336552709" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.620616664048045" offset="0.3334793706628977" />
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_l1" />
    <child link="index_l2" />
    <origin xyz="0.03819362147899015 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9988738371896146 -0.04744530933712297" />
    <limit lower="-0.009229418344504713" upper="1.1469735699576271" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.456455072735314" offset="0.26412975445918996" />
  </joint>
  <joint name="index_j3" type="revolute">
    <parent link="index_l2" />
    <child link="index_l3" />
    <origin xyz="0.0265725926229051 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9824528228420979 0.18651126209854882" />
    <limit lower="-0.050473414614458756" upper="1.0699172365687213" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.31842042567509" offset="0.21441870616632108" />
  </joint>
  <joint name="middle_j0" type="revolute">
    <parent link="middle_base" />
    <child link="middle_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.10128755635424404" upper="0.10650659482635406" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="0.800919309569819" offset="-0.05215912661061592" />
  </joint>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_l0" />
    <child link="middle_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9984811104504471 -0.05509511841934964" />
    <limit lower="0.002802559751552409" upper="1.420841259163072" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.4656715293630596" offset="0.3380671195188602" />
  </joint>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_l1" />
    <child link="middle_l2" />
    <origin xyz="0.04086948993395591 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9995410356408645 0.03029386191934004" />
    <limit lower="-0.08551342559782275" upper="1.273694583960295" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.238915216775844" offset="0.2358418908302919" />
  </joint>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_l2" />
    <child link="middle_l3" />
    <origin xyz="0.03170768770790121 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9999365779194074 0.011262332743481356" />
    <limit lower="-0.16758140400282856" upper="1.1013796584511026" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.89106845518606" offset="0.13243697500334906" />
  </joint>
  <joint name="ring_j0" type="revolute">
    <parent link="ring_base" />
    <child link="ring_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.11276396139432389" upper="0.15681614312393005" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="1.039066354648578" offset="-0.04902758022162046" />
  </joint>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_l0" />
    <child link="ring_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.997028378929457 -0.07703513230532646" />
    <limit lower="0.14562230614237098" upper="1.5655598835331772" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.472990542104693" offset="0.4813358145103352" />
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_l1" />
    <child link="ring_l2" />
    <origin xyz="0.041426988101896656 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9991539642163296 0.04112609622604" />
    <limit lower="0.01274488345702317" upper="1.2834377769038543" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.897743604006392" offset="0.31317271641933536" />
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_l2" />
    <child link="ring_l3" />
    <origin xyz="0.032664866809590305 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9955794585998856 0.09392306220496997" />
    <limit lower="-0.08838562633238219" upper="1.1014021539412904" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.585903896222718" offset="0.1929139436550339" />
  </joint>
  <joint name="little_j0" type="revolute">
    <parent link="little_base" />
    <child link="little_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.14215908416611098" upper="0.13388717178259316" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="1.0639894119619142" offset="-0.0768939214350352" />
  </joint>
  <joint name="little_j1" type="revolute">
    <parent link="little_l0" />
    <child link="little_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9959831776922432 -0.08954054810007328" />
    <limit lower="0.17453292519943295" upper="1.7555287550983734" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="6.093771558636888" offset="0.5483251715781722" />
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_l1" />
    <child link="little_l2" />
    <origin xyz="0.03470277378732524 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9981795615319015 0.06031221219604793" />
    <limit lower="0.02141007623496794" upper="1.3146123966560699" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.984503672124847" offset="0.3271597760322791" />
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_l2" />
    <child link="little_l3" />
    <origin xyz="0.027085499999999995 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9955011820174877 0.09474912454363299" />
    <limit lower="-0.048715701216218175" upper="1.2069574318602434" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.839851617935594" offset="0.24816103448022095" />
  </joint>
  <joint name="thumb_base" type="fixed">
    <parent link="palm" />
    <child link="thumb_base" />
    <origin xyz="-0.03263983962818966 0.017492326245989082 -0.030314254115213917" rpy="-1.1542733285500162 0.27049272574938354 0.4996981172591208" />
  </joint>
  <joint name="index_base" type="fixed">
    <parent link="palm" />
    <child link="index_base" />
    <origin xyz="0.033798999999999996 0.0203561 -0.011111999999999999" rpy="0.0 0.0 0.17052479409695914" />
  </joint>
  <joint name="middle_base" type="fixed">
    <parent link="palm" />
    <child link="middle_base" />
    <origin xyz="0.03361379999999999 0.0 -0.011111999999999999" rpy="0.0 0.0 0.04883024562973963" />
  </joint>
  <joint name="ring_base" type="fixed">
    <parent link="palm" />
    <child link="ring_base" />
    <origin xyz="0.02676139999999999 -0.0167066 -0.011111999999999999" rpy="0.0 0.0 -0.03676019155217689" />
  </joint>
  <joint name="little_base" type="fixed">
    <parent link="palm" />
    <child link="little_base" />
    <origin xyz="0.019168199999999993 -0.0326022 -0.011111999999999999" rpy="0.0 0.0 -0.18652388269007156" />
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_l3" />
    <child link="thumb_tip" />
    <origin xyz="0.01865275668631754 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_l3" />
    <child link="index_tip" />
    <origin xyz="0.015976877832695493 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_l3" />
    <child link="middle_tip" />
    <origin xyz="0.017194592682716697 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_l3" />
    <child link="ring_tip" />
    <origin xyz="0.01601863477289797 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_l3" />
    <child link="little_tip" />
    <origin xyz="0.01613169663660367 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
