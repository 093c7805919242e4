# The paper's third experiment (Sec. VII): two platforms joined by a beam 3 m long and 0.3 m
# wide (about half the robot's width), so the feet must go one in front of the other.
# Tops at 0.1 m; the floor is forbidden.
name: narrow_path
description: 3 m x 0.3 m beam between two platforms
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0.0, 0.0, 0.0], speed: 0.3}
terrain:
  - {name: start, center: [0.0, 0.0, 0.05], size: [0.8, 0.8, 0.1]}
  - {name: beam, center: [1.9, 0.0, 0.05], size: [3.0, 0.3, 0.1]}
  - {name: goal, center: [3.8, 0.0, 0.05], size: [0.8, 0.8, 0.1]}
goal: {x: 3.7}
