# Course family 'fast', seed 1: footfall scenario generate --family fast --seed 1 --out DIR
# fast: staggered stones 0.31 m apart, walked at 0.4 m/s.
# Made by footfall::sim::GenerateCourse (components/sim/src/course_families.cpp; the families'
# ranges and why they are walkable: docs/scenarios.md). The robot starts at the origin, left foot
# first; the floor is forbidden; the goal is the goal platform's centre.
# Parameters (defaults of the family):
#   length_m = 3  (terrain length along x between the platforms, m; allowed 1 .. 6)
#   speed_mps = 0.4  (commanded walking speed, m/s; allowed 0.1 .. 0.5)
#   time_limit_s = 40  (time limit, s; allowed 10 .. 600)
#   goal_radius_m = 0.3  (point goal radius around the goal platform's centre, m; allowed 0.1 .. 0.35)
#   step_length_m = 0.31  (mean x distance between consecutive stones, m; allowed 0.22 .. 0.31)
#   step_jitter_m = 0.01  (+- on each stone's x, m; allowed 0 .. 0.02)
#   lateral_offset_m = 0.11  (stone centres at y = +-this, m; allowed 0.08 .. 0.14)
#   lateral_jitter_m = 0.02  (+- on y, m; allowed 0 .. 0.03)
#   min_length_m = 0.26  (stone size along x, lower end, m; allowed 0.26 .. 0.4)
#   max_length_m = 0.32  (stone size along x, upper end, m; allowed 0.26 .. 0.4)
#   min_width_m = 0.22  (stone size along y, lower end, m; allowed 0.18 .. 0.3)
#   max_width_m = 0.26  (stone size along y, upper end, m; allowed 0.18 .. 0.3)
#   mid_top_m = 0.12  (middle of the stone tops, m; allowed 0.08 .. 0.2)
#   top_range_m = 0.04  (tops within +-this of mid_top_m, m; allowed 0 .. 0.05)
#   max_yaw_rad = 0.15  (+- stone yaw, rad; allowed 0 .. 0.25)
#   max_rise_m = 0.025  (stance stone above the higher swing foothold, m; allowed 0 .. 0.03)
name: course_fast_1
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0, 0, 0], speed: 0.4}
terrain:
  - {name: start, center: [-0.16, 0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1, center: [0.3095, 0.1205, 0.0565], size: [0.299, 0.231, 0.113], yaw: 0.075}
  - {name: s2, center: [0.618, -0.127, 0.049], size: [0.284, 0.254, 0.098], yaw: 0.088}
  - {name: s3, center: [0.9265, 0.1255, 0.047], size: [0.283, 0.225, 0.094], yaw: 0.009}
  - {name: s4, center: [1.2315, -0.1255, 0.0765], size: [0.317, 0.251, 0.153], yaw: 0.117}
  - {name: s5, center: [1.533, 0.125, 0.079], size: [0.312, 0.25, 0.158], yaw: 0.026}
  - {name: s6, center: [1.8465, -0.122, 0.045], size: [0.301, 0.228, 0.09], yaw: -0.011}
  - {name: s7, center: [2.1535, 0.128, 0.0475], size: [0.273, 0.256, 0.095], yaw: 0.131}
  - {name: s8, center: [2.4545, -0.126, 0.0415], size: [0.297, 0.242, 0.083], yaw: -0.023}
  - {name: s9, center: [2.7585, 0.121, 0.0635], size: [0.303, 0.242, 0.127], yaw: -0.039}
  - {name: goal, center: [3.285, 0, 0.0635], size: [0.7, 0.8, 0.127]}
goal: {x: 3.285, y: 0, radius: 0.3}
