# Planted for the CMake test: render links physics, Bullet and the whole vehicle and exports a
# subfolder of src; the vehicle's settings library (vehicle_settings.cpp alone) it may link.
add_library(rcvsim_render STATIC renderer.cpp)
target_link_libraries(rcvsim_render
  PUBLIC rcvsim_core rcvsim_hud rcvsim_world rcvsim_vehicle_settings
  PRIVATE rcvsim_physics rcvsim_stb rcvsim_warnings PkgConfig::EGL PkgConfig::SDL2
          PkgConfig::BULLET
          rcvsim_vehicle)
# target_link_libraries(rcvsim_render PRIVATE rcvsim_sim)
target_include_directories(rcvsim_render
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/detail>)
