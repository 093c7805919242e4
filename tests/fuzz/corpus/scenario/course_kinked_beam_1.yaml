# Course family 'kinked_beam', seed 1: footfall scenario generate --family kinked_beam --seed 1 --out DIR
# kinked_beam: a 0.28-0.34 m beam with 1-2 sideways kinks of 4-8 cm (no turning).
# Made by footfall::sim::GenerateCourse (components/sim/src/course_families.cpp; the families'
# ranges and why they are walkable: docs/scenarios.md). The robot starts at the origin, left foot
# first; the floor is forbidden; the goal is the goal platform's centre.
# Parameters (defaults of the family):
#   length_m = 3  (terrain length along x between the platforms, m; allowed 1 .. 6)
#   speed_mps = 0.3  (commanded walking speed, m/s; allowed 0.1 .. 0.5)
#   time_limit_s = 40  (time limit, s; allowed 10 .. 600)
#   goal_radius_m = 0.3  (point goal radius around the goal platform's centre, m; allowed 0.1 .. 0.35)
#   min_width_m = 0.28  (beam width, lower end, m; allowed 0.26 .. 0.5)
#   max_width_m = 0.34  (beam width, upper end, m; allowed 0.26 .. 0.5)
#   min_kinks = 1  (lateral kinks, lower end; allowed 0 .. 4)
#   max_kinks = 2  (lateral kinks, upper end; allowed 0 .. 4)
#   min_offset_m = 0.04  (sideways shift per kink, lower end, m; allowed 0 .. 0.1)
#   max_offset_m = 0.08  (sideways shift per kink, upper end, m; allowed 0 .. 0.1)
#   min_segment_m = 0.8  (shortest segment, m; allowed 0.4 .. 3)
#   top_m = 0.1  (beam top, m; allowed 0.06 .. 0.2)
name: course_kinked_beam_1
seed: 1
time_limit_s: 40
forbidden_ground: true
robot: {start: [0, 0, 0], speed: 0.3}
terrain:
  - {name: start, center: [-0.16, 0, 0.05], size: [0.58, 0.7, 0.1]}
  - {name: beam1, center: [0.946, 0, 0.05], size: [1.632, 0.296, 0.1]}
  - {name: beam2, center: [2.446, 0.065, 0.05], size: [1.368, 0.296, 0.1]}
  - {name: goal, center: [3.48, 0, 0.05], size: [0.7, 0.8, 0.1]}
goal: {x: 3.48, y: 0, radius: 0.3}
