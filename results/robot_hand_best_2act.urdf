<?xml version="1.0"?>
<robot name="robot_hand-refined-155">
  <link name="palm">
    <visual>
      <origin xyz="-0.0140289 0.009864536074298276 -0.01588007821717638" rpy="0.0 2.317768858243782 2.5287502351604445" />
      <geometry>
        <cylinder radius="0.008334" length="0.04674595132649551" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.0140289 0.009864536074298276 -0.01588007821717638" rpy="0.0 2.317768858243782 2.5287502351604445" />
      <geometry>
        <cylinder radius="0.008334" length="0.04674595132649551" />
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
      <origin xyz="0.020803337753961166 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04160667550792233" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.020803337753961166 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04160667550792233" />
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
      <origin xyz="0.008689141412288657 0.0 0.003241" rpy="0.0 1.2137852590022127 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018547804126931005" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008689141412288657 0.0 0.003241" rpy="0.0 1.2137852590022127 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018547804126931005" />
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
      <origin xyz="0.02401861726728487 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04803723453456974" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.02401861726728487 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04803723453456974" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l2">
    <visual>
      <origin xyz="0.009931349999999999 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.019862699999999997" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.009931349999999999 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.019862699999999997" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l3">
    <visual>
      <origin xyz="0.007034035339198958 0.0 0.003241" rpy="0.0 1.1390307463254836 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.015489575094637012" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.007034035339198958 0.0 0.003241" rpy="0.0 1.1390307463254836 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.015489575094637012" />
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
      <origin xyz="0.02347246019322316 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04694492038644632" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.02347246019322316 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04694492038644632" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l2">
    <visual>
      <origin xyz="0.013404208934402697 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.026808417868805393" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.013404208934402697 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.026808417868805393" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l3">
    <visual>
      <origin xyz="0.008056996037562408 0.0 0.003241" rpy="0.0 1.1883439653655683 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017368853289644236" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008056996037562408 0.0 0.003241" rpy="0.0 1.1883439653655683 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017368853289644236" />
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
      <origin xyz="0.021204668698562714 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04240933739712543" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.021204668698562714 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04240933739712543" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l2">
    <visual>
      <origin xyz="0.01625044101542306 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03250088203084612" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01625044101542306 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03250088203084612" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l3">
    <visual>
      <origin xyz="0.00870032957073075 0.0 0.003241" rpy="0.0 1.2142063946243684 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01856877116443971" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.00870032957073075 0.0 0.003241" rpy="0.0 1.2142063946243684 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.01856877116443971" />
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
      <origin xyz="0.020606122890074224 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04121224578014845" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.020606122890074224 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04121224578014845" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l2">
    <visual>
      <origin xyz="0.011392197626527448 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.022784395253054895" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.011392197626527448 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.022784395253054895" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l3">
    <visual>
      <origin xyz="0.006245530311058441 0.0 0.003241" rpy="0.0 1.0921187806317998 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.014072772273628213" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.006245530311058441 0.0 0.003241" rpy="0.0 1.0921187806317998 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.014072772273628213" />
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
    <axis xyz="-0.9093162797665661 1.1135912714287045e-16 0.41610563965355263" />
    <limit lower="0.006277255106854956" upper="0.6805741907695613" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_l0" />
    <child link="thumb_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9999796199333643 0.0063843337886078915" />
    <limit lower="-0.10355513894606154" upper="0.515867195435947" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="0.9186195303901739" offset="-0.10932154808445996" />
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_l1" />
    <child link="thumb_l2" />
    <origin xyz="0.04160667550792233 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9969233032555825 0.07838320882674926" />
    <limit lower="0.10858805034126456" upper="0.9559286047726485" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.2566282146879528" offset="0.10069987446319659" />
  </joint>
  <joint name="thumb_j3" type="revolute">
    <parent link="thumb_l2" />
    <child link="thumb_l3" />
    <origin xyz="0.027224399999999996 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.99345406631749 -0.11423229892304627" />
    <limit lower="0.135223525109903" upper="1.457658156346485" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.961205162436159" offset="0.1229125399884103" />
  </joint>
  <joint name="index_j0" type="revolute">
    <parent link="index_base" />
    <child link="index_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.07733115303875811" upper="0.13755485816965174" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="index_j1" type="revolute">
    <parent link="index_l0" />
    <child link="index_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9874371299385254 -0.15801238691560793" />
    <limit lower="-0.14983107034077014" upper="1.204262798604843" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="6.301451924817612" offset="0.33746747282367745" />
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_l1" />
    <child link="index_l2" />
    <origin xyz="0.04803723453456974 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9969309504195065 0.07828588695071052" />
    <limit lower="-0.17948197604906052" upper="1.4284236784028186" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="7.482598077975545" offset="0.3991559610463837" />
  </joint>
  <joint name="index_j3" type="revolute">
    <parent link="index_l2" />
    <child link="index_l3" />
    <origin xyz="0.019862699999999997 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9998197151509165 -0.018987817029355408" />
    <limit lower="-0.2575311361301825" upper="1.090784810082349" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.999587829785096" offset="-0.27008305904630603" />
  </joint>
  <joint name="middle_j0" type="revolute">
    <parent link="middle_base" />
    <child link="middle_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.09611108832210181" upper="0.14454653467710693" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="1.1199315471764424" offset="-0.009505490454467205" />
  </joint>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_l0" />
    <child link="middle_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9988297103612642 -0.04836537707527075" />
    <limit lower="0.08892479502973691" upper="1.2176047839977444" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.252459118305953" offset="0.495103514937275" />
  </joint>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_l1" />
    <child link="middle_l2" />
    <origin xyz="0.04694492038644632 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9995223134534774 -0.030905418758020414" />
    <limit lower="0.049771720182529074" upper="1.2909689547222873" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.776072753921463" offset="0.49644208627903075" />
  </joint>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_l2" />
    <child link="middle_l3" />
    <origin xyz="0.026808417868805393 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9907399836941849 0.13577291596502675" />
    <limit lower="-0.08334376561324684" upper="1.165755265688809" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.812844792817163" offset="0.36617022465064536" />
  </joint>
  <joint name="ring_j0" type="revolute">
    <parent link="ring_base" />
    <child link="ring_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.13429872720607203" upper="0.12286779468289996" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="1.196757855212622" offset="-0.04175206235428884" />
  </joint>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_l0" />
    <child link="ring_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9999304425397174 -0.011794493729066003" />
    <limit lower="0.17453292519943295" upper="1.2945310653829973" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.212057005876108" offset="0.5775873031675697" />
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_l1" />
    <child link="ring_l2" />
    <origin xyz="0.04240933739712543 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9997432217348166 -0.022660330873343258" />
    <limit lower="0.06061458536983614" upper="1.2915876493410092" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.728493246483591" offset="0.503605573295151" />
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_l2" />
    <child link="ring_l3" />
    <origin xyz="0.03250088203084612 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9953960278344792 0.0958475235535108" />
    <limit lower="-0.033841938194017936" upper="1.1093768761591094" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.320117433071819" offset="0.37756887720702387" />
  </joint>
  <joint name="little_j0" type="revolute">
    <parent link="little_base" />
    <child link="little_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.12411793010885402" upper="0.010198162618948375" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="0.6250574058891822" offset="-0.07578152019602853" />
  </joint>
  <joint name="little_j1" type="revolute">
    <parent link="little_l0" />
    <child link="little_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9950046718034363 -0.09982836815923603" />
    <limit lower="0.17453292519943295" upper="1.5875875581112515" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="6.5758335080330115" offset="0.6830497125665274" />
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_l1" />
    <child link="little_l2" />
    <origin xyz="0.04121224578014845 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9956934863576515 0.09270642493886366" />
    <limit lower="0.01516127709257766" upper="1.2655462236917316" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.818828966890974" offset="0.4651380304375823" />
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_l2" />
    <child link="little_l3" />
    <origin xyz="0.022784395253054895 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9937796608093244 -0.11136420323292463" />
    <limit lower="-0.032751019461724276" upper="1.2450402462950763" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="5.946367837399704" offset="0.4270884617969813" />
  </joint>
  <joint name="thumb_base" type="fixed">
    <parent link="palm" />
    <child link="thumb_base" />
    <origin xyz="-0.0280578 0.019729072148596552 -0.03176015643435276" rpy="-0.8626241254631761 0.05101616801157339 0.47690787031828136" />
  </joint>
  <joint name="index_base" type="fixed">
    <parent link="palm" />
    <child link="index_base" />
    <origin xyz="0.033798999999999996 0.0203561 -0.011111999999999999" rpy="0.0 0.0 0.16285420493943564" />
  </joint>
  <joint name="middle_base" type="fixed">
    <parent link="palm" />
    <child link="middle_base" />
    <origin xyz="0.03361379999999999 0.0 -0.011111999999999999" rpy="0.0 0.0 0.04737389677431302" />
  </joint>
  <joint name="ring_base" type="fixed">
    <parent link="palm" />
    <child link="ring_base" />
    <origin xyz="0.02676139999999999 -0.0167066 -0.011111999999999999" rpy="0.0 0.0 -0.03034060384968061" />
  </joint>
  <joint name="little_base" type="fixed">
    <parent link="palm" />
    <child link="little_base" />
    <origin xyz="0.019168199999999993 -0.0326022 -0.011111999999999999" rpy="0.0 0.0 -0.18985960903986682" />
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_l3" />
    <child link="thumb_tip" />
    <origin xyz="0.017378282824577315 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_l3" />
    <child link="index_tip" />
    <origin xyz="0.014068070678397916 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_l3" />
    <child link="middle_tip" />
    <origin xyz="0.016113992075124817 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_l3" />
    <child link="ring_tip" />
    <origin xyz="0.0174006591414615 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_l3" />
    <child link="little_tip" />
    <origin xyz="0.012491060622116882 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
