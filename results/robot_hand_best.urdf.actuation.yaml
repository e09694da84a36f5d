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
- - 0.502170361256647
  - 0.0
  - 0.0
- - 0.580575036556571
  - 0.0
  - 0.0
- - 0.618858616368326
  - 0.0
  - 0.0
- - 0.0
  - 0.218008907939863
  - 0.0
- - 0.0
  - 0.92729411685871
  - 0.0
- - 0.0
  - 0.761935423486917
  - 0.0
- - 0.0
  - 0.767367333501564
  - 0.0
- - 0.0
  - 0.0
  - 0.206802912903826
- - 0.0
  - 0.0
  - 0.96369615687494
- - 0.0
  - 0.0
  - 0.927616499161026
- - 0.0
  - 0.893731048937128
  - 0.0
- - 0.0
  - 0.0
  - 0.181244501084759
- - 0.0
  - 0.0
  - 0.866740441891014
- - 0.0
  - 0.0
  - 0.896146978336729
- - 0.0
  - 0.0
  - 0.712341565658279
- - 0.0
  - 0.0
  - 0.189194375556047
- - 0.0
  - 0.0
  - 0.990525813338825
- - 0.0
  - 0.0
  - 0.795432421863114
- - 0.0
  - 0.0
  - 0.809538858302563
offsets_deg:
- -11.000123352655269
- -0.8686977410517898
- 3.6851227653180167
- -3.805686345847887
- 8.704458850595021
- 3.3365745999610965
- 2.6858183495099226
- -4.092477400459472
- -2.439093049535032
- -2.3823988848923108
- -4.890180110843065
- -6.271339775103915
- 3.1997718548003107
- 3.799135871131099
- 3.407277067811229
- -8.602393299974086
- 10.0
- 8.0555191264427
- -1.3946497268698972
ranges_deg:
- - 0.0
  - 64.2795367754178
- - 0.0
  - 73.85818520263422
- - 0.0
  - 77.69666630939629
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
    multiplier: 1.1561316265335184
    offset: 0.2068021914252416
  thumb_j2:
    leader: thumb_j0
    multiplier: 1.2323678657969277
    offset: 0.3009178241653215
  index_j1:
    leader: index_j0
    multiplier: 4.2534689321708905
    offset: 0.4344443465083223
  index_j2:
    leader: index_j0
    multiplier: 3.4949738094972482
    offset: 0.29037651371968765
  index_j3:
    leader: index_j0
    multiplier: 3.5198898097927303
    offset: 0.2806736390392484
  middle_j1:
    leader: middle_j0
    multiplier: 4.659973804736058
    offset: 0.2902787007074912
  middle_j2:
    leader: middle_j0
    multiplier: 4.485509832216035
    offset: 0.278806726581722
  middle_j3:
    leader: index_j0
    multiplier: 4.099516195841236
    offset: 0.18694732476423492
  ring_j0:
    leader: middle_j0
    multiplier: 0.8764117416907327
    offset: -0.04685588627211683
  ring_j1:
    leader: middle_j0
    multiplier: 4.191142328319591
    offset: 0.35520813729238787
  ring_j2:
    leader: middle_j0
    multiplier: 4.333338277268293
    offset: 0.3758256720197148
  ring_j3:
    leader: middle_j0
    multiplier: 3.444543191659759
    offset: 0.3055022967370337
  little_j0:
    leader: middle_j0
    multiplier: 0.9148535332480159
    offset: -0.08479465558744638
  little_j1:
    leader: middle_j0
    multiplier: 4.789709194277508
    offset: 0.5166484666744902
  little_j2:
    leader: middle_j0
    multiplier: 3.8463308407702756
    offset: 0.41532799395026787
  little_j3:
    leader: middle_j0
    multiplier: 3.914542822126697
    offset: 0.2552636237800903
score_command: handopt score results/robot_hand_best.urdf --tip thumb_tip --tip index_tip --tip middle_tip --tip ring_tip --tip little_tip --palm-frame link --tip-frame link --hand-length 185.2 --samples 20000 --seed 2208
