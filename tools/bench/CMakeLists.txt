add_executable(rcvsim-bench main.cpp rig.cpp tracks.cpp physics.cpp cameras.cpp soak.cpp proving_ground.cpp
                            record_solution.cpp station_watchers.cpp)
pkg_check_modules(HTTPLIB_BENCH REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(rcvsim-bench PRIVATE rcvsim_experiments rcvsim_sim rcvsim_render rcvsim_hud rcvsim_toml
                                           rcvsim_app PkgConfig::HTTPLIB_BENCH rcvsim_warnings)
target_include_directories(rcvsim-bench PRIVATE ${CMAKE_SOURCE_DIR}/src/app)
target_compile_definitions(rcvsim-bench PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(rcvsim-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

