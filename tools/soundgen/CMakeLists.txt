# sound generator: writes assets/sounds/*.wav (deterministic; the output is committed)
add_executable(rcvsim-soundgen main.cpp synth.cpp)
target_link_libraries(rcvsim-soundgen PRIVATE rcvsim_wav rcvsim_warnings)

# regenerate the committed sounds in the source tree: cmake --build <dir> --target rcvsim-regen-sounds
add_custom_target(rcvsim-regen-sounds
  COMMAND rcvsim-soundgen "${CMAKE_SOURCE_DIR}/assets/sounds"
  DEPENDS rcvsim-soundgen
  COMMENT "Regenerating assets/sounds"
  VERBATIM)
