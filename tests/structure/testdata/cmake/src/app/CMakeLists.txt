# Planted for the CMake test: nothing here may be flagged; the app may link every module.
add_library(rcvsim_app_options STATIC options.cpp)
target_include_directories(rcvsim_app_options PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcvsim_app_options PUBLIC rcvsim_core PRIVATE rcvsim_warnings)

add_executable(rcvsim main.cpp)
if(UNIX)
  TARGET_LINK_LIBRARIES(rcvsim PRIVATE rcvsim_app_options rcvsim_render rcvsim_vehicle
                                       rcvsim_physics PkgConfig::SDL2 rcvsim_warnings)
endif()
target_compile_definitions(rcvsim PRIVATE RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
#[[ a bracket comment is no command either:
target_link_libraries(rcvsim PRIVATE PkgConfig::BULLET)
]]
