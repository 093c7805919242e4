# Course family 'moving', seed 1: footfall scenario generate --family moving --seed 1 --out DIR
# moving: regular stones, 1-2 pulled 4-8 cm during the swing onto them.
# Made by footfall::sim::GenerateCourse (components/sim/src/course_families.cpp; the families'
# ranges and why they are walkable: docs/scenarios.md). The robot starts at the origin, left foot
# first; the floor is forbidden; the goal is the goal platform's centre.
# Parameters (defaults of the family):
#   length_m = 3  (terrain length along x between the platforms, m; allowed 1 .. 6)
#   speed_mps = 0.3  (commanded walking speed, m/s; allowed 0.1 .. 0.5)
#   time_limit_s = 40  (time limit, s; allowed 10 .. 600)
#   goal_radius_m = 0.3  (point goal radius around the goal platform's centre, m; allowed 0.1 .. 0.35)
#   min_step_m = 0.28  (x distance between consecutive stones, lower end, m; allowed 0.24 .. 0.31)
#   max_step_m = 0.3  (x distance between consecutive stones, upper end, m; allowed 0.24 .. 0.31)
#   lateral_offset_m = 0.12  (stone centres at y = +-this, m; allowed 0.08 .. 0.14)
#   min_length_m = 0.28  (stone size along x, lower end, m; allowed 0.26 .. 0.4)
#   max_length_m = 0.32  (stone size along x, upper end, m; allowed 0.26 .. 0.4)
#   min_width_m = 0.22  (stone size along y, lower end, m; allowed 0.18 .. 0.3)
#   max_width_m = 0.24  (stone size along y, upper end, m; allowed 0.18 .. 0.3)
#   mid_top_m = 0.1  (middle of the stone tops, m; allowed 0.06 .. 0.2)
#   top_range_m = 0.015  (tops within +-this of mid_top_m, m; allowed 0 .. 0.03)
#   min_events = 1  (scripted stone moves, lower end; allowed 1 .. 3)
#   max_events = 2  (scripted stone moves, upper end; allowed 1 .. 3)
#   min_move_m = 0.04  (|move along x|, lower end, m; allowed 0 .. 0.1)
#   max_move_m = 0.08  (|move along x|, upper end, m; allowed 0 .. 0.1)
#   max_lateral_move_m = 0.03  (+- move along y, m; allowed 0 .. 0.05)
#   min_fraction = 0.1  (of the swing onto the stone, lower end; allowed 0 .. 0.6)
#   max_fraction = 0.4  (of the swing onto the stone, upper end; allowed 0 .. 0.6)
#   min_over_s = 0.05  (duration of the pull, lower end, s; allowed 0 .. 0.3)
#   max_over_s = 0.15  (duration of the pull, upper end, s; allowed 0 .. 0.3)
#   max_reach_gap_m = 0.09  (x gap to the neighbouring stones after the move, m; allowed 0 .. 0.1)
name: course_moving_1
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0, 0, 0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1, center: [0.2985, 0.12, 0.0545], size: [0.297, 0.234, 0.109]}
  - {name: s2, center: [0.5955, -0.12, 0.053], size: [0.307, 0.232, 0.106]}
  - {name: s3, center: [0.8755, 0.12, 0.057], size: [0.313, 0.236, 0.114]}
  - {name: s4, center: [1.1635, -0.12, 0.0425], size: [0.303, 0.232, 0.085]}
  - {name: s5, center: [1.4535, 0.12, 0.0535], size: [0.283, 0.224, 0.107]}
  - {name: s6, center: [1.7395, -0.12, 0.043], size: [0.309, 0.226, 0.086]}
  - {name: s7, center: [2.0235, 0.12, 0.052], size: [0.319, 0.222, 0.104]}
  - {name: s8, center: [2.304, -0.12, 0.055], size: [0.3, 0.238, 0.11]}
  - {name: s9, center: [2.589, 0.12, 0.0435], size: [0.318, 0.232, 0.087]}
  - {name: s10, center: [2.889, -0.12, 0.0445], size: [0.28, 0.224, 0.089]}
  - {name: goal, center: [3.399, 0, 0.05], size: [0.7, 0.8, 0.1]}
events:
  - {when: {step: 3, phase: swing, fraction: 0.19}, move: s3, by: [0.05, 0.006, 0], over_s: 0.09}
  - {when: {step: 8, phase: swing, fraction: 0.31}, move: s8, by: [-0.04, -0.003, 0], over_s: 0.13}
goal: {x: 3.399, y: 0, radius: 0.3}
