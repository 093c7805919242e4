# The paper's second experiment (Sec. VII): during the swing onto it, the stone the foot is
# about to land on is pulled about 8 cm (by a rope in the paper; a mocap body here). Here s4
# moves 8 cm forward, so a foot landing where it was planned would hang 4 cm off the stone's
# back edge: the planner must replan and the controller retarget the swing.
# Regular stones, one per footstep, left (+y) first: step k lands on stone s<k> (step 1 =
# the first step off the start platform), 0.3 m apart at 0.3 m/s. The floor is forbidden.
name: moving_stone
description: stone s4 pulled 8 cm forward early in the swing onto it
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0.0, 0.0, 0.0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0.0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1,  center: [0.3,  0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s2,  center: [0.6, -0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s3,  center: [0.9,  0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s4,  center: [1.2, -0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s5,  center: [1.5,  0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s6,  center: [1.8, -0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s7,  center: [2.1,  0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s8,  center: [2.4, -0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s9,  center: [2.7,  0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: s10, center: [3.0, -0.1, 0.05], size: [0.3, 0.28, 0.1]}
  - {name: goal, center: [3.6, 0.0, 0.05], size: [0.7, 0.7, 0.1]}
events:
  - {when: {step: 4, phase: swing, fraction: 0.3}, move: s4, by: [0.08, 0.0, 0.0], over_s: 0.1}
goal: {x: 3.5}
