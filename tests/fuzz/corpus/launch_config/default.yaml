# The whole graph in one process: the paper's Figure 2 with the simulator standing in for
# Gazelle, the Kinect and the T265. Two containers, one per host of the paper.
#
# `footfall scenario SCENARIO` runs it in lock step (the default main job does that);
# `footfall run launch_configs/default.yaml` runs it in real time (the robot's own 500 Hz
# loop drives the simulated clock). On two hosts, run it with `--container vision_host` on
# one and `--container motion_host` on the other (docs/running_graphs.md).
#
# Everything a run may change is a launch argument below, given as NAME:=VALUE
# (`footfall run launch_configs/default.yaml scenario:=flat.yaml floor_policy:=steppable`),
# so one file says what every run used; `--print-params` lists each component's values and
# where they came from.
launch:
  - arg: {name: scenario, default: stepping_stones.yaml,
          description: "the course (launch_configs/scenarios/, or a path)"}
  - arg: {name: floor_policy, default: forbid_lowest,
          description: "terrain_mapper: steppable, forbid_lowest or forbid_at_height; the stepping stones forbid the floor"}
  - arg: {name: walk_speed, default: 0.3, description: "walking_controller: forward speed, m/s"}
  - arg: {name: seed, default: 1, description: "noise seed of depth_camera and vio (the robot's own is its scenario's seed + trial)"}
  - arg: {name: trial, default: 0, description: "robot: trial index, its sensor noise seed is the scenario's seed + trial"}
  - arg: {name: realtime, default: true,
          description: "robot: its own 500 Hz wall-clock loop drives simulated time (false: a lock-step driver does)"}
  - arg: {name: planner_time_budget_us, default: 1500,
          description: "footstep_planner: wall time per plan, us (1500 is the planner's own default)"}
  - dds: {domain_id: 0, transports: [shm, udpv4], discovery: {mode: multicast}}
  - clock: {type: sim}
  - node_container:
      name: vision_host
      executor: {threads: 2}
      composable_node:
        - pkg: footfall_sim_components
          plugin: footfall::sim::DepthCameraComponent
          name: depth_camera
          param:
            - {name: rate_hz, value: 30.0}
            - {name: seed, value: $(var seed)}
        - pkg: footfall_sim_components
          plugin: footfall::sim::VioComponent
          name: vio
          param:
            - {name: seed, value: $(var seed)}
        - pkg: footfall_mapping_components
          plugin: footfall::mapping::TerrainMapperComponent
          name: terrain_mapper
          param:
            - {name: floor_policy, value: $(var floor_policy)}
        - pkg: footfall_planning_components
          plugin: footfall::planning::FootstepPlannerComponent
          name: footstep_planner
          param:
            - {name: time_budget_us, value: $(var planner_time_budget_us)}
  - node_container:
      name: motion_host
      executor: {threads: 1}
      composable_node:
        - pkg: footfall_sim_components
          plugin: footfall::sim::RobotComponent
          name: robot
          param:
            - {name: scenario, value: $(var scenario)}
            - {name: realtime, value: $(var realtime)}
            - {name: trial, value: $(var trial)}
            - {name: world_rate_hz, value: 200.0}
        - pkg: footfall_control_components
          plugin: footfall::control::WalkingControllerComponent
          name: walking_controller
          param:
            - {name: walk_speed, value: $(var walk_speed)}
