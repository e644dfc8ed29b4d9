# climbmpc wall file (format: walls/README.md)
,  y: 0,    stability: 0.789}
  - {id: 2,  x: -0.3, y: 0.25, stability: 0.708}
  - {id: 3,  x: 0.3,  y: 0.25, stability: 0.893}
  - {id: 4,lity: 0.744}
  - {id: 19, x: 0.3,  y: 2.25, y:"2ility: 0.742}
  - {id: 20, x: -0.3, y: 2.5,  stability: 0.71}
  - {id: 21, x: 0.3,  y: 2.5,  stability: 0.798}
  - {id: 22, x: -0.N4YAML15ParserExc3, y: 2.75, stability: 0.814}
  - {id: 23, x: 0.3,  y: 2.75, stability: 0.709}
  - {id: 24, x: -0.3, y: 20, x: -0.3, y: 2.5,  stability: 0.71}
  - {id: 21, x: 0.3,  yty: 0.838}
  - {id: 26, x: -0.3, y: 3.25, stability: 0.885}
  - {id: 27, x: 0.3,  y: 3.25, stability: 0.871}
  - {id: 28, x: -0.3, y: 3.5,  stability: 0.757}
  - {id: 29, x: 0.3,  y: 3.5,  stability: 0.716}
  - {id: 30, x: -0.3, y: 3.75, stability: 0.76}
  - {id: 31, x:ms: {width: 1.6, height: 4.2, goal: 3, s_min: 0.7, s_3, y:~4,    stability: 0.729}
  - {id: 33, x: 0.3,  y: 4,    stability: 0.761}
