add_executable(rcvsim_vehicle_tests rig_test.cpp vehicle_file_test.cpp)
target_link_libraries(rcvsim_vehicle_tests PRIVATE rcvsim_sim GTest::gtest_main)
target_compile_definitions(rcvsim_vehicle_tests PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(rcvsim_vehicle_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
