add_library(rcvsim_scenario STATIC scenario.cpp)
target_include_directories(rcvsim_scenario PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_link_libraries(rcvsim_scenario PUBLIC rcvsim_vehicle rcvsim_world PRIVATE rcvsim_toml rcvsim_warnings)
