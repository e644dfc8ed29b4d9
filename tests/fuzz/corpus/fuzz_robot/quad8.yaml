# quad8: a four-limbed climber with two links per limb and no torso split: every
# limb hangs straight off the waist (a quadruped-like body seen from the wall).
# Exists to prove the generator knows nothing of patent10.
name: quad8
base:
  name: waist
  nominal: [0.0, 0.9]
dynamics:
  model: kinematic
links:
  - {name: front_right_upper, parent: waist,             length: 0.35, limits: [-3.1416, 3.1416], nominal:  0.7853981633974483}
  - {name: front_right_lower, parent: front_right_upper, length: 0.35, limits: [-2.7, 2.7], nominal:  0.5}
  - {name: front_left_upper,  parent: waist,             length: 0.35, limits: [-3.1416, 3.1416], nominal:  2.356194490192345}
  - {name: front_left_lower,  parent: front_left_upper,  length: 0.35, limits: [-2.7, 2.7], nominal: -0.5}
  - {name: hind_right_upper,  parent: waist,             length: 0.40, limits: [-3.1416, 3.1416], nominal: -0.7853981633974483}
  - {name: hind_right_lower,  parent: hind_right_upper,  length: 0.40, limits: [-2.7, 2.7], nominal: -0.5}
  - {name: hind_left_upper,   parent: waist,             length: 0.40, limits: [-3.1416, 3.1416], nominal: -2.356194490192345}
  - {name: hind_left_lower,   parent: hind_left_upper,   length: 0.40, limits: [-2.7, 2.7], nominal:  0.5}
tips:
  - {name: front_right, link: front_right_lower}
  - {name: front_left,  link: front_left_lower}
  - {name: hind_right,  link: hind_right_lower}
  - {name: hind_left,   link: hind_left_lower}
