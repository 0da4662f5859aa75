add_library(rcvsim_physics STATIC physics_world.cpp rope_constraint.cpp fracture.cpp)
# bullet_world.h is shared with the vehicle rig, the only other module that sees Bullet
target_include_directories(rcvsim_physics PUBLIC ${CMAKE_SOURCE_DIR}/include
                           INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rcvsim_physics PUBLIC rcvsim_core PRIVATE PkgConfig::BULLET rcvsim_warnings)
