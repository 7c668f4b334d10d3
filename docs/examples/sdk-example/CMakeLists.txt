# A third-party gaze plugin in C++ with the header-only SDK, built against an installed gaze:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/gaze/prefix && cmake --build build
#   gaze-validate build/lib/gaze/plugins/libexample_utility_distance.so
cmake_minimum_required(VERSION 3.16)
project(gaze_example_utility_distance VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Brings gaze::plugin_sdk (which needs nlohmann_json, found by the package) and gaze_add_plugin().
find_package(gaze 0.2 CONFIG REQUIRED)

# A MODULE library in <build>/lib/gaze/plugins that exports only gaze_plugin_entry, links
# gaze::plugin_sdk, refuses undefined symbols, installs to <prefix>/lib/gaze/plugins.
gaze_add_plugin(example_utility_distance SOURCES distance_utility.cpp)
target_compile_options(example_utility_distance PRIVATE -Wall -Wextra -Wpedantic -Werror)
