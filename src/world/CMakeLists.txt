add_library(rcvsim_world STATIC heightfield.cpp world_def.cpp world_builder.cpp surface.cpp vegetation.cpp)
target_link_libraries(rcvsim_world PUBLIC rcvsim_physics PRIVATE rcvsim_stb rcvsim_warnings)
