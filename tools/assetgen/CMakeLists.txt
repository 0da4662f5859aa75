# asset generator: writes assets/models/*.gltf (deterministic; the output is committed)
add_executable(rcvsim-assetgen
  main.cpp
  geometry.cpp
  gltf_writer.cpp
  model_vehicle.cpp
  model_people.cpp
  model_props.cpp)
# rcvsim_core for the rig's settings header: the vehicle model is built from the rig's defaults
target_link_libraries(rcvsim-assetgen PRIVATE rcvsim_core rcvsim_warnings)

# regenerate the committed models in the source tree: cmake --build <dir> --target rcvsim-regen-assets
add_custom_target(rcvsim-regen-assets
  COMMAND rcvsim-assetgen "${CMAKE_SOURCE_DIR}/assets/models"
  DEPENDS rcvsim-assetgen
  COMMENT "Regenerating assets/models"
  VERBATIM)
