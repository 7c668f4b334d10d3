# gaze_add_plugin() for plugins built outside gaze, against an installed gaze package (included by
# gazeConfig.cmake). The in-tree twin is cmake/GazePlugin.cmake.
#
#   gaze_add_plugin(<target> SOURCES src... [LIBRARIES lib...] [ABI_ONLY] [NO_INSTALL]
#                   [OUTPUT_DIRECTORY dir] [INSTALL_DESTINATION dir])
#
# Builds a MODULE library that exports only `gaze_plugin_entry` (hidden visibility, and a version
# script for what the C++ standard library's headers would export all the same), linked
# against gaze::plugin_sdk (the C++ SDK, which includes the C headers), or gaze::abi alone with
# ABI_ONLY (a C plugin that should not see nlohmann_json). Undefined symbols are link errors
# (-Wl,--no-undefined) unless GAZE_PLUGIN_ALLOW_UNDEFINED is true (needed for some sanitizer builds,
# whose runtime only the final program provides).
#
# OUTPUT_DIRECTORY defaults to GAZE_PLUGIN_OUTPUT_DIRECTORY, else <build>/lib/gaze/plugins: a
# directory holding only plugins, the layout of an install, so GAZE_PLUGIN_PATH or load_plugins()
# can point at it. INSTALL_DESTINATION defaults to ${CMAKE_INSTALL_LIBDIR}/gaze/plugins under
# your project's prefix; gaze finds plugins there when your prefix is gaze's, else through
# GAZE_PLUGIN_PATH.
include_guard(GLOBAL)
include(GNUInstallDirs)

function(gaze_add_plugin target)
  cmake_parse_arguments(ARG "ABI_ONLY;NO_INSTALL" "OUTPUT_DIRECTORY;INSTALL_DESTINATION" "SOURCES;LIBRARIES" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "gaze_add_plugin(${target}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "gaze_add_plugin(${target}): SOURCES is empty")
  endif()
  if(NOT ARG_OUTPUT_DIRECTORY)
    if(GAZE_PLUGIN_OUTPUT_DIRECTORY)
      set(ARG_OUTPUT_DIRECTORY ${GAZE_PLUGIN_OUTPUT_DIRECTORY})
    else()
      set(ARG_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/gaze/plugins)
    endif()
  endif()
  if(NOT ARG_INSTALL_DESTINATION)
    set(ARG_INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/gaze/plugins)
  endif()

  add_library(${target} MODULE ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(ARG_ABI_ONLY)
    target_link_libraries(${target} PRIVATE gaze::abi ${ARG_LIBRARIES})
  else()
    target_link_libraries(${target} PRIVATE gaze::plugin_sdk ${ARG_LIBRARIES})
  endif()
  if(NOT APPLE AND NOT WIN32)
    # Template instances from libstdc++ keep default visibility and, as GNU unique symbols, would
    # also stop dlclose from unloading the plugin; the version script makes them local.
    set(map ${CMAKE_BINARY_DIR}/gaze_plugin_exports.map)
    if(NOT EXISTS ${map})
      file(WRITE ${map} "{\n  global: gaze_plugin_entry;\n  local: *;\n};\n")
    endif()
    target_link_options(${target} PRIVATE -Wl,--version-script=${map})
    set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${map})
    if(NOT GAZE_PLUGIN_ALLOW_UNDEFINED)
      target_link_options(${target} PRIVATE -Wl,--no-undefined)
    endif()
  endif()
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${ARG_INSTALL_DESTINATION})
  endif()
endfunction()
