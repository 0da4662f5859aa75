# the instructor's station without a simulation: its server, commands and lobby, through an
# HTTP client as a browser or a script talks to it
pkg_check_modules(HTTPLIB_TESTS REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(nlohmann_json 3 REQUIRED)
add_executable(rcvsim_station_tests station_server_test.cpp)
target_link_libraries(rcvsim_station_tests PRIVATE rcvsim_station PkgConfig::HTTPLIB_TESTS
                      GTest::gtest_main nlohmann_json::nlohmann_json rcvsim_warnings)
target_compile_definitions(rcvsim_station_tests PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(rcvsim_station_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
