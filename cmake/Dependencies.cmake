# every dependency is a Debian package found through pkg-config, so the
# headers and the library always come from the same build.
find_package(PkgConfig REQUIRED)

# Debian ships Bullet in single and double precision; CMake's FindBullet takes
# the float one silently. We use the double build (the float one has no SIMD
# here, so double costs about the same) and physics/bullet.h static_asserts it.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)
# Dear ImGui (libimgui-dev): the hud builds its screens with it, render draws them
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
add_library(rcvsim_stb INTERFACE)
target_include_directories(rcvsim_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})
