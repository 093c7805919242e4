# The paper's first experiment (Sec. VII): three metres of scattered stepping stones, up to
# 0.3 m apart edge to edge, walked at 0.3 m/s. One stone per footstep, left (+y) first:
# stone s<k> is for step k (step 1 = the first step off the start platform). Stones are
# 0.26-0.33 m (the 0.22 x 0.12 m foot covers about half), tops 0.08-0.13 m above the floor,
# yawed up to 0.2 rad. The floor is forbidden: touching it is a misstep.
name: stepping_stones
description: 3 m of scattered stones, gaps up to 0.3 m
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0.0, 0.0, 0.0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0.0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1,  center: [0.30,  0.11, 0.050], size: [0.30, 0.28, 0.10]}
  - {name: s2,  center: [0.57, -0.09, 0.060], size: [0.28, 0.30, 0.12], yaw: -0.15}
  - {name: s3,  center: [0.86,  0.12, 0.045], size: [0.32, 0.26, 0.09], yaw: 0.05}
  - {name: s4,  center: [1.13, -0.10, 0.055], size: [0.30, 0.30, 0.11], yaw: 0.2}
  - {name: s5,  center: [1.42,  0.09, 0.065], size: [0.26, 0.28, 0.13], yaw: -0.1}
  - {name: s6,  center: [1.70, -0.12, 0.050], size: [0.33, 0.28, 0.10]}
  - {name: s7,  center: [1.98,  0.10, 0.040], size: [0.30, 0.30, 0.08], yaw: 0.15}
  - {name: s8,  center: [2.27, -0.09, 0.055], size: [0.28, 0.27, 0.11], yaw: -0.2}
  - {name: s9,  center: [2.55,  0.11, 0.060], size: [0.31, 0.29, 0.12], yaw: 0.1}
  - {name: s10, center: [2.83, -0.10, 0.050], size: [0.29, 0.30, 0.10], yaw: -0.05}
  - {name: s11, center: [3.11,  0.10, 0.045], size: [0.30, 0.28, 0.09]}
  - {name: goal, center: [3.60, 0.0, 0.05], size: [0.70, 0.70, 0.10]}
goal: {x: 3.5}
