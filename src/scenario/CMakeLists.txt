add_library(rcvsim_scenario STATIC scenario.cpp objectives.cpp criteria.cpp placement.cpp reader.cpp link_reading.cpp)
target_link_libraries(rcvsim_scenario PUBLIC rcvsim_vehicle_settings rcvsim_world
                      PRIVATE rcvsim_toml rcvsim_warnings)
