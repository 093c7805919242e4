# plan_relay.yaml's motion host alone (see plan_relay_vision_host.yaml).
launch:
  - dds: {domain_id: 0, transports: [udpv4], discovery: {mode: multicast}}
  - node_container:
      name: motion_host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanListener
          name: listener
