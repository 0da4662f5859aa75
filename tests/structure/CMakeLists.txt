# Architecture rules checked by reading src/ and include/ (include direction, third-party headers,
# header names, CMake targets, function length). testdata/ holds planted trees that break each rule
# at known lines; they are read as text and belong to no target.
add_executable(rcvsim_structure_tests structure_check.cpp structure_test.cpp)
target_link_libraries(rcvsim_structure_tests PRIVATE rcvsim_warnings GTest::gtest_main)
target_compile_definitions(rcvsim_structure_tests PRIVATE
                           RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RCVSIM_STRUCTURE_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
gtest_discover_tests(rcvsim_structure_tests)
