add_library(rcvsim_app_options STATIC options.cpp)
target_include_directories(rcvsim_app_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcvsim_app_options PUBLIC rcvsim_core PRIVATE rcvsim_warnings)

add_executable(rcvsim main.cpp)
target_link_libraries(rcvsim PRIVATE rcvsim_app_options rcvsim_sim rcvsim_scenario rcvsim_render rcvsim_input rcvsim_audio
                                     PkgConfig::SDL2 rcvsim_warnings)
target_compile_definitions(rcvsim PRIVATE RCVSIM_ASSETS_DIR="${CMAKE_SOURCE_DIR}/assets"
                                             RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(rcvsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
