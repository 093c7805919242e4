launch:
  - clock: simulated
  - dds: {domain_id: 232, transports: [shm], discovery: {mode: server, server: "127.0.0.1:11811", server_id: 1}}
  - node_container: {name: x, composable_node: []}
