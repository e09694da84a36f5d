<?xml version="1.0"?>
<robot name="faithful_hand-refined-195">
  <link name="palm">
    <visual>
      <origin xyz="-0.014746903407670955 0.00862383885899073 -0.01852" rpy="0.0 2.3965233741399166 2.6124321955369583" />
      <geometry>
        <cylinder radius="0.008334" length="0.05039175157825001" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="-0.014746903407670955 0.00862383885899073 -0.01852" rpy="0.0 2.3965233741399166 2.6124321955369583" />
      <geometry>
        <cylinder radius="0.008334" length="0.05039175157825001" />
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
      <origin xyz="0.02358900467222284 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04717800934444568" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.02358900467222284 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04717800934444568" />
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
      <origin xyz="0.02154771341334791 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04309542682669582" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.02154771341334791 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.04309542682669582" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l2">
    <visual>
      <origin xyz="0.011793664834954563 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.023587329669909125" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.011793664834954563 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.023587329669909125" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="index_l3">
    <visual>
      <origin xyz="0.00656650233450959 0.0 0.003241" rpy="0.0 1.1123094335770132 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.014645550028472116" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.00656650233450959 0.0 0.003241" rpy="0.0 1.1123094335770132 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.014645550028472116" />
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
      <origin xyz="0.022098165775838872 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.044196331551677744" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.022098165775838872 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.044196331551677744" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l2">
    <visual>
      <origin xyz="0.013540626573409813 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027081253146819625" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.013540626573409813 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.027081253146819625" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="middle_l3">
    <visual>
      <origin xyz="0.008448398490398974 0.0 0.003241" rpy="0.0 1.204487277628748 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018097460380127998" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008448398490398974 0.0 0.003241" rpy="0.0 1.204487277628748 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.018097460380127998" />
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
      <origin xyz="0.01968315935772964 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03936631871545928" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01968315935772964 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03936631871545928" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l2">
    <visual>
      <origin xyz="0.016901711479313283 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03380342295862657" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.016901711479313283 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03380342295862657" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="ring_l3">
    <visual>
      <origin xyz="0.008141174145984897 0.0 0.003241" rpy="0.0 1.1919291044377573 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017525158769637773" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.008141174145984897 0.0 0.003241" rpy="0.0 1.1919291044377573 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.017525158769637773" />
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
      <origin xyz="0.01747208856989489 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03494417713978978" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.01747208856989489 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.03494417713978978" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l2">
    <visual>
      <origin xyz="0.011295288059264096 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.022590576118528192" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.011295288059264096 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.022590576118528192" />
      </geometry>
    </collision>
    <inertial>
      <mass value="0.01" />
      <inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0" />
    </inertial>
  </link>
  <link name="little_l3">
    <visual>
      <origin xyz="0.006911125822112077 0.0 0.003241" rpy="0.0 1.1322925411658253 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.015266661865524412" />
      </geometry>
    </visual>
    <collision>
      <origin xyz="0.006911125822112077 0.0 0.003241" rpy="0.0 1.1322925411658253 0.0" />
      <geometry>
        <cylinder radius="0.008334" length="0.015266661865524412" />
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
    <axis xyz="-0.35346117094139035 4.328650916162491e-17 0.9354491972505729" />
    <limit lower="-0.19198837062892232" upper="0.37139131419774035" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="thumb_j1" type="revolute">
    <parent link="thumb_l0" />
    <child link="thumb_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.998664197342547 0.05167031010325514" />
    <limit lower="-0.015161635785435695" upper="0.6361794355878784" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.156131626531253" offset="0.20680219142486528" />
  </joint>
  <joint name="thumb_j2" type="revolute">
    <parent link="thumb_l1" />
    <child link="thumb_l2" />
    <origin xyz="0.04717800934444568 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9881464721634556 0.1535140044130079" />
    <limit lower="0.06431752559557702" upper="0.758608545417398" effort="1.0" velocity="1.0" />
    <mimic joint="thumb_j0" multiplier="1.2323678657945154" offset="0.3009178241649084" />
  </joint>
  <joint name="index_j0" type="revolute">
    <parent link="index_base" />
    <child link="index_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.06642175703332934" upper="0.2146066613828813" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="index_j1" type="revolute">
    <parent link="index_l0" />
    <child link="index_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9925519387084023 -0.12182220227114589" />
    <limit lower="0.15192146654724517" upper="1.3472671133390968" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.253468932175794" offset="0.4344443465090405" />
  </joint>
  <joint name="index_j2" type="revolute">
    <parent link="index_l1" />
    <child link="index_l2" />
    <origin xyz="0.04309542682669582 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9999344691036831 -0.011448034693147011" />
    <limit lower="0.05823421250763025" upper="1.040421174597905" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="3.494973809501463" offset="0.2903765137201859" />
  </joint>
  <joint name="index_j3" type="revolute">
    <parent link="index_l2" />
    <child link="index_l3" />
    <origin xyz="0.023587329669909125 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9865076250062047 0.1637153193950324" />
    <limit lower="0.04687637330951857" upper="1.0360654395561812" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="3.519889809797268" offset="0.2806736390399645" />
  </joint>
  <joint name="middle_j0" type="revolute">
    <parent link="middle_base" />
    <child link="middle_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.07142720520152691" upper="0.20901049984868758" effort="1.0" velocity="1.0" />
  </joint>
  <joint name="middle_j1" type="revolute">
    <parent link="middle_l0" />
    <child link="middle_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9891884220282968 -0.14665014737520068" />
    <limit lower="-0.04257020447695299" upper="1.2642621549185458" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.659973804740345" offset="0.2902787007079758" />
  </joint>
  <joint name="middle_j2" type="revolute">
    <parent link="middle_l1" />
    <child link="middle_l2" />
    <origin xyz="0.044196331551677744 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9988002076083722 0.048970861555343505" />
    <limit lower="-0.04158070463726027" upper="1.2163253786907302" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.4855098322201465" offset="0.2788067265821947" />
  </joint>
  <joint name="middle_j3" type="revolute">
    <parent link="middle_l2" />
    <child link="middle_l3" />
    <origin xyz="0.027081253146819625 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9986178450577551 0.05255853434224998" />
    <limit lower="-0.08534974394940158" upper="1.0667308088406962" effort="1.0" velocity="1.0" />
    <mimic joint="index_j0" multiplier="4.099516195845488" offset="0.18694732476524595" />
  </joint>
  <joint name="ring_j0" type="revolute">
    <parent link="ring_base" />
    <child link="ring_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.10945552758711856" upper="0.13632336993142086" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="0.8764117416897663" offset="-0.04685588627241602" />
  </joint>
  <joint name="ring_j1" type="revolute">
    <parent link="ring_l0" />
    <child link="ring_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.99182689731497 -0.12759077459816634" />
    <limit lower="0.055846554179503384" upper="1.2312008902729612" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.191142328322084" offset="0.3552081372933702" />
  </joint>
  <joint name="ring_j2" type="revolute">
    <parent link="ring_l1" />
    <child link="ring_l2" />
    <origin xyz="0.03936631871545928 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9998478648551555 0.017442681691379303" />
    <limit lower="0.06630742968217132" upper="1.2815388713660496" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.333338277270106" offset="0.3758256720203743" />
  </joint>
  <joint name="ring_j3" type="revolute">
    <parent link="ring_l2" />
    <child link="ring_l3" />
    <origin xyz="0.03380342295862657 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9938700565236144 0.11055456004049553" />
    <limit lower="0.05946820336116378" upper="1.0254479909775922" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.444543191663412" offset="0.30550229673762874" />
  </joint>
  <joint name="little_j0" type="revolute">
    <parent link="little_base" />
    <child link="little_l0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="6.123233995736766e-17 0.0 1.0" />
    <limit lower="-0.15014008663604345" upper="0.10641933868513315" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="0.9148535332480977" offset="-0.08479465558738965" />
  </joint>
  <joint name="little_j1" type="revolute">
    <parent link="little_l0" />
    <child link="little_l1" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9977829858958185 -0.06655158192578874" />
    <limit lower="0.17453292519943295" upper="1.5177479795006683" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="4.789709194278004" offset="0.516648466674768" />
  </joint>
  <joint name="little_j2" type="revolute">
    <parent link="little_l1" />
    <child link="little_l2" />
    <origin xyz="0.03494417713978978 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9990866109796456 0.0427310631883467" />
    <limit lower="0.1405953317135604" upper="1.2192515255636212" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.8463308407723535" offset="0.4153279939503688" />
  </joint>
  <joint name="little_j3" type="revolute">
    <parent link="little_l2" />
    <child link="little_l3" />
    <origin xyz="0.022590576118528192 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.9979918282391791 0.06334280359931031" />
    <limit lower="-0.02434122964602022" upper="1.0734441757121604" effort="1.0" velocity="1.0" />
    <mimic joint="middle_j0" multiplier="3.9145428221273377" offset="0.25526362378023343" />
  </joint>
  <joint name="thumb_base" type="fixed">
    <parent link="palm" />
    <child link="thumb_base" />
    <origin xyz="-0.02949380681534191 0.01724767771798146 -0.03704" rpy="-1.2809503635904094 0.2846656712565812 0.5565214894576336" />
  </joint>
  <joint name="thumb_f3" type="fixed">
    <parent link="thumb_l2" />
    <child link="thumb_l3" />
    <origin xyz="0.027224399999999996 0.0 0.0" rpy="0.0 0.31459825603436564 0.0" />
  </joint>
  <joint name="index_base" type="fixed">
    <parent link="palm" />
    <child link="index_base" />
    <origin xyz="0.033798999999999996 0.0203561 -0.011111999999999999" rpy="0.0 0.0 0.19262320818849535" />
  </joint>
  <joint name="middle_base" type="fixed">
    <parent link="palm" />
    <child link="middle_base" />
    <origin xyz="0.03361379999999999 0.0 -0.011111999999999999" rpy="0.0 0.0 0.022404276313856043" />
  </joint>
  <joint name="ring_base" type="fixed">
    <parent link="palm" />
    <child link="ring_base" />
    <origin xyz="0.02676139999999999 -0.0167066 -0.011111999999999999" rpy="0.0 0.0 -0.0355448666032633" />
  </joint>
  <joint name="little_base" type="fixed">
    <parent link="palm" />
    <child link="little_base" />
    <origin xyz="0.019168199999999993 -0.0326022 -0.011111999999999999" rpy="0.0 0.0 -0.2173315523010817" />
  </joint>
  <joint name="thumb_tip_joint" type="fixed">
    <parent link="thumb_l3" />
    <child link="thumb_tip" />
    <origin xyz="0.016459649999999996 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="index_tip_joint" type="fixed">
    <parent link="index_l3" />
    <child link="index_tip" />
    <origin xyz="0.01313300466901918 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="middle_tip_joint" type="fixed">
    <parent link="middle_l3" />
    <child link="middle_tip" />
    <origin xyz="0.01689679698079795 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ring_tip_joint" type="fixed">
    <parent link="ring_l3" />
    <child link="ring_tip" />
    <origin xyz="0.016282348291969794 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="little_tip_joint" type="fixed">
    <parent link="little_l3" />
    <child link="little_tip" />
    <origin xyz="0.013822251644224154 0.0 0.006482" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
