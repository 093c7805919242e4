# Course family 'rotated_line', seed 1: footfall scenario generate --family rotated_line --seed 1 --out DIR
# rotated_line: one line of large stones, both feet on one, yawed up to +-0.35 rad.
# Made by footfall::sim::GenerateCourse (components/sim/src/course_families.cpp; the families'
# ranges and why they are walkable: docs/scenarios.md). The robot starts at the origin, left foot
# first; the floor is forbidden; the goal is the goal platform's centre.
# Parameters (defaults of the family):
#   length_m = 3  (terrain length along x between the platforms, m; allowed 1 .. 6)
#   speed_mps = 0.3  (commanded walking speed, m/s; allowed 0.1 .. 0.5)
#   time_limit_s = 40  (time limit, s; allowed 10 .. 600)
#   goal_radius_m = 0.3  (point goal radius around the goal platform's centre, m; allowed 0.1 .. 0.35)
#   min_length_m = 0.4  (stone size along its own x, lower end, m; allowed 0.36 .. 0.8)
#   max_length_m = 0.5  (stone size along its own x, upper end, m; allowed 0.36 .. 0.8)
#   min_width_m = 0.5  (stone size along its own y, lower end, m; allowed 0.45 .. 0.8)
#   max_width_m = 0.6  (stone size along its own y, upper end, m; allowed 0.45 .. 0.8)
#   max_yaw_rad = 0.35  (+- stone yaw, rad; allowed 0 .. 0.4)
#   min_gap_m = 0.02  (x gap between stones along the feet band, lower end, m; allowed 0 .. 0.06)
#   max_gap_m = 0.06  (x gap between stones along the feet band, upper end, m; allowed 0 .. 0.06)
#   feet_band_m = 0.16  (half width of the band the feet use, m; allowed 0.1 .. 0.2)
#   lateral_jitter_m = 0.02  (+- on the stone centre's y, m; allowed 0 .. 0.05)
#   mid_top_m = 0.1  (middle of the stone tops, m; allowed 0.06 .. 0.2)
#   top_range_m = 0.015  (tops within +-this of mid_top_m, m; allowed 0 .. 0.03)
name: course_rotated_line_1
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0, 0, 0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: s1, center: [0.387, -0.0145, 0.0515], size: [0.426, 0.553, 0.103], yaw: 0.083}
  - {name: s2, center: [0.88, 0.0115, 0.0485], size: [0.47, 0.591, 0.097], yaw: 0.177}
  - {name: s3, center: [1.384, 0.015, 0.0545], size: [0.436, 0.564, 0.109], yaw: 0.242}
  - {name: s4, center: [1.903, -0.007, 0.047], size: [0.47, 0.552, 0.094], yaw: 0.318}
  - {name: s5, center: [2.446, 0.006, 0.053], size: [0.478, 0.526, 0.106], yaw: 0.35}
  - {name: goal, center: [3.117, 0, 0.05], size: [0.7, 0.8, 0.1], yaw: 0.312}
goal: {x: 3.117, y: 0, radius: 0.3}
