<?xml version="1.0"?>
<robot name="faithful_hand-refined-195">
  <link name="wrist_mount" />
  <joint name="wrist_mount_joint" type="fixed">
    <parent link="wrist_mount" />
    <child link="palm" />
    <origin xyz="0.06434028643459595 -0.0003510633004367371 0.012323583260028451" rpy="0.0 0.0 0.0" />
  </joint>
  <link name="palm">
    <visual>
      <origin xyz="-0.014746903407670424 0.008623838858990936 -0.01852" rpy="0.0 2.3965233741399263 2.612432195536932" />
      <geometry>
        <cylinder radius="0.008334" length="0.05039175157824953" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.014746903407670424 0.008623838858990936 -0.01852" rpy="0.0 2.3965233741399263 2.612432195536932" />
      <geometry>
        <cylinder radius="0.008334" length="0.05039175157824953" />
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
      <origin xyz="0.023589004672223652 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.047178009344447304" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.023589004672223652 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.047178009344447304" />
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
      <origin xyz="0.021547713413349042 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.043095426826698084" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.021547713413349042 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.043095426826698084" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l2">
    <visual>
      <origin xyz="0.01179366483495435 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.0235873296699087" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01179366483495435 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.0235873296699087" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l3">
    <visual>
      <origin xyz="0.006566502334509425 0.0 0.003241" rpy="0.0 1.112309433577003 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.014645550028471819" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.006566502334509425 0.0 0.003241" rpy="0.0 1.112309433577003 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.014645550028471819" />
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
      <origin xyz="0.0220981657758397 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.0441963315516794" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.0220981657758397 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.0441963315516794" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l2">
    <visual>
      <origin xyz="0.013540626573409872 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027081253146819743" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.013540626573409872 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027081253146819743" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l3">
    <visual>
      <origin xyz="0.008448398490398776 0.0 0.003241" rpy="0.0 1.2044872776287403 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01809746038012763" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008448398490398776 0.0 0.003241" rpy="0.0 1.2044872776287403 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01809746038012763" />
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
      <origin xyz="0.019683159357728963 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.039366318715457926" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.019683159357728963 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.039366318715457926" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l2">
    <visual>
      <origin xyz="0.016901711479313165 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03380342295862633" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.016901711479313165 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03380342295862633" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l3">
    <visual>
      <origin xyz="0.008141174145985102 0.0 0.003241" rpy="0.0 1.1919291044377658 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01752515876963815" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008141174145985102 0.0 0.003241" rpy="0.0 1.1919291044377658 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01752515876963815" />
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
      <origin xyz="0.017472088569894993 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.034944177139789985" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.017472088569894993 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.034944177139789985" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l2">
    <visual>
      <origin xyz="0.011295288059264153 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.022590576118528306" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.011295288059264153 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.022590576118528306" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l3">
    <visual>
      <origin xyz="0.006911125822112052 0.0 0.003241" rpy="0.0 1.132292541165824 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.015266661865524367" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.006911125822112052 0.0 0.003241" rpy="0.0 1.132292541165824 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.015266661865524367" />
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
    <axis xyz="-0.35346117094141155 4.328650916162751e-17 0.935449197250565" />
    <limit lower="-0.19198837062898877" upper="0.37139131419762916" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_l0" />
    <child link="thumb_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9986641973425481 0.05167031010323197" />
    <limit lower="-0.015161635785484495" upper="0.6361794355878532" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.1561316265313863" offset="0.20680219142491893" />
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_l1" />
    <child link="thumb_l2" />
    <origin xyz="0.047178009344447304 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9881464721634551 0.15351400441301152" />
    <limit lower="0.06431752559552383" upper="0.7586085454173662" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.232367865794651" offset="0.3009178241649632" />
  </joint>
  <joint name="index_j0" type="revolute">
    <parent link="index_base" />
    <child link="index_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.0664217570333262" upper="0.21460666138283596" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="index_j1" type="revolute">
    <parent link="index_l0" />
    <child link="index_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9925519387084006 -0.12182220227115971" />
    <limit lower="0.15192146654721608" upper="1.3472671133387766" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.253468932175491" offset="0.434444346508978" />
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_l1" />
    <child link="index_l2" />
    <origin xyz="0.043095426826698084 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9999344691036834 -0.011448034693113094" />
    <limit lower="0.058234212507606006" upper="1.0404211745976366" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="3.494973809501197" offset="0.290376513720133" />
  </joint>
  <joint name="index_j3" type="revolute">
    <parent link="index_l2" />
    <child link="index_l3" />
    <origin xyz="0.0235873296699087 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9865076250061894 0.16371531939512446" />
    <limit lower="0.04687637330949228" upper="1.0360654395559046" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="3.519889809796984" offset="0.28067363903990833" />
  </joint>
  <joint name="middle_j0" type="revolute">
    <parent link="middle_base" />
    <child link="middle_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.07142720520152329" upper="0.20901049984867787" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_l0" />
    <child link="middle_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9891884220282945 -0.14665014737521692" />
    <limit lower="-0.042570204476964836" upper="1.264262154918404" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.659973804740104" offset="0.29027870070792977" />
  </joint>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_l1" />
    <child link="middle_l2" />
    <origin xyz="0.0441963315516794 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9988002076083715 0.0489708615553585" />
    <limit lower="-0.041580704637263745" upper="1.216325378690598" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.4855098322199005" offset="0.2788067265821574" />
  </joint>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_l2" />
    <child link="middle_l3" />
    <origin xyz="0.027081253146819743 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9986178450577553 0.05255853434224552" />
    <limit lower="-0.0853497439494278" upper="1.0667308088403986" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.099516195845229" offset="0.18694732476518972" />
  </joint>
  <joint name="ring_j0" type="revolute">
    <parent link="ring_base" />
    <child link="ring_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.10945552758709862" upper="0.13632336993145555" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="0.8764117416898604" offset="-0.04685588627239254" />
  </joint>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_l0" />
    <child link="ring_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9918268973149764 -0.1275907745981163" />
    <limit lower="0.05584655417943164" upper="1.2312008902727927" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.191142328321938" offset="0.3552081372932728" />
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_l1" />
    <child link="ring_l2" />
    <origin xyz="0.039366318715457926 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9998478648551551 0.0174426816914014" />
    <limit lower="0.06630742968212941" upper="1.2815388713659293" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.333338277270031" offset="0.37582567202031136" />
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_l2" />
    <child link="ring_l3" />
    <origin xyz="0.03380342295862633 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9938700565236154 0.11055456004048717" />
    <limit lower="0.05946820336113948" upper="1.025447990977433" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.4445431916630946" offset="0.30550229673756935" />
  </joint>
  <joint name="little_j0" type="revolute">
    <parent link="little_base" />
    <child link="little_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.1501400866360435" upper="0.10641933868512005" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="0.9148535332480945" offset="-0.08479465558739324" />
  </joint>
  <joint name="little_j1" type="revolute">
    <parent link="little_l0" />
    <child link="little_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9977829858958186 -0.06655158192578672" />
    <limit lower="0.17453292519943295" upper="1.5177479795005824" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.789709194277925" offset="0.5166484666747451" />
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_l1" />
    <child link="little_l2" />
    <origin xyz="0.034944177139789985 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9990866109796447 0.04273106318836807" />
    <limit lower="0.14059533171356925" upper="1.2192515255635377" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.8463308407722065" offset="0.41532799395035325" />
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_l2" />
    <child link="little_l3" />
    <origin xyz="0.022590576118528306 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.997991828239179 0.06334280359931212" />
    <limit lower="-0.024341229646016434" upper="1.073444175712097" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.914542822127284" offset="0.25526362378021916" />
  </joint>
  <joint name="thumb_base" type="fixed">
    <parent link="palm" />
    <child link="thumb_base" />
    <origin xyz="-0.029493806815340848 0.01724767771798187 -0.03704" rpy="-1.280950363590397 0.2846656712564732 0.5565214894577334" />
  </joint>
  <joint name="thumb_f3" type="fixed">
    <parent link="thumb_l2" />
    <child link="thumb_l3" />
    <origin xyz="0.027224399999999996 0.0 0.0" rpy="0.0 0.31459825603429675 0.0" />
  </joint>
  <joint name="index_base" type="fixed">
    <parent link="palm" />
    <child link="index_base" />
    <origin xyz="0.033798999999999996 0.0203561 -0.011111999999999999" rpy="0.0 0.0 0.1926232081884975" />
  </joint>
  <joint name="middle_base" type="fixed">
    <parent link="palm" />
    <child link="middle_base" />
    <origin xyz="0.03361379999999999 0.0 -0.011111999999999999" rpy="0.0 0.0 0.02240427631385843" />
  </joint>
  <joint name="ring_base" type="fixed">
    <parent link="palm" />
    <child link="ring_base" />
    <origin xyz="0.02676139999999999 -0.0167066 -0.011111999999999999" rpy="0.0 0.0 -0.03554486660324997" />
  </joint>
  <joint name="little_base" type="fixed">
    <parent link="palm" />
    <child link="little_base" />
    <origin xyz="0.019168199999999993 -0.0326022 -0.011111999999999999" rpy="0.0 0.0 -0.21733155230108173" />
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_l3" />
    <child link="thumb_tip" />
    <origin xyz="0.016459649999999996 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_l3" />
    <child link="index_tip" />
    <origin xyz="0.01313300466901885 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_l3" />
    <child link="middle_tip" />
    <origin xyz="0.016896796980797553 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_l3" />
    <child link="ring_tip" />
    <origin xyz="0.016282348291970204 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_l3" />
    <child link="little_tip" />
    <origin xyz="0.013822251644224104 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
