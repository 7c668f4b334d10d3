# The child-process runner and the protocol gaze.grasp-external/1 (request, checked response), in a
# static library the tests link too.
add_library(gaze_grasp_external_model STATIC child_process.cpp request.cpp response.cpp)
target_link_libraries(gaze_grasp_external_model PUBLIC gaze_core gaze_plugin_sdk)
target_include_directories(gaze_grasp_external_model PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(gaze_grasp_external_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

# gaze.grasp.external: a third party's planner as a child process (docs/grasp-external.md).
gaze_add_plugin(gaze_grasp_external SOURCES external_grasp_plugin.cpp LIBRARIES gaze_grasp_external_model)
target_compile_definitions(gaze_grasp_external PRIVATE
  GAZE_GRASP_EXTERNAL_HAND_FILE="${PROJECT_SOURCE_DIR}/data/hands/dlr_hit2_like.json"
  GAZE_GRASP_EXTERNAL_EXAMPLE="${PROJECT_SOURCE_DIR}/docs/examples/external-planner/antipodal_planner.py")

# Its default command, the example planner, installed where the plugin looks for it.
install(FILES ${PROJECT_SOURCE_DIR}/docs/examples/external-planner/antipodal_planner.py
              ${PROJECT_SOURCE_DIR}/docs/examples/external-planner/README.md
        DESTINATION ${CMAKE_INSTALL_DATADIR}/gaze/examples/external-planner)
