# Planted for the CMake test: an INTERFACE export of a src folder on a continuation line;
# PRIVATE include directories may name src folders.
add_library(rcvsim_physics STATIC physics_world.cpp)
target_include_directories(rcvsim_physics PUBLIC ${CMAKE_SOURCE_DIR}/include
                           INTERFACE "${CMAKE_SOURCE_DIR}/src/physics")
target_include_directories(rcvsim_physics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} detail)
target_link_libraries(rcvsim_physics PUBLIC rcvsim_core PRIVATE PkgConfig::BULLET rcvsim_warnings)
