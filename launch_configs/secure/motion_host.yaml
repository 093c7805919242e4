# The motion host of launch_configs/default.yaml (robot, controller) on its own machine,
# with DDS Security: it joins only as the keystore's enclave /motion_host, may publish
# requests, robot state, world state and /clock and nothing the vision host publishes,
# and takes plans only from participants with an identity from the same CA whose
# permissions let them publish plans (the vision host). Run with vision_host.yaml:
#
#   export ROS_SECURITY_KEYSTORE=~/footfall_keys
#   footfall run launch_configs/secure/motion_host.yaml scenario:=flat.yaml
#
# (docs/security.md). UDP only, as between two machines; the launch arguments are
# default.yaml's that reach this host's components.
launch:
  - arg: {name: domain_id, default: 0, description: "the DDS domain both hosts join"}
  - arg: {name: scenario, default: stepping_stones.yaml,
          description: "the course (launch_configs/scenarios/, or a path)"}
  - arg: {name: walk_speed, default: 0.3, description: "walking_controller: forward speed, m/s"}
  - arg: {name: trial, default: 0, description: "robot: trial index, its sensor noise seed is the scenario's seed + trial"}
  - dds: {domain_id: $(var domain_id), transports: [udpv4], discovery: {mode: multicast}}
  - security: {enclave: /motion_host}   # keystore: ROS_SECURITY_KEYSTORE
  - clock: {type: sim}
  - node_container:
      name: motion_host
      executor: {threads: 1}
      composable_node:
        - pkg: footfall_sim_components
          plugin: footfall::sim::RobotComponent
          name: robot
          param:
            - {name: scenario, value: $(var scenario)}
            - {name: realtime, value: true}
            - {name: trial, value: $(var trial)}
            - {name: world_rate_hz, value: 200.0}
        - pkg: footfall_control_components
          plugin: footfall::control::WalkingControllerComponent
          name: walking_controller
          param:
            - {name: walk_speed, value: $(var walk_speed)}
