launch:
  - arg: {name: seed, default: "3", description: "noise seed"}
  - arg: {name: rate, default: "30.0"}
  - dds: {domain_id: 5, transports: [udpv4], discovery: {mode: peers, peers: ["127.0.0.1", "localhost:7412"]}}
  - node_container:
      name: c
      threads: 1
      composable_node:
        - pkg: footfall_test_components
          plugin: footfall::test::PlanTalker
          name: talker
          param:
            - {name: count, value: $(var seed)}
            - {name: period_s, value: "$(var rate)"}
            - {name: list, value: [1, 2.5, true]}
