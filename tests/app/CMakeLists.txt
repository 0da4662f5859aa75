# the app's own parts (option parsing) and the executable as its users run it
find_package(nlohmann_json 3 REQUIRED)
add_executable(rcvsim_app_tests options_test.cpp app_run_test.cpp outputs_test.cpp score_test.cpp report_page_test.cpp
                                review_test.cpp hostile_input_test.cpp one_verdict_test.cpp records_app_test.cpp
                                launcher_settings_test.cpp station_session_test.cpp pointer_test.cpp
                                editor_app_test.cpp expert_test.cpp)
pkg_check_modules(HTTPLIB_APP_TESTS REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(rcvsim_app_tests PRIVATE rcvsim_app GTest::gtest_main rcvsim_warnings
                                               nlohmann_json::nlohmann_json
                                               PkgConfig::HTTPLIB_APP_TESTS)
target_include_directories(rcvsim_app_tests PRIVATE ${CMAKE_SOURCE_DIR}/src/app ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(rcvsim_app_tests PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RCVSIM_APP="$<TARGET_FILE:rcvsim>"
                           RCVSIM_CHART_JS="/usr/share/javascript/chart.js/chart.min.js"
                           RCVSIM_REPORT_TEMPLATE="${CMAKE_SOURCE_DIR}/assets/report/report_template.html")
add_dependencies(rcvsim_app_tests rcvsim)
gtest_discover_tests(rcvsim_app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# the training session in a window, driven with synthetic SDL events: it needs an X server, so
# it runs inside a virtual one (xvfb-run, which tools/setup installs)
find_program(XVFB_RUN xvfb-run REQUIRED)
add_executable(rcvsim_window_tests window_session_test.cpp window_attempts_test.cpp
                                   editor_window_test.cpp)
target_link_libraries(rcvsim_window_tests PRIVATE rcvsim_app GTest::gtest_main rcvsim_warnings
                                                  nlohmann_json::nlohmann_json)
target_include_directories(rcvsim_window_tests PRIVATE ${CMAKE_SOURCE_DIR}/src/app)
target_compile_definitions(rcvsim_window_tests PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RCVSIM_APP="$<TARGET_FILE:rcvsim>")
add_dependencies(rcvsim_window_tests rcvsim)
add_test(NAME window_session_xvfb
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:rcvsim_window_tests>)
set_tests_properties(window_session_xvfb PROPERTIES TIMEOUT 300)

# every shipped scenario walked with the keyboard in the window as a careful first-timer walks
# it, in real time (about 8 minutes for all of them: tools/walk-scenarios); the suite walks the
# two shortest, the breach and the breach on one feed
add_executable(rcvsim_keyboard_walks keyboard_walk_test.cpp launcher_walk_test.cpp)
target_link_libraries(rcvsim_keyboard_walks PRIVATE rcvsim_app rcvsim_experiments GTest::gtest_main
                                                    rcvsim_warnings nlohmann_json::nlohmann_json)
target_include_directories(rcvsim_keyboard_walks PRIVATE ${CMAKE_SOURCE_DIR}/src/app)
target_compile_definitions(rcvsim_keyboard_walks PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           RCVSIM_APP="$<TARGET_FILE:rcvsim>")
add_dependencies(rcvsim_keyboard_walks rcvsim)
add_test(NAME keyboard_walks_xvfb
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:rcvsim_keyboard_walks>
                 --gtest_filter=Shipped/KeyboardWalk.ACarefulFirstTimerPasses/breach*)
set_tests_properties(keyboard_walks_xvfb PROPERTIES TIMEOUT 300)
# a new trainee on a fresh install: the launcher, the course's first exercise passed by
# keyboard, the second open, the attempt in the records (about a minute)
add_test(NAME launcher_walk_xvfb
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x720x24" $<TARGET_FILE:rcvsim_keyboard_walks>
                 --gtest_filter=LauncherWalk.*)
set_tests_properties(launcher_walk_xvfb PROPERTIES TIMEOUT 300)
# the walks drive in real time against the wall clock: never two at once on two cores
set_tests_properties(keyboard_walks_xvfb launcher_walk_xvfb PROPERTIES RESOURCE_LOCK real_time_walk)
