# the vehicle's settings and its file: plain data, which the renderer may read as well
add_library(rcvsim_vehicle_settings STATIC vehicle_settings.cpp)
target_link_libraries(rcvsim_vehicle_settings PUBLIC rcvsim_core PRIVATE rcvsim_toml rcvsim_warnings)

# the rig, built through the physics API
add_library(rcvsim_vehicle STATIC tracked_vehicle.cpp)
target_link_libraries(rcvsim_vehicle PUBLIC rcvsim_physics rcvsim_vehicle_settings
                      PRIVATE rcvsim_warnings)
