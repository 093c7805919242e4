# The vision host of launch_configs/default.yaml (camera, VIO, mapper, planner) on its own
# machine, with DDS Security: it joins only as the keystore's enclave /vision_host, may
# publish maps and plans and nothing the motion host publishes, and talks to nothing that
# lacks an identity from the same CA. Run with the motion host's twin, motion_host.yaml:
#
#   scripts/make_security_keys.sh ~/footfall_keys        # once; give each host its enclave
#   export ROS_SECURITY_KEYSTORE=~/footfall_keys
#   footfall run launch_configs/secure/vision_host.yaml  # on the vision host
#
# (docs/security.md). UDP only, as between two machines; the launch arguments are
# default.yaml's that reach this host's components.
launch:
  - arg: {name: domain_id, default: 0, description: "the DDS domain both hosts join"}
  - arg: {name: floor_policy, default: forbid_lowest,
          description: "terrain_mapper: steppable, forbid_lowest or forbid_at_height; the stepping stones forbid the floor"}
  - arg: {name: seed, default: 1, description: "noise seed of depth_camera and vio"}
  - arg: {name: planner_time_budget_us, default: 1500,
          description: "footstep_planner: wall time per plan, us (1500 is the planner's own default)"}
  - dds: {domain_id: $(var domain_id), transports: [udpv4], discovery: {mode: multicast}}
  - security: {enclave: /vision_host}   # keystore: ROS_SECURITY_KEYSTORE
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
