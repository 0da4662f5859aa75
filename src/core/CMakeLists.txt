add_library(rcvsim_core STATIC result.cpp hash.cpp event.cpp noise.cpp)
target_include_directories(rcvsim_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(rcvsim_core PUBLIC Eigen3::Eigen PRIVATE rcvsim_warnings)

# TOML reading for the vehicle and scenario loaders; kept out of rcvsim_core's public headers
add_library(rcvsim_toml STATIC toml_reader.cpp)
target_include_directories(rcvsim_toml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcvsim_toml PUBLIC rcvsim_core PkgConfig::TOMLPP PRIVATE rcvsim_warnings)
