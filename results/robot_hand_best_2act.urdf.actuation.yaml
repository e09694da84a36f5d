model: q = coupling @ u + offsets (joint angles and actuator values in degrees; coupling dimensionless)
joints:
- thumb_j0
- thumb_j1
- thumb_j2
- thumb_j3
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
coupling:
- - 0.590250014758797
  - 0.0
- - 0.542215191370519
  - 0.0
- - 0.741724822265884
  - 0.0
- - 1.157601376072971
  - 0.0
- - 0.0
  - 0.159985305442056
- - 0.0
  - 1.008139710920378
- - 0.0
  - 1.197105739005059
- - 1.180256746042163
  - 0.0
- - 0.0
  - 0.179172590649218
- - 0.0
  - 0.84031627636409
- - 0.0
  - 0.924086763791663
- - 0.0
  - 0.929969749666119
- - 0.0
  - 0.191463671006371
- - 0.0
  - 0.833852532066497
- - 0.0
  - 0.916474741761432
- - 0.0
  - 0.851140612517602
- - 0.0
  - 0.1
- - 0.0
  - 1.052036732318768
- - 0.0
  - 0.930927129583136
- - 0.0
  - 0.95133147473721
offsets_deg:
- 0.35966022454973157
- -5.933272408500146
- 6.221636990108578
- 7.747737279678753
- -4.43074869400111
- -8.584687970453894
- -10.283559726279295
- -14.755447193468527
- -5.5067597252655265
- 5.0950154492698445
- 2.8517095055650152
- -4.7752460183666035
- -7.694750262886693
- 10.0
- 3.472959918627037
- -1.939000229059811
- -7.111433557137062
- 10.0
- 0.8686771894330754
- -1.8764951899076223
ranges_deg:
- - 0.0
  - 65.45424411021025
- - 0.0
  - 76.95745233990885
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
study: robot_hand
trial: 201
ai: 54.36014745111431
n_actuators: 2
n_joints: 20
sample_seed: 2168
manifold_hash: 1e6cf92f77add6883d314958daee08c628d96a09a0753a431e77afeaa9043cdc
mimic:
  thumb_j1:
    leader: thumb_j0
    multiplier: 0.9186195303901739
    offset: -0.10932154808445996
  thumb_j2:
    leader: thumb_j0
    multiplier: 1.2566282146879528
    offset: 0.10069987446319659
  thumb_j3:
    leader: thumb_j0
    multiplier: 1.961205162436159
    offset: 0.1229125399884103
  index_j1:
    leader: index_j0
    multiplier: 6.301451924817612
    offset: 0.33746747282367745
  index_j2:
    leader: index_j0
    multiplier: 7.482598077975545
    offset: 0.3991559610463837
  index_j3:
    leader: thumb_j0
    multiplier: 1.999587829785096
    offset: -0.27008305904630603
  middle_j0:
    leader: index_j0
    multiplier: 1.1199315471764424
    offset: -0.009505490454467205
  middle_j1:
    leader: index_j0
    multiplier: 5.252459118305953
    offset: 0.495103514937275
  middle_j2:
    leader: index_j0
    multiplier: 5.776072753921463
    offset: 0.49644208627903075
  middle_j3:
    leader: index_j0
    multiplier: 5.812844792817163
    offset: 0.36617022465064536
  ring_j0:
    leader: index_j0
    multiplier: 1.196757855212622
    offset: -0.04175206235428884
  ring_j1:
    leader: index_j0
    multiplier: 5.212057005876108
    offset: 0.5775873031675697
  ring_j2:
    leader: index_j0
    multiplier: 5.728493246483591
    offset: 0.503605573295151
  ring_j3:
    leader: index_j0
    multiplier: 5.320117433071819
    offset: 0.37756887720702387
  little_j0:
    leader: index_j0
    multiplier: 0.6250574058891822
    offset: -0.07578152019602853
  little_j1:
    leader: index_j0
    multiplier: 6.5758335080330115
    offset: 0.6830497125665274
  little_j2:
    leader: index_j0
    multiplier: 5.818828966890974
    offset: 0.4651380304375823
  little_j3:
    leader: index_j0
    multiplier: 5.946367837399704
    offset: 0.4270884617969813
score_command: handopt score results/robot_hand_best_2act.urdf --tip thumb_tip --tip index_tip --tip middle_tip --tip ring_tip --tip little_tip --actuation results/robot_hand_best_2act.urdf.actuation.yaml --hand-length 185.2 --samples 20000 --seed 2168
