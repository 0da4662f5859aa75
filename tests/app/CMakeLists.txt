# the app's own parts: option parsing, where assets are found
add_executable(rcvsim_app_tests options_test.cpp)
target_link_libraries(rcvsim_app_tests PRIVATE rcvsim_app GTest::gtest_main rcvsim_warnings)
target_include_directories(rcvsim_app_tests PRIVATE ${CMAKE_SOURCE_DIR}/src/app)
gtest_discover_tests(rcvsim_app_tests DISCOVERY_TIMEOUT 60)
