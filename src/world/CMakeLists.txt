# the world as data: terrain, surface layers, vegetation, obstacles; no physics
add_library(rcvsim_world STATIC terrain.cpp world_def.cpp surface.cpp vegetation.cpp region.cpp)
target_link_libraries(rcvsim_world PUBLIC rcvsim_core PRIVATE rcvsim_warnings)
