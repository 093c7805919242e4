# Stepping stones that bend: the goal is 2 m ahead and 1 m to the left of the start, and
# the stones curve toward it (their line turns by 0.62 rad over the first 1.5 m). The robot
# must turn while it crosses: the controller steers toward the goal pose, the planner's
# yaw cost and reachable region turn the feet (issue 10, "goals anywhere, and turning").
# One stone per footstep, left (+y of the line) first; stones 0.30 x 0.28 m, tops 9-12 cm,
# yawed along the line. The floor is forbidden.
name: bend_stones
description: stepping stones bending 0.62 rad to a goal 2 m ahead and 1 m left
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0.0, 0.0, 0.0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0.0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1, center: [0.293, 0.105, 0.050], size: [0.30, 0.28, 0.10], yaw: 0.07}
  - {name: s2, center: [0.597, -0.055, 0.055], size: [0.30, 0.28, 0.11], yaw: 0.20}
  - {name: s3, center: [0.805, 0.209, 0.045], size: [0.30, 0.28, 0.09], yaw: 0.33}
  - {name: s4, center: [1.140, 0.133, 0.060], size: [0.30, 0.28, 0.12], yaw: 0.46}
  - {name: s5, center: [1.272, 0.442, 0.050], size: [0.30, 0.28, 0.10], yaw: 0.59}
  - {name: s6, center: [1.615, 0.440, 0.055], size: [0.30, 0.28, 0.11], yaw: 0.62}
  - {name: s7, center: [1.718, 0.759, 0.050], size: [0.30, 0.28, 0.10], yaw: 0.62}
  - {name: goal, center: [2.23, 0.98, 0.05], size: [0.60, 0.70, 0.10], yaw: 0.62}
goal: {x: 2.0, y: 1.0, radius: 0.3}
