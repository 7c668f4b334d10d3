# A third-party gaze plugin built against an installed gaze, in plain C:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/gaze/prefix && cmake --build build
#   gaze-validate build/libexample_utility_height.so
# Spelled out with plain CMake to show everything a plugin needs; gaze_add_plugin() from the gaze
# package does the same in one line (see ../sdk-example).
cmake_minimum_required(VERSION 3.16)
project(gaze_example_utility_height VERSION 1.0.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

# 0.2 accepts any 0.2.x and nothing else: while gaze's major version is 0, each minor release may
# change the plugin ABI, and the host refuses a plugin built against another major.minor.
find_package(gaze 0.2 CONFIG REQUIRED)

# A MODULE library: loaded with dlopen, never linked. gaze::abi carries only the include directory
# of the C headers; the plugin links nothing of gaze.
add_library(example_utility_height MODULE height_utility.c)
target_link_libraries(example_utility_height PRIVATE gaze::abi)
target_compile_options(example_utility_height PRIVATE -Wall -Wextra -Wpedantic -Werror)
set_target_properties(example_utility_height PROPERTIES
  PREFIX "lib"
  # Export gaze_plugin_entry (marked GAZE_PLUGIN_EXPORT) and nothing else.
  C_VISIBILITY_PRESET hidden
  # Keep the plugin apart from other shared objects: gaze loads every *.so of a directory it is given.
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
# An undefined symbol is a link error here instead of a load error later. Sanitizer builds leave it
# out: their runtime may be provided only by the program that loads the plugin.
if(NOT CMAKE_C_FLAGS MATCHES "-fsanitize")
  target_link_options(example_utility_height PRIVATE -Wl,--no-undefined)
endif()

include(GNUInstallDirs)
install(TARGETS example_utility_height LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/gaze/plugins)
