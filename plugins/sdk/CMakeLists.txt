# Header-only C++ helper for plugin authors; links the ABI headers and nlohmann-json.
add_library(gaze_plugin_sdk INTERFACE)
add_library(gaze::plugin_sdk ALIAS gaze_plugin_sdk)
target_include_directories(gaze_plugin_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gaze_plugin_sdk INTERFACE gaze_abi nlohmann_json::nlohmann_json)
set_target_properties(gaze_plugin_sdk PROPERTIES EXPORT_NAME plugin_sdk)
