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
- - 0.502170361257485
  - 0.0
  - 0.0
- - 0.58057503655647
  - 0.0
  - 0.0
- - 0.618858616368215
  - 0.0
  - 0.0
- - 0.0
  - 0.218008907939985
  - 0.0
- - 0.0
  - 0.927294116860234
  - 0.0
- - 0.0
  - 0.761935423488206
  - 0.0
- - 0.0
  - 0.767367333502922
  - 0.0
- - 0.0
  - 0.0
  - 0.206802912903824
- - 0.0
  - 0.0
  - 0.96369615687577
- - 0.0
  - 0.0
  - 0.92761649916182
- - 0.0
  - 0.893731048938501
  - 0.0
- - 0.0
  - 0.0
  - 0.181244501084577
- - 0.0
  - 0.0
  - 0.866740441891493
- - 0.0
  - 0.0
  - 0.896146978337082
- - 0.0
  - 0.0
  - 0.712341565658964
- - 0.0
  - 0.0
  - 0.189194375556062
- - 0.0
  - 0.0
  - 0.990525813338904
- - 0.0
  - 0.0
  - 0.795432421863508
- - 0.0
  - 0.0
  - 0.809538858302679
offsets_deg:
- -11.000123352634471
- -0.8686977410227783
- 3.685122765348162
- -3.805686345852983
- 8.704458850593404
- 3.3365745999537744
- 2.6858183495136068
- -4.092477400462165
- -2.4390930495390073
- -2.382398884895263
- -4.890180110824447
- -6.271339775118502
- 3.1997718548301215
- 3.799135871146497
- 3.4072770678189888
- -8.602393299973826
- 10.0
- 8.055519126429335
- -1.3946497268754605
ranges_deg:
- - 0.0
  - 64.27953677541856
- - 0.0
  - 73.85818520275905
- - 0.0
  - 77.69666630945218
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
    multiplier: 1.1561316265313863
    offset: 0.20680219142491893
  thumb_j2:
    leader: thumb_j0
    multiplier: 1.232367865794651
    offset: 0.3009178241649632
  index_j1:
    leader: index_j0
    multiplier: 4.253468932175491
    offset: 0.434444346508978
  index_j2:
    leader: index_j0
    multiplier: 3.494973809501197
    offset: 0.290376513720133
  index_j3:
    leader: index_j0
    multiplier: 3.519889809796984
    offset: 0.28067363903990833
  middle_j1:
    leader: middle_j0
    multiplier: 4.659973804740104
    offset: 0.29027870070792977
  middle_j2:
    leader: middle_j0
    multiplier: 4.4855098322199005
    offset: 0.2788067265821574
  middle_j3:
    leader: index_j0
    multiplier: 4.099516195845229
    offset: 0.18694732476518972
  ring_j0:
    leader: middle_j0
    multiplier: 0.8764117416898604
    offset: -0.04685588627239254
  ring_j1:
    leader: middle_j0
    multiplier: 4.191142328321938
    offset: 0.3552081372932728
  ring_j2:
    leader: middle_j0
    multiplier: 4.333338277270031
    offset: 0.37582567202031136
  ring_j3:
    leader: middle_j0
    multiplier: 3.4445431916630946
    offset: 0.30550229673756935
  little_j0:
    leader: middle_j0
    multiplier: 0.9148535332480945
    offset: -0.08479465558739324
  little_j1:
    leader: middle_j0
    multiplier: 4.789709194277925
    offset: 0.5166484666747451
  little_j2:
    leader: middle_j0
    multiplier: 3.8463308407722065
    offset: 0.41532799395035325
  little_j3:
    leader: middle_j0
    multiplier: 3.914542822127284
    offset: 0.25526362378021916
score_command: handopt score results/robot_hand_best.urdf --tip thumb_tip --tip index_tip --tip middle_tip --tip ring_tip --tip little_tip --palm-frame link --tip-frame link --hand-length 185.2 --samples 20000 --seed 2208
