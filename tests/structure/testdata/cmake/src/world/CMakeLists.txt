# Planted for the CMake test: world may link only core, no third-party library and only targets
# that some src/ folder defines.
add_library(rcvsim_world STATIC terrain.cpp)
target_link_libraries(rcvsim_world
  PUBLIC rcvsim_core
         $<LINK_ONLY:rcvsim_vehicle>
  PRIVATE PkgConfig::OPENAL
          rcvsim_legacy)
