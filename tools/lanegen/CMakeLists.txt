# lane generator: writes scenarios/proving_ground/*.toml and their heightmaps (deterministic;
# the output is committed, and tests/scenario checks it is what this writes)
add_executable(rcvsim-lanegen main.cpp)
# rcvsim_render for writePng only; rcvsim_core for the vehicle's width
target_link_libraries(rcvsim-lanegen PRIVATE rcvsim_render rcvsim_core rcvsim_warnings)

# regenerate the committed lanes in the source tree: cmake --build <dir> --target rcvsim-regen-lanes
add_custom_target(rcvsim-regen-lanes
  COMMAND rcvsim-lanegen "${CMAKE_SOURCE_DIR}/scenarios/proving_ground"
  DEPENDS rcvsim-lanegen
  COMMENT "Regenerating scenarios/proving_ground"
  VERBATIM)
