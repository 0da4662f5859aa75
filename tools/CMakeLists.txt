add_subdirectory(assetgen)
add_subdirectory(bench)
