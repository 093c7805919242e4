# `footfall bridge`: the Foxglove WebSocket protocol and server, and a client nobody here
# wrote (@foxglove/ws-protocol from npm; skipped where node or the registry is missing).
footfall_add_gtest(NAME test_foxglove_protocol SOURCES test_foxglove_protocol.cpp LIBS footfall_foxglove nlohmann_json::nlohmann_json)
footfall_add_gtest(NAME test_foxglove_server SOURCES test_foxglove_server.cpp LIBS footfall_foxglove nlohmann_json::nlohmann_json)
