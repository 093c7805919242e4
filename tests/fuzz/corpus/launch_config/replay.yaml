# The mapper and the planner alone, fed from a bag: a recorded run replayed into them on
# simulated time (docs/recording.md). Their clock follows the recorded /clock, so their
# timers, stamps and staleness checks see the run's own time.
#
#   footfall run launch_configs/replay.yaml floor_policy:=steppable &
#   footfall bag play run.mcap --topics /clock /camera/depth/image_raw /camera/depth/camera_info \
#       /vio/pose /vio/camera_pose /planning/request
#   footfall bag record /terrain/map /planning/footsteps -o replayed.mcap     # what they answered
launch:
  - arg: {name: floor_policy, default: forbid_lowest,
          description: "terrain_mapper: steppable, forbid_lowest or forbid_at_height (as the recorded run had it)"}
  - arg: {name: planner_time_budget_us, default: 10000000,
          description: "footstep_planner: wall time per plan, us (lock-step runs: plans end on their sample budget)"}
  - arg: {name: domain, default: 0, description: "DDS domain the bag is played on"}
  - dds: {domain_id: $(var domain), transports: [shm, udpv4], discovery: {mode: multicast}}
  - clock: {type: sim}
  - node_container:
      name: replay
      executor: {threads: 2}
      composable_node:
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
