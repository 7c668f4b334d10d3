cmake_minimum_required(VERSION 3.25)
project(gaze VERSION 0.2.0 DESCRIPTION "Active vision for dexterous grasping" LANGUAGES C CXX)

option(GAZE_BUILD_TESTS "Build the test suite" ON)
option(GAZE_BUILD_BENCH "Build the benchmarks" ON)
option(GAZE_SANITIZE "Build with ASan and UBSan (incl. float-cast-overflow)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(GazeCompilerSettings)
include(GazePlugin)

# Build tree mirrors the install tree, so one rule finds plugins from libgaze.so in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/static)
set(GAZE_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/lib/gaze/plugins)
set(GAZE_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/gaze/plugins)

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(capi)
add_subdirectory(core)
add_subdirectory(plugins)

if(GAZE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GAZE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(GazeInstall)
