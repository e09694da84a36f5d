<?xml version="1.0"?>
<robot name="robot_hand-refined-139">
  <link name="palm">
    <visual>
      <origin xyz="-0.0140289 0.010390203960269387 -0.0166544447053507" rpy="0.0 2.3326553815548565 2.504116296985786" />
      <geometry>
        <cylinder radius="0.008334" length="0.04825502676362667" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.0140289 0.010390203960269387 -0.0166544447053507" rpy="0.0 2.3326553815548565 2.504116296985786" />
      <geometry>
        <cylinder radius="0.008334" length="0.04825502676362667" />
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
      <origin xyz="0.020535465090288616 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04107093018057723" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.020535465090288616 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04107093018057723" />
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
  <link name="index_l0">
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l1">
    <visual>
      <origin xyz="0.024663804647532175 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04932760929506435" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.024663804647532175 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04932760929506435" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l2">
    <visual>
      <origin xyz="0.01086921679641373 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.02173843359282746" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01086921679641373 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.02173843359282746" />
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
      <origin xyz="0.02339638855544187 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04679277711088374" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.02339638855544187 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04679277711088374" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l2">
    <visual>
      <origin xyz="0.013351528372642951 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.026703056745285902" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.013351528372642951 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.026703056745285902" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l3">
    <visual>
      <origin xyz="0.0073619271857941725 0.0 0.003241" rpy="0.0 1.1560900843483162 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.016087517258910437" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.0073619271857941725 0.0 0.003241" rpy="0.0 1.1560900843483162 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.016087517258910437" />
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
      <origin xyz="0.02155961803514592 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04311923607029184" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.02155961803514592 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04311923607029184" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l2">
    <visual>
      <origin xyz="0.015337393843432526 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.030674787686865053" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.015337393843432526 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.030674787686865053" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l3">
    <visual>
      <origin xyz="0.008769114632214003 0.0 0.003241" rpy="0.0 1.2167747856570448 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018697748787799" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008769114632214003 0.0 0.003241" rpy="0.0 1.2167747856570448 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018697748787799" />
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
      <origin xyz="0.019776953328124368 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.039553906656248736" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.019776953328124368 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.039553906656248736" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l2">
    <visual>
      <origin xyz="0.011694379986116336 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.02338875997223267" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.011694379986116336 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.02338875997223267" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l3">
    <visual>
      <origin xyz="0.006655959417944899 0.0 0.003241" rpy="0.0 1.117657620530107 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01480619826604107" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.006655959417944899 0.0 0.003241" rpy="0.0 1.117657620530107 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01480619826604107" />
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
  <link name="index_l3">
    <visual>
      <origin xyz="0.005957397015320013 0.0 0.003241" rpy="0.0 1.0725485101225638 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01356387263256977" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.005957397015320013 0.0 0.003241" rpy="0.0 1.0725485101225638 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01356387263256977" />
      </geometry>
    </collision>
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
    <axis xyz="-0.6971262187729963 8.537333924220474e-17 0.7169484187159244" />
    <limit lower="0.07699128638141589" upper="0.4110909400060627" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_l0" />
    <child link="thumb_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9931992292534056 0.11642719188592109" />
    <limit lower="-0.12476160319998131" upper="0.3068471406290638" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.2918563043885927" offset="-0.224223281894801" />
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_l1" />
    <child link="thumb_l2" />
    <origin xyz="0.04107093018057723 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9990041548017733 0.04461724653981571" />
    <limit lower="0.17453292519943295" upper="0.8670589550309881" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="2.0728127740281703" offset="0.014944403299172987" />
  </joint>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_l2" />
    <child link="thumb_l3" />
    <origin xyz="0.027224399999999996 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9939788045426041 -0.1095725153496788" />
    <limit lower="0.16253722300171214" upper="1.2995429364725097" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="3.4031933320954506" offset="-0.09947900944097371" />
  </joint>
  <joint name="index_j0" type="revolute">
    <parent link="index_base" />
    <child link="index_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.02640591809261354" upper="0.18150331485978605" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="index_j1" type="revolute">
    <parent link="index_l0" />
    <child link="index_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9827371103103477 -0.18500749179119066" />
    <limit lower="0.17453292519943295" upper="1.0775434144233984" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.343291908689346" offset="0.28922153559259495" />
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_l1" />
    <child link="index_l2" />
    <origin xyz="0.04932760929506435 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.997802982577805 0.06625109779344517" />
    <limit lower="0.06354594379316976" upper="1.4296388244626725" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="6.57062152204788" offset="0.23704923752192975" />
  </joint>
  <joint name="middle_j0" type="revolute">
    <parent link="middle_base" />
    <child link="middle_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.07957608370979534" upper="0.11953012338759873" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_l0" />
    <child link="middle_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9968162714681518 -0.07973280966033905" />
    <limit lower="0.17453292519943295" upper="1.1574366866268957" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.936580208906642" offset="0.5673666451435069" />
  </joint>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_l1" />
    <child link="middle_l2" />
    <origin xyz="0.04679277711088374 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9998173980756344 -0.01910943498035764" />
    <limit lower="0.08957571474206785" upper="1.2152385447934682" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="5.653579797744703" offset="0.5394654539874081" />
  </joint>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_l2" />
    <child link="middle_l3" />
    <origin xyz="0.026703056745285902 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9910155297661021 0.13374684954200655" />
    <limit lower="-0.01078885716428063" upper="0.9837742451760558" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.995138608882442" offset="0.3867047109181792" />
  </joint>
  <joint name="ring_j0" type="revolute">
    <parent link="ring_base" />
    <child link="ring_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.11342214717679037" upper="0.10393487814028228" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="1.0916637330686083" offset="-0.026551822571175124" />
  </joint>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_l0" />
    <child link="ring_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9990461015010222 -0.0436679181506202" />
    <limit lower="0.17453292519943295" upper="1.2940694127394206" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="5.622810578639365" offset="0.6219741704895618" />
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_l1" />
    <child link="ring_l2" />
    <origin xyz="0.04311923607029184 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.999997379074223 0.0022895075201198544" />
    <limit lower="0.09379296133490872" upper="1.2201094008503008" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="5.656862515413431" offset="0.5439439263962513" />
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_l2" />
    <child link="ring_l3" />
    <origin xyz="0.030674787686865053 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9977629111099768 0.06685187516700324" />
    <limit lower="0.02366122743045393" upper="0.9954232108988413" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.880621240467123" offset="0.4120419518176709" />
  </joint>
  <joint name="little_j0" type="revolute">
    <parent link="little_base" />
    <child link="little_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.13108369508325027" upper="0.09117468724268737" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="1.1162805297035192" offset="-0.042254462207948346" />
  </joint>
  <joint name="little_j1" type="revolute">
    <parent link="little_l0" />
    <child link="little_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9989175060921126 -0.046516835906090695" />
    <limit lower="0.17453292519943295" upper="1.5764605417859516" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="7.041104529206147" offset="0.7348364486249604" />
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_l1" />
    <child link="little_l2" />
    <origin xyz="0.039553906656248736 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9993202470729504 0.036865211108270006" />
    <limit lower="0.0785113030775757" upper="1.2466696890497662" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="5.867011395585363" offset="0.5453850930189997" />
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_l2" />
    <child link="little_l3" />
    <origin xyz="0.02338875997223267 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.999846582589284 -0.017516029359705306" />
    <limit lower="-0.0204877935085645" upper="1.1983774168944916" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="6.1216836389577765" offset="0.46665181619002405" />
  </joint>
  <joint name="thumb_base" type="fixed">
    <parent link="palm" />
    <child link="thumb_base" />
    <origin xyz="-0.0280578 0.020780407920538774 -0.0333088894107014" rpy="-1.032261303110539 0.1197150719000056 0.2755634612755043" />
  </joint>
  <joint name="index_base" type="fixed">
    <parent link="palm" />
    <child link="index_base" />
    <origin xyz="0.033798999999999996 0.0203561 -0.011111999999999999" rpy="0.0 0.0 0.15525293174678778" />
  </joint>
  <joint name="index_f3" type="fixed">
    <parent link="index_l2" />
    <child link="index_l3" />
    <origin xyz="0.02173843359282746 0.0 0.0" rpy="0.0 0.2363855290400076 0.0" />
  </joint>
  <joint name="middle_base" type="fixed">
    <parent link="palm" />
    <child link="middle_base" />
    <origin xyz="0.03361379999999999 0.0 -0.011111999999999999" rpy="0.0 0.0 0.06818626897804275" />
  </joint>
  <joint name="ring_base" type="fixed">
    <parent link="palm" />
    <child link="ring_base" />
    <origin xyz="0.02676139999999999 -0.0167066 -0.011111999999999999" rpy="0.0 0.0 -0.03417641828502411" />
  </joint>
  <joint name="little_base" type="fixed">
    <parent link="palm" />
    <child link="little_base" />
    <origin xyz="0.019168199999999993 -0.0326022 -0.011111999999999999" rpy="0.0 0.0 -0.24360896694123138" />
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_l3" />
    <child link="thumb_tip" />
    <origin xyz="0.016459649999999996 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_l3" />
    <child link="index_tip" />
    <origin xyz="0.011914794030640026 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_l3" />
    <child link="middle_tip" />
    <origin xyz="0.014723854371588345 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_l3" />
    <child link="ring_tip" />
    <origin xyz="0.017538229264428006 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_l3" />
    <child link="little_tip" />
    <origin xyz="0.013311918835889797 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
