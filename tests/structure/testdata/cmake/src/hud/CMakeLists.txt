# Planted for the CMake test: nothing here may be flagged.
add_library(rcvsim_hud STATIC hud.cpp)
target_link_libraries(rcvsim_hud PUBLIC rcvsim_core PRIVATE rcvsim_stb rcvsim_warnings)
