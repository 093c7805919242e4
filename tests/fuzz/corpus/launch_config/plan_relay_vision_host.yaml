# plan_relay.yaml's vision host alone: run this on one host (or network namespace) and
# plan_relay_motion_host.yaml on the other; the plans cross over Fast DDS (UDPv4).
launch:
  - dds: {domain_id: 0, transports: [udpv4], discovery: {mode: multicast}}
  - node_container:
      name: vision_host
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanTalker
          name: talker
          param:
            - {name: count, value: 100}
            - {name: period_s, value: 0.02}
            - {name: wait_for_subscribers, value: 1}
