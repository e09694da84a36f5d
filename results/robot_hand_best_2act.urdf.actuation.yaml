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
- - 0.554119958812399
  - 0.0
- - 0.467577771417725
  - 0.0
- - 0.486174597459058
  - 0.0
- - 0.609846342899184
  - 0.0
- - 0.0
  - 0.193615175718922
- - 0.0
  - 0.89462150733956
- - 0.0
  - 0.86283733199126
- - 0.0
  - 0.83611172954538
- - 0.0
  - 0.155070132859085
- - 0.0
  - 1.058236953579434
- - 0.0
  - 1.014333490272513
- - 0.0
  - 0.946985078404052
- - 0.0
  - 0.201179014838876
- - 0.0
  - 1.059654025517573
- - 0.0
  - 0.948277488515942
- - 0.0
  - 0.887900588697283
- - 0.0
  - 0.206004496960045
- - 0.0
  - 1.179846651116337
- - 0.0
  - 0.965075554350106
- - 0.0
  - 0.937068721460132
offsets_deg:
- -9.501477242674785
- -1.7959475177249118
- -1.427061423674136
- -1.4200534041642676
- -3.5145259263736826
- 2.867683432051418
- -0.5288067184906248
- -2.89191363501347
- -5.803349496292395
- 0.16057484559742718
- -4.899558378462292
- -9.601707174241133
- -6.460899069072269
- 8.343543544928348
- 0.7302280324742902
- -5.064123358474534
- -8.145115542163158
- 10.0
- 1.2267070073204849
- -2.7912040757038104
ranges_deg:
- - 0.0
  - 60.56198600751238
- - 0.0
  - 76.77640852336043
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
    multiplier: 0.8438204832394904
    offset: 0.10858729305283947
  thumb_j2:
    leader: thumb_j0
    multiplier: 0.8773814942544883
    offset: 0.12059106160779731
  thumb_j3:
    leader: thumb_j0
    multiplier: 1.1005673648829029
    offset: 0.1577247476882269
  index_j1:
    leader: index_j0
    multiplier: 4.620616664048667
    offset: 0.3334793706632798
  index_j2:
    leader: index_j0
    multiplier: 4.456455072735999
    offset: 0.26412975445956066
  index_j3:
    leader: index_j0
    multiplier: 4.318420425675696
    offset: 0.21441870616666178
  middle_j0:
    leader: index_j0
    multiplier: 0.800919309570063
    offset: -0.05215912661058632
  middle_j1:
    leader: index_j0
    multiplier: 5.465671529362535
    offset: 0.33806711951901885
  middle_j2:
    leader: index_j0
    multiplier: 5.238915216775462
    offset: 0.23584189083042867
  middle_j3:
    leader: index_j0
    multiplier: 4.891068455185692
    offset: 0.13243697500345336
  ring_j0:
    leader: index_j0
    multiplier: 1.0390663546484327
    offset: -0.049027580221617656
  ring_j1:
    leader: index_j0
    multiplier: 5.472990542104576
    offset: 0.481335814510663
  ring_j2:
    leader: index_j0
    multiplier: 4.897743604006494
    offset: 0.3131727164195221
  ring_j3:
    leader: index_j0
    multiplier: 4.585903896222894
    offset: 0.1929139436550497
  little_j0:
    leader: index_j0
    multiplier: 1.063989411961743
    offset: -0.07689392143500852
  little_j1:
    leader: index_j0
    multiplier: 6.093771558636316
    offset: 0.5483251715783451
  little_j2:
    leader: index_j0
    multiplier: 4.984503672125073
    offset: 0.3271597760325239
  little_j3:
    leader: index_j0
    multiplier: 4.839851617935727
    offset: 0.248161034480496
score_command: handopt score results/robot_hand_best_2act.urdf --tip thumb_tip --tip index_tip --tip middle_tip --tip ring_tip --tip little_tip --palm-frame link --tip-frame link --hand-length 185.2 --samples 20000 --seed 11
