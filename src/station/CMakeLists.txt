# the instructor's station: a page and an API served over HTTP (cpp-httplib) while a run goes on,
# and the classroom's lobby of stations. Knows nothing of the simulation: the app publishes the
# state and takes the commands.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
if(NOT TARGET PkgConfig::TURBOJPEG)
  pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
endif()
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(rcvsim_station STATIC station_server.cpp station_command.cpp station_lobby.cpp http_listen.cpp)
target_link_libraries(rcvsim_station PUBLIC rcvsim_core PRIVATE PkgConfig::HTTPLIB
                      PkgConfig::TURBOJPEG nlohmann_json::nlohmann_json Threads::Threads
                      rcvsim_warnings)
