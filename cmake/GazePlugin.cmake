# gaze_add_plugin(<target> SOURCES ... [LIBRARIES ...] [NO_INSTALL] [OUTPUT_DIRECTORY dir])
# A plugin is a MODULE library exporting only `gaze_plugin_entry`.
function(gaze_add_plugin target)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${GAZE_PLUGIN_BUILD_DIR})
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY}
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${target} PRIVATE gaze_plugin_sdk ${ARG_LIBRARIES})
  if(NOT GAZE_SANITIZE)
    # An unresolved symbol is a link error here, not a load error later.
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  if(NOT ARG_NO_INSTALL)
    install(TARGETS ${target} LIBRARY DESTINATION ${GAZE_PLUGIN_INSTALL_DIR} COMPONENT plugins)
  endif()
endfunction()
