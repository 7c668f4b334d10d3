# The plugin ABI headers (pure C) and libgaze.so, the C API for scripts.
add_library(gaze_abi INTERFACE)
add_library(gaze::abi ALIAS gaze_abi)
target_include_directories(gaze_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(gaze_abi PROPERTIES EXPORT_NAME abi)

add_library(gaze SHARED src/gaze_api.cpp src/object_api.cpp src/api_error.cpp)
add_library(gaze::gaze ALIAS gaze)
# gaze_core is static and folded into libgaze.so; BUILD_INTERFACE keeps it out of the exported package.
target_link_libraries(gaze PUBLIC gaze_abi PRIVATE $<BUILD_INTERFACE:gaze_core>)
target_compile_definitions(gaze PRIVATE GAZE_LIBRARY_VERSION="${PROJECT_VERSION}")
set_target_properties(gaze PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  EXPORT_NAME gaze)
if(NOT GAZE_SANITIZE)
  target_link_options(gaze PRIVATE -Wl,--no-undefined)
endif()
