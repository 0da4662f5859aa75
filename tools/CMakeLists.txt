add_subdirectory(experiments)
add_subdirectory(assetgen)
add_subdirectory(bench)
add_subdirectory(soundgen)
