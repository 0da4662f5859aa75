find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(core)
add_subdirectory(vehicle)
add_subdirectory(sim)
add_subdirectory(input)
add_subdirectory(assets)
add_subdirectory(render)
