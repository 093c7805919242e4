# The whole graph in one process: the paper's Figure 2 with the simulator standing in for
# Gazelle, the Kinect and the T265. Two containers, one per host of the paper.
#
# `footfall scenario SCENARIO` runs it in lock step (the default main job does that);
# `footfall run launch_configs/default.yaml` runs it in real time (the robot's own 500 Hz
# loop drives the simulated clock). On two hosts, run it with `--container vision_host` on
# one and `--container motion_host` on the other (docs/running_graphs.md).
launch:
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
        - pkg: footfall_sim_components
          plugin: footfall::sim::VioComponent
          name: vio
        - pkg: footfall_mapping_components
          plugin: footfall::mapping::TerrainMapperComponent
          name: terrain_mapper
        - pkg: footfall_planning_components
          plugin: footfall::planning::FootstepPlannerComponent
          name: footstep_planner
  - node_container:
      name: motion_host
      executor: {threads: 1}
      composable_node:
        - pkg: footfall_sim_components
          plugin: footfall::sim::RobotComponent
          name: robot
          param:
            - {name: scenario, value: stepping_stones.yaml}
            - {name: realtime, value: true}
            - {name: world_rate_hz, value: 200.0}
        - pkg: footfall_control_components
          plugin: footfall::control::WalkingControllerComponent
          name: walking_controller
