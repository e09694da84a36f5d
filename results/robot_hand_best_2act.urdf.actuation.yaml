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
- - 0.554119958812589
  - 0.0
- - 0.467577771417808
  - 0.0
- - 0.486174597459065
  - 0.0
- - 0.609846342899252
  - 0.0
- - 0.0
  - 0.193615175718896
- - 0.0
  - 0.89462150733932
- - 0.0
  - 0.862837331991012
- - 0.0
  - 0.836111729545152
- - 0.0
  - 0.155070132859017
- - 0.0
  - 1.058236953579395
- - 0.0
  - 1.014333490272452
- - 0.0
  - 0.946985078403997
- - 0.0
  - 0.201179014838877
- - 0.0
  - 1.059654025517455
- - 0.0
  - 0.948277488515796
- - 0.0
  - 0.88790058869713
- - 0.0
  - 0.206004496960051
- - 0.0
  - 1.17984665111629
- - 0.0
  - 0.965075554349934
- - 0.0
  - 0.937068721459982
offsets_deg:
- -9.501477242666397
- -1.7959475177308375
- -1.427061423682673
- -1.4200534041721156
- -3.514525926371727
- 2.867683432040746
- -0.5288067185007392
- -2.8919136350224157
- -5.803349496291667
- 0.1605748455971856
- -4.899558378461222
- -9.601707174238836
- -6.4608990690709085
- 8.34354354491986
- 0.73022803247353
- -5.064123358465853
- -8.145115542163207
- 10.0
- 1.2267070073170068
- -2.791204075709633
ranges_deg:
- - 0.0
  - 60.56198600752099
- - 0.0
  - 76.77640852333437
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
study: two_drives
trial: 150
ai: 46.58525511538733
n_actuators: 2
n_joints: 20
sample_seed: 11
manifold_hash: 3ecb8d00c97e909dd7dcb99ab9d21064f72788998c2cf4fb2f85a23703fb2200
mimic_only: true
frames:
  palm: link
  tips: link
mimic:
  thumb_j1:
    leader: thumb_j0
    multiplier: 0.8438204832393509
    offset: 0.10858729305258938
  thumb_j2:
    leader: thumb_j0
    multiplier: 0.8773814942542008
    offset: 0.12059106160747218
  thumb_j3:
    leader: thumb_j0
    multiplier: 1.1005673648826482
    offset: 0.15772474768788658
  index_j1:
    leader: index_j0
    multiplier: 4.620616664048045
    offset: 0.3334793706628977
  index_j2:
    leader: index_j0
    multiplier: 4.456455072735314
    offset: 0.26412975445918996
  index_j3:
    leader: index_j0
    multiplier: 4.31842042567509
    offset: 0.21441870616632108
  middle_j0:
    leader: index_j0
    multiplier: 0.800919309569819
    offset: -0.05215912661061592
  middle_j1:
    leader: index_j0
    multiplier: 5.4656715293630596
    offset: 0.3380671195188602
  middle_j2:
    leader: index_j0
    multiplier: 5.238915216775844
    offset: 0.2358418908302919
  middle_j3:
    leader: index_j0
    multiplier: 4.89106845518606
    offset: 0.13243697500334906
  ring_j0:
    leader: index_j0
    multiplier: 1.039066354648578
    offset: -0.04902758022162046
  ring_j1:
    leader: index_j0
    multiplier: 5.472990542104693
    offset: 0.4813358145103352
  ring_j2:
    leader: index_j0
    multiplier: 4.897743604006392
    offset: 0.31317271641933536
  ring_j3:
    leader: index_j0
    multiplier: 4.585903896222718
    offset: 0.1929139436550339
  little_j0:
    leader: index_j0
    multiplier: 1.0639894119619142
    offset: -0.0768939214350352
  little_j1:
    leader: index_j0
    multiplier: 6.093771558636888
    offset: 0.5483251715781722
  little_j2:
    leader: index_j0
    multiplier: 4.984503672124847
    offset: 0.3271597760322791
  little_j3:
    leader: index_j0
    multiplier: 4.839851617935594
    offset: 0.24816103448022095
score_command: handopt score results/robot_hand_best_2act.urdf --tip thumb_tip --tip index_tip --tip middle_tip --tip ring_tip --tip little_tip --palm-frame link --tip-frame link --hand-length 185.2 --samples 20000 --seed 11
