# input: keyboard and gamepads to ControlFrame (ramps, dead zone, bindings file, legend, rumble)
add_library(rcvsim_input STATIC
  ramp.cpp
  input_settings.cpp
  control_mapper.cpp
  bindings.cpp
  control_input.cpp
  controls_legend.cpp)
target_link_libraries(rcvsim_input
  PUBLIC rcvsim_core PkgConfig::SDL2
  PRIVATE rcvsim_toml rcvsim_warnings)
