# asset tests: the committed glTF models load through assimp, carry the named nodes the
# renderer relies on, match the physics rig, and are exactly what rcvsim-assetgen writes
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)

add_executable(rcvsim_asset_tests asset_tests.cpp)
target_link_libraries(rcvsim_asset_tests PRIVATE rcvsim_core PkgConfig::ASSIMP GTest::gtest_main
                      rcvsim_warnings)
target_compile_definitions(rcvsim_asset_tests PRIVATE
  RCVSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RCVSIM_ASSETGEN="$<TARGET_FILE:rcvsim-assetgen>")
add_dependencies(rcvsim_asset_tests rcvsim-assetgen)
gtest_discover_tests(rcvsim_asset_tests)
