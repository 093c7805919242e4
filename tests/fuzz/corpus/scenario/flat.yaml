# Flat ground: the floor is allowed terrain; walk 3 m straight ahead.
name: flat
description: flat floor, no obstacles
seed: 1
time_limit_s: 20
forbidden_ground: false
robot: {start: [0.0, 0.0, 0.0], speed: 0.3}
terrain: []
goal: {x: 3.0}
