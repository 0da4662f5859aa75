# Planted for the CMake test: rcvsim_toml exports its src folder, rcvsim_core only include/.
add_library(rcvsim_core STATIC core.cpp)
target_include_directories(rcvsim_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(rcvsim_core PUBLIC Eigen3::Eigen PRIVATE rcvsim_warnings)

add_library(rcvsim_toml STATIC toml_reader.cpp)
target_include_directories(rcvsim_toml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcvsim_toml PUBLIC rcvsim_core PkgConfig::TOMLPP)
