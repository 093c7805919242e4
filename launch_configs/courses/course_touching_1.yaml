# Course family 'touching', seed 1: footfall scenario generate --family touching --seed 1 --out DIR
# touching: two columns of touching tiles whose tops differ by 1-2 cm.
# Made by footfall::sim::GenerateCourse (components/sim/src/course_families.cpp; the families'
# ranges and why they are walkable: docs/scenarios.md). The robot starts at the origin, left foot
# first; the floor is forbidden; the goal is the goal platform's centre.
# Parameters (defaults of the family):
#   length_m = 3  (terrain length along x between the platforms, m; allowed 1 .. 6)
#   speed_mps = 0.3  (commanded walking speed, m/s; allowed 0.1 .. 0.5)
#   time_limit_s = 40  (time limit, s; allowed 10 .. 600)
#   goal_radius_m = 0.3  (point goal radius around the goal platform's centre, m; allowed 0.1 .. 0.35)
#   min_length_m = 0.3  (tile size along x, lower end, m; allowed 0.28 .. 0.6)
#   max_length_m = 0.45  (tile size along x, upper end, m; allowed 0.28 .. 0.6)
#   column_width_m = 0.26  (tile size along y, m; allowed 0.22 .. 0.35)
#   min_step_m = 0.01  (top difference between touching tiles, lower end, m; allowed 0 .. 0.03)
#   max_step_m = 0.02  (top difference between touching tiles, upper end, m; allowed 0 .. 0.03)
#   min_top_m = 0.06  (lowest tile top, m; allowed 0.04 .. 0.2)
#   max_top_m = 0.15  (highest tile top, m; allowed 0.04 .. 0.2)
#   goal_gap_m = 0.05  (x gap before the goal platform, m; allowed 0 .. 0.1)
name: course_touching_1
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0, 0, 0], speed: 0.3}
terrain:
  - {name: start, center: [-0.15, 0, 0.05], size: [0.6, 0.7, 0.1]}
  - {name: l1, center: [0.328, 0.13, 0.06], size: [0.356, 0.26, 0.12]}
  - {name: r1, center: [0.3615, -0.13, 0.055], size: [0.423, 0.26, 0.11]}
  - {name: l2, center: [0.664, 0.13, 0.065], size: [0.316, 0.26, 0.13]}
  - {name: r2, center: [0.788, -0.13, 0.06], size: [0.43, 0.26, 0.12]}
  - {name: l3, center: [1.0305, 0.13, 0.055], size: [0.417, 0.26, 0.11]}
  - {name: r3, center: [1.225, -0.13, 0.065], size: [0.444, 0.26, 0.13]}
  - {name: l4, center: [1.459, 0.13, 0.06], size: [0.44, 0.26, 0.12]}
  - {name: r4, center: [1.6645, -0.13, 0.055], size: [0.435, 0.26, 0.11]}
  - {name: l5, center: [1.896, 0.13, 0.05], size: [0.434, 0.26, 0.1]}
  - {name: r5, center: [2.0675, -0.13, 0.045], size: [0.371, 0.26, 0.09]}
  - {name: l6, center: [2.281, 0.13, 0.04], size: [0.336, 0.26, 0.08]}
  - {name: r6, center: [2.4765, -0.13, 0.035], size: [0.447, 0.26, 0.07]}
  - {name: l7, center: [2.605, 0.13, 0.03], size: [0.312, 0.26, 0.06]}
  - {name: r7, center: [2.925, -0.13, 0.04], size: [0.45, 0.26, 0.08]}
  - {name: l8, center: [2.9555, 0.13, 0.035], size: [0.389, 0.26, 0.07]}
  - {name: goal, center: [3.55, 0, 0.05], size: [0.7, 0.8, 0.1]}
goal: {x: 3.55, y: 0, radius: 0.3}
