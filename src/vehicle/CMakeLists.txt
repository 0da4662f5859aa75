add_library(rcvsim_vehicle STATIC tracked_vehicle.cpp raycast_reference.cpp vehicle_settings.cpp)
target_link_libraries(rcvsim_vehicle PUBLIC rcvsim_physics
                      PRIVATE PkgConfig::BULLET rcvsim_toml rcvsim_warnings)
