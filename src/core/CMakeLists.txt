add_library(rcvsim_core STATIC assert.cpp event.cpp files.cpp hash.cpp heightfield.cpp instructor.cpp link.cpp log.cpp noise.cpp result.cpp
                             png.cpp process.cpp quote.cpp suggest.cpp tilt.cpp)
target_include_directories(rcvsim_core PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(rcvsim_core PUBLIC Eigen3::Eigen PRIVATE rcvsim_warnings rcvsim_stb)

# TOML reading for the loaders (scenarios, vehicle files, scripts, bindings)
add_library(rcvsim_toml STATIC toml_reader.cpp)
target_link_libraries(rcvsim_toml PUBLIC rcvsim_core PkgConfig::TOMLPP PRIVATE rcvsim_warnings)
