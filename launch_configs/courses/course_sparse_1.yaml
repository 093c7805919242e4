# Course family 'sparse', seed 1: footfall scenario generate --family sparse --seed 1 --out DIR
# sparse: small stones a few cm longer than the sole, 0.27-0.31 m apart.
# Made by footfall::sim::GenerateCourse (components/sim/src/course_families.cpp; the families'
# ranges and why they are walkable: docs/scenarios.md). The robot starts at the origin, left foot
# first; the floor is forbidden; the goal is the goal platform's centre.
# Parameters (defaults of the family):
#   length_m = 3  (terrain length along x between the platforms, m; allowed 1 .. 6)
#   speed_mps = 0.3  (commanded walking speed, m/s; allowed 0.1 .. 0.5)
#   time_limit_s = 40  (time limit, s; allowed 10 .. 600)
#   goal_radius_m = 0.3  (point goal radius around the goal platform's centre, m; allowed 0.1 .. 0.35)
#   min_step_m = 0.27  (x distance between consecutive stones, lower end, m; allowed 0.22 .. 0.31)
#   max_step_m = 0.31  (x distance between consecutive stones, upper end, m; allowed 0.22 .. 0.31)
#   lateral_offset_m = 0.1  (stone centres at y = +-this, m; allowed 0.08 .. 0.14)
#   lateral_jitter_m = 0.01  (+- on y, m; allowed 0 .. 0.03)
#   min_length_m = 0.26  (stone size along x, lower end, m; allowed 0.25 .. 0.4)
#   max_length_m = 0.29  (stone size along x, upper end, m; allowed 0.25 .. 0.4)
#   min_width_m = 0.19  (stone size along y, lower end, m; allowed 0.15 .. 0.3)
#   max_width_m = 0.22  (stone size along y, upper end, m; allowed 0.15 .. 0.3)
#   mid_top_m = 0.1  (middle of the stone tops, m; allowed 0.06 .. 0.2)
#   top_range_m = 0.01  (tops within +-this of mid_top_m, m; allowed 0 .. 0.03)
#   max_yaw_rad = 0.05  (+- stone yaw, rad; allowed 0 .. 0.15)
name: course_sparse_1
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0, 0, 0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1, center: [0.2885, 0.1095, 0.0485], size: [0.277, 0.203, 0.097], yaw: 0.005}
  - {name: s2, center: [0.5875, -0.099, 0.0485], size: [0.271, 0.19, 0.097], yaw: 0.048}
  - {name: s3, center: [0.8935, 0.1075, 0.0545], size: [0.289, 0.213, 0.109], yaw: -0.022}
  - {name: s4, center: [1.1885, -0.105, 0.0495], size: [0.267, 0.21, 0.099], yaw: 0.035}
  - {name: s5, center: [1.463, 0.1085, 0.0465], size: [0.286, 0.217, 0.093], yaw: -0.03}
  - {name: s6, center: [1.765, -0.098, 0.052], size: [0.288, 0.192, 0.104], yaw: 0.003}
  - {name: s7, center: [2.06, 0.0975, 0.048], size: [0.264, 0.195, 0.096], yaw: 0.033}
  - {name: s8, center: [2.3675, -0.103, 0.0455], size: [0.279, 0.2, 0.091], yaw: -0.031}
  - {name: s9, center: [2.6595, 0.1025, 0.046], size: [0.263, 0.195, 0.092], yaw: 0.008}
  - {name: s10, center: [2.9665, -0.1075, 0.0485], size: [0.261, 0.215, 0.097], yaw: -0.011}
  - {name: goal, center: [3.468, 0, 0.05], size: [0.7, 0.8, 0.1]}
goal: {x: 3.468, y: 0, radius: 0.3}
