add_library(rcvsim_sim STATIC simulation.cpp radio_link.cpp autopilot.cpp recording.cpp interactions.cpp
                              dust_emitter.cpp event_text.cpp world_bodies.cpp build_cost.cpp
                              objective_tracker.cpp assessment.cpp)
target_link_libraries(rcvsim_sim PUBLIC rcvsim_scenario rcvsim_vehicle rcvsim_world rcvsim_physics
                      PRIVATE rcvsim_toml rcvsim_warnings)
