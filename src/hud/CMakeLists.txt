# HUD logic without graphics: layout, camera cycling, overlay quads and text.
add_library(rcvsim_hud STATIC hud.cpp)
target_link_libraries(rcvsim_hud PUBLIC rcvsim_core PRIVATE rcvsim_stb rcvsim_warnings)
