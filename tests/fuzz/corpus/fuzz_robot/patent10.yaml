# patent10: the reference robot of the patent (JP2019-136817A) and of
# shared/spec/climbing-nmpc.md section 2. Ten links, four limb tips.
# Angles in radians, lengths in metres. A link's joint angle is relative to its
# parent; links hanging off the waist have absolute angles (from +x, CCW).
# Joint limits are this project's choice (the patent gives none): wide enough not
# to bind in the reference climbs, tight enough to keep knees and elbows plausible.
name: patent10
base:
  name: waist
  nominal: [0.0, 0.9]           # waist position of the nominal start pose (m)
dynamics:
  model: kinematic              # xdot = u (patent: dynamics ignored)
links:
  - {name: torso,           parent: waist,           length: 0.35, limits: [0.5236, 2.6180], nominal:  1.5707963267948966}
  - {name: right_upper_arm, parent: torso,           length: 0.30, limits: [-3.1416, 3.1416], nominal: -0.7853981633974483}
  - {name: right_forearm,   parent: right_upper_arm, length: 0.30, limits: [-2.7, 2.7],     nominal:  0.7853981633974483}
  - {name: left_upper_arm,  parent: torso,           length: 0.30, limits: [-3.1416, 3.1416], nominal:  0.7853981633974483}
  - {name: left_forearm,    parent: left_upper_arm,  length: 0.30, limits: [-2.7, 2.7],     nominal: -0.7853981633974483}
  - {name: pelvis,          parent: waist,           length: 0.10, limits: [-2.6180, -0.5236], nominal: -1.5707963267948966}
  - {name: right_thigh,     parent: pelvis,          length: 0.40, limits: [-2.5, 2.5],     nominal:  0.4}
  - {name: right_shank,     parent: right_thigh,     length: 0.40, limits: [-2.7, 2.7],     nominal: -0.4}
  - {name: left_thigh,      parent: pelvis,          length: 0.40, limits: [-2.5, 2.5],     nominal: -0.4}
  - {name: left_shank,      parent: left_thigh,      length: 0.40, limits: [-2.7, 2.7],     nominal:  0.4}
tips:
  - {name: right_hand, link: right_forearm}
  - {name: left_hand,  link: left_forearm}
  - {name: right_foot, link: right_shank}
  - {name: left_foot,  link: left_shank}
