target_sources(gaze_core_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/test_surface_frame.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_query_density.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_grasp_model.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_grasp_oneshot_plugin.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_cloud_collision.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_lift_check.cpp)
target_link_libraries(gaze_core_tests PRIVATE gaze_grasp_oneshot_core)
target_compile_definitions(gaze_core_tests PRIVATE
  GAZE_TEST_ONESHOT_PLUGIN="$<TARGET_FILE:gaze_grasp_oneshot>"
  GAZE_TEST_ONESHOT_POWER_DEMO="${PROJECT_SOURCE_DIR}/data/grasp-models/demos/power.json")
add_dependencies(gaze_core_tests gaze_grasp_oneshot)
