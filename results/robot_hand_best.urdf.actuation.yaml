model: q = coupling @ u + offsets (joint angles and actuator values in degrees; coupling dimensionless)
joints:
- thumb_j0
- thumb_j1
- thumb_j2
- index_j0
- index_j1
- index_j2
- index_j3
- middle_j0
- middle_j1
- middle_j2
- middle_j3
- ring_j0
- ring_j1
- ring_j2
- ring_j3
- little_j0
- little_j1
- little_j2
- little_j3
names:
- a0
- a1
- a2
coupling:
- - 0.502170361257528
  - 0.0
  - 0.0
- - 0.580575036556453
  - 0.0
  - 0.0
- - 0.618858616368201
  - 0.0
  - 0.0
- - 0.0
  - 0.218008907939996
  - 0.0
- - 0.0
  - 0.927294116860345
  - 0.0
- - 0.0
  - 0.761935423488301
  - 0.0
- - 0.0
  - 0.767367333503022
  - 0.0
- - 0.0
  - 0.0
  - 0.206802912903824
- - 0.0
  - 0.0
  - 0.963696156875818
- - 0.0
  - 0.0
  - 0.927616499161869
- - 0.0
  - 0.893731048938601
  - 0.0
- - 0.0
  - 0.0
  - 0.181244501084557
- - 0.0
  - 0.0
  - 0.866740441891522
- - 0.0
  - 0.0
  - 0.896146978337096
- - 0.0
  - 0.0
  - 0.712341565659028
- - 0.0
  - 0.0
  - 0.189194375556062
- - 0.0
  - 0.0
  - 0.990525813338918
- - 0.0
  - 0.0
  - 0.795432421863537
- - 0.0
  - 0.0
  - 0.809538858302689
offsets_deg:
- -11.000123352630663
- -0.8686977410199823
- 3.6851227653512098
- -3.8056863458531627
- 8.70445885059507
- 3.3365745999551635
- 2.685818349515113
- -4.092477400462373
- -2.4390930495383287
- -2.382398884895064
- -4.890180110822945
- -6.271339775119644
- 3.199771854834232
- 3.799135871148898
- 3.407277067820381
- -8.602393299973823
- 10.0
- 8.055519126428827
- -1.3946497268756772
ranges_deg:
- - 0.0
  - 64.27953677541812
- - 0.0
  - 73.85818520276814
- - 0.0
  - 77.69666630945602
sampling:
  scheme: random
  n: 20000
hand_length_mm: 185.2
tips:
- thumb_tip
- index_tip
- middle_tip
- ring_tip
- little_tip
study: faithful_hand
trial: 202
ai: 65.33799176937298
n_actuators: 3
n_joints: 19
sample_seed: 2208
manifold_hash: 3ecb8d00c97e909dd7dcb99ab9d21064f72788998c2cf4fb2f85a23703fb2200
mimic_only: true
frames:
  palm: link
  tips: link
mimic:
  thumb_j1:
    leader: thumb_j0
    multiplier: 1.156131626531253
    offset: 0.20680219142486528
  thumb_j2:
    leader: thumb_j0
    multiplier: 1.2323678657945154
    offset: 0.3009178241649084
  index_j1:
    leader: index_j0
    multiplier: 4.253468932175794
    offset: 0.4344443465090405
  index_j2:
    leader: index_j0
    multiplier: 3.494973809501463
    offset: 0.2903765137201859
  index_j3:
    leader: index_j0
    multiplier: 3.519889809797268
    offset: 0.2806736390399645
  middle_j1:
    leader: middle_j0
    multiplier: 4.659973804740345
    offset: 0.2902787007079758
  middle_j2:
    leader: middle_j0
    multiplier: 4.4855098322201465
    offset: 0.2788067265821947
  middle_j3:
    leader: index_j0
    multiplier: 4.099516195845488
    offset: 0.18694732476524595
  ring_j0:
    leader: middle_j0
    multiplier: 0.8764117416897663
    offset: -0.04685588627241602
  ring_j1:
    leader: middle_j0
    multiplier: 4.191142328322084
    offset: 0.3552081372933702
  ring_j2:
    leader: middle_j0
    multiplier: 4.333338277270106
    offset: 0.3758256720203743
  ring_j3:
    leader: middle_j0
    multiplier: 3.444543191663412
    offset: 0.30550229673762874
  little_j0:
    leader: middle_j0
    multiplier: 0.9148535332480977
    offset: -0.08479465558738965
  little_j1:
    leader: middle_j0
    multiplier: 4.789709194278004
    offset: 0.516648466674768
  little_j2:
    leader: middle_j0
    multiplier: 3.8463308407723535
    offset: 0.4153279939503688
  little_j3:
    leader: middle_j0
    multiplier: 3.9145428221273377
    offset: 0.25526362378023343
score_command: handopt score results/robot_hand_best.urdf --tip thumb_tip --tip index_tip --tip middle_tip --tip ring_tip --tip little_tip --palm-frame link --tip-frame link --hand-length 185.2 --samples 20000 --seed 2208
