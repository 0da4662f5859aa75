# the only module that sees Bullet; its headers stay in this folder
add_library(rcvsim_physics STATIC physics_world.cpp rope_constraint.cpp fracture.cpp
                                  heightfield_collision.cpp belt_solver.cpp
                                  hull_collision.cpp)
target_link_libraries(rcvsim_physics PUBLIC rcvsim_core PRIVATE PkgConfig::BULLET rcvsim_warnings)

# Bullet's ray-cast vehicle for the comparison experiments; the simulator does not link it
add_library(rcvsim_raycast_vehicle STATIC raycast_vehicle.cpp)
target_link_libraries(rcvsim_raycast_vehicle PUBLIC rcvsim_physics
                      PRIVATE PkgConfig::BULLET rcvsim_warnings)
