add_library(rcvsim_sim STATIC simulation.cpp autopilot.cpp recording.cpp experiments.cpp)
target_link_libraries(rcvsim_sim PUBLIC rcvsim_scenario rcvsim_vehicle rcvsim_world PRIVATE rcvsim_toml rcvsim_warnings)
