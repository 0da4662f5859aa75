# Renderer: GL 4.5 core through EGL (headless) or SDL2 (window); models through assimp. It reads
# snapshots (core), the world's data and the vehicle's settings, never the physics.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
find_package(nlohmann_json 3 REQUIRED)

# the camera feeds' radio link (JPEG, delay, loss, analogue noise): CPU only, so the tests and
# the benchmarks use it without a GL context
add_library(rcvsim_video_link STATIC jpeg_codec.cpp link_picture.cpp video_link.cpp)
target_link_libraries(rcvsim_video_link PUBLIC rcvsim_core
                      PRIVATE rcvsim_warnings PkgConfig::TURBOJPEG)

add_library(rcvsim_render STATIC
  camera_atlas.cpp draw_list.cpp dust_renderer.cpp feed_pipeline.cpp feed_screen.cpp gl_context.cpp
  gl_util.cpp gltf_check.cpp gltf_json.cpp hud_compositor.cpp image.cpp marker_renderer.cpp model.cpp
  pass_timer.cpp render_target.cpp renderer.cpp scene_batch.cpp scene_extractor.cpp
  terrain_mesh.cpp ui_layer.cpp vegetation_renderer.cpp view.cpp view_pass.cpp view_pose.cpp)
target_link_libraries(rcvsim_render
  PUBLIC rcvsim_core rcvsim_hud rcvsim_world rcvsim_vehicle_settings rcvsim_video_link
  PRIVATE rcvsim_warnings rcvsim_stb PkgConfig::EGL PkgConfig::OPENGL PkgConfig::ASSIMP
          PkgConfig::SDL2 PkgConfig::IMGUI nlohmann_json::nlohmann_json)
