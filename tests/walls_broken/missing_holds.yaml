# broken: no holds
name: empty_wall
width: 1.6
height: 4.2
goal_height: 3.0
