# Course family 'staggered', seed 1: footfall scenario generate --family staggered --seed 1 --out DIR
# staggered: one stone per footstep, left and right, tops 0.08-0.16 m (+-4 cm).
# Made by footfall::sim::GenerateCourse (components/sim/src/course_families.cpp; the families'
# ranges and why they are walkable: docs/scenarios.md). The robot starts at the origin, left foot
# first; the floor is forbidden; the goal is the goal platform's centre.
# Parameters (defaults of the family):
#   length_m = 3  (terrain length along x between the platforms, m; allowed 1 .. 6)
#   speed_mps = 0.3  (commanded walking speed, m/s; allowed 0.1 .. 0.5)
#   time_limit_s = 40  (time limit, s; allowed 10 .. 600)
#   goal_radius_m = 0.3  (point goal radius around the goal platform's centre, m; allowed 0.1 .. 0.35)
#   step_length_m = 0.27  (mean x distance between consecutive stones, m; allowed 0.22 .. 0.31)
#   step_jitter_m = 0.02  (+- on each stone's x, m; allowed 0 .. 0.02)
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
name: course_staggered_1
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0, 0, 0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1, center: [0.3095, 0.1205, 0.0565], size: [0.299, 0.231, 0.113], yaw: 0.075}
  - {name: s2, center: [0.5765, -0.127, 0.049], size: [0.285, 0.254, 0.098], yaw: 0.088}
  - {name: s3, center: [0.8425, 0.1255, 0.047], size: [0.283, 0.225, 0.094], yaw: 0.009}
  - {name: s4, center: [1.1025, -0.1255, 0.0765], size: [0.317, 0.251, 0.153], yaw: 0.117}
  - {name: s5, center: [1.356, 0.13, 0.079], size: [0.282, 0.22, 0.158], yaw: -0.002}
  - {name: s6, center: [1.6265, -0.1235, 0.076], size: [0.267, 0.231, 0.152], yaw: -0.136}
  - {name: s7, center: [1.903, 0.122, 0.0535], size: [0.316, 0.244, 0.107], yaw: 0.014}
  - {name: s8, center: [2.192, -0.114, 0.0475], size: [0.294, 0.228, 0.095], yaw: 0.079}
  - {name: s9, center: [2.4595, 0.1115, 0.055], size: [0.297, 0.223, 0.11], yaw: -0.148}
  - {name: s10, center: [2.7385, -0.123, 0.071], size: [0.291, 0.226, 0.142], yaw: 0.077}
  - {name: goal, center: [3.262, 0, 0.071], size: [0.7, 0.8, 0.142]}
goal: {x: 3.262, y: 0, radius: 0.3}
