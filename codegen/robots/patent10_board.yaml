# patent10_board: patent10 (patent10.yaml) at a person's size, for boards set for
# people such as the MoonBoard. Every link is 1.25 times patent10's; joint limits and
# the nominal pose's angles are patent10's. Why 1.25 (README "A robot for the board"):
# a person of about 1.8 m reaches about 2.3 m standing with the arms up, and so does
# this robot (feet to waist 1.125 m, torso 0.44 m, shoulder to hand 0.75 m), while
# patent10 reaches 1.85 m; moves on the MoonBoard are 0.4-0.9 m from hold to hold,
# drawn for that reach (patent10 was drawn for a 0.3 m grid).
name: patent10_board
base:
  name: waist
  nominal: [0.0, 1.125]         # waist position of the nominal start pose (m)
dynamics:
  model: kinematic              # xdot = u (patent: dynamics ignored)
links:
  - {name: torso,           parent: waist,           length: 0.4375, limits: [0.5236, 2.6180], nominal:  1.5707963267948966}
  - {name: right_upper_arm, parent: torso,           length: 0.375,  limits: [-3.1416, 3.1416], nominal: -0.7853981633974483}
  - {name: right_forearm,   parent: right_upper_arm, length: 0.375,  limits: [-2.7, 2.7],     nominal:  0.7853981633974483}
  - {name: left_upper_arm,  parent: torso,           length: 0.375,  limits: [-3.1416, 3.1416], nominal:  0.7853981633974483}
  - {name: left_forearm,    parent: left_upper_arm,  length: 0.375,  limits: [-2.7, 2.7],     nominal: -0.7853981633974483}
  - {name: pelvis,          parent: waist,           length: 0.125,  limits: [-2.6180, -0.5236], nominal: -1.5707963267948966}
  - {name: right_thigh,     parent: pelvis,          length: 0.5,    limits: [-2.5, 2.5],     nominal:  0.4}
  - {name: right_shank,     parent: right_thigh,     length: 0.5,    limits: [-2.7, 2.7],     nominal: -0.4}
  - {name: left_thigh,      parent: pelvis,          length: 0.5,    limits: [-2.5, 2.5],     nominal: -0.4}
  - {name: left_shank,      parent: left_thigh,      length: 0.5,    limits: [-2.7, 2.7],     nominal:  0.4}
tips:
  - {name: right_hand, link: right_forearm}
  - {name: left_hand,  link: left_forearm}
  - {name: right_foot, link: right_shank}
  - {name: left_foot,  link: left_shank}
