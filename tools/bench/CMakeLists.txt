add_executable(rcvsim-bench main.cpp rig.cpp tracks.cpp physics.cpp)
target_link_libraries(rcvsim-bench PRIVATE rcvsim_sim rcvsim_warnings)
set_target_properties(rcvsim-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
