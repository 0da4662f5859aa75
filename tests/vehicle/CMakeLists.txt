# the rig's acceptance manoeuvres (tools/experiments) and the vehicle file
add_executable(rcvsim_vehicle_tests rig_test.cpp vehicle_file_test.cpp lanes_test.cpp)
target_link_libraries(rcvsim_vehicle_tests PRIVATE rcvsim_experiments rcvsim_sim
                      GTest::gtest_main rcvsim_warnings)
target_include_directories(rcvsim_vehicle_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(rcvsim_vehicle_tests PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RCVSIM_LANEGEN="$<TARGET_FILE:rcvsim-lanegen>")
add_dependencies(rcvsim_vehicle_tests rcvsim-lanegen)
gtest_discover_tests(rcvsim_vehicle_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# the data sheet is the proving ground's result: the same vehicle gives the same sheet twice in a
# row (so CI can compare it), and the shipped vehicle meets its own [capabilities]
add_test(NAME proving_ground_sheet
         COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:rcvsim-bench>
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/proving_ground
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/proving_ground_twice.cmake)
set_tests_properties(proving_ground_sheet PROPERTIES TIMEOUT 300)
