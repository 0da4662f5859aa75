add_executable(rcvsim_physics_tests custom_collision_test.cpp fracture_test.cpp
                                    ground_friction_test.cpp physics_world_test.cpp)
target_link_libraries(rcvsim_physics_tests PRIVATE rcvsim_physics GTest::gtest_main
                      rcvsim_warnings)
gtest_discover_tests(rcvsim_physics_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Prints fractureBox timing (median of 5 runs); no assertions, not a test.
add_executable(rcvsim_fracture_timing fracture_timing.cpp)
target_link_libraries(rcvsim_fracture_timing PRIVATE rcvsim_physics)
