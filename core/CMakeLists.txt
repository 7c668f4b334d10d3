# The parts of the core free of PCL and OctoMap (pose checks, point-cloud and mesh files, the
# paper's objects): plugins such as the simulated camera link these alone.
add_library(gaze_core_geometry STATIC
  common/pose_check.cpp
  io/io_detail.cpp
  io/point_cloud_file.cpp)
target_include_directories(gaze_core_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaze_core_geometry PUBLIC gaze_abi nlohmann_json::nlohmann_json)
set_target_properties(gaze_core_geometry PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# The C++ core, linked statically into libgaze.so and the validator.
add_library(gaze_core STATIC
  common/log.cpp
  common/grasp_check.cpp
  plugin/config_schema.cpp
  plugin/shared_library.cpp
  plugin/plugin_file.cpp
  plugin/plugin_host.cpp
  plugin/component_instance.cpp
  plugin/host_services.cpp
  plugin/utility_call.cpp
  plugin/camera_call.cpp
  plugin/robot_call.cpp
  plugin/owned_grasp.cpp
  plugin/grasp_call.cpp
  plugin/search_path.cpp)
target_include_directories(gaze_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gaze_core PUBLIC gaze_core_geometry gaze_abi nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(gaze_core PRIVATE
  GAZE_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/gaze/plugins"
  GAZE_VERSION_STRING="${PROJECT_VERSION}")
set_target_properties(gaze_core PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# Modules add their sources to gaze_core from their own folder (one CMakeLists.txt each).
foreach(module world views io mapping visibility perception hand objects scene grasp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

add_subdirectory(collision)
add_subdirectory(validator)
