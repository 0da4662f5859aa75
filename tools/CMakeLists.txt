add_subdirectory(assetgen)
add_subdirectory(bench)
add_subdirectory(soundgen)
