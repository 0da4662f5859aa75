# the training records: the SQLite store, its schema and migrations, courses and progress, an
# attempt's write killed at random points, and stations writing to a real PostgreSQL server
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_executable(rcvsim_records_tests records_test.cpp course_test.cpp atomic_write_test.cpp
                                    postgres_test.cpp)
target_link_libraries(rcvsim_records_tests PRIVATE rcvsim_records PkgConfig::SQLITE3
                      GTest::gtest_main rcvsim_warnings)
target_include_directories(rcvsim_records_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(rcvsim_records_tests PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(rcvsim_records_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
