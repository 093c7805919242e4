# Flat ground, a goal 1.7 m to the left and 1 m ahead of the start: the robot turns about
# 90 degrees on the way (the controller steers toward the goal pose, at most 0.4 rad off
# its heading at a time, so it walks an arc rather than turning on the spot).
name: turn_flat
description: flat floor, a goal to the left that takes a 90 degree turn
seed: 1
time_limit_s: 40
forbidden_ground: false
robot: {start: [0.0, 0.0, 0.0], speed: 0.3}
terrain: []
goal: {x: 1.0, y: 1.7, radius: 0.3}
