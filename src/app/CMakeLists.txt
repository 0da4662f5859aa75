# the app's parts that tests link: options, paths, the session and its summary
find_package(nlohmann_json 3 REQUIRED)
add_library(rcvsim_app STATIC options.cpp app_paths.cpp check.cpp run_inputs.cpp session.cpp attempt.cpp screens.cpp interrupt.cpp
                              training_session.cpp training_session_loop.cpp review.cpp
                              review_session.cpp training_records.cpp summary.cpp run_report.cpp report_page.cpp
                              report.cpp expert.cpp score.cpp csv.cpp records_command.cpp
                              progress_pages.cpp launcher_session.cpp launcher_settings.cpp
                              text_entry.cpp station_bridge.cpp lobby_command.cpp
                              editor_camera.cpp editor_session.cpp editor_view.cpp editor_actions.cpp)
target_link_libraries(rcvsim_app PUBLIC rcvsim_sim rcvsim_scenario rcvsim_render rcvsim_input
                                        rcvsim_audio rcvsim_records rcvsim_station rcvsim_editor PkgConfig::SDL2 PRIVATE rcvsim_toml rcvsim_warnings
                                        nlohmann_json::nlohmann_json)
target_compile_definitions(rcvsim_app PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(rcvsim main.cpp)
target_link_libraries(rcvsim PRIVATE rcvsim_app rcvsim_warnings)
set_target_properties(rcvsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS rcvsim RUNTIME DESTINATION bin)
