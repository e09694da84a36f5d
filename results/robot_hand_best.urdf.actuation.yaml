model: q = coupling @ u + offsets (joint angles and actuator values in degrees; coupling dimensionless)
joints:
- thumb_j0
- thumb_j1
- thumb_j2
- thumb_j3
- index_j0
- index_j1
- index_j2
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
- - 0.3
  - 0.0
  - 0.0
- - 0.387556891316578
  - 0.0
  - 0.0
- - 0.621843832208451
  - 0.0
  - 0.0
- - 1.020957999628635
  - 0.0
  - 0.0
- - 0.0
  - 0.158538490798336
  - 0.0
- - 0.0
  - 0.688578944300233
  - 0.0
- - 0.0
  - 1.041696419712536
  - 0.0
- - 0.0
  - 0.0
  - 0.161322738506654
- - 0.0
  - 0.0
  - 0.796382638158571
- - 0.0
  - 0.0
  - 0.912050975338072
- - 0.0
  - 0.0
  - 0.805829439605235
- - 0.0
  - 0.0
  - 0.176110182947025
- - 0.0
  - 0.0
  - 0.907087200650288
- - 0.0
  - 0.0
  - 0.912580552342135
- - 0.0
  - 0.0
  - 0.7873551841259
- - 0.0
  - 0.0
  - 0.18008143199343
- - 0.0
  - 0.0
  - 1.135890264763142
- - 0.0
  - 0.0
  - 0.946482345185578
- - 0.0
  - 0.0
  - 0.987566768908049
offsets_deg:
- 4.411275768938182
- -7.148313308644795
- 10.0
- 9.312696891774792
- -1.5129476608748966
- 10.0
- 3.640914384524177
- -4.559373746751016
- 10.0
- 5.132310401588278
- -0.6181559812827615
- -6.498610336541754
- 10.0
- 5.373940832523986
- 1.3556884698641838
- -7.51054249125002
- 10.0
- 4.498366310417559
- -1.1738640995762708
ranges_deg:
- - 0.0
  - 63.80833363158314
- - 0.0
  - 75.13835605466596
- - 0.0
  - 70.71504889602306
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
trial: 202
ai: 68.14952367606982
n_actuators: 3
n_joints: 19
sample_seed: 2152
manifold_hash: 1e6cf92f77add6883d314958daee08c628d96a09a0753a431e77afeaa9043cdc
mimic:
  thumb_j1:
    leader: thumb_j0
    multiplier: 1.2918563043885927
    offset: -0.224223281894801
  thumb_j2:
    leader: thumb_j0
    multiplier: 2.0728127740281703
    offset: 0.014944403299172987
  thumb_j3:
    leader: thumb_j0
    multiplier: 3.4031933320954506
    offset: -0.09947900944097371
  index_j1:
    leader: index_j0
    multiplier: 4.343291908689346
    offset: 0.28922153559259495
  index_j2:
    leader: index_j0
    multiplier: 6.57062152204788
    offset: 0.23704923752192975
  middle_j1:
    leader: middle_j0
    multiplier: 4.936580208906642
    offset: 0.5673666451435069
  middle_j2:
    leader: middle_j0
    multiplier: 5.653579797744703
    offset: 0.5394654539874081
  middle_j3:
    leader: middle_j0
    multiplier: 4.995138608882442
    offset: 0.3867047109181792
  ring_j0:
    leader: middle_j0
    multiplier: 1.0916637330686083
    offset: -0.026551822571175124
  ring_j1:
    leader: middle_j0
    multiplier: 5.622810578639365
    offset: 0.6219741704895618
  ring_j2:
    leader: middle_j0
    multiplier: 5.656862515413431
    offset: 0.5439439263962513
  ring_j3:
    leader: middle_j0
    multiplier: 4.880621240467123
    offset: 0.4120419518176709
  little_j0:
    leader: middle_j0
    multiplier: 1.1162805297035192
    offset: -0.042254462207948346
  little_j1:
    leader: middle_j0
    multiplier: 7.041104529206147
    offset: 0.7348364486249604
  little_j2:
    leader: middle_j0
    multiplier: 5.867011395585363
    offset: 0.5453850930189997
  little_j3:
    leader: middle_j0
    multiplier: 6.1216836389577765
    offset: 0.46665181619002405
score_command: handopt score results/robot_hand_best.urdf --tip thumb_tip --tip index_tip --tip middle_tip --tip ring_tip --tip little_tip --actuation results/robot_hand_best.urdf.actuation.yaml --hand-length 185.2 --samples 20000 --seed 2152
