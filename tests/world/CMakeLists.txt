# the world as data: terrain generators, surface layers, vegetation placement
add_executable(rcvsim_world_tests terrain_test.cpp vegetation_test.cpp heightmap_file_test.cpp)
target_link_libraries(rcvsim_world_tests PRIVATE rcvsim_world rcvsim_stb GTest::gtest_main
                      rcvsim_warnings)
gtest_discover_tests(rcvsim_world_tests DISCOVERY_TIMEOUT 60)
