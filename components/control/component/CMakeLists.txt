# The control family's component: walking_controller (motion host).
add_library(footfall_control_components SHARED walking_controller_component.cpp)
target_link_libraries(footfall_control_components PRIVATE footfall_runtime footfall_control footfall_msg_conversion)
