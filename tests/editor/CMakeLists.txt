# the scenario editor's model without a window: the TOML writer, every edit, undo and save, and
# the round trip of every shipped scenario (its solution's state hash unchanged)
add_executable(rcvsim_editor_tests toml_text_test.cpp editor_model_test.cpp round_trip_test.cpp)
target_link_libraries(rcvsim_editor_tests PRIVATE rcvsim_editor rcvsim_sim GTest::gtest_main
                      rcvsim_warnings)
target_include_directories(rcvsim_editor_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(rcvsim_editor_tests PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(rcvsim_editor_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
