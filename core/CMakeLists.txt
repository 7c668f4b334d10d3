# The C++ core, linked statically into libgaze.so and the validator.
add_library(gaze_core STATIC
  common/log.cpp
  common/pose_check.cpp
  common/grasp_check.cpp
  plugin/config_schema.cpp
  plugin/shared_library.cpp
  plugin/plugin_file.cpp
  plugin/plugin_host.cpp
  plugin/component_instance.cpp
  plugin/host_services.cpp
  plugin/utility_call.cpp
  plugin/search_path.cpp)
target_include_directories(gaze_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaze_core PUBLIC gaze_abi nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(gaze_core PRIVATE
  GAZE_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/gaze/plugins"
  GAZE_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(gaze_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# Modules add their sources to gaze_core from their own folder (one CMakeLists.txt each).
foreach(module world views io mapping visibility perception hand objects)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

add_subdirectory(validator)
