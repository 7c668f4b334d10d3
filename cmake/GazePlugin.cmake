# gaze_add_plugin(<target> SOURCES ... [LIBRARIES ...] [ABI_ONLY] [NO_INSTALL] [OUTPUT_DIRECTORY dir])
# In-tree plugins use the same function third parties get from the installed package
# (cmake/gazePluginHelpers.cmake), so both build plugins the same way: hidden visibility, a version
# script exporting only `gaze_plugin_entry`, undefined symbols as link errors. Only the defaults
# differ, and they are read when the function is called.
set(GAZE_PLUGIN_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/gaze/plugins)
# A sanitizer runtime is provided by the final program, not linked into each plugin.
set(GAZE_PLUGIN_ALLOW_UNDEFINED ${GAZE_SANITIZE})
include(${CMAKE_CURRENT_LIST_DIR}/gazePluginHelpers.cmake)
