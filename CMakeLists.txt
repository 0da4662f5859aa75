cmake_minimum_required(VERSION 3.25)
project(rcvsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RCVSIM_WERROR "Treat warnings as errors" OFF)
option(RCVSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RCVSIM_BUILD_TESTS "Build the test suite" ON)

add_library(rcvsim_warnings INTERFACE)
target_compile_options(rcvsim_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${RCVSIM_WERROR}>:-Werror>)
if(RCVSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# programmer-error checks (core/assert.h) in debug and sanitizer builds; every target agrees
add_compile_definitions($<$<OR:$<CONFIG:Debug>,$<BOOL:${RCVSIM_SANITIZE}>>:RCVSIM_ENABLE_ASSERTS>)

include(cmake/Dependencies.cmake)

# where the app and the tests find assets/ and scenarios/ when run from the build tree
set(RCVSIM_SOURCE_DIR "${CMAKE_SOURCE_DIR}")

add_subdirectory(src/core)
add_subdirectory(src/physics)
add_subdirectory(src/world)
add_subdirectory(src/vehicle)
add_subdirectory(src/scenario)
add_subdirectory(src/sim)
add_subdirectory(src/render)
add_subdirectory(src/hud)
add_subdirectory(src/audio)
add_subdirectory(src/input)
add_subdirectory(src/records)
add_subdirectory(src/station)
add_subdirectory(src/editor)
add_subdirectory(src/app)
add_subdirectory(tools)

if(RCVSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# `cmake --install build --prefix DIR` gives a simulator that runs from anywhere: bin/rcvsim
# finds share/rcvsim/ beside it (src/app/app_paths.cpp)
install(DIRECTORY assets/ DESTINATION share/rcvsim/assets)
install(DIRECTORY scenarios/ DESTINATION share/rcvsim/scenarios)
install(DIRECTORY courses/ DESTINATION share/rcvsim/courses)
