# Renderer: GL 4.5 core through EGL (headless) or SDL2 (window); models through assimp.
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)

add_library(rcvsim_render STATIC
  dust.cpp gl_context.cpp gl_util.cpp image.cpp model.cpp renderer.cpp scene_batch.cpp
  terrain_mesh.cpp vegetation.cpp view.cpp)
target_link_libraries(rcvsim_render
  PUBLIC rcvsim_core rcvsim_hud rcvsim_world
  PRIVATE rcvsim_warnings rcvsim_stb PkgConfig::EGL PkgConfig::OPENGL PkgConfig::ASSIMP
          PkgConfig::SDL2)
