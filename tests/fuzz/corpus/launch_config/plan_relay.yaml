# The runtime's smallest graph: a plan talker and a plan listener in one process.
# Run: build/bin/footfall run launch_configs/examples/plan_relay.yaml --duration 3 --stats
# (FOOTFALL_COMPONENT_PATH is not needed: the tool looks in build/lib beside it.)
launch:
  - dds: {domain_id: 0, transports: [shm, udpv4], discovery: {mode: multicast}}
  - node_container:
      name: vision_host
      executor: {threads: 2}
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanTalker
          name: talker
          param:
            - {name: count, value: 100}
            - {name: period_s, value: 0.02}
  - node_container:
      name: motion_host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanListener
          name: listener
