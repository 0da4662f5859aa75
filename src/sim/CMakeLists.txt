add_library(rcvsim_sim STATIC simulation.cpp autopilot.cpp recording.cpp experiments.cpp interactions.cpp dust.cpp)
target_include_directories(rcvsim_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcvsim_sim PUBLIC rcvsim_scenario rcvsim_vehicle rcvsim_world PRIVATE rcvsim_toml rcvsim_warnings)
