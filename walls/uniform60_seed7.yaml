# climbmpc wall file (format: walls/README.md)
name: uniform60_seed7
description: "Uniform: 60 holds uniform in x in [-0.7, 0.7], y in [0, 4.1], s in [0.3, 1], seed 7: a random60-like wall from another seed (clusters and holes)"
width: 1.6
height: 4.2
goal_height: 3
generator:
  family: uniform
  seed: 7
  params: {width: 1.6, height: 4.2, goal: 3, s_min: 0.3, s_max: 1, count: 60, margin: 0.1}
  command: "climb walls generate uniform --seed 7 --s_min 0.3 --s_max 1 --count 60 --name uniform60_seed7 --description 'Uniform: 60 holds uniform in x in [-0.7, 0.7], y in [0, 4.1], s in [0.3, 1], seed 7: a random60-like wall from another seed (clusters and holes)'"
holds:
  - {id: 0,  x: -0.064,  y: 0.0113, stability: 0.385}
  - {id: 1,  x: 1e-04,   y: 0.073,  stability: 0.49}
  - {id: 2,  x: 0.2341,  y: 0.0914, stability: 0.685}
  - {id: 3,  x: -0.2845, y: 0.1181, stability: 0.802}
  - {id: 4,  x: -0.2908, y: 0.1772, stability: 0.323}
  - {id: 5,  x: -0.5912, y: 0.1903, stability: 0.305}
  - {id: 6,  x: -0.2969, y: 0.3908, stability: 0.78}
  - {id: 7,  x: -0.173,  y: 0.4615, stability: 0.992}
  - {id: 8,  x: 0.2388,  y: 0.5199, stability: 0.858}
  - {id: 9,  x: -0.0506, y: 0.5473, stability: 0.535}
  - {id: 10, x: 0.5487,  y: 0.5792, stability: 0.339}
  - {id: 11, x: 0.3987,  y: 0.5899, stability: 0.694}
  - {id: 12, x: 0.2035,  y: 0.6616, stability: 0.53}
  - {id: 13, x: -0.5268, y: 0.6918, stability: 0.557}
  - {id: 14, x: -0.6379, y: 0.74,   stability: 0.619}
  - {id: 15, x: -0.117,  y: 0.8151, stability: 0.795}
  - {id: 16, x: -0.2789, y: 0.8934, stability: 0.422}
  - {id: 17, x: 0.1155,  y: 0.8979, stability: 0.532}
  - {id: 18, x: 0.0199,  y: 0.9693, stability: 0.601}
  - {id: 19, x: 0.5132,  y: 1.0972, stability: 0.734}
  - {id: 20, x: 0.2371,  y: 1.1467, stability: 0.413}
  - {id: 21, x: -0.5792, y: 1.1526, stability: 0.351}
  - {id: 22, x: -0.1436, y: 1.265,  stability: 0.883}
  - {id: 23, x: 0.0981,  y: 1.3557, stability: 0.388}
  - {id: 24, x: 0.1327,  y: 1.4314, stability: 0.329}
  - {id: 25, x: 0.2243,  y: 1.637,  stability: 0.526}
  - {id: 26, x: 0.0231,  y: 1.7292, stability: 0.663}
  - {id: 27, x: 0.2843,  y: 1.7791, stability: 0.93}
  - {id: 28, x: -0.2596, y: 2.1442, stability: 0.357}
  - {id: 29, x: 0.599,   y: 2.1662, stability: 0.994}
  - {id: 30, x: -0.3352, y: 2.2211, stability: 0.907}
  - {id: 31, x: 0.0689,  y: 2.3038, stability: 0.764}
  - {id: 32, x: 0.4691,  y: 2.4561, stability: 0.563}
  - {id: 33, x: 0.4443,  y: 2.6458, stability: 0.682}
  - {id: 34, x: -0.6641, y: 2.6547, stability: 0.656}
  - {id: 35, x: -0.5549, y: 2.6759, stability: 0.694}
  - {id: 36, x: -0.0773, y: 2.6779, stability: 0.38}
  - {id: 37, x: 0.2595,  y: 2.6835, stability: 0.923}
  - {id: 38, x: 0.2904,  y: 2.6977, stability: 0.97}
  - {id: 39, x: -0.2367, y: 2.7346, stability: 0.749}
  - {id: 40, x: -0.5494, y: 2.8256, stability: 0.953}
  - {id: 41, x: -0.585,  y: 2.844,  stability: 0.654}
  - {id: 42, x: 0.4867,  y: 2.8645, stability: 0.401}
  - {id: 43, x: 0.6839,  y: 2.9012, stability: 0.947}
  - {id: 44, x: 0.4898,  y: 2.9684, stability: 0.97}
  - {id: 45, x: 0.3051,  y: 3.0986, stability: 0.717}
  - {id: 46, x: -0.1913, y: 3.1619, stability: 0.99}
  - {id: 47, x: 0.1676,  y: 3.1821, stability: 0.484}
  - {id: 48, x: -0.5655, y: 3.2371, stability: 0.673}
  - {id: 49, x: -0.4622, y: 3.4333, stability: 0.708}
  - {id: 50, x: -0.6482, y: 3.5562, stability: 0.571}
  - {id: 51, x: -0.1689, y: 3.5952, stability: 0.33}
  - {id: 52, x: 0.4655,  y: 3.6929, stability: 0.48}
  - {id: 53, x: 0.5003,  y: 3.7253, stability: 0.505}
  - {id: 54, x: 0.3507,  y: 3.8713, stability: 0.853}
  - {id: 55, x: 0.3561,  y: 3.8921, stability: 0.382}
  - {id: 56, x: 0.2164,  y: 3.9589, stability: 0.437}
  - {id: 57, x: -0.3803, y: 3.9645, stability: 0.594}
  - {id: 58, x: -0.6867, y: 4.0017, stability: 0.491}
  - {id: 59, x: -0.2744, y: 4.0806, stability: 0.996}
