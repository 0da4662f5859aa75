add_executable(rcvsim_sim_tests determinism_test.cpp recording_test.cpp interactions_test.cpp objectives_test.cpp assessment_test.cpp
                                dust_test.cpp surface_test.cpp world_bodies_test.cpp guard_test.cpp
                                radio_link_test.cpp spawn_test.cpp instructor_test.cpp)
target_link_libraries(rcvsim_sim_tests PRIVATE rcvsim_sim rcvsim_scenario GTest::gtest_main
                      rcvsim_warnings)
target_include_directories(rcvsim_sim_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(rcvsim_sim_tests PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RCVSIM_APP="$<TARGET_FILE:rcvsim>")
add_dependencies(rcvsim_sim_tests rcvsim)
gtest_discover_tests(rcvsim_sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# a short soak: the rubble field driven through its debris for two simulated minutes and half a
# minute drawn; memory must stay flat and the vehicle finite (tools/soak runs the long one)
add_test(NAME soak_short
         COMMAND rcvsim-bench soak --scenario ${CMAKE_SOURCE_DIR}/scenarios/rubble_field.toml
                 --minutes 2 --render-minutes 0.5 --warmup-minutes 1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/soak_short)
set_tests_properties(soak_short PROPERTIES TIMEOUT 600)
