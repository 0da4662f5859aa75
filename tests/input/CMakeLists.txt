# input tests: ramps, dead zone, toggles, bindings file, legend, menus, and headless virtual
# gamepads
add_executable(rcvsim_input_tests
  ramp_test.cpp
  control_mapper_test.cpp
  bindings_test.cpp
  control_input_test.cpp
  menu_input_test.cpp
  controls_legend_test.cpp)
target_link_libraries(rcvsim_input_tests PRIVATE rcvsim_input GTest::gtest_main rcvsim_warnings)
target_compile_definitions(rcvsim_input_tests PRIVATE RCVSIM_SOURCE_DIR="${RCVSIM_SOURCE_DIR}")
gtest_discover_tests(rcvsim_input_tests DISCOVERY_TIMEOUT 30)
