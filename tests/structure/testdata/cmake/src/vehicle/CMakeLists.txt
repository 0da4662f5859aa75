# Planted for the CMake test: nothing here may be flagged (rcvsim_toml is a core target).
add_library(rcvsim_vehicle_settings STATIC vehicle_settings.cpp)
target_link_libraries(rcvsim_vehicle_settings PUBLIC rcvsim_core PRIVATE rcvsim_toml)

add_library(rcvsim_vehicle STATIC tracked_vehicle.cpp)
target_link_libraries(rcvsim_vehicle PUBLIC rcvsim_physics rcvsim_vehicle_settings
                      PRIVATE PkgConfig::BULLET rcvsim_toml rcvsim_warnings)
